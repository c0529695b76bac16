//! Time integration: kick-drift-kick leapfrog (default, one force evaluation per step) and
//! Monaghan's predictor-corrector (midpoint, two evaluations per step).
//!
//! Leapfrog step of size `dt` from the rates `a_n`, `drho_n` of the last evaluation:
//! ```text
//! v_h = v_n + dt/2 a_n          rho_h = rho_n + dt/2 drho_n      (kick)
//! x_{n+1} = x_n + dt (v_h + xsph_n)                              (drift)
//! rates at (x_{n+1}, v* = v_h + dt/2 a_n, rho* = rho_h + dt/2 drho_n)
//! v_{n+1} = v_h + dt/2 a_{n+1}  rho_{n+1} = rho_h + dt/2 drho_{n+1} (kick)
//! ```
//! Density is kicked like velocity, so both see the same half-step rates; the rates are
//! evaluated at the predicted full-step velocity and density, which keeps the velocity-
//! dependent viscosity and continuity terms second order. The variable viscosity `alpha`
//! of each particle ([Monaghan 2002, eq. 34]) is integrated exactly like the density, in both schemes.

use std::time::Instant;

use rayon::prelude::*;

use crate::chunk_len;
use crate::diagnostics::{Criterion, Validity, first_invalid, lift};
use crate::dispatch::{PassInputs, fluid_pass};
use crate::grid::CellGrid;
use crate::kernel::Kernel;
use crate::particles::{Retain, permute, permute_via};
use crate::scheme::{Rates, Switch, summation_density_pass};
use crate::timestep::{largest_squared, stable_dt_of_maxima};
use crate::{DensityMode, FluidParams, IntegratorKind, Particles, Vector};

/// The fewest particles per rayon task of the integrator's loops (each task a plain loop
/// that the compiler inlines; [`chunk_len`]).
const MIN_STEP_CHUNK: usize = 512;

/// Forces from outside the fluid (walls, bodies), added to the fluid accelerations, and
/// the state of whatever exerts them (rigid bodies), which the fluid's integrator advances
/// in step with the particles: the hooks below are called at the matching stages of the
/// leapfrog and the predictor-corrector. Static walls need only `add_rates`.
pub trait ExternalForces<const D: usize>: Send {
    /// Add the accelerations and density rates these forces give the fluid in the state
    /// `fluid` to `acc` and `drho`, and keep whatever the own rates need (the reaction on a
    /// body). Repulsive walls and bodies need only the positions; wall particles that take
    /// the fluid's pressure (Adami et al. 2012) also its density, pressure and grid.
    fn add_rates(&mut self, fluid: &FluidView<'_, D>, acc: &mut [Vector<D>], drho: &mut [f64]);
    /// Leapfrog kick: velocities `+= tau *` the accelerations of the last evaluation.
    fn kick(&mut self, _tau: f64) {}
    /// Leapfrog drift: positions `+= tau *` velocities (the clock advances by `tau`).
    fn drift(&mut self, _tau: f64) {}
    /// Predictor-corrector: keep the state at the start of the step.
    fn save(&mut self) {}
    /// Predictor-corrector: state = saved state `+ tau *` the rates of the last
    /// evaluation (positions move with the current velocities).
    fn advance_from_saved(&mut self, _tau: f64) {}
    /// The largest stable time step of this state [s].
    fn max_dt(&self) -> f64 {
        f64::INFINITY
    }
    /// The first particle at `x` that has crossed a boundary it must not cross, with a
    /// description of that boundary; `None` if none has (or the check is off).
    fn penetration(&self, _x: &[Vector<D>]) -> Option<(usize, String)> {
        None
    }
}

/// The fluid state an evaluation hands to [`ExternalForces::add_rates`]: the particles in
/// their storage order, which `grid` (cells of the kernel support) indexes.
pub struct FluidView<'a, const D: usize> {
    /// Positions.
    pub x: &'a [Vector<D>],
    /// Velocities the rates are evaluated with.
    pub v: &'a [Vector<D>],
    /// Densities the rates are evaluated with [kg/m^3].
    pub rho: &'a [f64],
    /// `P / rho^2` of each particle from the EOS at `rho` [m^5/(kg s^2)].
    pub p_rho2: &'a [f64],
    /// The mass of every particle [kg].
    pub mass: f64,
    /// The neighbour grid over `x`.
    pub grid: &'a CellGrid<D>,
}

/// No external forces: a fluid with free surfaces only.
pub struct NoExternalForces;

impl<const D: usize> ExternalForces<D> for NoExternalForces {
    fn add_rates(&mut self, _: &FluidView<'_, D>, _: &mut [Vector<D>], _: &mut [f64]) {}
}

/// A step that failed a check: the run must stop.
#[derive(Clone, Debug, PartialEq)]
pub struct StepError {
    /// The step number that produced the bad state.
    pub step: u64,
    /// Simulated time at the end of that step [s].
    pub time: f64,
    /// Stable id of the offending particle.
    pub particle: u32,
    /// Its position (padded to 3D).
    pub position: [f64; 3],
    /// The check that failed.
    pub criterion: Criterion,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [x, y, z] = self.position;
        write!(
            f,
            "step {} (t = {:.6} s): particle {} at ({x:.6}, {y:.6}, {z:.6}): {}",
            self.step, self.time, self.particle, self.criterion
        )
    }
}

impl std::error::Error for StepError {}

/// Wall time spent in each phase of the steps so far [s].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseTimes {
    /// Sorting particles into cells.
    pub neighbour_search: f64,
    /// The fluid pair pass (and summation density).
    pub fluid_interactions: f64,
    /// External forces (walls, bodies).
    pub boundary_forces: f64,
    /// Everything else in a step: kicks, drifts, checks, the time step.
    pub integration: f64,
}

