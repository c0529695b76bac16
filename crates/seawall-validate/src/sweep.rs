//! `seawall sweep`: one case over a grid of settings, each grid point a child process of
//! this binary (`seawall validate` or `seawall run`), into `sweep.csv`, a table on stdout,
//! and two charts: error against time to solution (log-log, one series per method family,
//! the Pareto front marked) and, when `resolution.dp` is varied, error against dp with the
//! observed order of convergence.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

use serde_json::Value;

use crate::chart::log_log_chart;
use crate::error::{ValidateError, io, malformed};
use crate::registry::{Folder, validation, validation_names};
use seawall_run::Interrupt;
use seawall_run::active_wait::WAIT_POLICY_VAR;

/// The key whose values are the resolution: the convergence chart's x axis, and left out
/// of the method family.
pub const DP_KEY: &str = "resolution.dp";

/// What a sweep runs: a validation (`seawall validate`, with an error column) or a case file
/// (`seawall run`, without).
pub enum Target {
    /// A `seawall validate` case.
    Validation(&'static Folder),
    /// A case file.
    CaseFile(PathBuf),
}

impl Target {
    /// The validation called `case`, or else the case file at that path; an error naming
    /// the validations if it is neither.
    pub fn parse(case: &str) -> Result<Self, ValidateError> {
        if let Some(v) = validation(case) {
            return Ok(Target::Validation(v));
        }
        let path = PathBuf::from(case);
        if path.is_file() {
            return Ok(Target::CaseFile(path));
        }
        Err(malformed(format!(
            "`{case}` is neither a validation case ({}) nor a case file",
            validation_names()
        )))
    }

    /// The name of the sweep's default directory, `runs/sweep/<name>`: the validation's
    /// name or the case file's stem.
    pub fn name(&self) -> String {
        match self {
            Target::Validation(v) => v.name.to_owned(),
            Target::CaseFile(p) => p
                .file_stem()
                .map_or("case".into(), |s| s.to_string_lossy().into_owned()),
        }
    }

    /// Parse the case with the overrides `sets`, so that a wrong key or value stops the
    /// sweep before its first run.
    fn check(&self, sets: &[String]) -> Result<(), ValidateError> {
        let parsed = match self {
            Target::Validation(v) => {
                let (text, file) = v.case()?;
                seawall_case::parse_str(text, file, sets)
            }
            Target::CaseFile(p) => seawall_case::load(p, sets),
        };
        Ok(parsed.map(|_| ())?)
    }
}

/// One `--vary KEY=V1,V2,...`: a case key and the values it takes, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The case key, as `--set` takes it (`resolution.dp`).
    pub key: String,
    /// Its values, each a YAML value as `--set` takes it.
    pub values: Vec<String>,
}

/// Parse `KEY=V1,V2,...`. The values are split on the commas that are outside brackets,
/// braces and quotes, so that YAML flow values such as `{method: fourtakas, delta: 0.1}`
/// or `[1, 2]` stay whole; each value is trimmed and none may be empty.
pub fn parse_vary(text: &str) -> Result<Vary, ValidateError> {
    let Some((key, list)) = text.split_once('=') else {
        return Err(malformed(format!(
            "--vary `{text}`: expected KEY=V1,V2,..., such as resolution.dp=0.002,0.001"
        )));
    };
    let key = key.trim();
    if key.is_empty() {
        return Err(malformed(format!("--vary `{text}`: no key before `=`")));
    }
    let values = split_values(list).map_err(|e| malformed(format!("--vary `{text}`: {e}")))?;
    Ok(Vary {
        key: key.to_owned(),
        values,
    })
}

/// Split `list` on the commas at depth zero: outside `[...]`, `{...}`, `'...'` and
/// `"..."`. Each part is trimmed; an empty part, an unclosed bracket or quote, or a
/// closing bracket with none open is an error.
pub fn split_values(list: &str) -> Result<Vec<String>, ValidateError> {
    let mut parts = Vec::new();
    let mut depth = 0usize;
    let mut quote: Option<char> = None;
    let mut current = String::new();
    for c in list.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '\'' | '"') => quote = Some(c),
            (None, '[' | '{') => depth += 1,
            (None, ']' | '}') => {
                depth = depth
                    .checked_sub(1)
                    .ok_or_else(|| malformed(format!("`{c}` with no bracket open in `{list}`")))?;
            }
            (None, ',') if depth == 0 => {
                parts.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    if let Some(q) = quote {
        return Err(malformed(format!("unclosed {q} in `{list}`")));
    }
    if depth > 0 {
        return Err(malformed(format!("unclosed bracket in `{list}`")));
    }
    parts.push(current);
    let parts: Vec<String> = parts.iter().map(|p| p.trim().to_owned()).collect();
    if parts.iter().any(String::is_empty) {
        return Err(malformed(format!(
            "an empty value in `{list}` (values are V1,V2,...)"
        )));
    }
    Ok(parts)
}

/// The grid of `varies`: the Cartesian product of their values, one `Vec` of values (in the
/// order of `varies`) per point. The first key varies slowest and the last fastest, so
/// the order is that of nested loops written in the order of the `--vary` flags.
pub fn grid(varies: &[Vary]) -> Vec<Vec<String>> {
    varies.iter().fold(vec![Vec::new()], |points, vary| {
        points
            .iter()
            .flat_map(|p| {
                vary.values.iter().map(move |v| {
                    let mut q = p.clone();
                    q.push(v.clone());
                    q
                })
            })
            .collect()
    })
}

