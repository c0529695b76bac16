//! End-to-end runs of the shipped cases at coarse resolution: frames, summary, walls that
//! hold, and a diverging run that stops with a clear message after writing its last frame.

use std::fs;
use std::path::Path;

use seawall_run::{RunError, RunOptions, run_scene};
use seawall_tests::repo_root;

/// The case file `dir/name` of the repository, with `sets` applied.
fn load_case(dir: &str, name: &str, sets: &[&str]) -> seawall_case::Case {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let path = repo_root().join(dir).join(name);
    seawall_case::load(&path, &sets).unwrap_or_else(|e| panic!("{e}"))
}

/// A shipped case from `cases/`.
fn case(name: &str, sets: &[&str]) -> seawall_case::Case {
    load_case("cases", name, sets)
}

/// The dam break's gate at x = a with a relaxation before t = 0 behind it (the case starts
/// hydrostatic and has none).
const GATED_RELAXATION: &str =
    "relaxation={gates: [{type: polyline, points: [[0.05715, 0.0], [0.05715, 0.1715]]}]}";

fn options(dir: &Path) -> RunOptions {
    RunOptions {
        quiet: true,
        ..RunOptions::new(dir)
    }
}

/// The error a run of `scene` is refused with (into a fresh directory).
fn refusal(scene: &seawall_case::Scene<2>) -> String {
    let dir = tempfile::tempdir().unwrap();
    run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {})
        .expect_err("refused")
        .to_string()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(dir.join("summary.json")).expect("summary.json"))
        .expect("valid JSON")
}

