//! The one error type of the case crate.

use std::fmt;

/// Where in its input a [`CaseError`] points.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ErrorLocation {
    /// A position in the case file: 1-based line and column (the column counts characters).
    Text {
        /// 1-based line.
        line: u64,
        /// 1-based column, in characters.
        column: u64,
    },
    /// A `--set` override; holds the override as it was given (`resolution.dp=-1`).
    Override(String),
    /// The file as a whole (it could not be read, or the parser knew no position).
    File,
}

/// A problem with a case file or one of its overrides.
///
/// Displayed as `FILE:LINE:COLUMN: FIELD: what was expected`, where `FIELD` is a dotted path
/// such as `fluid_regions[0].radius`; for a value that came from an override the position is
/// the override itself: `--set resolution.dp=-1: resolution.dp: expected a positive number`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CaseError {
    /// The label of the case file (its path, or the label given to [`crate::parse_str`]).
    pub file: String,
    /// Where the error points.
    pub location: ErrorLocation,
    /// Dotted path of the field (`resolution.dp`, `walls[1].points`); `yaml` for syntax errors;
    /// empty when the error concerns the whole file.
    pub field: String,
    /// What was expected (and what was found).
    pub message: String,
}

impl CaseError {
    /// A new error.
    pub fn new(
        file: impl Into<String>,
        location: ErrorLocation,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            file: file.into(),
            location,
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.location {
            ErrorLocation::Text { line, column } => write!(f, "{}:{line}:{column}: ", self.file)?,
            ErrorLocation::Override(text) => write!(f, "--set {text}: ")?,
            ErrorLocation::File => write!(f, "{}: ", self.file)?,
        }
        if !self.field.is_empty() {
            write!(f, "{}: ", self.field)?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for CaseError {}

/// `[0, -9.81]`.
pub(crate) fn vec_text(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(f64::to_string).collect();
    format!("[{}]", parts.join(", "))
}
