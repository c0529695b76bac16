//! `validation/<name>/validation.yaml`: what `seawall validate` and its report need to know
//! of a validation beyond its case file.

use serde::Deserialize;

/// A validation's spec.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// One line: the experiment and what is compared.
    pub title: String,
    /// The primary error: what the sweep's error column and the report show (none for the
    /// stability study).
    #[serde(default)]
    pub metric: Option<String>,
    /// The key of `metrics.json` holding the primary error's target, where it has one.
    #[serde(default)]
    pub target_key: Option<String>,
    /// What the quick (coarse) run checks.
    pub quick: Quick,
}

/// What the quick run of a validation checks, and what CI expects of it.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quick {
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

impl Spec {
    /// The spec in `text`, read from the file `file` (named in the error).
    pub fn parse(text: &str, file: &str) -> Result<Self, String> {
        serde_saphyr::from_str(text).map_err(|e| format!("{file}: {e}"))
    }
}
