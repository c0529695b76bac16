//! The conservation diagnostics of a run: `diagnostics.csv` in the run directory, one row
//! per sample with the total mass, linear momentum, angular momentum and energies of the
//! fluid and of the free bodies, and the `diagnostics` object of `summary.json`, which holds
//! the first and the last row and their difference, the drift.
//!
//! Sampled at `t = 0`, at the first step at or after each multiple of `diagnostics.interval`
//! (the row holds the time of that step), and at the last step of a run that stops without
//! error; a run that diverges ends with the last sample before the failed step. Like the
//! gauges', the rows reach the CSV ([`CsvLog`]) at each frame and when the run stops; a
//! checkpoint counts them, so a restarted run cuts the file back to them and writes the same
//! file as an uninterrupted one, and a new run first removes the file an earlier run left.
//!
//! Units are SI; in 2D the particle and body masses are per metre of span, and so is every
//! column but the time (kg/m, kg/s, kg m/s, J/m). Angular momentum is about the origin, and
//! potential energy `-m g . x` is zero at the origin. The body columns, present when the
//! case has a free body, sum the free bodies (fixed bodies do not move; a prescribed body,
//! a wave maker, is driven, and its work shows as a change of the fluid's energy).
//! `total_j` is the fluid's kinetic, potential and elastic energy plus the free bodies'
//! kinetic and potential energy. The scheme conserves it (to the time-stepping error) when
//! nothing dissipates or drives: artificial viscosity, XSPH, density diffusion, the sponge,
//! inelastic body contact and wave makers change it, and it leaves out the energy stored in
//! the repulsive boundary force, which holds the fluid off walls and bodies like a stiff
//! spring.

use std::io;
use std::path::Path;

use seawall_boundary::{Body, BodyDim, Boundary, Dim};
use seawall_case::Scene;
use seawall_fluid::diagnostics::{
    angular_momentum, elastic_energy, kinetic_energy, linear_momentum, potential_energy, total_mass,
};
use seawall_fluid::{Simulation, Vector};
use serde_json::{Map, Value, json};

use crate::WriterError;
use crate::csv_log::{CsvLog, SavedLog};

/// The file name of the diagnostics in the run directory.
pub const FILE: &str = "diagnostics.csv";

/// The diagnostics' state as a checkpoint stores it.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SavedDiagnostics {
    /// The sampling interval \[s\], so that a restart with another is refused.
    pub interval: f64,
    /// Index `k` of the next sample, due at `k * interval`.
    pub next: u64,
    /// The step of the last row.
    pub last_step: Option<u64>,
    /// The energy the relative drift is measured against \[J\] (see
    /// [`reference_energy`]); set with the first row.
    pub reference_energy: f64,
    /// The CSV.
    pub log: SavedLog,
}

/// The columns of `diagnostics.csv` in `d` dimensions, with the free bodies' columns when
/// `bodies` and one circulation column per loop of `loops`: momentum components along the
/// axes, angular momentum about z in 2D and about each axis in 3D.
fn columns(d: usize, bodies: bool, loops: usize) -> Vec<String> {
    let axes = &["x", "y", "z"][..d];
    let spins: &[&str] = if d == 2 { &["z"] } else { &["x", "y", "z"] };
    let motion = |prefix: &str| -> Vec<String> {
        let p = axes.iter().map(|a| format!("{prefix}p{a}_kg_m_per_s"));
        let l = spins.iter().map(|a| format!("{prefix}l{a}_kg_m2_per_s"));
        p.chain(l).collect()
    };
    let mut cols: Vec<String> = vec!["time_s".into(), "mass_kg".into()];
    cols.extend(motion(""));
    cols.extend(["kinetic_j", "potential_j", "elastic_j"].map(String::from));
    if bodies {
        cols.extend(motion("body_"));
        cols.extend(["body_kinetic_j", "body_potential_j"].map(String::from));
    }
    cols.extend((0..loops).map(|k| format!("circulation_{k}_m2_per_s")));
    cols.push("total_j".into());
    cols
}

/// The number of columns of `diagnostics.csv` (see [`columns`]).
pub fn column_count(d: usize, bodies: bool, loops: usize) -> usize {
    columns(d, bodies, loops).len()
}

/// The bodies that the fluid, gravity and contact move.
fn free_bodies<const D: usize>(boundary: &Boundary<D>) -> impl Iterator<Item = &Body<D>>
where
    Dim<D>: BodyDim<D>,
{
    boundary.bodies.iter().filter(|b| b.rigid.is_dynamic())
}

/// Momentum components along the `D` axes, then the angular momentum about z (2D) or about
/// each axis (3D), of a 3-component momentum `p` and angular momentum `l`.
fn motion_values<const D: usize>(p: &[f64], l: &[f64; 3]) -> Vec<f64> {
    let spins = if D == 2 { &l[2..] } else { &l[..] };
    p[..D].iter().chain(spins).copied().collect()
}

