//! Study 1: a CFL ladder per integrator on the dam break, past the limit.

use std::path::Path;

use serde_json::json;

use super::{Class, Ctx, DAM_BREAK, Measured, Study, classify, grid, run_grid, run_point, with};
use crate::error::{ValidateError, malformed};

/// Study 1: the largest change of the relative energy drift from the smallest CFL's.
const DRIFT_TOLERANCE: f64 = 0.01;

/// Study 1: a CFL ladder per integrator on the dam break; the indicator is the relative
/// energy drift of `summary.json`. The case format refuses CFL > 1, so the CFL is set on
/// the built scene (the `time.cfl=` overrides are taken out of the case's).
pub fn cfl(ctx: &Ctx) -> Result<Study, ValidateError> {
    let grid = grid(ctx, "cfl")?;
    let base = DAM_BREAK.base(ctx);
    let mut measure =
        |_: (usize, usize), sets: &[String], dir: &Path| -> Result<Measured, ValidateError> {
            let (cfls, rest): (Vec<String>, Vec<String>) = sets
                .iter()
                .cloned()
                .partition(|s| s.starts_with("time.cfl="));
            let mut scene = DAM_BREAK.build(&with(&base, &rest))?;
            if let Some(c) = cfls.last() {
                scene.params.cfl = c["time.cfl=".len()..]
                    .parse()
                    .map_err(|e| malformed(format!("{c}: {e}")))?;
            }
            let ended = run_point(ctx, &mut scene, dir, &mut |_| {})?;
            let drift = ended.summary["diagnostics"]["relative_energy_drift"].as_f64();
            Ok(Measured {
                class: classify(&ended.error, true),
                indicator: drift,
                steps: ended.steps,
                error: ended.error,
                extra: json!({"relative_energy_drift": drift}),
            })
        };
    let mut points = run_grid(ctx, "cfl", &grid, &mut measure)?;
    // Inaccurate: the drift moved by more than DRIFT_TOLERANCE from the smallest CFL's, which
    // is known only once the row has run: the point's line above said stable, so say it again.
    for row in 0..grid.rows.len() {
        let reference = points
            .iter()
            .find(|p| p.cell == (row, 0) && p.measured.class == Class::Stable)
            .and_then(|p| p.measured.indicator);
        for p in points.iter_mut().filter(|p| p.cell.0 == row) {
            if let (Some(r), Some(d), Class::Stable) =
                (reference, p.measured.indicator, p.measured.class)
                && (d - r).abs() > DRIFT_TOLERANCE
            {
                p.measured.class = Class::Inaccurate;
                println!(
                    "  cfl: {} / {}: inaccurate (its drift {d:.4e} is more than \
                     {DRIFT_TOLERANCE} from the smallest CFL's, {r:.4e})",
                    grid.rows[row].label, grid.cols[p.cell.1].label
                );
            }
        }
    }
    Ok(Study {
        name: "cfl",
        title: "1. CFL per integrator (dam break)".into(),
        indicator: "relative energy drift",
        criterion: format!(
            "inaccurate if the relative energy drift differs from the smallest CFL's by more \
             than {DRIFT_TOLERANCE}"
        ),
        axes: ("integrator", "CFL"),
        rows: grid.rows,
        cols: grid.cols,
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use seawall_run::Interrupt;

    #[test]
    fn the_quick_cfl_ladder_is_stable_at_the_recommended_cfl_and_diverges_at_three() {
        let dir = tempfile::tempdir().unwrap();
        let ctx = Ctx {
            out: dir.path().to_path_buf(),
            quick: true,
            quick_sets: crate::stability::quick_sets().unwrap(),
            overrides: Vec::new(),
            interrupt: Interrupt::new(),
        };
        let study = cfl(&ctx).unwrap();
        let class = |row: usize, cfl: &str| {
            let col = study.cols.iter().position(|c| c.label == cfl).unwrap();
            let p = study.points.iter().find(|p| p.cell == (row, col)).unwrap();
            (p.measured.class, p.measured.error.clone())
        };
        for row in 0..2 {
            assert_eq!(class(row, "0.2"), (Class::Stable, None), "row {row}");
            let (c, error) = class(row, "3");
            assert_eq!(c, Class::Unstable, "row {row}");
            // The blow-up is caught by the density band or, when a particle is thrown
            // through a wall first, by the penetration check.
            let error = error.unwrap();
            assert!(
                error.contains("outside the band") || error.contains("crossed walls[0]"),
                "{error}"
            );
        }
        assert!(study.passed());
        let text = super::super::output::csv(std::slice::from_ref(&study));
        assert_eq!(text.lines().count(), 1 + study.points.len());
        assert!(
            text.lines()
                .any(|l| l.starts_with("cfl,leapfrog,3,") && l.contains(",unstable,")),
            "{text}"
        );
    }
}
