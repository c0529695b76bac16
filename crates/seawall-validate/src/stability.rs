//! `seawall validate stability`: every method pushed to where it breaks. Seven studies, each a
//! grid of settings on a small 2D case run in-process one after another (see
//! `validation/stability/README.md`); every run is a point classified stable, unstable (it
//! diverged: the run's error names the criterion) or inaccurate (the study's accuracy
//! criterion failed). Writes `stability.csv`, `metrics.json` and `stability_map.svg`.

mod cfl;
mod chart;
mod noise;
mod output;
mod penetration;
mod rest;
mod sound;
pub mod tensile;
mod viscosity;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use seawall_case::Scene;
use seawall_fluid::Simulation;
use serde::Deserialize;
use serde_json::Value;

use crate::error::{ValidateError, cannot_analyse, io, malformed};
use crate::runner::{Control, Resume};
use crate::spec::{Nothing, Spec};
use seawall_run::frames::write_json;
use seawall_run::{Interrupt, RunError, RunOptions};

/// The studies keep their indicators in memory during the runs.
const RESUME: Resume = Resume::Refused {
    case: "stability",
    what: "each study's indicator",
};
/// The study's `validation.yaml`.
pub const SPEC: &str = include_str!("../../../validation/stability/validation.yaml");

/// The coarse dam break (studies 1, 2, 6).
const DAM_BREAK: CaseFile = CaseFile {
    text: include_str!("../../../validation/stability/case_dam_break.yaml"),
    file: concat!(
        env!("SEAWALL_REPOSITORY"),
        "/validation/stability/case_dam_break.yaml"
    ),
    stem: "case_dam_break",
};
/// The still tank (studies 3, 5, 6).
const STILL_TANK: CaseFile = CaseFile {
    text: include_str!("../../../validation/stability/case_still_tank.yaml"),
    file: concat!(
        env!("SEAWALL_REPOSITORY"),
        "/validation/stability/case_still_tank.yaml"
    ),
    stem: "case_still_tank",
};
/// The block thrown at a wall (study 4).
const WALL_IMPACT: CaseFile = CaseFile {
    text: include_str!("../../../validation/stability/case_wall_impact.yaml"),
    file: concat!(
        env!("SEAWALL_REPOSITORY"),
        "/validation/stability/case_wall_impact.yaml"
    ),
    stem: "case_wall_impact",
};

/// An embedded case file, the name its errors carry and its stem, which names its quick
/// overrides in `validation.yaml`.
#[derive(Clone, Copy)]
struct CaseFile {
    text: &'static str,
    file: &'static str,
    stem: &'static str,
}

/// The quick run's overrides of each case (`quick.cases` of `validation.yaml`), which names
/// every case and only those.
pub fn quick_sets() -> Result<BTreeMap<String, Vec<String>>, ValidateError> {
    let file = "validation/stability/validation.yaml";
    let spec: Spec<Nothing, Studies> = Spec::parse(SPEC, file)?;
    let mut stems = [DAM_BREAK, STILL_TANK, WALL_IMPACT].map(|c| c.stem);
    stems.sort_unstable();
    if !spec.quick.cases.keys().eq(stems) {
        return Err(cannot_analyse(format!(
            "{file}: quick.cases must name the cases {stems:?}, found {:?}",
            spec.quick.cases.keys().collect::<Vec<_>>()
        )));
    }
    Ok(spec.quick.cases)
}

impl CaseFile {
    /// The overrides every run of this case starts from: its quick run's with `--quick`.
    fn base(&self, ctx: &Ctx) -> Vec<String> {
        ctx.quick_sets.get(self.stem).cloned().unwrap_or_default()
    }

    /// The scene of this case with the overrides `sets`.
    fn build(&self, sets: &[String]) -> Result<Scene<2>, ValidateError> {
        let case = seawall_case::parse_str(self.text, self.file, sets)?;
        Ok(case.build::<2>()?)
    }
}

/// How a point ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// Ran to the end and met the study's accuracy criterion.
    Stable,
    /// Diverged: a check stopped the run.
    Unstable,
    /// Ran to the end but failed the study's accuracy criterion.
    Inaccurate,
}

impl Class {
    /// The name in `stability.csv` and `metrics.json`.
    pub fn name(self) -> &'static str {
        match self {
            Class::Stable => "stable",
            Class::Unstable => "unstable",
            Class::Inaccurate => "inaccurate",
        }
    }
}

