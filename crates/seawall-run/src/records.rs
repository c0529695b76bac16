//! The memory a run's records hold: the gauges' and the conservation diagnostics' CSV rows
//! not yet written, which [`crate::csv_log::CsvLog`] holds from one frame (when they are
//! flushed) to the next. Their size depends on the output and the gauges' intervals, not on
//! the particles, so it stands beside [`seawall_fluid::memory::estimate`] in `seawall
//! check`. (Until 2026-12-18 every row was held to the end of the run and copied into each
//! checkpoint: SPHERIC test 2's quick case run to t = 6 s, 7 gauges and the diagnostics,
//! 42 000 rows, peaked at 18.0 MiB without a checkpoint and 30.0 MiB with them, against 12.8
//! and 13.4 MiB for the particles alone; the row sizes below are the ones that gave the 5.2
//! MiB of its rows. The same runs since: 13.0 and 13.7 MiB.)

use seawall_boundary::{BodyMotion, BoundaryMethod};
use seawall_case::Scene;
use seawall_fluid::memory::WallModel;

use crate::{diagnostics, gauges};

/// Bytes of a held row per value (a number written with `{:e}` and its comma).
const BYTES_PER_VALUE: usize = 24;
/// Bytes of a held row besides its values (the `String`, the allocator's overhead, the
/// slack of the growing list of rows).
const BYTES_PER_ROW: usize = 56;

/// The bytes the records of `scene` hold at most: the rows of one output interval.
pub fn bytes<const D: usize>(scene: &Scene<D>) -> usize {
    let samples = |interval: f64| (scene.output_interval / interval).floor() as usize + 1;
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

/// [`seawall_fluid::memory::estimate`] for a run of `scene` with `particles` (fluid,
/// boundary): the particles' and walls' arrays, without the records.
pub fn particles_estimate<const D: usize>(scene: &Scene<D>, particles: (usize, usize)) -> usize {
    seawall_fluid::memory::estimate(
        &scene.params,
        particles,
        match scene.boundary.method {
            BoundaryMethod::MonaghanKajtar => WallModel::BoundaryParticles,
            BoundaryMethod::MonaghanKos => WallModel::SurfaceForce,
            BoundaryMethod::Adami => WallModel::WallParticles,
        },
        scene.relaxation.is_some(),
    )
}

/// The peak estimate of a run of `scene` from `particles_bytes` (what
/// [`particles_estimate`] gives): with its records. (A checkpoint is streamed
/// to its file and adds nothing.)
pub fn estimate<const D: usize>(scene: &Scene<D>, particles_bytes: usize) -> usize {
    particles_bytes + bytes(scene)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SPHERIC's seven gauges (P1, P3 and F every 1 ms, H1-H4 every 2 ms) and its diagnostics
    /// (every 1 ms, 12 columns in 3D): rows counted per interval and column over one output
    /// interval, whatever the end time.
    #[test]
    fn the_records_held_are_those_of_one_output_interval() {
        let scene_to = |end: &str, frames: &str| {
            let sets = [
                format!("time.end={end}"),
                format!("output.interval={frames}"),
                "resolution.dp=0.05".to_string(),
            ];
            seawall_case::parse_str(
                include_str!("../../../cases/spheric2_dam_break_3d.yaml"),
                "cases/spheric2_dam_break_3d.yaml",
                &sets,
            )
            .unwrap()
            .build::<3>()
            .unwrap()
        };
        let row = |values: usize| BYTES_PER_VALUE * values + BYTES_PER_ROW;
        let per_ms = 2 * row(2) + row(4) + row(12);
        let per_2ms = 4 * row(2);
        assert_eq!(
            bytes(&scene_to("6.0", "0.25")),
            251 * per_ms + 126 * per_2ms
        );
        assert_eq!(
            bytes(&scene_to("1.5", "0.25")),
            bytes(&scene_to("6.0", "0.25"))
        );
        assert_eq!(bytes(&scene_to("6.0", "0.1")), 101 * per_ms + 51 * per_2ms);
    }
}
