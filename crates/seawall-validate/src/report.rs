//! `seawall validate all`: every validation in turn, then one report of them all,
//! `report.md` and `report.html` (the charts inline).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde_json::Value;

use crate::error::{ValidateError, io};
use crate::registry;
use crate::runner::Control;
use crate::spec::{Expect, Quick, Spec};

/// How one validation of the report ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// It met what was asked of it: its targets, or with `--quick` what its quick run
    /// checks.
    Met,
    /// It ran and missed a target that was asked of it.
    Missed,
    /// With `--quick`, it ran to its end, as its quick run asks; its targets were not
    /// judged at that resolution.
    Ran,
    /// It could not run to its end (a diverged run, a missing reference, an output that
    /// cannot be written).
    Error(String),
}

impl Verdict {
    /// The verdict of a validation whose run returned `result` (whether all its targets
    /// were met), with `--quick` against what its quick run is asked to do.
    pub fn of(result: &Result<bool, ValidateError>, quick: Option<Expect>) -> Verdict {
        match (result, quick) {
            (Err(e), _) => Verdict::Error(e.to_string()),
            (Ok(true), _) => Verdict::Met,
            (Ok(false), Some(Expect::Runs)) => Verdict::Ran,
            (Ok(false), _) => Verdict::Missed,
        }
    }

    /// What a quick run is asked to do and what it checks, in words: the last line of
    /// `seawall validate NAME --quick`.
    pub fn quick_statement(&self, quick: &Quick) -> String {
        let asked = match quick.expect {
            Expect::Pass => "meet its targets at the coarse resolution",
            Expect::Runs => "run to its end; its targets are judged only at full resolution",
        };
        let outcome = match self {
            Verdict::Met | Verdict::Ran => "done as asked",
            Verdict::Missed => "NOT done as asked",
            Verdict::Error(_) => "it did not run to its end",
        };
        format!(
            "quick run ({asked}): {outcome}. It checks: {}.",
            quick.checks
        )
    }

    /// The exit status of `seawall validate`: 0 when it did what was asked, 1 when it
    /// missed, 2 when it could not run.
    pub fn status(&self) -> u8 {
        match self {
            Verdict::Met | Verdict::Ran => 0,
            Verdict::Missed => 1,
            Verdict::Error(_) => 2,
        }
    }

    /// The verdict's word in the report.
    pub fn word(&self) -> &'static str {
        match self {
            Verdict::Met => "met",
            Verdict::Missed => "MISSED",
            Verdict::Ran => "ran (not judged)",
            Verdict::Error(_) => "ERROR",
        }
    }
}

/// One row of the report.
#[derive(Clone, Debug)]
pub struct Row {
    /// The validation's name.
    pub name: String,
    /// Its spec.
    pub spec: Spec,
    /// The primary error, as a fraction.
    pub error: Option<f64>,
    /// Its target, as a fraction.
    pub target: Option<f64>,
    /// Whether the run met all its own targets (its `metrics.json` says).
    pub passed: Option<bool>,
    /// How it ended against what was asked.
    pub verdict: Verdict,
    /// Fluid particles (the sum over its runs where it makes several).
    pub particles: Option<u64>,
    /// Wall time of the whole validation \[s\].
    pub wall_seconds: f64,
    /// Its charts, relative to the report's directory.
    pub charts: Vec<PathBuf>,
}

/// The report of `seawall validate all`.
#[derive(Clone, Debug)]
pub struct Report {
    /// Quick runs (`--quick`).
    pub quick: bool,
    /// One row per validation, in the order they ran.
    pub rows: Vec<Row>,
}

impl Report {
    /// The exit status of `seawall validate all`: 0 when every validation met what was
    /// asked, 1 when any missed it, 2 when any could not run.
    pub fn status(&self) -> u8 {
        self.rows
            .iter()
            .map(|r| r.verdict.status())
            .max()
            .unwrap_or(0)
    }
}

