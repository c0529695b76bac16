//! Why a run stopped early.

use seawall_case::CaseError;
use seawall_fluid::StepError;

/// Why a run stopped early.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The case file could not be read or built into a scene.
    #[error("{0}")]
    Case(#[from] CaseError),
    /// The scene could not be set up (fluid outside a tank, say).
    #[error("{0}")]
    Setup(String),
    /// The run's writers or bodies could not be set up for the case.
    #[error("{0}")]
    Writers(#[from] WriterError),
    /// A wall, body or wave maker could not be built from its spec.
    #[error("{0}")]
    Boundary(#[from] seawall_boundary::SpecError),
    /// The run directory holds a run already, which a new run would overwrite.
    #[error(
        "{}: holds a run already; continue it with `seawall run --restart {}`, or start \
         again over it with --overwrite",
        .0.display(),
        .0.display()
    )]
    Exists(std::path::PathBuf),
    /// A checkpoint, or the record of the run's invocation, to continue from could not be
    /// read.
    #[error("{path}: {reason}")]
    Checkpoint {
        /// The checkpoint file.
        path: std::path::PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// Writing output failed.
    #[error("writing output: {0}")]
    Io(#[from] std::io::Error),
    /// A step failed a check; the last good frame and the summary were written.
    #[error("run diverged at {0}")]
    Diverged(StepError),
    /// A step of the relaxation before t = 0 failed a check.
    #[error("relaxation before t = 0 diverged at {0}")]
    Relaxation(StepError),
    /// Stopped by the run's [`Interrupt`](crate::Interrupt); a checkpoint of this step was
    /// written.
    #[error(
        "interrupted {}; a checkpoint was written",
        if *.relaxation {
            format!("during the relaxation before t = 0, after its step {}", .step)
        } else {
            format!("after step {}", .step)
        }
    )]
    Interrupted {
        /// The last step taken (of the relaxation, when `relaxation`).
        step: u64,
        /// Stopped during the relaxation before t = 0.
        relaxation: bool,
    },
}

impl RunError {
    /// Whether the run stopped because it was asked to (Ctrl-C, SIGTERM).
    pub fn is_interrupt(&self) -> bool {
        matches!(self, RunError::Interrupted { .. })
    }
}

/// Why the run's gauges, diagnostics or bodies could not be set up: a checkpoint's state that
/// is not the case's, a circulation loop without particles, or a file that could not be
/// written.
#[derive(Debug, thiserror::Error)]
pub enum WriterError {
    /// The checkpoint's gauges are not the case's.
    #[error("the checkpoint's gauges differ from the case's: {saved:?} against {case:?}")]
    Gauges {
        /// The checkpoint's gauges.
        saved: Vec<String>,
        /// The case's.
        case: Vec<String>,
    },
    /// The checkpoint's diagnostics were sampled at another interval \[s\].
    #[error(
        "the checkpoint's diagnostics interval differs from the case's: {saved} s against {case} s"
    )]
    DiagnosticsInterval {
        /// The checkpoint's.
        saved: f64,
        /// The case's.
        case: f64,
    },
    /// The checkpoint has another number of bodies.
    #[error("the checkpoint has {saved} bodies, the case {case}")]
    Bodies {
        /// The checkpoint's.
        saved: usize,
        /// The case's.
        case: usize,
    },
    /// A circulation loop passes through fewer than three fluid particles.
    #[error(
        "diagnostics.circulation[{index}]: {found} fluid particles lie within dp/2 of the \
         circle, expected at least 3 (a circle inside the fluid, of radius > dp)"
    )]
    Circulation {
        /// The loop's index.
        index: usize,
        /// The particles on it.
        found: usize,
    },
    /// A file or directory could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: std::path::PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

impl WriterError {
    /// The error of an I/O failure at `path`, for `map_err`.
    pub fn io(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> Self + '_ {
        move |source| WriterError::Io {
            path: path.to_owned(),
            source,
        }
    }
}
