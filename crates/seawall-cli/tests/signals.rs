//! The `seawall` binary as a child process under signals: Ctrl-C writes a checkpoint and
//! exits with 130, also during the relaxation before t = 0; SIGKILL mid-run leaves only
//! complete frames; and the restart continues to the same frames, byte for byte, as an
//! uninterrupted run. An interrupted `seawall validate` exits with 130 too, and resumes to
//! the same record.

use std::fs;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::thread::sleep;
use std::time::Duration;

/// The embedded dam break at a/dp = 40 without relaxation, long enough to be stopped.
const SETS: [&str; 6] = [
    "--set",
    "relaxation=null",
    "--set",
    "time.end=0.1",
    "--set",
    "checkpoint.every_steps=100",
];

/// The embedded dam break with its relaxation (3 280 steps), a checkpoint every 200 steps.
const RELAXED: [&str; 6] = [
    "--set",
    "time.end=0.02",
    "--set",
    "checkpoint.every_steps=200",
    "--set",
    "relaxation={gates: [{type: polyline, points: [[0.05715, 0.0], [0.05715, 0.1715]]}]}",
];

fn seawall(args: &[&str]) -> Command {
    seawall_with(args, &SETS)
}

fn seawall_with(args: &[&str], sets: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_seawall"));
    // The tests run side by side: no polling threads taking the cores from each other.
    c.env("SEAWALL_WAIT", "passive");
    c.args(args)
        .args(sets)
        .arg("--quiet")
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

fn run_to_end(args: &[&str]) -> ExitStatus {
    seawall(args).status().expect("seawall runs")
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The frame files named in `run.pvd`, each read whole.
fn listed_frames(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let pvd = fs::read_to_string(dir.join("frames/run.pvd")).expect("run.pvd");
    assert!(
        pvd.trim_end().ends_with("</VTKFile>"),
        "run.pvd is cut short"
    );
    pvd.split("file=\"")
        .skip(1)
        .map(|rest| {
            let name = rest.split('"').next().unwrap().to_owned();
            let bytes = fs::read(dir.join("frames").join(&name))
                .unwrap_or_else(|_| panic!("{name} listed but missing"));
            (name, bytes)
        })
        .collect()
}

/// Send SIGINT, as Ctrl-C does, to `child`.
fn ctrl_c(child: &Child) {
    let pid = child.id().to_string();
    let kill = Command::new("kill").args(["-INT", &pid]).status();
    assert!(kill.unwrap().success());
}

/// Start `cmd`, which writes into `out`, send Ctrl-C once its first checkpoint is
/// written, and return its exit status and stderr.
fn ctrl_c_at_the_first_checkpoint(mut cmd: Command, out: &Path) -> (Option<i32>, String) {
    let mut child = cmd.spawn().unwrap();
    while !out.join("checkpoint").exists() {
        assert!(child.try_wait().unwrap().is_none(), "the run ended first");
        sleep(Duration::from_millis(5));
    }
    ctrl_c(&child);
    let stopped = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&stopped.stderr).into_owned();
    (stopped.status.code(), stderr)
}

#[test]
fn ctrl_c_writes_a_checkpoint_and_the_run_continues_from_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let mut child = seawall(&["run", "--out", out]).spawn().unwrap();
    sleep(Duration::from_millis(1500));
    ctrl_c(&child);
    let status = child.wait().unwrap();
    if status.success() {
        eprintln!("the run finished before the signal; nothing to check");
        return;
    }
    assert_eq!(status.code(), Some(130));
    assert_eq!(summary(dir.path())["status"], "interrupted");
    assert!(dir.path().join("checkpoint").exists());
    assert!(run_to_end(&["run", "--restart", out]).success());
    let s = summary(dir.path());
    assert_eq!(s["status"], "finished");
    assert!((s["simulated_time_s"].as_f64().unwrap() - 0.1).abs() < 1e-12);
}

#[test]
fn sigkill_mid_run_loses_only_work_since_the_checkpoint() {
    let (straight, killed) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    assert!(run_to_end(&["run", "--out", straight.path().to_str().unwrap()]).success());

    let out = killed.path().to_str().unwrap();
    let mut child = seawall(&["run", "--out", out]).spawn().unwrap();
    sleep(Duration::from_millis(1200));
    child.kill().unwrap();
    child.wait().unwrap();
    // Whatever the moment of the kill, every listed frame is complete.
    for (name, bytes) in listed_frames(killed.path()) {
        assert!(
            String::from_utf8_lossy(&bytes)
                .trim_end()
                .ends_with("</VTKFile>"),
            "{name} is cut short"
        );
    }
    if killed.path().join("checkpoint").exists() {
        assert!(run_to_end(&["run", "--restart", out]).success());
    } else {
        assert!(run_to_end(&["run", "--out", out, "--overwrite"]).success());
    }
    assert_eq!(listed_frames(killed.path()), listed_frames(straight.path()));
}

