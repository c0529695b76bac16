//! The analysis a validation states as data, under `comparisons:` in its `validation.yaml`:
//! each a gauge of the case, scaled to its reference's units by expressions of the scene's
//! [`facts`], against reference records from the validation's `reference/`, with the figures
//! it judges against a tolerance or reports. A validation they cover needs no code of its own.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::SystemTime;

use exmex::prelude::*;
use seawall_boundary::{BodyDim, Dim};
use seawall_case::Scene;
use serde::Deserialize;
use serde_json::{Value, json};

use crate::chart::{Panel, line_panels, lines_chart};
use crate::error::{ValidateError, cannot_analyse, io, malformed};
use crate::facts::{gauge, tank};
use crate::metrics::{
    best_shift, first_crossing, mean_abs_error, mean_abs_rel_error, peak, time_average,
};
use crate::reference::read_csv;
use crate::registry::Folder;
use crate::runner::{Control, print_verdict, run_case, stopped_run, targets_word, write_metrics};
use crate::spec::Spec;
use seawall_run::frames::write_json;

/// One gauge of the case against its references.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Comparison {
    /// The case's gauge.
    pub gauge: String,
    /// The column of its CSV compared.
    pub column: String,
    /// A dry sample (an empty field): left out, or compared as zero.
    #[serde(default)]
    pub dry: Dry,
    /// The gauge's time in the references' units: an expression of `t` \[s\] and the facts.
    #[serde(default = "plain_time")]
    pub time: String,
    /// The gauge's value in the references' units: an expression of `v` and the facts.
    #[serde(default = "plain_value")]
    pub value: String,
    /// The reference records, drawn on the chart; each figure compares with one of them.
    pub references: Vec<Reference>,
    /// The figures compared.
    pub figures: Vec<Figure>,
    /// The chart of the record and its references.
    pub chart: ChartSpec,
}

fn plain_time() -> String {
    "t".into()
}

fn plain_value() -> String {
    "v".into()
}

/// What a dry gauge sample (an empty field) reads as.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dry {
    /// Left out: the front gauge before the water reaches the floor.
    #[default]
    Skip,
    /// Zero, the compared value: no water over an elevation gauge, no pressure on a dry
    /// sensor.
    Zero,
}

/// A reference record: two columns of a CSV file in the validation's `reference/`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// The file, in `reference/`.
    pub file: String,
    /// Its time column.
    pub time: String,
    /// Its value column.
    pub value: String,
    /// Its legend.
    pub label: String,
}

/// A figure of the record compared with the same figure of a reference (the first unless
/// `against` names another).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Figure {
    /// What is compared.
    pub figure: Measure,
    /// The key of `metrics.json` holding the error.
    pub key: String,
    /// The largest absolute error that meets the target; without it the figure is reported,
    /// not judged.
    #[serde(default)]
    pub tolerance: Option<f64>,
    /// The key of `metrics.json` repeating the tolerance.
    #[serde(default)]
    pub target_key: Option<String>,
    /// The window of [`Measure::Mean`], in the references' time.
    #[serde(default)]
    pub window: Option<(f64, f64)>,
    /// The value that [`Measure::Arrival`] waits for.
    #[serde(default)]
    pub threshold: Option<f64>,
    /// The reference points compared, by time: up to this (default: the run's end).
    #[serde(default)]
    pub up_to: Option<f64>,
    /// The time shifts `[lo, hi, step]` of [`Measure::MeanAbsRelative`], the record delayed
    /// by the one that gives the smallest error.
    #[serde(default)]
    pub shift: Option<(f64, f64, f64)>,
    /// The key of `metrics.json` holding that shift.
    #[serde(default)]
    pub shift_key: Option<String>,
    /// The reference compared with, by its index in `references`.
    #[serde(default)]
    pub against: usize,
    /// A time ([`Measure::PeakTime`], [`Measure::Arrival`]) compared as a relative error,
    /// not a difference.
    #[serde(default)]
    pub relative: bool,
}