/// Which of `points` (`(time, error)`) are on the Pareto front: those that no other point
/// dominates, a point dominating another when its time and its error are both lower or
/// equal and one of them strictly lower. Points with a non-finite coordinate are never on
/// the front and dominate nothing. Equal points are all on the front.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<bool> {
    let ok = |&(t, e): &(f64, f64)| t.is_finite() && e.is_finite();
    points
        .iter()
        .map(|a| {
            ok(a)
                && !points
                    .iter()
                    .filter(|b| ok(b))
                    .any(|b| b.0 <= a.0 && b.1 <= a.1 && (b.0 < a.0 || b.1 < a.1))
        })
        .collect()
}

/// The observed order of convergence of `points` (`(dp, error)`): the slope `p` of the
/// least-squares line through `(ln dp, ln error)`, so that error ≈ C dp^p. Points with a
/// dp or error that is not finite and positive are left out; `None` unless two points with
/// different dp remain.
pub fn observed_order(points: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(d, e)| d.is_finite() && e.is_finite() && *d > 0.0 && *e > 0.0)
        .map(|(d, e)| (d.ln(), e.ln()))
        .collect();
    let n = logs.len() as f64;
    let mx = logs.iter().map(|p| p.0).sum::<f64>() / n;
    let my = logs.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = logs.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (logs.len() >= 2 && sxx > 0.0).then(|| sxy / sxx)
}

/// What one run cost: from a validation's `metrics.json` or a run's `summary.json`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Cost {
    /// Fluid particles.
    pub particles: Option<u64>,
    /// Steps after t = 0.
    pub steps: Option<u64>,
    /// Wall seconds of the step loop after t = 0.
    pub wall_seconds: Option<f64>,
    /// Wall seconds of the relaxation before t = 0.
    pub relaxation_seconds: Option<f64>,
    /// Particles × steps / wall seconds of the step loop.
    pub particle_steps_per_second: Option<f64>,
}

impl Cost {
    /// The cost in a `metrics.json` or `summary.json` object. `solitary_runup`'s metrics
    /// hold one record per wave under `runs`: then the particles are the largest run's,
    /// the steps and seconds are summed, and the rate is the summed particle-steps over
    /// the summed step-loop seconds.
    pub fn of(figures: &Value) -> Self {
        let one = |v: &Value| Cost {
            particles: v["particles"].as_u64(),
            steps: v["steps"].as_u64(),
            wall_seconds: v["wall_seconds"].as_f64(),
            relaxation_seconds: v["relaxation_seconds"].as_f64(),
            particle_steps_per_second: v["particle_steps_per_second"].as_f64(),
        };
        let Some(runs) = figures["runs"].as_array() else {
            return one(figures);
        };
        let costs: Vec<Cost> = runs.iter().map(one).collect();
        let sum_f = |f: fn(&Cost) -> Option<f64>| costs.iter().map(f).sum::<Option<f64>>();
        let wall = sum_f(|c| c.wall_seconds);
        let work = sum_f(|c| Some(c.particles? as f64 * c.steps? as f64));
        Cost {
            particles: costs.iter().map(|c| c.particles).max().flatten(),
            steps: costs.iter().map(|c| c.steps).sum(),
            wall_seconds: wall,
            relaxation_seconds: sum_f(|c| c.relaxation_seconds),
            particle_steps_per_second: work.zip(wall).map(|(w, t)| w / t.max(1e-12)),
        }
    }

    /// Time to solution: the step loop plus the relaxation (`None` without the step loop).
    pub fn time(&self) -> Option<f64> {
        Some(self.wall_seconds? + self.relaxation_seconds.unwrap_or(0.0))
    }
}

/// One finished run of the grid: its settings and what came of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The value of every varied key, in the order of the `--vary` flags.
    pub values: Vec<String>,
    /// What the run cost.
    pub cost: Cost,
    /// The case's primary error (a fraction), if it has one and the run was stable.
    pub error: Option<f64>,
    /// Whether the validation met its targets (`None` for a case file, or with no
    /// metrics).
    pub passed: Option<bool>,
    /// Whether the run went to its end: not diverged, no error.
    pub stable: bool,
    /// The run's directory, relative to the sweep's.
    pub run_dir: String,
}

/// The method family of a grid point: every varied key but [`DP_KEY`] with its value,
/// `KEY=VALUE, ...`; `default` names the family when only dp is varied.
pub fn family(keys: &[String], values: &[String], default: &str) -> String {
    let parts: Vec<String> = keys
        .iter()
        .zip(values)
        .filter(|(k, _)| *k != DP_KEY)
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    if parts.is_empty() {
        default.to_owned()
    } else {
        parts.join(", ")
    }
}

/// The rows' families in the order they first appear, each with the indices of its rows.
pub fn families(keys: &[String], rows: &[Row], default: &str) -> Vec<(String, Vec<usize>)> {
    let mut out: Vec<(String, Vec<usize>)> = Vec::new();
    for (i, r) in rows.iter().enumerate() {
        let f = family(keys, &r.values, default);
        match out.iter_mut().find(|(g, _)| *g == f) {
            Some((_, idx)) => idx.push(i),
            None => out.push((f, vec![i])),
        }
    }
    out
}

/// The `(time, error)` of a row for the Pareto front and the time chart: NaN where the run
/// was unstable or either is missing, so that it is on no front.
fn time_error(r: &Row) -> (f64, f64) {
    match (r.stable, r.cost.time(), r.error) {
        (true, Some(t), Some(e)) => (t, e),
        _ => (f64::NAN, f64::NAN),
    }
}

/// The index of the cheapest stable row (least time to solution) whose error is at most
/// `target`; `None` if no row reaches it.
pub fn cheapest_reaching(rows: &[Row], target: f64) -> Option<usize> {
    rows.iter()
        .enumerate()
        .map(|(i, r)| (i, time_error(r)))
        .filter(|(_, (t, e))| t.is_finite() && *e <= target)
        .min_by(|a, b| a.1.0.total_cmp(&b.1.0))
        .map(|(i, _)| i)
}