#[test]
fn dam_break_2d_runs_to_the_end_and_no_particle_leaves_the_tank() {
    // a / dp = 10.
    let scene = case("dam_break_2d.yaml", &["resolution.dp=0.005715"])
        .build::<2>()
        .unwrap();
    let out = tempfile::tempdir().unwrap();
    let opts = options(out.path());
    let mut lowest = f64::INFINITY;
    let report = run_scene(&mut scene.clone(), &opts, &mut |sim| {
        lowest = sim.particles.x.iter().map(|x| x[1]).fold(lowest, f64::min);
    })
    .expect("the coarse dam break runs");
    assert_eq!(report.particles, 200);
    assert!((report.simulated_time - scene.end_time).abs() < 1e-12);
    // No particle crossed a wall at any frame, nor went below the floor at any step.
    assert_eq!(report.escaped_particles, 0);
    assert!(lowest > 0.0, "a particle reached y = {lowest}");
    let s = summary(out.path());
    for key in [
        "case",
        "dimension",
        "particles",
        "boundary_particles",
        "steps",
        "simulated_time_s",
        "wall_seconds",
        "particle_steps_per_second",
        "threads",
    ] {
        assert!(s.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(s["status"], "finished");
    // One frame per output interval plus the initial one, all listed in the .pvd.
    let pvd = fs::read_to_string(out.path().join("frames/run.pvd")).unwrap();
    let frames = (scene.end_time / scene.output_interval).round() as usize + 1;
    assert_eq!(pvd.matches("<DataSet").count(), frames);
    assert!(
        out.path()
            .join(format!("frames/frame_{:05}.vtu", frames - 1))
            .exists()
    );
    assert!(out.path().join("walls.vtu").exists());
}

/// The coarse dam break with Adami et al.'s wall particles: no particle passes the walls'
/// first row (`dp / 2` behind their faces) at any frame.
#[test]
fn dam_break_2d_with_adami_walls_runs_to_the_end_inside_the_tank() {
    let scene = case(
        "dam_break_2d.yaml",
        &["resolution.dp=0.005715", "boundary.method=adami"],
    )
    .build::<2>()
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let report = run_scene(&mut scene.clone(), &options(out.path()), &mut |_| {}).expect("it runs");
    assert!((report.simulated_time - scene.end_time).abs() < 1e-12);
    assert_eq!(report.escaped_particles, 0);
    assert_eq!(summary(out.path())["status"], "finished");
}

#[test]
fn dam_break_3d_runs() {
    let scene = case("dam_break_3d.yaml", &["resolution.dp=0.04", "time.end=0.1"])
        .build::<3>()
        .unwrap();
    let out = tempfile::tempdir().unwrap();
    let opts = options(out.path());
    let report = run_scene(&mut scene.clone(), &opts, &mut |_| {}).expect("the 3D dam break runs");
    assert!(report.particles > 100 && report.steps > 10);
    assert_eq!(report.escaped_particles, 0);
    assert_eq!(summary(out.path())["dimension"], 3);
}

#[test]
fn a_diverging_run_names_particle_step_and_criterion_and_keeps_the_last_good_frame() {
    // A density band so tight that the first compression fails it.
    let scene = case(
        "dam_break_2d.yaml",
        &["resolution.dp=0.005715", "limits.density_band=1.0001"],
    )
    .build::<2>()
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let opts = options(out.path());
    let err = match run_scene(&mut scene.clone(), &opts, &mut |_| {}) {
        Err(RunError::Diverged(e)) | Err(RunError::Relaxation(e)) => e,
        other => panic!("expected a divergence, got {other:?}"),
    };
    let msg = err.to_string();
    assert!(
        msg.contains("particle") && msg.contains("step") && msg.contains("density"),
        "{msg}"
    );
    let s = summary(out.path());
    assert_eq!(s["status"], "diverged");
    assert!(s["error"].as_str().unwrap().contains("density"));
    assert!(out.path().join("frames/frame_00000.vtu").exists());
}

/// A run that fails after t = 0 writes, as its last frame, the state before the failed step
/// (rewound, not the failed state): one step's time before the failure.
#[test]
fn a_run_that_stops_writes_the_state_before_the_failed_step() {
    let scene = case(
        "dam_break_2d.yaml",
        &[
            "resolution.dp=0.005715",
            // The repulsive walls' kick at the corner leaves a 1 % band at the second step.
            "boundary.method=monaghan_kajtar",
            "limits.density_band=1.01",
            "output.interval=0.001",
        ],
    )
    .build::<2>()
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let err = match run_scene(&mut scene.clone(), &options(out.path()), &mut |_| {}) {
        Err(RunError::Diverged(e)) => e,
        other => panic!("expected a divergence after t = 0, got {other:?}"),
    };
    assert!(err.step > 1, "{err}");
    let pvd = fs::read_to_string(out.path().join("frames/run.pvd")).unwrap();
    let times: Vec<f64> = pvd
        .split("timestep=\"")
        .skip(1)
        .map(|t| t.split('"').next().unwrap().parse().unwrap())
        .collect();
    // Frame 0, then the last good state, before the first output time.
    assert_eq!(times.len(), 2, "{pvd}");
    let good = times[1];
    assert!(
        good > 0.0 && good < err.time && good < 0.001,
        "{good} {}",
        err.time
    );
    // One step back: the step before the failed one had a like size.
    let last_dt = err.time - good;
    assert!(
        last_dt > 0.2 * good / (err.step - 1) as f64,
        "{last_dt} {good}"
    );
    assert!(
        last_dt < 5.0 * good / (err.step - 1) as f64,
        "{last_dt} {good}"
    );
}

/// Every file of `dir/frames` with its bytes.
fn frames(dir: &Path) -> Vec<(String, Vec<u8>)> {
    files(&dir.join("frames"))
}

/// Every file of `dir` with its bytes, sorted by name.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<_> = fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                fs::read(&p).unwrap(),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn a_run_stopped_at_a_checkpoint_and_restarted_writes_the_same_frames_and_gauges() {
    restarted_run_writes_the_same_frames_and_gauges(&[]);
}

#[test]
fn a_restart_with_the_viscosity_switches_and_stress_writes_the_same_frames_and_gauges() {
    restarted_run_writes_the_same_frames_and_gauges(&ALL_TERMS);
}

fn restarted_run_writes_the_same_frames_and_gauges(extra: &[&str]) {
    let sets = [
        "resolution.dp=0.005715",
        "time.end=0.05",
        "checkpoint.every_steps=60",
        // The diagnostics at their default interval, the finest gauge's.
        "diagnostics=null",
        "gauges=[{name: front, type: front, interval: 0.001}, \
         {name: eta, type: elevation, x: 0.03, interval: 0.0015}, \
         {name: p, type: pressure, point: [0.3429, 0.005]}, \
         {name: w, type: panel, point: [0.3429, 0.005], width: 0.004, normal: [-1, 0]}]",
    ];
    let sets = [&sets[..], extra].concat();
    let scene = case("dam_break_2d.yaml", &sets).build::<2>().unwrap();
    let (straight, split) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let full = run_scene(&mut scene.clone(), &options(straight.path()), &mut |_| {}).unwrap();
    assert!(
        full.steps > 120,
        "the test needs more than two checkpoints' worth of steps"
    );

    let first = RunOptions {
        max_steps: Some(90),
        ..options(split.path())
    };
    run_scene(&mut scene.clone(), &first, &mut |_| {}).unwrap();
    // The checkpoint holds step 60: the restart drops the frames written after it.
    let again = RunOptions {
        restart: true,
        ..options(split.path())
    };
    let resumed = run_scene(&mut scene.clone(), &again, &mut |_| {}).unwrap();

    assert_eq!(resumed.steps, full.steps);
    assert_eq!(
        resumed.simulated_time.to_bits(),
        full.simulated_time.to_bits()
    );
    let (a, b) = (frames(straight.path()), frames(split.path()));
    assert_eq!(a.len(), b.len());
    for ((na, da), (nb, db)) in a.iter().zip(&b) {
        assert_eq!(na, nb);
        assert!(da == db, "{na} differs after the restart");
    }
    let (a, b) = (
        files(&straight.path().join("gauges")),
        files(&split.path().join("gauges")),
    );
    assert_eq!(a.len(), 4);
    // The front: a header and a row per millisecond from t = 0 to the end, 0.05 s.
    assert_eq!(a[1].0, "front.csv");
    assert_eq!(String::from_utf8_lossy(&a[1].1).lines().count(), 52);
    assert_eq!(a, b, "the gauges differ after the restart");
    let diagnostics = |dir: &Path| fs::read(dir.join("diagnostics.csv")).unwrap();
    assert!(
        diagnostics(straight.path()) == diagnostics(split.path()),
        "diagnostics.csv differs after the restart"
    );
    // Sampled with the finest gauge (1 ms, the default): t = 0, 50 samples, and the last
    // step unless it was one of them.
    let rows = String::from_utf8(diagnostics(straight.path())).unwrap();
    assert!((52..=53).contains(&rows.lines().count()), "{rows}");
    assert_eq!(
        summary(straight.path())["diagnostics"],
        summary(split.path())["diagnostics"]
    );
}

#[test]
fn a_checkpoint_of_another_case_is_refused() {
    let sets = [
        "resolution.dp=0.005715",
        "time.end=0.01",
        "checkpoint.every_steps=10",
    ];
    let scene = case("dam_break_2d.yaml", &sets).build::<2>().unwrap();
    let dir = tempfile::tempdir().unwrap();
    run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {}).unwrap();
    let other = case(
        "dam_break_2d.yaml",
        &["resolution.dp=0.005715", "viscosity.alpha=0.2"],
    )
    .build::<2>()
    .unwrap();
    let again = RunOptions {
        restart: true,
        ..options(dir.path())
    };
    let err = run_scene(&mut other.clone(), &again, &mut |_| {})
        .expect_err("refused")
        .to_string();
    assert!(
        err.contains("checkpoint") && err.contains("other settings"),
        "{err}"
    );
    let bytes = fs::read(dir.path().join("checkpoint")).unwrap();
    fs::write(dir.path().join("checkpoint"), &bytes[..bytes.len() / 2]).unwrap();
    let err = run_scene(&mut scene.clone(), &again, &mut |_| {})
        .expect_err("refused")
        .to_string();
    assert!(err.contains("truncated or corrupt"), "{err}");
}

