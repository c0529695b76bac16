//! Property test: case files generated over today's schema (walls of every kind, inline
//! and from geometry files, every region shape, bodies with every shape and motion, wave
//! makers, gauges of every type, relaxation gates, sponge, checkpoint, diagnostics), half of
//! them valid throughout, half with wild values, some mutated line by line, parse and
//! build without a panic, and every error names the file and a line.

use proptest::prelude::*;
use proptest::sample::select;

/// The label of the generated files: in this folder, so that `geometry/...` names the
/// test geometry files beside it.
const LABEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/generated.yaml");

/// Values that are wrong somewhere: out of range, of another type, not YAML.
const WILD: &[&str] = &[
    "-1", "0", "1e-9", "1e300", "-1e300", "2e-308", "7", "[1]", "x", "{",
];

/// What a generated case is made of, decided first.
#[derive(Clone, Copy, Debug)]
struct Plan {
    /// The dimension.
    d: usize,
    /// Whether values may be wild (one time in ten each) or are all valid.
    wild: bool,
    /// How many walls besides the unit tank (polylines in 2D, meshes in 3D).
    walls: usize,
    /// How many bodies.
    bodies: usize,
}

impl Plan {
    /// One of `tame`, or, in a wild case, one of `wild` one time in ten.
    fn pick(
        &self,
        tame: &'static [&'static str],
        wild: &'static [&'static str],
    ) -> BoxedStrategy<String> {
        let tame = select(tame).prop_map(str::to_owned);
        if self.wild {
            prop_oneof![9 => tame, 1 => select(wild).prop_map(str::to_owned)].boxed()
        } else {
            tame.boxed()
        }
    }

    /// The strategy `own`, or, in a wild case, `other` one time in ten.
    fn either(
        &self,
        own: BoxedStrategy<String>,
        other: BoxedStrategy<String>,
    ) -> BoxedStrategy<String> {
        if self.wild {
            prop_oneof![9 => own, 1 => other].boxed()
        } else {
            own
        }
    }

    /// A coordinate inside the unit tank.
    fn coord(&self) -> BoxedStrategy<String> {
        self.pick(&["0.2", "0.3", "0.4", "0.5", "0.6", "0.7"], WILD)
    }

    /// A length, small against the tank.
    fn size(&self) -> BoxedStrategy<String> {
        self.pick(&["0.05", "0.1", "0.15"], WILD)
    }

    /// A point of `n` coordinates (of any length now and then in a wild case).
    fn point_of(&self, n: usize) -> BoxedStrategy<String> {
        let own = prop::collection::vec(self.coord(), n)
            .prop_map(list)
            .boxed();
        let other = prop::collection::vec(self.coord(), 0..5)
            .prop_map(list)
            .boxed();
        self.either(own, other)
    }

    fn point(&self) -> BoxedStrategy<String> {
        self.point_of(self.d)
    }

    /// `min: ..., max: ...` of a box in the tank.
    fn min_max(&self) -> BoxedStrategy<String> {
        let lo = prop::collection::vec(self.pick(&["0", "0.1", "0.2"], WILD), self.d);
        let hi = prop::collection::vec(self.pick(&["0.5", "0.6", "0.8"], WILD), self.d);
        let own = (lo, hi)
            .prop_map(|(a, b)| format!("min: {}, max: {}", list(a), list(b)))
            .boxed();
        let other = (self.point(), self.point())
            .prop_map(|(a, b)| format!("min: {a}, max: {b}"))
            .boxed();
        self.either(own, other)
    }
}

fn list(items: Vec<String>) -> String {
    format!("[{}]", items.join(", "))
}