/// Run every validation and the stability study into `out/<name>/`, then write
/// `out/report.md` and `out/report.html`. An interrupt stops it with the error of the
/// validation it interrupted; any other failure of a validation is a row of the report.
pub fn run_all(
    out: &Path,
    quick: bool,
    sets: &[String],
    ctl: &Control,
) -> Result<Report, ValidateError> {
    let mut rows = Vec::new();
    for (name, spec) in registry::all() {
        let spec = Spec::parse(spec, &format!("validation/{name}/validation.yaml"))?;
        let dir = out.join(name);
        let t0 = Instant::now();
        let result = registry::run(name, &dir, quick, sets, ctl);
        let wall_seconds = t0.elapsed().as_secs_f64();
        if ctl.interrupt.is_triggered() {
            return Err(result
                .err()
                .unwrap_or_else(|| ValidateError::Interrupted("interrupted".into())));
        }
        rows.push(row(name, spec, &dir, quick, result, wall_seconds));
    }
    let report = Report { quick, rows };
    seawall_vtk::write_atomic(&out.join("report.md"), markdown(&report).as_bytes())
        .map_err(io(&out.join("report.md")))?;
    seawall_vtk::write_atomic(&out.join("report.html"), html(&report, out).as_bytes())
        .map_err(io(&out.join("report.html")))?;
    Ok(report)
}

/// The row of the validation `name`, run into `dir` with `result`.
fn row(
    name: &str,
    spec: Spec,
    dir: &Path,
    quick: bool,
    result: Result<bool, ValidateError>,
    wall_seconds: f64,
) -> Row {
    let metrics: Value = std::fs::read_to_string(dir.join("metrics.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(Value::Null);
    let passed = result.as_ref().ok().copied();
    let verdict = Verdict::of(&result, quick.then_some(spec.quick.expect));
    let target = spec.target_key.as_deref().and_then(|k| metrics[k].as_f64());
    Row {
        name: name.to_owned(),
        error: spec.primary_error(&metrics),
        target,
        passed,
        verdict,
        particles: particles(&metrics),
        wall_seconds,
        charts: charts(dir, name),
        spec,
    }
}

/// The fluid particles of a validation's `metrics.json`: its `particles`, or the sum over
/// its `runs`.
pub(crate) fn particles(metrics: &Value) -> Option<u64> {
    metrics["particles"].as_u64().or_else(|| {
        let runs = metrics["runs"].as_array()?;
        runs.iter().map(|r| r["particles"].as_u64()).sum()
    })
}

/// The SVG charts of a validation's output directory and its subdirectories one level
/// down, as paths relative to the report (`name/...`), sorted.
fn charts(dir: &Path, name: &str) -> Vec<PathBuf> {
    let svgs = |d: &Path| -> Vec<PathBuf> {
        std::fs::read_dir(d)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .collect()
    };
    let mut found = svgs(dir);
    for sub in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        if sub.path().is_dir() {
            found.extend(svgs(&sub.path()));
        }
    }
    let mut rel: Vec<PathBuf> = found
        .into_iter()
        .filter_map(|p| p.strip_prefix(dir).ok().map(|r| Path::new(name).join(r)))
        .collect();
    rel.sort();
    rel
}

fn percent(v: Option<f64>) -> String {
    v.map_or_else(|| "—".into(), |v| format!("{:.2} %", 100.0 * v))
}

fn count(v: Option<u64>) -> String {
    v.map_or_else(|| "—".into(), |v| v.to_string())
}

/// The report as Markdown: the table, what the quick runs check, the errors, the charts.
pub fn markdown(r: &Report) -> String {
    let mut s = String::new();
    let kind = if r.quick {
        "quick (coarse) runs"
    } else {
        "full runs"
    };
    let _ = writeln!(s, "# Validation report: {kind}\n");
    s.push_str(
        "| case | metric | error | target | verdict | particles | wall time |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for row in &r.rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {:.1} s |",
            row.name,
            row.spec
                .metric
                .as_deref()
                .unwrap_or("—")
                .replace('|', "\\|"),
            percent(row.error),
            percent(row.target),
            row.verdict.word(),
            count(row.particles),
            row.wall_seconds
        );
    }
    if r.quick {
        s.push_str("\n## What each quick run checks\n\n");
        for row in &r.rows {
            let must = match row.spec.quick.expect {
                Expect::Pass => "must meet its targets",
                Expect::Runs => "must run to its end; its targets are not judged",
            };
            let _ = writeln!(s, "- **{}** ({must}): {}.", row.name, row.spec.quick.checks);
        }
    }
    for row in &r.rows {
        if let Verdict::Error(e) = &row.verdict {
            let _ = writeln!(s, "\n**{}** could not run: {e}", row.name);
        }
    }
    s.push_str("\n## Charts\n");
    for row in &r.rows {
        let _ = writeln!(s, "\n### {}: {}\n", row.name, row.spec.title);
        for c in &row.charts {
            let _ = writeln!(s, "![{}]({})", c.display(), c.display());
        }
    }
    s
}

