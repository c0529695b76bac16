//! The memory a run's records hold: the gauges' and the conservation diagnostics' CSV rows,
//! kept as text so that each CSV can be rewritten whole and atomically, and carried by every
//! checkpoint. Their size grows with the simulated time, not with the particles, so it
//! stands beside [`seawall_fluid::memory::estimate`] in `seawall check`.
//!
//! Fitted on SPHERIC test 2's quick case run to t = 6 s (`seawall validate spheric2 --quick
//! --threads 1 --set time.end=6.0 [--set checkpoint.every_steps=1000]`, 2026-12-18; 7 gauges
//! and the diagnostics, 42 000 rows): peak 18.0 MiB without a checkpoint and 30.0 MiB with
//! them, against 12.8 and 13.4 MiB for the particles alone: 5.2 MiB for the rows, and 12
//! MiB more while a checkpoint holds them as JSON and copies that into its buffer. The row
//! sizes below are the text's and its `String`'s, not fitted (they give 5.2 MiB for that
//! run); the checkpoint's factor is the measured 12 / 5.2.

use seawall_boundary::BodyMotion;
use seawall_case::Scene;

use crate::{diagnostics, gauges};

/// Bytes of a kept row per value (a number written with `{:e}` and its comma).
const BYTES_PER_VALUE: usize = 24;
/// Bytes of a kept row besides its values (the `String`, the allocator's overhead, the
/// slack of the growing list of rows).
const BYTES_PER_ROW: usize = 56;
/// While a checkpoint is written, the rows are held again this many times over (their JSON
/// text as it grows, and its copy in the checkpoint's buffer).
pub const CHECKPOINT_COPIES: f64 = 2.3;

/// The bytes the records of `scene` hold at its end time.
pub fn bytes<const D: usize>(scene: &Scene<D>) -> usize {
    let samples = |interval: f64| (scene.end_time / interval).floor() as usize + 1;
    let rows = |interval: f64, values: usize| {
        samples(interval) * (BYTES_PER_VALUE * values + BYTES_PER_ROW)
    };
    let gauges: usize = scene
        .gauges
        .iter()
        .map(|g| rows(g.interval, gauges::columns(&g.kind)))
        .sum();
    let free = scene
        .bodies
        .iter()
        .any(|b| matches!(b.motion, BodyMotion::Free { .. }));
    let columns = diagnostics::column_count(D, free, scene.circulation_loops.len());
    gauges + rows(scene.diagnostics_interval, columns)
}

/// The peak estimate of a run of `scene` with `fluid` particles, from `particles_bytes`
/// (what [`seawall_fluid::memory::estimate`] gives): at its end time, and while a checkpoint
/// is written then.
pub fn estimate<const D: usize>(
    scene: &Scene<D>,
    particles_bytes: usize,
    fluid: usize,
) -> (usize, usize) {
    let records = bytes(scene);
    let end = particles_bytes + records;
    let state = seawall_fluid::memory::checkpoint_bytes_per_particle(D) * fluid;
    let copies = (CHECKPOINT_COPIES * records as f64) as usize;
    (end, end + state + copies)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SPHERIC's seven gauges (P1, P3 and F every 1 ms, H1-H4 every 2 ms) and its diagnostics
    /// (every 1 ms, 12 columns in 3D): rows counted per interval and column, four times as
    /// many bytes at 6 s as at 1.5 s.
    #[test]
    fn the_records_grow_with_the_end_time_by_each_gauges_interval() {
        let scene_to = |end: &str| {
            let sets = [format!("time.end={end}"), "resolution.dp=0.05".to_string()];
            seawall_case::parse_str(crate::spheric2::CASE, crate::spheric2::FILE, &sets)
                .unwrap()
                .build::<3>()
                .unwrap()
        };
        let row = |values: usize| BYTES_PER_VALUE * values + BYTES_PER_ROW;
        let at_6 = bytes(&scene_to("6.0"));
        let per_ms = 2 * row(2) + row(4) + row(12);
        let per_2ms = 4 * row(2);
        assert_eq!(at_6, 6001 * per_ms + 3001 * per_2ms);
        let at_1_5 = bytes(&scene_to("1.5"));
        assert_eq!(at_1_5, 1501 * per_ms + 751 * per_2ms);
    }
}