/// The unit tank, then `plan.walls` polylines (2D) or meshes (3D), inline or from files.
fn walls(p: Plan) -> BoxedStrategy<Vec<String>> {
    let (zero, one) = if p.d == 2 {
        ("[0, 0]", "[1, 1]")
    } else {
        ("[0, 0, 0]", "[1, 1, 1]")
    };
    let tank = p.either(
        any::<bool>()
            .prop_map(move |open| {
                format!("{{ type: tank, min: {zero}, max: {one}, open_top: {open} }}")
            })
            .boxed(),
        p.min_max()
            .prop_map(|m| format!("{{ type: tank, {m} }}"))
            .boxed(),
    );
    let polyline = prop_oneof![
        3 => (p.point_of(2), p.point_of(2))
            .prop_map(|(a, b)| format!("{{ type: polyline, points: [{a}, {b}] }}")),
        1 => p.pick(&["beach.csv"], &["crossing.csv", "bad_line.csv", "missing.csv"])
            .prop_map(|f| format!("{{ type: polyline, file: geometry/{f} }}")),
    ]
    .boxed();
    let triangles = p.pick(&["[[0, 1, 2]]"], &["[[0, 0, 1]]", "[[0, 1, 9]]", "[]"]);
    let corners = ["[0.2, 0.2, 0.1]", "[0.8, 0.2, 0.1]", "[0.5, 0.8, 0.2]"].join(", ");
    let mesh = prop_oneof![
        3 => triangles.prop_map(move |t| {
            format!("{{ type: mesh, vertices: [{corners}], triangles: {t} }}")
        }),
        1 => p.pick(&["cube_ascii.stl"], &["cube_open.stl", "degenerate.stl", "missing.stl"])
            .prop_map(|f| format!("{{ type: mesh, file: geometry/{f} }}")),
    ]
    .boxed();
    let (own, other) = if p.d == 2 {
        (polyline, mesh)
    } else {
        (mesh, polyline)
    };
    let more = prop::collection::vec(p.either(own, other), p.walls);
    (tank, more)
        .prop_map(|(t, mut m)| {
            m.insert(0, t);
            m
        })
        .boxed()
}

fn velocity(p: Plan) -> BoxedStrategy<String> {
    prop_oneof![
        2 => Just(String::new()),
        1 => p.point().prop_map(|v| format!(", velocity: {v}")),
        1 => (p.point(), prop::collection::vec(p.point(), p.d))
            .prop_map(|(v0, g)| format!(", velocity: {{ v0: {v0}, gradient: {} }}", list(g))),
    ]
    .boxed()
}

fn region(p: Plan) -> BoxedStrategy<String> {
    let d = p.d;
    let (boxy, round, oval, bed, other) = if d == 2 {
        (
            "rectangle",
            "circle",
            "ellipse",
            "geometry/beach.csv",
            "box",
        )
    } else {
        (
            "box",
            "sphere",
            "ellipsoid",
            "geometry/ramp.stl",
            "rectangle",
        )
    };
    let name = move |own: &'static str| {
        p.either(Just(own.to_owned()).boxed(), Just(other.to_owned()).boxed())
    };
    let bed_file = p
        .either(
            Just(bed.to_owned()).boxed(),
            select(
                &[
                    "geometry/crossing.csv",
                    "geometry/degenerate.stl",
                    "missing",
                ][..],
            )
            .prop_map(str::to_owned)
            .boxed(),
        )
        .prop_map(|f| format!("{{ file: {f} }}"))
        .boxed();
    let bed_points = "{ points: [[0, 0.05], [1, 0.1]] }".to_owned();
    let bed = if d == 2 {
        prop_oneof![bed_file, Just(bed_points)].boxed()
    } else {
        p.either(bed_file, Just(bed_points).boxed())
    };
    let level = p.pick(&["0.3", "0.4"], WILD);
    let wave = prop_oneof![
        2 => Just(String::new()),
        1 => (p.pick(&["0.02", "0.05"], WILD), p.coord(), p.pick(&["1", "-1"], &["0", "2"]))
            .prop_map(|(h, x, s)| {
                format!(", wave: {{ type: solitary, height: {h}, crest: {x}, direction: {s} }}")
            }),
    ];
    let own_shape = if d == 2 {
        p.point_of(2)
            .prop_map(|c| format!("shape: polygon, points: [[0.1, 0.1], [0.6, 0.1], {c}]"))
            .boxed()
    } else {
        p.pick(&["cube_ascii.stl"], &["cube_open.stl", "missing.stl"])
            .prop_map(|f| format!("shape: solid, file: geometry/{f}"))
            .boxed()
    };
    let shape = prop_oneof![
        3 => (name(boxy), p.min_max()).prop_map(|(s, m)| format!("shape: {s}, {m}")),
        1 => (name(round), p.point(), p.size())
            .prop_map(|(s, c, r)| format!("shape: {s}, center: {c}, radius: {r}")),
        1 => (name(oval), p.point(), prop::collection::vec(p.size(), d))
            .prop_map(|(s, c, a)| format!("shape: {s}, center: {c}, semi_axes: {}", list(a))),
        1 => own_shape,
        2 => (p.min_max(), level, bed, wave).prop_map(|(m, l, b, w)| {
            format!("shape: still_water, {m}, level: {l}, bed: {b}{w}")
        }),
    ];
    (shape, velocity(p))
        .prop_map(|(s, v)| format!("{{ {s}{v} }}"))
        .boxed()
}

