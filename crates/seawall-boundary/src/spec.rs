//! Plain descriptions of walls, as a case states them.

/// A static wall, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub enum WallSpec {
    /// A rectangular (2D) or box (3D) tank: the floor and the side walls of the box
    /// `[min, max]`, and the lid unless `open_top`. `min` and `max` have `D` entries.
    Tank {
        /// Lower corner.
        min: Vec<f64>,
        /// Upper corner.
        max: Vec<f64>,
        /// Leave out the top face.
        open_top: bool,
    },
    /// An open 2D polyline through the given points.
    Polyline {
        /// Vertices, in order.
        points: Vec<[f64; 2]>,
    },
    /// A 3D triangle mesh.
    TriMesh {
        /// Vertex positions.
        vertices: Vec<[f64; 3]>,
        /// Vertex indices of each triangle.
        triangles: Vec<[u32; 3]>,
    },
}

/// How walls push the fluid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundaryMethod {
    /// Boundary particles on the wall, Monaghan & Kajtar (2009).
    MonaghanKajtar,
    /// A wall-normal force from the distance to the wall (parry point projection),
    /// Monaghan & Kos (1999).
    MonaghanKos,
    /// Wall particles filling the solid behind walls and inside bodies that take the fluid's
    /// pressure, Adami, Hu & Adams (2012).
    Adami,
}

/// Settings of the repulsive boundary force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryParams {
    /// The force model.
    pub method: BoundaryMethod,
    /// Ratio `beta` of the fluid spacing to the boundary particle spacing (Monaghan &
    /// Kajtar).
    pub spacing_ratio: f64,
    /// Force scale `K` [m^2/s^2] (Monaghan & Kajtar).
    pub k: f64,
    /// Force scale `B` [m^2/s^2] of the Monaghan & Kos walls and bodies (and of the
    /// relaxation's repulsive gates): their acceleration is `B Gamma(y/h) / y`, with
    /// `B = 0.01 c0^2` in Monaghan & Kos (1999) ([`crate::repulsive::monaghan_kos_acceleration`]).
    pub kos_scale: f64,
    /// Whether a fluid particle beyond a wall or inside a body stops the run.
    pub stop_on_penetration: bool,
    /// With the Adami et al. walls: the artificial viscosity between fluid and wall
    /// particles, with the wall particle's velocity the free-slip mirror image of the
    /// fluid particle's (see [`crate::adami::mirrored_ghost_vr`]).
    pub wall_viscosity: bool,
}

/// The shape of a rigid body in its own frame (the frame's origin is the point the case's
/// `position` places).
#[derive(Clone, Debug, PartialEq)]
pub enum BodyShape {
    /// A rectangle (2D) or box (3D) centred on the origin; `D` half-extents.
    Cuboid {
        /// Half the size along each axis \[m\].
        half_extents: Vec<f64>,
    },
    /// The convex hull of the given points: a convex polygon in 2D (a wedge, say), a
    /// convex polyhedron in 3D. Points have `D` entries.
    ConvexHull {
        /// The points whose hull is the body \[m\].
        points: Vec<Vec<f64>>,
    },
    /// A disc (2D) or sphere (3D) centred on the origin.
    Ball {
        /// Radius \[m\].
        radius: f64,
    },
}

/// How a body's mass is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BodyMass {
    /// Total mass \[kg\] (per metre of span in 2D).
    Mass(f64),
    /// Uniform density \[kg/m^3\].
    Density(f64),
}

/// How a body moves.
#[derive(Clone, Debug, PartialEq)]
pub enum BodyMotion {
    /// Moved by the fluid, gravity and contact, in the degrees of freedom not locked.
    Free {
        /// Translations held fixed, one flag per axis (`D` entries).
        locked_translation: Vec<bool>,
        /// Rotations held fixed: one flag in 2D, one per axis in 3D.
        locked_rotation: Vec<bool>,
    },
    /// Never moves (an obstacle); the fluid's force on it is still recorded.
    Fixed,
    /// Translates on a given law, without rotating.
    Prescribed {
        /// The offset from the start position as a function of time.
        law: MotionLaw,
    },
}

/// The law of a prescribed body: its offset from the start position at time `t`. Directions
/// have `D` entries; the body moves along their unit vector.
#[derive(Clone, Debug, PartialEq)]
pub enum MotionLaw {
    /// A table: linear between the rows, held at the first row before it and at the last
    /// after it.
    Table {
        /// Times \[s\], increasing.
        times: Vec<f64>,
        /// Offset at each time \[m\], `D` entries each.
        offsets: Vec<Vec<f64>>,
    },
    /// A piston wave maker that makes one solitary wave (Goring 1978), see
    /// [`crate::wave_maker::GoringPaddle`].
    Solitary {
        /// Wave height `H` \[m\].
        height: f64,
        /// Still-water depth `d` at the paddle \[m\].
        depth: f64,
        /// Direction of the stroke.
        direction: Vec<f64>,
    },
    /// A piston wave maker that makes regular waves, first order (Biesel transfer
    /// function), see [`crate::wave_maker::PistonPaddle`].
    Regular {
        /// Wave height `H` \[m\].
        height: f64,
        /// Wave period `T` \[s\].
        period: f64,
        /// Still-water depth `d` at the paddle \[m\].
        depth: f64,
        /// Direction of the stroke.
        direction: Vec<f64>,
        /// Length of the start-up ramp, in periods (> 0).
        ramp_periods: f64,
    },
}

/// A rigid body, as a case states it, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    /// Name (output files are named after it).
    pub name: String,
    /// Shape in the body frame.
    pub shape: BodyShape,
    /// Where the body frame's origin starts \[m\] (`D` entries).
    pub position: Vec<f64>,
    /// Initial rotation \[rad\]: the angle in 2D (one entry), a rotation vector (axis times
    /// angle) in 3D.
    pub rotation: Vec<f64>,
    /// Mass or density.
    pub mass: BodyMass,
    /// Initial velocity of the centre of mass \[m/s\] (`D` entries).
    pub velocity: Vec<f64>,
    /// Initial angular velocity \[rad/s\]: one entry in 2D, three in 3D.
    pub angular_velocity: Vec<f64>,
    /// How it moves.
    pub motion: BodyMotion,
}