/// `field` as a CSV field: quoted (with inner quotes doubled) if it holds a comma, a quote
/// or a line break.
pub fn csv_field(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}

/// The text of `sweep.csv`: a header of the varied keys then `particles, steps,
/// wall_seconds, relaxation_seconds, particle_steps_per_second, error, passed, stable,
/// run_dir`, and one line per row; a missing figure is an empty field.
pub fn csv(keys: &[String], rows: &[Row]) -> String {
    let opt = |v: Option<String>| v.unwrap_or_default();
    let mut header: Vec<String> = keys.iter().map(|k| csv_field(k)).collect();
    header.extend(
        [
            "particles",
            "steps",
            "wall_seconds",
            "relaxation_seconds",
            "particle_steps_per_second",
            "error",
            "passed",
            "stable",
            "run_dir",
        ]
        .map(String::from),
    );
    let mut text = header.join(",") + "\n";
    for r in rows {
        let c = &r.cost;
        let mut fields: Vec<String> = r.values.iter().map(|v| csv_field(v)).collect();
        fields.extend([
            opt(c.particles.map(|v| v.to_string())),
            opt(c.steps.map(|v| v.to_string())),
            opt(c.wall_seconds.map(|v| format!("{v:.3}"))),
            opt(c.relaxation_seconds.map(|v| format!("{v:.3}"))),
            opt(c.particle_steps_per_second.map(|v| format!("{v:.4e}"))),
            opt(r.error.map(|v| format!("{v:.6}"))),
            opt(r.passed.map(|v| v.to_string())),
            r.stable.to_string(),
            csv_field(&r.run_dir),
        ]);
        text += &(fields.join(",") + "\n");
    }
    text
}

/// The fields of one line of a CSV written by [`csv`]: split on commas outside quotes,
/// quoted fields unquoted (doubled quotes read as one).
fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                fields.last_mut().unwrap().push('"');
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(String::new()),
            _ => fields.last_mut().unwrap().push(c),
        }
    }
    fields
}

/// The varied keys and the rows of a `sweep.csv` text, as [`csv`] writes them.
pub fn parse_csv(text: &str) -> Result<(Vec<String>, Vec<Row>), ValidateError> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = csv_fields(lines.next().ok_or_else(|| malformed("the file is empty"))?);
    let nk = header
        .iter()
        .position(|h| h == "particles")
        .ok_or_else(|| malformed("no `particles` column: not a sweep.csv"))?;
    if header.len() != nk + 9 {
        return Err(malformed(format!(
            "expected {} columns (the varied keys, then particles .. run_dir), found {}",
            nk + 9,
            header.len()
        )));
    }
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        let f = csv_fields(line);
        let at = |what: &str| malformed(format!("line {}: {what}", i + 2));
        if f.len() != header.len() {
            return Err(at(&format!(
                "{} fields, expected {}",
                f.len(),
                header.len()
            )));
        }
        let num = |k: usize| -> Result<Option<f64>, ValidateError> {
            match f[nk + k].as_str() {
                "" => Ok(None),
                v => v
                    .parse()
                    .map(Some)
                    .map_err(|_| at(&format!("`{v}` is not a number"))),
            }
        };
        let int = |k: usize| num(k).map(|v| v.map(|v| v as u64));
        let flag = |k: usize| -> Result<Option<bool>, ValidateError> {
            match f[nk + k].as_str() {
                "" => Ok(None),
                v => v
                    .parse()
                    .map(Some)
                    .map_err(|_| at(&format!("`{v}` is not true/false"))),
            }
        };
        rows.push(Row {
            values: f[..nk].to_vec(),
            cost: Cost {
                particles: int(0)?,
                steps: int(1)?,
                wall_seconds: num(2)?,
                relaxation_seconds: num(3)?,
                particle_steps_per_second: num(4)?,
            },
            error: num(5)?,
            passed: flag(6)?,
            stable: flag(7)?.ok_or_else(|| at("no `stable` value"))?,
            run_dir: f[nk + 8].clone(),
        });
    }
    Ok((header[..nk].to_vec(), rows))
}

/// `seawall check --target-error`: the cheapest stable setting of the sweep in `file` whose
/// error is at most `target`, with the `--set` flags that select it; or, if none reaches
/// it, the lowest error swept.
pub fn suggestion(file: &Path, target: f64) -> Result<String, ValidateError> {
    let text = std::fs::read_to_string(file).map_err(io(&file))?;
    let (keys, rows) = parse_csv(&text)?;
    let setting = |r: &Row| {
        let pairs: Vec<String> = keys
            .iter()
            .zip(&r.values)
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        let sets: Vec<String> = keys
            .iter()
            .zip(&r.values)
            .map(|(k, v)| format!("--set '{k}={v}'"))
            .collect();
        (pairs.join(", "), sets.join(" "))
    };
    let runs = rows.len();
    let pct = 100.0 * target;
    if let Some(i) = cheapest_reaching(&rows, target) {
        let r = &rows[i];
        let (pairs, sets) = setting(r);
        return Ok(format!(
            "cheapest swept setting with an error of at most {pct:.2} % ({runs} runs in {}): \
             {pairs}: error {:.2} %, {:.2} s to solution, on the Pareto front\n  {sets}",
            file.display(),
            100.0 * r.error.unwrap_or(f64::NAN),
            r.cost.time().unwrap_or(f64::NAN),
        ));
    }
    let best = rows
        .iter()
        .filter(|r| time_error(r).1.is_finite())
        .min_by(|a, b| time_error(a).1.total_cmp(&time_error(b).1));
    Ok(match best {
        Some(r) => format!(
            "no swept setting reaches {pct:.2} % ({runs} runs in {}); the lowest error is \
             {:.2} % ({}, {:.2} s): a finer resolution than the sweep's is needed",
            file.display(),
            100.0 * r.error.unwrap_or(f64::NAN),
            setting(r).0,
            r.cost.time().unwrap_or(f64::NAN),
        ),
        None => format!("no run of the sweep in {} has an error", file.display()),
    })
}

