//! Input that used to panic, exhaust memory or give a misleading error is refused with an
//! error that names the file, line and field: a `dp` too small for the regions (or for a
//! run-up gauge's beach), fluid regions outside the tank, still water outside its walls or
//! below its bed.

use std::path::{Path, PathBuf};

use seawall_case::{Case, CaseError, load, parse_str};

/// A file of the repository.
fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

/// The error of loading and building the case at `path` (relative to the repository) with
/// the overrides `sets`.
fn error_of(path: &str, sets: &[&str]) -> String {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    error_of_built(load(&repo(path), &sets))
}

/// The error of parsing `text` as `t.yaml` and building it.
fn error_of_text(text: &str) -> String {
    error_of_built(parse_str(text, "t.yaml", &[]))
}

fn error_of_built(case: Result<Case, CaseError>) -> String {
    match case.and_then(|c| built(&c)) {
        Ok(n) => panic!("expected an error, the case built {n} particles"),
        Err(e) => e.to_string(),
    }
}

/// The particle count of `case` built in its dimension.
fn built(case: &Case) -> Result<usize, CaseError> {
    match case.dimension() {
        2 => case.build::<2>().map(|s| s.positions.len()),
        _ => case.build::<3>().map(|s| s.positions.len()),
    }
}

const TOO_MANY: &str = "resolution.dp: expected a spacing that gives at most 2e8 fluid \
                        particles (the guard against a mistyped dp, not a limit of the solver); \
                        this one gives about ";

#[test]
fn a_dp_too_small_for_the_regions_is_refused_at_resolution_dp() {
    // Used to be refused at the region after a scan of its bounding box; a dp that left the
    // regions' box within the scan's limit but walls or gauges beyond it exhausted memory.
    assert_eq!(
        error_of("cases/dam_break_2d.yaml", &["resolution.dp=1e-9"]),
        format!(
            "--set resolution.dp=1e-9: {TOO_MANY}6.5e15 in the fluid regions' 6.53e-3 m^2 \
             (about 6.5e8 GB of memory)"
        )
    );
    assert_eq!(
        error_of("cases/dam_break_3d.yaml", &["resolution.dp=1e-9"]),
        format!(
            "--set resolution.dp=1e-9: {TOO_MANY}2.4e25 in the fluid regions' 2.40e-2 m^3 \
             (about 3.2e18 GB of memory)"
        )
    );
    // In the file, the error points at the value.
    let text = "version: 1\ndimension: 2\nresolution: { dp: 1.0e-7 }\ntime: { end: 0.5 }\n\
                fluid_regions:\n  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }\n";
    assert_eq!(
        error_of_text(text),
        format!(
            "t.yaml:3:19: {TOO_MANY}8.0e12 in the fluid regions' 8.00e-2 m^2 (about 8.0e5 \
             GB of memory)"
        )
    );
}

#[test]
fn a_dp_whose_particle_count_overflows_is_refused_at_resolution_dp() {
    // Used to be "the region lies too far from the origin for dp = 0.000...0001" (300
    // digits), at the region.
    assert_eq!(
        error_of("cases/dam_break_2d.yaml", &["resolution.dp=1e-300"]),
        format!(
            "--set resolution.dp=1e-300: {TOO_MANY}6.5e597 in the fluid regions' 6.53e-3 m^2 \
             (about 6.5e590 GB of memory)"
        )
    );
}

#[test]
fn a_tiny_dp_with_a_run_up_gauge_is_refused_before_its_samples_are_allocated() {
    // Used to abort on a 128 GB allocation (dp = 1e-9) or panic with `capacity overflow`
    // (1e-300) while sampling the beach every dp / 4.
    for dp in ["1e-9", "1e-300"] {
        let set = format!("resolution.dp={dp}");
        let e = error_of("validation/solitary_runup/case.yaml", &[&set]);
        assert!(e.starts_with(&format!("--set {set}: {TOO_MANY}")), "{e}");
    }
}

