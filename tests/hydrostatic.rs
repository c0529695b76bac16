//! The still tank with default settings starts in hydrostatic equilibrium and stays there
//! for 100 acoustic periods H/c0: per-particle pressure, a mid-depth gauge, the largest
//! speed and the free surface against hydrostatics, as the stability study's rest check
//! measures them (`seawall-validate`, `stability/rest.rs`), with each wall model, with and
//! without delta-SPH, in 2D and 3D.

use seawall_fluid::eos::tait_pressure;
use seawall_fluid::probes::Snapshot;
use seawall_fluid::{Simulation, Vector};
use seawall_run::{RunOptions, run_scene};

/// A tank `width` wide (and deep, in 3D) holding water `depth` deep at spacing `dp`, with
/// default settings but the end time, 100 H/c0 with the default c0 = 10 sqrt(g H).
fn still_tank(dimension: usize, width: f64, depth: f64, dp: f64) -> String {
    let end = 100.0 * depth / (10.0 * (9.81 * depth).sqrt());
    let (lo, tank, water) = if dimension == 2 {
        (
            "[0, 0]".to_owned(),
            format!("[{width}, {}]", 1.5 * depth),
            format!("[{width}, {depth}]"),
        )
    } else {
        (
            "[0, 0, 0]".to_owned(),
            format!("[{width}, {width}, {}]", 1.5 * depth),
            format!("[{width}, {width}, {depth}]"),
        )
    };
    let g = if dimension == 2 {
        "[0, -9.81]"
    } else {
        "[0, 0, -9.81]"
    };
    format!(
        "version: 1\nname: still_tank\ndimension: {dimension}\nresolution: {{ dp: {dp} }}\n\
         gravity: {g}\ntime: {{ end: {end} }}\noutput: {{ interval: {end} }}\n\
         walls:\n  - {{ type: tank, min: {lo}, max: {tank}, open_top: true }}\n\
         fluid_regions:\n  - {{ shape: rectangle, min: {lo}, max: {water} }}\n"
    )
    .replace(
        "rectangle",
        if dimension == 2 { "rectangle" } else { "box" },
    )
}

/// What the still tank measures after 100 H/c0, each over its scale.
#[derive(Debug, Clone, Copy)]
struct Figures {
    /// RMS over the particles deeper than H/4 of `p - rho0 g (eta - z)`, over `rho0 g H`.
    particle_rms: f64,
    /// The pressure at mid-depth in the middle of the tank against `rho0 g (eta - z)`.
    gauge: f64,
    /// The largest speed over `sqrt(g H)`.
    speed: f64,
    /// The free surface in the middle of the tank less its start, over `dp`.
    surface: f64,
}

/// The figures of `sim`, for water `depth` deep with its surface at `level` and the tank's
/// middle at `mid`.
fn figures<const D: usize>(sim: &Simulation<D>, level: f64, depth: f64, mid: f64) -> Figures {
    let p = &sim.params;
    let g = p.gravity[D - 1].abs();
    let snap = Snapshot::of(sim);
    let mut column = Vector::<D>::from_element(mid);
    column[D - 1] = 0.0;
    let eta = snap
        .surface_elevation(&column, (0.0, 1.5 * depth), 0.25 * p.dp)
        .unwrap_or(0.0);
    let hydro = |z: f64| p.rho0 * g * (eta - z);
    let mut gauge_at = column;
    gauge_at[D - 1] = level - 0.5 * depth;
    let gauge = snap.pressure_at(&gauge_at, 0.5).unwrap_or(0.0);
    let (mut sum, mut n) = (0.0, 0usize);
    for (x, rho) in sim.particles.x.iter().zip(&sim.particles.rho) {
        let z = x[D - 1];
        if level - z > 0.25 * depth {
            let dp_ = tait_pressure(*rho, p.rho0, p.c0, p.gamma) - hydro(z);
            sum += dp_ * dp_;
            n += 1;
        }
    }
    let speed = sim.particles.v.iter().map(|v| v.norm()).fold(0.0, f64::max);
    Figures {
        particle_rms: (sum / n as f64).sqrt() / (p.rho0 * g * depth),
        gauge: (gauge - hydro(gauge_at[D - 1])) / hydro(gauge_at[D - 1]),
        speed: speed / (g * depth).sqrt(),
        surface: (eta - level) / p.dp,
    }
}