/// Everything `seawall sweep` was asked.
pub struct SweepOptions {
    /// The case.
    pub target: Target,
    /// The varied keys and their values.
    pub varies: Vec<Vary>,
    /// Pass `--quick` to every validation run.
    pub quick: bool,
    /// The sweep's directory: `sweep.csv`, the charts and one `run_NNN` per grid point.
    pub out: PathBuf,
    /// Runs at a time.
    pub jobs: usize,
    /// Worker threads of each run.
    pub threads: usize,
    /// Report the cheapest stable setting with an error at most this.
    pub target_error: Option<f64>,
    /// Stops the sweep when triggered: no new run starts, and the running ones are
    /// interrupted by the same signal (they are this binary's child processes).
    pub interrupt: Interrupt,
}

/// How a sweep ended.
pub enum Ended {
    /// Every grid point ran.
    Finished,
    /// Ctrl-C stopped it; the rows of the finished runs are in `sweep.csv`.
    Interrupted,
}

/// Check the options: at least one key, no key varied twice, and every grid point's
/// overrides accepted by the case. Returns the grid.
fn prepare(opts: &SweepOptions) -> Result<Vec<Vec<String>>, ValidateError> {
    if opts.varies.is_empty() {
        return Err(malformed("no --vary KEY=V1,V2,... given"));
    }
    for (i, v) in opts.varies.iter().enumerate() {
        if opts.varies[..i].iter().any(|w| w.key == v.key) {
            return Err(malformed(format!("--vary: `{}` is varied twice", v.key)));
        }
    }
    if opts.jobs == 0 || opts.threads == 0 {
        return Err(malformed("--jobs and --threads must be at least 1"));
    }
    if let Some(e) = opts.target_error
        && !(e.is_finite() && e > 0.0)
    {
        return Err(malformed(format!(
            "--target-error {e}: expected a positive fraction (0.03 for 3 %)"
        )));
    }
    let points = grid(&opts.varies);
    for p in &points {
        opts.target
            .check(&sets(&opts.varies, p))
            .map_err(|e| malformed(format!("grid point {}: {e}", settings(&opts.varies, p))))?;
    }
    Ok(points)
}

/// The `--set KEY=VALUE` overrides of grid point `values`.
fn sets(varies: &[Vary], values: &[String]) -> Vec<String> {
    varies
        .iter()
        .zip(values)
        .map(|(v, x)| format!("{}={x}", v.key))
        .collect()
}

/// Grid point `values` as `KEY=VALUE, ...`, for messages.
fn settings(varies: &[Vary], values: &[String]) -> String {
    sets(varies, values).join(", ")
}

/// The name of grid point `i`'s directory when the grid has `n` points: `run_000` (wider
/// for grids of more than 1000 points).
fn run_name(i: usize, n: usize) -> String {
    let width = n.saturating_sub(1).max(1).to_string().len().max(3);
    format!("run_{i:0width$}")
}

/// Read `path` as JSON, if it is there and parses.
fn read_json(path: &Path) -> Option<Value> {
    serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
}

