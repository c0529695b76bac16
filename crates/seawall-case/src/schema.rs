//! The case file as written: serde types mirroring the YAML, before defaults and validation.
//!
//! Every optional setting is an `Option` here; the defaults that fill them live in
//! [`crate::defaults`] only. Every struct denies unknown fields; every choice is a string
//! enum in snake_case. Walls and fluid regions are flat structs with a `type` / `shape` tag
//! and the union of the fields, so that serde keeps precise locations; validation then
//! rejects a field that the chosen type or shape does not take.

use serde::Deserialize;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// A whole case file (schema `version: 1`).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSpec {
    /// Schema version; must be 1.
    pub version: u32,
    /// Case name (default: the file stem).
    pub name: Option<String>,
    /// Free text.
    pub description: Option<String>,
    /// 2 or 3.
    pub dimension: u32,
    /// Particle spacing and smoothing length.
    pub resolution: ResolutionSpec,
    /// Smoothing kernel.
    pub kernel: Option<KernelChoice>,
    /// Fluid properties and equation of state.
    pub fluid: Option<FluidSpec>,
    /// Artificial viscosity, [Monaghan 2002, eqs. 29–31].
    pub viscosity: Option<ViscositySpec>,
    /// XSPH velocity smoothing.
    pub xsph: Option<XsphSpec>,
    /// How density is obtained.
    pub density: Option<DensityChoice>,
    /// Density diffusion (delta-SPH) in the continuity equation; absent: the default
    /// (`defaults::DIFFUSION_METHOD`).
    pub density_diffusion: Option<DiffusionSpec>,
    /// Artificial stress against the tensile instability (Monaghan 2000); absent: off.
    pub artificial_stress: Option<ArtificialStressSpec>,
    /// Body force per unit mass \[m/s^2\], `dimension` entries.
    pub gravity: Option<Vec<f64>>,
    /// End time, time-step control, integrator.
    pub time: TimeSpec,
    /// What is written and how often.
    pub output: Option<OutputSpec>,
    /// Run-time safety limits.
    pub limits: Option<LimitsSpec>,
    /// Boundary force settings.
    pub boundary: Option<BoundarySpec>,
    /// Static walls.
    pub walls: Option<Vec<WallEntry>>,
    /// Rigid bodies: free (moved by the fluid), fixed (obstacles) or prescribed.
    pub bodies: Option<Vec<BodyEntry>>,
    /// The initial fluid: at least one region.
    pub fluid_regions: Vec<RegionEntry>,
    /// A damped settling phase before `t = 0`. Absent, or `relaxation:` with nothing (null)
    /// under it: none; `relaxation: {}`: one with both times by default.
    pub relaxation: Option<RelaxationSpec>,
    /// When a run writes its checkpoint (for `seawall run --restart`).
    pub checkpoint: Option<CheckpointSpec>,
    /// Gauges: free-surface elevation, pressure at a point or over a wall panel, the surge
    /// front; each writes
    /// `gauges/<name>.csv`.
    pub gauges: Option<Vec<GaugeEntry>>,
    /// A damping zone along x that absorbs waves at the end of a flume.
    pub sponge: Option<SpongeSpec>,
    /// The conservation diagnostics every run writes to `diagnostics.csv`.
    pub diagnostics: Option<DiagnosticsSpec>,
}

/// `diagnostics:` how often a run samples its total mass, momentum, angular momentum and
/// energies into `diagnostics.csv`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiagnosticsSpec {
    /// Time between samples \[s\]; default [`crate::defaults::diagnostics_interval`].
    pub interval: Option<f64>,
    /// Closed loops of particles whose circulation ([Monaghan 2002, eq. 28]) is sampled too (2D): the
    /// particles within dp/2 of each circle at the start.
    pub circulation: Option<Vec<LoopSpec>>,
}

/// `diagnostics.circulation[i]:` a circle that marks a loop of particles.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoopSpec {
    /// Centre \[m\].
    pub center: Vec<f64>,
    /// Radius \[m\].
    pub radius: f64,
}

