//! The library behind the `seawall` command: running a scene, writing its output, and the
//! validation cases. The binary (`main.rs`) only parses the command line.

pub mod active_wait;
pub mod advice;
pub mod bench;
pub mod body_output;
pub mod box_drop;
pub mod box_impact;
pub mod commands;
pub mod costs;
pub mod csv_log;
pub mod dam_break;
pub mod diagnostics;
pub mod floating_box;
pub mod gauges;
pub mod lobovsky;
pub mod output;
pub mod records;
pub mod restart;
pub mod run;
pub mod solitary_runup;
pub mod spheric2;
pub mod stability;
pub mod sweep;
pub mod validation;
pub mod validation_run;
pub mod wedge_entry;
