//! The gauges of a run (`gauges:` in the case): one CSV per gauge, `gauges/<name>.csv`,
//! with unit-suffixed headers, and the gauge state a checkpoint carries.
//!
//! Each gauge is sampled at `t = 0` and then at the first step at or after each multiple
//! of its own interval (the row holds the time of that step), independently of the frames.
//! A sample with no value (a dry pressure point, panel or elevation line, no fluid on the floor)
//! is a row with an empty value field, never NaN. The rows reach the CSVs (atomically: see
//! [`CsvLog`]) when a frame is written and when the run stops, so a file on disk is
//! complete up to the last frame.

use std::io;
use std::path::Path;

use seawall_boundary::{Body, BodyDim, Dim};
use seawall_case::{Gauge, GaugeKind, Scene};
use seawall_fluid::probes::{Snapshot, panel_points};
use seawall_fluid::{Simulation, Vector};

use crate::WriterError;
use crate::csv_log::{CsvLog, SavedLog};

/// The surge front of a dam break: the largest `x` of the fluid particles within `2h` (the
/// range of the wall force) of the floor, where the floor is the lowest particle of the
/// initial fill minus `dp/2` (the fill starts `dp/2` above the floor).
#[derive(Clone, Copy, Debug)]
pub struct Front {
    floor: f64,
}

impl Front {
    /// The front of a run whose initial fill is `positions` at spacing `dp`.
    pub fn new<const D: usize>(positions: &[[f64; D]], dp: f64) -> Self {
        let lowest = positions
            .iter()
            .map(|p| p[D - 1])
            .fold(f64::INFINITY, f64::min);
        Self {
            floor: lowest - 0.5 * dp,
        }
    }

    /// The largest `x` [m] of the particles at `x` within `2h` of the floor; `None` if none
    /// is.
    pub fn x<const D: usize>(&self, x: &[Vector<D>], h: f64) -> Option<f64> {
        let band = self.floor + 2.0 * h;
        let front = x
            .iter()
            .filter(|p| p[D - 1] < band)
            .map(|p| p[0])
            .fold(f64::NEG_INFINITY, f64::max);
        front.is_finite().then_some(front)
    }
}

/// A gauge's state as a checkpoint stores it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedGauge {
    /// The gauge as the case defines it (its `Debug` text), so that a restart with another
    /// gauge under the same name is refused.
    pub spec: String,
    /// Index `k` of the next sample, due at `k * interval`.
    pub next: u64,
    /// Its CSV.
    pub log: SavedLog,
}

impl SavedGauge {
    /// The state of gauge `g` before its first sample.
    fn new<const D: usize>(g: &Gauge<D>) -> Self {
        Self {
            spec: format!("{g:?}"),
            ..Self::default()
        }
    }
}

/// The number of columns of a gauge's CSV.
pub fn columns<const D: usize>(kind: &GaugeKind<D>) -> usize {
    header(kind).split(',').count()
}

/// The CSV header of a gauge.
fn header<const D: usize>(kind: &GaugeKind<D>) -> &'static str {
    match kind {
        GaugeKind::Elevation { .. } => "time_s,eta_m",
        GaugeKind::Pressure { .. } | GaugeKind::Panel { .. } => "time_s,p_pa",
        GaugeKind::Front => "time_s,x_front_m",
        GaugeKind::Runup { .. } => "time_s,z_shore_m,runup_m,z_wet_top_m,max_runup_m",
        // Per metre of depth in 2D.
        GaugeKind::Force { .. } if D == 2 => "time_s,fx_n,fy_n",
        GaugeKind::Force { .. } => "time_s,fx_n,fy_n,fz_n",
    }
}

/// Samples the gauges of one run and writes them under `DIR/gauges/`.
pub struct GaugeWriter<const D: usize> {
    gauges: Vec<Gauge<D>>,
    /// The points each panel gauge reads (empty for the other gauges).
    panels: Vec<Vec<Vector<D>>>,
    front: Front,
    /// Each gauge's index `k` of its next sample, due at `k * interval`.
    next: Vec<u64>,
    logs: Vec<CsvLog>,
}