#[test]
fn ctrl_c_during_the_relaxation_writes_a_checkpoint_that_continues_it_exactly() {
    let (straight, split) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let straight_out = straight.path().to_str().unwrap();
    let run = |args: &[&str]| seawall_with(args, &RELAXED).status().unwrap();
    assert!(run(&["run", "--out", straight_out]).success());

    let out = split.path().to_str().unwrap();
    // The first checkpoint is the relaxation's, at its step 200 of 3 280.
    let (code, stderr) = ctrl_c_at_the_first_checkpoint(
        seawall_with(&["run", "--out", out], &RELAXED),
        split.path(),
    );
    assert_eq!(code, Some(130), "{stderr}");
    assert!(
        stderr.contains("during the relaxation") && stderr.contains("--restart"),
        "{stderr}"
    );
    assert!(!split.path().join("frames/run.pvd").exists());
    assert!(run(&["run", "--restart", out]).success());

    let (a, b) = (summary(straight.path()), summary(split.path()));
    assert_eq!(b["status"], "finished");
    assert_eq!(a["relaxation_steps"], b["relaxation_steps"]);
    assert_eq!(a["steps"], b["steps"]);
    assert_eq!(listed_frames(split.path()), listed_frames(straight.path()));
    assert!(
        fs::read(split.path().join("diagnostics.csv")).unwrap()
            == fs::read(straight.path().join("diagnostics.csv")).unwrap()
    );
}

/// `seawall validate NAME --quick` without its relaxation, so that the first checkpoint
/// (every `steps` steps) of its run in `run` (under the output directory) is after t = 0,
/// with its record on disk: interrupted there, it exits with 130 and `--resume` ends it as
/// an uninterrupted run; the metrics at the JSON pointers `keys` agree.
fn interrupted_and_resumed(name: &str, run: &str, steps: &str, keys: &[&str]) {
    let every = format!("checkpoint.every_steps={steps}");
    let args = [
        name,
        "--quick",
        "--set",
        "relaxation=null",
        "--set",
        every.as_str(),
    ];
    let (straight, split) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let validate = |extra: &[&str], out: &Path| {
        let all: Vec<&str> = args.iter().chain(extra).copied().collect();
        let status = seawall_with(&["validate"], &all)
            .arg("--out")
            .arg(out)
            .status()
            .unwrap();
        status.code()
    };
    let code = validate(&[], straight.path());
    assert!(matches!(code, Some(0 | 1)), "exit status {code:?}");

    let mut cmd = seawall_with(&["validate"], &args);
    cmd.arg("--out").arg(split.path());
    let (code, stderr) = ctrl_c_at_the_first_checkpoint(cmd, &split.path().join(run));
    assert_eq!(code, Some(130), "{stderr}");
    assert!(
        stderr.contains("interrupted after step") && stderr.contains("with --resume continues"),
        "{stderr}"
    );
    let code = validate(&["--resume"], split.path());
    assert!(matches!(code, Some(0 | 1)), "exit status {code:?}");

    let metrics = |dir: &Path| -> serde_json::Value {
        serde_json::from_str(&fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap()
    };
    let (a, b) = (metrics(straight.path()), metrics(split.path()));
    assert!(b.get("run_error").is_none(), "{b}");
    for key in keys {
        let (x, y) = (a.pointer(key), b.pointer(key));
        assert!(x.is_some(), "{name}: no {key} in {a}");
        assert_eq!(x, y, "{name}: the resumed {key} differs");
    }
}

#[test]
fn an_interrupted_validation_exits_130_and_resumes_to_the_same_record() {
    // The Lobovsky dam break's pressure probes (6 920 steps), the surge front of the
    // Martin & Moyce dam break, read from its front gauge, and the solitary wave's run-up
    // and free-surface profiles, sampled into its run directory (15 000 steps).
    interrupted_and_resumed("lobovsky_2d", "", "1000", &["/steps", "/figures"]);
    interrupted_and_resumed(
        "dam_break_2d",
        "",
        "200",
        &["/steps", "/error", "/error_shifted"],
    );
    interrupted_and_resumed(
        "solitary_runup",
        "h0.3",
        "2000",
        &[
            "/runs/0/steps",
            "/runs/0/runup_over_d",
            "/runs/0/profile_mean_abs_error_over_H",
        ],
    );
}
