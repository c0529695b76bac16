//! Building a [`Scene`]: the particle fill ([`crate::fill`]) and the values that depend on
//! it. Geometry and bookkeeping only, no physics.

use seawall_boundary::repulsive::monaghan_kos_scale;
use seawall_boundary::{BodySpec, BoundaryMethod, BoundaryParams, Sponge, WallSpec};
use seawall_fluid::FluidParams;

use crate::defaults;
use crate::display::num;
use crate::error::CaseError;
use crate::fill::{column_depths, fill};
use crate::schema::OutputField;
use crate::settings::{CheckpointPolicy, GaugeSetting, GaugeSettings, Settings, Sound};

/// A damped settling phase before t = 0: the fluid is run for `duration` with `gates` added
/// to the walls and every velocity multiplied by `exp(-dt / damping_time)` each step, so that
/// it starts at rest in equilibrium with its walls.
#[derive(Clone, Debug, PartialEq)]
pub struct Relaxation {
    /// Length of the phase \[s\].
    pub duration: f64,
    /// Velocity damping time \[s\]: `v *= exp(-dt / damping_time)` each step.
    pub damping_time: f64,
    /// Walls present only during the phase (removed at t = 0).
    pub gates: Vec<WallSpec>,
    /// Whether the gates push with the Monaghan & Kos force on both sides
    /// (`gate_force: monaghan_kos`) rather than act as the case's walls do.
    pub repulsive_gates: bool,
}

/// A gauge of a run: sampled at `t = 0` and then at the first step at or after each
/// multiple of `interval`, independently of the frames; the run writes its samples to
/// `gauges/<name>.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct Gauge<const D: usize> {
    /// Name (the file stem of its CSV).
    pub name: String,
    /// Time between samples \[s\].
    pub interval: f64,
    /// What it measures, and where.
    pub kind: GaugeKind<D>,
}

/// What a [`Gauge`] measures.
#[derive(Clone, Debug, PartialEq)]
pub enum GaugeKind<const D: usize> {
    /// The free-surface elevation \[m\] on the vertical line through `column` (its last,
    /// vertical coordinate is 0 and unused), found by `seawall_fluid::probes::
    /// surface_elevation` sampling from `z_range.0` to `z_range.1` (the bottom and top of
    /// the domain, see [`Scene::gauges`]) every `dz` (`dp / 4`,
    /// [`defaults::GAUGE_DZ_PER_DP`]).
    Elevation {
        /// A point of the vertical line.
        column: [f64; D],
        /// Lowest and highest elevation sampled \[m\].
        z_range: (f64, f64),
        /// Sampling step along the line \[m\].
        dz: f64,
    },
    /// The pressure \[Pa\] at `point`, by `seawall_fluid::probes::pressure_at`; none where
    /// the fluid fraction is below `min_fraction`.
    Pressure {
        /// Where \[m\].
        point: [f64; D],
        /// Smallest fluid fraction of a wet point.
        min_fraction: f64,
    },
    /// The mean pressure \[Pa\] over a wall panel, by `seawall_fluid::probes::
    /// panel_pressure` at the `panel_points` of these fields: the segment (2D) or disc (3D)
    /// of diameter `width` at `centre` across `normal`, read `offset` into the fluid at
    /// points every `spacing` (dp/4, [`defaults::GAUGE_PANEL_SPACING_PER_DP`]) or closer; a
    /// dry point counts as zero pressure, and the panel is dry (none) if all are.
    Panel {
        /// The panel's centre, on the wall \[m\].
        centre: [f64; D],
        /// The wall's unit normal, into the fluid.
        normal: [f64; D],
        /// Length (2D) or diameter (3D) \[m\].
        width: f64,
        /// Distance from the wall into the fluid where the pressure is read \[m\].
        offset: f64,
        /// Largest distance between the points read \[m\].
        spacing: f64,
        /// Smallest fluid fraction of a wet point.
        min_fraction: f64,
    },
    /// The surge front (2D): the largest `x` of the fluid particles within `2h` of the
    /// floor, the lowest particle of the initial fill minus `dp/2`.
    Front,
    /// The shoreline on a beach (2D). `samples` lie along the beach polyline, in order,
    /// `dp/4` apart ([`defaults::RUNUP_SAMPLE_PER_DP`]); a sample is wet when a fluid
    /// particle lies within the kernel support `2h` of it, the range of the wall force (the
    /// repulsive wall holds the fluid 1 to 2 `dp` off it). On a beach of slope `s` this reads the shoreline at most `2h s` too
    /// high (0.007 d at d / dp = 20 on the 1:19.85 beach). The
    /// shoreline is the highest wet sample of a run of consecutive wet samples that reaches
    /// below `level`, so that spray and droplets left on the beach do not count; the gauge
    /// writes its elevation, the run-up (elevation minus `level`, negative in run-down), the
    /// highest wet sample of all (fluid come apart from the water on the beach included)
    /// and the largest run-up so far.
    Runup {
        /// Points along the beach \[m\].
        samples: Vec<[f64; 2]>,
        /// Still-water level \[m\].
        level: f64,
    },
    /// The fluid force \[N\] (per metre of depth in 2D) on the body `body` (its index in
    /// `bodies:`), the reaction to the boundary force it exerts on the fluid, at the last
    /// force evaluation.
    Force {
        /// Index of the body.
        body: usize,
    },
}

