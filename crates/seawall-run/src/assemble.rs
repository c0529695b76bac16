//! Building a scene's simulation objects: the fluid particles, the walls, the boundary
//! (walls, bodies, sponge) and the box the run's particles must stay in.

use seawall_boundary::{BodyDim, Boundary, BoundaryMethod, BoundaryParams, Dim, WallSpec, Walls};
use seawall_case::{Relaxation, Scene};
use seawall_fluid::eos::hydrostatic_tait_density;
use seawall_fluid::{Particles, Vector};

use crate::error::RunError;

/// The initial positions of a scene's fluid particles.
fn positions_of<const D: usize>(scene: &Scene<D>) -> Vec<Vector<D>> {
    scene
        .positions
        .iter()
        .map(|p| Vector::<D>::from(*p))
        .collect()
}

/// The fluid particles of a scene, each at the hydrostatic density of its depth below the
/// free surface ([`hydrostatic_tait_density`]); all of mass `rho0 dp^D`.
pub fn particles_of<const D: usize>(scene: &Scene<D>) -> Particles<D> {
    let x = positions_of(scene);
    let v = scene
        .velocities
        .iter()
        .map(|p| Vector::<D>::from(*p))
        .collect();
    let p = &scene.params;
    let g = p.gravity.iter().map(|g| g * g).sum::<f64>().sqrt();
    let mut particles = Particles::new(x, v, p.rho0, scene.mass);
    for (rho, &depth) in particles.rho.iter_mut().zip(&scene.depths) {
        *rho = hydrostatic_tait_density(depth, g, p.rho0, p.c0, p.gamma);
    }
    particles
}

/// The walls of a scene; an error if fluid starts outside a tank.
pub fn walls_of<const D: usize>(scene: &Scene<D>) -> Result<Walls<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let walls = build_walls(scene)?;
    let outside = walls.escaped(&positions_of(scene));
    if let Some(&i) = outside.first() {
        return Err(RunError::Setup(format!(
            "{} fluid particles start outside the tank, the first (particle {i}) at {:?}: \
             move the fluid regions inside the walls",
            outside.len(),
            scene.positions[i]
        )));
    }
    Ok(walls)
}

fn build_walls<const D: usize>(scene: &Scene<D>) -> Result<Walls<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    Ok(Walls::new(
        &scene.walls,
        &scene.boundary,
        &scene.params,
        scene.mass,
    )?)
}

/// The walls (with `extra` walls, the gates of the relaxation), bodies and sponge of a
/// scene.
pub fn boundary_of<const D: usize>(
    scene: &Scene<D>,
    extra: &[WallSpec],
) -> Result<Boundary<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let specs: Vec<_> = scene.walls.iter().chain(extra).cloned().collect();
    let p = &scene.params;
    let walls = Walls::<D>::new(&specs, &scene.boundary, p, scene.mass)?;
    if let Some(wp) = &walls.wall_particles
        && let Some((i, w)) = wp.first_overlap(&scene.positions, p.dp)
    {
        return Err(RunError::Setup(format!(
            "walls: the `adami` wall particles fill space the fluid occupies: fluid particle \
             {i} at {:?} is closer than dp/2 to the wall particle at {:?}. A polyline holds \
             the fluid on its left, walking from its first point to its last, and a triangle \
             mesh on the side its normals (b - a) x (c - a) point to: give the points (or \
             each triangle's vertices) in the other order, or move the fluid regions off the \
             walls (wall particles fill the solid side to the kernel support); a relaxation \
             gate with fluid on both sides needs `relaxation.gate_force: monaghan_kos`",
            scene.positions[i],
            w.as_slice()
        )));
    }
    let mut boundary = Boundary::new(walls, &scene.bodies, &scene.boundary, p, scene.mass)?;
    boundary.sponge = scene.sponge;
    Ok(boundary)
}

/// The boundary of the relaxation: the walls with the gates, or with
/// [`Relaxation::repulsive_gates`] the walls beside the gates as Monaghan & Kos walls.
pub(crate) fn gated_boundary_of<const D: usize>(
    scene: &Scene<D>,
    r: &Relaxation,
) -> Result<Boundary<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    if !r.repulsive_gates {
        return boundary_of(scene, &r.gates);
    }
    let mut boundary = boundary_of(scene, &[])?;
    let params = BoundaryParams {
        method: BoundaryMethod::MonaghanKos,
        ..scene.boundary
    };
    let gates = Walls::<D>::new(&r.gates, &params, &scene.params, scene.mass)
        .map_err(|e| RunError::Setup(format!("relaxation.gates: {e}")))?;
    boundary.gates = Some(gates);
    Ok(boundary)
}

/// Take out of the scene the fluid particles that a body covers (inside it or within `dp/2`
/// of its surface; one exactly `dp/2` off, beside a face midway between two rows of the
/// fill, is kept on both sides alike): the fill of the fluid regions ignores bodies.
pub fn carve<const D: usize>(scene: &mut Scene<D>, boundary: &Boundary<D>)
where
    Dim<D>: BodyDim<D>,
{
    if boundary.bodies.is_empty() {
        return;
    }
    let gap = 0.5 * scene.params.dp * (1.0 - 1e-9);
    let keep: Vec<bool> = scene
        .positions
        .iter()
        .map(|p| {
            let x = Vector::<D>::from(*p);
            !boundary.bodies.iter().any(|b| b.near(&x, gap))
        })
        .collect();
    for v in [&mut scene.positions, &mut scene.velocities] {
        let mut k = keep.iter();
        v.retain(|_| *k.next().unwrap_or(&true));
    }
    let mut k = keep.iter();
    scene.depths.retain(|_| *k.next().unwrap_or(&true));
}

/// The box a run's particles must stay in: the bounding box of the walls and the initial
/// fluid, widened on every side by its largest extent (room for splashes above an open
/// tank, and for free jets), so that a runaway particle stops the run with a message
/// instead of growing the neighbour grid without bound.
pub fn domain_of<const D: usize>(scene: &Scene<D>, walls: &Walls<D>) -> ([f64; D], [f64; D])
where
    Dim<D>: BodyDim<D>,
{
    let mut lo = [f64::INFINITY; D];
    let mut hi = [f64::NEG_INFINITY; D];
    let corners = walls
        .bounds()
        .map(|(l, h)| [l, h].map(|c| std::array::from_fn(|d| c[d])));
    for p in scene.positions.iter().chain(corners.iter().flatten()) {
        for d in 0..D {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    let size = (0..D)
        .map(|d| hi[d] - lo[d])
        .fold(scene.params.dp, f64::max);
    (lo.map(|l| l - size), hi.map(|h| h + size))
}
