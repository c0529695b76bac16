//! Any bytes as a case file: parsing, validation and the scene build (the particle fill)
//! must return a scene or an error, never panic, hang or exhaust memory.
//!
//! The case is labelled as a file in `tests/cases/good/`, so that the geometry files its
//! seeds name (`../geometry/beach.csv`, the test geometry of `crates/seawall-case/tests/`,
//! the repository's `geometry/`) are read: walls, beds, solids and wave-maker laws from
//! files are fuzzed with the rest (`run.sh` seeds the corpus, `case.dict` holds the
//! schema's words).
#![no_main]

use libfuzzer_sys::fuzz_target;

/// Where the fuzzed case "is": its relative file names resolve from this folder.
const LABEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/cases/good/fuzz.yaml");

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // A few overrides ride along after a NUL byte, one per line.
    let (case, sets) = text.split_once('\0').unwrap_or((text, ""));
    let sets: Vec<String> = sets.lines().map(str::to_owned).collect();
    if let Ok(case) = seawall_case::parse_str(case, LABEL, &sets) {
        let _ = match case.dimension() {
            2 => case.build_within::<2>(2e5).map(|s| s.positions.len()),
            _ => case.build_within::<3>(2e5).map(|s| s.positions.len()),
        };
    }
});