/// One sample, in the order of [`columns`]: the fluid's sums (seawall_fluid::diagnostics),
/// then the free bodies' (when `bodies`), the circulation around each of `loops` (particle
/// ids in order around the loop), then the total energy.
fn values<const D: usize>(
    sim: &Simulation<D>,
    boundary: &Boundary<D>,
    bodies: bool,
    loops: &[Vec<u32>],
) -> Vec<f64>
where
    Dim<D>: BodyDim<D>,
{
    let (p, params) = (&sim.particles, &sim.params);
    let momentum = linear_momentum(p);
    let fluid_energy = [
        kinetic_energy(p),
        potential_energy(p, &params.gravity),
        elastic_energy(p, params),
    ];
    let mut v = vec![sim.time, total_mass(p)];
    v.extend(motion_values::<D>(
        momentum.as_slice(),
        &angular_momentum(p),
    ));
    v.extend(fluid_energy);
    let mut total: f64 = fluid_energy.iter().sum();
    if bodies {
        let (mut pb, mut lb) = (nalgebra::Vector3::zeros(), nalgebra::Vector3::zeros());
        let (mut kinetic, mut potential) = (0.0, 0.0);
        for b in free_bodies(boundary) {
            pb += b.rigid.linear_momentum();
            lb += b.rigid.angular_momentum_about_origin();
            kinetic += b.rigid.kinetic_energy();
            potential += b.rigid.potential_energy();
        }
        v.extend(motion_values::<D>(pb.as_slice(), &[lb.x, lb.y, lb.z]));
        v.extend([kinetic, potential]);
        total += kinetic + potential;
    }
    if !loops.is_empty() {
        let p = &sim.particles;
        let mut at = vec![0usize; p.len()];
        for (i, &id) in p.id.iter().enumerate() {
            at[id as usize] = i;
        }
        for ids in loops {
            let idx: Vec<usize> = ids.iter().map(|&id| at[id as usize]).collect();
            v.push(circulation(&p.x, &p.v, &idx));
        }
    }
    v.push(total);
    v
}

/// The circulation around a closed loop of particles, [Monaghan 2002, eq. 28]:
/// `C = sum_j v_j . (r_{j+1} - r_{j-1}) / 2`, the indices `loop_` in order around it.
pub fn circulation<const D: usize>(x: &[Vector<D>], v: &[Vector<D>], loop_: &[usize]) -> f64 {
    let n = loop_.len();
    (0..n)
        .map(|j| {
            let (next, prev) = (loop_[(j + 1) % n], loop_[(j + n - 1) % n]);
            v[loop_[j]].dot(&(x[next] - x[prev])) * 0.5
        })
        .sum()
}

/// The particles (their ids: their indices in the scene) within `dp / 2` of each loop's
/// circle, in order of angle about its centre; an error names a loop with fewer than three.
fn loop_particles<const D: usize>(scene: &Scene<D>) -> Result<Vec<Vec<u32>>, WriterError> {
    let dp = scene.params.dp;
    let mut out = Vec::new();
    for (k, (c, r)) in scene.circulation_loops.iter().enumerate() {
        let mut on: Vec<(f64, u32)> = scene
            .positions
            .iter()
            .enumerate()
            .filter_map(|(i, p)| {
                let (dx, dy) = (p[0] - c[0], p[1] - c[1]);
                ((dx.hypot(dy) - r).abs() < 0.5 * dp).then_some((dy.atan2(dx), i as u32))
            })
            .collect();
        if on.len() < 3 {
            return Err(WriterError::Circulation {
                index: k,
                found: on.len(),
            });
        }
        on.sort_by(|a, b| a.0.total_cmp(&b.0));
        out.push(on.into_iter().map(|(_, i)| i).collect());
    }
    Ok(out)
}

/// The energy the relative drift is measured against \[J\]: the total energy `total` of
/// the first sample with the potential energy measured from the lowest point of the
/// system instead of the origin, `total + M g . x_low`, where `M` is the mass of the fluid
/// and the free bodies and `x_low` the lowest (largest `g . x`) of the fluid particles and
/// the free bodies' centres of mass. Every term is then at least zero: it is the
/// mechanical energy the system could give up by falling to its lowest point and coming
/// to rest uncompressed, `M g H` in order of magnitude for a height `H` of fluid.
fn reference_energy<const D: usize>(total: f64, sim: &Simulation<D>, boundary: &Boundary<D>) -> f64
where
    Dim<D>: BodyDim<D>,
{
    let g = Vector::<D>::from(sim.params.gravity);
    let fluid = sim.particles.x.iter().map(|x| g.dot(x));
    let bodies = free_bodies(boundary).map(|b| {
        let com = &b.rigid.state.com;
        (0..D).map(|a| g[a] * com[a]).sum::<f64>()
    });
    let lowest = fluid.chain(bodies).fold(f64::NEG_INFINITY, f64::max);
    if !lowest.is_finite() {
        return total;
    }
    let mass =
        total_mass(&sim.particles) + free_bodies(boundary).map(|b| b.rigid.mass).sum::<f64>();
    total + mass * lowest
}

