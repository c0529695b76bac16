//! Gauges on an analytic case: a 2D tank at rest, where the free surface stands at the
//! still level and the pressure is hydrostatic.

use std::fs;
use std::path::Path;

use seawall_run::{RunOptions, RunReport, run_scene};

/// 0.4 m x 0.2 m of water in a 0.4 m x 0.3 m tank at dp = 0.01 (800 particles), with the
/// default settings (Adami walls, delta-SPH, the hydrostatic start), run for 0.06 s (about
/// 340 steps) with gauges every 1 ms: the surface at mid-tank, the pressure at mid-depth and
/// on the floor, and the mean pressure over a 2 dp panel on the side wall at mid-depth, read
/// at the default dp/2 into the fluid and at 3 dp.
const TANK: &str = "version: 1
name: tank_at_rest
dimension: 2
resolution: { dp: 0.01 }
time: { end: 0.06 }
output: { interval: 0.03 }
walls:
  - { type: tank, min: [0, 0], max: [0.4, 0.3] }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.4, 0.2] }
gauges:
  - { name: eta, type: elevation, x: 0.2, interval: 0.001 }
  - { name: p_mid, type: pressure, point: [0.2, 0.1], min_fraction: 0.5, interval: 0.001 }
  - { name: p_floor, type: pressure, point: [0.2, 0.0], interval: 0.001 }
  - { name: p_panel, type: panel, point: [0.4, 0.1], width: 0.02, normal: [-1, 0], interval: 0.001 }
  - { name: p_panel_3dp, type: panel, point: [0.4, 0.1], width: 0.02, normal: [-1, 0], offset: 0.03,
      interval: 0.001 }
";
const H: f64 = 0.2;
const DP: f64 = 0.01;
const RHO_G: f64 = 1000.0 * 9.81;

/// The rows of `dir/gauges/<name>.csv` after checking its header: (time, value or empty).
fn read(dir: &Path, name: &str, header: &str) -> Vec<(f64, Option<f64>)> {
    let text = fs::read_to_string(dir.join("gauges").join(format!("{name}.csv"))).unwrap();
    assert!(!text.to_lowercase().contains("nan"), "{name}: {text}");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(header));
    lines
        .map(|l| {
            let (t, v) = l.split_once(',').expect("two fields");
            (
                t.parse().unwrap(),
                (!v.is_empty()).then(|| v.parse().unwrap()),
            )
        })
        .collect()
}