/// The optional viscosity and stability terms, all on.
const ALL_TERMS: [&str; 4] = [
    "viscosity.alpha=null",
    "viscosity.balsara=true",
    "viscosity.variable={}",
    "artificial_stress={}",
];

#[test]
fn one_and_two_threads_write_bit_identical_frames() {
    threads_write_bit_identical_frames(&[]);
}

#[test]
fn one_and_two_threads_write_bit_identical_frames_with_the_viscosity_switches_and_stress() {
    threads_write_bit_identical_frames(&ALL_TERMS);
}

#[test]
fn one_and_two_threads_write_bit_identical_frames_with_adami_walls() {
    threads_write_bit_identical_frames(&["boundary.method=adami"]);
}

fn threads_write_bit_identical_frames(extra: &[&str]) {
    let sets = [&["resolution.dp=0.005715", "time.end=0.03"], extra].concat();
    let scene = case("dam_break_2d.yaml", &sets).build::<2>().unwrap();
    let dirs = [tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap()];
    for (threads, dir) in [1, 2].into_iter().zip(&dirs) {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {}))
            .unwrap();
    }
    let (a, b) = (frames(dirs[0].path()), frames(dirs[1].path()));
    assert!(a.len() > 2);
    assert!(a == b, "frames differ between 1 and 2 threads");
    let diagnostics =
        |dir: &tempfile::TempDir| fs::read(dir.path().join("diagnostics.csv")).unwrap();
    assert!(
        diagnostics(&dirs[0]) == diagnostics(&dirs[1]),
        "diagnostics.csv differs between 1 and 2 threads"
    );
    let (sa, sb) = (summary(dirs[0].path()), summary(dirs[1].path()));
    for key in [
        "particles",
        "steps",
        "simulated_time_s",
        "escaped_particles",
        "frames",
    ] {
        assert_eq!(sa[key], sb[key], "{key}");
    }
}

