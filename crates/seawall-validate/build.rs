//! Gives the crate the repository's root as `SEAWALL_REPOSITORY` (the validations name their
//! case files by absolute path, so that the geometry files a case reads are found from any
//! directory), and the list of validations: every folder of `validation/` with a
//! `validation.yaml`, its spec and case embedded (`$OUT_DIR/folders.rs`).

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let root = Path::new(&manifest).join("../..");
    let root = root.canonicalize().unwrap_or(root);
    println!("cargo:rustc-env=SEAWALL_REPOSITORY={}", root.display());
    println!("cargo:rerun-if-changed=build.rs");
    let validation = root.join("validation");
    println!("cargo:rerun-if-changed={}", validation.display());
    let mut names: Vec<String> = std::fs::read_dir(&validation)
        .expect("the repository has validation/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("validation.yaml").is_file())
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    let mut s =
        String::from("/// Every folder of `validation/` with a `validation.yaml`, by name.\n");
    s.push_str("pub const FOLDERS: &[Folder] = &[\n");
    for name in &names {
        let dir = validation.join(name);
        let spec = dir.join("validation.yaml").display().to_string();
        let case = dir.join("case.yaml");
        let case = if case.is_file() {
            let case = case.display().to_string();
            format!("Some((include_str!({case:?}), {case:?}))")
        } else {
            "None".into()
        };
        let _ = writeln!(
            s,
            "    Folder {{ name: {name:?}, spec: include_str!({spec:?}), case: {case} }},"
        );
    }
    s.push_str("];\n");
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    std::fs::write(Path::new(&out).join("folders.rs"), s).expect("OUT_DIR is writable");
}
