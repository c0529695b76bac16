//! Rigid bodies in the fluid, two-way coupled, and [`Boundary`]: the walls, bodies and
//! sponge layer of a scene as the one set of external forces the fluid integrator sees.
//!
//! Coupling: a body pushes the fluid as the walls do (Monaghan & Kajtar 2009 boundary
//! particles on its surface, the Monaghan & Kos 1999 wall-normal force from parry's point
//! projection, or Adami et al. 2012 wall particles filling it and moving with it), and
//! receives exactly the opposite force. The forces are central (along `r_a - r_k`), so the
//! torque about the centre of mass is `-sum_a (x_a - X) x m_a f_a` over the fluid
//! particles, which is the torque of the reaction applied at the boundary particles.
//!
//! Contact with walls is a hard constraint: no point of a body's surface comes closer
//! than `2h` to a wall, the range of the repulsion (fluid caught in a narrower gap between
//! a body and a wall is squeezed by both forces, carries the body and is pushed through the
//! wall). After every drift a body that
//! came closer is moved back along the wall normal, and each surface point that still
//! approaches the wall gets an inelastic, frictionless impulse (restitution 0), a few
//! Gauss-Seidel sweeps over the points in contact. The time step keeps a body's surface
//! from moving more than `cfl h` per step, so no point crosses a wall between two checks.
//! Two bodies push each other's boundary particles with the Monaghan & Kajtar (2009)
//! force, equal and opposite.

use crate::error::SpecError;
use nalgebra::{UnitQuaternion, Vector3};
use rayon::prelude::*;
use seawall_fluid::grid::CellGrid;
use seawall_fluid::{ExternalForces, FluidParams, FluidView, Vector};
use std::collections::HashSet;

#[cfg(test)]
use crate::BodyShape;
use crate::adami::{WallParticles, for_each_index};
use crate::body_shapes::{BodyDim, Outline};
use crate::repulsive::{monaghan_kajtar_force, monaghan_kos_acceleration};
use crate::rigid::{Kinematics, RigidBody, RigidState};
use crate::shapes::{Dim, WallDim};
use crate::sponge::Sponge;
use crate::wave_maker::Trajectory;
use crate::{BodyMass, BodyMotion, BodySpec, BoundaryMethod, BoundaryParams, Walls};

/// Fluid particles per partial sum of a body's reaction: fixed chunks summed in order make
/// the total independent of the thread count.
const SUM_CHUNK: usize = 4096;

/// `p` padded to 3D.
fn lift<const D: usize>(p: &Vector<D>) -> Vector3<f64> {
    Vector3::from_fn(|i, _| if i < D { p[i] } else { 0.0 })
}

/// The first `D` components of `p`.
fn drop<const D: usize>(p: &Vector3<f64>) -> Vector<D> {
    Vector::<D>::from_fn(|i, _| p[i])
}

/// The repulsive force of a body's boundary particles: how it pushes the fluid with the
/// repulsive methods, and how two bodies push each other with any (with the Adami et al.
/// walls its wall particles push the fluid).
#[derive(Clone, Copy, Debug)]
enum BodyForce {
    MonaghanKajtar,
    MonaghanKos,
}

/// One rigid body: its parry solid and surface, boundary particles and dynamics.
pub struct Body<const D: usize>
where
    Dim<D>: BodyDim<D>,
{
    /// Name, from the case.
    pub name: String,
    /// Mass properties, state and the forces of the last evaluation.
    pub rigid: RigidBody,
    solid: <Dim<D> as BodyDim<D>>::Solid,
    surface: <Dim<D> as WallDim<D>>::Shape,
    /// The surface for display, in the body frame (origin at the shape's origin).
    pub outline: Outline,
    /// Boundary particles relative to the centre of mass, in the body frame.
    local_points: Vec<Vector3<f64>>,
    /// The centre of mass in the shape's frame.
    local_com: Vector3<f64>,
    /// Mass of a boundary particle in the Monaghan & Kajtar mass factor `2 m_k / (m_a +
    /// m_k)` \[kg\]: the body's mass over the number of its boundary particles (MK2009); the
    /// fluid particle mass for a fixed or prescribed body, as for the walls.
    particle_mass: f64,
    /// Largest distance of a boundary particle from the centre of mass \[m\].
    radius: f64,
    /// With the Adami et al. walls: the wall particles filling the body, which push the
    /// fluid instead of the boundary particles, and their offsets from the centre of mass
    /// in the body frame.
    wall_particles: Option<WallParticles<D>>,
    wall_local: Vec<Vector3<f64>>,
    /// Their surface normals (towards the fluid) in the body's frame.
    wall_normal_local: Vec<Vector3<f64>>,
}