/// A fluid simulation: particles, settings and integrator state.
pub struct Simulation<const D: usize> {
    /// The settings.
    pub params: FluidParams<D>,
    /// The particles.
    pub particles: Particles<D>,
    /// The rates from the last evaluation.
    pub rates: Rates<D>,
    /// Simulated time [s].
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// The next time step [s].
    pub dt: f64,
    /// Steps stop the run once `dt` falls below this [s].
    pub dt_floor: f64,
    /// Where the wall time of the steps went.
    pub phases: PhaseTimes,
    /// A particle outside this box (lower and upper corner) stops the run; it also bounds
    /// the neighbour grid, which spans the particles' bounding box.
    pub domain: Option<([f64; D], [f64; D])>,
    grid: CellGrid<D>,
    /// The size of the last step and the time before it, while [`Self::rewind`] can undo it.
    last_step: Option<(f64, f64)>,
    /// The leapfrog's XSPH corrections of the last drift, for [`Self::rewind`] (empty with
    /// XSPH off).
    xsph_drift: Vec<Vector<D>>,
    v_pred: Vec<Vector<D>>,
    rho_pred: Vec<f64>,
    /// The predicted (leapfrog) or saved (predictor-corrector) variable `alpha`.
    alpha_pred: Vec<f64>,
    x0: Vec<Vector<D>>,
    initialised: bool,
}

impl<const D: usize> Simulation<D> {
    /// A simulation of `particles` with `params`, at time zero. With a variable `alpha`,
    /// particles that do not carry one start at `alpha_min`.
    pub fn new(params: FluidParams<D>, mut particles: Particles<D>) -> Self {
        let (grid, _) = CellGrid::build(&[], 1.0);
        let n = particles.len();
        match params.variable_alpha {
            Some(va) if particles.alpha.len() != n => particles.alpha = vec![va.alpha_min; n],
            Some(_) => {}
            None => particles.alpha.clear(),
        }
        // The other rates are sized by the first evaluation (after the caller has let go of
        // what the particles were made from).
        let mut rates = Rates::default();
        if params.per_particle_alpha() {
            rates.switch = vec![Switch::START; n];
        }
        Self {
            params,
            last_step: None,
            xsph_drift: Vec::new(),
            particles,
            rates,
            time: 0.0,
            step: 0,
            dt: 0.0,
            dt_floor: 0.0,
            phases: PhaseTimes::default(),
            domain: None,
            grid,
            v_pred: Vec::new(),
            rho_pred: Vec::new(),
            alpha_pred: Vec::new(),
            x0: Vec::new(),
            initialised: false,
        }
    }

    /// A simulation continuing from a saved state (see [`crate::checkpoint`]): the
    /// particles in their storage order, the last accelerations and XSPH corrections, the
    /// density rates, the viscosity switches (empty without a per-particle `alpha`), and
    /// `(step, time, dt, dt_floor)`.
    pub(crate) fn restore(
        params: FluidParams<D>,
        particles: Particles<D>,
        [acc, xsph]: [Vec<Vector<D>>; 2],
        drho: Vec<f64>,
        switch: Vec<Switch>,
        (step, time, dt, dt_floor): (u64, f64, f64, f64),
    ) -> Self {
        let mut sim = Self::new(params, particles);
        sim.rates.acc = acc;
        if sim.params.xsph_eps > 0.0 {
            sim.rates.xsph = xsph;
        }
        sim.rates.drho = drho;
        sim.rates.switch = switch;
        (sim.step, sim.time, sim.dt, sim.dt_floor) = (step, time, dt, dt_floor);
        sim.initialised = true;
        sim
    }

    /// Kernel support radius [m].
    pub fn support(&self) -> f64 {
        self.params.kernel.support_factor() * self.params.h
    }

    /// The cell grid of the last sort, over the particles in their storage order (valid
    /// after [`Self::initialise`] and after every step).
    pub(crate) fn grid(&self) -> &CellGrid<D> {
        &self.grid
    }

    /// Mean number of neighbours within the kernel support of each particle, itself
    /// excluded, over the grid of the last sort (after [`Self::initialise`] and every step).
    pub fn mean_neighbours(&self) -> f64 {
        crate::diagnostics::mean_neighbours(&self.particles.x, &self.grid, self.support())
    }

    /// Put the particles, the time and the step count back as they were before the last
    /// step, the last state that passed every check, for the frame a run writes when a
    /// step fails. The state comes back from what the step keeps anyway, with no copy of it
    /// per step: the leapfrog's positions by the drift taken back, its velocity, density
    /// and variable `alpha` at n as `2 u_half - u_pred` (the half-step value less the
    /// predicted one), the predictor-corrector's from its saved state at n, a summation
    /// density summed again. Exact but for rounding (about 1e-16 relative). `false`, and
    /// nothing done, before the first step, after [`Self::remove`] or a second rewind.
    pub fn rewind(&mut self) -> bool {
        let Some((dt, time)) = self.last_step.take() else {
            return false;
        };
        let continuity = self.params.density == DensityMode::Continuity;
        match self.params.integrator {
            IntegratorKind::Leapfrog => {
                let half = 0.5 * dt;
                let r = &self.rates;
                let Particles { x, v, rho, .. } = &mut self.particles;
                for i in 0..x.len() {
                    let v_half = velocity_before_kick(v[i], &r.acc[i], half);
                    x[i] -= drift_velocity(v_half, &self.xsph_drift, i) * dt;
                    v[i] = v_half * 2.0 - self.v_pred[i];
                    if continuity {
                        let rho_half = density_before_kick(rho[i], r.drho[i], half);
                        rho[i] = 2.0 * rho_half - self.rho_pred[i];
                    }
                }
                let alpha = &mut self.particles.alpha;
                for ((a, s), pred) in alpha.iter_mut().zip(&r.switch).zip(&self.alpha_pred) {
                    *a = 2.0 * (*a - s.dalpha * half) - pred;
                }
                if !continuity {
                    self.sort();
                    self.summation_density();
                }
            }
            IntegratorKind::PredictorCorrector => {
                let p = &mut self.particles;
                p.x.clone_from(&self.x0);
                p.v.clone_from(&self.v_pred);
                p.rho.clone_from(&self.rho_pred);
                p.alpha.clone_from(&self.alpha_pred);
            }
        }
        self.time = time;
        self.step -= 1;
        true
    }