/// Builds the 2D case `text` (named `name`) and runs it into a temporary directory, which
/// holds the CSV of a gauge of an earlier run (`gauges/old.csv`) beforehand.
fn run_2d(text: &str, name: &str) -> (tempfile::TempDir, RunReport) {
    let scene = seawall_case::parse_str(text, name, &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir_all(dir.path().join("gauges")).unwrap();
    fs::write(
        dir.path().join("gauges").join("old.csv"),
        "time_s,eta_m\n0,1\n",
    )
    .unwrap();
    let opts = RunOptions {
        quiet: true,
        ..RunOptions::new(dir.path())
    };
    let report = run_scene(&mut scene.clone(), &opts, &mut |_| {}).unwrap();
    assert!(
        !dir.path().join("gauges").join("old.csv").exists(),
        "a new run leaves an earlier run's gauge file behind"
    );
    (dir, report)
}

/// The default wall particles of Adami et al. (2012) take the fluid's pressure: the water
/// keeps the fill's place, so the surface stays at the still level, and the gauges at the
/// walls read hydrostatic pressure. Measured (`-- --nocapture`): surface within 0.002 dp,
/// mid-depth 0.43 %, floor 3.22 %, side panel 0.39 % (3 dp in: 0.37 %) of rho g H.
#[test]
fn a_tank_at_rest_reads_the_still_level_and_hydrostatic_pressure() {
    let e = tank_at_rest(TANK);
    // The surface: within a tenth of dp (the gauge's own error is 0.05 dp).
    assert!(e.eta_dp <= 0.1, "eta off by {} dp", e.eta_dp);
    // Mid-depth: hydrostatic below the measured surface, rho g (eta - z), within 0.5 % of
    // rho g H. The Shepard average of a linear field is exact to 0.1 % (probes tests).
    assert!(e.mid <= 0.005, "p_mid off by {}", e.mid);
    // The floor point reads the Shepard average of the fluid above it alone, which lies
    // about dp/2 up (0.025 H here) on average: 5 % bounds that and the row oscillation.
    assert!(e.floor <= 0.05, "p_floor off by {}", e.floor);
    // The side panel, read dp/2 in, as the mid-depth point.
    assert!(e.panel <= 0.005, "p_panel off by {}", e.panel);
    assert!(e.deep <= 0.005, "p_panel_3dp off by {}", e.deep);
}

/// The same tank with the repulsive Monaghan & Kajtar (2009) walls, settled by the default
/// relaxation (10 H/c0) before t = 0.
#[test]
fn a_tank_with_repulsive_walls_reads_its_raised_level_and_a_compressed_wall_row() {
    let e = tank_at_rest(&TANK.replace(
        "walls:\n",
        "boundary: { method: monaghan_kajtar }\nrelaxation: {}\nwalls:\n",
    ));
    // Surface: within 1 dp of the still level H. The gauge itself is within 0.05 dp of a
    // flat surface (seawall-fluid probes tests); what moves the level is the wall model: the
    // repulsive walls hold the fluid about dp/3 further off the floor and the side walls than
    // the fill's dp/2 (measured: lowest particle 0.87 dp up, outermost 0.85 dp in), so the
    // settled water is narrower and stands higher than the fill.
    assert!(e.eta_dp <= 1.0, "eta off by {} dp", e.eta_dp);
    // Mid-depth: within 2 % of rho g H; what remains is the particle-scale pressure
    // oscillation the repulsive rows leave at rest.
    assert!(e.mid <= 0.02, "p_mid off by {}", e.mid);
    // Floor: the reading is dominated by the first particle row, which the repulsive floor
    // holds up against the column and which is compressed beyond hydrostatic (its pressure
    // is set by the wall force, not by rho g depth). Bound: 20 %, a wet, positive,
    // near-hydrostatic reading.
    assert!(e.floor <= 0.2, "p_floor off by {}", e.floor);
    // Side-wall panel at mid-depth, read dp/2 in: like the floor gauge it reads the wall
    // row, compressed beyond hydrostatic by the wall force; bound 20 % as the floor's. Read
    // 3 dp in (past the wall row's kernel support, 2.6 dp) the same panel is closer to
    // hydrostatic. Measured (`-- --nocapture`): surface 0.90 dp high, mid-depth 1.14 %, floor
    // 5.81 %, panel 9.00 % (3 dp in: 2.81 %) of rho g H.
    assert!(e.panel <= 0.2, "p_panel off by {}", e.panel);
    assert!(e.deep < e.panel, "p_panel_3dp off by {}", e.deep);
}

/// The tank with density diffusion (delta = 0.1) stays at rest: with Fourtakas et al.'s
/// hydrostatic correction (the default) the largest particle speed is below that of Molteni &
/// Colagrossi's term, which diffuses the hydrostatic density gradient itself, and the surface
/// and mid-depth pressure read hydrostatic. Measured (`-- --nocapture`): 9.88e-3 m/s without
/// diffusion, 9.99e-3 with Fourtakas', 1.24e-2 with Molteni & Colagrossi's.
#[test]
fn density_diffusion_with_the_hydrostatic_correction_keeps_a_tank_at_rest() {
    let speed = |text: &str| {
        let scene = seawall_case::parse_str(text, "tank.yaml", &[])
            .unwrap()
            .build::<2>()
            .unwrap();
        let dir = tempfile::tempdir().unwrap();
        let opts = RunOptions {
            quiet: true,
            ..RunOptions::new(dir.path())
        };
        let mut max = 0.0f64;
        run_scene(&mut scene.clone(), &opts, &mut |sim| {
            for v in &sim.particles.v {
                max = max.max(v.norm());
            }
        })
        .unwrap();
        (max, dir)
    };
    let (plain, _) = speed(&format!("{TANK}density_diffusion: {{ method: none }}\n"));
    let (fourtakas, dir) = speed(TANK);
    let (molteni, _) = speed(&format!(
        "{TANK}density_diffusion: {{ method: molteni_colagrossi }}\n"
    ));
    eprintln!(
        "tank at rest, largest speed after t = 0: no diffusion {plain:.2e} m/s, Fourtakas \
         {fourtakas:.2e}, Molteni & Colagrossi {molteni:.2e}"
    );
    assert!(fourtakas < molteni, "{fourtakas} >= {molteni}");
    let eta = read(dir.path(), "eta", "time_s,eta_m");
    let p_mid = read(dir.path(), "p_mid", "time_s,p_pa");
    for (&(t, e), &(_, pm)) in eta.iter().zip(&p_mid) {
        let (e, pm) = (e.expect("wet"), pm.expect("wet"));
        assert!((e - H).abs() <= DP, "t = {t}: eta {e}");
        let hydro = RHO_G * (e - 0.1);
        assert!(
            (pm - hydro).abs() <= 0.02 * RHO_G * H,
            "t = {t}: p_mid {pm} vs {hydro}"
        );
    }
}

/// The largest errors of the tank gauges over a run: the surface in dp, the pressures as
/// fractions of rho g H.
struct TankErrors {
    eta_dp: f64,
    mid: f64,
    floor: f64,
    panel: f64,
    deep: f64,
}

/// Runs the tank case `text`, checks that every gauge sampled on time and read wet, and
/// returns the largest departures from the still level and from hydrostatic pressure below
/// the measured surface.
fn tank_at_rest(text: &str) -> TankErrors {
    let (dir, report) = run_2d(text, "tank_at_rest.yaml");
    assert!(report.steps > 300, "{} steps", report.steps);

    let eta = read(dir.path(), "eta", "time_s,eta_m");
    let p_mid = read(dir.path(), "p_mid", "time_s,p_pa");
    let p_floor = read(dir.path(), "p_floor", "time_s,p_pa");
    let p_panel = read(dir.path(), "p_panel", "time_s,p_pa");
    let p_deep = read(dir.path(), "p_panel_3dp", "time_s,p_pa");
    // One sample at t = 0 and one per millisecond after, at the first step past each.
    assert_eq!(eta.len(), 61);
    for (k, (t, _)) in eta.iter().enumerate() {
        let due = k as f64 * 0.001;
        assert!(
            *t >= due * (1.0 - 1e-12) && *t < due + 0.0005,
            "sample {k} at {t}"
        );
    }
    assert_eq!(p_mid.len(), eta.len());
    assert_eq!(p_floor.len(), eta.len());
    assert_eq!(p_panel.len(), eta.len());
    assert_eq!(p_deep.len(), eta.len());

    let mut e = TankErrors {
        eta_dp: 0.0,
        mid: 0.0,
        floor: 0.0,
        panel: 0.0,
        deep: 0.0,
    };
    let scale = RHO_G * H;
    for (k, (&(t, eta_k), &(tm, pm))) in eta.iter().zip(&p_mid).enumerate() {
        let ((tf, pf), (tp, pp), (td, pd)) = (p_floor[k], p_panel[k], p_deep[k]);
        assert_eq!((t, t, t, t), (tm, tf, tp, td));
        let eta_k = eta_k.expect("the column is wet");
        let pm = pm.expect("mid-depth is wet");
        let pf = pf.expect("the floor is wet at min_fraction 0.2");
        let pp = pp.expect("the panel is wet");
        let pd = pd.expect("the panel 3 dp in is wet");
        e.eta_dp = e.eta_dp.max((eta_k - H).abs() / DP);
        let at_mid = RHO_G * (eta_k - 0.1);
        e.mid = e.mid.max((pm - at_mid).abs() / scale);
        e.floor = e.floor.max((pf - RHO_G * eta_k).abs() / scale);
        e.panel = e.panel.max((pp - at_mid).abs() / scale);
        e.deep = e.deep.max((pd - at_mid).abs() / scale);
    }
    eprintln!(
        "tank at rest: |eta - H| <= {:.3} dp, |p_mid - rho g (eta - z)| <= {:.2} %, \
         |p_floor - rho g eta| <= {:.2} %, |p_panel - rho g (eta - z)| <= {:.2} % (3 dp in: \
         {:.2} %) of rho g H",
        e.eta_dp,
        100.0 * e.mid,
        100.0 * e.floor,
        100.0 * e.panel,
        100.0 * e.deep
    );
    e
}

/// Still water 0.1 m deep over a flat bed and a 1:2 beach at dp = 0.01, with the default
/// settings, run for 0.05 s with the run-up gauge every 5 ms.
const BEACH: &str = "version: 1
name: beach_at_rest
dimension: 2
resolution: { dp: 0.01 }
fluid: { depth: 0.1 }
time: { end: 0.05 }
output: { interval: 0.05 }
walls:
  - { type: polyline, points: [[0, 0.2], [0, 0], [0.3, 0], [0.7, 0.2]] }
fluid_regions:
  - shape: still_water
    min: [0, 0]
    max: [0.7, 0.2]
    level: 0.1
    bed: { points: [[0, 0], [0.3, 0], [0.7, 0.2]] }
gauges:
  - { name: shore, type: runup, wall: 0, beach: [0.3, 0.7], interval: 0.005 }
";

#[test]
fn a_beach_at_rest_reads_the_still_level_as_its_shoreline() {
    let (dir, _) = run_2d(BEACH, "beach_at_rest.yaml");
    let text = fs::read_to_string(dir.path().join("gauges").join("shore.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time_s,z_shore_m,runup_m,z_wet_top_m,max_runup_m")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 11);
    let mut worst = 0.0f64;
    for r in &rows {
        let (z, runup, top, max) = (r[1], r[2], r[3], r[4]);
        assert!((runup - (z - 0.1)).abs() < 1e-12);
        assert!(top >= z);
        assert!(max >= runup);
        // The shoreline stands at the still level within one spacing vertically: the gauge
        // reads up to 2h along the slope above the last particle (2h sin(beta) = 0.012 m
        // here).
        worst = worst.max((z - 0.1).abs() / DP);
        assert!((z - 0.1).abs() <= DP, "t = {}: shoreline {z}", r[0]);
    }
    eprintln!("beach at rest: |shoreline - level| <= {worst:.2} dp");
}

/// A fixed block 0.1 m x 0.05 m held in the middle of the same tank (its centre 0.1 m deep),
/// with a force gauge every 1 ms.
pub(crate) const BLOCK: &str = "version: 1
name: block_at_rest
dimension: 2
resolution: { dp: 0.01 }
time: { end: 0.06 }
output: { interval: 0.03 }
walls:
  - { type: tank, min: [0, 0], max: [0.4, 0.3] }
bodies:
  - { name: block, shape: box, size: [0.1, 0.05], position: [0.2, 0.1], mass: 1, motion: fixed }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.4, 0.2] }