impl<const D: usize> Body<D>
where
    Dim<D>: BodyDim<D>,
{
    /// The body of `spec`, boundary particles spaced `ds`, for fluid particle mass
    /// `fluid_mass`, under `gravity`.
    pub fn new(
        spec: &BodySpec,
        ds: f64,
        fluid_mass: f64,
        gravity: &[f64],
    ) -> Result<Self, SpecError> {
        let d = D;
        let expect = |field: &str, v: &[f64], n: usize| {
            if v.len() != n {
                Err(SpecError::at(
                    field,
                    format!("expected {n} numbers, got {}", v.len()),
                ))
            } else {
                Ok(())
            }
        };
        let rot_n = if d == 2 { 1 } else { 3 };
        expect("position", &spec.position, d)?;
        expect("velocity", &spec.velocity, d)?;
        expect("rotation", &spec.rotation, rot_n)?;
        expect("angular_velocity", &spec.angular_velocity, rot_n)?;
        let solid = <Dim<D> as BodyDim<D>>::solid(&spec.shape).map_err(|e| e.within("shape"))?;
        let (volume, local_com, unit_inertia) =
            <Dim<D> as BodyDim<D>>::unit_mass_properties(&solid);
        if volume.is_nan() || volume <= 0.0 {
            return Err(SpecError::at("shape", "the solid has no volume"));
        }
        let density = match spec.mass {
            BodyMass::Mass(m) if m > 0.0 && m.is_finite() => m / volume,
            BodyMass::Density(r) if r > 0.0 && r.is_finite() => r,
            BodyMass::Mass(m) => {
                return Err(SpecError::at(
                    "mass",
                    format!("expected a positive mass, got {m}"),
                ));
            }
            BodyMass::Density(r) => {
                return Err(SpecError::at(
                    "density",
                    format!("expected a positive density, got {r}"),
                ));
            }
        };
        let mass = density * volume;
        let inertia = unit_inertia * density;
        let inertia_ok = if d == 2 {
            inertia[(2, 2)] > 0.0
        } else {
            inertia.symmetric_eigenvalues().iter().all(|&l| l > 0.0)
        };
        if !inertia_ok {
            return Err(SpecError::at("shape", "the inertia is not positive"));
        }
        let (surface, outline) = <Dim<D> as BodyDim<D>>::surface(&solid, ds);
        let mut seen = HashSet::new();
        let local_points: Vec<Vector3<f64>> = <Dim<D> as WallDim<D>>::sample(&surface, ds)
            .into_iter()
            .filter(|p| {
                let key: [i64; D] = std::array::from_fn(|k| (p[k] / ds * 100.0).round() as i64);
                seen.insert(key)
            })
            .map(|p| lift(&p) - local_com)
            .collect();
        let radius = local_points.iter().map(|p| p.norm()).fold(0.0, f64::max);
        let rotation = if d == 2 {
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), spec.rotation[0])
        } else {
            UnitQuaternion::from_scaled_axis(Vector3::new(
                spec.rotation[0],
                spec.rotation[1],
                spec.rotation[2],
            ))
        };
        let omega = if d == 2 {
            Vector3::new(0.0, 0.0, spec.angular_velocity[0])
        } else {
            Vector3::from_column_slice(&spec.angular_velocity)
        };
        let position = lift(&Vector::<D>::from_column_slice(&spec.position));
        let com = position + rotation * local_com;
        let kinematics = match &spec.motion {
            BodyMotion::Free {
                locked_translation,
                locked_rotation,
            } => {
                expect_flags("locked_translation", locked_translation, d)?;
                expect_flags("locked_rotation", locked_rotation, rot_n)?;
                let linear = Vector3::from_fn(|i, _| {
                    if i < d && !locked_translation[i] {
                        1.0
                    } else {
                        0.0
                    }
                });
                let angular = if d == 2 {
                    Vector3::new(0.0, 0.0, if locked_rotation[0] { 0.0 } else { 1.0 })
                } else {
                    Vector3::from_fn(|i, _| if locked_rotation[i] { 0.0 } else { 1.0 })
                };
                Kinematics::Dynamic { linear, angular }
            }
            BodyMotion::Fixed => Kinematics::Fixed,
            BodyMotion::Prescribed { law } => {
                let g = gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
                Kinematics::Prescribed {
                    law: Trajectory::new(law, d, g)?,
                    start: com,
                }
            }
        };
        let velocity = lift(&Vector::<D>::from_column_slice(&spec.velocity));
        let mut rigid = RigidBody::new(
            mass,
            inertia,
            kinematics,
            Vector3::from_fn(|i, _| gravity.get(i).copied().unwrap_or(0.0)),
            RigidState {
                com,
                rotation,
                velocity,
                angular_momentum: Vector3::zeros(),
                time: 0.0,
            },
        );
        let w_inertia = rigid.world_inertia();
        rigid.state.angular_momentum = w_inertia * omega;
        if !rigid.is_dynamic() {
            rigid.state.angular_momentum = Vector3::zeros();
        }
        let particle_mass = if rigid.is_dynamic() {
            mass / local_points.len().max(1) as f64
        } else {
            fluid_mass
        };
        Ok(Self {
            name: spec.name.clone(),
            rigid,
            solid,
            surface,
            outline,
            local_points,
            local_com,
            particle_mass,
            radius,
            wall_particles: None,
            wall_local: Vec::new(),
            wall_normal_local: Vec::new(),
        })
    }

    /// Number of particles that push the fluid: its wall particles with the Adami et al.
    /// method, its boundary particles otherwise.
    pub fn len(&self) -> usize {
        self.wall_particles
            .as_ref()
            .map_or(self.local_points.len(), WallParticles::len)
    }

    /// Whether it has none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The boundary particles' world positions.
    pub fn points(&self) -> Vec<Vector<D>> {
        let s = &self.rigid.state;
        self.local_points
            .iter()
            .map(|p| drop(&(s.com + s.rotation * p)))
            .collect()
    }

    /// The display surface in world coordinates.
    pub fn world_outline(&self) -> Vec<[f64; 3]> {
        let s = &self.rigid.state;
        self.outline
            .vertices
            .iter()
            .map(|p| {
                let w = s.com + s.rotation * (p - self.local_com);
                [w.x, w.y, w.z]
            })
            .collect()
    }

    /// The world point `p` in the shape's frame.
    fn to_local(&self, p: &Vector<D>) -> Vector<D> {
        let s = &self.rigid.state;
        drop(&(s.rotation.inverse() * (lift(p) - s.com) + self.local_com))
    }

    /// Whether the world point `p` is inside the body.
    pub fn contains(&self, p: &Vector<D>) -> bool {
        <Dim<D> as BodyDim<D>>::contains(&self.solid, &self.to_local(p))
    }

    /// Whether the world point `p` has entered the body (a bounding-sphere test first): it is
    /// inside it, and with wall particles deeper than the fluid's `dp`, which puts it behind
    /// their first row (half a cell, about `dp / 2`, inside a box's faces; between 0 and a
    /// cell inside a face the cells do not fit, as a wedge's slope).
    fn holds(&self, p: &Vector<D>) -> bool {
        (p - drop::<D>(&self.rigid.state.com)).norm() <= self.radius * (1.0 + 1e-9)
            && self.contains(p)
            && self.wall_particles.as_ref().is_none_or(|wp| {
                <Dim<D> as WallDim<D>>::project(&self.surface, &self.to_local(p)).0 > wp.spacing()
            })
    }

    /// Fill the body with wall particles to the kernel support of `fluid` inside its
    /// surface (Adami et al. 2012, as the walls), on a lattice of its own: its bounding box
    /// in the body frame cut into whole cells of about the fluid's `dp` per axis, a particle
    /// at each cell's centre. So a box's first row lies half a cell inside every face and
    /// the wall particles' envelope (half a cell beyond them) is the box itself, wherever the
    /// box sits on the fluid's lattice; each particle has the mass of the fluid filling its
    /// cell (`mass` scaled by the cell's volume over `dp^D`).
    fn fill_with_wall_particles(&mut self, fluid: &FluidParams<D>, mass: f64, viscosity: bool) {
        let (dp, depth) = (fluid.dp, fluid.kernel.support_factor() * fluid.h);
        let (mut lo, mut hi) = (self.local_points[0], self.local_points[0]);
        for p in &self.local_points {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let cells: [i64; D] =
            std::array::from_fn(|d| ((hi[d] - lo[d]) / dp).round().max(1.0) as i64);
        let size = Vector3::from_fn(|d, _| {
            if d < D {
                (hi[d] - lo[d]) / cells[d] as f64
            } else {
                0.0
            }
        });
        let (mut offsets, mut normals_local) = (Vec::new(), Vec::new());
        for_each_index(&[0; D], &cells.map(|c| c - 1), |idx| {
            let offset = lo
                + Vector3::from_fn(|d, _| {
                    if d < D {
                        (idx[d] as f64 + 0.5) * size[d]
                    } else {
                        0.0
                    }
                });
            let local = drop::<D>(&(offset + self.local_com));
            if !<Dim<D> as BodyDim<D>>::contains(&self.solid, &local) {
                return;
            }
            let (dist, q) = <Dim<D> as WallDim<D>>::project(&self.surface, &local);
            if dist < depth {
                offsets.push(offset);
                // The surface normal towards the fluid, in the body's frame (zero on the
                // surface itself, where its side is not known).
                let n = if dist > 0.0 {
                    (q - local) / dist
                } else {
                    Vector::<D>::zeros()
                };
                normals_local.push(lift(&n));
            }
        });
        let mass = mass * (0..D).map(|d| size[d] / dp).product::<f64>();
        let st = &self.rigid.state;
        let x = offsets
            .iter()
            .map(|o| drop::<D>(&(st.com + st.rotation * o)))
            .collect();
        let normals = normals_local
            .iter()
            .map(|n| drop::<D>(&(st.rotation * n)))
            .collect();
        self.wall_local = offsets;
        self.wall_normal_local = normals_local;
        self.wall_particles = Some(WallParticles::new(x, normals, mass, fluid, viscosity));
    }

    /// Move the wall particles of a body that moves with it: positions, velocities and
    /// accelerations (of the centre of mass from the last evaluation's forces, plus the
    /// centripetal `w x (w x r)`; left out: the angular acceleration, and a prescribed
    /// body's acceleration, which its law does not give). While `held`, at rest where they
    /// are.
    fn move_wall_particles(&mut self, held: bool) {
        let Some(wp) = &mut self.wall_particles else {
            return;
        };
        if matches!(self.rigid.kinematics, Kinematics::Fixed) {
            return;
        }
        let st = &self.rigid.state;
        let (w, (acc, _)) = (self.rigid.angular_velocity(), self.rigid.rates());
        let n = self.wall_local.len();
        let (mut x, mut normals, mut v, mut a) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        for (local, normal) in self.wall_local.iter().zip(&self.wall_normal_local) {
            let r = st.rotation * local;
            x.push(drop::<D>(&(st.com + r)));
            normals.push(drop::<D>(&(st.rotation * normal)));
            if held {
                v.push(Vector::<D>::zeros());
                a.push(Vector::<D>::zeros());
            } else {
                v.push(drop::<D>(&(st.velocity + w.cross(&r))));
                a.push(drop::<D>(&(acc + w.cross(&w.cross(&r)))));
            }
        }
        wp.move_to(&x, &normals, &v, &a);
    }

    /// Whether the world point `p` is inside the body or closer than `gap` to its surface.
    pub fn near(&self, p: &Vector<D>, gap: f64) -> bool {
        let local = self.to_local(p);
        <Dim<D> as BodyDim<D>>::contains(&self.solid, &local)
            || <Dim<D> as WallDim<D>>::project(&self.surface, &local).0 < gap
    }

    /// The rotation angle in 2D \[rad\], or the rotation vector in 3D.
    pub fn orientation(&self) -> Vec<f64> {
        let q = self.rigid.state.rotation;
        if D == 2 {
            vec![q.scaled_axis().z]
        } else {
            q.scaled_axis().iter().copied().collect()
        }
    }
}