/// `sponge:` a damping zone along x (2D and 3D): the fluid in it feels `a = -sigma(x) v`,
/// `sigma` rising quadratically from 0 at `x_start` to `sigma_max` at `x_end` and held there
/// beyond (see `seawall_boundary::Sponge`).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpongeSpec {
    /// Where the damping starts \[m\].
    pub x_start: f64,
    /// Where it reaches `sigma_max` \[m\] (below `x_start` for a zone at the lower-x end).
    pub x_end: f64,
    /// The damping rate at `x_end` \[1/s\]; default [`crate::defaults::SPONGE_SIGMA_MAX`].
    pub sigma_max: Option<f64>,
}

/// `resolution:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResolutionSpec {
    /// Initial particle spacing \[m\].
    pub dp: f64,
    /// `h / dp`.
    pub h_factor: Option<f64>,
}

/// `kernel:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
pub enum KernelChoice {
    /// Cubic B-spline (Monaghan 1992).
    #[serde(rename = "cubic_spline")]
    CubicSpline,
    /// Wendland C2.
    #[serde(rename = "wendland_c2")]
    WendlandC2,
    /// Gaussian, truncated at 3h.
    #[serde(rename = "gaussian")]
    Gaussian,
}

/// `fluid:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSpec {
    /// Reference density \[kg/m^3\].
    pub rho0: Option<f64>,
    /// Reference speed of sound \[m/s\]; excludes `coef_sound`.
    pub c0: Option<f64>,
    /// `c0 = coef_sound * sqrt(|g| * depth)`; excludes `c0`.
    pub coef_sound: Option<f64>,
    /// Still-water depth `H` \[m\] used for `c0` and the boundary `K`.
    pub depth: Option<f64>,
    /// Tait exponent.
    pub gamma: Option<f64>,
}

/// `viscosity:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscositySpec {
    /// The form of `Pi_ab`.
    pub form: Option<ViscosityFormChoice>,
    /// `alpha` of [Monaghan 2002, eq. 30], or of the linear term of [Monaghan 1992, eq. 4.1].
    pub alpha: Option<f64>,
    /// Factor of `|v_ab . j|` in [Monaghan 2002, eq. 31], or of the quadratic term of
    /// [Monaghan 1992, eq. 4.1].
    pub beta: Option<f64>,
    /// Balsara's switch, [Monaghan 2002, eq. 33]: the viscosity of a pair times `(f_a + f_b) / 2`.
    pub balsara: Option<bool>,
    /// Morris & Monaghan (1997) variable `alpha`, [Monaghan 2002, eq. 34]; absent: one `alpha`.
    pub variable: Option<VariableAlphaSpec>,
}

/// `viscosity.form:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViscosityFormChoice {
    /// The signal-velocity form, [Monaghan 2002, eqs. 29–31].
    SignalVelocity,
    /// `(-alpha c_bar mu_ab + beta mu_ab^2) / rho_bar_ab`, [Monaghan 1992, eqs. 4.1–4.2].
    #[serde(rename = "monaghan_1992")]
    Monaghan1992,
}

/// `viscosity.variable:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariableAlphaSpec {
    /// The value `alpha` relaxes to away from compression.
    pub alpha_min: Option<f64>,
    /// The value `alpha` is driven towards under compression.
    pub alpha_max: Option<f64>,
}

/// `artificial_stress:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArtificialStressSpec {
    /// The coefficient `epsilon` of `R_a = epsilon |P_a| / rho_a^2`.
    pub epsilon: Option<f64>,
    /// The exponent `n` of `f_ab^n` (a positive integer). Named `exponent`, not `n`: the
    /// YAML reader takes a bare `n` for the boolean `false` (YAML 1.1).
    pub exponent: Option<f64>,
}

/// `xsph:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XsphSpec {
    /// XSPH `epsilon` (0 = off).
    pub eps: Option<f64>,
}

/// `density:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DensityChoice {
    /// Continuity equation, [Monaghan 2002, eq. 9].
    Continuity,
    /// Kernel summation, [Monaghan 2002, eq. 6].
    Summation,
}

/// `density_diffusion:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiffusionSpec {
    /// Which form of the term.
    pub method: DiffusionChoice,
    /// The coefficient `delta`.
    pub delta: Option<f64>,
}

/// `density_diffusion.method:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DiffusionChoice {
    /// Molteni & Colagrossi (2009).
    MolteniColagrossi,
    /// Molteni & Colagrossi with the hydrostatic density difference taken out (Fourtakas et
    /// al. 2019).
    Fourtakas,
    /// No density diffusion.
    None,
}