impl Figure {
    /// Its name in the charts and the report.
    fn label(&self) -> &'static str {
        self.figure.label()
    }

    /// Whether its error is relative.
    fn is_relative(&self) -> bool {
        match self.figure {
            Measure::Peak | Measure::Mean | Measure::MeanAbsRelative => true,
            Measure::PeakTime | Measure::Arrival => self.relative,
            Measure::MeanAbs => false,
        }
    }

    /// The error of the record's figure `s` against the reference's `r`: relative, or the
    /// difference.
    fn error(&self, s: f64, r: f64) -> f64 {
        match self.is_relative() {
            true => (s - r) / r,
            false => s - r,
        }
    }

    /// `e` as the report prints an error of this figure: relative ones in per cent, signed
    /// where the error has a sign.
    fn show(&self, e: f64) -> String {
        match (self.is_relative(), self.figure) {
            (true, Measure::MeanAbsRelative) => format!("{:.2} %", 100.0 * e),
            (true, _) => format!("{:+.2} %", 100.0 * e),
            (false, Measure::MeanAbs) => format!("{e:.4}"),
            (false, _) => format!("{e:+.3}"),
        }
    }

    /// A tolerance of this figure as the report prints it.
    fn show_tolerance(&self, tol: f64) -> String {
        match (self.is_relative(), self.figure) {
            (true, _) => format!("{:.2} %", 100.0 * tol),
            (false, Measure::MeanAbs) => format!("{tol:.4}"),
            (false, _) => format!("{tol:.3}"),
        }
    }
}

/// The figures a comparison computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The largest value: its relative error.
    Peak,
    /// The time of the largest value: the difference.
    PeakTime,
    /// The time average over `window`: its relative error.
    Mean,
    /// The first time the record reaches `threshold`: the difference.
    Arrival,
    /// The mean of `|record - reference| / |reference|` over the reference points, the
    /// record interpolated at their times (after the best of `shift`, if given).
    MeanAbsRelative,
    /// The mean of `|record - reference|` over the reference points.
    MeanAbs,
}

impl Measure {
    /// Its name in the charts and the report.
    fn label(self) -> &'static str {
        match self {
            Measure::Peak => "peak",
            Measure::PeakTime => "peak time",
            Measure::Mean => "mean",
            Measure::Arrival => "arrival",
            Measure::MeanAbsRelative => "mean relative error",
            Measure::MeanAbs => "mean absolute error",
        }
    }
}

/// The chart of a comparison.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChartSpec {
    /// The SVG file in the output directory; comparisons naming the same file are its
    /// panels, in order.
    pub file: String,
    /// Its title, before the judged errors (of the first comparison drawn on it).
    #[serde(default)]
    pub title: String,
    /// The x axis' label (of the first comparison drawn on it).
    #[serde(default)]
    pub x: String,
    /// The y axis' label.
    pub y: String,
    /// The references drawn as markers (measured points) rather than lines, on a chart of
    /// one panel.
    #[serde(default)]
    pub markers: bool,
    /// Its range of the references' time (by default from t = 0 to the run's end).
    #[serde(default)]
    pub window: Option<(f64, f64)>,
}

/// How `metrics.json` and the charts state a run's resolution: `label = value` with the
/// value an expression of the facts, also written under `key`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Resolution {
    /// The key of `metrics.json`.
    pub key: String,
    /// Its expression.
    pub value: String,
    /// How it is written: `a/dp`.
    pub label: String,
}

/// The scene's facts the expressions may name: `g` (the magnitude of gravity), `dp`, `h`,
/// `rho0`, `c0`, `depth` (`fluid.depth`), `end` (the end time), the initial fill's bounds
/// `fill_x0`, `fill_x1`, `fill_y0`, … (its particles' extent plus `dp/2`), and the tank's
/// `tank_x0`, `tank_x1`, … where the scene has one.
pub fn facts<const D: usize>(scene: &Scene<D>) -> BTreeMap<String, f64> {
    let p = &scene.params;
    let mut f: BTreeMap<String, f64> = [
        ("g", p.gravity.iter().map(|g| g * g).sum::<f64>().sqrt()),
        ("dp", p.dp),
        ("h", p.h),
        ("rho0", p.rho0),
        ("c0", p.c0),
        ("depth", scene.depth),
        ("end", scene.end_time),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_owned(), v))
    .collect();
    let tank = tank(scene).ok();
    for (axis, name) in ["x", "y", "z"].iter().enumerate().take(D) {
        let coords = scene.positions.iter().map(|x| x[axis]);
        let lo = coords.clone().fold(f64::INFINITY, f64::min) - 0.5 * p.dp;
        let hi = coords.fold(f64::NEG_INFINITY, f64::max) + 0.5 * p.dp;
        f.insert(format!("fill_{name}0"), lo);
        f.insert(format!("fill_{name}1"), hi);
        if let Some((min, max)) = tank {
            f.insert(format!("tank_{name}0"), min[axis]);
            f.insert(format!("tank_{name}1"), max[axis]);
        }
    }
    f
}