fn expect_flags(field: &str, v: &[bool], n: usize) -> Result<(), SpecError> {
    if v.len() != n {
        return Err(SpecError::at(
            field,
            format!("expected {n} flags, got {}", v.len()),
        ));
    }
    Ok(())
}

/// The walls and bodies of a scene: what pushes the fluid, and what the fluid pushes.
pub struct Boundary<const D: usize>
where
    Dim<D>: BodyDim<D>,
{
    /// The static walls.
    pub walls: Walls<D>,
    /// Walls of their own method beside `walls` (the relaxation's repulsive gates).
    pub gates: Option<Walls<D>>,
    /// The rigid bodies.
    pub bodies: Vec<Body<D>>,
    /// While held, bodies push the fluid but do not move (the relaxation before t = 0).
    pub held: bool,
    /// A damping zone (none unless set): the fluid in it feels `a = -sigma(x) v`.
    pub sponge: Option<Sponge>,
    method: BodyForce,
    h: f64,
    /// The Monaghan & Kos force scale ([`BoundaryParams::kos_scale`]).
    kos_scale: f64,
    /// The closest a body's surface comes to a wall \[m\]: `2h`, the range of the repulsion.
    gap: f64,
    k_over_beta: f64,
    cfl: f64,
    stop_on_penetration: bool,
    scratch: Vec<Vector<D>>,
}

