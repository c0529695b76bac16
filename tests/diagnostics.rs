//! The conservation diagnostics of a run (`diagnostics.csv` and the `diagnostics` object of
//! `summary.json`) on cases whose answer is known: a tank of water at rest, and a block of
//! water falling freely with a free body beside it.

use std::fs;
use std::path::Path;

use seawall_run::{RunError, RunOptions, RunReport, run_scene};

/// The rows of `dir/diagnostics.csv` as (header, numbers).
fn read(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = fs::read_to_string(dir.join("diagnostics.csv")).expect("diagnostics.csv");
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|f| f.parse().expect(f)).collect())
        .collect();
    (header, rows)
}

/// The column `name` of `rows`.
fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i]).collect()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(dir.join("summary.json")).expect("summary.json"))
        .expect("valid JSON")
}

/// Builds the 2D case `text` and runs it into a new temporary directory, which holds a
/// stale `diagnostics.csv` beforehand; the directory and the run's result.
fn try_run_2d(text: &str) -> (tempfile::TempDir, Result<RunReport, RunError>) {
    let scene = seawall_case::parse_str(text, "case.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("diagnostics.csv"), "stale\n").unwrap();
    let opts = RunOptions {
        quiet: true,
        ..RunOptions::new(dir.path())
    };
    let result = run_scene(&mut scene.clone(), &opts, &mut |_| {});
    (dir, result)
}

/// [`try_run_2d`] for a run that must succeed.
fn run_2d(text: &str) -> tempfile::TempDir {
    let (dir, result) = try_run_2d(text);
    result.unwrap();
    dir
}

/// The largest `|x - x[0]|` of a column.
fn excursion(x: &[f64]) -> f64 {
    x.iter().map(|v| (v - x[0]).abs()).fold(0.0, f64::max)
}

/// 0.4 m x 0.2 m of water in a 0.4 m x 0.3 m tank at dp = 0.01 (800 particles), settled by
/// the default relaxation, then run for 0.06 s (about 340 steps), sampled every 1 ms.
const TANK: &str = "version: 1
dimension: 2
resolution: { dp: 0.01 }
time: { end: 0.06 }
output: { interval: 0.03 }
diagnostics: { interval: 0.001 }
walls:
  - { type: tank, min: [0, 0], max: [0.4, 0.3] }
relaxation: {}
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.4, 0.2] }
";