#[test]
fn a_run_up_beach_too_long_for_dp_is_refused_at_the_gauge() {
    // Few particles (1e8), but a beach of 4e9 samples dp / 4 apart: used to abort on a
    // 64 GB allocation.
    let text = "version: 1
dimension: 2
resolution: { dp: 1.0e-7 }
time: { end: 0.5 }
walls:
  - { type: polyline, points: [[0, 0], [100, 5]] }
fluid_regions:
  - { shape: rectangle, min: [0, 0.001], max: [0.001, 0.002] }
gauges:
  - { name: runup, type: runup, wall: 0, level: 0.002 }
";
    assert_eq!(
        error_of_text(text),
        "t.yaml:10:39: gauges[0].wall: expected a beach of at most 2e8 samples dp / 4 apart; \
         walls[0] gives 4.0e9 at dp = 1e-7: is dp right?"
    );
}

#[test]
fn a_dp_that_is_not_a_positive_number_is_refused() {
    let at = |dp: &str| error_of("cases/dam_break_2d.yaml", &[&format!("resolution.dp={dp}")]);
    assert_eq!(
        at("0"),
        "--set resolution.dp=0: resolution.dp: expected a positive number, found 0"
    );
    assert_eq!(
        at("-1e-3"),
        "--set resolution.dp=-1e-3: resolution.dp: expected a positive number, found -0.001"
    );
    for not_finite in [".nan", ".inf", "-.inf"] {
        assert_eq!(
            at(not_finite),
            format!(
                "--set resolution.dp={not_finite}: resolution.dp: the value is not valid YAML: \
                 non-finite float `{not_finite}` rejected by the configured policy"
            )
        );
    }
}

#[test]
fn fluid_regions_outside_the_tank_are_refused_at_the_region() {
    // Used to build, and the run to stop with "4500 fluid particles start outside the
    // tank", naming neither the region nor a line.
    let sets = [
        "resolution.dp=0.005715",
        "fluid_regions[0].max=[0.4, 0.1143]",
    ];
    let e = error_of("cases/dam_break_2d.yaml", &sets);
    let file = repo("cases/dam_break_2d.yaml").display().to_string();
    // The first region's line: the one after `fluid_regions:`.
    let text = std::fs::read_to_string(&file).unwrap();
    let line = 2 + text
        .lines()
        .position(|l| l.starts_with("fluid_regions:"))
        .unwrap();
    assert_eq!(
        e,
        format!(
            "{file}:{line}:5: fluid_regions[0]: 200 of its 1400 particles lie outside the tank \
             walls[0] ([0, 0] to [0.3429, 0.1715], open top), from [0.3457575, 0.0028575] to \
             [0.39719249999999995, 0.11144249999999999]: move the region inside the walls"
        )
    );
}

/// A 2D case with a closed tank `[0, 0]` to `[1, 0.5]` and the fluid region `region`.
fn in_closed_tank(region: &str) -> String {
    format!(
        "version: 1\ndimension: 2\nresolution: {{ dp: 0.01 }}\ntime: {{ end: 0.5 }}\nwalls:\n  \
         - {{ type: tank, min: [0, 0], max: [1, 0.5], open_top: false }}\nfluid_regions:\n  \
         - {{ shape: rectangle, min: [0, 0], max: [0.2, 0.2] }}\n  - {region}\n"
    )
}

#[test]
fn fluid_above_a_closed_tank_is_refused_above_an_open_one_is_not() {
    let above = "{ shape: circle, center: [0.5, 0.6], radius: 0.05 }";
    assert_eq!(
        error_of_text(&in_closed_tank(above)),
        "t.yaml:9:5: fluid_regions[1]: 80 of its 80 particles lie outside the tank walls[0] \
         ([0, 0] to [1, 0.5]), from [0.455, 0.555] to [0.545, 0.645]: move the region inside \
         the walls"
    );
    // A drop above an open tank falls into it.
    let open = in_closed_tank(above).replace("open_top: false", "open_top: true");
    let case = parse_str(&open, "t.yaml", &[]).unwrap();
    assert_eq!(built(&case).unwrap(), 20 * 20 + 80);
}

