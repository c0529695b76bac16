//! The cost of waking the pool: a parallel loop of two halves timed right after a given time
//! of serial work on the calling thread, with the other threads sleeping as rayon leaves them
//! and while they poll ([`ActiveWait`]). `cargo bench -p seawall-run --bench pool_wakeup` prints
//! one row per case (docs/performance.md has the figures).

use std::time::Instant;

use rayon::prelude::*;
use seawall_run::active_wait::ActiveWait;

/// Serial work on the calling thread for `us` microseconds.
fn spin(us: u64) {
    let t = Instant::now();
    while t.elapsed().as_micros() < u128::from(us) {
        std::hint::spin_loop();
    }
}

/// A loop of about 50 µs per half on this machine's cores.
fn work(v: &mut [f64]) {
    for x in v.iter_mut() {
        *x = (*x * 1.000_000_1).sqrt();
    }
}

fn main() {
    const REPS: u32 = 200;
    const HALF: usize = 100_000;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a pool of two threads");
    let mut v = vec![1.0_f64; 2 * HALF];
    let t = Instant::now();
    for _ in 0..REPS {
        work(&mut v);
    }
    println!(
        "the loop on one thread: {:.1} us",
        t.elapsed().as_secs_f64() / f64::from(REPS) * 1e6
    );
    for polling in [false, true] {
        pool.install(|| {
            let _wait = polling.then(ActiveWait::start);
            for gap in [0, 10, 50, 100, 300, 1000] {
                let mut total = 0.0;
                for _ in 0..REPS {
                    spin(gap);
                    let t = Instant::now();
                    v.par_chunks_mut(HALF).for_each(work);
                    total += t.elapsed().as_secs_f64();
                }
                println!(
                    "{} after {gap:4} us of serial work: the loop on two threads {:.1} us",
                    if polling { "polling " } else { "sleeping" },
                    total / f64::from(REPS) * 1e6
                );
            }
        });
    }
}