/// Body `k`, named `b{k}`.
fn body(p: Plan, k: usize) -> BoxedStrategy<String> {
    let d = p.d;
    let shape = prop_oneof![
        prop::collection::vec(p.size(), d).prop_map(|s| format!("shape: box, size: {}", list(s))),
        p.size().prop_map(|r| format!("shape: ball, radius: {r}")),
        Just(
            if d == 2 {
                "shape: convex_hull, points: [[0, 0], [0.1, 0.05], [-0.1, 0.05]]"
            } else {
                "shape: convex_hull, points: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]"
            }
            .to_owned()
        ),
    ];
    let mass = p.pick(
        &["mass: 1", "density: 500"],
        &["mass: 0", "mass: 1, density: 2", "density: -1", "radius: 1"],
    );
    let direction = if d == 2 { "[1, 0]" } else { "[1, 0, 0]" };
    let law = prop_oneof![
        p.pick(&["0.02", "0.05"], WILD).prop_map(move |h| {
            format!("{{ type: solitary, height: {h}, direction: {direction} }}")
        }),
        (
            p.pick(&["0.02"], WILD),
            p.pick(&["1", "0.5"], WILD),
            p.pick(&["2"], WILD)
        )
            .prop_map(|(h, t, r)| {
                format!(
                    "{{ type: regular, height: {h}, period: {t}, depth: 0.3, ramp_periods: {r} }}"
                )
            }),
        p.pick(&["paddle.csv"], &["beach.csv", "missing.csv"])
            .prop_map(|f| format!("{{ type: file, file: geometry/{f} }}")),
    ];
    let locks: &'static [&'static str] = if d == 2 {
        &["[x, rotation]", "[\"y\"]"]
    } else {
        &["[x, rz]", "[z, rx]"]
    };
    let offset = if d == 2 { "[0.02, 0]" } else { "[0.02, 0, 0]" };
    let motion = prop_oneof![
        Just(String::new()),
        p.pick(locks, &["[w]", "[x, x]"])
            .prop_map(|l| format!(", locked: {l}")),
        Just(", motion: fixed".to_owned()),
        law.prop_map(|l| format!(", motion: prescribed, law: {l}")),
        p.point().prop_map(move |o| {
            format!(", motion: prescribed, times: [0, 0.5, 1], offsets: [{offset}, {o}, {offset}]")
        }),
    ];
    let name = p.either(Just(format!("b{k}")).boxed(), Just("b0".to_owned()).boxed());
    // Away from the walls, so that a stroke stays inside them.
    let position = p.either(
        Just(
            if d == 2 {
                "[0.5, 0.5]"
            } else {
                "[0.5, 0.5, 0.5]"
            }
            .to_owned(),
        )
        .boxed(),
        p.point(),
    );
    (name, shape, position, mass, motion)
        .prop_map(|(n, s, x, m, mo)| format!("{{ name: {n}, {s}, position: {x}, {m}{mo} }}"))
        .boxed()
}

