//! Memory estimate of a run, from the arrays kept per particle.
//!
//! Checked against the peak resident memory that `seawall bench --particles 400000
//! --steps 3 --threads 1 [--dimension 3]` reports (2026-12-18, after frames were streamed
//! to disk and the scene stopped being held twice): 2D, 399 618 fluid and 10 738 boundary
//! particles: estimate 103.2 MiB, measured 115.8 MiB (-11 %); 3D, 400 554 and 174 928:
//! estimate 146.6 MiB, measured 148.8 MiB (-1 %).

use crate::{FluidParams, IntegratorKind};

/// Resident memory of the program itself with a tiny scene (`seawall bench --particles
/// 1000`: 7.7 MB).
pub const BASELINE_BYTES: usize = 8 << 20;

/// Bytes held per fluid particle in `dim` dimensions: the scene's initial positions and
/// velocities (`16 D`), the particle fields and their copy kept as the last good state
/// (`16 D + 20` each), the rates (`8 D + 32`, and `8 D` more for the XSPH corrections
/// with XSPH on), the predicted velocity and density
/// (`8 D + 8`), the sort's order, cell keys and gather buffer (`8 D + 8`), the
/// predictor-corrector's saved positions (`8 D`); a frame is streamed from the particles'
/// arrays and adds nothing (but its ids, 8 bytes, when asked for). With a per-particle
/// alpha (Balsara switch or variable alpha) the switch state and the pair alpha add 24;
/// with variable alpha, alpha itself, its last good copy and its predicted value 24 more. (Measured on the 2D dam break at dp =
/// 0.2 mm, 163 306 particles, 5 steps, before the frame change: both switches on raise the
/// peak by 4.8 MiB, 31 bytes per particle, against the 48 counted here; the estimate is
/// 111.3 MiB against a peak of 127.5 MiB, and 103.8 against 122.7 with them off.)
pub fn bytes_per_particle<const D: usize>(params: &FluidParams<D>) -> usize {
    let (dim, integrator) = (D, params.integrator);
    let scene = 16 * dim;
    let particles = 16 * dim + 20;
    let rates = 8 * dim + 32 + if params.xsph_eps > 0.0 { 8 * dim } else { 0 };
    let predicted = 8 * dim + 8;
    let sort = 8 * dim + 8;
    let saved = if integrator == IntegratorKind::PredictorCorrector {
        8 * dim
    } else {
        0
    };
    let switches = if params.per_particle_alpha() { 24 } else { 0 };
    let variable = if params.variable_alpha.is_some() {
        24
    } else {
        0
    };
    scene + 2 * particles + rates + predicted + sort + saved + switches + variable
}

/// The estimated peak resident memory of a run with `params`, `fluid` particles and
/// `boundary` boundary particles, or wall particles where `filled` (the Adami et al.
/// walls).
pub fn estimate<const D: usize>(
    params: &FluidParams<D>,
    fluid: usize,
    boundary: usize,
    filled: bool,
) -> usize {
    BASELINE_BYTES
        + bytes_per_particle(params) * fluid
        + bytes_per_boundary_particle(D, filled) * boundary
}

/// Bytes per fluid particle that writing a checkpoint adds while it is written: the encoded
/// state (positions, velocities, densities, masses, ids, the last accelerations, density
/// rates and XSPH corrections: `8 (4 D + 3) + 4`), as `seawall_fluid::checkpoint::encode`
/// builds it. (SPHERIC Test 2 at dp = 0.019 m with Adami walls, 98 368 fluid and 94 879 wall
/// particles, `seawall validate spheric2 --set boundary.method=adami --resume`, 2026-12-18:
/// estimate 57.6 MiB without it and 69.2 MiB with it, against a peak of 72.7 MiB soon after
/// the resume and 85.4 MiB over the run to 4.42 s (what grows meanwhile, the gauge and body
/// rows kept for the checkpoint and the final charts, is not counted); the same case's first
/// 0.002 s without the relaxation, no checkpoint: 55.8 MiB.)
pub fn checkpoint_bytes_per_particle(dim: usize) -> usize {
    8 * (4 * dim + 3) + 4
}

/// Bytes held per boundary particle: position, mass, the sort's buffers, and the points
/// of `walls.vtu` padded to 3D (`16 D + 32`). A wall particle filling the solid (`filled`)
/// also keeps its surface normal, pressure, density and sound speed (`8 D + 24`), and the
/// walls keep about as many boundary particles on their surfaces for display, so it counts
/// twice the first figure besides. (SPHERIC Test 2 at dp = 0.05 m, 5 280 fluid particles,
/// `seawall validate spheric2 --quick --set time.end=0.05 --set output.interval=0.05 --set
/// diagnostics.interval=0.05`, 2026-12-18: Monaghan & Kos walls, 15 130 boundary particles,
/// estimate 10.8 MiB against a peak of 12.2 MiB; Adami walls, 16 332 wall particles, 12.9
/// against 14.0 MiB.)
pub fn bytes_per_boundary_particle(dim: usize, filled: bool) -> usize {
    let surface = 16 * dim + 32;
    if filled {
        2 * surface + 8 * dim + 24
    } else {
        surface
    }
}
