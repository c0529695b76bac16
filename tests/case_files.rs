//! Case files: every `tests/cases/good/*.yaml` loads and builds; every
//! `tests/cases/bad/*.yaml` fails with an error containing its sibling `*.expected` text
//! (which includes `LINE:COLUMN` and the field); the shipped `cases/*.yaml` and every
//! validation's `case*.yaml` load and build.
//!
//! Set `SEAWALL_PRINT_ERRORS=1` to print the actual error of every bad case.

use seawall_case::{Case, CaseError, load};
use seawall_tests::repo_root;
use std::path::{Path, PathBuf};

/// The `*.yaml` files of `dir`, sorted.
fn yaml_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}

/// Builds a case in its own dimension; returns the particle count.
fn build(case: &Case) -> Result<usize, CaseError> {
    match case.dimension() {
        2 => case.build::<2>().map(|s| s.positions.len()),
        3 => case.build::<3>().map(|s| s.positions.len()),
        d => panic!("dimension {d} passed validation"),
    }
}

#[test]
fn good_cases_load_and_build() {
    let files = yaml_files(&repo_root().join("tests/cases/good"));
    assert!(files.len() >= 4, "expected the good cases, found {files:?}");
    for path in files {
        let case = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let n = build(&case).unwrap_or_else(|e| panic!("{e}"));
        assert!(n > 0, "{}: no particles", path.display());
    }
}

#[test]
fn bad_cases_fail_with_the_expected_error() {
    let files = yaml_files(&repo_root().join("tests/cases/bad"));
    assert!(
        files.len() >= 15,
        "expected at least 15 bad cases, found {}",
        files.len()
    );
    let print = std::env::var_os("SEAWALL_PRINT_ERRORS").is_some();
    let mut failures = Vec::new();
    for path in &files {
        let expected_path = path.with_extension("expected");
        let expected = std::fs::read_to_string(&expected_path)
            .unwrap_or_else(|e| panic!("{}: {e}", expected_path.display()));
        let expected = expected.trim();
        assert!(!expected.is_empty(), "{} is empty", expected_path.display());
        let result = load(path, &[]).and_then(|case| build(&case));
        let message = match result {
            Ok(n) => format!("<no error: {n} particles>"),
            Err(e) => e.to_string(),
        };
        if print {
            println!("{message}");
        }
        if !message.contains(expected) {
            failures.push(format!(
                "{}\n  expected: {expected}\n  got:      {message}",
                path.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // No stray expectation without its case.
    for entry in std::fs::read_dir(repo_root().join("tests/cases/bad")).expect("bad/") {
        let p = entry.expect("entry").path();
        if p.extension().is_some_and(|e| e == "expected") {
            assert!(
                p.with_extension("yaml").exists(),
                "{} has no case file",
                p.display()
            );
        }
    }
}

#[test]
fn shipped_cases_load_and_build() {
    let root = repo_root();
    let d2 = load(&root.join("cases/dam_break_2d.yaml"), &[]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(d2.dimension(), 2);
    let s2 = d2.build::<2>().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s2.positions.len(), 40 * 80);
    let d3 = load(&root.join("cases/dam_break_3d.yaml"), &[]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(d3.dimension(), 3);
    let s3 = d3.build::<3>().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s3.positions.len(), 10 * 15 * 20);
    for path in yaml_files(&root.join("cases")) {
        let case = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        assert!(build(&case).unwrap_or_else(|e| panic!("{e}")) > 0);
    }
}

/// The case files of a validation folder: `case.yaml`, or `case_<what>.yaml` where it runs
/// several, sorted.
fn validation_cases(dir: &Path) -> Vec<PathBuf> {
    yaml_files(dir)
        .into_iter()
        .filter(|p| {
            let stem = p
                .file_stem()
                .map_or(String::new(), |s| s.to_string_lossy().into());
            stem == "case" || stem.starts_with("case_")
        })
        .collect()
}

#[test]
fn validation_cases_load_and_build() {
    let root = repo_root().join("validation");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("{}: {e}", root.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.join("validation.yaml").is_file())
        .collect();
    dirs.sort();
    assert!(
        dirs.len() >= 10,
        "expected the validation folders, found {dirs:?}"
    );
    for dir in dirs {
        // Every YAML file of a folder is its spec or one of its cases.
        let cases = validation_cases(&dir);
        assert_eq!(
            cases.len() + 1,
            yaml_files(&dir).len(),
            "{}: a YAML file that is neither validation.yaml nor a case*.yaml",
            dir.display()
        );
        assert!(!cases.is_empty(), "{}: no case file", dir.display());
        for path in cases {
            let case = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
            let n = build(&case).unwrap_or_else(|e| panic!("{e}"));
            assert!(n > 0, "{}: no particles", path.display());
        }
    }
}

/// The gallery's copies of validation cases, `cases/` against `validation/<name>/case.yaml`,
/// which the validation runs: the gallery comments them for users, but they must build the
/// same scene.
#[test]
fn gallery_cases_of_validations_build_the_validations_scenes() {
    let root = repo_root();
    for (gallery, validation) in [
        ("dam_break_2d.yaml", "dam_break_2d"),
        ("spheric2_dam_break_3d.yaml", "spheric2"),
        ("floating_box_2d.yaml", "floating_box_2d"),
        ("box_impact_3d.yaml", "box_impact_3d"),
    ] {
        let a = load(&root.join("cases").join(gallery), &[]).unwrap_or_else(|e| panic!("{e}"));
        let path = root.join("validation").join(validation).join("case.yaml");
        let b = load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
        let same = match a.dimension() {
            2 => a.build::<2>().unwrap() == b.build::<2>().unwrap(),
            _ => a.build::<3>().unwrap() == b.build::<3>().unwrap(),
        };
        assert!(same, "cases/{gallery} and {} differ", path.display());
    }
}

#[test]
fn overrides_on_a_shipped_case() {
    let path = repo_root().join("cases/dam_break_2d.yaml");
    let o = vec![
        "resolution.dp=0.0028575".to_owned(),
        "time.end=0.01".to_owned(),
    ];
    let s = load(&path, &o)
        .and_then(|c| c.build::<2>())
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.positions.len(), 20 * 40);
    assert_eq!(s.end_time, 0.01);
    let e = load(&path, &["resolution.dp=-1".to_owned()]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "--set resolution.dp=-1: resolution.dp: expected a positive number, found -1"
    );
    let e = load(&path, &["walls[0].open_top=maybe".to_owned()]).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("--set walls[0].open_top=maybe: walls[0].open_top: "),
        "{e}"
    );
    let e = load(&repo_root().join("tests/cases/no_such_file.yaml"), &[]).unwrap_err();
    assert!(
        e.to_string()
            .contains("no_such_file.yaml: cannot read the case file"),
        "{e}"
    );
}
