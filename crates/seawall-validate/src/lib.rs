//! seawall's validations against experiment and analytic solutions.
//!
//! Each validation is a folder of `validation/` ([`registry`]): it runs the case file there and
//! compares the run's gauges with reference data, as its `validation.yaml` states
//! ([`compare`]) or in a module of its own. [`reference`] reads the data, [`metrics`]
//! compares curves, [`chart`] draws them, [`runner`] runs the case and records the run's own
//! figures. [`sweep`] runs
//! one case over a grid of settings; [`stability`] pushes every method to where it breaks.

/// The repository the crate was built from, where the validations' files are.
pub const REPOSITORY: &str = env!("SEAWALL_REPOSITORY");

pub mod box_drop;
pub mod chart;
pub mod compare;
pub mod error;
pub mod facts;
pub mod floating_box;
pub mod metrics;
pub mod reference;
pub mod registry;
pub mod report;
pub mod run_summary;
pub mod runner;
pub mod solitary_runup;
pub mod spec;
pub mod spheric2;
pub mod stability;
pub mod status;
pub mod sweep;
pub mod wedge_entry;
