//! The seawall driver: from a case to a finished run directory.
//!
//! ```no_run
//! let case = seawall_case::load("cases/dam_break_2d.yaml".as_ref(), &[])?;
//! let report = seawall_run::run_case(&case, &seawall_run::RunOptions::new("runs/dam_break_2d"))?;
//! println!("{} steps, {:.3e} particle-steps/s", report.steps, report.particle_steps_per_second);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`run_case`] builds the scene a case describes and runs it: fluid particles, walls and
//! bodies ([`assemble`]), the optional relaxation before t = 0 ([`relaxation`]), the step
//! loop ([`run`]), checkpoints and restart ([`checkpoints`]), and the run directory's files
//! (VTK frames, body surfaces, gauges, diagnostics, `summary.json`). [`run_scene`] does the
//! same for a scene already built, with a probe that sees the simulation after every step.

pub mod active_wait;
pub mod advice;
pub mod assemble;
pub mod bench;
pub mod body_output;
pub mod checkpoints;
pub mod costs;
pub mod csv_log;
pub mod diagnostics;
pub mod embedded;
mod error;
pub mod frames;
pub mod gauges;
mod interrupt;
pub mod invocation;
pub mod memory;
pub mod progress;
pub mod records;
pub mod relaxation;
pub mod run;

pub use error::{RunError, WriterError};
pub use interrupt::Interrupt;
pub use run::{RunOptions, RunReport, run_scene};

use seawall_case::Case;

/// Build the scene `case` describes, in its dimension, and run it into `opts.out` (see
/// [`run_scene`]).
pub fn run_case(case: &Case, opts: &RunOptions) -> Result<RunReport, RunError> {
    match case.dimension() {
        2 => run_dimension::<2>(case, opts),
        _ => run_dimension::<3>(case, opts),
    }
}

fn run_dimension<const D: usize>(case: &Case, opts: &RunOptions) -> Result<RunReport, RunError>
where
    seawall_boundary::Dim<D>: seawall_boundary::BodyDim<D>,
{
    let mut scene = case.build::<D>()?;
    run_scene(&mut scene, opts, &mut |_| {})
}