    /// Take the particles at `indices` (ascending) out of the run, with their rates: fluid
    /// that has left the domain of the walls (spilled out of an open tank). The next step
    /// goes on from the others' state as it was.
    pub fn remove(&mut self, indices: &[usize]) {
        if indices.is_empty() {
            return;
        }
        self.last_step = None;
        let mut keep = vec![true; self.particles.len()];
        for &i in indices {
            keep[i] = false;
        }
        self.particles.retain(&keep);
        self.grid.retain(&keep);
        self.rates.for_each_particle_field_mut(&mut Retain(&keep));
    }

    /// Evaluate the rates at the initial state and the first time step, if not done yet.
    /// The time step floor defaults to 1e-6 of the first step.
    pub fn initialise(&mut self, ext: &mut dyn ExternalForces<D>) {
        if self.initialised {
            return;
        }
        self.sort();
        if self.params.density == DensityMode::Summation {
            self.summation_density();
        }
        self.evaluate(ext, State::Own);
        self.dt = self.next_dt(ext, largest_squared(&self.rates.acc));
        if self.dt_floor == 0.0 {
            self.dt_floor = 1e-6 * self.dt;
        }
        self.initialised = true;
    }

    /// Advance one step of size `self.dt`, then choose the next `dt`.
    pub fn step(&mut self, ext: &mut dyn ExternalForces<D>) -> Result<(), StepError> {
        self.initialise(ext);
        let start = (Instant::now(), self.phases);
        let result = self.step_inner(ext);
        // The rest of the step's time is integration proper.
        let (t0, p0) = start;
        let p = &mut self.phases;
        let others = (p.neighbour_search - p0.neighbour_search)
            + (p.fluid_interactions - p0.fluid_interactions)
            + (p.boundary_forces - p0.boundary_forces);
        p.integration += t0.elapsed().as_secs_f64() - others;
        result
    }

    fn step_inner(&mut self, ext: &mut dyn ExternalForces<D>) -> Result<(), StepError> {
        let scan = match self.params.integrator {
            IntegratorKind::Leapfrog => self.leapfrog(ext),
            IntegratorKind::PredictorCorrector => {
                self.predictor_corrector(ext);
                self.scan()
            }
        };
        self.last_step = Some((self.dt, self.time));
        self.time += self.dt;
        self.step += 1;
        self.check(ext, scan.failing)?;
        self.dt = self.next_dt(ext, scan.a2);
        if self.dt < self.dt_floor || !self.dt.is_finite() {
            let (i, _) = self
                .rates
                .acc
                .iter()
                .enumerate()
                .fold(
                    (0, 0.0),
                    |m, (i, a)| {
                        if a.norm() > m.1 { (i, a.norm()) } else { m }
                    },
                );
            return Err(self.error(
                i,
                Criterion::TimeStepFloor {
                    dt: self.dt,
                    floor: self.dt_floor,
                },
            ));
        }
        Ok(())
    }