gauges:
  - { name: f, type: force, body: block, interval: 0.001 }
";

/// The mean fluid force on the block over the run of `text` [N/m]: (fx, fy).
fn block_force(text: &str) -> (f64, f64) {
    let (dir, _) = run_2d(text, "block.yaml");
    let text = fs::read_to_string(dir.path().join("gauges").join("f.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,fx_n,fy_n"));
    let rows: Vec<[f64; 3]> = lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    // One row at t = 0 and one per millisecond after.
    assert!(rows.len() >= 60, "{} rows", rows.len());
    let mean = |k: usize| rows.iter().map(|r| r[k]).sum::<f64>() / rows.len() as f64;
    (mean(1), mean(2))
}

#[test]
fn a_force_gauge_reads_the_buoyancy_of_a_held_block_and_no_side_force() {
    // The repulsive Monaghan & Kajtar walls, settled before t = 0.
    let repulsive = BLOCK.replace(
        "walls:\n",
        "boundary: { method: monaghan_kajtar }\nrelaxation: {}\nwalls:\n",
    );
    let (fx, fy) = block_force(&repulsive);
    // Archimedes, per metre of depth: at least the block's own displacement, at most that of
    // the block grown on every side by 2h, the range of the wall force (the fluid stands
    // between 0 and 2h off the surface). Measured: fy = 69.96 N/m in [49.05, 152.09],
    // about the block grown by 0.9 dp on every side; |fx| < 0.001 N/m.
    let h = 1.3 * DP;
    let (w, t) = (0.1, 0.05);
    let (low, high) = (RHO_G * w * t, RHO_G * (w + 4.0 * h) * (t + 4.0 * h));
    assert!(
        low <= fy && fy <= high,
        "fy {fy} N/m outside [{low}, {high}]"
    );
    // The block stands in the middle: the side forces cancel to a small part of the lift.
    assert!(fx.abs() < 0.02 * fy, "fx {fx} N/m, fy {fy} N/m");
    eprintln!("held block: fy {fy:.2} N/m in [{low:.2}, {high:.2}], fx {fx:.3} N/m");
}

/// The held block filled with the default Adami et al. wall particles: the force gauge reads
/// the buoyancy of the block itself, within 5 %, averaged over 0.4 s. The block is set 5 mm
/// higher than the repulsive walls' (its faces midway between two rows of the fluid's fill,
/// where the fill meets them without a gap). Measured (`-- --nocapture`): fy = 49.05 N/m
/// against 49.05, |fx| < 0.001 N/m.
#[test]
fn a_block_of_adami_wall_particles_feels_its_own_buoyancy() {
    let text = BLOCK
        .replace("end: 0.06", "end: 0.4")
        .replace("position: [0.2, 0.1]", "position: [0.2, 0.105]");
    let (fx, fy) = block_force(&text);
    let archimedes = RHO_G * 0.1 * 0.05;
    eprintln!("held block, Adami walls: fy {fy:.2} N/m against {archimedes:.2}, fx {fx:.3} N/m");
    assert!(
        (fy - archimedes).abs() <= 0.05 * archimedes,
        "fy {fy} N/m against {archimedes}"
    );
    assert!(fx.abs() < 0.02 * fy, "fx {fx} N/m, fy {fy} N/m");
}
