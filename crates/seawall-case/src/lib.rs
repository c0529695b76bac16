//! seawall's case files: the YAML schema, validation with located errors, defaults, `--set`
//! overrides, and building a [`Scene`] (particle fill, walls, resolved parameters).
//!
//! A case file is YAML, SI units, `version: 1`, unknown fields rejected, every choice a
//! snake_case string. A minimal 2D case:
//!
//! ```yaml
//! version: 1
//! dimension: 2
//! resolution: { dp: 0.01 }
//! time: { end: 0.5 }
//! walls:
//!   - { type: tank, min: [0, 0], max: [1, 0.5] }
//! fluid_regions:
//!   - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }
//! ```
//!
//! Everything left out takes the value in [`defaults`]; [`Scene::defaults_applied`] lists them.
//! The full schema is the set of types in [`schema`]; `cases/dam_break_2d.yaml` writes every
//! field out.
//!
//! Every error reads `FILE:LINE:COLUMN: FIELD: what was expected`, or
//! `--set OVERRIDE: FIELD: ...` for a value that came from an override. How overrides keep
//! the line numbers of the rest of the file is described in the `tree` module: they are
//! grafted into the located YAML tree, not patched into the text.
//!
//! ```
//! let text = "version: 1\ndimension: 2\nresolution: { dp: 0.01 }\ntime: { end: 0.5 }\n\
//!             fluid_regions:\n  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }\n";
//! let case = seawall_case::parse_str(text, "mini.yaml", &["time.end=0.25".into()])?;
//! let scene = case.build::<2>()?;
//! assert_eq!(scene.positions.len(), 20 * 40);
//! assert_eq!(scene.end_time, 0.25);
//! let err = seawall_case::parse_str(text, "mini.yaml", &["resolution.dp=-1".into()]).unwrap_err();
//! assert_eq!(err.to_string(), "--set resolution.dp=-1: resolution.dp: expected a positive number, found -1");
//! # Ok::<(), seawall_case::CaseError>(())
//! ```

pub mod bed;
mod de;
pub mod defaults;
pub mod display;
mod error;
mod fill;
pub mod geometry;
mod resolve;
mod scene;
pub mod schema;
mod series;
mod settings;
mod tree;

use std::path::Path;

pub use error::{CaseError, ErrorLocation};
pub use scene::{Gauge, GaugeKind, Relaxation, Scene};
pub use schema::{CaseSpec, OutputField};
pub use settings::CheckpointPolicy;

use tree::{Node, Value};

/// A parsed, validated case, ready to [`build`](Case::build) in its dimension.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    file: String,
    spec: CaseSpec,
    settings: settings::Settings,
}

impl Case {
    /// The case's dimension, 2 or 3: call [`build`](Case::build) with this `D`.
    pub fn dimension(&self) -> usize {
        self.settings.dimension
    }

    /// The case name (`name:`, or the file stem).
    pub fn name(&self) -> &str {
        &self.settings.name
    }

    /// The `description:`, if any.
    pub fn description(&self) -> Option<&str> {
        self.settings.description.as_deref()
    }

    /// The file label errors use.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The case as written (after overrides), before defaults.
    pub fn spec(&self) -> &CaseSpec {
        &self.spec
    }

    /// Fills the fluid regions and resolves what depends on the fill (`fluid.depth`, `c0`
    /// from `coef_sound`, `boundary.k: auto`). Fails if `D` is not [`Case::dimension`], if
    /// a region yields no particles, or if some of them lie outside a tank of the walls.
    pub fn build<const D: usize>(&self) -> Result<Scene<D>, CaseError> {
        self.build_within::<D>(defaults::MAX_LATTICE_POINTS)
    }

    /// [`build`](Self::build) scanning at most `max_points` lattice points per region (and
    /// keeping at most that many particles): a smaller budget for fuzzing.
    pub fn build_within<const D: usize>(&self, max_points: f64) -> Result<Scene<D>, CaseError> {
        scene::build::<D>(&self.settings, &self.file, max_points)
    }
}

/// Reads, overrides and validates the case file at `path`.
///
/// Each override is `path.to.key=VALUE` (`resolution.dp=0.002`, `kernel=wendland_c2`,
/// `fluid_regions[0].velocity=[1, 0]`); `VALUE` is parsed as YAML. Overrides apply in order,
/// before validation; a key path the schema does not know is an error.
pub fn load(path: &Path, overrides: &[String]) -> Result<Case, CaseError> {
    let label = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| {
        CaseError::new(
            &label,
            ErrorLocation::File,
            "",
            format!("cannot read the case file: {e}"),
        )
    })?;
    parse_str(&text, &label, overrides)
}

/// As [`load`], for case text held in memory; `file_label` names it in errors (and its stem
/// is the default case name).
pub fn parse_str(text: &str, file_label: &str, overrides: &[String]) -> Result<Case, CaseError> {
    let mut root = tree::parse_yaml(text, file_label)?;
    for o in overrides {
        tree::apply_override(&mut root, o, file_label)?;
    }
    precheck(&root, file_label)?;
    let spec: CaseSpec = de::from_node(&root, "", file_label)?;
    let settings = resolve::resolve(&spec, &root, file_label)?;
    Ok(Case {
        file: file_label.to_owned(),
        spec,
        settings,
    })
}

/// The checks that must come before the schema: the document is a mapping, and its
/// `version` is one this crate reads (a newer file may well have fields we do not know).
fn precheck(root: &Node, file: &str) -> Result<(), CaseError> {
    if !matches!(root.value, Value::Map(_)) {
        return Err(CaseError::new(
            file,
            root.at.clone(),
            "(document)",
            format!(
                "expected a mapping of case settings (version, dimension, resolution, ...), \
                 found {}",
                root.value.describe()
            ),
        ));
    }
    if let Some(v) = root.get("version") {
        match v.value {
            Value::UInt(n) if n == u64::from(defaults::VERSION) => {}
            Value::UInt(n) => {
                return Err(CaseError::new(
                    file,
                    v.at.clone(),
                    "version",
                    format!(
                        "unsupported case-file version {n}: this seawall reads version {}",
                        defaults::VERSION
                    ),
                ));
            }
            ref other => {
                return Err(CaseError::new(
                    file,
                    v.at.clone(),
                    "version",
                    format!(
                        "expected the schema version number {}, found {}",
                        defaults::VERSION,
                        other.describe()
                    ),
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