    /// Kick, drift, evaluate, kick; the last loop also finds the first particle that fails
    /// a check and the largest `|a|^2` (one pass over the particles instead of three). The
    /// last kick leaves a velocity or density whose rate is not finite at its half-step
    /// value (the particle fails the check, and [`Self::rewind`] needs that value).
    fn leapfrog(&mut self, ext: &mut dyn ExternalForces<D>) -> StepScan {
        let dt = self.dt;
        let continuity = self.params.density == DensityMode::Continuity;
        let chunk = chunk_len(self.particles.len(), MIN_STEP_CHUNK);
        let Particles { x, v, rho, .. } = &mut self.particles;
        let r = &self.rates;
        x.par_chunks_mut(chunk)
            .zip(v.par_chunks_mut(chunk))
            .zip(rho.par_chunks_mut(chunk))
            .enumerate()
            .for_each(|(c, ((x, v), rho))| {
                let first = c * chunk;
                for i in 0..x.len() {
                    v[i] += r.acc[first + i] * (0.5 * dt);
                    if continuity {
                        rho[i] += 0.5 * dt * r.drho[first + i];
                    }
                    x[i] += drift_velocity(v[i], &r.xsph, first + i) * dt;
                }
            });
        kick_alpha(&mut self.particles.alpha, &self.rates.switch, 0.5 * dt);
        ext.kick(0.5 * dt);
        ext.drift(dt);
        // The corrections the particles drifted with, kept for `rewind` (the pass overwrites
        // the rates' own).
        std::mem::swap(&mut self.rates.xsph, &mut self.xsph_drift);
        self.sort();
        let n = self.particles.len();
        self.alpha_pred.clone_from(&self.particles.alpha);
        kick_alpha(&mut self.alpha_pred, &self.rates.switch, 0.5 * dt);
        self.v_pred.resize(n, Vector::zeros());
        self.rho_pred.resize(n, 0.0);
        if !continuity {
            self.summation_density();
        }
        let (p, r) = (&self.particles, &self.rates);
        self.v_pred
            .par_chunks_mut(chunk)
            .zip(self.rho_pred.par_chunks_mut(chunk))
            .enumerate()
            .for_each(|(c, (vp, rp))| {
                let first = c * chunk;
                for i in 0..vp.len() {
                    let j = first + i;
                    vp[i] = p.v[j] + r.acc[j] * (0.5 * dt);
                    rp[i] = if continuity {
                        p.rho[j] + 0.5 * dt * r.drho[j]
                    } else {
                        p.rho[j]
                    };
                }
            });
        self.evaluate(ext, State::Predicted);
        let validity = Validity::of(&self.params, self.domain.as_ref());
        let Particles { x, v, rho, .. } = &mut self.particles;
        let (x, r) = (&*x, &self.rates);
        let scan = v
            .par_chunks_mut(chunk)
            .zip(rho.par_chunks_mut(chunk))
            .enumerate()
            .map(|(c, (v, rho))| {
                let first = c * chunk;
                let mut scan = StepScan::NONE;
                for i in 0..v.len() {
                    let j = first + i;
                    let v_new = v[i] + r.acc[j] * (0.5 * dt);
                    let rho_new = if continuity {
                        rho[i] + 0.5 * dt * r.drho[j]
                    } else {
                        rho[i]
                    };
                    scan.a2 = scan.a2.max(r.acc[j].norm_squared());
                    if scan.failing.is_none() {
                        scan.failing = validity.failure(&x[j], &v_new, rho_new).map(|c| (j, c));
                    }
                    if all_finite(&r.acc[j]) {
                        v[i] = v_new;
                    }
                    if r.drho[j].is_finite() {
                        rho[i] = rho_new;
                    }
                }
                scan
            })
            .reduce(|| StepScan::NONE, StepScan::merge);
        kick_alpha(&mut self.particles.alpha, &self.rates.switch, 0.5 * dt);
        ext.kick(0.5 * dt);
        scan
    }

    /// What [`Self::leapfrog`]'s last loop finds, from the state after a step of the
    /// predictor-corrector.
    fn scan(&self) -> StepScan {
        let validity = Validity::of(&self.params, self.domain.as_ref());
        StepScan {
            failing: first_invalid(&self.particles, &validity),
            a2: largest_squared(&self.rates.acc),
        }
    }

    /// The next time step, from the largest `|a|^2` of the last evaluation's accelerations.
    fn next_dt(&self, ext: &dyn ExternalForces<D>, a2: f64) -> f64 {
        let p = &self.params;
        stable_dt_of_maxima(p.h, p.cfl, a2, &self.rates.signal).min(ext.max_dt())
    }

    fn predictor_corrector(&mut self, ext: &mut dyn ExternalForces<D>) {
        let dt = self.dt;
        let continuity = self.params.density == DensityMode::Continuity;
        // Keep the state at n in x0 / v_pred / rho_pred (they are permuted with the particles).
        self.x0.clone_from(&self.particles.x);
        self.v_pred.clone_from(&self.particles.v);
        self.rho_pred.clone_from(&self.particles.rho);
        self.alpha_pred.clone_from(&self.particles.alpha);
        ext.save();
        self.advance(0.5 * dt, continuity);
        ext.advance_from_saved(0.5 * dt);
        self.sort();
        if !continuity {
            self.summation_density();
        }
        self.evaluate(ext, State::Own);
        self.advance(dt, continuity);
        ext.advance_from_saved(dt);
        self.sort();
        if !continuity {
            self.summation_density();
        }
        self.evaluate(ext, State::Own);
    }