/// One setting of a grid axis: its label and the `--set` overrides it stands for.
#[derive(Clone, Debug)]
pub struct Setting {
    /// Label in the table and on the chart's axis.
    pub label: String,
    /// `KEY=VALUE` overrides.
    pub sets: Vec<String>,
}

/// The `analysis:` of `validation.yaml`: each study's grid, by the study's name.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Studies {
    studies: BTreeMap<String, GridSpec>,
}

/// A study's grid in `validation.yaml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridSpec {
    rows: Vec<AxisEntry>,
    cols: Vec<AxisEntry>,
    /// The recommended cells, as (row label, column label).
    recommended: Vec<[String; 2]>,
}

/// A row or column of a grid in `validation.yaml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisEntry {
    label: String,
    #[serde(default)]
    set: Vec<String>,
    /// Only in the full run, not the quick one.
    #[serde(default)]
    full: bool,
}

/// A study's grid as run: its rows and columns, and the cells of its recommended settings.
struct Grid {
    rows: Vec<Setting>,
    cols: Vec<Setting>,
    recommended: Vec<(usize, usize)>,
}

/// The grid of the study `name` from `validation.yaml`, without its full-run-only settings
/// when `ctx` is quick.
fn grid(ctx: &Ctx, name: &str) -> Result<Grid, ValidateError> {
    let file = "validation/stability/validation.yaml";
    let spec: Spec<Nothing, Studies> = Spec::parse(SPEC, file)?;
    let g = spec
        .analysis()?
        .studies
        .get(name)
        .ok_or_else(|| malformed(format!("{file}: analysis.studies has no `{name}`")))?;
    let axis = |entries: &[AxisEntry]| -> Vec<Setting> {
        entries
            .iter()
            .filter(|e| !(ctx.quick && e.full))
            .map(|e| Setting {
                label: e.label.clone(),
                sets: e.set.clone(),
            })
            .collect()
    };
    let (rows, cols) = (axis(&g.rows), axis(&g.cols));
    let at = |axis: &[Setting], label: &str| {
        axis.iter().position(|s| s.label == label).ok_or_else(|| {
            malformed(format!(
                "{file}: analysis.studies.{name}.recommended: no `{label}` in the grid"
            ))
        })
    };
    let recommended = g
        .recommended
        .iter()
        .map(|[r, c]| Ok((at(&rows, r)?, at(&cols, c)?)))
        .collect::<Result<_, ValidateError>>()?;
    Ok(Grid {
        rows,
        cols,
        recommended,
    })
}

/// What a study measured at one point.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The classification.
    pub class: Class,
    /// The study's indicator; for a run that diverged, as far as it got (None where it
    /// diverged before it could be measured).
    pub indicator: Option<f64>,
    /// Steps after t = 0.
    pub steps: u64,
    /// The run's error, where it diverged.
    pub error: Option<String>,
    /// Further measures of the study, for `metrics.json`.
    pub extra: Value,
}

/// One point of a study.
#[derive(Clone, Debug)]
pub struct Point {
    /// Index of its row and column in the study's grid.
    pub cell: (usize, usize),
    /// Every override of the point: the row's, the column's, then the user's.
    pub settings: Vec<String>,
    /// What was measured.
    pub measured: Measured,
    /// Wall time of the whole point: set-up, relaxation, step loop and output \[s\].
    pub wall_seconds: f64,
    /// Whether this is a recommended setting (the defaults of the case format), whose
    /// point must be stable.
    pub recommended: bool,
}

/// A finished study: its grid and its points.
#[derive(Clone, Debug)]
pub struct Study {
    /// Short name (the `study` column of `stability.csv`).
    pub name: &'static str,
    /// Title of its chart panel.
    pub title: String,
    /// What the indicator is, with its unit.
    pub indicator: &'static str,
    /// The accuracy criterion, in words.
    pub criterion: String,
    /// Label of the row and column axes.
    pub axes: (&'static str, &'static str),
    /// The rows of the grid.
    pub rows: Vec<Setting>,
    /// The columns.
    pub cols: Vec<Setting>,
    /// The points, row by row.
    pub points: Vec<Point>,
}