/// The fields of a CSV row written by [`DiagnosticsWriter`] (exact: `{:e}` round-trips).
fn parse_row(row: &str) -> Vec<f64> {
    row.split(',')
        .map(|f| f.parse().unwrap_or(f64::NAN))
        .collect()
}

/// A JSON number, or null where it is not finite.
fn number(x: f64) -> Value {
    if x.is_finite() { json!(x) } else { Value::Null }
}

/// Samples the conservation diagnostics of one run and writes `DIR/diagnostics.csv`.
pub struct DiagnosticsWriter {
    interval: f64,
    /// Whether the case has a free body (and the CSV its columns).
    bodies: bool,
    /// The particle ids of each circulation loop, in order around it.
    loops: Vec<Vec<u32>>,
    columns: Vec<String>,
    /// Index `k` of the next sample, due at `k * interval`.
    next: u64,
    /// The step of the last row.
    last_step: Option<u64>,
    /// See [`SavedDiagnostics::reference_energy`].
    reference_energy: f64,
    log: CsvLog,
}

impl DiagnosticsWriter {
    /// The diagnostics of `scene` with `boundary` writing `dir/diagnostics.csv`, continuing
    /// from `saved` (a checkpoint's state, which must be at the same interval) or, when
    /// `saved` is `None`, a new run's, which first removes the file an earlier run left.
    pub fn new<const D: usize>(
        dir: &Path,
        scene: &Scene<D>,
        boundary: &Boundary<D>,
        saved: Option<SavedDiagnostics>,
    ) -> Result<Self, WriterError>
    where
        Dim<D>: BodyDim<D>,
    {
        let path = dir.join(FILE);
        let interval = scene.diagnostics_interval;
        if let Some(s) = saved.as_ref().filter(|s| s.interval != interval) {
            return Err(WriterError::DiagnosticsInterval {
                saved: s.interval,
                case: interval,
            });
        }
        let bodies = free_bodies(boundary).next().is_some();
        let loops = loop_particles(scene)?;
        let columns = columns(D, bodies, loops.len());
        let header = columns.join(",");
        // A new run in an old run directory: the old diagnostics are not this run's.
        let log = match &saved {
            None => CsvLog::create(path.clone(), &header),
            Some(s) => CsvLog::resume(path.clone(), &header, &s.log),
        }
        .map_err(WriterError::io(&path))?;
        let saved = saved.unwrap_or_default();
        Ok(Self {
            interval,
            bodies,
            columns,
            loops,
            next: saved.next,
            last_step: saved.last_step,
            reference_energy: saved.reference_energy,
            log,
        })
    }

    /// The state to put in a checkpoint (after a [`Self::flush`]).
    pub fn saved(&self) -> SavedDiagnostics {
        SavedDiagnostics {
            interval: self.interval,
            next: self.next,
            last_step: self.last_step,
            reference_energy: self.reference_energy,
            log: self.log.saved(),
        }
    }

    /// Takes a sample if one is due at the simulation's time.
    pub fn sample<const D: usize>(&mut self, sim: &Simulation<D>, boundary: &Boundary<D>)
    where
        Dim<D>: BodyDim<D>,
    {
        let t = sim.time;
        if t < self.next as f64 * self.interval * (1.0 - 1e-12) {
            return;
        }
        let after = (t * (1.0 + 1e-12) / self.interval).floor() as u64 + 1;
        let next = after.max(self.next + 1);
        self.push(sim, boundary);
        self.next = next;
    }

    /// Takes a sample of the last step of a run, unless it was sampled already.
    pub fn sample_last<const D: usize>(&mut self, sim: &Simulation<D>, boundary: &Boundary<D>)
    where
        Dim<D>: BodyDim<D>,
    {
        if self.last_step != Some(sim.step) {
            self.push(sim, boundary);
        }
    }

    /// Appends the row of the current state (and, with the first row, sets the reference
    /// energy).
    fn push<const D: usize>(&mut self, sim: &Simulation<D>, boundary: &Boundary<D>)
    where
        Dim<D>: BodyDim<D>,
    {
        let v = values(sim, boundary, self.bodies, &self.loops);
        if self.log.is_empty() {
            let total = v[v.len() - 1];
            self.reference_energy = reference_energy(total, sim, boundary);
        }
        let fields: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        self.log.push(fields.join(","));
        self.last_step = Some(sim.step);
    }

