//! `seawall run` and its run directory: a restart continues with the case and the `--set`
//! overrides the run was started with, and a new run does not silently overwrite an old one;
//! a validation whose run stops early still reports its record up to the stop.

use std::path::Path;
use std::process::{Command, Output};

fn seawall(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_seawall"))
        .env("SEAWALL_WAIT", "passive")
        .args(args)
        .arg("--quiet")
        .output()
        .expect("seawall runs")
}

fn simulated_time(dir: &Path) -> f64 {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let summary: serde_json::Value = serde_json::from_str(&text).unwrap();
    summary["simulated_time_s"].as_f64().unwrap()
}

#[test]
fn a_restart_reuses_the_case_and_overrides_the_run_was_started_with() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let out = out.to_str().unwrap();
    // a/dp = 20 to t = 0.02 s (the case file's end is 0.175 s), stopped after 100 steps.
    let sets = [
        "--set",
        "resolution.dp=0.0028575",
        "--set",
        "time.end=0.02",
        "--set",
        "relaxation=null",
        "--set",
        "checkpoint.every_steps=50",
    ];
    let case = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases/dam_break_2d.yaml");
    let mut first = vec!["run", case, "--out", out, "--max-steps", "100"];
    first.extend(sets);
    let o = seawall(&first);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(simulated_time(Path::new(out)) < 0.02);

    // Neither the case nor the overrides are given again.
    let o = seawall(&["run", "--restart", out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!((simulated_time(Path::new(out)) - 0.02).abs() < 1e-12);
}

#[test]
fn a_new_run_into_a_run_directory_is_refused_unless_asked() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let args = [
        "run",
        "--out",
        out,
        "--set",
        "resolution.dp=0.0028575",
        "--set",
        "time.end=0.01",
    ];
    assert!(seawall(&args).status.success());
    let o = seawall(&args);
    assert_eq!(o.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("holds a run already")
            && stderr.contains("--restart")
            && stderr.contains("--overwrite"),
        "{stderr}"
    );
    let mut again = args.to_vec();
    again.push("--overwrite");
    assert!(seawall(&again).status.success());
}

/// A validation whose run stops early is compared up to the stop: it exits with 2, says where
/// it stopped, and writes its metrics with the run's error and summary.
#[test]
fn a_validation_that_stops_early_reports_its_record_up_to_the_stop() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    // The dam break with a density band of 1 %, which the water at the back wall's foot
    // leaves half-way through (t = 0.10 s of 0.175 s).
    let sets = ["limits.density_band=1.01"];
    let mut args = vec!["validate", "dam_break_2d", "--quick", "--out", out];
    for s in &sets {
        args.extend(["--set", s]);
    }
    let r = seawall(&args);
    let stdout = String::from_utf8_lossy(&r.stdout);
    assert_eq!(r.status.code(), Some(2), "{stdout}");
    assert!(stdout.contains("the run stopped at t = "), "{stdout}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("metrics.json")).unwrap())
            .unwrap();
    assert_eq!(metrics["passed"], false);
    assert_eq!(metrics["summary"]["status"], "diverged");
    let error = metrics["run_error"].as_str().unwrap();
    assert!(error.contains("outside the band"), "{error}");
}