/// An expression of `t`, `v` and the facts.
struct Expression {
    expr: FlatEx<f64>,
    /// Per variable of the expression (in its order): `t`, `v`, or a fact's value.
    slots: Vec<Slot>,
}

#[derive(Clone, Copy)]
enum Slot {
    T,
    V,
    Fact(f64),
}

impl Expression {
    /// `text`, read at `field` of `file`, over `facts`.
    fn parse(
        text: &str,
        field: &str,
        file: &str,
        facts: &BTreeMap<String, f64>,
    ) -> Result<Self, ValidateError> {
        let bad = |m: String| malformed(format!("{file}: {field}: `{text}`: {m}"));
        let expr = exmex::parse::<f64>(text).map_err(|e| bad(e.to_string()))?;
        let slots = expr
            .var_names()
            .iter()
            .map(|name| match name.as_str() {
                "t" => Ok(Slot::T),
                "v" => Ok(Slot::V),
                other => facts.get(other).map(|&v| Slot::Fact(v)).ok_or_else(|| {
                    bad(format!(
                        "no value called `{other}`: the names are t, v, {}",
                        facts.keys().cloned().collect::<Vec<_>>().join(", ")
                    ))
                }),
            })
            .collect::<Result<_, _>>()?;
        Ok(Self { expr, slots })
    }

    /// Its value at `t` and `v`.
    fn at(&self, t: f64, v: f64) -> f64 {
        let values: Vec<f64> = self
            .slots
            .iter()
            .map(|s| match *s {
                Slot::T => t,
                Slot::V => v,
                Slot::Fact(f) => f,
            })
            .collect();
        self.expr.eval(&values).unwrap_or(f64::NAN)
    }
}

/// `v` to four significant digits, as the resolution is written.
fn rounded(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return v.to_string();
    }
    let digits = 3 - v.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits);
    ((v * scale).round() / scale).to_string()
}

/// The run's resolution as `(key, value, text)`: the spec's, or `dp_m` and `dp = … m`.
fn resolution(
    spec: &Spec,
    file: &str,
    facts: &BTreeMap<String, f64>,
) -> Result<(String, f64, String), ValidateError> {
    match &spec.resolution {
        Some(r) => {
            let v = Expression::parse(&r.value, "resolution.value", file, facts)?.at(0.0, 0.0);
            Ok((r.key.clone(), v, format!("{} = {}", r.label, rounded(v))))
        }
        None => {
            let dp = facts["dp"];
            Ok(("dp_m".into(), dp, format!("dp = {dp} m")))
        }
    }
}

/// One figure's outcome.
struct Outcome {
    /// The record's figure and the reference's, where the figure is one of each.
    values: Option<(Option<f64>, Option<f64>)>,
    /// The error; `None` where either figure is missing.
    error: Option<f64>,
    /// The best shift, for a shifted comparison.
    shift: Option<f64>,
}

/// A figure of one record.
type Pick<'a> = dyn Fn(&[(f64, f64)]) -> Option<f64> + 'a;