/// Run grid point `values` into `dir` as a child process of `exe`, its stdout and stderr
/// into `dir/log.txt`, and read what came of it; `None` if Ctrl-C stopped it (exit status
/// 130). A validation that exits 2 (an error, a diverged run among them) or a run that
/// fails is unstable; a validation that misses its targets (exit 1) is stable.
fn run_point(
    exe: &Path,
    opts: &SweepOptions,
    values: &[String],
    dir: &Path,
) -> Result<Option<Row>, ValidateError> {
    let at = |source| ValidateError::Io {
        path: dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(at)?;
    // Results of an earlier sweep in this directory must not be read as this run's.
    for stale in ["metrics.json", "summary.json"] {
        let p = dir.join(stale);
        if p.exists() {
            std::fs::remove_file(&p).map_err(at)?;
        }
    }
    let log = File::create(dir.join("log.txt")).map_err(at)?;
    let mut cmd = Command::new(exe);
    match &opts.target {
        Target::Validation(v) => {
            cmd.args(["validate", v.name]);
            if opts.quick {
                cmd.arg("--quick");
            }
        }
        Target::CaseFile(p) => {
            cmd.arg("run").arg(p).arg("--overwrite");
        }
    }
    for s in sets(&opts.varies, values) {
        cmd.arg("--set").arg(s);
    }
    // Runs that together ask for more threads than there are cores wait passively, so that
    // no polling thread takes a core from another run (`active_wait`).
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if opts.jobs * opts.threads > cores {
        cmd.env(WAIT_POLICY_VAR, "passive");
    }
    cmd.arg("--threads")
        .arg(opts.threads.to_string())
        .arg("--quiet")
        .arg("--out")
        .arg(dir)
        .stdin(Stdio::null())
        .stdout(log.try_clone().map_err(at)?)
        .stderr(log);
    let status = cmd
        .status()
        .map_err(|e| malformed(format!("could not start {}: {e}", exe.display())))?;
    if status.code() == Some(130) {
        return Ok(None);
    }
    let summary = read_json(&dir.join("summary.json"));
    let diverged = summary.as_ref().is_some_and(|s| s["status"] == "diverged");
    let (metrics, ran) = match &opts.target {
        Target::Validation(_) => (
            read_json(&dir.join("metrics.json")),
            matches!(status.code(), Some(0 | 1)),
        ),
        Target::CaseFile(_) => (None, status.success()),
    };
    let stable = ran && !diverged;
    // A validation whose run stopped may write metrics without the run's figures; then
    // they come from the run's summary.
    let cost = metrics
        .as_ref()
        .map(Cost::of)
        .filter(|c| c.wall_seconds.is_some())
        .or_else(|| summary.as_ref().map(Cost::of))
        .unwrap_or_default();
    let error = match (&opts.target, &metrics) {
        (Target::Validation(v), Some(m)) if stable => v.spec()?.primary_error(m),
        _ => None,
    };
    Ok(Some(Row {
        values: values.to_vec(),
        cost,
        error,
        passed: metrics.as_ref().and_then(|m| m["passed"].as_bool()),
        stable,
        run_dir: dir
            .file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
    }))
}

/// Run the sweep: check every grid point, run them `opts.jobs` at a time (rewriting
/// `sweep.csv` after each finished run), then write the charts and print the table.
/// An unstable run is a row, not an error; an error is a grid point the case refuses, a
/// directory that cannot be written, or a child that cannot be started.
pub fn sweep(opts: &SweepOptions, exe: &Path) -> Result<Ended, ValidateError> {
    let points = prepare(opts)?;
    std::fs::create_dir_all(&opts.out).map_err(io(&opts.out))?;
    let keys: Vec<String> = opts.varies.iter().map(|v| v.key.clone()).collect();
    let n = points.len();
    eprintln!(
        "sweep: {n} runs of {}, {} at a time with {} threads each, into {}",
        opts.target.name(),
        opts.jobs,
        opts.threads,
        opts.out.display()
    );
    let mut rows: Vec<Option<Row>> = vec![None; n];
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let mut failure: Option<ValidateError> = None;
    let mut interrupted = false;
    let started = Instant::now();
    std::thread::scope(|s| {
        let (tx, rx) = mpsc::channel();
        for _ in 0..opts.jobs.min(n) {
            let tx = tx.clone();
            let (next, stop, points) = (&next, &stop, &points);
            s.spawn(move || {
                while !stop.load(Ordering::Relaxed) && !opts.interrupt.is_triggered() {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n {
                        break;
                    }
                    let dir = opts.out.join(run_name(i, n));
                    if tx
                        .send((i, run_point(exe, opts, &points[i], &dir)))
                        .is_err()
                    {
                        break;
                    }
                }
            });
        }
        drop(tx);
        for (i, result) in rx {
            match result {
                Ok(Some(row)) => {
                    eprintln!(
                        "  {} ({}): {}",
                        row.run_dir,
                        settings(&opts.varies, &row.values),
                        outcome(&row)
                    );
                    rows[i] = Some(row);
                    let done: Vec<Row> = rows.iter().flatten().cloned().collect();
                    if let Err(e) = write_csv(&opts.out, &keys, &done) {
                        failure.get_or_insert(e);
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                Ok(None) => interrupted = true,
                Err(e) => {
                    failure.get_or_insert(e);
                    stop.store(true, Ordering::Relaxed);
                }
            }
        }
    });
    if let Some(e) = failure {
        return Err(e);
    }
    interrupted |= opts.interrupt.is_triggered();
    let rows: Vec<Row> = rows.into_iter().flatten().collect();
    write_csv(&opts.out, &keys, &rows)?;
    eprintln!(
        "sweep: {} of {n} runs in {:.1} s",
        rows.len(),
        started.elapsed().as_secs_f64()
    );
    report(opts, &keys, &rows)?;
    Ok(if interrupted {
        Ended::Interrupted
    } else {
        Ended::Finished
    })
}

/// Write `sweep.csv` into `out` atomically.
fn write_csv(out: &Path, keys: &[String], rows: &[Row]) -> Result<(), ValidateError> {
    let path = out.join("sweep.csv");
    seawall_vtk::write_atomic(&path, csv(keys, rows).as_bytes()).map_err(io(&path))
}

/// A finished run in a few words: its time, error and stability.
fn outcome(r: &Row) -> String {
    let time = r.cost.time().map_or("-".into(), |t| format!("{t:.2} s"));
    match (r.stable, r.error) {
        (false, _) => format!("unstable (see {}/log.txt)", r.run_dir),
        (true, Some(e)) => format!("{time}, error {:.2} %", e * 100.0),
        (true, None) => time,
    }
}

/// The dp of a grid point, if [`DP_KEY`] is varied and its value is a number.
fn dp_of(keys: &[String], values: &[String]) -> Option<f64> {
    let i = keys.iter().position(|k| k == DP_KEY)?;
    values.get(i)?.parse().ok()
}

/// Print the table, the Pareto front, the observed orders and the cheapest setting that
/// reaches `--target-error`; write the charts where there are errors to chart.
fn report(opts: &SweepOptions, keys: &[String], rows: &[Row]) -> Result<(), ValidateError> {
    let name = opts.target.name();
    let front = pareto_front(&rows.iter().map(time_error).collect::<Vec<_>>());
    print_table(keys, rows, &front);
    let fams = families(keys, rows, &name);
    let on_front: Vec<&str> = rows
        .iter()
        .zip(&front)
        .filter(|(_, f)| **f)
        .map(|(r, _)| r.run_dir.as_str())
        .collect();
    if rows.iter().all(|r| r.error.is_none()) {
        println!(
            "no run has an error to compare (a case file, or a case without a reference): no charts"
        );
        return Ok(());
    }
    println!(
        "Pareto front (stable runs that no other is both faster and more accurate than): {}",
        on_front.join(", ")
    );
    let metric = match &opts.target {
        Target::Validation(v) => v.spec()?.metric,
        Target::CaseFile(_) => None,
    };
    let metric = metric.as_deref().unwrap_or("error");
    let series: Vec<(String, Vec<(f64, f64)>)> = fams
        .iter()
        .map(|(f, idx)| {
            let mut pts: Vec<(f64, f64)> = idx.iter().map(|&i| time_error(&rows[i])).collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            (f.clone(), pts)
        })
        .collect();
    let marked: Vec<(f64, f64)> = rows
        .iter()
        .zip(&front)
        .filter(|(_, f)| **f)
        .map(|(r, _)| time_error(r))
        .collect();
    let refs: Vec<(&str, &[(f64, f64)])> = series
        .iter()
        .map(|(f, p)| (f.as_str(), p.as_slice()))
        .collect();
    let path = opts.out.join("error_vs_time.svg");
    log_log_chart(
        &path,
        &format!(
            "{name}: error against time to solution ({} job(s) x {} threads)",
            opts.jobs, opts.threads
        ),
        &refs,
        Some(("Pareto front", &marked)),
        "wall seconds: step loop + relaxation",
        metric,
    )?;
    println!("wrote {}", path.display());

    if keys.iter().any(|k| k == DP_KEY) {
        println!("observed order of convergence p (error ~ dp^p, least squares on the logs):");
        let mut conv: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for (f, idx) in &fams {
            let mut pts: Vec<(f64, f64)> = idx
                .iter()
                .filter_map(|&i| Some((dp_of(keys, &rows[i].values)?, time_error(&rows[i]).1)))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let p = observed_order(&pts);
            let used = pts.iter().filter(|p| p.1.is_finite()).count();
            let order = p.map_or("p: -".into(), |p| format!("p = {p:.2}"));
            println!("  {f}: {order} ({used} stable points)");
            conv.push((format!("{f} ({order})"), pts));
        }
        let refs: Vec<(&str, &[(f64, f64)])> = conv
            .iter()
            .map(|(f, p)| (f.as_str(), p.as_slice()))
            .collect();
        let path = opts.out.join("convergence.svg");
        log_log_chart(
            &path,
            &format!("{name}: convergence, error against dp"),
            &refs,
            None,
            "dp [m]",
            metric,
        )?;
        println!("wrote {}", path.display());
    }

    if let Some(target) = opts.target_error {
        match cheapest_reaching(rows, target) {
            Some(i) => println!(
                "cheapest stable setting with error <= {:.2} %: {} ({}), {}",
                target * 100.0,
                rows[i].run_dir,
                settings(&opts.varies, &rows[i].values),
                outcome(&rows[i])
            ),
            None => println!(
                "no stable setting reaches an error of {:.2} %",
                target * 100.0
            ),
        }
    }
    Ok(())
}

/// Print the rows as an aligned table, the Pareto front marked `*`.
fn print_table(keys: &[String], rows: &[Row], front: &[bool]) {
    let dash = || "-".to_string();
    let mut head: Vec<String> = vec!["run".into()];
    head.extend(keys.iter().cloned());
    head.extend(
        [
            "particles",
            "steps",
            "step loop s",
            "relaxation s",
            "particle-steps/s",
            "error",
            "passed",
            "stable",
            "front",
        ]
        .map(String::from),
    );
    let mut table = vec![head];
    for (r, f) in rows.iter().zip(front) {
        let c = &r.cost;
        let mut line = vec![r.run_dir.clone()];
        line.extend(r.values.iter().cloned());
        line.extend([
            c.particles.map_or_else(dash, |v| v.to_string()),
            c.steps.map_or_else(dash, |v| v.to_string()),
            c.wall_seconds.map_or_else(dash, |v| format!("{v:.2}")),
            c.relaxation_seconds
                .map_or_else(dash, |v| format!("{v:.2}")),
            c.particle_steps_per_second
                .map_or_else(dash, |v| format!("{v:.3e}")),
            r.error.map_or_else(dash, |e| format!("{:.2} %", e * 100.0)),
            r.passed
                .map_or_else(dash, |p| if p { "yes" } else { "no" }.into()),
            if r.stable { "yes" } else { "no" }.into(),
            if *f { "*" } else { "" }.into(),
        ]);
        table.push(line);
    }
    let widths: Vec<usize> = (0..table[0].len())
        .map(|j| {
            table
                .iter()
                .map(|l| l[j].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for line in &table {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:<w$}"))
            .collect();
        println!("{}", cells.join("  ").trim_end());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// A `Vary` of `key` over `values`.
    fn vary(key: &str, values: &[&str]) -> Vary {
        Vary {
            key: key.into(),
            values: values.iter().map(|v| v.to_string()).collect(),
        }
    }

    #[test]
    fn vary_values_split_on_commas_outside_brackets_braces_and_quotes() {
        assert_eq!(
            parse_vary("resolution.dp=0.002, 0.001").unwrap(),
            vary("resolution.dp", &["0.002", "0.001"])
        );
        assert_eq!(
            parse_vary("density_diffusion=null,{method: fourtakas, delta: 0.1},[1, [2, 3]]")
                .unwrap()
                .values,
            ["null", "{method: fourtakas, delta: 0.1}", "[1, [2, 3]]"]
        );
        assert_eq!(
            split_values("'a,b',\"c,}d\",e").unwrap(),
            ["'a,b'", "\"c,}d\"", "e"]
        );
        // A value may itself hold `=`: only the first splits the key off.
        assert_eq!(parse_vary("name=a=b").unwrap(), vary("name", &["a=b"]));
    }

    #[test]
    fn bad_vary_texts_are_refused_with_the_reason() {
        let e = |t: &str| parse_vary(t).unwrap_err().to_string();
        assert!(
            e("resolution.dp").contains("expected KEY=V1,V2"),
            "{}",
            e("x")
        );
        assert!(e("=1,2").contains("no key"));
        assert!(e("kernel=").contains("an empty value"));
        assert!(e("kernel=a,,b").contains("an empty value"));
        assert!(e("kernel=a,").contains("an empty value"));
        assert!(e("x={a: 1").contains("unclosed bracket"));
        assert!(e("x=a}").contains("no bracket open"));
        assert!(e("x='a,b").contains("unclosed '"));
    }

    #[test]
    fn the_grid_is_the_product_with_the_first_key_slowest() {
        let g = grid(&[vary("a", &["1", "2"]), vary("b", &["x", "y", "z"])]);
        let flat: Vec<String> = g.iter().map(|p| p.join("")).collect();
        assert_eq!(flat, ["1x", "1y", "1z", "2x", "2y", "2z"]);
        assert_eq!(grid(&[vary("a", &["1"])]), vec![vec!["1".to_string()]]);
        assert_eq!(grid(&[]), vec![Vec::<String>::new()]);
    }

    #[test]
    fn the_pareto_front_keeps_the_points_nothing_beats_on_both() {
        let nan = f64::NAN;
        let pts = [
            (1.0, 0.10), // fastest: on the front
            (2.0, 0.05), // on
            (3.0, 0.05), // same error, slower than the last: off
            (2.0, 0.08), // same time as (2, 0.05), worse: off
            (4.0, 0.01), // most accurate: on
            (5.0, 0.20), // beaten on both: off
            (0.5, nan),  // unstable: off, and beats nothing
            (4.0, 0.01), // equal to an 'on' point: on as well
        ];
        assert_eq!(
            pareto_front(&pts),
            [true, true, false, false, true, false, false, true]
        );
        assert!(pareto_front(&[]).is_empty());
    }

    #[test]
    fn the_observed_order_is_the_least_squares_slope_of_the_logs() {
        // error = 3 dp^2 exactly.
        let pts: Vec<(f64, f64)> = [0.1, 0.05, 0.025]
            .iter()
            .map(|&d| (d, 3.0 * d * d))
            .collect();
        assert!((observed_order(&pts).unwrap() - 2.0).abs() < 1e-12);
        // Two points: the two-point order ln(e1/e2)/ln(d1/d2) = ln 4 / ln 2 = 2.
        assert!((observed_order(&[(0.2, 0.4), (0.1, 0.1)]).unwrap() - 2.0).abs() < 1e-12);
        // By hand: ln dp = 0, a, 2a (a = ln 2), ln e = 0, 0, a; the means are a and a/3:
        // slope = sum((x - a)(y - a/3)) / sum((x - a)^2) = (a^2/3 + 2a^2/3) / (2 a^2) = 1/2.
        let p = observed_order(&[(1.0, 1.0), (2.0, 1.0), (4.0, 2.0)]).unwrap();
        assert!((p - 0.5).abs() < 1e-12, "{p}");
        // Unusable points are left out; fewer than two distinct dp give none.
        let p = observed_order(&[(0.2, 0.4), (0.1, 0.1), (0.05, f64::NAN), (0.0, 1.0)]);
        assert!((p.unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(observed_order(&[(0.1, 0.2), (0.1, 0.3)]), None);
        assert_eq!(observed_order(&[(0.1, 0.2)]), None);
        assert_eq!(observed_order(&[]), None);
    }

    #[test]
    fn the_primary_error_is_the_largest_of_the_specs_error_keys() {
        let spec = |keys: &str| -> crate::spec::Spec {
            crate::spec::Spec::parse(
                &format!(
                    "title: t\nerror_keys: {keys}\nquick: {{expect: pass, checks: c}}\n\
                     results: {{metrics: m.json}}\n"
                ),
                "spec",
            )
            .unwrap()
        };
        let m = json!({"error": 0.09, "error_shifted": -0.0275});
        assert_eq!(spec("[error_shifted]").primary_error(&m), Some(0.0275));
        assert_eq!(spec("[error, error_shifted]").primary_error(&m), Some(0.09));
        let runs = json!({"runs": [{"relative_error": 0.39}, {"relative_error": -0.45}]});
        let per_run = spec("[\"runs.*.relative_error\"]");
        assert_eq!(per_run.primary_error(&runs), Some(0.45));
        assert_eq!(per_run.primary_error(&json!({"runs": []})), None);
        let gauges = json!({"gauges": {"H1": {"e": 0.02}, "H2": {"e": 0.07}}});
        let both = spec("[gauges.H1.e, gauges.H2.e]");
        assert_eq!(both.primary_error(&gauges), Some(0.07));
        // A key without a value (null or missing) leaves the case without one.
        let mut partial = gauges.clone();
        partial["gauges"]["H2"]["e"] = Value::Null;
        assert_eq!(both.primary_error(&partial), None);
        assert_eq!(spec("[error_shifted]").primary_error(&json!({})), None);
        assert_eq!(spec("[]").primary_error(&m), None);
        // Every validation but the stability study has an error metric and its keys.
        for f in crate::registry::FOLDERS {
            let spec = f.spec().unwrap();
            if f.name != "stability" {
                assert!(
                    spec.metric.is_some() && !spec.error_keys.is_empty(),
                    "{}",
                    f.name
                );
            }
        }
    }

    #[test]
    fn the_cost_of_the_solitary_runs_sums_steps_and_seconds() {
        let one = json!({"particles": 800, "steps": 1000, "wall_seconds": 0.5,
            "relaxation_seconds": 0.25, "particle_steps_per_second": 1.6e6});
        let c = Cost::of(&one);
        assert_eq!(c.particles, Some(800));
        assert_eq!(c.time(), Some(0.75));
        let runs = json!({"runs": [
            {"particles": 100, "steps": 10, "wall_seconds": 1.0, "relaxation_seconds": 0.5},
            {"particles": 300, "steps": 20, "wall_seconds": 3.0, "relaxation_seconds": 0.5}]});
        let c = Cost::of(&runs);
        assert_eq!(c.particles, Some(300));
        assert_eq!(c.steps, Some(30));
        assert_eq!(c.wall_seconds, Some(4.0));
        assert_eq!(c.relaxation_seconds, Some(1.0));
        // (100 * 10 + 300 * 20) / 4 s.
        assert_eq!(c.particle_steps_per_second, Some(1750.0));
        assert_eq!(Cost::of(&json!({})), Cost::default());
        assert_eq!(Cost::default().time(), None);
    }

    /// A row of `values` that took `time` seconds (no relaxation) in `dir`.
    fn row(values: &[&str], time: f64, error: Option<f64>, stable: bool, dir: &str) -> Row {
        Row {
            values: values.iter().map(|v| v.to_string()).collect(),
            cost: Cost {
                wall_seconds: Some(time),
                relaxation_seconds: Some(0.0),
                ..Cost::default()
            },
            error,
            passed: None,
            stable,
            run_dir: dir.into(),
        }
    }

    #[test]
    fn families_group_every_key_but_dp_and_the_cheapest_run_reaching_a_target() {
        let keys = vec![DP_KEY.to_string(), "kernel".to_string()];
        let rows = [
            row(&["0.02", "cubic"], 1.0, Some(0.05), true, "run_000"),
            row(&["0.02", "wendland"], 1.5, Some(0.03), true, "run_001"),
            row(&["0.01", "cubic"], 4.0, Some(0.02), true, "run_002"),
            row(&["0.01", "wendland"], 0.1, None, false, "run_003"),
        ];
        let f = families(&keys, &rows, "case");
        assert_eq!(
            f,
            [
                ("kernel=cubic".to_string(), vec![0, 2]),
                ("kernel=wendland".to_string(), vec![1, 3])
            ]
        );
        assert_eq!(family(&keys[..1], &rows[0].values, "case"), "case");
        // The unstable run is the fastest but reaches nothing.
        assert_eq!(cheapest_reaching(&rows, 0.03), Some(1));
        assert_eq!(cheapest_reaching(&rows, 0.025), Some(2));
        assert_eq!(cheapest_reaching(&rows, 0.01), None);
    }

    #[test]
    fn the_csv_has_a_column_per_key_and_quotes_flow_values() {
        let keys = vec!["density_diffusion".to_string()];
        let mut r = row(
            &["{method: fourtakas, delta: 0.1}"],
            1.23456,
            Some(0.0275),
            true,
            "run_000",
        );
        r.cost.particles = Some(800);
        r.cost.steps = Some(1200);
        r.cost.particle_steps_per_second = Some(2.63e6);
        r.passed = Some(true);
        let u = row(&["null"], 0.5, None, false, "run_001");
        let text = csv(&keys, &[r, u]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines[0],
            "density_diffusion,particles,steps,wall_seconds,relaxation_seconds,\
             particle_steps_per_second,error,passed,stable,run_dir"
        );
        assert_eq!(
            lines[1],
            "\"{method: fourtakas, delta: 0.1}\",800,1200,1.235,0.000,2.6300e6,0.027500,true,true,run_000"
        );
        assert_eq!(lines[2], "null,,,0.500,0.000,,,,false,run_001");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    }

    #[test]
    fn sweep_csv_reads_back_what_it_wrote() {
        let keys = vec!["resolution.dp".to_string(), "density_diffusion".to_string()];
        let rows = vec![
            row(
                &["0.01", "{method: fourtakas, delta: 0.1}"],
                1.5,
                Some(0.031),
                true,
                "run_0",
            ),
            row(&["0.005", "null"], 6.0, None, false, "run_1"),
        ];
        let (k, back) = parse_csv(&csv(&keys, &rows)).unwrap();
        assert_eq!(k, keys);
        assert_eq!(back.len(), 2);
        assert_eq!(back[0].values, rows[0].values);
        assert_eq!(back[0].error, Some(0.031));
        assert_eq!(back[1].error, None);
        assert!(!back[1].stable);
        assert_eq!(back[0].cost.time(), rows[0].cost.time());
        assert!(
            parse_csv("a,b\n1,2\n")
                .unwrap_err()
                .to_string()
                .contains("particles")
        );
    }

    #[test]
    fn run_directories_are_numbered_wide_enough_for_the_grid() {
        assert_eq!(run_name(7, 12), "run_007");
        assert_eq!(run_name(999, 1000), "run_999");
        assert_eq!(run_name(42, 1001), "run_0042");
        assert_eq!(run_name(0, 1), "run_000");
    }

    #[test]
    fn a_target_is_a_validation_or_an_existing_case_file() {
        assert!(matches!(
            Target::parse("dam_break_2d"),
            Ok(Target::Validation(v)) if v.name == "dam_break_2d"
        ));
        let e = Target::parse("no_such_case").err().unwrap().to_string();
        assert!(
            e.contains("neither a validation case (box_drop_2d, box_drop_3d,"),
            "{e}"
        );
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("flume.yaml");
        std::fs::write(&path, "version: 1\n").unwrap();
        let t = Target::parse(path.to_str().unwrap()).unwrap();
        assert_eq!(t.name(), "flume");
        // The overrides are checked against the case before any run.
        let t = Target::parse("dam_break_2d").unwrap();
        assert!(t.check(&["resolution.dp=0.002".into()]).is_ok());
        assert!(t.check(&["kernel=no_such_kernel".into()]).is_err());
    }
}