/// Everything a run needs, in SI units, with every default resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene<const D: usize> {
    /// Case name (used for the run directory).
    pub name: String,
    /// Fluid and integrator settings; `h = h_factor * dp`, `c0` resolved.
    pub params: FluidParams<D>,
    /// Initial particle positions \[m\], regions in order, each in lexicographic lattice order.
    pub positions: Vec<[f64; D]>,
    /// Initial particle velocities \[m/s\], one per position.
    pub velocities: Vec<[f64; D]>,
    /// The depth \[m\] of each position below the free surface of its fluid column, along
    /// gravity (`crate::fill::column_depths`): the fluid starts at the hydrostatic pressure
    /// of this depth. Of the fill, before bodies are carved out of it, so that the water
    /// under a floating body carries its weight.
    pub depths: Vec<f64>,
    /// Mass of every particle \[kg\]: `rho0 * dp^D`.
    pub mass: f64,
    /// Static walls.
    pub walls: Vec<WallSpec>,
    /// Rigid bodies.
    pub bodies: Vec<BodySpec>,
    /// Boundary force settings, `K` resolved.
    pub boundary: BoundaryParams,
    /// End time \[s\].
    pub end_time: f64,
    /// Time between output frames \[s\].
    pub output_interval: f64,
    /// Per-particle fields to write.
    pub output_fields: Vec<OutputField>,
    /// The depth `H` \[m\] used for `c0` and `K`.
    pub depth: f64,
    /// The settling phase before t = 0, if the case has a `relaxation:` section.
    pub relaxation: Option<Relaxation>,
    /// When the run writes its checkpoint (`checkpoint:`, or its defaults).
    pub checkpoint: CheckpointPolicy,
    /// The gauges, in the case's order. Their positions lie in the domain, the bounding box
    /// of the walls and the fluid regions (checked with the case).
    pub gauges: Vec<Gauge<D>>,
    /// The damping zone, if the case has a `sponge:` section.
    pub sponge: Option<Sponge>,
    /// Time between samples of the conservation diagnostics (`diagnostics.csv`) \[s\]:
    /// sampled at `t = 0`, at the first step at or after each multiple of it, and at the
    /// last step.
    pub diagnostics_interval: f64,
    /// The circles (centre, radius) that mark the loops of particles whose circulation
    /// ([Monaghan 2002, eq. 28]) the diagnostics sample (2D).
    pub circulation_loops: Vec<([f64; 2], f64)>,
    /// Every default (or derived value) the case relied on, as `(field, value)`, for
    /// `seawall check`: `("fluid.gamma", "7")`.
    pub defaults_applied: Vec<(String, String)>,
}

/// `n` acoustic crossings of the depth, as a rule: `10 depth / c0`, `depth / c0`.
fn crossings(n: f64) -> String {
    if n == 1.0 {
        "depth / c0".to_owned()
    } else {
        format!("{n} depth / c0")
    }
}