#[test]
fn fluid_outside_the_tank_is_refused_before_the_run() {
    let sets = [
        "resolution.dp=0.005715",
        "fluid_regions[0].max=[0.4, 0.1143]",
    ];
    // The scene build refuses it, at the region (its line: crates/seawall-case/tests/bad_input.rs).
    let err = case("dam_break_2d.yaml", &sets)
        .build::<2>()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains(": fluid_regions[0]: 200 of its 1400 particles lie outside the tank"),
        "{err}"
    );
    // So does the run, for a scene moved after it was built.
    let mut scene = case("dam_break_2d.yaml", &sets[..1]).build::<2>().unwrap();
    scene.positions[0][0] = 0.4;
    let err = refusal(&scene);
    assert!(err.contains("start outside the tank"), "{err}");
}

/// The wall particles of Adami et al. fill a polyline's right: a gate given from its top
/// down would fill the column, and the run stops before it starts, saying what to change.
#[test]
fn adami_walls_that_would_fill_the_fluid_are_refused_before_the_run() {
    let sets = [
        "resolution.dp=0.005715",
        "boundary.method=adami",
        GATED_RELAXATION,
        "relaxation.gates[0].points=[[0.05715, 0.1715], [0.05715, 0.0]]",
    ];
    let scene = case("dam_break_2d.yaml", &sets).build::<2>().unwrap();
    let err = refusal(&scene);
    assert!(
        err.contains("fill space the fluid occupies") && err.contains("in the other order"),
        "{err}"
    );
}