#[test]
fn a_tank_at_rest_keeps_its_mass_and_its_energy() {
    let dir = run_2d(TANK);
    let (header, rows) = read(dir.path());
    assert_eq!(
        header.join(","),
        "time_s,mass_kg,px_kg_m_per_s,py_kg_m_per_s,lz_kg_m2_per_s,kinetic_j,potential_j,\
         elastic_j,total_j"
    );
    // t = 0, one sample per millisecond, and the last step (0.06 s) if not sampled at it.
    assert!((61..=62).contains(&rows.len()), "{} rows", rows.len());
    let time = column(&header, &rows, "time_s");
    assert_eq!(time[0], 0.0);
    assert!((time[time.len() - 1] - 0.06).abs() < 1e-12);
    // The mass is exactly that of the 800 particles of 0.1 kg (per metre of span), always.
    let mass = column(&header, &rows, "mass_kg");
    assert!(mass.iter().all(|m| *m == mass[0]), "{mass:?}");
    assert!((mass[0] - 80.0).abs() < 1e-9, "{}", mass[0]);
    // Scale: the potential energy of the water above the floor, M g H / 2 = 78.5 J/m.
    let scale = 0.5 * 80.0 * 9.81 * 0.2;
    // After the relaxation the velocities restart from zero and the water settles a little
    // further (its centre of mass sinks by about 0.007 dp over the run): the kinetic
    // energy stays below 5e-4 M g H / 2 (measured: at most 1.42e-4, 0.011 J/m).
    let kinetic = column(&header, &rows, "kinetic_j");
    let worst_kinetic = kinetic.iter().copied().fold(0.0, f64::max);
    // The total energy stays within 1e-3 M g H / 2 of its start: of the potential energy
    // the settling releases (0.054 J/m), a fifth goes into kinetic and a quarter into
    // elastic energy, and the viscosity and the repulsive walls (whose energy the total
    // leaves out) take the rest (measured: at most 3.6e-4, 0.028 J/m).
    let total = column(&header, &rows, "total_j");
    let drift = excursion(&total);
    eprintln!(
        "tank at rest: kinetic energy <= {:.2e}, |total energy drift| <= {:.2e} of M g H / 2",
        worst_kinetic / scale,
        drift / scale
    );
    assert!(worst_kinetic <= 5e-4 * scale, "{worst_kinetic} J/m");
    assert!(drift <= 1e-3 * scale, "{drift} J/m");

    // summary.json: the first and last rows and their difference.
    let s = summary(dir.path());
    let d = &s["diagnostics"];
    assert_eq!(d["file"], "diagnostics.csv");
    assert_eq!(d["per_metre_of_span"], true);
    assert_eq!(d["samples"], rows.len());
    let last = rows.len() - 1;
    assert_eq!(d["initial"]["total_j"].as_f64(), Some(total[0]));
    assert_eq!(d["final"]["total_j"].as_f64(), Some(total[last]));
    assert_eq!(d["drift"]["total_j"].as_f64(), Some(total[last] - total[0]));
    assert_eq!(d["drift"]["mass_kg"].as_f64(), Some(0.0));
    assert!(d["drift"].get("time_s").is_none());
    // The reference: the energy above the lowest particle, about M g (H - dp) / 2 once
    // settled (the walls hold the water about 0.87 dp off the floor).
    let reference = d["reference_energy_j"].as_f64().unwrap();
    assert!(
        (reference - 0.5 * 80.0 * 9.81 * 0.19).abs() < 0.05 * scale,
        "{reference}"
    );
    let relative = d["relative_energy_drift"].as_f64().unwrap();
    assert_eq!(relative, (total[last] - total[0]) / reference);
}

/// A 0.2 m x 0.1 m block of water at dp = 0.01 (200 particles) falling freely, its halves
/// pulled apart at 0.1 m/s each (the left half moves to -x, the right to +x, symmetrically
/// about x = 0), without viscosity, for 0.1 s; a free disc of density 500 falls 0.2 m
/// beside it, out of reach of the fluid. Nothing dissipates: the tension at the seam stops
/// the halves and sound waves ring through the block, trading kinetic for elastic energy.
fn free_fall(cfl: f64) -> String {
    format!(
        "version: 1
dimension: 2
resolution: {{ dp: 0.01 }}
viscosity: {{ alpha: 0 }}
density_diffusion: {{ method: none }}
time: {{ end: 0.1, cfl: {cfl} }}
output: {{ interval: 0.05 }}
diagnostics: {{ interval: 0.002 }}
bodies:
  - {{ name: disc, shape: ball, radius: 0.02, position: [0.3, 0.05], density: 500 }}
fluid_regions:
  - {{ shape: rectangle, min: [-0.1, 0], max: [0, 0.1], velocity: [-0.1, 0] }}
  - {{ shape: rectangle, min: [0, 0], max: [0.1, 0.1], velocity: [0.1, 0] }}
"
    )
}

/// The largest `|total - total(0)|` over the run of [`free_fall`] at `cfl`, relative to the
/// reference energy of the summary; and the directory.
fn free_fall_drift(cfl: f64) -> (f64, tempfile::TempDir) {
    let dir = run_2d(&free_fall(cfl));
    let (header, rows) = read(dir.path());
    let total = column(&header, &rows, "total_j");
    let reference = summary(dir.path())["diagnostics"]["reference_energy_j"]
        .as_f64()
        .unwrap();
    (excursion(&total) / reference, dir)
}