impl Study {
    /// Whether every recommended point is stable.
    pub fn passed(&self) -> bool {
        self.points
            .iter()
            .filter(|p| p.recommended)
            .all(|p| p.measured.class == Class::Stable)
    }
}

/// What every study needs: where to write, whether quick, and the user's overrides.
pub struct Ctx {
    /// The validation's output directory.
    pub out: PathBuf,
    /// Coarse and short, fewer points (CI).
    pub quick: bool,
    /// The quick run's overrides of each case, by its stem; none without `--quick`.
    pub quick_sets: BTreeMap<String, Vec<String>>,
    /// Overrides of every run (`--set`), applied after the study's own.
    pub overrides: Vec<String>,
    /// Stops the studies' runs when triggered.
    pub interrupt: Interrupt,
}

/// How a run ended: its error where it diverged, and its summary.
struct Ended {
    error: Option<String>,
    steps: u64,
    summary: Value,
}

/// Run `scene` into `out` (frames, summary), `probe` seeing every step; a run that
/// diverges (also in the relaxation) is a result, any other failure an error.
fn run_point(
    ctx: &Ctx,
    scene: &mut Scene<2>,
    out: &Path,
    probe: &mut dyn FnMut(&Simulation<2>),
) -> Result<Ended, ValidateError> {
    let opts = RunOptions {
        quiet: true,
        interrupt: ctx.interrupt.clone(),
        overwrite: true,
        ..RunOptions::new(out)
    };
    let error = match seawall_run::run_scene(scene, &opts, probe) {
        Ok(_) => None,
        Err(e @ (RunError::Diverged(_) | RunError::Relaxation(_))) => Some(e.to_string()),
        Err(e) => {
            return Err(cannot_analyse(format!(
                "{}: {}",
                out.display(),
                RESUME.error(e)
            )));
        }
    };
    let path = out.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(io(&path))?;
    let summary: Value =
        serde_json::from_str(&text).map_err(|e| malformed(format!("{}: {e}", path.display())))?;
    Ok(Ended {
        error,
        steps: summary["steps"].as_u64().unwrap_or(0),
        summary,
    })
}

/// A study's measurement of one point: from its cell (row, column), overrides and run
/// directory to what it measured.
type Measure<'a> =
    dyn FnMut((usize, usize), &[String], &Path) -> Result<Measured, ValidateError> + 'a;

/// Run every point of `grid` with `measure`, which gets the point's cell, overrides and run
/// directory, and print a line each.
fn run_grid(
    ctx: &Ctx,
    name: &'static str,
    grid: &Grid,
    measure: &mut Measure,
) -> Result<Vec<Point>, ValidateError> {
    let (rows, cols, recommended) = (&grid.rows, &grid.cols, &grid.recommended);
    let mut points = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for (j, col) in cols.iter().enumerate() {
            let mut settings: Vec<String> = row.sets.iter().chain(&col.sets).cloned().collect();
            settings.extend(ctx.overrides.iter().cloned());
            let dir = ctx.out.join(name).join(format!("r{i}_c{j}"));
            let t0 = Instant::now();
            let measured = measure((i, j), &settings, &dir)?;
            let wall_seconds = t0.elapsed().as_secs_f64();
            println!(
                "  {name}: {} / {}: {} (indicator {}, {} steps, {wall_seconds:.2} s){}",
                row.label,
                col.label,
                measured.class.name(),
                measured
                    .indicator
                    .map_or("none".into(), |v| format!("{v:.4e}")),
                measured.steps,
                measured
                    .error
                    .as_ref()
                    .map_or(String::new(), |e| format!(": {e}"))
            );
            points.push(Point {
                cell: (i, j),
                settings,
                measured,
                wall_seconds,
                recommended: recommended.contains(&(i, j)),
            });
        }
    }
    Ok(points)
}

/// `base` followed by `sets`.
fn with(base: &[String], sets: &[String]) -> Vec<String> {
    base.iter().chain(sets).cloned().collect()
}

/// Unstable where the run diverged (`error`), else stable or inaccurate by `accurate`.
fn classify(error: &Option<String>, accurate: bool) -> Class {
    match (error, accurate) {
        (Some(_), _) => Class::Unstable,
        (None, true) => Class::Stable,
        (None, false) => Class::Inaccurate,
    }
}