/// A gate between a column and a wet bed, with Adami walls: filled as the walls are, it would
/// fill the bed (refused, naming the option); as a Monaghan & Kos gate it holds the two apart
/// through the relaxation.
#[test]
fn a_repulsive_gate_holds_a_column_and_a_wet_bed_apart_with_adami_walls() {
    let gate = 0.05715;
    let regions = "fluid_regions=[{shape: rectangle, min: [0.0, 0.0], max: [0.05715, 0.1143]}, \
                   {shape: rectangle, min: [0.05715, 0.0], max: [0.3429, 0.01143]}]";
    let sets = [
        "resolution.dp=0.005715",
        "boundary.method=adami",
        GATED_RELAXATION,
        regions,
    ];
    let scene = case("dam_break_2d.yaml", &sets).build::<2>().unwrap();
    let err = refusal(&scene);
    assert!(err.contains("relaxation.gate_force: monaghan_kos"), "{err}");

    let repulsive = [&sets[..], &["relaxation.gate_force=monaghan_kos"]].concat();
    let scene = case("dam_break_2d.yaml", &repulsive).build::<2>().unwrap();
    // The column's particles come first (the regions' order).
    let column = scene.positions.iter().filter(|p| p[0] < gate).count();
    assert!(scene.positions[..column].iter().all(|p| p[0] < gate));
    assert!(column > 0 && column < scene.positions.len());
    let mut settled = None;
    let dir = tempfile::tempdir().unwrap();
    run_scene(&mut scene.clone(), &options(dir.path()), &mut |sim| {
        if settled.is_none() {
            settled = Some((sim.time, sim.particles.x.clone(), sim.particles.id.clone()));
        }
    })
    .expect("the run");
    let (t, x, id) = settled.expect("a first step");
    assert_eq!(t, 0.0, "the first probe is the settled state at t = 0");
    for (p, &i) in x.iter().zip(&id) {
        let in_column = (i as usize) < column;
        assert_eq!(
            p[0] < gate,
            in_column,
            "particle {i} at {p:?} after the relaxation"
        );
    }
}

#[test]
fn an_output_directory_that_cannot_be_made_is_named() {
    let scene = case("dam_break_2d.yaml", &["resolution.dp=0.005715"])
        .build::<2>()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a_file");
    fs::write(&file, b"not a directory").unwrap();
    let out = file.join("run");
    let err = run_scene(&mut scene.clone(), &options(&out), &mut |_| {})
        .expect_err("refused")
        .to_string();
    assert!(
        err.contains(&*out.to_string_lossy()) && err.contains("cannot create the run directory"),
        "{err}"
    );
}

/// A disk that fills up mid-run: a 256 KiB tmpfs (needs root, as CI and the developers'
/// machines run; elsewhere the test says so and checks nothing).
#[test]
fn a_disk_that_fills_up_stops_the_run_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let mnt = dir.path().join("small");
    fs::create_dir(&mnt).unwrap();
    let mounted = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=256k", "tmpfs"])
        .arg(&mnt)
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        eprintln!("cannot mount a tmpfs here; the full-disk test checks nothing");
        return;
    }
    let scene = case("dam_break_2d.yaml", &["resolution.dp=0.005715"])
        .build::<2>()
        .unwrap();
    let result = run_scene(&mut scene.clone(), &options(&mnt), &mut |_| {});
    let frames_written = fs::read_dir(mnt.join("frames"))
        .map(|d| d.count())
        .unwrap_or(0);
    let _ = std::process::Command::new("umount").arg(&mnt).status();
    let err = result
        .expect_err("the disk is too small for the run")
        .to_string();
    assert!(
        err.contains("No space left on device") && err.contains("/frames/"),
        "{err}"
    );
    assert!(
        frames_written > 2,
        "the run should fail mid-way, not at the start"
    );
}

