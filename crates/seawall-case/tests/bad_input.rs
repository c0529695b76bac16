//! Input that used to panic, exhaust memory or give a misleading error is refused with an
//! error that names the file, line and field: a `dp` too small for the regions (or for a
//! run-up gauge's beach).

use std::path::{Path, PathBuf};

use seawall_case::{Case, CaseError, load, parse_str};

/// A file of the repository.
fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(path)
}

/// The error of loading and building the case at `path` (relative to the repository) with
/// the overrides `sets`.
fn error_of(path: &str, sets: &[&str]) -> String {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    error_of_built(load(&repo(path), &sets))
}

/// The error of parsing `text` as `t.yaml` and building it.
fn error_of_text(text: &str) -> String {
    error_of_built(parse_str(text, "t.yaml", &[]))
}

fn error_of_built(case: Result<Case, CaseError>) -> String {
    match case.and_then(|c| built(&c)) {
        Ok(n) => panic!("expected an error, the case built {n} particles"),
        Err(e) => e.to_string(),
    }
}

/// The particle count of `case` built in its dimension.
fn built(case: &Case) -> Result<usize, CaseError> {
    match case.dimension() {
        2 => case.build::<2>().map(|s| s.positions.len()),
        _ => case.build::<3>().map(|s| s.positions.len()),
    }
}

const TOO_MANY: &str = "resolution.dp: expected a spacing that gives at most 2e8 fluid \
                        particles (the guard against a mistyped dp, not a limit of the solver); \
                        this one gives about ";

#[test]
fn a_dp_too_small_for_the_regions_is_refused_at_resolution_dp() {
    // Used to be refused at the region after a scan of its bounding box; a dp that left the
    // regions' box within the scan's limit but walls or gauges beyond it exhausted memory.
    assert_eq!(
        error_of("cases/dam_break_2d.yaml", &["resolution.dp=1e-9"]),
        format!(
            "--set resolution.dp=1e-9: {TOO_MANY}6.5e15 in the fluid regions' 6.53e-3 m^2 \
             (about 7.6e8 GB of memory)"
        )
    );
    assert_eq!(
        error_of("cases/dam_break_3d.yaml", &["resolution.dp=1e-9"]),
        format!(
            "--set resolution.dp=1e-9: {TOO_MANY}2.4e25 in the fluid regions' 2.40e-2 m^3 \
             (about 3.7e18 GB of memory)"
        )
    );
    // In the file, the error points at the value.
    let text = "version: 1\ndimension: 2\nresolution: { dp: 1.0e-7 }\ntime: { end: 0.5 }\n\
                fluid_regions:\n  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }\n";
    assert_eq!(
        error_of_text(text),
        format!(
            "t.yaml:3:19: {TOO_MANY}8.0e12 in the fluid regions' 8.00e-2 m^2 (about 8.0e5 \
             GB of memory)"
        )
    );
}

#[test]
fn a_dp_whose_particle_count_overflows_is_refused_at_resolution_dp() {
    // Used to be "the region lies too far from the origin for dp = 0.000...0001" (300
    // digits), at the region.
    assert_eq!(
        error_of("cases/dam_break_2d.yaml", &["resolution.dp=1e-300"]),
        format!(
            "--set resolution.dp=1e-300: {TOO_MANY}6.5e597 in the fluid regions' 6.53e-3 m^2 \
             (about 7.6e590 GB of memory)"
        )
    );
}

#[test]
fn a_tiny_dp_with_a_run_up_gauge_is_refused_before_its_samples_are_allocated() {
    // Used to abort on a 128 GB allocation (dp = 1e-9) or panic with `capacity overflow`
    // (1e-300) while sampling the beach every dp / 4.
    for dp in ["1e-9", "1e-300"] {
        let set = format!("resolution.dp={dp}");
        let e = error_of("validation/solitary_runup/solitary_runup.yaml", &[&set]);
        assert!(e.starts_with(&format!("--set {set}: {TOO_MANY}")), "{e}");
    }
}

#[test]
fn a_run_up_beach_too_long_for_dp_is_refused_at_the_gauge() {
    // Few particles (1e8), but a beach of 4e9 samples dp / 4 apart: used to abort on a
    // 64 GB allocation.
    let text = "version: 1
dimension: 2
resolution: { dp: 1.0e-7 }
time: { end: 0.5 }
walls:
  - { type: polyline, points: [[0, 0], [100, 5]] }
fluid_regions:
  - { shape: rectangle, min: [0, 0.001], max: [0.001, 0.002] }
gauges:
  - { name: runup, type: runup, wall: 0, level: 0.002 }
";
    assert_eq!(
        error_of_text(text),
        "t.yaml:10:39: gauges[0].wall: expected a beach of at most 2e8 samples dp / 4 apart; \
         walls[0] gives 4.0e9 at dp = 1e-7: is dp right?"
    );
}

#[test]
fn a_dp_that_is_not_a_positive_number_is_refused() {
    let at = |dp: &str| error_of("cases/dam_break_2d.yaml", &[&format!("resolution.dp={dp}")]);
    assert_eq!(
        at("0"),
        "--set resolution.dp=0: resolution.dp: expected a positive number, found 0"
    );
    assert_eq!(
        at("-1e-3"),
        "--set resolution.dp=-1e-3: resolution.dp: expected a positive number, found -0.001"
    );
    for not_finite in [".nan", ".inf", "-.inf"] {
        assert_eq!(
            at(not_finite),
            format!(
                "--set resolution.dp={not_finite}: resolution.dp: the value is not valid YAML: \
                 non-finite float `{not_finite}` rejected by the configured policy"
            )
        );
    }
}