    /// Writes the rows not yet in `diagnostics.csv`.
    pub fn flush(&mut self) -> io::Result<()> {
        self.log.flush()
    }

    /// The `diagnostics` object of `summary.json`: the first and last rows (`initial`,
    /// `final`, keyed by the CSV's column names), their difference (`drift`, every column
    /// but the time), the reference energy (see [`reference_energy`]) and the drift of
    /// `total_j` relative to it; null fields when there is no row.
    pub fn summary(&self, dimension: usize) -> Value {
        let (first, last) = match (self.log.first(), self.log.last()) {
            (Some(a), Some(b)) => (parse_row(a), parse_row(b)),
            _ => (Vec::new(), Vec::new()),
        };
        let object = |v: &[f64], skip_time: bool| -> Value {
            let fields = self.columns.iter().zip(v).skip(usize::from(skip_time));
            Value::Object(
                fields
                    .map(|(c, x)| (c.clone(), number(*x)))
                    .collect::<Map<_, _>>(),
            )
        };
        let drift: Vec<f64> = last.iter().zip(&first).map(|(b, a)| b - a).collect();
        let reference = self.reference_energy;
        let relative = match drift.last() {
            Some(d) if reference > 0.0 => number(d / reference),
            _ => Value::Null,
        };
        let some = |v: Value| if self.log.is_empty() { Value::Null } else { v };
        json!({
            "file": FILE,
            "interval_s": self.interval,
            "samples": self.log.len(),
            "per_metre_of_span": dimension == 2,
            "initial": some(object(&first, false)),
            "final": some(object(&last, false)),
            "drift": some(object(&drift, true)),
            "reference_energy_j": some(number(reference)),
            "relative_energy_drift": relative,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_has_unit_suffixes_and_the_body_columns_only_with_bodies() {
        assert_eq!(
            columns(2, false, 0).join(","),
            "time_s,mass_kg,px_kg_m_per_s,py_kg_m_per_s,lz_kg_m2_per_s,kinetic_j,potential_j,\
             elastic_j,total_j"
        );
        assert_eq!(
            columns(3, true, 0).join(","),
            "time_s,mass_kg,px_kg_m_per_s,py_kg_m_per_s,pz_kg_m_per_s,lx_kg_m2_per_s,\
             ly_kg_m2_per_s,lz_kg_m2_per_s,kinetic_j,potential_j,elastic_j,\
             body_px_kg_m_per_s,body_py_kg_m_per_s,body_pz_kg_m_per_s,body_lx_kg_m2_per_s,\
             body_ly_kg_m2_per_s,body_lz_kg_m2_per_s,body_kinetic_j,body_potential_j,total_j"
        );
        assert_eq!(
            motion_values::<2>(&[1.0, 2.0, 0.0], &[0.0, 0.0, 3.0]),
            [1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn the_circulation_of_a_rigid_rotation_is_twice_the_spin_times_the_area() {
        // 64 points on a circle of radius 0.5 turning at 2 rad/s: C = 2 omega pi r^2 for
        // the circle, and for the polygon 2 omega times its area n/2 r^2 sin(2 pi/n).
        let (n, r, omega) = (64, 0.5, 2.0);
        let x: Vec<Vector<2>> = (0..n)
            .map(|j| {
                let a = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
                Vector::<2>::new(r * a.cos(), r * a.sin())
            })
            .collect();
        let v: Vec<Vector<2>> = x
            .iter()
            .map(|p| Vector::<2>::new(-omega * p[1], omega * p[0]))
            .collect();
        let order: Vec<usize> = (0..n).collect();
        let c = circulation(&x, &v, &order);
        let want =
            2.0 * omega * 0.5 * n as f64 * r * r * (2.0 * std::f64::consts::PI / n as f64).sin();
        assert!((c - want).abs() < 1e-12, "{c} against {want}");
        assert!((c - 2.0 * omega * std::f64::consts::PI * r * r).abs() < 0.01 * c);
        // The opposite sense gives the opposite sign; a uniform flow has none.
        let back: Vec<usize> = (0..n).rev().collect();
        assert!((circulation(&x, &v, &back) + c).abs() < 1e-12);
        let uniform = vec![Vector::<2>::new(1.0, 0.3); n];
        assert!(circulation(&x, &uniform, &order).abs() < 1e-12);
    }

    #[test]
    fn rows_parse_back_exactly() {
        let v = [0.1 + 0.2, -1.0 / 3.0, 6.02e23, 0.0];
        let row: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        assert_eq!(parse_row(&row.join(",")), v);
    }
}