#[test]
fn bench_reports_every_key_with_phases_that_add_up() {
    let o = seawall_run::bench::BenchOptions {
        dimension: 2,
        particles: 800,
        steps: 5,
        kernel: "wendland_c2".into(),
        h_factor: 1.3,
    };
    let r = seawall_run::bench::bench(&o).unwrap();
    for key in [
        "particles",
        "steps",
        "wall_seconds",
        "particle_steps_per_second",
        "bytes_per_particle",
        "threads",
        "phases",
    ] {
        assert!(r.get(key).is_some(), "bench lacks {key}");
    }
    assert_eq!(r["steps"], 5);
    // About 20 neighbours at h = 1.3 dp with a support of 2h.
    let nb = r["mean_neighbours"].as_f64().unwrap();
    assert!((15.0..22.0).contains(&nb), "{nb}");
    let p = &r["phases"];
    let steps: f64 = [
        "neighbour_search",
        "fluid_interactions",
        "boundary_forces",
        "integration",
    ]
    .iter()
    .map(|k| p[*k].as_f64().unwrap())
    .sum();
    let wall = r["wall_seconds"].as_f64().unwrap();
    assert!(
        (steps - wall).abs() <= 0.05 * wall + 1e-3,
        "phases {steps} s against the step loop's {wall} s"
    );
}

#[test]
fn a_particle_leaving_the_domain_stops_the_run_with_its_position() {
    // A free blob thrown at 20 m/s with no walls: it leaves the box of three blob sizes.
    let text = "version: 1\ndimension: 2\nresolution: {dp: 0.01}\nfluid: {c0: 20.0}\ngravity: [0.0, 0.0]\n\
                time: {end: 0.1}\nfluid_regions:\n  - shape: circle\n    center: [0.0, 0.0]\n    radius: 0.05\n    velocity: [20.0, 0.0]\n";
    let scene = seawall_case::parse_str(text, "jet.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let err = match run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {}) {
        Err(RunError::Diverged(e)) => e.to_string(),
        other => panic!("expected the run to stop, got {other:?}"),
    };
    assert!(
        err.contains("outside the domain") && err.contains("particle"),
        "{err}"
    );
    assert_eq!(summary(dir.path())["status"], "diverged");
}

/// A case from `tests/cases/good/`.
fn good_case(name: &str, sets: &[&str]) -> seawall_case::Case {
    load_case("tests/cases/good", name, sets)
}

#[test]
fn bodies_restart_bit_identically_and_do_not_depend_on_threads() {
    let scene = good_case("bodies_2d.yaml", &["checkpoint.every_steps=40"])
        .build::<2>()
        .unwrap();
    let dirs = [
        tempfile::tempdir().unwrap(),
        tempfile::tempdir().unwrap(),
        tempfile::tempdir().unwrap(),
    ];
    for (threads, dir) in [2, 1].into_iter().zip(&dirs) {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {}))
            .unwrap();
    }
    let first = RunOptions {
        max_steps: Some(70),
        ..options(dirs[2].path())
    };
    run_scene(&mut scene.clone(), &first, &mut |_| {}).unwrap();
    let again = RunOptions {
        restart: true,
        ..options(dirs[2].path())
    };
    run_scene(&mut scene.clone(), &again, &mut |_| {}).unwrap();
    let reference = files(&dirs[0].path().join("bodies"));
    // Three bodies: a CSV, a .pvd and a .vtp per frame each.
    assert!(reference.len() > 3 * 3, "{}", reference.len());
    for (what, dir) in [("1 thread", &dirs[1]), ("the restart", &dirs[2])] {
        assert!(
            files(&dir.path().join("bodies")) == reference,
            "bodies differ with {what}"
        );
        assert!(
            frames(dir.path()) == frames(dirs[0].path()),
            "frames differ with {what}"
        );
        assert!(
            fs::read(dir.path().join("diagnostics.csv")).unwrap()
                == fs::read(dirs[0].path().join("diagnostics.csv")).unwrap(),
            "diagnostics differ with {what}"
        );
    }
    // Two free bodies (the fixed pillar is not counted): their columns are there.
    let text = fs::read_to_string(dirs[0].path().join("diagnostics.csv")).unwrap();
    let header = text.lines().next().unwrap();
    assert!(
        header.ends_with(
            "elastic_j,body_px_kg_m_per_s,body_py_kg_m_per_s,body_lz_kg_m2_per_s,\
             body_kinetic_j,body_potential_j,total_j"
        ),
        "{header}"
    );
    // The bodies moved and the fluid pushed them: the box slowed from -1 m/s.
    let csv = String::from_utf8(
        reference
            .iter()
            .find(|f| f.0 == "box.csv")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let vy = header.iter().position(|h| *h == "v_y_m_per_s").unwrap();
    let last: Vec<f64> = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        last[vy] > -0.9,
        "the box never met the water: v = {}",
        last[vy]
    );
}