/// `run_2d` and `run_3d`: the still tank of `text` with `sets`, run to its end, and its
/// figures there.
macro_rules! run_in {
    ($name:ident, $d:literal) => {
        fn $name(text: &str, sets: &[&str], width: f64, depth: f64) -> Result<Figures, String> {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            let case = seawall_case::parse_str(text, "still_tank.yaml", &sets)
                .unwrap_or_else(|e| panic!("{e}"));
            let mut scene = case.build::<$d>().unwrap_or_else(|e| panic!("{e}"));
            let end = scene.end_time;
            let out = tempfile::tempdir().unwrap();
            let opts = RunOptions {
                quiet: true,
                ..RunOptions::new(out.path())
            };
            let mut last = None;
            run_scene(&mut scene, &opts, &mut |sim| {
                if sim.time >= end - 1e-9 {
                    last = Some(figures(sim, depth, depth, 0.5 * width));
                }
            })
            .map_err(|e| e.to_string())?;
            last.ok_or_else(|| "the run ended early".to_owned())
        }
    };
}
run_in!(run_2d, 2);
run_in!(run_3d, 3);

/// The wall models (`boundary.method`) and delta-SPH off and on (the default).
const WALLS: [&str; 3] = ["monaghan_kajtar", "monaghan_kos", "adami"];
const DIFFUSION: [&str; 2] = ["density_diffusion.method=none", ""];

/// The table of every configuration (`cargo test --release -p seawall-tests --test
/// workspace hydrostatic -- --ignored --nocapture`).
#[test]
#[ignore = "the full table, several minutes"]
fn still_tank_table() {
    let cases = [
        (2, still_tank(2, 1.0, 0.5, 0.025), 1.0, 0.5),
        (3, still_tank(3, 0.2, 0.1, 0.01), 0.2, 0.1),
    ];
    println!("dim | walls | delta-SPH | p rms (deep) | gauge | max speed | surface/dp");
    for (dim, text, width, depth) in &cases {
        for walls in WALLS {
            for diffusion in DIFFUSION {
                let method = format!("boundary.method={walls}");
                let mut sets = vec![method.as_str()];
                if !diffusion.is_empty() {
                    sets.push(diffusion);
                }
                let f = if *dim == 2 {
                    run_2d(text, &sets, *width, *depth)
                } else {
                    run_3d(text, &sets, *width, *depth)
                };
                let delta = if diffusion.is_empty() {
                    "fourtakas"
                } else {
                    "off"
                };
                match f {
                    Ok(f) => println!(
                        "{dim}D | {walls} | {delta} | {:.4} | {:+.4} | {:.4} | {:+.3}",
                        f.particle_rms, f.gauge, f.speed, f.surface
                    ),
                    Err(e) => println!("{dim}D | {walls} | {delta} | {e}"),
                }
            }
        }
    }
}

/// The 2D still tank of the table: 1 m wide, 0.5 m deep, H/dp = 20.
fn tank_2d() -> String {
    still_tank(2, 1.0, 0.5, 0.025)
}

#[test]
fn the_still_tank_starts_at_the_hydrostatic_pressure_below_its_surface() {
    let case = seawall_case::parse_str(&tank_2d(), "still_tank.yaml", &[]).unwrap();
    let scene = case.build::<2>().unwrap();
    let particles = seawall_run::assemble::particles_of(&scene);
    let p = &scene.params;
    for (x, rho) in particles.x.iter().zip(&particles.rho) {
        let want = p.rho0 * 9.81 * (0.5 - x[1]);
        let got = tait_pressure(*rho, p.rho0, p.c0, p.gamma);
        assert!(
            (got - want).abs() <= 1e-9 * p.rho0 * 9.81 * 0.5,
            "{x:?}: {got} {want}"
        );
    }
}

/// With the default settings (`adami` walls, Fourtakas delta-SPH), and without the delta-SPH.
#[test]
fn the_still_tank_with_the_default_settings_stays_hydrostatic_for_100_acoustic_periods() {
    for diffusion in DIFFUSION {
        let sets: Vec<&str> = [diffusion].into_iter().filter(|s| !s.is_empty()).collect();
        let f = run_2d(&tank_2d(), &sets, 1.0, 0.5).unwrap();
        assert!(f.particle_rms < 0.01, "{sets:?}: {f:?}");
        assert!(f.gauge.abs() < 0.005, "{sets:?}: {f:?}");
        assert!(f.speed < 0.005, "{sets:?}: {f:?}");
        assert!(f.surface.abs() < 0.1, "{sets:?}: {f:?}");
    }
}

/// The repulsive walls hold the tank to the end but miss the targets: the fill's first row,
/// dp/2 off the floor, is closer than the walls' equilibrium stand-off, so the water is lifted
/// about a dp and rings (docs/method.md, "Initial state").
#[test]
fn the_still_tank_with_repulsive_walls_runs_to_the_end() {
    for walls in [
        "boundary.method=monaghan_kajtar",
        "boundary.method=monaghan_kos",
    ] {
        run_2d(&tank_2d(), &[walls], 1.0, 0.5).unwrap();
    }
}
