//! The status table of `README.md` (`seawall validate status`): one row per validation
//! from its committed primary result, `validation/<name>/results/<results.metrics>` of its
//! `validation.yaml`, with its primary error and target as the report reads them.

use std::fmt::Write as _;
use std::path::Path;

use serde_json::Value;

use crate::error::{ValidateError, io, malformed};
use crate::registry;
use crate::report::particles;
use crate::spec::Spec;

/// The line before the table in `README.md`.
pub const BEGIN: &str = "<!-- validation-status:begin -->";
/// The line after it.
pub const END: &str = "<!-- validation-status:end -->";

/// The status table of the validations of the repository at `repo`, as Markdown.
pub fn table(repo: &Path) -> Result<String, ValidateError> {
    let mut s = String::from(
        "| validation | what | primary error | target | verdict | resolution | particles |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for (name, text) in registry::all() {
        let spec: Spec = Spec::parse(text, &format!("validation/{name}/validation.yaml"))?;
        let file = format!("validation/{name}/results/{}", spec.results.metrics);
        let path = repo.join(&file);
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        let m: Value = serde_json::from_str(&text)
            .map_err(|e| malformed(format!("{}: {e}", path.display())))?;
        let error = spec
            .primary_error(&m)
            .map_or_else(|| "—".into(), |e| percent(e, 2));
        let _ = writeln!(
            s,
            "| [`{name}`](validation/{name}/) | {} | [{error}]({file}) | {} | {} | {} | {} |",
            spec.title,
            target(&spec, &m),
            match m["passed"].as_bool() {
                Some(true) => "**passes**",
                Some(false) => "fails",
                None => "—",
            },
            resolution(&m),
            particles(&m).map_or_else(|| "—".into(), grouped)
        );
    }
    Ok(s)
}

/// The table between [`BEGIN`] and [`END`] in `readme`, without the blank lines around it.
pub fn block(readme: &str) -> Option<&str> {
    let start = readme.find(BEGIN)? + BEGIN.len();
    let end = start + readme[start..].find(END)?;
    Some(readme[start..end].trim())
}

/// `v` as a percentage with `decimals` decimals.
fn percent(v: f64, decimals: usize) -> String {
    format!("{:.*} %", decimals, 100.0 * v)
}

/// The primary error's target: the value of the spec's `target_key` in `m`, or the targets
/// of its runs.
fn target(spec: &Spec, m: &Value) -> String {
    let short = |v: f64| {
        let s = format!("{:.2}", 100.0 * v);
        format!("{} %", s.trim_end_matches('0').trim_end_matches('.'))
    };
    if let Some(t) = spec.target_key.as_deref().and_then(|k| m[k].as_f64()) {
        return short(t);
    }
    let runs: Vec<String> = m["runs"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|r| r["target"].as_f64().map(short))
        .collect();
    if runs.is_empty() {
        "—".into()
    } else {
        runs.join(" / ")
    }
}

/// The resolution of a result: its `resolution`, `a_over_dp`, `dp_m`, or its runs'
/// `d_over_dp`.
fn resolution(m: &Value) -> String {
    if let Some(r) = m["resolution"].as_str() {
        return r.into();
    }
    if let Some(a) = m["a_over_dp"].as_f64() {
        return format!("a/dp = {a}");
    }
    if let Some(dp) = m["dp_m"].as_f64() {
        return format!("dp = {dp} m");
    }
    let runs: Vec<String> = m["runs"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|r| r["d_over_dp"].as_f64().map(|d| format!("{d:.0}")))
        .collect();
    match runs.first() {
        Some(d) if runs.iter().all(|r| r == d) => format!("d/dp = {d}"),
        Some(_) => format!("d/dp = {}", runs.join(" / ")),
        None => "—".into(),
    }
}

/// `n` with its thousands apart: 24 000.
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut s = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            s.push(' ');
        }
        s.push(c);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_readme_holds_the_status_table_of_the_committed_results() {
        let repo = Path::new(crate::REPOSITORY);
        let readme = std::fs::read_to_string(repo.join("README.md")).unwrap();
        let table = table(repo).unwrap();
        assert_eq!(
            block(&readme),
            Some(table.trim()),
            "README.md's status table is not that of the committed results: put the output of \
             `seawall validate status` between {BEGIN} and {END}"
        );
    }

    #[test]
    fn the_table_reads_targets_resolutions_and_counts() {
        assert_eq!(grouped(7), "7");
        assert_eq!(grouped(24_000), "24 000");
        assert_eq!(grouped(203_278), "203 278");
        assert_eq!(percent(0.027534, 2), "2.75 %");
        let runs = serde_json::json!({"runs": [
            {"target": 0.05, "d_over_dp": 20.0}, {"target": 0.1, "d_over_dp": 20.0}
        ]});
        let spec: Spec = Spec::parse(
            "title: t\nquick: {expect: pass, checks: c}\nresults: {metrics: m.json}\n",
            "spec",
        )
        .unwrap();
        assert_eq!(target(&spec, &runs), "5 % / 10 %");
        assert_eq!(resolution(&runs), "d/dp = 20");
        assert_eq!(
            resolution(&serde_json::json!({"a_over_dp": 40.0})),
            "a/dp = 40"
        );
        assert_eq!(
            block("x\n<!-- validation-status:begin -->\n\n| a |\n\n<!-- validation-status:end -->"),
            Some("| a |")
        );
    }
}