/// Builds the scene of checked settings `s` in `D` dimensions.
pub(crate) fn build<const D: usize>(
    s: &Settings,
    file: &str,
    max_points: f64,
) -> Result<Scene<D>, CaseError> {
    if D != s.dimension {
        return Err(s.dimension_place.err(
            file,
            format!(
                "the case has dimension {}; it cannot be built as a {D}D scene",
                s.dimension
            ),
        ));
    }
    let mut defaults_applied = s.defaults.clone();
    let (positions, velocities) = fill::<D>(&s.regions, &s.walls, s.fluid.dp, file, max_points)?;
    let down: [f64; D] = std::array::from_fn(|a| s.fluid.gravity.get(a).copied().unwrap_or(0.0));
    let depths = column_depths(&positions, s.fluid.dp, &down);

    let depth = match s.fluid.depth {
        Some(h) => h,
        None => {
            let (lo, hi) =
                positions
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        let z = p.last().copied().unwrap_or(0.0);
                        (lo.min(z), hi.max(z))
                    });
            let h = defaults::depth(lo, hi, s.fluid.dp);
            defaults_applied.push((
                "fluid.depth".into(),
                format!("{} (vertical extent of the initial fluid)", num(h)),
            ));
            h
        }
    };
    let g_abs = s.fluid.g_abs();
    let c0 = match s.fluid.sound {
        Sound::Given(c0) => c0,
        Sound::Coef(coef) => {
            let c0 = defaults::sound_speed(coef, g_abs, depth);
            defaults_applied.push((
                "fluid.c0".into(),
                format!("{} (coef_sound * sqrt(|g| * depth))", num(c0)),
            ));
            c0
        }
    };
    // `boundary.k` is the force scale of the case's repulsive walls: Monaghan & Kajtar's K,
    // or the Monaghan & Kos force's scale (their 0.01 c0^2 when auto).
    let kos = s.boundary.method == BoundaryMethod::MonaghanKos;
    let kos_scale = match s.boundary.k {
        Some(k) if kos => k,
        _ => monaghan_kos_scale(c0),
    };
    let k = s
        .boundary
        .k
        .unwrap_or_else(|| defaults::boundary_k(g_abs, depth, c0));
    if s.boundary.k.is_none() {
        let recorded = if kos {
            format!("{} (auto: 0.01 c0^2, Monaghan & Kos 1999)", num(kos_scale))
        } else if g_abs > 0.0 {
            format!("{} (auto: |g| * depth)", num(k))
        } else {
            format!("{} (auto: c0^2 / 100)", num(k))
        };
        defaults_applied.push(("boundary.k".into(), recorded));
    }
    let relaxation = s.relaxation.as_ref().map(|r| {
        let duration = r.duration.unwrap_or_else(|| {
            let t = defaults::relaxation_duration(depth, c0);
            defaults_applied.push((
                "relaxation.duration".into(),
                format!("{} ({})", num(t), crossings(defaults::RELAXATION_CROSSINGS)),
            ));
            t
        });
        let damping_time = r.damping_time.unwrap_or_else(|| {
            let t = defaults::relaxation_damping_time(depth, c0);
            defaults_applied.push((
                "relaxation.damping_time".into(),
                format!(
                    "{} ({})",
                    num(t),
                    crossings(defaults::RELAXATION_DAMPING_CROSSINGS)
                ),
            ));
            t
        });
        Relaxation {
            duration,
            damping_time,
            gates: r.gates.clone(),
            repulsive_gates: r.repulsive_gates,
        }
    });
    let params = s.fluid.params::<D>(c0, &s.time, &s.limits);
    Ok(Scene {
        name: s.name.clone(),
        params,
        mass: s.fluid.rho0 * s.fluid.dp.powi(D as i32),
        positions,
        velocities,
        depths,
        walls: s.walls.clone(),
        bodies: s.bodies.clone(),
        boundary: BoundaryParams {
            method: s.boundary.method,
            spacing_ratio: s.boundary.spacing_ratio,
            k,
            kos_scale,
            stop_on_penetration: s.limits.stop_on_penetration,
            wall_viscosity: s.boundary.wall_viscosity,
        },
        end_time: s.time.end,
        output_interval: s.output.interval,
        output_fields: s.output.fields.clone(),
        depth,
        relaxation,
        checkpoint: s.checkpoint,
        gauges: s.gauges.iter().map(gauge).collect(),
        sponge: s.sponge,
        diagnostics_interval: s.diagnostics.interval,
        circulation_loops: s.diagnostics.circulation_loops.clone(),
        defaults_applied,
    })
}

/// The dimension-agnostic gauge `g` in `D` dimensions (its vectors have `D` entries).
fn gauge<const D: usize>(g: &GaugeSettings) -> Gauge<D> {
    let array = |v: &[f64]| std::array::from_fn(|a| v.get(a).copied().unwrap_or(0.0));
    Gauge {
        name: g.name.clone(),
        interval: g.interval,
        kind: match &g.kind {
            GaugeSetting::Elevation {
                column,
                z_range,
                dz,
            } => GaugeKind::Elevation {
                column: array(column),
                z_range: *z_range,
                dz: *dz,
            },
            GaugeSetting::Pressure {
                point,
                min_fraction,
            } => GaugeKind::Pressure {
                point: array(point),
                min_fraction: *min_fraction,
            },
            GaugeSetting::Panel {
                centre,
                normal,
                width,
                offset,
                spacing,
                min_fraction,
            } => GaugeKind::Panel {
                centre: array(centre),
                normal: array(normal),
                width: *width,
                offset: *offset,
                spacing: *spacing,
                min_fraction: *min_fraction,
            },
            GaugeSetting::Front => GaugeKind::Front,
            GaugeSetting::Runup { samples, level } => GaugeKind::Runup {
                samples: samples.clone(),
                level: *level,
            },
            GaugeSetting::Force { body } => GaugeKind::Force { body: *body },
        },
    }
}
