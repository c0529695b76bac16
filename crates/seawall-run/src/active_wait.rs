//! Active waiting: the pool's other threads poll for work between the parallel loops of a
//! step instead of going to sleep, as OpenMP runtimes do by default (`OMP_WAIT_POLICY`,
//! `GOMP_SPINCOUNT`).
//!
//! A rayon thread that finds no work sleeps after a few tens of microseconds, and waking it
//! takes longer than a small loop: on the 2-core VM of `docs/performance-log.md` (2026-12-20)
//! a loop of 2 × 50 µs took 35–44 µs on two threads right after another loop
//! and 94–253 µs after 50–1000 µs of serial work, longer than on one thread (70–85 µs). A
//! step has about fifteen such loops with serial work between them (the counting sort, the
//! walls, the bodies, the time step), so a sleeping pool costs small scenes most of their
//! second thread. The cost of a wake-up varies with the host: an hour later the same loop
//! took 64–89 µs after serial work (`cargo bench -p seawall-run --bench pool_wakeup` measures it).
//! The polling thread keeps its core busy while the main thread writes output, too.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The environment variable that turns active waiting off: `SEAWALL_WAIT=passive` (for
/// runs that share their cores with other work, where a polling thread takes time from it).
pub const WAIT_POLICY_VAR: &str = "SEAWALL_WAIT";

/// While alive, every other thread of the current rayon pool runs pending work of the pool as
/// it appears and polls for more in between; dropped, they return to rayon's own idling.
#[derive(Debug)]
pub struct ActiveWait {
    stop: Arc<AtomicBool>,
}

impl ActiveWait {
    /// Start polling on the pool's other threads. `None` (nothing started) outside a pool,
    /// in a pool of one thread or of more threads than cores (polling threads would take
    /// the cores from the one with work), or with [`WAIT_POLICY_VAR`] set to `passive`.
    pub fn start() -> Option<Self> {
        let me = rayon::current_thread_index()?;
        let passive = std::env::var(WAIT_POLICY_VAR).is_ok_and(|v| v == "passive");
        let threads = rayon::current_num_threads();
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        if threads < 2 || threads > cores || passive {
            return None;
        }
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        rayon::spawn_broadcast(move |thread| {
            if thread.index() == me {
                return;
            }
            while !flag.load(Ordering::Acquire) {
                if rayon::yield_now() != Some(rayon::Yield::Executed) {
                    std::hint::spin_loop();
                }
            }
        });
        Some(Self { stop })
    }
}

impl Drop for ActiveWait {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rayon::prelude::*;
    use std::sync::mpsc;
    use std::time::Duration;

    /// Parallel loops run while the other thread polls, and once the guard is dropped that
    /// thread is free again: a broadcast, which needs every thread, completes.
    #[test]
    fn the_pool_works_while_polling_and_is_free_after() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let (done, finished) = mpsc::channel();
        pool.spawn(move || {
            let wait = ActiveWait::start();
            let started = wait.is_some();
            let sum: u64 = (0..100_000u32)
                .into_par_iter()
                .with_min_len(1000)
                .map(u64::from)
                .sum();
            drop(wait);
            let threads = rayon::broadcast(|t| t.index()).len();
            done.send((started, sum, threads)).unwrap();
        });
        let (started, sum, threads) = finished
            .recv_timeout(Duration::from_secs(30))
            .expect("the pool finishes its work and is released");
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert!(started || std::env::var(WAIT_POLICY_VAR).is_ok() || cores < 2);
        assert_eq!(sum, 99_999 * 100_000 / 2);
        assert_eq!(threads, 2);
    }

    /// Nothing to start in a pool of one thread or of more threads than cores, nor outside
    /// a pool.
    #[test]
    fn one_thread_more_threads_than_cores_or_no_pool_start_nothing() {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        for threads in [1, cores + 1] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            assert!(pool.install(ActiveWait::start).is_none());
        }
        assert!(ActiveWait::start().is_none());
    }
}