    /// `state = state_n + tau * rates` for the state at n kept in `x0`, `v_pred`, `rho_pred`
    /// (and `alpha_pred`); positions move with the current velocity plus XSPH.
    fn advance(&mut self, tau: f64, continuity: bool) {
        let Particles { x, v, rho, .. } = &mut self.particles;
        let r = &self.rates;
        let (x0, v0, rho0) = (&self.x0, &self.v_pred, &self.rho_pred);
        x.par_iter_mut()
            .zip(v.par_iter_mut())
            .zip(rho.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((x, v), rho))| {
                *x = x0[i] + drift_velocity(*v, &r.xsph, i) * tau;
                *v = v0[i] + r.acc[i] * tau;
                if continuity {
                    *rho = rho0[i] + tau * r.drho[i];
                }
            });
        let (alpha, alpha0) = (&mut self.particles.alpha, &self.alpha_pred);
        alpha.clone_from(alpha0);
        kick_alpha(alpha, &self.rates.switch, tau);
    }

    /// Re-sort the particles by cell, with the per-particle arrays the step reads after the sort:
    /// the viscosity switches, the last rates for the leapfrog's predicted state, the XSPH
    /// corrections of its drift (for [`Self::rewind`]), and the state at n of the
    /// predictor-corrector. The rest of the last evaluation's rates (XSPH, `P/rho^2`, the
    /// signal speeds) and the leapfrog's predicted state are computed anew after every sort;
    /// the leapfrog's predicted velocity and density arrays are the gather's buffers meanwhile,
    /// and the storage of `P/rho^2` holds the sort's cell keys and order (two `u32` per `f64`),
    /// so that the sort allocates nothing per step (an array freed and allocated again each
    /// step leaves its pages resident beside the live ones).
    fn sort(&mut self) {
        let t0 = Instant::now();
        let (n, support) = (self.particles.len(), self.support());
        let Rates {
            acc,
            drho,
            p_rho2,
            switch,
            ..
        } = &mut self.rates;
        p_rho2.resize(n, 0.0);
        let (cells, order) = bytemuck::cast_slice_mut::<f64, u32>(p_rho2).split_at_mut(n);
        self.grid = CellGrid::build_into(&self.particles.x, support, cells, order);
        let order = &*order;
        permute(switch, order);
        match self.params.integrator {
            IntegratorKind::Leapfrog => {
                let (vectors, scalars) = (&mut self.v_pred, &mut self.rho_pred);
                // Every field by name (see `Particles::for_each_field_mut`), each through
                // the buffer of its type.
                let Particles {
                    x,
                    v,
                    rho,
                    mass: _,
                    id,
                    alpha,
                } = &mut self.particles;
                for field in [x, v, acc, &mut self.xsph_drift] {
                    permute_via(field, order, vectors);
                }
                for field in [rho, alpha, drho] {
                    permute_via(field, order, scalars);
                }
                // The ids through the cell keys, free now.
                cells
                    .par_iter_mut()
                    .zip(order.par_iter())
                    .for_each(|(c, &o)| *c = id[o as usize]);
                id.copy_from_slice(cells);
            }
            IntegratorKind::PredictorCorrector => {
                self.particles.permute(order);
                permute(&mut self.alpha_pred, order);
                permute(&mut self.x0, order);
                permute(&mut self.v_pred, order);
                permute(&mut self.rho_pred, order);
            }
        }
        self.phases.neighbour_search += t0.elapsed().as_secs_f64();
    }

    fn summation_density(&mut self) {
        let t0 = Instant::now();
        crate::with_kernel!(self.params.kernel, K => self.summation_density_with::<K>());
        self.phases.fluid_interactions += t0.elapsed().as_secs_f64();
    }

    fn summation_density_with<K: Kernel>(&mut self) {
        let (k, support) = (K::new(D, self.params.h), K::SUPPORT * self.params.h);
        let p = &mut self.particles;
        summation_density_pass(k, support, &self.grid, &p.x, p.mass, &mut p.rho);
    }

    /// Rates at the current positions with the velocities, densities and variable
    /// viscosity `alpha` (empty without) of `state`.
    fn evaluate(&mut self, ext: &mut dyn ExternalForces<D>, state: State) {
        let t0 = Instant::now();
        self.fluid_pass(state);
        let t1 = Instant::now();
        let mut rates = std::mem::take(&mut self.rates);
        let (p, (v, rho, _)) = (&self.particles, self.state(state));
        let fluid = FluidView {
            x: &p.x,
            v,
            rho,
            p_rho2: &rates.p_rho2,
            mass: p.mass,
            grid: &self.grid,
        };
        ext.add_rates(&fluid, &mut rates.acc, &mut rates.drho);
        self.rates = rates;
        self.phases.fluid_interactions += (t1 - t0).as_secs_f64();
        self.phases.boundary_forces += t1.elapsed().as_secs_f64();
    }

    /// The velocities, densities and variable `alpha` of `state` (borrowed, while the
    /// rates are taken out of `self`: no copy of them per evaluation).
    fn state(&self, state: State) -> (&Vec<Vector<D>>, &[f64], &[f64]) {
        let p = &self.particles;
        match state {
            State::Own => (&p.v, &p.rho, &p.alpha),
            State::Predicted => (&self.v_pred, &self.rho_pred, &self.alpha_pred),
        }
    }

    /// The fluid part of the rates (no external forces) at `state`.
    fn fluid_pass(&mut self, state: State) {
        let with_xsph = self.params.xsph_eps > 0.0;
        let mut rates = std::mem::take(&mut self.rates);
        rates.resize(self.particles.len(), with_xsph);
        let (v, rho, alpha) = self.state(state);
        let inp = PassInputs {
            params: &self.params,
            grid: &self.grid,
            x: &self.particles.x,
            v,
            rho,
            alpha,
            mass: self.particles.mass,
        };
        fluid_pass(inp, &mut rates);
        self.rates = rates;
    }

    /// Wall time of one fluid pass over the current state [s], averaged over `passes`
    /// passes (after [`Self::initialise`], which builds the neighbour grid); the state is
    /// left as it was. For the term costs `seawall check` measures.
    pub fn time_fluid_pass(&mut self, passes: usize) -> f64 {
        let t0 = Instant::now();
        for _ in 0..passes {
            self.fluid_pass(State::Own);
        }
        t0.elapsed().as_secs_f64() / passes.max(1) as f64
    }

    /// The step's checks: the particle `failing` found (the first to fail, if any, with the
    /// check it failed), then the boundaries' penetration check.
    fn check(
        &self,
        ext: &dyn ExternalForces<D>,
        failing: Option<(usize, Criterion)>,
    ) -> Result<(), StepError> {
        let invalid = failing.or_else(|| {
            ext.penetration(&self.particles.x)
                .map(|(i, boundary)| (i, Criterion::Penetration { boundary }))
        });
        match invalid {
            Some((i, criterion)) => Err(self.error(i, criterion)),
            None => Ok(()),
        }
    }

    fn error(&self, i: usize, criterion: Criterion) -> StepError {
        StepError {
            step: self.step,
            time: self.time,
            particle: self.particles.id[i],
            position: lift(&self.particles.x[i]),
            criterion,
        }
    }
}

/// Which state an evaluation reads beside the positions.
#[derive(Clone, Copy, Debug)]
enum State {
    /// The particles' own velocities, densities and `alpha`.
    Own,
    /// The leapfrog's predicted ones.
    Predicted,
}