/// Gauge `k`, named `g{k}`.
fn gauge(p: Plan, k: usize) -> BoxedStrategy<String> {
    let d = p.d;
    let (column, other_column) = if d == 2 {
        ("0.5", "[0.5, 0.3]")
    } else {
        ("[0.5, 0.3]", "0.5")
    };
    let mut kinds = vec![
        p.either(
            Just(column.to_owned()).boxed(),
            Just(other_column.to_owned()).boxed(),
        )
        .prop_map(|x| format!("type: elevation, x: {x}"))
        .boxed(),
        p.point()
            .prop_map(|x| format!("type: pressure, point: {x}"))
            .boxed(),
        (p.point(), p.size(), p.point())
            .prop_map(|(x, w, n)| format!("type: panel, point: {x}, width: {w}, normal: {n}"))
            .boxed(),
    ];
    if d == 2 || p.wild {
        kinds.push(Just("type: front".to_owned()).boxed());
    }
    if (d == 2 && p.walls > 0) || p.wild {
        let rest = p.pick(
            &["", ", level: 0.2", ", beach: [0.2, 0.9]"],
            &[", beach: [3, 4]"],
        );
        kinds.push(
            (p.pick(&["1"], &["0", "5"]), rest)
                .prop_map(|(w, rest)| format!("type: runup, wall: {w}{rest}"))
                .boxed(),
        );
    }
    if p.bodies > 0 || p.wild {
        kinds.push(
            p.pick(&["b0"], &["c"])
                .prop_map(|b| format!("type: force, body: {b}"))
                .boxed(),
        );
    }
    let kind = proptest::strategy::Union::new(kinds);
    let interval = p.pick(
        &["", ", interval: 0.01"],
        &[", interval: 0", ", interval: 99"],
    );
    let name = p.either(Just(format!("g{k}")).boxed(), Just("g0".to_owned()).boxed());
    (name, kind, interval)
        .prop_map(|(n, k, i)| format!("{{ name: {n}, {k}{i} }}"))
        .boxed()
}

/// The optional sections, each a block of YAML or nothing.
fn sections(p: Plan) -> BoxedStrategy<Vec<String>> {
    let boundary = p.pick(
        &[
            "",
            "boundary: { method: monaghan_kos }",
            "boundary: { method: adami }",
            "boundary: { method: adami, wall_viscosity: false }",
            "boundary: { method: monaghan_kajtar, k: 10, spacing_ratio: 2 }",
        ],
        &[
            "boundary: { spacing_ratio: 0 }",
            "boundary: { method: monaghan_kos, wall_viscosity: true }",
        ],
    );
    let fluid = p.pick(
        &["fluid: { depth: 0.3 }", "fluid: { depth: 0.3, c0: 20 }"],
        &["", "fluid: { depth: -1 }"],
    );
    let sponge = (p.coord(), p.pick(&["0.9"], WILD))
        .prop_map(|(a, b)| format!("sponge: {{ x_start: {a}, x_end: {b} }}"));
    let gate = if p.d == 2 {
        "{ type: polyline, points: [[0.9, 0], [0.9, 1]] }"
    } else {
        "{ type: mesh, vertices: [[0.9, 0, 0], [0.9, 1, 0], [0.9, 0, 1]], triangles: [[0, 1, 2]] }"
    };
    let relaxation = prop_oneof![
        Just("relaxation: {}".to_owned()),
        Just(format!(
            "relaxation:\n  duration: 0.01\n  gates:\n    - {gate}"
        )),
    ];
    let diagnostics = if p.d == 2 || p.wild {
        (p.point_of(2), p.size())
            .prop_map(|(c, r)| {
                let circle = format!("{{ center: {c}, radius: {r} }}");
                format!("diagnostics: {{ interval: 0.05, circulation: [{circle}] }}")
            })
            .boxed()
    } else {
        Just("diagnostics: { interval: 0.05 }".to_owned()).boxed()
    };
    let checkpoint = p.pick(
        &["checkpoint: { every_steps: 10 }"],
        &["checkpoint: { every_steps: 0 }"],
    );
    let maybe = |s: BoxedStrategy<String>| prop_oneof![Just(String::new()), s].boxed();
    (
        boundary,
        fluid,
        maybe(sponge.boxed()),
        maybe(relaxation.boxed()),
        maybe(diagnostics),
        maybe(checkpoint),
    )
        .prop_map(|(a, b, c, e, f, g)| vec![a, b, c, e, f, g])
        .boxed()
}