#[test]
fn a_free_falling_block_conserves_its_energy_and_gains_momentum_m_g_t() {
    let (drift, dir) = free_fall_drift(0.1);
    let (header, rows) = read(dir.path());
    for body_column in [
        "body_px_kg_m_per_s",
        "body_py_kg_m_per_s",
        "body_lz_kg_m2_per_s",
        "body_kinetic_j",
        "body_potential_j",
    ] {
        assert!(header.iter().any(|h| h == body_column), "{header:?}");
    }
    let col = |name: &str| column(&header, &rows, name);
    let (time, mass) = (col("time_s"), col("mass_kg")[0]);
    assert!((mass - 20.0).abs() < 1e-12, "{mass}");
    let g = 9.81;
    // Momentum: gravity alone changes it, p_y(t) = p_y(0) - M g t, for the fluid and the
    // disc alike, to round-off; p_x stays 0 and so does L_z (the pull is symmetric about
    // x = 0, and gravity has no moment about the origin on a block centred on x = 0).
    let (px, py, lz) = (
        col("px_kg_m_per_s"),
        col("py_kg_m_per_s"),
        col("lz_kg_m2_per_s"),
    );
    let body_py = col("body_py_kg_m_per_s");
    for (k, t) in time.iter().enumerate() {
        let fall = mass * g * t;
        assert!(
            (py[k] - (py[0] - fall)).abs() <= 1e-9 * (fall + 1.0),
            "t = {t}: p_y {}",
            py[k]
        );
        assert!(px[k].abs() <= 1e-9 * mass, "t = {t}: p_x {}", px[k]);
        assert!(lz[k].abs() <= 1e-9 * mass * 0.1, "t = {t}: L_z {}", lz[k]);
        // The disc's momentum grows linearly in time, exactly as the last row's.
        let last = rows.len() - 1;
        let linear = body_py[last] * t / time[last];
        assert!(
            (body_py[k] - linear).abs() <= 1e-12 * body_py[last].abs(),
            "t = {t}: disc p_y {} against {linear}",
            body_py[k]
        );
    }
    // ... at the rate M g of the disc's mass, pi r^2 500 kg/m^3 (per metre of span).
    let disc_mass = 500.0 * std::f64::consts::PI * 0.02 * 0.02;
    let rate = -body_py[rows.len() - 1] / time[rows.len() - 1];
    assert!(
        (rate - disc_mass * g).abs() <= 1e-3 * disc_mass * g,
        "disc dp/dt {rate} against M g {}",
        disc_mass * g
    );
    // Energy: kinetic + potential + elastic (+ the disc's) is what the semi-discrete SPH
    // equations conserve exactly here (no viscosity), so what drifts is the time
    // integration's error. The leapfrog is second order, so at a fixed end time that error
    // falls at least as dt^2; it grows steadily through the run, and measured it falls as
    // dt^3 (relative to the reference energy, about M g 0.045 m = 8.9 J/m: 2.7e-2, 3.3e-4,
    // 3.5e-5 and 4.3e-6 at cfl 0.4, 0.2, 0.1 and 0.05). Bound at cfl 0.1: 1e-4.
    let (kinetic, elastic) = (col("kinetic_j"), col("elastic_j"));
    let potential = col("potential_j");
    let mechanical: Vec<f64> = (0..rows.len()).map(|k| kinetic[k] + potential[k]).collect();
    let reference = summary(dir.path())["diagnostics"]["reference_energy_j"]
        .as_f64()
        .unwrap();
    let without_elastic = excursion(&mechanical) / reference;
    let (drift_fine, _) = free_fall_drift(0.05);
    eprintln!(
        "free fall: |energy drift| <= {drift:.2e} of the reference energy at cfl 0.1, \
         {drift_fine:.2e} at cfl 0.05 (ratio {:.2}); kinetic + potential alone varies by \
         {without_elastic:.2e}, the elastic energy reaches {:.2e} J/m",
        drift / drift_fine,
        elastic.iter().copied().fold(0.0, f64::max)
    );
    assert!(drift <= 1e-4, "{drift}");
    // The elastic energy is what balances the books: without it, the fluid's kinetic and
    // potential energy alone vary twenty times more than the total (measured: 74 times;
    // the elastic energy reaches 0.02 J/m).
    assert!(
        without_elastic >= 20.0 * drift,
        "{without_elastic} against {drift}"
    );
    // Halving the step divides the drift by at least 3 (4 for a second-order error, 8
    // measured): an error of the time step that vanishes with it, not a missing term.
    let ratio = drift / drift_fine;
    assert!(ratio >= 3.0, "drift ratio {ratio}");
}

