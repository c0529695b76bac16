//! `seawall validate box_drop_2d` and `box_drop_3d`: a heavy box slides down the end wall of
//! a tank (in 3D a narrow one) into still water and makes a wave. No measurement of the
//! experiment (Monaghan & Kos 2000) was found, so this reports the box's penetration and the
//! wave at two gauges (with the volume bound of a single solitary wave,
//! `validation/box_drop_2d/README.md`, for scale) and checks only that the box reaches the
//! bed, no fluid leaves the tank and a wave passes both gauges.

use std::path::Path;

use serde_json::json;

use seawall_boundary::{BodyDim, Dim};
use seawall_case::{GaugeKind, Scene};

use crate::chart::surge_chart;
use crate::error::{ValidateError, cannot_analyse};
use crate::facts::{body, box_size, gauge_point, gauges_where, still_water_level, tank};
use crate::reference::read_csv;
use crate::runner::{Control, elevation_gauge, run_case, write_metrics};
use crate::spec::{Nothing, Spec};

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

/// The 2D validation's `validation.yaml`.
pub const SPEC: &str = include_str!("../../../validation/box_drop_2d/validation.yaml");

/// The 3D validation's `validation.yaml`.
pub const SPEC_3D: &str = include_str!("../../../validation/box_drop_3d/validation.yaml");

/// The spec `text` of the validation `name`.
fn spec(name: &str, text: &str) -> Result<Spec<Nothing, Nothing>, ValidateError> {
    Spec::parse(text, &format!("validation/{name}/validation.yaml"))
}

