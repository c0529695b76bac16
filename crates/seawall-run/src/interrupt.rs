//! A request to stop a run: set by whoever drives the run (the `seawall` binary's Ctrl-C
//! and SIGTERM handler, a test, a GUI), read by the step loop between steps.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// A cloneable stop flag shared between a run and whoever may stop it. The run, seeing it
/// set, writes a checkpoint and the summary and ends with
/// [`RunError::Interrupted`](crate::RunError::Interrupted).
#[derive(Clone, Debug, Default)]
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// A flag not yet set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Ask the runs holding this flag to stop.
    pub fn trigger(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether a stop was asked for.
    pub fn is_triggered(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}