#[test]
fn a_body_that_starts_in_a_wall_is_refused_naming_it() {
    let scene = good_case("bodies_2d.yaml", &["bodies[0].position=[0.02,0.3]"])
        .build::<2>()
        .unwrap();
    let err = refusal(&scene);
    assert!(
        err.contains("bodies[0] (box)") && err.contains("overlapping a wall"),
        "{err}"
    );
    let scene = good_case(
        "bodies_2d.yaml",
        &["bodies[1].points=[[0,0],[0.1,0],[0.2,0]]"],
    )
    .build::<2>()
    .unwrap();
    let err = refusal(&scene);
    assert!(
        err.contains("bodies[1] (wedge): shape") && err.contains("degenerate"),
        "{err}"
    );
}

#[test]
fn a_solitary_wave_paddle_makes_a_wave_of_its_height() {
    // Goring's paddle for H = 0.04 m in d = 0.2 m at dp = 0.01 (H = 4 dp). The crest leaves
    // the paddle at t = 1.35 s, 0.16 m from the back wall, and travels at c = sqrt(g (d + H))
    // = 1.53 m/s: it passes the gauge at x = 0.6 m at t = 1.63 s.
    let scene = good_case("wave_flume_2d.yaml", &[]).build::<2>().unwrap();
    let dir = tempfile::tempdir().unwrap();
    run_scene(&mut scene.clone(), &options(dir.path()), &mut |_| {}).unwrap();
    let csv = fs::read_to_string(dir.path().join("gauges/eta.csv")).unwrap();
    let rows: Vec<(f64, f64)> = csv
        .lines()
        .skip(1)
        .filter_map(|l| {
            let (t, eta) = l.split_once(',')?;
            Some((t.parse().ok()?, eta.parse().ok()?))
        })
        .collect();
    let still = rows[0].1;
    let (t_crest, crest) =
        rows.iter().copied().fold(
            (0.0, f64::NEG_INFINITY),
            |m, r| if r.1 > m.1 { r } else { m },
        );
    let height = crest - still;
    assert!(
        (height - 0.04).abs() < 0.2 * 0.04,
        "wave height at the gauge {height} m (crest at t = {t_crest} s)"
    );
    assert!(
        (t_crest - 1.63).abs() < 0.1,
        "the crest passes the gauge at t = {t_crest} s"
    );
}