/// `time:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// End time \[s\].
    pub end: f64,
    /// Courant number.
    pub cfl: Option<f64>,
    /// Time integrator.
    pub integrator: Option<IntegratorChoice>,
}

/// `time.integrator:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorChoice {
    /// Kick-drift-kick leapfrog.
    Leapfrog,
    /// Monaghan's predictor-corrector.
    PredictorCorrector,
}

/// `output:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Time between frames \[s\].
    pub interval: Option<f64>,
    /// Per-particle fields written to each frame (positions are always written).
    pub fields: Option<Vec<OutputField>>,
}

/// A per-particle field written to the output frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutputField {
    /// Velocity vector \[m/s\].
    Velocity,
    /// Density \[kg/m^3\].
    Density,
    /// Pressure \[Pa\].
    Pressure,
    /// Mass \[kg\].
    Mass,
    /// Particle id.
    Id,
}

impl OutputField {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            OutputField::Velocity => "velocity",
            OutputField::Density => "density",
            OutputField::Pressure => "pressure",
            OutputField::Mass => "mass",
            OutputField::Id => "id",
        }
    }
}

/// `limits:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsSpec {
    /// The run stops if a density leaves `[rho0 / band, rho0 * band]`.
    pub density_band: Option<f64>,
    /// The run stops when a fluid particle crosses a wall (leaves a tank) or enters a body.
    pub stop_on_penetration: Option<bool>,
}

/// `boundary:`
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoundarySpec {
    /// Boundary force model.
    pub method: Option<BoundaryMethod>,
    /// Fluid spacing over boundary-particle spacing.
    pub spacing_ratio: Option<f64>,
    /// Force scale \[m^2/s^2\] of the repulsive walls, or `auto`: `K` of the Monaghan &
    /// Kajtar walls, `B` of the Monaghan & Kos force `B Gamma(y/h) / y`.
    pub k: Option<BoundaryK>,
    /// With `adami` walls: the artificial viscosity between fluid and wall particles.
    pub wall_viscosity: Option<bool>,
}

/// `boundary.method:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryMethod {
    /// Repulsive boundary particles of Monaghan & Kajtar (2009).
    MonaghanKajtar,
    /// Wall-normal force from the distance to the wall surface, Monaghan & Kos (1999).
    MonaghanKos,
    /// Wall particles with the fluid's extrapolated pressure, Adami, Hu & Adams (2012).
    Adami,
}

/// `boundary.k:` a number or `auto`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoundaryK {
    /// Chosen from gravity and depth ([`crate::defaults::boundary_k`]), or with the Monaghan
    /// & Kos walls their `0.01 c0^2`.
    Auto,
    /// This value \[m^2/s^2\].
    Value(f64),
}

impl<'de> Deserialize<'de> for BoundaryK {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct KVisitor;
        impl Visitor<'_> for KVisitor {
            type Value = BoundaryK;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a positive number or `auto`")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<BoundaryK, E> {
                Ok(BoundaryK::Value(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<BoundaryK, E> {
                Ok(BoundaryK::Value(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<BoundaryK, E> {
                Ok(BoundaryK::Value(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<BoundaryK, E> {
                if v == "auto" {
                    Ok(BoundaryK::Auto)
                } else {
                    Err(E::invalid_value(de::Unexpected::Str(v), &self))
                }
            }
        }
        deserializer.deserialize_any(KVisitor)
    }
}

/// `walls[i].type:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallType {
    /// Rectangle (2D) or box (3D) tank: `min`, `max`, `open_top`.
    Tank,
    /// 2D open polyline: `points`.
    Polyline,
    /// 3D triangle mesh: `vertices`, `triangles`.
    Mesh,
}

impl WallType {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            WallType::Tank => "tank",
            WallType::Polyline => "polyline",
            WallType::Mesh => "mesh",
        }
    }
}

/// One entry of `walls:`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallEntry {
    /// Which kind of wall.
    #[serde(rename = "type")]
    pub kind: WallType,
    /// Tank lower corner.
    pub min: Option<Vec<f64>>,
    /// Tank upper corner.
    pub max: Option<Vec<f64>>,
    /// Tank without lid.
    pub open_top: Option<bool>,
    /// Polyline vertices `[[x, y], ...]`.
    pub points: Option<Vec<Vec<f64>>>,
    /// Mesh vertices `[[x, y, z], ...]`.
    pub vertices: Option<Vec<Vec<f64>>>,
    /// Mesh triangles `[[i, j, k], ...]` (0-based vertex indices).
    pub triangles: Option<Vec<[u32; 3]>>,
    /// A geometry file instead of inline points: a polyline CSV (`polyline`) or an STL
    /// file (`mesh`), relative to the case file's directory.
    pub file: Option<String>,
}

/// `bodies[i].shape:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyShapeKind {
    /// Rectangle (2D) or box (3D) centred on the body origin: `size`.
    Box,
    /// Convex hull of `points` (a wedge, say), in the body frame.
    ConvexHull,
    /// Disc (2D) or sphere (3D) centred on the body origin: `radius`.
    Ball,
}

impl BodyShapeKind {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            BodyShapeKind::Box => "box",
            BodyShapeKind::ConvexHull => "convex_hull",
            BodyShapeKind::Ball => "ball",
        }
    }
}

