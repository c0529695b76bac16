//! Every validation `seawall validate` knows: each folder of `validation/` with a
//! `validation.yaml`, found when the crate is built. A folder's spec states its analysis as
//! `comparisons:` ([`compare`](crate::compare)), or names under `code:` one of the
//! [`ANALYSES`] written in Rust for what no comparison covers.

use std::path::{Path, PathBuf};

use crate::error::{ValidateError, malformed};
use crate::runner::Control;
use crate::spec::Spec;
use crate::{box_drop, compare, floating_box, solitary_runup, spheric2, stability, wedge_entry};

/// A folder of `validation/`.
pub struct Folder {
    /// Its name, which `seawall validate` takes.
    pub name: &'static str,
    /// Its `validation.yaml` ([`Spec`]).
    pub spec: &'static str,
    /// Its `case.yaml` and that file's absolute path (which names the case in errors and
    /// anchors the geometry files it reads, so that it runs from any directory), if it has
    /// one.
    pub case: Option<(&'static str, &'static str)>,
}

include!(concat!(env!("OUT_DIR"), "/folders.rs"));

/// The signature of an analysis in Rust: run it into the output directory (`--quick`,
/// `--set` overrides, how to run); whether all its targets were met.
pub type Validate = fn(&Path, bool, &[String], &Control) -> Result<bool, ValidateError>;

/// The analyses in Rust, by the name a spec's `code:` gives: those no comparison covers
/// (a crest celerity, a heave decay, a body's velocity, run-up laws, probe rules, the
/// stability study's grids).
pub const ANALYSES: [(&str, Validate); 7] = [
    ("box_drop_2d", box_drop::validate),
    ("box_drop_3d", box_drop::validate_3d),
    ("floating_box_2d", floating_box::validate),
    ("solitary_runup", solitary_runup::validate),
    ("spheric2", spheric2::validate),
    ("stability", stability::validate),
    ("wedge_entry_2d", wedge_entry::validate),
];

impl Folder {
    /// Its spec.
    pub fn spec(&self) -> Result<Spec, ValidateError> {
        Spec::parse(self.spec, &self.spec_file())
    }

    /// Its spec's path from the repository's root, as errors name it.
    pub fn spec_file(&self) -> String {
        format!("validation/{}/validation.yaml", self.name)
    }

    /// The folder.
    pub fn dir(&self) -> PathBuf {
        Path::new(crate::REPOSITORY)
            .join("validation")
            .join(self.name)
    }

    /// Its case's text and file, or an error if it has no `case.yaml`.
    pub fn case(&self) -> Result<(&'static str, &'static str), ValidateError> {
        self.case
            .ok_or_else(|| malformed(format!("validation/{}: no case.yaml to compare", self.name)))
    }
}

/// The folder called `name`, if there is one.
pub fn folder(name: &str) -> Option<&'static Folder> {
    FOLDERS.iter().find(|f| f.name == name)
}

/// The validation called `name` that runs one case file (not a study of several), if there is
/// one.
pub fn validation(name: &str) -> Option<&'static Folder> {
    folder(name).filter(|f| f.case.is_some())
}

/// The names of every validation, comma-separated, for error messages.
pub fn names() -> String {
    join(FOLDERS.iter())
}

/// The names of the validations that run one case file, comma-separated.
pub fn validation_names() -> String {
    join(FOLDERS.iter().filter(|f| f.case.is_some()))
}

fn join<'a>(folders: impl Iterator<Item = &'a Folder>) -> String {
    folders.map(|f| f.name).collect::<Vec<_>>().join(", ")
}

/// The names and specs of every validation, in the order `seawall validate all` runs them.
pub fn all() -> impl Iterator<Item = (&'static str, &'static str)> {
    FOLDERS.iter().map(|f| (f.name, f.spec))
}

/// The spec of the validation called `name`, if there is one (every spec parses: a test
/// holds it).
pub fn spec(name: &str) -> Option<Spec> {
    folder(name)?.spec().ok()
}

/// The analysis in Rust called `code`.
fn analysis(code: &str, file: &str) -> Result<Validate, ValidateError> {
    ANALYSES
        .iter()
        .find(|(name, _)| *name == code)
        .map(|(_, run)| *run)
        .ok_or_else(|| {
            let known: Vec<&str> = ANALYSES.iter().map(|(n, _)| *n).collect();
            malformed(format!(
                "{file}: code: no analysis called `{code}`; the analyses are {}",
                known.join(", ")
            ))
        })
}

/// Run the validation called `name` into `out`; whether all its targets were met.
pub fn run(
    name: &str,
    out: &Path,
    quick: bool,
    sets: &[String],
    ctl: &Control,
) -> Result<bool, ValidateError> {
    let f = folder(name).ok_or_else(|| ValidateError::Unknown {
        name: name.to_owned(),
        known: names(),
    })?;
    let spec = f.spec()?;
    match &spec.code {
        Some(code) => analysis(code, &f.spec_file())?(out, quick, sets, ctl),
        None if !spec.comparisons.is_empty() => compare::validate(f, &spec, out, quick, sets, ctl),
        None => Err(malformed(format!(
            "{}: neither `comparisons:` nor `code:`: the validation has no analysis",
            f.spec_file()
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tests run in the crate's directory, not the repository's root: every case, the
    /// geometry files it reads included, builds from there.
    #[test]
    fn every_case_builds_from_outside_the_repository_root() {
        assert_ne!(
            std::env::current_dir().unwrap(),
            Path::new(crate::REPOSITORY)
        );
        for f in FOLDERS {
            let Some((text, file)) = f.case else {
                continue;
            };
            assert!(Path::new(file).is_absolute(), "{file}");
            let case = seawall_case::parse_str(text, file, &[]).unwrap();
            let built = match case.dimension() {
                2 => case.build::<2>().map(|s| s.positions.len()),
                _ => case.build::<3>().map(|s| s.positions.len()),
            };
            assert!(built.unwrap_or_else(|e| panic!("{e}")) > 0, "{}", f.name);
        }
    }

    /// Every folder of `validation/` with a `validation.yaml` is a validation, and each states
    /// an analysis that exists: comparisons that check against its case (every expression
    /// names known values, every reference has its columns), or a `code:` of [`ANALYSES`].
    #[test]
    fn every_validation_folder_is_registered_with_an_analysis() {
        let root = Path::new(crate::REPOSITORY).join("validation");
        let mut folders: Vec<String> = std::fs::read_dir(&root)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.join("validation.yaml").exists())
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        folders.sort();
        let listed: Vec<&str> = all().map(|(name, _)| name).collect();
        assert_eq!(folders, listed);
        for f in FOLDERS {
            let spec = f.spec().unwrap();
            match &spec.code {
                Some(code) => {
                    analysis(code, &f.spec_file()).unwrap();
                    assert!(spec.comparisons.is_empty(), "{}", f.name);
                }
                None => {
                    let (text, file) = f.case().unwrap();
                    let case = seawall_case::parse_str(text, file, &[]).unwrap();
                    let facts = match case.dimension() {
                        2 => compare::facts(&case.build::<2>().unwrap()),
                        _ => compare::facts(&case.build::<3>().unwrap()),
                    };
                    compare::check(f, &spec, &facts).unwrap_or_else(|e| panic!("{e}"));
                }
            }
        }
        let e = analysis("nothing", "v.yaml").err().unwrap().to_string();
        assert!(
            e.contains("v.yaml: code: no analysis called `nothing`; the analyses are box_drop_2d"),
            "{e}"
        );
    }
}