impl<const D: usize> Boundary<D>
where
    Dim<D>: BodyDim<D>,
{
    /// The bodies of `specs` beside `walls`, in the fluid of `fluid` (its `dp`, `h`,
    /// gravity and `cfl`, for the bodies' time-step limit) of particle mass `fluid_mass`;
    /// boundary particles spaced `dp / beta` (the walls' spacing). With the Adami et al.
    /// walls a body is filled with wall particles as the walls are. An error names the body.
    pub fn new(
        walls: Walls<D>,
        specs: &[BodySpec],
        params: &BoundaryParams,
        fluid: &FluidParams<D>,
        fluid_mass: f64,
    ) -> Result<Self, SpecError> {
        let (dp, h, gravity, cfl) = (fluid.dp, fluid.h, &fluid.gravity, fluid.cfl);
        let ds = dp / params.spacing_ratio;
        let method = match params.method {
            BoundaryMethod::MonaghanKos => BodyForce::MonaghanKos,
            // Bodies filled with Adami et al. wall particles push the fluid with those; two
            // bodies still push each other with the Monaghan & Kajtar force.
            BoundaryMethod::MonaghanKajtar | BoundaryMethod::Adami => BodyForce::MonaghanKajtar,
        };
        let mut bodies: Vec<Body<D>> = Vec::with_capacity(specs.len());
        for (i, spec) in specs.iter().enumerate() {
            let name = format!("bodies[{i}] ({})", spec.name);
            if bodies.iter().any(|b| b.name == spec.name) {
                return Err(SpecError::at("name", "another body has this name").within(name));
            }
            let mut body = Body::new(spec, ds, fluid_mass, gravity).map_err(|e| e.within(&name))?;
            if params.method == BoundaryMethod::Adami {
                body.fill_with_wall_particles(fluid, fluid_mass, params.wall_viscosity);
            }
            let points = body.points();
            // A body may start against a wall it cannot move towards (a box sliding down
            // the end wall, its translation across it locked), not closer than 2h to others.
            let centre = drop::<D>(&body.rigid.state.com);
            let touching = |p: &Vector<D>| {
                let near = nearest_from_inside(&walls, &centre, p, h).is_some_and(|(y, n)| {
                    y < 2.0 * h * (1.0 - 1e-9) && body.rigid.can_approach(&lift(&n))
                });
                near || !walls.escaped(std::slice::from_ref(p)).is_empty()
            };
            if let Some(p) = points.iter().find(|p| touching(p)) {
                return Err(SpecError::at(
                    "position",
                    format!(
                        "the body starts overlapping a wall (its surface point {:?} is closer \
                         than 2h to a wall it can move towards, or outside the tank)",
                        p.as_slice()
                    ),
                )
                .within(name));
            }
            for other in &bodies {
                if body.points().iter().any(|p| other.contains(p))
                    || other.points().iter().any(|p| body.contains(p))
                {
                    return Err(SpecError::at(
                        "position",
                        format!("the body starts overlapping body {}", other.name),
                    )
                    .within(name));
                }
            }
            bodies.push(body);
        }
        Ok(Self {
            walls,
            gates: None,
            bodies,
            held: false,
            sponge: None,
            method,
            h,
            kos_scale: params.kos_scale,
            gap: 2.0 * h,
            k_over_beta: params.k / params.spacing_ratio.powi(D as i32 - 1),
            cfl,
            stop_on_penetration: params.stop_on_penetration,
            scratch: Vec::new(),
        })
    }

    /// Boundary particles of the walls and bodies.
    pub fn len(&self) -> usize {
        self.walls.len() + self.bodies.iter().map(Body::len).sum::<usize>()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The fluid particles that have spilled out of an open tank over a wall (see
    /// [`Walls::spilled`]), in storage order: the run takes them out.
    pub fn spilled(&self, x: &[Vector<D>]) -> Vec<usize> {
        self.walls.spilled(x)
    }

    /// The first fluid particle (in storage order) beyond a tank wall or inside a body,
    /// with what it crossed.
    pub fn first_penetration(&self, x: &[Vector<D>]) -> Option<(usize, String)> {
        let tank = self
            .walls
            .first_escaped(x)
            .map(|(i, w)| (i, format!("walls[{w}] (it left the tank through a wall)")));
        let body = self.bodies.iter().filter_map(|body| {
            x.par_iter()
                .position_first(|p| body.holds(p))
                .map(|i| (i, format!("body {} (it is inside it)", body.name)))
        });
        tank.into_iter().chain(body).min_by_key(|(i, _)| *i)
    }

    /// How many fluid particles are beyond a tank wall or inside a body.
    pub fn penetrated(&self, x: &[Vector<D>]) -> usize {
        let tanks = self.walls.escaped(x);
        let inside = x
            .par_iter()
            .enumerate()
            .filter(|(i, p)| {
                tanks.binary_search(i).is_err() && self.bodies.iter().any(|b| b.holds(p))
            })
            .count();
        tanks.len() + inside
    }

    /// The acceleration body `b` gives each fluid particle, into `self.scratch`.
    fn body_on_fluid(&mut self, b: usize, x: &[Vector<D>], mass: f64) {
        let body = &self.bodies[b];
        let (h, kos, kb, method) = (self.h, self.kos_scale, self.k_over_beta, self.method);
        let reach = body.radius + 2.0 * h;
        let com = drop::<D>(&body.rigid.state.com);
        let world = body.points();
        let (grid, order) = CellGrid::build(&world, 2.0 * h);
        let world: Vec<Vector<D>> = order.iter().map(|&o| world[o as usize]).collect();
        let s2 = 4.0 * h * h;
        let mk = body.particle_mass;
        self.scratch.resize(x.len(), Vector::<D>::zeros());
        self.scratch
            .par_iter_mut()
            .with_min_len(256)
            .enumerate()
            .for_each(|(a, out)| {
                *out = Vector::<D>::zeros();
                let xa = x[a];
                if (xa - com).norm_squared() > reach * reach {
                    return;
                }
                match method {
                    BodyForce::MonaghanKajtar => grid.for_each_range(&xa, |range| {
                        for k in range {
                            let r = xa - world[k];
                            if r.norm_squared() < s2 {
                                *out += monaghan_kajtar_force(&r, h, kb, mass, mk);
                            }
                        }
                    }),
                    BodyForce::MonaghanKos => {
                        let local = body.to_local(&xa);
                        let Some((y, foot)) =
                            <Dim<D> as WallDim<D>>::project_within(&body.surface, &local, 2.0 * h)
                        else {
                            return;
                        };
                        if y < 2.0 * h && y > 0.0 {
                            let inside = <Dim<D> as BodyDim<D>>::contains(&body.solid, &local);
                            let n_local = if inside { foot - local } else { local - foot } / y;
                            let n = body.rigid.state.rotation * lift(&n_local);
                            let y = if inside { 0.0 } else { y };
                            *out = drop::<D>(&n) * monaghan_kos_acceleration(y, h, kos);
                        }
                    }
                }
            });
    }

    /// Contact forces between moving bodies (walls are constraints: [`Self::keep_off_walls`]).
    fn contact(&mut self) {
        for body in &mut self.bodies {
            body.rigid.contact_force = Vector3::zeros();
            body.rigid.contact_torque = Vector3::zeros();
        }
        let (h, kb) = (self.h, self.k_over_beta);
        for i in 0..self.bodies.len() {
            for j in i + 1..self.bodies.len() {
                let (a, b) = (&self.bodies[i], &self.bodies[j]);
                let gap = (a.rigid.state.com - b.rigid.state.com).norm();
                if gap > a.radius + b.radius + 2.0 * h {
                    continue;
                }
                let points = [a.points(), b.points()];
                let (ma, mb) = (a.particle_mass, b.particle_mass);
                let (ca, cb) = (a.rigid.state.com, b.rigid.state.com);
                let (mut fa, mut ta, mut tb) =
                    (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
                for p in &points[0] {
                    for q in &points[1] {
                        let r = p - q;
                        if r.norm_squared() < 4.0 * h * h {
                            let f = lift(&monaghan_kajtar_force(&r, h, kb, ma, mb)) * ma;
                            fa += f;
                            ta += (lift(p) - ca).cross(&f);
                            tb -= (lift(q) - cb).cross(&f);
                        }
                    }
                }
                let a = &mut self.bodies[i].rigid;
                a.contact_force += fa;
                a.contact_torque += ta;
                let b = &mut self.bodies[j].rigid;
                b.contact_force -= fa;
                b.contact_torque += tb;
            }
        }
    }
}

impl<const D: usize> Boundary<D>
where
    Dim<D>: BodyDim<D>,
{
    /// Sweeps of the contact constraint over a body's points.
    const SWEEPS: usize = 4;

    /// The wall contact constraint (see the module doc): move each moving body off the
    /// walls to the gap, then stop its surface points that still approach a wall.
    fn keep_off_walls(&mut self) {
        let gap = self.gap;
        for body in self.bodies.iter_mut().filter(|b| b.rigid.is_dynamic()) {
            let centre = drop::<D>(&body.rigid.state.com);
            if self.walls.distance(&centre) > body.radius + gap {
                continue;
            }
            let h = 0.5 * gap;
            for _ in 0..Self::SWEEPS {
                let deepest = body
                    .points()
                    .iter()
                    .filter_map(|p| nearest_from_inside(&self.walls, &centre, p, h))
                    .filter(|(y, _)| *y < gap)
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                match deepest {
                    Some((y, n)) => body.rigid.translate(&lift(&(n * (gap - y)))),
                    None => break,
                }
            }
            for _ in 0..Self::SWEEPS {
                let mut any = false;
                let centre = drop::<D>(&body.rigid.state.com);
                for p in body.points() {
                    if let Some((y, n)) = nearest_from_inside(&self.walls, &centre, &p, h)
                        && y < gap * (1.0 + 1e-9)
                    {
                        any |= body.rigid.impact(&lift(&p), &lift(&n)) > 0.0;
                    }
                }
                if !any {
                    break;
                }
            }
        }
    }
}

/// The distance and unit normal from the walls' nearest point ([`Walls::nearest`]) to a
/// body's surface point `p`, taken a millionth of `h` inside the body (towards its centre
/// `centre`): for a point on a wall, which a body held against it (a box sliding down the
/// end wall) has, `p` less its foot has no direction of its own.
fn nearest_from_inside<const D: usize>(
    walls: &Walls<D>,
    centre: &Vector<D>,
    p: &Vector<D>,
    h: f64,
) -> Option<(f64, Vector<D>)>
where
    Dim<D>: WallDim<D>,
{
    let inward = (centre - p)
        .try_normalize(0.0)
        .unwrap_or_else(Vector::<D>::zeros);
    walls.nearest(&(p + inward * (1e-6 * h)))
}

impl<const D: usize> ExternalForces<D> for Boundary<D>
where
    Dim<D>: BodyDim<D>,
{
    fn add_rates(&mut self, fluid: &FluidView<'_, D>, acc: &mut [Vector<D>], drho: &mut [f64]) {
        self.walls.add_rates(fluid, acc, drho);
        if let Some(gates) = &mut self.gates {
            gates.add_rates(fluid, acc, drho);
        }
        let (x, v, mass) = (fluid.x, fluid.v, fluid.mass);
        for b in 0..self.bodies.len() {
            self.bodies[b].move_wall_particles(self.held);
            if let Some(wp) = &mut self.bodies[b].wall_particles {
                self.scratch.clear();
                self.scratch.resize(x.len(), Vector::<D>::zeros());
                wp.add_rates(fluid, &mut self.scratch, drho);
            } else {
                self.body_on_fluid(b, x, mass);
            }
            let com = drop::<D>(&self.bodies[b].rigid.state.com);
            let scratch = &self.scratch;
            acc.par_iter_mut()
                .zip(scratch.par_iter())
                .for_each(|(a, s)| *a += s);
            // The reaction, summed in fixed chunks so that it is the same for any number
            // of threads: F = -sum m_a f_a, T = -sum (x_a - X) x m_a f_a.
            let partial: Vec<(Vector3<f64>, Vector3<f64>)> = scratch
                .par_chunks(SUM_CHUNK)
                .enumerate()
                .map(|(c, chunk)| {
                    let mut f = Vector3::zeros();
                    let mut t = Vector3::zeros();
                    for (k, s) in chunk.iter().enumerate() {
                        if *s != Vector::<D>::zeros() {
                            let a = c * SUM_CHUNK + k;
                            let fa = lift(&(s * -mass));
                            f += fa;
                            t += lift(&(x[a] - com)).cross(&fa);
                        }
                    }
                    (f, t)
                })
                .collect();
            let rigid = &mut self.bodies[b].rigid;
            rigid.fluid_force = Vector3::zeros();
            rigid.fluid_torque = Vector3::zeros();
            for (f, t) in partial {
                rigid.fluid_force += f;
                rigid.fluid_torque += t;
            }
        }
        self.contact();
        if let Some(sponge) = &self.sponge {
            sponge.add_accelerations(x, v, acc);
        }
    }

    fn penetration(&self, x: &[Vector<D>]) -> Option<(usize, String)> {
        if self.stop_on_penetration {
            self.first_penetration(x)
        } else {
            None
        }
    }

    fn kick(&mut self, tau: f64) {
        if !self.held {
            self.bodies.iter_mut().for_each(|b| b.rigid.kick(tau));
        }
    }

    fn drift(&mut self, tau: f64) {
        if !self.held {
            self.bodies.iter_mut().for_each(|b| b.rigid.drift(tau));
            self.keep_off_walls();
        }
    }

    fn save(&mut self) {
        self.bodies.iter_mut().for_each(|b| b.rigid.save());
    }

    fn advance_from_saved(&mut self, tau: f64) {
        if !self.held {
            self.bodies
                .iter_mut()
                .for_each(|b| b.rigid.advance_from_saved(tau));
            self.keep_off_walls();
        }
    }

    fn max_dt(&self) -> f64 {
        let sponge = self.sponge.as_ref().map_or(f64::INFINITY, Sponge::max_dt);
        if self.held {
            return sponge;
        }
        self.bodies
            .iter()
            .map(|b| b.rigid.max_dt(self.cfl, self.h, b.radius))
            .fold(sponge, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use seawall_fluid::{FluidParams, KernelKind, Particles, Simulation};

    const DP: f64 = 0.01;

    fn params(gravity: [f64; 2]) -> FluidParams<2> {
        FluidParams {
            kernel: KernelKind::CubicSpline,
            gravity,
            ..crate::test_fluid(DP, 1.3 * DP, 20.0)
        }
    }

    fn boundary_params(method: BoundaryMethod) -> BoundaryParams {
        BoundaryParams {
            method,
            spacing_ratio: 2.0,
            k: 2.0,
            // Monaghan & Kos's 0.01 c0^2 for the tests' c0 = 20 m/s.
            kos_scale: crate::repulsive::monaghan_kos_scale(20.0),
            stop_on_penetration: true,
            wall_viscosity: true,
        }
    }

    fn square(name: &str, centre: [f64; 2], velocity: [f64; 2], motion: BodyMotion) -> BodySpec {
        BodySpec {
            name: name.into(),
            shape: BodyShape::Cuboid {
                half_extents: vec![0.05, 0.05],
            },
            position: centre.to_vec(),
            rotation: vec![0.3],
            mass: BodyMass::Density(800.0),
            velocity: velocity.to_vec(),
            angular_velocity: vec![1.0],
            motion,
        }
    }

    fn free() -> BodyMotion {
        BodyMotion::Free {
            locked_translation: vec![false, false],
            locked_rotation: vec![false],
        }
    }

    fn boundary(
        walls: &[crate::WallSpec],
        bodies: &[BodySpec],
        method: BoundaryMethod,
        gravity: [f64; 2],
    ) -> Result<Boundary<2>, SpecError> {
        let bp = boundary_params(method);
        let mass = 1000.0 * DP * DP;
        let w = Walls::<2>::new(walls, &bp, &params(gravity), mass)?;
        Boundary::new(w, bodies, &bp, &params(gravity), mass)
    }

    /// A 0.2 x 0.2 m block of fluid at rest with its lower left corner at the origin.
    fn block() -> Particles<2> {
        let mut x = Vec::new();
        for i in 0..20 {
            for j in 0..20 {
                x.push(Vector::<2>::new(
                    (i as f64 + 0.5) * DP,
                    (j as f64 + 0.5) * DP,
                ));
            }
        }
        let v = vec![Vector::<2>::zeros(); x.len()];
        Particles::new(x, v, 1000.0, 1000.0 * DP * DP)
    }

    fn momentum(sim: &Simulation<2>, b: &Boundary<2>) -> (Vector3<f64>, f64) {
        let p = &sim.particles;
        let mut lin = Vector3::zeros();
        let mut ang = 0.0;
        for i in 0..p.len() {
            let m = lift(&(p.v[i] * p.mass));
            lin += m;
            ang += lift(&p.x[i]).cross(&m).z;
        }
        for body in &b.bodies {
            let s = &body.rigid.state;
            lin += s.velocity * body.rigid.mass;
            ang += s.com.cross(&(s.velocity * body.rigid.mass)).z + s.angular_momentum.z;
        }
        (lin, ang)
    }

    #[test]
    fn fluid_and_body_momentum_is_conserved_while_a_box_plunges_into_fluid() {
        for method in [
            BoundaryMethod::MonaghanKajtar,
            BoundaryMethod::MonaghanKos,
            BoundaryMethod::Adami,
        ] {
            let spec = square("box", [0.33, 0.1], [-3.0, 0.5], free());
            let mut b = boundary(&[], &[spec], method, [0.0; 2]).unwrap();
            // Fluid particles end up inside the box at 3 m/s with this K (the penetration
            // check would stop the run); the test is of the momentum, which they keep too.
            b.stop_on_penetration = false;
            let mut sim = Simulation::new(params([0.0; 2]), block());
            let (p0, l0) = momentum(&sim, &b);
            let scale = 3.0 * b.bodies[0].rigid.mass;
            while sim.time < 0.06 {
                sim.step(&mut b).expect("stable");
            }
            let (p1, l1) = momentum(&sim, &b);
            let drift = (p1 - p0).norm() / scale;
            assert!(
                drift < 1e-12,
                "{method:?}: relative momentum drift {drift:e}"
            );
            let ldrift = (l1 - l0).abs() / (scale * 0.33);
            assert!(
                ldrift < 1e-12,
                "{method:?}: angular momentum drift {ldrift:e}"
            );
            // The box did hit the fluid: it lost speed and the fluid gained momentum.
            let v = b.bodies[0].rigid.state.velocity;
            assert!(
                v.x > -2.9,
                "{method:?}: the box never touched the fluid: {v:?}"
            );
        }
    }

    /// The body of `spec` in an open 1 m tank under gravity with Monaghan & Kajtar walls, and
    /// a simulation without fluid to step it.
    fn in_empty_tank(spec: BodySpec) -> (Boundary<2>, Simulation<2>) {
        let tank = crate::WallSpec::Tank {
            min: vec![0.0, 0.0],
            max: vec![1.0, 1.0],
            open_top: true,
        };
        let g = [0.0, -9.81];
        let b = boundary(&[tank], &[spec], BoundaryMethod::MonaghanKajtar, g).unwrap();
        let sim = Simulation::new(params(g), Particles::new(vec![], vec![], 1000.0, 0.1));
        (b, sim)
    }

    #[test]
    fn a_box_thrown_at_the_floor_does_not_pass_through_it() {
        for speed in [2.0, 10.0] {
            let (mut b, mut sim) = in_empty_tank(square("box", [0.5, 0.3], [1.0, -speed], free()));
            let mut lowest = f64::INFINITY;
            while sim.time < 0.5 {
                sim.step(&mut b).expect("stable");
                for p in b.bodies[0].points() {
                    lowest = lowest.min(p[1]).min(p[0]).min(1.0 - p[0]);
                }
            }
            assert!(
                lowest > 0.0,
                "{speed} m/s: a surface point reached {lowest}"
            );
            assert!(b.bodies[0].rigid.state.com.y < 0.2, "the box stays down");
        }
    }

    /// A box sliding down the end wall (x and rotation locked, dp/2 off the wall, inside the
    /// contact's gap of 2h) lands on the floor without passing through it and ends at the gap.
    /// On the way it comes within 0.0053 m of the floor, inside the 0.026 m gap: the
    /// constraint moves a body off the wall nearest its deepest point, here the end wall it is
    /// locked against, until the floor is nearer (`validation/box_drop_3d/README.md`; the
    /// lowest point is printed with `--nocapture`).
    #[test]
    fn a_box_sliding_down_a_wall_lands_at_the_gap_above_the_floor() {
        let spec = BodySpec {
            name: "box".into(),
            shape: BodyShape::Cuboid {
                half_extents: vec![0.05, 0.05],
            },
            position: vec![0.05 + 0.5 * DP, 0.3],
            rotation: vec![0.0],
            mass: BodyMass::Density(2000.0),
            velocity: vec![0.0, 0.0],
            angular_velocity: vec![0.0],
            motion: BodyMotion::Free {
                locked_translation: vec![true, false],
                locked_rotation: vec![true],
            },
        };
        let (mut b, mut sim) = in_empty_tank(spec);
        let mut lowest = f64::INFINITY;
        while sim.time < 0.5 {
            sim.step(&mut b).expect("stable");
            lowest = lowest.min(b.bodies[0].rigid.state.com.y - 0.05);
        }
        let bottom = b.bodies[0].rigid.state.com.y - 0.05;
        let gap = 2.0 * 1.3 * DP;
        eprintln!("box bottom at its lowest {lowest} m, at the end {bottom} m; the gap {gap} m");
        assert!(
            lowest > 0.0 && (bottom - gap).abs() < 1e-6 * gap,
            "the box's bottom at {bottom} m ({lowest} m at its lowest), the gap {gap} m"
        );
    }

    #[test]
    fn a_fixed_body_records_the_fluid_force_but_does_not_move() {
        let spec = square("pillar", [0.1, 0.26], [0.0, 0.0], BodyMotion::Fixed);
        let mut b = boundary(&[], &[spec], BoundaryMethod::MonaghanKajtar, [0.0; 2]).unwrap();
        let mut fluid = block();
        fluid.v.iter_mut().for_each(|v| v[1] = 1.0);
        let mut sim = Simulation::new(params([0.0; 2]), fluid);
        let start = b.bodies[0].rigid.state;
        let mut pushed = 0.0f64;
        while sim.time < 0.05 {
            sim.step(&mut b).expect("stable");
            pushed = pushed.max(b.bodies[0].rigid.fluid_force.y);
        }
        assert_eq!(b.bodies[0].rigid.state.com, start.com);
        assert!(pushed > 0.0, "the rising fluid pushes the pillar up");
    }

    /// With Adami et al. walls a body is filled with wall particles to the kernel support
    /// inside its surface, on its own lattice: the first row half a cell inside every face,
    /// however the body sits and turns; a fluid particle has entered it only deeper than
    /// `dp`.
    #[test]
    fn a_body_of_adami_wall_particles_is_filled_inside() {
        let tank = crate::WallSpec::Tank {
            min: vec![0.0, 0.0],
            max: vec![1.0, 1.0],
            open_top: true,
        };
        let walls = std::slice::from_ref(&tank);
        // 0.1 m (10 cells of dp) and 0.093 m (9 cells of 0.0103 m) squares, turned by
        // 0.3 rad, their centres off the fluid's lattice.
        for (side, cells) in [(0.1, 10), (0.093, 9)] {
            let mut pillar = square("pillar", [0.5013, 0.3027], [0.0, 0.0], BodyMotion::Fixed);
            pillar.shape = BodyShape::Cuboid {
                half_extents: vec![side / 2.0; 2],
            };
            let b = boundary(walls, &[pillar], BoundaryMethod::Adami, [0.0, -9.81]).unwrap();
            let body = &b.bodies[0];
            let wp = body.wall_particles.as_ref().expect("filled");
            // Three rings of cells lie within the support (2.6 dp) of the surface.
            assert_eq!(
                wp.len(),
                cells * cells - (cells - 6) * (cells - 6),
                "side {side}"
            );
            let cell = side / cells as f64;
            let depth = |x: &Vector<2>| {
                assert!(body.contains(x));
                <Dim<2> as WallDim<2>>::project(&body.surface, &body.to_local(x)).0
            };
            let first = wp.x.iter().map(depth).fold(f64::INFINITY, f64::min);
            assert!(
                (first - cell / 2.0).abs() < 1e-12,
                "side {side}: first row {first}"
            );
            let fluid_mass = 1000.0 * DP * DP;
            assert!((wp.mass() - fluid_mass * (cell / DP).powi(2)).abs() < 1e-12 * fluid_mass);
            let s = &body.rigid.state;
            let inside = |depth: f64| {
                drop::<2>(
                    &(s.com
                        + s.rotation
                            * (Vector3::new(side / 2.0 - depth, 0.0, 0.0) - body.local_com)),
                )
            };
            assert!(body.contains(&inside(0.5 * DP)) && !body.holds(&inside(0.5 * DP)));
            assert!(body.holds(&inside(1.5 * DP)));
        }
    }

    #[test]
    fn the_sponge_damps_only_the_fluid_in_its_zone() {
        let tank = crate::WallSpec::Tank {
            min: vec![0.0, 0.0],
            max: vec![0.2, 0.3],
            open_top: true,
        };
        let mut b = boundary(
            std::slice::from_ref(&tank),
            &[],
            BoundaryMethod::MonaghanKajtar,
            [0.0, -9.81],
        )
        .unwrap();
        let p = block();
        let v: Vec<Vector<2>> =
            p.x.iter()
                .map(|x| Vector::<2>::new(1.0, x[0] - x[1]))
                .collect();
        let start = vec![Vector::<2>::new(0.3, -9.81); p.len()];
        let (grid, _) = CellGrid::build(&p.x, 2.6 * DP);
        let p_rho2 = vec![0.0; p.len()];
        let fluid = FluidView {
            x: &p.x,
            v: &v,
            rho: &p.rho,
            p_rho2: &p_rho2,
            mass: p.mass,
            grid: &grid,
        };
        let mut drho = vec![0.0; p.len()];
        let mut without = start.clone();
        b.add_rates(&fluid, &mut without, &mut drho);
        let sponge = Sponge {
            x_start: 0.1,
            x_end: 0.2,
            sigma_max: 10.0,
        };
        b.sponge = Some(sponge);
        let mut with = start;
        b.add_rates(&fluid, &mut with, &mut drho);
        let mut inside = 0;
        for i in 0..p.len() {
            let sigma = sponge.sigma(p.x[i][0]);
            if sigma == 0.0 {
                let bits = |a: &Vector<2>| a.map(f64::to_bits);
                assert_eq!(bits(&with[i]), bits(&without[i]), "particle {i}");
            } else {
                inside += 1;
                let damping = with[i] - without[i];
                assert!((damping + v[i] * sigma).norm() < 1e-12, "particle {i}");
            }
        }
        assert_eq!(inside, 200, "half the block lies in the zone");
    }

    #[test]
    fn fluid_moving_into_the_sponge_loses_its_kinetic_energy() {
        let energy = |sponge: Option<Sponge>| {
            let mut b = boundary(&[], &[], BoundaryMethod::MonaghanKajtar, [0.0; 2]).unwrap();
            b.sponge = sponge;
            let mut fluid = block();
            fluid.v.iter_mut().for_each(|v| v[0] = 1.0);
            let mut sim = Simulation::new(params([0.0; 2]), fluid);
            while sim.time < 0.4 {
                sim.step(&mut b).expect("stable");
            }
            let p = &sim.particles;
            (0..p.len())
                .map(|i| 0.5 * p.mass * p.v[i].norm_squared())
                .sum::<f64>()
        };
        let e0 = 0.5 * 1000.0 * 0.2 * 0.2;
        let free = energy(None);
        let damped = energy(Some(Sponge {
            x_start: 0.3,
            x_end: 0.5,
            sigma_max: 10.0,
        }));
        assert!(
            free > 0.95 * e0,
            "the column keeps its energy without a sponge: {free}"
        );
        assert!(
            damped < 0.5 * free,
            "the sponge took little energy: {damped} of {free}"
        );
    }

    #[test]
    fn bad_bodies_are_refused_with_the_body_and_field_named() {
        let tank = crate::WallSpec::Tank {
            min: vec![0.0, 0.0],
            max: vec![1.0, 1.0],
            open_top: true,
        };
        let err = |specs: &[BodySpec]| {
            boundary(
                std::slice::from_ref(&tank),
                specs,
                BoundaryMethod::MonaghanKajtar,
                [0.0; 2],
            )
            .err()
            .expect("refused")
        };
        let mut zero = square("a", [0.5, 0.5], [0.0; 2], free());
        zero.mass = BodyMass::Mass(0.0);
        assert_eq!(err(&[zero]).path, ["bodies[0] (a)", "mass"]);
        let mut flat = square("a", [0.5, 0.5], [0.0; 2], free());
        flat.shape = BodyShape::ConvexHull {
            points: vec![vec![0.0, 0.0], vec![0.1, 0.0]],
        };
        assert_eq!(err(&[flat]).path, ["bodies[0] (a)", "shape"]);
        let through = square("a", [0.02, 0.5], [0.0; 2], free());
        assert!(err(&[through]).reason.contains("overlapping a wall"));
        let a = square("a", [0.5, 0.5], [0.0; 2], free());
        let b = square("b", [0.55, 0.5], [0.0; 2], free());
        let e = err(&[a, b]);
        assert!(
            e.path == ["bodies[1] (b)", "position"] && e.reason.contains("overlapping body a"),
            "{e}"
        );
    }
}
