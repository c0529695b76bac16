//! The workspace integration tests, one module per file, in one test binary: each binary
//! would compile the generic run loop again and link its own copy (measured on the 2-core
//! Xeon: five binaries took 122 s of build time, this one 47 s).

mod case_files;
mod diagnostics;
mod gauges;
mod hydrostatic;
mod runs;
mod tensile;