/// The first crest of `eta(t)`: the highest point of the first rise above 5 % of the depth,
/// which ends where the elevation falls back below half of that height (later crests, the
/// reflection from the far wall among them, are not counted). `(NaN, -inf)` if none.
fn first_crest(eta: &[(f64, f64)], depth: f64) -> (f64, f64) {
    let mut crest = (f64::NAN, f64::NEG_INFINITY);
    for &(t, z) in eta {
        if z > crest.1 {
            crest = (t, z);
        } else if crest.1 > 0.05 * depth && z < 0.5 * crest.1 {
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
) -> Result<bool, ValidateError> {
    let mut sets = if quick {
        spec("box_drop_2d", SPEC)?.quick.set
    } else {
        Vec::new()
    };
    sets.extend(overrides.iter().cloned());
    validate_case::<2>(("box_drop_2d", CASE, FILE), out, &sets, ctl)
}

/// Run the 3D validation into `out`, as [`validate`]; `--quick` at `dp = D/5`.
pub fn validate_3d(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError> {
    let mut sets = if quick {
        spec("box_drop_3d", SPEC_3D)?.quick.set
    } else {
        Vec::new()
    };
    sets.extend(overrides.iter().cloned());
    validate_case::<3>(("box_drop_3d", CASE_3D, FILE_3D), out, &sets, ctl)
}

/// The scene of the case `(text, file)` with the overrides `sets`.
fn build<const D: usize>(text: &str, file: &str, sets: &[String]) -> Result<Scene<D>, ValidateError>
where
    Dim<D>: BodyDim<D>,
{
    let case = seawall_case::parse_str(text, file, sets)?;
    Ok(case.build::<D>()?)
}

/// The validation of the case `(name, text, file)` in `D` dimensions with the overrides
/// `sets`.
fn validate_case<const D: usize>(
    (name, case, file): (&str, &str, &str),
    out: &Path,
    sets: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError>
where
    Dim<D>: BodyDim<D>,
{
    // The set-up, from the scene before the run takes its particles.
    let probe = build::<D>(case, file, sets)?;
    let level = still_water_level(&probe)?;
    let depth = level - tank(&probe)?.0[D - 1];
    let size = box_size(body(&probe, "box")?)?;
    let (length, height) = (size[0], size[D - 1]);
    // The case's two elevation gauges, their distances from the end wall.
    let names = gauges_where(&probe, |k| matches!(k, GaugeKind::Elevation { .. }));
    let [near, far] = names[..] else {
        return Err(cannot_analyse(format!(
            "{name}: expected two elevation gauges, found {}",
            names.len()
        )));
    };
    let end_wall = tank(&probe)?.0[0];
    let gauges = [
        gauge_point(&probe, near)?[0] - end_wall,
        gauge_point(&probe, far)?[0] - end_wall,
    ];
    let (scene, report) = run_case::<D>(case, file, sets, out, ctl)?;
    let dp = scene.params.dp;
    // The gauges read the surface elevation z; eta is its rise above the still water.
    let eta: Vec<Vec<(f64, f64)>> = [near, far]
        .iter()
        .map(|g| elevation_gauge(out, g).map(|s| s.iter().map(|&(t, z)| (t, z - level)).collect()))
        .collect::<Result<_, _>>()?;

    let body = read_csv(&out.join("bodies").join("box.csv"))?;
    let t = body.column("time_s")?;
    // The vertical axis: y in 2D, z in 3D.
    let vertical = ["com_y_m", "com_z_m"][D - 2];
    let y = body.column(vertical)?;
    let penetration: Vec<(f64, f64)> = t
        .iter()
        .zip(y)
        .map(|(&ti, &yi)| (ti, level - (yi - 0.5 * height)))
        .collect();
    // At the bed: within half a spacing of the deepest the wall contact allows (2h off the
    // floor).
    let deepest = depth - 2.0 * scene.params.h;
    let at_bed = penetration
        .iter()
        .find(|(_, p)| *p >= deepest - 0.5 * dp)
        .map(|(ti, _)| *ti);
    let bound = 3.0 * length * length / (16.0 * depth);
    let crests: Vec<(f64, f64)> = eta.iter().map(|s| first_crest(s, depth)).collect();
    // The crest's speed between the gauges against the solitary-wave celerity
    // sqrt(g (D + A)) for the mean crest height (Boussinesq / Rayleigh).
    let g = scene.params.gravity[D - 1].abs();
    let celerity = (gauges[1] - gauges[0]) / (crests[1].0 - crests[0].0);
    let solitary = (g * (depth + 0.5 * (crests[0].1 + crests[1].1))).sqrt();
    let passed =
        at_bed.is_some() && report.escaped_particles == 0 && crests.iter().all(|c| c.1 > 0.0);

    surge_chart(
        &out.join("penetration.svg"),
        &format!("Box drop: penetration below the still water (bed at {depth} m), dp = {dp} m"),
        &penetration,
        "box bottom depth, seawall",
        &[],
        "t [s]",
        "penetration [m]",
    )?;
    let labels = gauges.map(|x| format!("gauge at x = {x} m"));
    let refs: [(&str, &[(f64, f64)]); 1] = [(&labels[1], &eta[1])];
    surge_chart(
        &out.join("gauges.svg"),
        &format!(
            "Box drop: free surface at the gauges; crests A/D = {:.3}, {:.3} (bound {:.2})",
            crests[0].1 / depth,
            crests[1].1 / depth,
            bound / depth
        ),
        &eta[0],
        &labels[0],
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
        "crest_over_depth": crests.iter().map(|c| c.1 / depth).collect::<Vec<_>>(),
        "gauges_m": gauges,
        "volume_bound_m": bound,
        "crest_celerity_m_per_s": celerity,
        "solitary_celerity_m_per_s": solitary,
        "celerity_error": celerity / solitary - 1.0,
        "passed": passed,
        "dp_m": dp,
    });
    write_metrics(out, name, &format!("dp = {dp} m"), metrics, &report)?;
    println!(
        "  box at the bed at {}; {} particles crossed a wall or entered a body; first crests A/D = {:.3} at \
         {:.2} s (x = {} m), {:.3} at {:.2} s (x = {} m); single solitary wave bound {:.3}: {}",
        at_bed.map_or("never".into(), |t| format!("t = {t:.3} s")),
        report.escaped_particles,
        crests[0].1 / depth,
        crests[0].0,
        gauges[0],
        crests[1].1 / depth,
        crests[1].0,
        gauges[1],
        bound / depth,
        crate::runner::targets_word(passed)
    );
    println!(
        "  crest speed between the gauges {celerity:.3} m/s; sqrt(g (D + A)) = {solitary:.3} m/s \
         ({:+.1} %)",
        (celerity / solitary - 1.0) * 100.0
    );
    println!("  wrote {}", out.join("metrics.json").display());
    Ok(passed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scenes_give_the_readme_set_up() {
        for (name, text) in [("box_drop_2d", SPEC), ("box_drop_3d", SPEC_3D)] {
            assert_eq!(spec(name, text).unwrap().quick.set.len(), 1, "{name}");
        }
        // D = 0.2 m, the 0.3 m box, gauges 1 and 2 m from the end wall; in 3D a 0.4 m tank.
        let s = build::<2>(CASE, FILE, &[]).unwrap();
        assert_eq!(still_water_level(&s).unwrap(), 0.2);
        assert_eq!(box_size(body(&s, "box").unwrap()).unwrap(), [0.3, 0.3]);
        let x = |s: &Scene<2>, g| gauge_point(s, g).unwrap()[0];
        assert_eq!([x(&s, "eta_1m"), x(&s, "eta_2m")], [1.0, 2.0]);
        let s = build::<3>(CASE_3D, FILE_3D, &[]).unwrap();
        assert_eq!(still_water_level(&s).unwrap(), 0.2);
        assert_eq!(tank(&s).unwrap().1[1], 0.4);
    }
}