/// `bodies[i].motion:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionKind {
    /// Moved by the fluid, gravity and contact (in the degrees of freedom not `locked`).
    Free,
    /// Never moves: an obstacle whose fluid force is recorded.
    Fixed,
    /// Translates on the table `times` / `offsets`, or on a `law`.
    Prescribed,
}

/// One entry of `bodies:`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyEntry {
    /// Name: output files are `bodies/<name>...`.
    pub name: String,
    /// Which shape.
    pub shape: BodyShapeKind,
    /// Full size along each axis \[m\] (box).
    pub size: Option<Vec<f64>>,
    /// Hull points in the body frame \[m\] (convex_hull).
    pub points: Option<Vec<Vec<f64>>>,
    /// Radius \[m\] (ball).
    pub radius: Option<f64>,
    /// Where the body frame's origin starts \[m\].
    pub position: Vec<f64>,
    /// Initial rotation \[rad\]: `[angle]` in 2D, a rotation vector `[rx, ry, rz]` in 3D.
    pub rotation: Option<Vec<f64>>,
    /// Total mass \[kg\] (per metre of span in 2D); excludes `density`.
    pub mass: Option<f64>,
    /// Density \[kg/m^3\]; excludes `mass`.
    pub density: Option<f64>,
    /// Initial velocity \[m/s\].
    pub velocity: Option<Vec<f64>>,
    /// Initial angular velocity \[rad/s\]: `[w]` in 2D, `[wx, wy, wz]` in 3D.
    pub angular_velocity: Option<Vec<f64>>,
    /// How it moves (default `free`).
    pub motion: Option<MotionKind>,
    /// Degrees of freedom held fixed (free bodies): `x`, `y`, `z`, `rotation` (2D) or
    /// `rx`, `ry`, `rz` (3D).
    pub locked: Option<Vec<DofName>>,
    /// Prescribed motion: times \[s\], increasing from 0.
    pub times: Option<Vec<f64>>,
    /// Prescribed motion: offset from `position` at each time \[m\].
    pub offsets: Option<Vec<Vec<f64>>>,
    /// Prescribed motion: a wave-maker law (instead of `times` / `offsets`).
    pub law: Option<LawEntry>,
}

/// `bodies[i].law.type:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LawType {
    /// A piston paddle making one solitary wave (Goring 1978): `height`, `depth`, `direction`.
    Solitary,
    /// A piston paddle making regular waves, first order: `height`, `period`, `depth`,
    /// `direction`, `ramp_periods`.
    Regular,
    /// A displacement time series from a CSV file: `file`, `direction`.
    File,
}

impl LawType {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            LawType::Solitary => "solitary",
            LawType::Regular => "regular",
            LawType::File => "file",
        }
    }
}

/// `bodies[i].law:` the motion law of a `prescribed` body (a wave maker), the union of the
/// fields of every type.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LawEntry {
    /// Which law.
    #[serde(rename = "type")]
    pub kind: LawType,
    /// Wave height `H` \[m\] (solitary, regular).
    pub height: Option<f64>,
    /// Wave period `T` \[s\] (regular).
    pub period: Option<f64>,
    /// Still-water depth at the paddle \[m\] (solitary, regular); default `fluid.depth`.
    pub depth: Option<f64>,
    /// Direction of the stroke, `dimension` entries; default along +x.
    pub direction: Option<Vec<f64>>,
    /// Periods over which a regular paddle ramps up from rest; default
    /// [`crate::defaults::RAMP_PERIODS`].
    pub ramp_periods: Option<f64>,
    /// CSV file of `time_s,displacement_m` rows, relative to the case file's folder (file).
    pub file: Option<String>,
}