/// The figure `f` of the record `sim` against `reference`, both in the references' units,
/// up to the scaled end `t_end`; `at` names the figure in errors.
fn outcome(
    f: &Figure,
    at: &str,
    sim: &[(f64, f64)],
    reference: &[(f64, f64)],
    t_end: f64,
) -> Result<Outcome, ValidateError> {
    let needs = |what: &str| malformed(format!("{at}: `{}` needs `{what}`", f.label()));
    let up_to = f.up_to.unwrap_or(t_end);
    let both = |g: &Pick<'_>| (g(sim), g(reference));
    let (values, error) = match f.figure {
        Measure::Peak | Measure::PeakTime => {
            let pick = |pts: &[(f64, f64)]| {
                peak(pts, up_to).map(|(t, v)| if f.figure == Measure::Peak { v } else { t })
            };
            (Some(both(&pick)), None)
        }
        Measure::Mean => {
            let (a, b) = f.window.ok_or_else(|| needs("window"))?;
            (Some(both(&|pts| time_average(pts, a, b))), None)
        }
        Measure::Arrival => {
            let threshold = f.threshold.ok_or_else(|| needs("threshold"))?;
            (Some(both(&|pts| first_crossing(pts, threshold))), None)
        }
        Measure::MeanAbsRelative => {
            let (st, sv): (Vec<f64>, Vec<f64>) = sim.iter().copied().unzip();
            let (rt, rv): (Vec<f64>, Vec<f64>) = reference.iter().copied().unzip();
            if let Some((lo, hi, step)) = f.shift {
                let (shift, e) = best_shift(&st, &sv, &rt, &rv, up_to, lo, hi, step);
                return Ok(Outcome {
                    values: None,
                    error: (!e.is_nan()).then_some(e),
                    shift: (!shift.is_nan()).then_some(shift),
                });
            }
            (None, mean_abs_rel_error(&st, &sv, &rt, &rv, up_to, 0.0))
        }
        Measure::MeanAbs => (None, mean_abs_error(sim, reference, up_to).map(|e| e.0)),
    };
    // A figure of each record: its error from the two.
    let error = match values {
        Some((s, r)) => s.zip(r).map(|(s, r)| f.error(s, r)),
        None => error,
    };
    Ok(Outcome {
        values,
        error,
        shift: None,
    })
}

/// The `(t, v)` record of the gauge column of `c` in the run in `out`, a dry sample as `c`
/// says, in the references' units.
fn record(
    out: &Path,
    c: &Comparison,
    time: &Expression,
    value: &Expression,
) -> Result<Vec<(f64, f64)>, ValidateError> {
    let series = read_csv(&out.join("gauges").join(format!("{}.csv", c.gauge)))?;
    let (ts, vs) = (series.column("time_s")?, series.column(&c.column)?);
    Ok(ts
        .iter()
        .zip(vs)
        .filter_map(|(&t, &v)| match (v.is_nan(), c.dry) {
            (true, Dry::Skip) => None,
            (true, Dry::Zero) => Some((time.at(t, 0.0), 0.0)),
            (false, _) => Some((time.at(t, v), value.at(t, v))),
        })
        .collect())
}