/// A 2D case whose only fluid is still water in the box `[x0, 0]` to `[x1, 1]` at `level`
/// over the bed `bed_points`, with the walls `walls`.
fn still_water(walls: &str, (x0, x1): (f64, f64), level: f64, bed_points: &str) -> String {
    format!(
        "version: 1\ndimension: 2\nresolution: {{ dp: 0.01 }}\nfluid: {{ depth: 0.3 }}\n\
         time: {{ end: 0.5 }}\nwalls:\n  - {walls}\nfluid_regions:\n  - shape: still_water\n    \
         min: [{x0}, 0]\n    max: [{x1}, 1]\n    level: {level}\n    bed: {{ points: {bed_points} }}\n"
    )
}

#[test]
fn still_water_outside_the_tank_says_so() {
    // Used to be "it contains no lattice point (...); it is smaller than dp or lies between
    // lattice points".
    let tank = "{ type: tank, min: [0, 0], max: [1, 1] }";
    assert_eq!(
        error_of_text(&still_water(tank, (2.0, 3.0), 0.3, "[[0, 0], [1, 0]]")),
        "t.yaml:9:5: fluid_regions[0]: the region yields no particles: its box, [2, 0] to \
         [3, 1], lies outside the tank walls[0], [0, 0] to [1, 1]"
    );
}

#[test]
fn still_water_beyond_its_bed_says_so() {
    let flume = "{ type: polyline, points: [[0, 1], [0, 0], [1, 0]] }";
    assert_eq!(
        error_of_text(&still_water(flume, (2.0, 3.0), 0.3, "[[0, 0], [1, 0]]")),
        "t.yaml:9:5: fluid_regions[0]: the region yields no particles: its box, [2, 0] to \
         [3, 1], spans x from 2 to 3, beyond its bed, which spans x from 0 to 1: the water \
         must lie over its bed"
    );
}

#[test]
fn still_water_below_its_bed_says_so() {
    let flume = "{ type: polyline, points: [[0, 1], [0, 0.5], [1, 0.5]] }";
    assert_eq!(
        error_of_text(&still_water(flume, (0.0, 1.0), 0.3, "[[0, 0.5], [1, 0.5]]")),
        "t.yaml:9:5: fluid_regions[0]: the region yields no particles: the region lies below \
         its bed: the lowest point of the bed under its box, [0, 0] to [1, 1], z = 0.5 at \
         [0.005], is not below the level 0.3 by the clearance dp / 2 = 0.005"
    );
}

#[test]
fn a_bad_viscosity_form_or_combination_is_refused_at_its_key() {
    let base = "version: 1\ndimension: 2\nresolution: { dp: 0.01 }\ntime: { end: 0.5 }\n\
                fluid_regions:\n  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }\n";
    let with = |v: &str| format!("{base}viscosity: {v}\n");
    let e = error_of_text(&with("{ form: monaghan1992 }"));
    assert!(
        e.starts_with("t.yaml:7:20: viscosity.form: unknown variant `monaghan1992`, expected")
            && e.contains("`monaghan_1992`"),
        "{e}"
    );
    let e = error_of_text(&with("{ form: monaghan_1992, alpha: -0.01 }"));
    assert!(e.starts_with("t.yaml:7:42: "), "{e}");
    assert!(e.contains("-0.01"), "{e}");
    // The switches scale alpha; with a quadratic term they are refused, at `beta`.
    let e = error_of_text(&with("{ form: monaghan_1992, beta: 1, balsara: true }"));
    assert!(
        e.starts_with("t.yaml:7:41: viscosity.beta: with `form: monaghan_1992`, Balsara's switch"),
        "{e}"
    );
    let e = error_of_text(&with("{ form: monaghan_1992, beta: 1, variable: {} }"));
    assert!(e.starts_with("t.yaml:7:41: "), "{e}");
}