/// `gauges[i].type:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaugeType {
    /// Free-surface elevation on a vertical line: `x`.
    Elevation,
    /// Pressure at a point: `point`, `min_fraction`.
    Pressure,
    /// Mean pressure over a wall panel: `point`, `width`, `normal`, `offset`,
    /// `min_fraction`.
    Panel,
    /// The surge front along the floor (2D): no fields.
    Front,
    /// The shoreline on a beach (2D): `wall`, the index of a `polyline` wall.
    Runup,
    /// The fluid force on a body: `body`, its name.
    Force,
}

impl GaugeType {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            GaugeType::Elevation => "elevation",
            GaugeType::Pressure => "pressure",
            GaugeType::Panel => "panel",
            GaugeType::Front => "front",
            GaugeType::Runup => "runup",
            GaugeType::Force => "force",
        }
    }
}

/// `gauges[i].x` of an elevation gauge: one number in 2D, `[x, y]` in 3D.
#[derive(Clone, Debug, PartialEq)]
pub enum GaugeColumn {
    /// `x: 0.2`.
    Number(f64),
    /// `x: [0.2, 0.1]`.
    Vector(Vec<f64>),
}

impl<'de> Deserialize<'de> for GaugeColumn {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ColumnVisitor;
        impl<'de> Visitor<'de> for ColumnVisitor {
            type Value = GaugeColumn;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number x (2D) or a vector [x, y] (3D)")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<GaugeColumn, E> {
                Ok(GaugeColumn::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<GaugeColumn, E> {
                Ok(GaugeColumn::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<GaugeColumn, E> {
                Ok(GaugeColumn::Number(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<GaugeColumn, A::Error> {
                Vec::<f64>::deserialize(de::value::SeqAccessDeserializer::new(seq))
                    .map(GaugeColumn::Vector)
            }
        }
        deserializer.deserialize_any(ColumnVisitor)
    }
}

/// One entry of `gauges:`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaugeEntry {
    /// Name: the output file is `gauges/<name>.csv`.
    pub name: String,
    /// Which quantity.
    #[serde(rename = "type")]
    pub kind: GaugeType,
    /// Horizontal position of the vertical line \[m\] (elevation).
    pub x: Option<GaugeColumn>,
    /// Where the pressure is read \[m\], `dimension` entries (pressure); the panel's centre,
    /// on the wall (panel).
    pub point: Option<Vec<f64>>,
    /// Smallest fluid fraction at which the point counts as wet (pressure, panel); default
    /// [`crate::defaults::GAUGE_MIN_FRACTION`].
    pub min_fraction: Option<f64>,
    /// Index in `walls:` of the beach, a `polyline` wall (runup).
    pub wall: Option<usize>,
    /// Name of the body in `bodies:` (force).
    pub body: Option<String>,
    /// The beach's horizontal extent `[x_min, x_max]` on the wall \[m\] (runup); default:
    /// the whole polyline.
    pub beach: Option<Vec<f64>>,
    /// Still-water level the run-up is measured from \[m\] (runup); default: the first
    /// `still_water` region's level.
    pub level: Option<f64>,
    /// The panel's length (2D) or diameter (3D) across the normal \[m\] (panel).
    pub width: Option<f64>,
    /// The wall's normal at the panel, pointing into the fluid, `dimension` entries; any
    /// length but zero (panel).
    pub normal: Option<Vec<f64>>,
    /// How far into the fluid along the normal the panel's pressure is read \[m\] (panel);
    /// default [`crate::defaults::GAUGE_PANEL_OFFSET_PER_DP`] dp.
    pub offset: Option<f64>,
    /// Time between samples \[s\]; default: `output.interval`.
    pub interval: Option<f64>,
}

/// A degree-of-freedom name in `bodies[i].locked`; a bare `y` (which YAML reads as the
/// boolean true) gets an error that says to quote it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DofName(pub String);

impl<'de> Deserialize<'de> for DofName {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct DofVisitor;
        impl Visitor<'_> for DofVisitor {
            type Value = DofName;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a degree of freedom: x, y, z, rotation, rx, ry or rz")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<DofName, E> {
                Ok(DofName(v.to_string()))
            }
            fn visit_bool<E: de::Error>(self, _: bool) -> Result<DofName, E> {
                Err(E::custom(
                    "found a boolean: write \"y\" in quotes (YAML reads a bare y as true)",
                ))
            }
        }
        deserializer.deserialize_any(DofVisitor)
    }
}

/// `relaxation:` a damped settling phase run before `t = 0`, so that the fluid starts at rest
/// in equilibrium with its walls (and with `gates`, walls present only during this phase).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RelaxationSpec {
    /// Length of the phase \[s\]; default [`crate::defaults::relaxation_duration`].
    pub duration: Option<f64>,
    /// Velocities are multiplied by `exp(-dt / damping_time)` each step \[s\]; default
    /// [`crate::defaults::relaxation_damping_time`].
    pub damping_time: Option<f64>,
    /// Walls present only during the phase, in the format of `walls:`.
    pub gates: Option<Vec<WallEntry>>,
    /// How the gates hold the fluid; default `walls`.
    pub gate_force: Option<GateForce>,
}

