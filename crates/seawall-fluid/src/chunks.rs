//! Task sizes of the parallel loops over particles.

/// Items per rayon task of a loop over `n` cheap items (a few operations each): about four
/// tasks per thread, so that a small scene's loop is shared out evenly (a fixed 4 096 split
/// 5 000 particles 4 096 to 904), and at least `min`, so that a task's cost stays small
/// against its work.
pub fn chunk_len(n: usize, min: usize) -> usize {
    n.div_ceil(4 * rayon::current_num_threads()).max(min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_loops_are_shared_evenly_and_tiny_ones_not_split() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        pool.install(|| {
            assert_eq!(chunk_len(5000, 512), 625);
            assert_eq!(chunk_len(1_000_000, 512), 125_000);
            assert_eq!(chunk_len(1000, 512), 512);
            assert_eq!(chunk_len(0, 512), 512);
        });
    }
}