/// Run the validation `folder`, whose spec `spec` has `comparisons:`, into `out`; whether all
/// its judged figures meet their tolerances and no particle crossed a wall or entered a body.
pub fn validate(
    folder: &Folder,
    spec: &Spec,
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError> {
    let (text, file) = folder.case()?;
    let sets = spec.sets(quick, overrides);
    let case = seawall_case::parse_str(text, file, &sets)?;
    match case.dimension() {
        2 => compare::<2>(folder, spec, out, &sets, ctl),
        _ => compare::<3>(folder, spec, out, &sets, ctl),
    }
}

/// [`validate`] in `D` dimensions: run the case with the overrides `sets`, then compare.
fn compare<const D: usize>(
    folder: &Folder,
    spec: &Spec,
    out: &Path,
    sets: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError>
where
    Dim<D>: BodyDim<D>,
{
    let (text, file) = folder.case()?;
    let spec_file = folder.spec_file();
    let scene = seawall_case::parse_str(text, file, sets)?.build::<D>()?;
    let facts = facts(&scene);
    let started = SystemTime::now();
    // A run that stops early (not by an interrupt, which it resumes from) is compared up to
    // where it stopped, then reported as an error.
    let (t_stop, run) = match run_case::<D>(text, file, sets, out, ctl) {
        Ok((_, report)) => (scene.end_time, Ok(report)),
        Err(e @ ValidateError::Interrupted(_)) => return Err(e),
        Err(e) => match stopped_run(out, started) {
            Some((t, summary)) => (t, Err((e, summary))),
            None => return Err(e),
        },
    };
    let (res_key, res_value, res_text) = resolution(spec, &spec_file, &facts)?;
    let mut metrics = json!({
        "case": folder.name,
        "metric": spec.metric,
        "resolution": res_text,
        res_key: res_value,
    });
    let mut lines = Vec::new();
    let mut figures = serde_json::Map::new();
    let mut passed = run.as_ref().is_ok_and(|r| r.escaped_particles == 0);
    let mut charts: Vec<Chart> = Vec::new();
    for (i, c) in spec.comparisons.iter().enumerate() {
        let at = format!("{spec_file}: comparisons[{i}]");
        gauge(&scene, &c.gauge)?;
        let expression = |text: &str, field: &str| {
            Expression::parse(
                text,
                &format!("comparisons[{i}].{field}"),
                &spec_file,
                &facts,
            )
        };
        let (time, value) = (expression(&c.time, "time")?, expression(&c.value, "value")?);
        let sim = record(out, c, &time, &value)?;
        let t_end = time.at(t_stop, 0.0);
        let mut refs = Vec::new();
        for r in &c.references {
            let path = folder.dir().join("reference").join(&r.file);
            refs.push(read_csv(&path)?.pairs(&r.time, &r.value)?);
        }
        let mut judged = Vec::new();
        for f in &c.figures {
            let reference = refs.get(f.against).ok_or_else(|| {
                malformed(format!(
                    "{at}: figure `{}`: no reference {}",
                    f.key, f.against
                ))
            })?;
            let o = outcome(f, &format!("{at}.figures"), &sim, reference, t_end)?;
            let met = f
                .tolerance
                .map(|tol| o.error.is_some_and(|e| e.abs() <= tol));
            // A judged figure the record does not give (no impact before the end) is missed.
            if let Some(tol) = f.tolerance {
                passed &= met == Some(true);
                let e = o.error.map_or("-".into(), |e| f.show(e));
                judged.push(format!("{} {} {e}", c.gauge, f.label()));
                if let Some(k) = &f.target_key {
                    metrics[k] = json!(tol);
                }
            }
            metrics[&f.key] = json!(o.error);
            if let (Some(k), Some(s)) = (&f.shift_key, o.shift) {
                metrics[k] = json!(s);
            }
            let (s, r) = o.values.unwrap_or((None, None));
            figures.insert(
                f.key.clone(),
                json!({"gauge": c.gauge, "figure": f.label(), "reference": c.references[f.against].label,
                       "seawall_value": s, "reference_value": r, "error": o.error,
                       "shift": o.shift, "tolerance": f.tolerance}),
            );
            lines.push(figure_line(c, f, &o, s, r, met));
        }
        let mut curves = vec![(format!("seawall, {res_text}"), sim.clone())];
        curves.extend(c.references.iter().map(|r| r.label.clone()).zip(refs));
        let panel = (c.chart.y.clone(), curves);
        match charts.iter_mut().find(|g| g.spec.file == c.chart.file) {
            Some(g) => {
                g.panels.push(panel);
                g.judged.extend(judged);
            }
            None => charts.push(Chart {
                spec: c.chart.clone(),
                range: c.chart.window.unwrap_or((time.at(0.0, 0.0), t_end)),
                panels: vec![panel],
                judged,
            }),
        }
        write_record(out, c, &sim)?;
    }
    for chart in &charts {
        chart.draw(out)?;
    }
    metrics["figures"] = Value::Object(figures);
    metrics["passed"] = json!(passed);
    match run {
        Ok(report) => {
            write_metrics(out, folder.name, &res_text, metrics, &report)?;
            for l in lines {
                println!("{l}");
            }
            print_verdict(out, &report, passed);
            Ok(passed)
        }
        Err((e, summary)) => {
            metrics["run_error"] = json!(e.to_string());
            metrics["summary"] = summary;
            let path = out.join("metrics.json");
            write_json(&path, &metrics).map_err(io(&path))?;
            println!(
                "{}: {res_text}: the run stopped at t = {t_stop:.4} s; its record up to there:",
                folder.name
            );
            for l in lines {
                println!("{l}");
            }
            println!("  wrote {}", path.display());
            Err(cannot_analyse(format!(
                "{e} (the run did not reach the end)"
            )))
        }
    }
}

/// Curves as [`line_panels`] and [`lines_chart`] take them.
fn borrowed(curves: &[(String, Vec<(f64, f64)>)]) -> Vec<(&str, &[(f64, f64)])> {
    curves
        .iter()
        .map(|(l, pts)| (l.as_str(), pts.as_slice()))
        .collect()
}

/// A panel: its y label and its curves, the record then the references, each with its label.
type ChartPanel = (String, Vec<(String, Vec<(f64, f64)>)>);

/// A chart of one or more comparisons, one panel each.
struct Chart {
    /// The first comparison's chart.
    spec: ChartSpec,
    /// The x range.
    range: (f64, f64),
    /// Its panels.
    panels: Vec<ChartPanel>,
    /// The judged figures, as the title states them.
    judged: Vec<String>,
}

impl Chart {
    /// Writes it into `out`: one panel with `markers` as the record's line against the
    /// references' markers, else every panel's curves as lines over `range`.
    fn draw(&self, out: &Path) -> Result<(), ValidateError> {
        let title = match self.judged.is_empty() {
            true => self.spec.title.clone(),
            false => format!("{}: {}", self.spec.title, self.judged.join(", ")),
        };
        let path = out.join(&self.spec.file);
        if let ([(y, curves)], true) = (self.panels.as_slice(), self.spec.markers) {
            let curves = borrowed(curves);
            let (sim, refs) = curves.split_at(1);
            return lines_chart(&path, &title, sim, refs, &self.spec.x, y);
        }
        let panels: Vec<Panel> = self
            .panels
            .iter()
            .map(|(y, curves)| Panel {
                y_label: y,
                curves: borrowed(curves),
            })
            .collect();
        line_panels(&path, &title, &self.spec.x, self.range, &panels)
    }
}

/// The report's line of one figure.
fn figure_line(
    c: &Comparison,
    f: &Figure,
    o: &Outcome,
    s: Option<f64>,
    r: Option<f64>,
    met: Option<bool>,
) -> String {
    let num = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
    let mut line = format!("  {} {}: ", c.gauge, f.label());
    if o.values.is_some() {
        line += &format!("{} against {}, error ", num(s), num(r));
    }
    line += &o.error.map_or("-".into(), |e| f.show(e));
    if let Some(shift) = o.shift {
        line += &format!(" after the best shift {shift:.3}");
    }
    match (f.tolerance, met) {
        (Some(tol), Some(met)) => {
            let tol = f.show_tolerance(tol);
            line += &format!(" (target {tol}): {}", targets_word(met));
        }
        _ => line += " (reported)",
    }
    line
}

/// Writes the compared record of `c` as `<gauge>_compared.csv`, in the references' units
/// under the first reference's column names.
fn write_record(out: &Path, c: &Comparison, sim: &[(f64, f64)]) -> Result<(), ValidateError> {
    let (t, v) = c
        .references
        .first()
        .map_or(("t", "v"), |r| (r.time.as_str(), r.value.as_str()));
    let mut csv = format!("{t},{v}\n");
    for (t, v) in sim {
        csv.push_str(&format!("{t},{v}\n"));
    }
    let path = out.join(format!("{}_compared.csv", c.gauge));
    seawall_vtk::write_atomic(&path, csv.as_bytes()).map_err(io(&path))
}

/// Checks the comparisons of `folder`'s spec `spec` against the `facts` of its case, without a
/// run: every expression parses and names known values, every reference file has its columns,
/// every figure has what it needs and names a reference there is.
pub fn check(
    folder: &Folder,
    spec: &Spec,
    facts: &BTreeMap<String, f64>,
) -> Result<(), ValidateError> {
    let file = folder.spec_file();
    for (i, c) in spec.comparisons.iter().enumerate() {
        for (field, text) in [("time", &c.time), ("value", &c.value)] {
            Expression::parse(text, &format!("comparisons[{i}].{field}"), &file, facts)?;
        }
        for r in &c.references {
            let path = folder.dir().join("reference").join(&r.file);
            read_csv(&path)?.pairs(&r.time, &r.value)?;
        }
        let at = format!("{file}: comparisons[{i}].figures");
        for f in &c.figures {
            outcome(f, &at, &[], &[], 0.0)?;
            if f.against >= c.references.len() {
                return Err(malformed(format!(
                    "{at}: figure `{}`: against {}, but there are {} references",
                    f.key,
                    f.against,
                    c.references.len()
                )));
            }
        }
    }
    if let Some(r) = &spec.resolution {
        Expression::parse(&r.value, "resolution.value", &file, facts)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::Series;

    /// The points of the columns `time` and `value` of the CSV `text`.
    fn series(text: &str, time: &str, value: &str) -> Vec<(f64, f64)> {
        Series::parse("test", text, "test.csv")
            .unwrap()
            .pairs(time, value)
            .unwrap()
    }

    fn figure(yaml: &str) -> Figure {
        serde_saphyr::from_str(yaml).unwrap()
    }

    #[test]
    fn expressions_name_the_facts_and_refuse_unknown_names() {
        let facts: BTreeMap<String, f64> = [("g".to_owned(), 9.81), ("fill_x1".into(), 0.5)]
            .into_iter()
            .collect();
        let e = Expression::parse("t * sqrt(2 * g / fill_x1)", "time", "v.yaml", &facts).unwrap();
        assert_eq!(e.at(0.5, 0.0), 0.5 * (2.0 * 9.81 / 0.5f64).sqrt());
        let e = Expression::parse("v / a", "value", "v.yaml", &facts)
            .err()
            .unwrap()
            .to_string();
        assert!(
            e.contains(
                "v.yaml: value: `v / a`: no value called `a`: the names are t, v, fill_x1, g"
            ),
            "{e}"
        );
        let e = Expression::parse("t *", "time", "v.yaml", &facts)
            .err()
            .unwrap();
        assert!(e.to_string().starts_with("v.yaml: time: `t *`: "), "{e}");
    }

    #[test]
    fn the_figures_compare_peaks_means_arrivals_and_curves() {
        let reference = series("t,F\n0,0\n1,10\n2,4\n3,4\n", "t", "F");
        let sim = series("t,F\n0,0\n0.5,12\n2,5\n3,5\n", "t", "F");
        let peak = outcome(
            &figure("{figure: peak, key: k}"),
            "f",
            &sim,
            &reference,
            3.0,
        )
        .unwrap();
        assert_eq!(peak.values, Some((Some(12.0), Some(10.0))));
        assert!((peak.error.unwrap() - 0.2).abs() < 1e-12);
        let time = outcome(
            &figure("{figure: peak_time, key: k}"),
            "f",
            &sim,
            &reference,
            3.0,
        );
        assert_eq!(time.unwrap().error, Some(-0.5));
        let mean = figure("{figure: mean, key: k, window: [2.0, 3.0]}");
        let mean = outcome(&mean, "f", &sim, &reference, 3.0).unwrap();
        assert!((mean.error.unwrap() - 0.25).abs() < 1e-12);
        let arrival = figure("{figure: arrival, key: k, threshold: 5.0}");
        let arrival = outcome(&arrival, "f", &sim, &reference, 3.0).unwrap();
        // 5 is reached at t = 5/24 on the record and t = 0.5 on the reference.
        assert!((arrival.error.unwrap() - (5.0 / 24.0 - 0.5)).abs() < 1e-12);
        let abs = outcome(
            &figure("{figure: mean_abs, key: k}"),
            "f",
            &sim,
            &reference,
            3.0,
        );
        // At t = 0, 1, 2, 3 the record reads 0, 12 - 7/3, 5, 5 against 0, 10, 4, 4.
        let expected = (0.0 + 1.0 / 3.0 + 1.0 + 1.0) / 4.0;
        assert!((abs.unwrap().error.unwrap() - expected).abs() < 1e-12);
        let e = outcome(
            &figure("{figure: mean, key: k}"),
            "f",
            &sim,
            &reference,
            3.0,
        )
        .err()
        .unwrap()
        .to_string();
        assert_eq!(e, "f: `mean` needs `window`");
    }

    #[test]
    fn the_best_shift_finds_a_delayed_record() {
        let reference = series("T,Z\n1,1\n2,2\n3,3\n", "T", "Z");
        // The record runs 0.2 ahead of the reference: delayed by 0.2, it matches.
        let sim: Vec<(f64, f64)> = (0..=40)
            .map(|i| (0.1 * i as f64, 0.1 * i as f64 + 0.2))
            .collect();
        let f = figure("{figure: mean_abs_relative, key: k, up_to: 3.0, shift: [0.0, 0.3, 0.05]}");
        let o = outcome(&f, "f", &sim, &reference, 4.0).unwrap();
        assert!((o.shift.unwrap() - 0.2).abs() < 1e-9, "{:?}", o.shift);
        assert!(o.error.unwrap() < 1e-9);
        let unshifted = figure("{figure: mean_abs_relative, key: k, up_to: 3.0}");
        let e = outcome(&unshifted, "f", &sim, &reference, 4.0)
            .unwrap()
            .error
            .unwrap();
        assert!((e - (0.2 + 0.1 + 0.2 / 3.0) / 3.0).abs() < 1e-9, "{e}");
    }

    /// The reference of `folder`'s file `file`, columns `time` and `value`.
    fn reference(folder: &str, file: &str, time: &str, value: &str) -> Vec<(f64, f64)> {
        let dir = crate::registry::folder(folder).unwrap().dir();
        read_csv(&dir.join("reference").join(file))
            .unwrap()
            .pairs(time, value)
            .unwrap()
    }

    /// The figures the validations' READMEs give of their references.
    #[test]
    fn the_references_give_the_figures_their_readmes_state() {
        // Yeh & Petroff: peak 33.1 N at 0.396 s, about 9.6 N over 0.8-1.2 s.
        let force = reference(
            "box_impact_3d",
            "yeh_petroff_3d_force.csv",
            "t [s]",
            "F [N]",
        );
        let (t, f) = peak(&force, 1.2).unwrap();
        assert!(
            (f - 33.1).abs() < 0.05 && (t - 0.396).abs() < 0.0015,
            "{f} {t}"
        );
        let mean = time_average(&force, 0.8, 1.2).unwrap();
        assert!((mean - 9.6).abs() < 0.3, "{mean}");
        // Lobovsky's event 5 (the subset): plateau 0.707 (0.70695 over all 25 001 rows),
        // impact at T = 2.4446, peak 3.044 at T = 2.4546; the digitized P1: 0.635, 2.428.
        let file = "lobovsky_2014_H300_pressure_event5_subset.csv";
        let p1 = reference("lobovsky_2d", file, "t_sqrt_g_over_H", "P1_z3mm");
        assert_eq!(p1.len(), 3760);
        let plateau = time_average(&p1, 3.0, 5.5).unwrap();
        assert!((plateau - 0.70696).abs() < 1e-4, "{plateau}");
        let impact = first_crossing(&p1, 0.5).unwrap();
        assert!((impact - 2.4446).abs() < 1e-4, "{impact}");
        assert_eq!(peak(&p1, 10.0), Some((2.45462, 3.0441)));
        let file = "lobovsky_2014_H300_P1_pysph_digitized.csv";
        let d1 = reference("lobovsky_2d", file, "t_sqrt_g_over_H", "p_over_rhogH");
        let plateau = time_average(&d1, 3.0, 5.5).unwrap();
        assert!((plateau - 0.6353).abs() < 1e-4, "{plateau}");
        let impact = first_crossing(&d1, 0.5).unwrap();
        assert!((impact - 2.4279).abs() < 1e-4, "{impact}");
    }

    #[test]
    fn the_resolution_is_written_to_four_digits() {
        assert_eq!(rounded(0.05715 / 0.00142875), "40");
        assert_eq!(rounded(0.0028575), "0.002858");
        assert_eq!(rounded(12.5), "12.5");
    }
}
