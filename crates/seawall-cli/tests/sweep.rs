//! `seawall sweep` end to end: a two-point resolution sweep of the quick dam break, and the
//! bad inputs it refuses before any run.

use std::path::Path;
use std::process::{Command, Output};

/// Run `seawall sweep ARGS` to its end.
fn sweep(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seawall"))
        .arg("sweep")
        .args(args)
        .output()
        .expect("seawall runs")
}

/// The rows of the CSV file at `path`, split on commas (the test's values hold none).
fn rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(String::from).collect())
        .collect()
}

#[test]
fn a_resolution_sweep_of_the_quick_dam_break_writes_its_rows_and_charts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    // a/20 and a/25; the varied dp overrides --quick's a/20.
    let o = sweep(&[
        "dam_break_2d",
        "--quick",
        "--vary",
        "resolution.dp=0.0028575,0.002286",
        "--jobs",
        "1",
        "--threads",
        "1",
        "--target-error",
        "0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stdout}\n{stderr}");
    let table = rows(&out.join("sweep.csv"));
    assert_eq!(
        table[0].join(","),
        "resolution.dp,particles,steps,wall_seconds,relaxation_seconds,\
         particle_steps_per_second,error,passed,stable,run_dir"
    );
    assert_eq!(table.len(), 3, "{table:?}");
    let column = |name: &str| table[0].iter().position(|c| c == name).unwrap();
    for (row, (dp, particles, run)) in table[1..].iter().zip([
        ("0.0028575", "800", "run_000"),
        ("0.002286", "1250", "run_001"),
    ]) {
        assert_eq!(row[0], dp);
        assert_eq!(row[column("particles")], particles);
        assert_eq!(row[column("stable")], "true");
        assert_eq!(row[column("run_dir")], run);
        let error: f64 = row[column("error")].parse().unwrap();
        assert!(error > 0.0 && error < 0.2, "{error}");
        let wall: f64 = row[column("wall_seconds")].parse().unwrap();
        assert!(wall > 0.0);
        assert!(out.join(run).join("log.txt").is_file());
        assert!(out.join(run).join("metrics.json").is_file());
    }
    for chart in ["error_vs_time.svg", "convergence.svg"] {
        let svg = std::fs::read_to_string(out.join(chart)).unwrap();
        assert!(
            svg.contains("<svg") && svg.contains("dam_break_2d"),
            "{chart}"
        );
    }
    assert!(stdout.contains("Pareto front"), "{stdout}");
    assert!(stdout.contains("dam_break_2d: p = "), "{stdout}");
    assert!(
        stdout.contains("cheapest stable setting with error <= 50.00 %: run_000"),
        "{stdout}"
    );
}

#[test]
fn bad_sweeps_stop_before_any_run_with_exit_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let o = out.to_str().unwrap();
    for (args, message) in [
        (
            vec!["dam_break_2d", "--vary", "resolution.dp"],
            "expected KEY=V1,V2,...",
        ),
        (vec!["dam_break_2d", "--vary", "kernel="], "an empty value"),
        (
            vec!["no_such_case", "--vary", "kernel=gaussian"],
            "neither a validation case (box_drop_2d, box_drop_3d,",
        ),
        (
            vec!["dam_break_2d", "--vary", "kernel=gaussian,no_such_kernel"],
            "grid point kernel=no_such_kernel: --set kernel=no_such_kernel",
        ),
        (
            vec![
                "dam_break_2d",
                "--vary",
                "kernel=gaussian",
                "--vary",
                "kernel=cubic_spline",
            ],
            "`kernel` is varied twice",
        ),
        (vec!["dam_break_2d"], "--vary"),
    ] {
        let r = sweep(&[args.as_slice(), &["--out", o]].concat());
        let stderr = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert!(!out.exists(), "{args:?} made {}", out.display());
    }
}