/// What a step's last pass over the particles finds for the checks and the next time step.
#[derive(Clone, Debug)]
struct StepScan {
    /// The first particle (in storage order) that fails a check of [`Validity`], and the
    /// check.
    failing: Option<(usize, Criterion)>,
    /// The largest `|a|^2`.
    a2: f64,
}

impl StepScan {
    const NONE: Self = Self {
        failing: None,
        a2: 0.0,
    };

    /// The scan of two sets of particles together.
    fn merge(self, other: Self) -> Self {
        let failing = match (self.failing, other.failing) {
            (Some(a), Some(b)) => Some(if a.0 <= b.0 { a } else { b }),
            (a, b) => a.or(b),
        };
        Self {
            failing,
            a2: self.a2.max(other.a2),
        }
    }
}

/// The velocity a particle drifts with: its own, plus its XSPH correction `xsph[i]` when
/// XSPH is on (`xsph` is empty otherwise).
#[inline]
fn drift_velocity<const D: usize>(v: Vector<D>, xsph: &[Vector<D>], i: usize) -> Vector<D> {
    match xsph.get(i) {
        Some(dx) => v + dx,
        None => v,
    }
}

/// Whether every component of `a` is finite.
#[inline]
fn all_finite<const D: usize>(a: &Vector<D>) -> bool {
    a.iter().all(|c| c.is_finite())
}

/// The velocity `v` had before the leapfrog's last kick by `a` over `tau`, which leaves it
/// as it was where `a` is not finite (see [`Simulation::leapfrog`]).
#[inline]
fn velocity_before_kick<const D: usize>(v: Vector<D>, a: &Vector<D>, tau: f64) -> Vector<D> {
    if all_finite(a) { v - a * tau } else { v }
}

/// The density `rho` had before the leapfrog's last kick by `drho` over `tau`, which leaves
/// it as it was where `drho` is not finite.
#[inline]
fn density_before_kick(rho: f64, drho: f64, tau: f64) -> f64 {
    if drho.is_finite() {
        rho - drho * tau
    } else {
        rho
    }
}