impl<const D: usize> GaugeWriter<D> {
    /// The gauges of `scene` writing under `dir/gauges/`, continuing from `saved` (the
    /// checkpoint's state, which must be of the same gauges) or, when `saved` is `None`,
    /// a new run's, which first removes the CSV files an earlier run left there.
    pub fn new(
        dir: &Path,
        scene: &Scene<D>,
        saved: Option<Vec<SavedGauge>>,
    ) -> Result<Self, WriterError> {
        let fresh: Vec<SavedGauge> = scene.gauges.iter().map(SavedGauge::new).collect();
        let fresh_run = saved.is_none();
        let saved = match saved {
            None => fresh,
            Some(saved) => {
                let names = |s: &[SavedGauge]| -> Vec<String> {
                    s.iter().map(|g| g.spec.clone()).collect()
                };
                if names(&saved) != names(&fresh) {
                    return Err(WriterError::Gauges {
                        saved: names(&saved),
                        case: names(&fresh),
                    });
                }
                saved
            }
        };
        let dir = dir.join("gauges");
        if fresh_run && dir.is_dir() {
            // A new run in an old run directory: the old gauges' files are not this run's.
            let stale = std::fs::read_dir(&dir).map_err(WriterError::io(&dir))?;
            for entry in stale {
                let p = entry.map_err(WriterError::io(&dir))?.path();
                if matches!(p.extension().and_then(|e| e.to_str()), Some("csv" | "tmp")) {
                    std::fs::remove_file(&p).map_err(WriterError::io(&p))?;
                }
            }
        }
        if !scene.gauges.is_empty() {
            std::fs::create_dir_all(&dir).map_err(WriterError::io(&dir))?;
        }
        let logs = scene
            .gauges
            .iter()
            .zip(&saved)
            .map(|(g, s)| {
                let path = dir.join(format!("{}.csv", g.name));
                let header = header(&g.kind);
                let log = if fresh_run {
                    CsvLog::create(path.clone(), header)
                } else {
                    CsvLog::resume(path.clone(), header, &s.log)
                };
                log.map_err(WriterError::io(&path))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let panels = scene
            .gauges
            .iter()
            .map(|g| match &g.kind {
                GaugeKind::Panel {
                    centre,
                    normal,
                    width,
                    offset,
                    spacing,
                    ..
                } => panel_points(
                    &Vector::<D>::from(*centre),
                    &Vector::<D>::from(*normal),
                    *width,
                    *offset,
                    *spacing,
                ),
                _ => Vec::new(),
            })
            .collect();
        Ok(Self {
            gauges: scene.gauges.clone(),
            panels,
            front: Front::new(&scene.positions, scene.params.dp),
            next: saved.iter().map(|s| s.next).collect(),
            logs,
        })
    }

    /// The state to put in a checkpoint (after a [`Self::flush`]).
    pub fn saved(&self) -> Vec<SavedGauge> {
        let gauges = self.gauges.iter().zip(&self.next).zip(&self.logs);
        gauges
            .map(|((g, &next), log)| SavedGauge {
                next,
                log: log.saved(),
                ..SavedGauge::new(g)
            })
            .collect()
    }

    /// Takes a sample of every gauge that is due at the simulation's time; `bodies` gives
    /// the fluid force on the bodies.
    pub fn sample(&mut self, sim: &Simulation<D>, bodies: &[Body<D>])
    where
        Dim<D>: BodyDim<D>,
    {
        let t = sim.time;
        let mut snapshot = None;
        let gauges = self.gauges.iter().zip(&mut self.next).zip(&mut self.logs);
        for (((g, next), log), points) in gauges.zip(&self.panels) {
            if t < *next as f64 * g.interval * (1.0 - 1e-12) {
                continue;
            }
            let text = |v: Option<f64>| v.map_or_else(String::new, |v| format!("{v:e}"));
            if snapshot.is_none() && !matches!(g.kind, GaugeKind::Front | GaugeKind::Force { .. }) {
                snapshot = Some(Snapshot::of(sim));
            }
            let snap = || {
                snapshot
                    .as_ref()
                    .expect("built above for every gauge but the front and force")
            };
            let fields = match &g.kind {
                GaugeKind::Elevation {
                    column,
                    z_range,
                    dz,
                } => text(snap().surface_elevation(&Vector::<D>::from(*column), *z_range, *dz)),
                GaugeKind::Pressure {
                    point,
                    min_fraction,
                } => text(snap().pressure_at(&Vector::<D>::from(*point), *min_fraction)),
                GaugeKind::Panel { min_fraction, .. } => {
                    text(snap().panel_pressure(points, *min_fraction))
                }
                GaugeKind::Front => text(self.front.x(&sim.particles.x, sim.params.h)),
                GaugeKind::Runup { samples, level } => {
                    // Wet: a fluid particle within the kernel support (the range of the wall
                    // force), since the wall holds the fluid about a spacing off it.
                    let support = sim.params.kernel.support_factor() * sim.params.h;
                    let (z, top) = shoreline(snap(), samples, *level, support);
                    // The largest run-up so far is the last field of the last row.
                    let last_max = log
                        .last()
                        .and_then(|r| r.rsplit(',').next())
                        .and_then(|m| m.parse::<f64>().ok());
                    let runup = z.map(|z| z - level);
                    let max = match (last_max, runup) {
                        (Some(m), Some(r)) => Some(m.max(r)),
                        (m, r) => m.or(r),
                    };
                    format!("{},{},{},{}", text(z), text(runup), text(top), text(max))
                }
                GaugeKind::Force { body } => {
                    let f = bodies[*body].rigid.fluid_force;
                    let f: Vec<String> = f.iter().take(D).map(|c| format!("{c:e}")).collect();
                    f.join(",")
                }
            };
            log.push(format!("{t:e},{fields}"));
            // The next multiple of the interval after t (at least the one after this).
            let after = (t * (1.0 + 1e-12) / g.interval).floor() as u64 + 1;
            *next = after.max(*next + 1);
        }
    }

    /// Writes the rows not yet in the gauges' CSVs.
    pub fn flush(&mut self) -> io::Result<()> {
        self.logs.iter_mut().try_for_each(CsvLog::flush)
    }
}

/// The shoreline on a beach sampled at `samples` (in order along it), a sample being wet
/// when a fluid particle lies within `radius`: the elevation \[m\] of the highest wet sample
/// of the runs of consecutive wet samples that reach below `level` (see
/// [`GaugeKind::Runup`]), and that of the highest wet sample of all (fluid that has come
/// apart from the water on the beach included). `None` where there is no such sample.
fn shoreline<const D: usize>(
    snap: &Snapshot<D>,
    samples: &[[f64; 2]],
    level: f64,
    radius: f64,
) -> (Option<f64>, Option<f64>) {
    let point = |p: &[f64; 2]| Vector::<D>::from_fn(|a, _| p.get(a).copied().unwrap_or(0.0));
    let higher = |a: Option<f64>, z: f64| Some(a.map_or(z, |a: f64| a.max(z)));
    let (mut shore, mut wet_top) = (None, None);
    // The run of wet samples so far: its highest elevation, and whether it reaches below
    // the level.
    let mut run: Option<(f64, bool)> = None;
    for p in samples {
        if snap.any_within(&point(p), radius) {
            wet_top = higher(wet_top, p[1]);
            run = Some(run.map_or((p[1], p[1] < level), |(top, low)| {
                (top.max(p[1]), low || p[1] < level)
            }));
        } else if let Some((top, true)) = run.take() {
            shore = higher(shore, top);
        }
    }
    if let Some((top, true)) = run {
        shore = higher(shore, top);
    }
    (shore, wet_top)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_is_the_furthest_particle_near_the_floor() {
        let fill = [[0.05, 0.05], [0.15, 0.05], [0.05, 0.15]];
        // The floor is at y = 0.05 - 0.1/2 = 0.
        let front = Front::new(&fill, 0.1);
        let h = 0.13;
        let x = [
            Vector::<2>::new(0.3, 0.2),
            Vector::<2>::new(0.7, 0.25),
            Vector::<2>::new(2.0, 0.27),
        ];
        // Within 2h = 0.26 of the floor: the first two.
        assert_eq!(front.x(&x, h), Some(0.7));
        assert_eq!(front.x(&x[2..], h), None);
    }
}
