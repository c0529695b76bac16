//! The damped settling phase before t = 0.

use std::time::Instant;

use seawall_boundary::{BodyDim, Boundary, Dim};
use seawall_case::{CheckpointPolicy, Relaxation};
use seawall_fluid::{Particles, Simulation, Vector};

use crate::checkpoints::checkpoint_due;
use crate::error::RunError;
use crate::interrupt::Interrupt;

/// The damped settling phase before t = 0 (see [`Relaxation`]): step with the walls and
/// the gates, multiplying velocities by `exp(-dt / damping_time)` after each step, until
/// `sim`'s clock reaches `duration` (from 0, or from a checkpoint of the relaxation); then
/// give every particle its initial velocity back and restart the clock. `save` writes a
/// checkpoint: when `policy` says one is due, and when `interrupt` is triggered (which then
/// stops it with [`RunError::Interrupted`]). Returns the number of steps taken in all.
pub fn relax<const D: usize>(
    (r, mut boundary): (&Relaxation, Boundary<D>),
    velocities: &[[f64; D]],
    sim: &mut Simulation<D>,
    (policy, interrupt): (&CheckpointPolicy, &Interrupt),
    save: &mut dyn FnMut(&Simulation<D>, &Boundary<D>) -> Result<(), RunError>,
) -> Result<u64, RunError>
where
    Dim<D>: BodyDim<D>,
{
    boundary.held = true;
    let mut last_checkpoint = (sim.step, Instant::now());
    while sim.time < r.duration {
        if interrupt.is_triggered() {
            save(sim, &boundary)?;
            return Err(RunError::Interrupted {
                step: sim.step,
                relaxation: true,
            });
        }
        let since = last_checkpoint.1.elapsed().as_secs_f64();
        if checkpoint_due(policy, sim.step - last_checkpoint.0, since) {
            save(sim, &boundary)?;
            last_checkpoint = (sim.step, Instant::now());
        }
        sim.step(&mut boundary).map_err(RunError::Relaxation)?;
        let f = (-sim.dt / r.damping_time).exp();
        sim.particles.v.iter_mut().for_each(|v| *v *= f);
    }
    let steps = sim.step;
    let mut settled = std::mem::take(&mut sim.particles);
    // The variable viscosity restarts from alpha_min with the flow.
    settled.alpha.clear();
    for (v, &id) in settled.v.iter_mut().zip(&settled.id) {
        *v = Vector::<D>::from(velocities[id as usize]);
    }
    let (domain, params) = (sim.domain, sim.params.clone());
    // The relaxation's rates are dropped before the run's are made.
    *sim = Simulation::new(params.clone(), Particles::default());
    *sim = Simulation::new(params, settled);
    sim.domain = domain;
    Ok(steps)
}