/// `alpha += tau * d alpha/dt` for the variable viscosity (nothing without one: `alpha` is
/// then empty).
fn kick_alpha(alpha: &mut [f64], switch: &[Switch], tau: f64) {
    let chunk = chunk_len(alpha.len(), MIN_STEP_CHUNK);
    alpha
        .par_chunks_mut(chunk)
        .zip(switch.par_chunks(chunk))
        .for_each(|(alpha, switch)| {
            for (a, s) in alpha.iter_mut().zip(switch) {
                *a += tau * s.dalpha;
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostics::{angular_momentum, linear_momentum};

    fn params<const D: usize>(integrator: IntegratorKind) -> FluidParams<D> {
        FluidParams {
            integrator,
            ..FluidParams::test_water()
        }
    }

    /// A ball of radius `r` on a lattice of spacing `dp`, spinning about the origin and
    /// squeezed (a velocity field with both rotation and compression).
    fn spinning_ball<const D: usize>(r: f64, dp: f64) -> Particles<D> {
        let n = (r / dp).ceil() as i64;
        let mut x = Vec::new();
        let mut idx = [0i64; D];
        let total = (2 * n + 1).pow(D as u32);
        for k in 0..total {
            let mut rem = k;
            for c in idx.iter_mut() {
                *c = rem % (2 * n + 1) - n;
                rem /= 2 * n + 1;
            }
            let p = Vector::<D>::from_fn(|d, _| idx[d] as f64 * dp + 0.3 * dp);
            if p.norm() < r {
                x.push(p);
            }
        }
        let v = x
            .iter()
            .map(|p| {
                let mut u = -p * 2.0; // compression
                u[0] -= 5.0 * p[1]; // rotation about the last axis
                u[1] += 5.0 * p[0];
                u
            })
            .collect();
        Particles::new(x, v, 1000.0, 1000.0 * dp.powi(D as i32))
    }

    fn conservation<const D: usize>(integrator: IntegratorKind, check_angular: bool) {
        let mut sim = Simulation::new(params::<D>(integrator), spinning_ball::<D>(0.1, 0.01));
        let mass = sim.particles.mass * sim.particles.len() as f64;
        let (p0, l0) = (
            linear_momentum(&sim.particles),
            angular_momentum(&sim.particles),
        );
        // Scales: momentum of the particles' speeds, angular momentum of the spin.
        let p_scale = mass * 0.5;
        let l_scale = l0[2].abs();
        for _ in 0..1000 {
            sim.step(&mut NoExternalForces).expect("stable");
        }
        let (p1, l1) = (
            linear_momentum(&sim.particles),
            angular_momentum(&sim.particles),
        );
        let dp = (p1 - p0).norm() / p_scale;
        assert!(
            dp < 1e-12,
            "{D}D {integrator:?}: relative momentum drift {dp:e}"
        );
        if check_angular {
            let dl = (0..3).map(|k| (l1[k] - l0[k]).abs()).fold(0.0, f64::max) / l_scale;
            assert!(
                dl < 1e-12,
                "{D}D {integrator:?}: relative angular momentum drift {dl:e}"
            );
        }
        // It did move: the test is not vacuous.
        assert!(sim.time > 0.0 && sim.particles.rho.iter().any(|r| (r - 1000.0).abs() > 1.0));
    }

    #[test]
    fn leapfrog_conserves_linear_and_angular_momentum_2d() {
        conservation::<2>(IntegratorKind::Leapfrog, true);
    }

    #[test]
    fn leapfrog_conserves_linear_and_angular_momentum_3d() {
        conservation::<3>(IntegratorKind::Leapfrog, true);
    }

    #[test]
    fn predictor_corrector_conserves_linear_momentum() {
        conservation::<2>(IntegratorKind::PredictorCorrector, false);
    }

    /// The ball of [`spinning_ball`] with the velocity `field(x)`, run `steps` steps with
    /// `alpha = 1`, and `set` applied to the settings.
    fn run_ball(
        field: impl Fn(&Vector<2>) -> Vector<2>,
        steps: usize,
        set: impl Fn(&mut FluidParams<2>),
    ) -> Simulation<2> {
        let mut p = params::<2>(IntegratorKind::Leapfrog);
        p.alpha = 1.0;
        set(&mut p);
        let mut ball = spinning_ball::<2>(0.1, 0.01);
        ball.v = ball.x.iter().map(field).collect();
        let mut sim = Simulation::new(p, ball);
        for _ in 0..steps {
            sim.step(&mut NoExternalForces).expect("stable");
        }
        sim
    }

    #[test]
    fn balsara_switch_keeps_the_energy_of_a_shear_flow_and_not_of_a_compression() {
        use crate::diagnostics::kinetic_energy;
        // Differential rotation: angular speed 5 /s at the centre, 0 at the rim.
        let shear = |x: &Vector<2>| Vector::<2>::new(-x[1], x[0]) * (5.0 * (1.0 - x.norm() / 0.1));
        let e0 = kinetic_energy(&run_ball(shear, 0, |_| {}).particles);
        let plain = kinetic_energy(&run_ball(shear, 200, |_| {}).particles) / e0;
        let switched = kinetic_energy(&run_ball(shear, 200, |p| p.balsara = true).particles) / e0;
        // Measured: 0.597 of the kinetic energy kept without the switch, 0.930 with.
        assert!(
            1.0 - switched < 0.3 * (1.0 - plain),
            "kinetic energy kept: {plain} without the switch, {switched} with"
        );
        // Pure compression: the switch is about 1 and changes little (measured: kinetic
        // energy 0.1721 J/m without, 0.1769 J/m with).
        let squeeze = |x: &Vector<2>| -x * 2.0;
        let plain = run_ball(squeeze, 100, |_| {});
        let switched = run_ball(squeeze, 100, |p| p.balsara = true);
        let (ep, es) = (
            kinetic_energy(&plain.particles),
            kinetic_energy(&switched.particles),
        );
        assert!((ep - es).abs() < 0.05 * ep, "{ep} vs {es}");
    }

    #[test]
    fn variable_alpha_rises_under_compression_and_stays_at_alpha_min_in_expansion() {
        let va = crate::VariableAlpha {
            alpha_min: 0.1,
            alpha_max: 1.0,
            decay: 0.2,
        };
        for integrator in [IntegratorKind::Leapfrog, IntegratorKind::PredictorCorrector] {
            let set = |p: &mut FluidParams<2>| {
                p.variable_alpha = Some(va);
                p.integrator = integrator;
            };
            // The decay rate l c / h is 154 /s here: alpha rises only where -div v is
            // comparable (60 /s: a balance near 0.35, reached over a few tau; measured
            // after 20 steps: 0.223 with either integrator).
            let squeezed = run_ball(|x| -x * 30.0, 20, set);
            let max = squeezed.particles.alpha.iter().copied().fold(0.0, f64::max);
            assert!(max > 0.15, "{integrator:?}: alpha under compression {max}");
            let spread = run_ball(|x| x * 2.0, 20, set);
            let max = spread.particles.alpha.iter().copied().fold(0.0, f64::max);
            // (Not exactly alpha_min: the expansion lowers the pressure below zero, and the
            // tension squeezes some neighbours together a little.)
            assert!(max < 0.11, "{integrator:?}: alpha in expansion {max}");
        }
    }

    #[test]
    fn summation_density_matches_rho0_inside_a_lattice() {
        let mut p = params::<2>(IntegratorKind::Leapfrog);
        p.density = DensityMode::Summation;
        let mut sim = Simulation::new(p, spinning_ball::<2>(0.1, 0.01));
        sim.initialise(&mut NoExternalForces);
        // Interior particles (far from the free surface) get rho0 within 1 %.
        let inner: Vec<f64> = (0..sim.particles.len())
            .filter(|&i| sim.particles.x[i].norm() < 0.06)
            .map(|i| sim.particles.rho[i])
            .collect();
        assert!(!inner.is_empty());
        for r in inner {
            assert!((r - 1000.0).abs() < 10.0, "{r}");
        }
    }

    #[test]
    fn a_time_step_below_the_floor_stops_the_run() {
        let mut sim = Simulation::new(
            params::<2>(IntegratorKind::Leapfrog),
            spinning_ball::<2>(0.1, 0.01),
        );
        sim.initialise(&mut NoExternalForces);
        sim.dt_floor = 1.0; // far above any stable step
        let err = sim
            .step(&mut NoExternalForces)
            .expect_err("below the floor");
        assert!(matches!(err.criterion, Criterion::TimeStepFloor { .. }));
        assert!(err.to_string().contains("below the floor"), "{err}");
    }

    #[test]
    fn a_diverging_run_names_the_particle_and_criterion() {
        let mut p = params::<2>(IntegratorKind::Leapfrog);
        p.density_band = 1.0001; // any compression fails
        let mut sim = Simulation::new(p, spinning_ball::<2>(0.1, 0.01));
        let err = (0..100)
            .find_map(|_| sim.step(&mut NoExternalForces).err())
            .expect("must fail");
        assert!(matches!(err.criterion, Criterion::DensityBand { .. }));
        assert!(sim.rewind(), "the failed step is undone");
        assert!(!sim.rewind(), "once");
        let msg = err.to_string();
        assert!(
            msg.contains("particle") && msg.contains("density") && msg.contains("step"),
            "{msg}"
        );
    }

    /// Makes particle `index`'s acceleration NaN at evaluation `at` (counting from 1).
    struct Poison {
        at: usize,
        calls: usize,
        index: usize,
    }

    impl<const D: usize> ExternalForces<D> for Poison {
        fn add_rates(&mut self, _: &FluidView<'_, D>, acc: &mut [Vector<D>], _: &mut [f64]) {
            self.calls += 1;
            if self.calls == self.at {
                acc[self.index][0] = f64::NAN;
            }
        }
    }

    /// The particles' state, ordered by id: positions, velocities, densities, alphas.
    type ById<const D: usize> = Vec<(Vector<D>, Vector<D>, f64, f64)>;

    fn by_id<const D: usize>(p: &Particles<D>) -> ById<D> {
        let mut out = vec![(Vector::zeros(), Vector::zeros(), 0.0, 0.0); p.len()];
        for i in 0..p.len() {
            let alpha = p.alpha.get(i).copied().unwrap_or(0.0);
            out[p.id[i] as usize] = (p.x[i], p.v[i], p.rho[i], alpha);
        }
        out
    }

    /// A rewind after a step gives back the state before it, particle by particle, to
    /// 1e-12 of each field's scale, with both integrators, with and without XSPH, with
    /// summation density and with a variable alpha; and after a step that failed on a NaN
    /// acceleration, whose particle keeps its half-step values.
    #[test]
    fn a_rewind_gives_back_the_state_before_the_last_step() {
        let variants = [
            (
                IntegratorKind::Leapfrog,
                0.0,
                DensityMode::Continuity,
                false,
            ),
            (IntegratorKind::Leapfrog, 0.5, DensityMode::Continuity, true),
            (IntegratorKind::Leapfrog, 0.5, DensityMode::Summation, false),
            (
                IntegratorKind::PredictorCorrector,
                0.5,
                DensityMode::Continuity,
                true,
            ),
            (
                IntegratorKind::PredictorCorrector,
                0.0,
                DensityMode::Summation,
                false,
            ),
        ];
        for (integrator, xsph_eps, density, variable) in variants {
            for poison in [false, true] {
                let mut p = params::<2>(integrator);
                p.xsph_eps = xsph_eps;
                p.density = density;
                if variable {
                    p.variable_alpha = Some(crate::VariableAlpha {
                        alpha_min: 0.1,
                        alpha_max: 1.0,
                        decay: 0.2,
                    });
                }
                let mut sim = Simulation::new(p, spinning_ball::<2>(0.1, 0.01));
                assert!(!sim.rewind(), "nothing to rewind before a step");
                // The evaluation whose rates advance the third step to its end (the first
                // evaluation is at the start; the predictor-corrector's second of a step is
                // the next step's).
                let third = match integrator {
                    IntegratorKind::Leapfrog => 4,
                    IntegratorKind::PredictorCorrector => 6,
                };
                let mut ext = Poison {
                    at: if poison { third } else { 0 },
                    calls: 0,
                    index: 7,
                };
                for _ in 0..2 {
                    sim.step(&mut ext).unwrap();
                }
                let (before, time, step) = (by_id(&sim.particles), sim.time, sim.step);
                let result = sim.step(&mut ext);
                assert_eq!(result.is_err(), poison, "{integrator:?} {result:?}");
                assert!(sim.rewind());
                assert_eq!((sim.time, sim.step), (time, step));
                let after = by_id(&sim.particles);
                let label = format!("{integrator:?} xsph {xsph_eps} {density:?} {variable}");
                for (id, (b, a)) in before.iter().zip(&after).enumerate() {
                    assert!((b.0 - a.0).norm() <= 1e-12 * 0.1, "x of {id}, {label}");
                    assert!((b.1 - a.1).norm() <= 1e-12, "v of {id}, {label}");
                    assert!((b.2 - a.2).abs() <= 1e-12 * 1000.0, "rho of {id}, {label}");
                    assert!((b.3 - a.3).abs() <= 1e-12, "alpha of {id}, {label}");
                }
            }
        }
    }

    /// Removed particles take their rates with them: the others keep theirs, in order, and
    /// the run steps on with both integrators (XSPH on, so that its corrections are kept).
    #[test]
    fn removed_particles_leave_with_their_rates() {
        for integrator in [IntegratorKind::Leapfrog, IntegratorKind::PredictorCorrector] {
            let mut p = params::<2>(integrator);
            p.xsph_eps = 0.5;
            let mut sim = Simulation::new(p, spinning_ball::<2>(0.1, 0.01));
            sim.step(&mut NoExternalForces).unwrap();
            let n = sim.particles.len();
            let gone = [0, 5, n - 1];
            let kept: Vec<usize> = (0..n).filter(|i| !gone.contains(i)).collect();
            let ids: Vec<u32> = kept.iter().map(|&i| sim.particles.id[i]).collect();
            let acc: Vec<_> = kept.iter().map(|&i| sim.rates.acc[i]).collect();
            let drho: Vec<_> = kept.iter().map(|&i| sim.rates.drho[i]).collect();
            let xsph: Vec<_> = kept.iter().map(|&i| sim.rates.xsph[i]).collect();
            sim.remove(&gone);
            assert_eq!(sim.particles.len(), n - 3);
            assert_eq!(sim.particles.id, ids);
            assert_eq!(sim.rates.acc, acc);
            assert_eq!(sim.rates.drho, drho);
            assert_eq!(sim.rates.xsph, xsph);
            for _ in 0..3 {
                sim.step(&mut NoExternalForces).unwrap();
            }
            assert_eq!(sim.particles.len(), n - 3);
        }
    }
}