/// `Some(v)` within `tolerance` in magnitude.
fn within(v: Option<f64>, tolerance: f64) -> bool {
    v.is_some_and(|v| v.abs() <= tolerance)
}

/// Every study, in order.
fn all(ctx: &Ctx) -> Result<Vec<Study>, ValidateError> {
    Ok(vec![
        cfl::cfl(ctx)?,
        sound::sound(ctx)?,
        viscosity::viscosity(ctx)?,
        penetration::penetration(ctx)?,
        rest::rest(ctx)?,
        noise::noise(ctx)?,
        tensile::tensile(ctx)?,
    ])
}

/// Run every study into `out`; returns whether every recommended setting is stable.
pub fn validate(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError> {
    RESUME.check(ctl)?;
    let quick_sets = quick_sets()?;
    let ctx = Ctx {
        out: out.to_path_buf(),
        quick,
        quick_sets: if quick { quick_sets } else { BTreeMap::new() },
        overrides: overrides.to_vec(),
        interrupt: ctl.interrupt.clone(),
    };
    let t0 = Instant::now();
    let studies = all(&ctx)?;
    let wall = t0.elapsed().as_secs_f64();
    std::fs::create_dir_all(out).map_err(io(&out))?;
    seawall_vtk::write_atomic(&out.join("stability.csv"), output::csv(&studies).as_bytes())
        .map_err(io(&out.join("stability.csv")))?;
    write_json(
        &out.join("metrics.json"),
        &output::metrics(&studies, quick, wall),
    )
    .map_err(io(&out.join("metrics.json")))?;
    chart::stability_map(&out.join("stability_map.svg"), &studies)?;
    let passed = studies.iter().all(Study::passed);
    for s in &studies {
        println!(
            "stability {}: recommended settings {}",
            s.name,
            if s.passed() { "stable" } else { "NOT stable" }
        );
    }
    println!(
        "stability: {} points in {wall:.1} s; all targets: {}",
        studies.iter().map(|s| s.points.len()).sum::<usize>(),
        crate::runner::targets_word(passed)
    );
    println!("  wrote {}", out.join("stability.csv").display());
    Ok(passed)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every study's grid in `validation.yaml`, quick and full: its size, and the cells of
    /// its recommended settings by label.
    #[test]
    fn every_study_has_its_grid_and_recommended_cells() {
        let ctx = |quick| Ctx {
            out: PathBuf::new(),
            quick,
            quick_sets: BTreeMap::new(),
            overrides: Vec::new(),
            interrupt: Interrupt::new(),
        };
        // (study, quick rows x cols, full rows x cols, recommended (row, column) labels)
        let expected = [
            (
                "cfl",
                (2, 3),
                (2, 11),
                vec![("leapfrog", "0.2"), ("predictor-corrector", "0.2")],
            ),
            ("sound", (1, 3), (1, 5), vec![("dam break", "10")]),
            ("viscosity", (4, 2), (9, 2), vec![("α = 0.1", "no XSPH")]),
            (
                "penetration",
                (3, 2),
                (3, 3),
                vec![("Adami et al.", "10 m/s")],
            ),
            (
                "rest",
                (1, 2),
                (1, 2),
                vec![("recommended settings", "leapfrog")],
            ),
            (
                "noise",
                (2, 2),
                (2, 2),
                vec![
                    ("still tank", "Fourtakas δ = 0.1"),
                    ("dam break", "Fourtakas δ = 0.1"),
                ],
            ),
            (
                "tensile",
                (2, 1),
                (2, 1),
                vec![("artificial stress ε = 0.2, n = 4", "patch under tension")],
            ),
        ];
        for (name, quick, full, recommended) in expected {
            for (q, size) in [(true, quick), (false, full)] {
                let g = grid(&ctx(q), name).unwrap_or_else(|e| panic!("{name}: {e}"));
                assert_eq!((g.rows.len(), g.cols.len()), size, "{name}, quick {q}");
                let labels: Vec<(&str, &str)> = g
                    .recommended
                    .iter()
                    .map(|&(r, c)| (g.rows[r].label.as_str(), g.cols[c].label.as_str()))
                    .collect();
                assert_eq!(labels, recommended, "{name}, quick {q}");
            }
        }
        assert!(grid(&ctx(true), "no_such_study").is_err());
    }
}