/// A whole case file.
fn case() -> impl Strategy<Value = String> {
    (2usize..=3, any::<bool>(), 0..3usize, 0..3usize, 0..4usize).prop_flat_map(
        |(d, wild, n_walls, n_bodies, n_gauges)| {
            let p = Plan {
                d,
                wild,
                walls: n_walls,
                bodies: n_bodies,
            };
            let regions = p.either(
                prop::collection::vec(region(p), 1..3)
                    .prop_map(|r| r.join("\n  - "))
                    .boxed(),
                Just("[]".to_owned()).boxed(),
            );
            let bodies: Vec<_> = (0..n_bodies).map(|k| body(p, k)).collect();
            let gauges: Vec<_> = (0..n_gauges).map(|k| gauge(p, k)).collect();
            (
                p.pick(&["0.05", "0.1"], &["0.02", "1e-9", "0", "-1", "1e300"]),
                walls(p),
                regions,
                bodies,
                gauges,
                sections(p),
            )
                .prop_map(move |(dp, walls, regions, bodies, gauges, sections)| {
                    let mut t = format!("version: 1\ndimension: {d}\nresolution: {{ dp: {dp} }}\n");
                    t += "time: { end: 0.5 }\n";
                    t += &format!("fluid_regions:\n  - {regions}\n");
                    for (key, items) in [("walls", walls), ("bodies", bodies), ("gauges", gauges)] {
                        if !items.is_empty() {
                            t += &format!("{key}:\n  - {}\n", items.join("\n  - "));
                        }
                    }
                    for s in sections.iter().filter(|s| !s.is_empty()) {
                        t += s;
                        t += "\n";
                    }
                    t
                })
        },
    )
}

/// An edit of one line (taken modulo the number of lines).
#[derive(Clone, Debug)]
enum Edit {
    Delete(usize),
    Duplicate(usize),
    /// Replace the first number on the line by the text.
    Number(usize, &'static str),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        any::<usize>().prop_map(Edit::Delete),
        any::<usize>().prop_map(Edit::Duplicate),
        (any::<usize>(), select(WILD)).prop_map(|(i, w)| Edit::Number(i, w)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for e in edits {
        let (Edit::Delete(i) | Edit::Duplicate(i) | Edit::Number(i, _)) = e;
        let k = i % lines.len();
        match e {
            Edit::Delete(_) => {
                lines.remove(k);
            }
            Edit::Duplicate(_) => lines.insert(k, lines[k].clone()),
            Edit::Number(_, w) => {
                let line = &lines[k];
                if let Some(a) = line.find(|c: char| c.is_ascii_digit()) {
                    let b = line[a..]
                        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-'))
                        .map_or(line.len(), |n| a + n);
                    lines[k] = format!("{}{w}{}", &line[..a], &line[b..]);
                }
            }
        }
        if lines.is_empty() {
            break;
        }
    }
    lines.join("\n")
}

/// `LABEL:LINE:COLUMN: ` at the start of the message.
fn located(msg: &str) -> bool {
    let Some(rest) = msg.strip_prefix(LABEL).and_then(|r| r.strip_prefix(':')) else {
        return false;
    };
    let mut parts = rest.splitn(3, ':');
    let number =
        |p: Option<&str>| p.is_some_and(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
    number(parts.next()) && number(parts.next())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn generated_cases_build_or_fail_with_a_located_error(
        text in case(),
        edits in prop_oneof![3 => Just(Vec::new()), 1 => prop::collection::vec(edit(), 1..3)],
    ) {
        let text = apply(&text, &edits);
        let built = |case: seawall_case::Case| match case.dimension() {
            2 => case.build_within::<2>(1e5).map(|_| ()),
            _ => case.build_within::<3>(1e5).map(|_| ()),
        };
        let result = seawall_case::parse_str(&text, LABEL, &[]).and_then(built);
        if let Err(e) = result {
            prop_assert!(located(&e.to_string()), "error without a file and line: {e}\n{text}");
        }
    }
}