/// `relaxation.gate_force:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GateForce {
    /// As the case's walls do (`boundary.method`): with `adami` walls a gate is filled with
    /// wall particles on its solid side, so fluid may lie on one side only.
    Walls,
    /// The Monaghan & Kos (1999) force from the gate's surface, which pushes fluid away on
    /// both sides: a gate between a column and a wet bed with `adami` walls.
    MonaghanKos,
}

/// `checkpoint:` when a run writes its checkpoint, whichever of the two comes first.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckpointSpec {
    /// A checkpoint every this many steps (an integer >= 1); default
    /// [`crate::defaults::CHECKPOINT_EVERY_STEPS`].
    #[serde(default, deserialize_with = "step_count")]
    pub every_steps: Option<u64>,
    /// A checkpoint every this many minutes of wall time; default
    /// [`crate::defaults::CHECKPOINT_EVERY_MINUTES`].
    pub every_minutes: Option<f64>,
}

/// A count of steps: any integer (the range `>= 1` is checked in validation), so that a
/// negative count or a fraction gets the same message as zero rather than serde's `u64`.
fn step_count<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<u64>, D::Error> {
    struct CountVisitor;
    impl<'de> Visitor<'de> for CountVisitor {
        type Value = Option<u64>;
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("an integer >= 1")
        }
        fn visit_none<E: de::Error>(self) -> Result<Option<u64>, E> {
            Ok(None)
        }
        fn visit_unit<E: de::Error>(self) -> Result<Option<u64>, E> {
            Ok(None)
        }
        fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Option<u64>, D::Error> {
            d.deserialize_any(self)
        }
        fn visit_u64<E: de::Error>(self, v: u64) -> Result<Option<u64>, E> {
            Ok(Some(v))
        }
        fn visit_i64<E: de::Error>(self, v: i64) -> Result<Option<u64>, E> {
            u64::try_from(v)
                .map(Some)
                .map_err(|_| E::custom(format!("expected an integer >= 1, found {v}")))
        }
        fn visit_f64<E: de::Error>(self, v: f64) -> Result<Option<u64>, E> {
            Err(E::custom(format!("expected an integer >= 1, found {v:?}")))
        }
    }
    deserializer.deserialize_option(CountVisitor)
}

/// `fluid_regions[i].shape:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// 2D axis-aligned rectangle: `min`, `max`.
    Rectangle,
    /// 2D polygon: `points` (at least 3).
    Polygon,
    /// 2D disc: `center`, `radius`.
    Circle,
    /// 2D axis-aligned ellipse: `center`, `semi_axes`.
    Ellipse,
    /// 3D axis-aligned box: `min`, `max`.
    Box,
    /// 3D ball: `center`, `radius`.
    Sphere,
    /// 3D axis-aligned ellipsoid: `center`, `semi_axes`.
    Ellipsoid,
    /// 3D: the inside of a closed surface, an STL `file`.
    Solid,
    /// 2D or 3D: the water of a box `min`..`max` below the still level `level` and above
    /// a `bed` (bathymetry), optionally with a `wave` on it.
    StillWater,
}

