//! `seawall check` prints a scene for people: rounded numbers, names in words, no Rust
//! debug output.

use std::process::Command;

#[test]
fn check_prints_the_scene_for_people() {
    let case = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../validation/solitary_runup/case.yaml"
    );
    let o = Command::new(env!("CARGO_BIN_EXE_seawall"))
        .args(["check", case, "--no-costs"])
        .output()
        .expect("seawall runs");
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for line in [
        "dp = 0.05 m, h = 0.065 m (1.3 dp), kernel cubic spline (Monaghan 1992)",
        "c0 = 31.32 m/s",
        "fluid.c0 = 31.32 (coef_sound",
        "relaxation.duration = 0.3193 (",
        "gauge runup: run-up along the beach",
        "gauge eta_toe: surface elevation on the vertical line through (50)",
    ] {
        assert!(text.contains(line), "`{line}` missing from:\n{text}");
    }
    for debug in [
        "CubicSpline",
        "Elevation {",
        "Runup {",
        "Continuity",
        "Leapfrog",
        "000000000",
    ] {
        assert!(!text.contains(debug), "`{debug}` in:\n{text}");
    }
}
