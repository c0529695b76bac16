//! `seawall validate box_drop_2d` and `box_drop_3d`: a heavy box slides down the end wall of
//! a tank (in 3D a narrow one) into still water and makes a wave. No measurement of the
//! experiment (Monaghan & Kos 2000) was found, so this reports the box's penetration and the
//! wave at two gauges (with the volume bound of a single solitary wave,
//! `validation/box_drop_2d/README.md`, for scale) and checks only that the box reaches the
//! bed, no fluid leaves the tank and a wave passes both gauges.

use std::path::Path;

use serde_json::json;

use seawall_boundary::{BodyDim, Dim};

use crate::chart::surge_chart;
use crate::reference::read_csv;
use crate::runner::{Control, elevation_gauge, run_case, write_metrics};

/// The case, embedded so that validation runs from any directory.
pub const CASE: &str = include_str!("../../../validation/box_drop_2d/case.yaml");

/// The case file's absolute path: the label of its errors, and where the geometry files it
/// names are read from, from any directory.
pub const FILE: &str = concat!(
    env!("SEAWALL_REPOSITORY"),
    "/validation/box_drop_2d/case.yaml"
);

/// The 3D case (the box in a tank 0.4 m wide), embedded.
pub const CASE_3D: &str = include_str!("../../../validation/box_drop_3d/case.yaml");

/// The 3D case file's absolute path, as [`FILE`].
pub const FILE_3D: &str = concat!(
    env!("SEAWALL_REPOSITORY"),
    "/validation/box_drop_3d/case.yaml"
);

/// The 3D tank's width [m].
const WIDTH_3D: f64 = 0.4;

/// Still-water depth, box size along the tank and height [m].
const DEPTH: f64 = 0.2;
const BOX: f64 = 0.3;
/// The case's free-surface gauges [m from the end wall].
const GAUGES: [f64; 2] = [1.0, 2.0];
/// The quick (CI) resolution [m], 2D and 3D.
const QUICK_DP: f64 = 0.01;
const QUICK_DP_3D: f64 = 0.04;

/// The first crest of `eta(t)`: the highest point of the first rise above 5 % of the depth,
/// which ends where the elevation falls back below half of that height (later crests, the
/// reflection from the far wall among them, are not counted). `(NaN, -inf)` if none.
fn first_crest(eta: &[(f64, f64)]) -> (f64, f64) {
    let mut crest = (f64::NAN, f64::NEG_INFINITY);
    for &(t, z) in eta {
        if z > crest.1 {
            crest = (t, z);
        } else if crest.1 > 0.05 * DEPTH && z < 0.5 * crest.1 {
            break;
        }
    }
    crest
}

