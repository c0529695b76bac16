//! `validation/<name>/validation.yaml`: what `seawall validate` and its report need to know
//! of a validation beyond its case file: the targets, and the windows and thresholds that
//! belong to the experiment or its record rather than to the case. Positions and sizes are
//! never here: the analyses read them from the scene the case builds.

use std::collections::BTreeMap;

use serde::Deserialize;
use serde::de::{DeserializeOwned, IgnoredAny};

use serde_json::Value;

use crate::compare::{Comparison, Resolution};
use crate::error::{ValidateError, malformed};

/// A validation's spec, with its own `targets:` and `analysis:` sections as `T` and `A`
/// (each validation's types, which refuse unknown keys; [`IgnoredAny`] where only the
/// shared fields are read).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec<T = IgnoredAny, A = IgnoredAny> {
    /// One line: the experiment and what is compared.
    pub title: String,
    /// The Rust analysis of a validation that its `comparisons` do not cover, by name (see
    /// `registry::ANALYSES`); without it the comparisons are the analysis.
    #[serde(default)]
    pub code: Option<String>,
    /// The primary error: what the sweep's error column and the report show (none for the
    /// stability study).
    #[serde(default)]
    pub metric: Option<String>,
    /// The keys of `metrics.json` whose largest absolute value is the primary error: dotted
    /// paths, a `*` running over a list (`runs.*.relative_error`).
    #[serde(default)]
    pub error_keys: Vec<String>,
    /// The key of `metrics.json` holding the primary error's target, where it has one.
    #[serde(default)]
    pub target_key: Option<String>,
    /// The targets, each a number `metrics.json` repeats under the same key.
    pub targets: Option<T>,
    /// The analysis' own figures: windows, thresholds, estimates.
    pub analysis: Option<A>,
    /// The gauges compared with reference records, and the figures judged or reported.
    #[serde(default)]
    pub comparisons: Vec<Comparison>,
    /// How `metrics.json` and the charts state the run's resolution (by default `dp`).
    #[serde(default)]
    pub resolution: Option<Resolution>,
    /// What the quick (coarse) run changes and checks.
    pub quick: Quick,
    /// The committed results.
    pub results: Results,
}

/// What the quick run of a validation changes and checks, and what CI expects of it.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quick {
    /// Its `--set` overrides, before the user's.
    #[serde(default)]
    pub set: Vec<String>,
    /// Its overrides of each case of a study that runs several, by the case file's stem.
    #[serde(default)]
    pub cases: BTreeMap<String, Vec<String>>,
    /// What it must do.
    pub expect: Expect,
    /// In words, what it checks and what it does not.
    pub checks: String,
}

/// What a quick run must do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Expect {
    /// Meet its targets.
    Pass,
    /// Run to its end without an error; its targets are met only at finer resolutions.
    Runs,
}

/// The committed results of a validation, under its `results/`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Results {
    /// The `metrics.json` of the run the README's status table shows.
    pub metrics: String,
}

impl<T: DeserializeOwned, A: DeserializeOwned> Spec<T, A> {
    /// The spec in `text`, read from the file `file` (named in the error).
    pub fn parse(text: &str, file: &str) -> Result<Self, ValidateError> {
        serde_saphyr::from_str(text).map_err(|e| malformed(format!("{file}: {e}")))
    }

    /// Its `targets:` section, which the validation requires.
    pub fn targets(&self) -> Result<&T, ValidateError> {
        self.targets.as_ref().ok_or_else(|| {
            malformed(format!(
                "validation.yaml of `{}`: no `targets:`",
                self.title
            ))
        })
    }

    /// Its `analysis:` section, which the validation requires.
    pub fn analysis(&self) -> Result<&A, ValidateError> {
        self.analysis.as_ref().ok_or_else(|| {
            malformed(format!(
                "validation.yaml of `{}`: no `analysis:`",
                self.title
            ))
        })
    }

    /// The overrides of a run: with `quick`, the quick run's, then `overrides`.
    pub fn sets(&self, quick: bool, overrides: &[String]) -> Vec<String> {
        let quick = if quick {
            self.quick.set.as_slice()
        } else {
            &[]
        };
        quick.iter().chain(overrides).cloned().collect()
    }
}

impl<T, A> Spec<T, A> {
    /// The primary error of a run's `metrics.json`: the largest absolute value of its
    /// [`error_keys`](Spec::error_keys); `None` if it has none, or any is missing or not a
    /// finite number.
    pub fn primary_error(&self, metrics: &Value) -> Option<f64> {
        let mut values = Vec::new();
        for key in &self.error_keys {
            let segments: Vec<&str> = key.split('.').collect();
            collect(metrics, &segments, &mut values)?;
        }
        values
            .into_iter()
            .map(f64::abs)
            .reduce(f64::max)
            .filter(|e| e.is_finite())
    }
}

/// The numbers at the path `segments` under `v` (a `*` runs over a list), added to `out`;
/// `None` if one is missing.
fn collect(v: &Value, segments: &[&str], out: &mut Vec<f64>) -> Option<()> {
    match segments {
        [] => out.push(v.as_f64()?),
        ["*", rest @ ..] => {
            for item in v.as_array()? {
                collect(item, rest, out)?;
            }
        }
        [key, rest @ ..] => collect(v.get(*key)?, rest, out)?,
    }
    Some(())
}

/// The `targets:` or `analysis:` section of a validation that has none: any key there is an
/// error.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nothing {}