/// A 2D blob thrown at 20 m/s (no gravity) towards `target` in a 1 m tank whose Monaghan &
/// Kajtar boundary force is far too weak (K = 1e-9 m^2/s^2) to stop it, plus the case lines
/// `extra`.
fn thrown_blob(velocity: [f64; 2], extra: &str) -> seawall_case::Scene<2> {
    let text = format!(
        "version: 1\ndimension: 2\nresolution: {{dp: 0.01}}\nfluid: {{c0: 20.0}}\n\
         gravity: [0.0, 0.0]\ntime: {{end: 0.1}}\n\
         boundary: {{method: monaghan_kajtar, k: 1.0e-9}}\n\
         walls:\n  - {{type: tank, min: [0.0, 0.0], max: [1.0, 1.0]}}\n{extra}\
         fluid_regions:\n  - shape: circle\n    center: [0.2, 0.5]\n    radius: 0.05\n    \
         velocity: [{}, {}]\n",
        velocity[0], velocity[1]
    );
    seawall_case::parse_str(&text, "thrown.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap()
}

/// The run's error message, or a panic if it did not stop for a divergence.
fn divergence(scene: &seawall_case::Scene<2>, dir: &Path) -> String {
    match run_scene(&mut scene.clone(), &options(dir), &mut |_| {}) {
        Err(RunError::Diverged(e)) => e.to_string(),
        other => panic!("expected the run to stop, got {other:?}"),
    }
}

#[test]
fn a_particle_crossing_a_tank_wall_stops_the_run_naming_the_wall() {
    let dir = tempfile::tempdir().unwrap();
    let err = divergence(&thrown_blob([-20.0, 0.0], ""), dir.path());
    assert!(
        err.contains("crossed walls[0]") && err.contains("particle") && err.contains("step"),
        "{err}"
    );
    let s = summary(dir.path());
    assert_eq!(s["status"], "diverged");
    assert!(dir.path().join("frames/frame_00000.vtu").exists());
}

#[test]
fn with_the_penetration_stop_off_the_particle_flies_on_out_of_the_domain() {
    let dir = tempfile::tempdir().unwrap();
    let scene = thrown_blob([-20.0, 0.0], "limits: {stop_on_penetration: false}\n");
    let err = divergence(&scene, dir.path());
    assert!(err.contains("outside the domain"), "{err}");
}

#[test]
fn a_particle_entering_a_body_stops_the_run_naming_the_body() {
    let body = "bodies:\n  - {name: post, shape: box, size: [0.2, 0.2], position: [0.5, 0.5], \
                density: 1000, motion: fixed}\n";
    let dir = tempfile::tempdir().unwrap();
    let err = divergence(&thrown_blob([20.0, 0.0], body), dir.path());
    assert!(err.contains("crossed body post"), "{err}");
}

/// A body carves the fluid it covers out of the fill, and a fill row exactly half a
/// spacing off its face is kept on both sides alike: the held block of the gauge tests (0.1 x
/// 0.05 m, centred in a 0.4 m tank) set with its faces midway between rows takes out exactly
/// its own 10 x 5 particles, and what is left is mirror-symmetric about its centre line.
#[test]
fn a_body_carves_its_own_cells_out_of_the_fill_symmetrically() {
    let text = crate::gauges::BLOCK.replace("position: [0.2, 0.1]", "position: [0.2, 0.105]");
    let scene = seawall_case::parse_str(&text, "carve.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let boundary = seawall_run::assemble::boundary_of(&scene, &[]).unwrap();
    let mut carved = scene.clone();
    seawall_run::assemble::carve(&mut carved, &boundary);
    assert_eq!(scene.positions.len() - carved.positions.len(), 10 * 5);
    let key = |p: &[f64; 2]| ((p[0] * 1e3).round() as i64, (p[1] * 1e3).round() as i64);
    let left: std::collections::BTreeSet<_> = carved.positions.iter().map(key).collect();
    let mirrored: std::collections::BTreeSet<_> = carved
        .positions
        .iter()
        .map(|p| key(&[0.4 - p[0], p[1]]))
        .collect();
    assert_eq!(left, mirrored);
}

#[test]
fn a_new_run_into_a_run_directory_is_refused_unless_overwriting() {
    let scene = case(
        "dam_break_2d.yaml",
        &["resolution.dp=0.005715", "time.end=0.01"],
    )
    .build::<2>()
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    run_scene(&mut scene.clone(), &options(out.path()), &mut |_| {}).unwrap();
    let again = run_scene(&mut scene.clone(), &options(out.path()), &mut |_| {});
    assert!(
        matches!(&again, Err(RunError::Exists(d)) if d == out.path()),
        "{again:?}"
    );
    let overwrite = RunOptions {
        overwrite: true,
        ..options(out.path())
    };
    run_scene(&mut scene.clone(), &overwrite, &mut |_| {}).unwrap();
}