/// Run the 2D validation into `out`; returns whether the box reaches the bed, no particle
/// leaves the tank and a crest passes both gauges.
pub fn validate(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, String> {
    let mut sets = Vec::new();
    if quick {
        sets.push(format!("resolution.dp={QUICK_DP}"));
        sets.push(format!(
            "bodies[0].position=[{},0.45]",
            0.5 * BOX + 0.5 * QUICK_DP
        ));
    }
    sets.extend(overrides.iter().cloned());
    validate_case::<2>(("box_drop_2d", CASE, FILE), out, &sets, ctl)
}

/// Run the 3D validation into `out`, as [`validate`]; `--quick` at `dp = D/5` (the box
/// resized to keep its gaps of `dp/2` to the end and side walls).
pub fn validate_3d(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, String> {
    let mut sets = Vec::new();
    if quick {
        let dp = QUICK_DP_3D;
        sets.push(format!("resolution.dp={dp}"));
        sets.push(format!("bodies[0].size=[{BOX},{},{BOX}]", WIDTH_3D - dp));
        sets.push(format!(
            "bodies[0].position=[{},{},0.45]",
            0.5 * BOX + 0.5 * dp,
            0.5 * WIDTH_3D
        ));
    }
    sets.extend(overrides.iter().cloned());
    validate_case::<3>(("box_drop_3d", CASE_3D, FILE_3D), out, &sets, ctl)
}

/// The validation of the case `(name, text, file)` in `D` dimensions with the overrides
/// `sets`.
fn validate_case<const D: usize>(
    (name, case, file): (&str, &str, &str),
    out: &Path,
    sets: &[String],
    ctl: &Control,
) -> Result<bool, String>
where
    Dim<D>: BodyDim<D>,
{
    let (scene, report) = run_case::<D>(case, file, sets, out, ctl)?;
    let dp = scene.params.dp;
    // The case's gauges read the surface elevation z; eta is its rise above the still water.
    let eta: Vec<Vec<(f64, f64)>> = ["eta_1m", "eta_2m"]
        .iter()
        .map(|g| elevation_gauge(out, g).map(|s| s.iter().map(|&(t, z)| (t, z - DEPTH)).collect()))
        .collect::<Result<_, _>>()?;

    let body = read_csv(&out.join("bodies").join("box.csv"))?;
    let t = body.column("time_s").ok_or("box.csv: no time_s column")?;
    // The vertical axis: y in 2D, z in 3D.
    let vertical = ["com_y_m", "com_z_m"][D - 2];
    let y = body
        .column(vertical)
        .ok_or_else(|| format!("box.csv: no {vertical} column"))?;
    let penetration: Vec<(f64, f64)> = t
        .iter()
        .zip(y)
        .map(|(&ti, &yi)| (ti, DEPTH - (yi - 0.5 * BOX)))
        .collect();
    // At the bed: within half a spacing of the deepest the wall contact allows (2h off the
    // floor).
    let deepest = DEPTH - 2.0 * scene.params.h;
    let at_bed = penetration
        .iter()
        .find(|(_, p)| *p >= deepest - 0.5 * dp)
        .map(|(ti, _)| *ti);
    let bound = 3.0 * BOX * BOX / (16.0 * DEPTH);
    let crests: Vec<(f64, f64)> = eta.iter().map(|s| first_crest(s)).collect();
    // The crest's speed between the gauges against the solitary-wave celerity
    // sqrt(g (D + A)) for the mean crest height (Boussinesq / Rayleigh).
    let g = scene.params.gravity[D - 1].abs();
    let celerity = (GAUGES[1] - GAUGES[0]) / (crests[1].0 - crests[0].0);
    let solitary = (g * (DEPTH + 0.5 * (crests[0].1 + crests[1].1))).sqrt();
    let passed =
        at_bed.is_some() && report.escaped_particles == 0 && crests.iter().all(|c| c.1 > 0.0);

    surge_chart(
        &out.join("penetration.svg"),
        &format!("Box drop: penetration below the still water (bed at {DEPTH} m), dp = {dp} m"),
        &penetration,
        "box bottom depth, seawall",
        &[],
        "t [s]",
        "penetration [m]",
    )?;
    let refs: [(&str, &[(f64, f64)]); 1] = [("gauge at x = 2 m", &eta[1])];
    surge_chart(
        &out.join("gauges.svg"),
        &format!(
            "Box drop: free surface at the gauges; crests A/D = {:.3}, {:.3} (bound {:.2})",
            crests[0].1 / DEPTH,
            crests[1].1 / DEPTH,
            bound / DEPTH
        ),
        &eta[0],
        "gauge at x = 1 m",
        &refs,
        "t [s]",
        "eta [m]",
    )?;
    let metrics = json!({
        "case": name,
        "metric": "no measurement found: the box reaches the bed, no particle leaves the tank, a crest passes both gauges; crest heights reported beside the single-solitary-wave volume bound 3 b^2/(16 D)",
        "time_at_bed_s": at_bed,
        "crest_height_m": crests.iter().map(|c| c.1).collect::<Vec<_>>(),
        "crest_time_s": crests.iter().map(|c| c.0).collect::<Vec<_>>(),
        "crest_over_depth": crests.iter().map(|c| c.1 / DEPTH).collect::<Vec<_>>(),
        "gauges_m": GAUGES,
        "volume_bound_m": bound,
        "crest_celerity_m_per_s": celerity,
        "solitary_celerity_m_per_s": solitary,
        "passed": passed,
        "dp_m": dp,
    });
    write_metrics(out, name, &format!("dp = {dp} m"), metrics, &report)?;
    println!(
        "  box at the bed at {}; {} particles crossed a wall or entered a body; first crests A/D = {:.3} at \
         {:.2} s (x = 1 m), {:.3} at {:.2} s (x = 2 m); single solitary wave bound {:.3}: {}",
        at_bed.map_or("never".into(), |t| format!("t = {t:.3} s")),
        report.escaped_particles,
        crests[0].1 / DEPTH,
        crests[0].0,
        crests[1].1 / DEPTH,
        crests[1].0,
        bound / DEPTH,
        if passed { "PASSED" } else { "FAILED" }
    );
    println!(
        "  crest speed between the gauges {celerity:.3} m/s; sqrt(g (D + A)) = {solitary:.3} m/s \
         ({:+.1} %)",
        (celerity / solitary - 1.0) * 100.0
    );
    println!("  wrote {}", out.join("metrics.json").display());
    Ok(passed)
}
