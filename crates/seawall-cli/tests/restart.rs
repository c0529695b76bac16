//! `seawall run` and its run directory: a restart continues with the case and the `--set`
//! overrides the run was started with, and a new run does not silently overwrite an old one.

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