/// Escape `text` for HTML.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The report as one HTML page, each chart's SVG read from under `out` and inlined.
pub fn html(r: &Report, out: &Path) -> String {
    let kind = if r.quick {
        "quick (coarse) runs"
    } else {
        "full runs"
    };
    let mut s = format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>seawall validation \
         report</title><style>body{{font-family:sans-serif;max-width:1100px;margin:auto}}\
         table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:3px 6px}}\
         .missed,.error{{color:#b00;font-weight:bold}}svg{{max-width:100%;height:auto}}\
         </style></head><body>\n<h1>Validation report: {kind}</h1>\n<table>\n<tr><th>case\
         </th><th>metric</th><th>error</th><th>target</th><th>verdict</th><th>particles</th>\
         <th>wall time</th></tr>\n"
    );
    for row in &r.rows {
        let class = match row.verdict {
            Verdict::Missed => " class=\"missed\"",
            Verdict::Error(_) => " class=\"error\"",
            _ => "",
        };
        let _ = writeln!(
            s,
            "<tr><td><a href=\"#{0}\">{0}</a></td><td>{1}</td><td>{2}</td><td>{3}</td>\
             <td{4}>{5}</td><td>{6}</td><td>{7:.1} s</td></tr>",
            row.name,
            escape(row.spec.metric.as_deref().unwrap_or("—")),
            percent(row.error),
            percent(row.target),
            class,
            row.verdict.word(),
            count(row.particles),
            row.wall_seconds
        );
    }
    s.push_str("</table>\n");
    for row in &r.rows {
        let _ = writeln!(
            s,
            "<h2 id=\"{0}\">{0}: {1}</h2>",
            row.name,
            escape(&row.spec.title)
        );
        if r.quick {
            let _ = writeln!(s, "<p>Quick run: {}.</p>", escape(&row.spec.quick.checks));
        }
        if let Verdict::Error(e) = &row.verdict {
            let _ = writeln!(s, "<p class=\"error\">Could not run: {}</p>", escape(e));
        }
        for c in &row.charts {
            match std::fs::read_to_string(out.join(c)) {
                Ok(svg) => {
                    let body = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
                    let _ = writeln!(
                        s,
                        "<figure>{body}<figcaption>{}</figcaption></figure>",
                        c.display()
                    );
                }
                Err(e) => {
                    let _ = writeln!(s, "<p>{}: {}</p>", c.display(), escape(&e.to_string()));
                }
            }
        }
    }
    s.push_str("</body></html>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::{Quick, Results};

    fn spec(expect: Expect) -> Spec {
        Spec {
            title: "a tank".into(),
            code: None,
            metric: Some("|error| (error)".into()),
            error_keys: vec!["error".into()],
            target_key: Some("tolerance".into()),
            targets: None,
            analysis: None,
            comparisons: Vec::new(),
            resolution: None,
            quick: Quick {
                set: Vec::new(),
                cases: Default::default(),
                expect,
                checks: "that it runs".into(),
            },
            results: Results {
                metrics: "metrics.json".into(),
            },
        }
    }

    #[test]
    fn verdicts_follow_the_quick_expectation_and_set_the_exit_status() {
        let dir = tempfile::tempdir().unwrap();
        let case = dir.path().join("case");
        std::fs::create_dir_all(&case).unwrap();
        std::fs::write(
            case.join("metrics.json"),
            r#"{"error": 0.2, "tolerance": 0.1, "particles": 400}"#,
        )
        .unwrap();
        std::fs::write(case.join("chart.svg"), "<?xml?><svg></svg>").unwrap();
        let at = |expect, quick, result| row("case", spec(expect), &case, quick, result, 1.0);
        assert_eq!(at(Expect::Runs, true, Ok(false)).verdict, Verdict::Ran);
        assert_eq!(at(Expect::Pass, true, Ok(false)).verdict, Verdict::Missed);
        assert_eq!(at(Expect::Runs, false, Ok(false)).verdict, Verdict::Missed);
        assert_eq!(at(Expect::Runs, true, Ok(true)).verdict, Verdict::Met);
        let failed = at(
            Expect::Pass,
            true,
            Err(ValidateError::Analysis("diverged".into())),
        );
        assert_eq!(failed.verdict, Verdict::Error("diverged".into()));

        let ran = at(Expect::Runs, true, Ok(false));
        assert_eq!(ran.target, Some(0.1));
        assert_eq!(ran.particles, Some(400));
        assert_eq!(ran.charts, vec![PathBuf::from("case/chart.svg")]);
        let report = |rows| Report { quick: true, rows };
        assert_eq!(report(vec![ran.clone()]).status(), 0);
        let missed = at(Expect::Pass, true, Ok(false));
        assert_eq!(report(vec![ran.clone(), missed.clone()]).status(), 1);
        assert_eq!(report(vec![missed, failed, ran]).status(), 2);
    }

    /// `seawall validate NAME --quick` says what its quick run was asked, whether it did
    /// it, and what it checks, instead of the full targets' verdict.
    #[test]
    fn a_quick_run_states_what_it_was_asked_and_what_it_checks() {
        let runs = spec(Expect::Runs).quick;
        let ran = Verdict::of(&Ok(false), Some(Expect::Runs));
        let said = ran.quick_statement(&runs);
        assert!(said.contains("judged only at full resolution"), "{said}");
        assert!(said.contains(": done as asked."), "{said}");
        assert!(
            said.ends_with(&format!("It checks: {}.", runs.checks)),
            "{said}"
        );
        assert_eq!(ran.status(), 0);
        let missed = Verdict::of(&Ok(false), Some(Expect::Pass));
        let said = missed.quick_statement(&spec(Expect::Pass).quick);
        assert!(said.contains("NOT done as asked"), "{said}");
        assert_eq!(missed.status(), 1);
        assert_eq!(
            Verdict::of(&Err(ValidateError::Analysis("diverged".into())), None).status(),
            2
        );
    }

    #[test]
    fn the_report_lists_every_row_and_inlines_its_charts() {
        let dir = tempfile::tempdir().unwrap();
        let case = dir.path().join("wedge_entry_2d");
        std::fs::create_dir_all(&case).unwrap();
        std::fs::write(
            case.join("metrics.json"),
            r#"{"error": 0.02, "tolerance": 0.05}"#,
        )
        .unwrap();
        std::fs::write(
            case.join("chart.svg"),
            "<?xml version=\"1.0\"?><svg id=\"c\"></svg>",
        )
        .unwrap();
        let r = Report {
            quick: true,
            rows: vec![row(
                "wedge_entry_2d",
                spec(Expect::Pass),
                &case,
                true,
                Ok(true),
                2.0,
            )],
        };
        let md = markdown(&r);
        assert!(
            md.contains(
                "| wedge_entry_2d | \\|error\\| (error) | 2.00 % | 5.00 % | met | — | 2.0 s |"
            ),
            "{md}"
        );
        assert!(
            md.contains("- **wedge_entry_2d** (must meet its targets): that it runs."),
            "{md}"
        );
        assert!(
            md.contains("![wedge_entry_2d/chart.svg](wedge_entry_2d/chart.svg)"),
            "{md}"
        );
        let page = html(&r, dir.path());
        assert!(page.contains("<svg id=\"c\"></svg>"), "{page}");
        assert!(!page.contains("<?xml"), "{page}");
    }

    #[test]
    fn every_spec_parses() {
        for (name, text) in registry::all() {
            let spec: Spec = Spec::parse(text, name).unwrap();
            assert!(!spec.quick.checks.is_empty(), "{name}");
        }
    }
}
