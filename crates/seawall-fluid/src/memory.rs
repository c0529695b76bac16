//! Memory estimate of a run, from the arrays kept per particle.
//!
//! Checked against the peak resident memory that `seawall bench --particles N --steps 3
//! --threads 1 [--dimension 3]` reports beside this estimate (`memory_estimate_bytes`;
//! 2026-12-21, after the sound speed stopped being held and the sort's keys and
//! order moved into the storage of `P/rho^2`): 3D, 400 554 fluid and 174 928 (drawn) boundary
//! particles, estimate 58.4 MiB against 60.0 MiB (-2.6 %); 997 464 and 321 133, 133.6 against
//! 140.8 MiB (-5.1 %); 2D, 399 618 and 10 738, 46.3 against 50.5 MiB (-8.4 %); 999 698 and
//! 16 975, 103.6 against 112.9 MiB (-8.2 %). SPHERIC test 2 at 98 368 particles with Adami
//! walls: `seawall check cases/spheric2_dam_break_3d.yaml` 29.4 MiB against the peak of
//! `seawall run` of it with `--max-steps 30 --threads 2`, 34.4 MiB (-14.6 %).

use crate::{FluidParams, IntegratorKind};

/// Resident memory of the program itself with a tiny scene (`seawall bench --particles
/// 1000`: 7.7 MB).
pub const BASELINE_BYTES: usize = 8 << 20;

/// Bytes held per fluid particle in `dim` dimensions: the particle fields (`16 D + 12`: the
/// mass is one number for all), the rates (`8 D + 16`: acceleration, density rate and
/// `P/rho^2`, no sound speed; `8 D` more for the XSPH corrections with XSPH on, twice: the
/// leapfrog keeps those of its drift for a rewind), the predicted velocity and density
/// (`8 D + 8`), nothing for the sort (its cell keys and order live in the storage of
/// `P/rho^2`; the leapfrog gathers through the predicted arrays, the predictor-corrector
/// through a new array per field, `8 D`), the predictor-corrector's saved positions (`8 D`);
/// with a `relaxation`, the initial velocities it gives back at its end (`8 D`; the scene's
/// positions and velocities are dropped once the particles are made). No copy of the last good state: a failed step is rewound
/// ([`crate::Simulation::rewind`]). A frame is streamed from the particles' arrays and adds
/// nothing (but its ids, 8 bytes, when asked for). With a per-particle alpha (Balsara switch or
/// variable alpha) the switch state and the pair alpha add 24; with variable alpha, alpha
/// itself and its predicted value 16 more. (Measured on the 2D dam break at dp = 0.2 mm, 163 306
/// particles, 5 steps, before the frame change: both switches on raise the peak by 4.8 MiB, 31
/// bytes per particle, against the 48 counted here.)
pub fn bytes_per_particle<const D: usize>(params: &FluidParams<D>, relaxation: bool) -> usize {
    let (dim, integrator) = (D, params.integrator);
    let particles = 16 * dim + 12;
    let xsph = match (params.xsph_eps > 0.0, integrator) {
        (false, _) => 0,
        (true, IntegratorKind::Leapfrog) => 16 * dim,
        (true, IntegratorKind::PredictorCorrector) => 8 * dim,
    };
    let rates = 8 * dim + 16 + xsph;
    let predicted = 8 * dim + 8;
    let (sort, saved) = if integrator == IntegratorKind::PredictorCorrector {
        (8 * dim, 8 * dim)
    } else {
        (0, 0)
    };
    let initial = if relaxation { 8 * dim } else { 0 };
    let switches = if params.per_particle_alpha() { 24 } else { 0 };
    let variable = if params.variable_alpha.is_some() {
        16
    } else {
        0
    };
    particles + rates + predicted + sort + saved + initial + switches + variable
}

/// How a run's walls push the fluid, for what they hold per particle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallModel {
    /// Monaghan & Kajtar boundary particles.
    BoundaryParticles,
    /// Monaghan & Kos forces from the wall surfaces: no particles held (their points are
    /// sampled again when drawn).
    SurfaceForce,
    /// Adami et al. wall particles filling the solid.
    WallParticles,
}

/// The estimated peak resident memory of a run with `params`, `fluid` particles and
/// `boundary` boundary or wall particles of the wall model `walls`, with or without a
/// `relaxation`.
pub fn estimate<const D: usize>(
    params: &FluidParams<D>,
    (fluid, boundary): (usize, usize),
    walls: WallModel,
    relaxation: bool,
) -> usize {
    BASELINE_BYTES
        + bytes_per_particle(params, relaxation) * fluid
        + bytes_per_boundary_particle(D, walls) * boundary
}

/// Bytes held per boundary particle of the wall model `walls`: a Monaghan & Kajtar boundary
/// particle's position (`8 D`; their mass is one number for all), nothing for the Monaghan &
/// Kos walls, an Adami et al. wall particle's position, surface normal, pressure, density and
/// sound speed (`16 D + 24`).
pub fn bytes_per_boundary_particle(dim: usize, walls: WallModel) -> usize {
    match walls {
        WallModel::BoundaryParticles => 8 * dim,
        WallModel::SurfaceForce => 0,
        WallModel::WallParticles => 16 * dim + 24,
    }
}
