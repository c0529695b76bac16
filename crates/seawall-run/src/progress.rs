//! What a run shows while it steps: a progress bar on a terminal, and off one (a log file,
//! a batch job) a line at a modest interval with the time reached, the rate and the time
//! left.

use std::io::IsTerminal;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// Wall seconds between two progress lines off a terminal.
const LINE_INTERVAL_S: f64 = 30.0;

/// How progress is shown.
pub(crate) enum Indicator {
    /// Nothing (`quiet`).
    Silent,
    /// A bar on the terminal.
    Bar(ProgressBar),
    /// Lines on standard error.
    Lines {
        /// When this process began stepping, and the simulated time then.
        start: (Instant, f64),
        /// When the last line was printed.
        last: Instant,
    },
}

impl Indicator {
    /// Indicator for a run to `end` \[s\] from the simulated time `from`.
    pub(crate) fn new(quiet: bool, from: f64, end: f64) -> Self {
        if quiet {
            return Indicator::Silent;
        }
        if !std::io::stderr().is_terminal() {
            let now = Instant::now();
            return Indicator::Lines {
                start: (now, from),
                last: now,
            };
        }
        let bar = ProgressBar::new(1000);
        let style = ProgressStyle::with_template("{bar:30} {percent:>3}% {msg} eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        bar.set_message(format!("t = 0 of {end} s"));
        Indicator::Bar(bar)
    }

    /// Show the run at simulated time `time` of `end`, after `steps` steps of `particles`
    /// particles in `wall_seconds` of step loop.
    pub(crate) fn update(
        &mut self,
        (time, end): (f64, f64),
        steps: u64,
        particles: usize,
        wall_seconds: f64,
    ) {
        match self {
            Indicator::Silent => {}
            Indicator::Bar(bar) => {
                bar.set_position((time / end * 1000.0) as u64);
                let rate = steps as f64 / wall_seconds.max(1e-9);
                bar.set_message(format!("t = {time:.4} s, {steps} steps, {rate:.0} steps/s"));
            }
            Indicator::Lines { start, last } => {
                if last.elapsed().as_secs_f64() < LINE_INTERVAL_S {
                    return;
                }
                *last = Instant::now();
                let elapsed = start.0.elapsed().as_secs_f64();
                let speed = (time - start.1) / elapsed.max(1e-9);
                let left = if speed > 0.0 {
                    format!("about {} left", duration((end - time) / speed))
                } else {
                    "time left unknown".into()
                };
                eprintln!(
                    "t = {time:.4} of {end} s ({:.1} %), step {steps}, {:.3e} particle-steps/s, {left}",
                    100.0 * time / end,
                    particles as f64 * steps as f64 / wall_seconds.max(1e-9),
                );
            }
        }
    }

    /// Clear the bar.
    pub(crate) fn finish(&self) {
        if let Indicator::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

/// `seconds` for people: `42 s`, `12 min`, `3.5 h`.
pub fn duration(seconds: f64) -> String {
    if seconds < 120.0 {
        format!("{seconds:.0} s")
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{:.1} h", seconds / 3600.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_in_the_unit_that_suits_them() {
        assert_eq!(duration(42.4), "42 s");
        assert_eq!(duration(720.0), "12 min");
        assert_eq!(duration(3.5 * 3600.0), "3.5 h");
    }
}