impl ShapeKind {
    /// The name used in case files.
    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Rectangle => "rectangle",
            ShapeKind::Polygon => "polygon",
            ShapeKind::Circle => "circle",
            ShapeKind::Ellipse => "ellipse",
            ShapeKind::Box => "box",
            ShapeKind::Sphere => "sphere",
            ShapeKind::Ellipsoid => "ellipsoid",
            ShapeKind::StillWater => "still_water",
            ShapeKind::Solid => "solid",
        }
    }

    /// Whether the shape exists in dimension `d`.
    pub fn fits(self, d: usize) -> bool {
        match self {
            ShapeKind::Rectangle | ShapeKind::Polygon | ShapeKind::Circle | ShapeKind::Ellipse => {
                d == 2
            }
            ShapeKind::Box | ShapeKind::Sphere | ShapeKind::Ellipsoid | ShapeKind::Solid => d == 3,
            ShapeKind::StillWater => true,
        }
    }
}

/// One entry of `fluid_regions:`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionEntry {
    /// Which shape.
    pub shape: ShapeKind,
    /// Lower corner (rectangle, box).
    pub min: Option<Vec<f64>>,
    /// Upper corner (rectangle, box).
    pub max: Option<Vec<f64>>,
    /// Polygon vertices (polygon).
    pub points: Option<Vec<Vec<f64>>>,
    /// Centre (circle, sphere, ellipse, ellipsoid).
    pub center: Option<Vec<f64>>,
    /// Radius (circle, sphere).
    pub radius: Option<f64>,
    /// Semi-axes along x, y(, z) (ellipse, ellipsoid).
    pub semi_axes: Option<Vec<f64>>,
    /// A closed STL surface, relative to the case file's directory (solid).
    pub file: Option<String>,
    /// Still-water level \[m\] (still_water).
    pub level: Option<f64>,
    /// The bottom of the water (still_water).
    pub bed: Option<BedEntry>,
    /// A wave set as the initial free surface and velocity (still_water).
    pub wave: Option<WaveEntry>,
    /// Initial velocity (default: at rest).
    pub velocity: Option<VelocitySpec>,
}

/// `fluid_regions[i].bed:` a profile (2D) or bathymetry surface (3D), from a file or inline.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedEntry {
    /// A polyline CSV (2D) or STL file (3D), relative to the case file's directory.
    pub file: Option<String>,
    /// Profile points `[[x, z], ...]` (2D).
    pub points: Option<Vec<Vec<f64>>>,
}

/// `fluid_regions[i].wave.type:`
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaveType {
    /// `eta = H sech^2(gamma (x - X1) / d)`, `u = direction sqrt(g/d) eta`.
    Solitary,
}

/// `fluid_regions[i].wave:` an initial wave on a still-water region.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaveEntry {
    /// Which wave.
    #[serde(rename = "type")]
    pub kind: WaveType,
    /// Wave height `H` \[m\].
    pub height: f64,
    /// Crest position `X1` along x \[m\].
    pub crest: f64,
    /// Direction of travel along x: `1` or `-1`.
    pub direction: f64,
}

/// The initial velocity of a region.
#[derive(Clone, Debug, PartialEq)]
pub enum VelocitySpec {
    /// The same vector everywhere: `velocity: [vx, vy]`.
    Uniform(Vec<f64>),
    /// An affine field `v = v0 + G x`: `velocity: {v0: [..], gradient: [[..], [..]]}`.
    Affine(AffineVelocity),
}

/// The map form of [`VelocitySpec`].
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AffineVelocity {
    /// Velocity at the origin.
    pub v0: Vec<f64>,
    /// Velocity gradient `G` (`D` rows of `D`), `G[i][j] = dv_i / dx_j`.
    pub gradient: Vec<Vec<f64>>,
}

impl<'de> Deserialize<'de> for VelocitySpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct VVisitor;
        impl<'de> Visitor<'de> for VVisitor {
            type Value = VelocitySpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a vector [vx, vy(, vz)] or a mapping {v0: [..], gradient: [[..], ..]}")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<VelocitySpec, A::Error> {
                Vec::<f64>::deserialize(de::value::SeqAccessDeserializer::new(seq))
                    .map(VelocitySpec::Uniform)
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<VelocitySpec, A::Error> {
                AffineVelocity::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(VelocitySpec::Affine)
            }
        }
        deserializer.deserialize_any(VVisitor)
    }
}