#[test]
fn a_new_run_that_fails_early_leaves_no_stale_diagnostics() {
    // A density band so tight that the first step of the relaxation stops the run, before
    // the first row: the stale file is gone, not left beside the new summary.
    let text = format!("{TANK}limits: {{ density_band: 1.0001 }}\n");
    let (dir, result) = try_run_2d(&text);
    assert!(result.is_err());
    if let Ok(text) = fs::read_to_string(dir.path().join("diagnostics.csv")) {
        assert!(text.starts_with("time_s,mass_kg,"), "{text}");
    }
}

/// A disc of water of radius 0.1 m in rigid rotation at 1 rad/s (v = omega z x r), with no
/// gravity and no walls, and loops of particles at radii 0.05 and 0.08 m.
const ROTATING_PATCH: &str = "version: 1
dimension: 2
resolution: { dp: 0.005 }
fluid: { c0: 2.0 }
gravity: [0.0, 0.0]
time: { end: 0.5 }
output: { interval: 0.5 }
diagnostics:
  interval: 0.05
  circulation:
    - { center: [0.0, 0.0], radius: 0.05 }
    - { center: [0.0, 0.0], radius: 0.08 }
fluid_regions:
  - shape: circle
    center: [0.0, 0.0]
    radius: 0.1
    velocity: { v0: [0.0, 0.0], gradient: [[0.0, -1.0], [1.0, 0.0]] }
";

#[test]
fn the_circulation_of_a_rotating_patch_starts_at_2_omega_pi_r2_and_is_kept() {
    let dir = run_2d(ROTATING_PATCH);
    let (header, rows) = read(dir.path());
    for (k, r) in [0.05_f64, 0.08].iter().enumerate() {
        let c = column(&header, &rows, &format!("circulation_{k}_m2_per_s"));
        let exact = 2.0 * std::f64::consts::PI * r * r;
        let start = (c[0] - exact) / exact;
        let drift = excursion(&c) / c[0];
        eprintln!(
            "loop r = {r} m: C(0) {:.6e} (circle {exact:.6e}, {:+.2} %), largest change {:.3} %",
            c[0],
            100.0 * start,
            100.0 * drift
        );
        // The loop is a ring of lattice points within dp/2 of the circle: its polygon's
        // area differs from the circle's by the ring's raggedness, under 5 %.
        assert!(
            start.abs() < 0.05,
            "loop {k}: C(0) off by {:.2} %",
            100.0 * start
        );
        // Kelvin: an inviscid flow keeps it; the artificial viscosity (alpha = 0.1) may
        // change it by little over a twelfth of a turn.
        assert!(drift < 0.01, "loop {k}: changes by {:.3} %", 100.0 * drift);
    }
}

#[test]
fn a_circulation_loop_with_too_few_particles_is_refused_naming_it() {
    let text = ROTATING_PATCH.replace("radius: 0.08 }", "radius: 0.5 }");
    let (_dir, result) = try_run_2d(&text);
    let err = result.expect_err("refused").to_string();
    assert!(
        err.contains("diagnostics.circulation[1]") && err.contains("0 fluid particles"),
        "{err}"
    );
}
