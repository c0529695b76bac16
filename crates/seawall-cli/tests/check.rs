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
        "boundary.method = adami",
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

/// The number after `key` in `text`.
fn number_after(text: &str, key: &str) -> f64 {
    let at = text
        .find(key)
        .unwrap_or_else(|| panic!("`{key}` missing from:\n{text}"));
    let rest = &text[at + key.len()..];
    let end = rest.find(|c: char| c.is_whitespace()).unwrap_or(rest.len());
    rest[..end].parse().expect("a number")
}

#[test]
fn check_prints_the_effective_viscosity_and_the_reynolds_number() {
    let case = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../validation/solitary_runup/case.yaml"
    );
    let check = |sets: &[&str]| {
        let mut args = vec!["check", case, "--no-costs"];
        for s in sets {
            args.extend(["--set", s]);
        }
        let o = Command::new(env!("CARGO_BIN_EXE_seawall"))
            .args(&args)
            .output()
            .expect("seawall runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    // h = 0.065 m, c0 = 31.32 m/s, H = 1 m (c0 = 10 sqrt(g H)).
    let (h, c0, speed) = (0.065, 31.32, 3.132);
    let nu_of = |text: &str| number_after(text, "effective kinematic viscosity nu = ");
    let re_of = |text: &str| number_after(text, "Reynolds number sqrt(g H) H / nu = ");
    let text = check(&["viscosity.form=monaghan_1992", "viscosity.alpha=0.01"]);
    assert!(
        text.contains("artificial viscosity: Monaghan (1992), "),
        "{text}"
    );
    assert!(text.contains("(depth H = 1 m)"), "{text}");
    let nu = nu_of(&text);
    assert!((nu / (0.01 * h * c0 / 16.0) - 1.0).abs() < 1e-3, "{nu}");
    assert!((re_of(&text) / (speed / nu) - 1.0).abs() < 2e-3, "{text}");
    // The signal-velocity form at alpha = 0.1: 0.1339 alpha c0 h with the cubic spline.
    let text = check(&["viscosity.alpha=0.1"]);
    assert!(
        text.contains("artificial viscosity: signal velocity (eqs 29-31), "),
        "{text}"
    );
    let nu = nu_of(&text);
    assert!((nu / (0.1339 * 0.1 * h * c0) - 1.0).abs() < 1e-3, "{nu}");
    assert!((re_of(&text) / (speed / nu) - 1.0).abs() < 2e-3, "{text}");
}
