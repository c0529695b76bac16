//! Gives the crate the repository's root as `SEAWALL_REPOSITORY`: the validations name their
//! case files by absolute path, so that the geometry files a case reads are found from any
//! directory.

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let root = std::path::Path::new(&manifest).join("../..");
    let root = root.canonicalize().unwrap_or(root);
    println!("cargo:rustc-env=SEAWALL_REPOSITORY={}", root.display());
    println!("cargo:rerun-if-changed=build.rs");
}
