//! Validation of a parsed case and resolution of its defaults into [`Settings`], the
//! dimension-agnostic, checked form that [`crate::Case::build`] turns into a scene.
//!
//! Locations for semantic errors come from the located tree: [`Ctx`] walks the tree alongside
//! the typed spec, so an error about `fluid_regions[0].radius` points at that value (or, when
//! the value is absent, at the mapping that should hold it).

use seawall_boundary::wave_maker::shape_bounds;
use seawall_boundary::{
    BodyMass, BodyMotion, BodyShape, BodySpec, MotionLaw, Sponge, Trajectory, WallSpec,
};
use seawall_fluid::waves::SolitaryWave;
use seawall_fluid::{DensityMode, IntegratorKind, KernelKind};
use std::fmt::Display;
use std::path::{Path, PathBuf};

use crate::bed::{Bed, SurfaceIndex};
use crate::geometry;

use crate::de::{join, one_of};
use crate::defaults;
use crate::error::{CaseError, ErrorLocation};
use crate::scene::CheckpointPolicy;
use crate::schema::{
    BodyEntry, BodyShapeKind, BoundaryK, BoundaryMethod, CaseSpec, DensityChoice, DiffusionChoice,
    GateForce, GaugeColumn, GaugeEntry, GaugeType, IntegratorChoice, KernelChoice, LawEntry,
    LawType, MotionKind, OutputField, RegionEntry, ShapeKind, VelocitySpec, WallEntry, WallType,
    WaveType,
};
use crate::series;
use crate::tree::Node;

/// Where a setting sits in its input: for errors found after validation (in `build`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Place {
    /// Position.
    pub at: ErrorLocation,
    /// Dotted field path.
    pub path: String,
}

impl Place {
    /// An error at this place.
    pub fn err(&self, file: &str, msg: impl Into<String>) -> CaseError {
        CaseError::new(file, self.at.clone(), self.path.clone(), msg)
    }
}

/// A cursor into the located tree that follows a field path.
#[derive(Clone)]
struct Ctx<'a> {
    file: &'a str,
    node: Option<&'a Node>,
    at: ErrorLocation,
    path: String,
}

impl<'a> Ctx<'a> {
    fn root(file: &'a str, root: &'a Node) -> Self {
        Ctx {
            file,
            node: Some(root),
            at: root.at.clone(),
            path: String::new(),
        }
    }

    /// The field `key` of this mapping; where it is absent, errors point at this mapping.
    fn key(&self, key: &str) -> Ctx<'a> {
        let child = self.node.and_then(|n| n.get(key));
        Ctx {
            file: self.file,
            node: child,
            at: child.map_or_else(|| self.at.clone(), |n| n.at.clone()),
            path: join(&self.path, key),
        }
    }

    /// The key token of `key` (for "this field is not allowed here").
    fn key_token(&self, key: &str) -> Ctx<'a> {
        let mut c = self.key(key);
        if let Some(at) = self.node.and_then(|n| n.key_at(key)) {
            c.at = at.clone();
        }
        c
    }

    /// Element `i` of this list.
    fn idx(&self, i: usize) -> Ctx<'a> {
        let child = self.node.and_then(|n| n.index(i));
        Ctx {
            file: self.file,
            node: child,
            at: child.map_or_else(|| self.at.clone(), |n| n.at.clone()),
            path: format!("{}[{i}]", self.path),
        }
    }

    fn err(&self, msg: impl Into<String>) -> CaseError {
        CaseError::new(self.file, self.at.clone(), self.path.clone(), msg)
    }

    fn place(&self) -> Place {
        Place {
            at: self.at.clone(),
            path: self.path.clone(),
        }
    }
}

type R<T> = Result<T, CaseError>;

/// `c0` as the case gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Sound {
    /// `fluid.c0`.
    Given(f64),
    /// `fluid.coef_sound` (explicit or default): `c0 = coef * sqrt(|g| H)`.
    Coef(f64),
}

/// A fluid region, checked.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Region {
    /// Its shape.
    pub shape: Shape,
    /// Velocity at the origin.
    pub v0: Vec<f64>,
    /// Velocity gradient, `D` rows of `D`.
    pub gradient: Vec<Vec<f64>>,
    /// Where it is written (for errors of the fill).
    pub place: Place,
}

/// A region shape, checked, in the case's dimension.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Shape {
    /// Rectangle or box.
    Aabb { min: Vec<f64>, max: Vec<f64> },
    /// Circle or sphere.
    Ball { center: Vec<f64>, radius: f64 },
    /// Axis-aligned ellipse or ellipsoid.
    Ellipsoid {
        center: Vec<f64>,
        semi_axes: Vec<f64>,
    },
    /// 2D polygon (even-odd rule).
    Polygon { points: Vec<[f64; 2]> },
    /// The inside of a closed triangle surface (3D).
    Solid { surface: SurfaceIndex },
    /// The water in the box `min`..`max` below `level` (plus the wave's elevation) and at
    /// least `clearance` above the bed, measured along the bed's normal.
    StillWater {
        min: Vec<f64>,
        max: Vec<f64>,
        level: f64,
        bed: Bed,
        clearance: f64,
        /// The initial wave and the gravity that sets its velocity.
        wave: Option<(SolitaryWave, f64)>,
    },
}

impl Shape {
    /// Whether `p` lies strictly inside, by a margin of 1e-9 of the shape's size: a lattice
    /// point on a region's edge (where a wall often is) is left out.
    pub fn contains(&self, p: &[f64]) -> bool {
        const MARGIN: f64 = 1e-9;
        match self {
            Shape::Aabb { min, max } => in_box(min, max, p, MARGIN),
            Shape::Ball { center, radius } => {
                let r2: f64 = center.iter().zip(p).map(|(c, x)| (x - c) * (x - c)).sum();
                r2 < radius * radius * (1.0 - MARGIN)
            }
            Shape::Ellipsoid { center, semi_axes } => {
                let q: f64 = center
                    .iter()
                    .zip(semi_axes)
                    .zip(p)
                    .map(|((c, a), x)| ((x - c) / a) * ((x - c) / a))
                    .sum();
                q < 1.0 - MARGIN
            }
            Shape::Polygon { points } => {
                let (Some(&x), Some(&y)) = (p.first(), p.get(1)) else {
                    return false;
                };
                let mut inside = false;
                let mut j = points.len().wrapping_sub(1);
                for (i, a) in points.iter().enumerate() {
                    let b = points.get(j).copied().unwrap_or(*a);
                    if (a[1] > y) != (b[1] > y) {
                        let xc = a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                        if x < xc {
                            inside = !inside;
                        }
                    }
                    j = i;
                }
                inside
            }
            Shape::Solid { surface } => surface.crossings_above(p) % 2 == 1,
            Shape::StillWater {
                min,
                max,
                level,
                bed,
                clearance,
                wave,
            } => {
                let z = p[p.len() - 1];
                let surface = level + wave.map_or(0.0, |(w, _)| w.elevation(p[0]));
                in_box(min, max, p, MARGIN) && z < surface && bed.clears(p, *clearance)
            }
        }
    }

    /// The initial velocity the shape itself sets at `p` (the wave's), added to the
    /// region's `velocity`.
    pub fn own_velocity(&self, p: &[f64], axis: usize) -> f64 {
        match self {
            Shape::StillWater {
                wave: Some((w, g)), ..
            } if axis == 0 => w.velocity(p[0], *g),
            _ => 0.0,
        }
    }

    /// Lower and upper corners of the bounding box.
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        match self {
            Shape::Aabb { min, max } => (min.clone(), max.clone()),
            Shape::StillWater { min, max, .. } => (min.clone(), max.clone()),
            Shape::Solid { surface } => {
                let (lo, hi) = surface.bounds();
                (lo.to_vec(), hi.to_vec())
            }
            Shape::Ball { center, radius } => (
                center.iter().map(|c| c - radius).collect(),
                center.iter().map(|c| c + radius).collect(),
            ),
            Shape::Ellipsoid { center, semi_axes } => (
                center.iter().zip(semi_axes).map(|(c, a)| c - a).collect(),
                center.iter().zip(semi_axes).map(|(c, a)| c + a).collect(),
            ),
            Shape::Polygon { points } => {
                let mut lo = vec![f64::INFINITY; 2];
                let mut hi = vec![f64::NEG_INFINITY; 2];
                for p in points {
                    for a in 0..2 {
                        lo[a] = lo[a].min(p[a]);
                        hi[a] = hi[a].max(p[a]);
                    }
                }
                (lo, hi)
            }
        }
    }
}

/// Whether `p` lies strictly inside the box `min`..`max`, by `margin` of its size.
fn in_box(min: &[f64], max: &[f64], p: &[f64], margin: f64) -> bool {
    min.iter().zip(max).zip(p).all(|((lo, hi), x)| {
        let m = margin * (hi - lo);
        lo + m < *x && *x < hi - m
    })
}

/// `relaxation:`, checked; `None` times are resolved from `depth` and `c0` in `build`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RelaxationSettings {
    pub duration: Option<f64>,
    pub damping_time: Option<f64>,
    pub gates: Vec<WallSpec>,
    pub repulsive_gates: bool,
}

/// A gauge, checked, in the case's dimension.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GaugeSettings {
    pub name: String,
    pub interval: f64,
    pub kind: GaugeSetting,
}

/// What a gauge measures; vectors have `dimension` entries (see [`crate::GaugeKind`]).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum GaugeSetting {
    Elevation {
        column: Vec<f64>,
        z_range: (f64, f64),
        dz: f64,
    },
    Pressure {
        point: Vec<f64>,
        min_fraction: f64,
    },
    Panel {
        centre: Vec<f64>,
        normal: Vec<f64>,
        width: f64,
        offset: f64,
        spacing: f64,
        min_fraction: f64,
    },
    Front,
    Runup {
        samples: Vec<[f64; 2]>,
        level: f64,
    },
    Force {
        body: usize,
    },
}

/// A checked case with its defaults resolved (except those that need the fill: `depth`,
/// `c0` from `coef_sound`, `K` from `auto`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Settings {
    pub name: String,
    pub description: Option<String>,
    pub dimension: usize,
    pub dimension_place: Place,
    pub dp: f64,
    pub h_factor: f64,
    pub kernel: KernelKind,
    pub rho0: f64,
    pub sound: Sound,
    pub depth: Option<f64>,
    pub gamma: f64,
    pub alpha: f64,
    pub beta: f64,
    pub balsara: bool,
    pub variable_alpha: Option<seawall_fluid::VariableAlpha>,
    pub artificial_stress: Option<seawall_fluid::ArtificialStress>,
    pub xsph_eps: f64,
    pub density: DensityMode,
    pub density_diffusion: Option<seawall_fluid::DensityDiffusion>,
    pub gravity: Vec<f64>,
    pub end: f64,
    pub cfl: f64,
    pub integrator: IntegratorKind,
    pub output_interval: f64,
    pub output_fields: Vec<OutputField>,
    pub density_band: f64,
    pub stop_on_penetration: bool,
    pub spacing_ratio: f64,
    /// With `adami` walls: the artificial viscosity between fluid and wall particles.
    pub wall_viscosity: bool,
    /// Boundary force model.
    pub boundary_method: seawall_boundary::BoundaryMethod,
    /// `None` for `auto`.
    pub k: Option<f64>,
    pub walls: Vec<WallSpec>,
    pub bodies: Vec<BodySpec>,
    pub relaxation: Option<RelaxationSettings>,
    pub checkpoint: CheckpointPolicy,
    pub regions: Vec<Region>,
    pub gauges: Vec<GaugeSettings>,
    pub sponge: Option<Sponge>,
    pub diagnostics_interval: f64,
    pub circulation_loops: Vec<([f64; 2], f64)>,
    /// `(field, value)` for every default used so far.
    pub defaults: Vec<(String, String)>,
}

/// Records and returns `value`, or the default when absent.
fn or_default<T: Clone>(
    defaults: &mut Vec<(String, String)>,
    path: &str,
    value: Option<T>,
    default: T,
    show: impl Fn(&T) -> String,
) -> T {
    match value {
        Some(v) => v,
        None => {
            defaults.push((path.to_owned(), show(&default)));
            default
        }
    }
}

fn num(x: &f64) -> String {
    x.to_string()
}

/// `[0, -9.81]`.
pub(crate) fn vec_text(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(f64::to_string).collect();
    format!("[{}]", parts.join(", "))
}

fn finite(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(c.err(format!("expected a finite number, found {x}")))
    }
}

fn positive(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(c.err(format!("expected a positive number, found {x}")))
    }
}

fn non_negative(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(c.err(format!("expected a number >= 0, found {x}")))
    }
}

fn in_range(c: &Ctx, x: f64, lo: f64, hi: f64, what: impl Display) -> R<f64> {
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(c.err(format!("expected {what}, found {x}")))
    }
}

/// A vector of exactly `d` finite entries.
fn vector(c: &Ctx, v: &[f64], d: usize) -> R<Vec<f64>> {
    if v.len() != d {
        return Err(c.err(format!(
            "expected {d} entries (one per axis, the case has dimension {d}), found {}",
            v.len()
        )));
    }
    for (i, x) in v.iter().enumerate() {
        finite(&c.idx(i), *x)?;
    }
    Ok(v.to_vec())
}

fn required<'v, T>(c: &Ctx, value: &'v Option<T>, what: &str) -> R<&'v T> {
    value
        .as_ref()
        .ok_or_else(|| c.err(format!("missing required field for {what}")))
}

/// Errors for the fields present that `kind` does not take.
fn reject_extra(c: &Ctx, what: &str, present: &[(&str, bool)], allowed: &[&str]) -> R<()> {
    for (field, is_present) in present {
        if *is_present && !allowed.contains(field) {
            return Err(c.key_token(field).err(format!(
                "{what} does not take `{field}`; it takes {}",
                one_of(allowed).replace(" or ", " and ")
            )));
        }
    }
    Ok(())
}

/// `min` and `max` with `min < max` in every component.
fn min_max(
    c: &Ctx,
    min: &Option<Vec<f64>>,
    max: &Option<Vec<f64>>,
    what: &str,
    d: usize,
) -> R<(Vec<f64>, Vec<f64>)> {
    let lo = vector(&c.key("min"), required(&c.key("min"), min, what)?, d)?;
    let hi = vector(&c.key("max"), required(&c.key("max"), max, what)?, d)?;
    for (a, (l, h)) in lo.iter().zip(&hi).enumerate() {
        if l >= h {
            return Err(c.key("max").idx(a).err(format!(
                "expected min < max in every component; component {a} has min {l} >= max {h}"
            )));
        }
    }
    Ok((lo, hi))
}

fn points(c: &Ctx, pts: &[Vec<f64>], at_least: usize, d: usize) -> R<Vec<Vec<f64>>> {
    if pts.len() < at_least {
        return Err(c.err(format!(
            "expected at least {at_least} points, found {}",
            pts.len()
        )));
    }
    pts.iter()
        .enumerate()
        .map(|(i, p)| vector(&c.idx(i), p, d))
        .collect()
}

fn pair(p: &[f64]) -> [f64; 2] {
    [
        p.first().copied().unwrap_or(0.0),
        p.get(1).copied().unwrap_or(0.0),
    ]
}

fn triple(p: &[f64]) -> [f64; 3] {
    [
        p.first().copied().unwrap_or(0.0),
        p.get(1).copied().unwrap_or(0.0),
        p.get(2).copied().unwrap_or(0.0),
    ]
}

/// A name that can be a file stem: not empty, no path separator, no control character.
fn file_name(c: &Ctx, n: &str) -> R<String> {
    if n.trim().is_empty() || n.contains(['/', '\\']) || n.chars().any(char::is_control) {
        return Err(c.err(format!(
            "expected a non-empty name without path separators, found \"{}\"",
            n.escape_debug()
        )));
    }
    Ok(n.to_owned())
}

/// The dimension a case file says it has; `version` was checked before deserialization.
fn dimension(c: &Ctx, spec: &CaseSpec) -> R<usize> {
    match spec.dimension {
        2 => Ok(2),
        3 => Ok(3),
        d => Err(c.err(format!("expected 2 or 3, found {d}"))),
    }
}

/// Checks `spec` (deserialized from `root`) and resolves its defaults.
pub(crate) fn resolve(spec: &CaseSpec, root: &Node, file: &str) -> R<Settings> {
    let top = Ctx::root(file, root);
    let mut defaults = Vec::new();
    let df = &mut defaults;

    let dc = top.key("dimension");
    let d = dimension(&dc, spec)?;
    let base = Path::new(file)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();

    let name = match &spec.name {
        Some(n) => file_name(&top.key("name"), n)?,
        None => {
            let stem = std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.is_empty())
                .unwrap_or_else(|| "case".to_owned());
            df.push(("name".into(), format!("{stem} (the file stem)")));
            stem
        }
    };

    // resolution
    let rc = top.key("resolution");
    let dp = positive(&rc.key("dp"), spec.resolution.dp)?;
    let h_factor = or_default(
        df,
        "resolution.h_factor",
        spec.resolution.h_factor,
        defaults::H_FACTOR,
        num,
    );
    let (lo, hi) = defaults::H_FACTOR_RANGE;
    in_range(
        &rc.key("h_factor"),
        h_factor,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;

    let kernel = match or_default(df, "kernel", spec.kernel, defaults::KERNEL, |k| {
        kernel_name(*k).into()
    }) {
        KernelChoice::CubicSpline => KernelKind::CubicSpline,
        KernelChoice::WendlandC2 => KernelKind::WendlandC2,
        KernelChoice::Gaussian => KernelKind::Gaussian,
    };

    // gravity (before fluid: the coef_sound rule needs it)
    let gravity = match &spec.gravity {
        Some(g) => vector(&top.key("gravity"), g, d)?,
        None => {
            let g = defaults::gravity(d);
            df.push(("gravity".into(), vec_text(&g)));
            g
        }
    };
    let g_abs = gravity.iter().map(|x| x * x).sum::<f64>().sqrt();

    // fluid
    let fc = top.key("fluid");
    let fluid = spec.fluid.clone().unwrap_or(crate::schema::FluidSpec {
        rho0: None,
        c0: None,
        coef_sound: None,
        depth: None,
        gamma: None,
    });
    let rho0 = or_default(df, "fluid.rho0", fluid.rho0, defaults::RHO0, num);
    positive(&fc.key("rho0"), rho0)?;
    let sound = match (fluid.c0, fluid.coef_sound) {
        (Some(_), Some(_)) => {
            return Err(fc
                .key_token("coef_sound")
                .err("give either `c0` or `coef_sound`, not both"));
        }
        (Some(c0), None) => Sound::Given(positive(&fc.key("c0"), c0)?),
        (None, coef) => {
            let coef = or_default(df, "fluid.coef_sound", coef, defaults::COEF_SOUND, num);
            positive(&fc.key("coef_sound"), coef)?;
            if g_abs == 0.0 {
                // Point at the zero gravity when the fluid section does not exist.
                let mut c = fc.key("c0");
                if fc.node.is_none() {
                    c.at = top.key("gravity").at;
                }
                return Err(c.err(
                    "required when gravity is zero: the rule c0 = coef_sound * sqrt(|g| * depth) \
                     needs gravity",
                ));
            }
            Sound::Coef(coef)
        }
    };
    let depth = match fluid.depth {
        Some(h) => Some(positive(&fc.key("depth"), h)?),
        None => None,
    };
    let gamma = or_default(df, "fluid.gamma", fluid.gamma, defaults::GAMMA, num);
    let (lo, hi) = defaults::GAMMA_RANGE;
    in_range(
        &fc.key("gamma"),
        gamma,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;

    // viscosity, xsph, density
    let vc = top.key("viscosity");
    let (alpha, beta, balsara, variable) = match &spec.viscosity {
        Some(v) => (v.alpha, v.beta, v.balsara, v.variable.as_ref()),
        None => (None, None, None, None),
    };
    let variable_alpha = match variable {
        None => {
            df.push((
                "viscosity.variable".into(),
                "off (one alpha for all)".into(),
            ));
            None
        }
        Some(va) => {
            let c = vc.key("variable");
            if alpha.is_some() {
                return Err(vc.key_token("alpha").err(
                    "with `variable`, each particle carries its own alpha between alpha_min \
                     and alpha_max: give those instead",
                ));
            }
            let lo = or_default(
                df,
                "viscosity.variable.alpha_min",
                va.alpha_min,
                defaults::VARIABLE_ALPHA_MIN,
                num,
            );
            non_negative(&c.key("alpha_min"), lo)?;
            let hi = or_default(
                df,
                "viscosity.variable.alpha_max",
                va.alpha_max,
                defaults::VARIABLE_ALPHA_MAX,
                num,
            );
            positive(&c.key("alpha_max"), hi)?;
            if lo > hi {
                // Point at whichever of the two the case wrote (alpha_max if both).
                let at = if va.alpha_max.is_some() {
                    "alpha_max"
                } else {
                    "alpha_min"
                };
                return Err(c.key(at).err(format!(
                    "expected alpha_min <= alpha_max, found alpha_min = {lo}, alpha_max = {hi}"
                )));
            }
            df.push((
                "viscosity.variable decay l".into(),
                format!(
                    "{} (tau = h / (l c), Morris & Monaghan 1997)",
                    defaults::VARIABLE_ALPHA_DECAY
                ),
            ));
            Some(seawall_fluid::VariableAlpha {
                alpha_min: lo,
                alpha_max: hi,
                decay: defaults::VARIABLE_ALPHA_DECAY,
            })
        }
    };
    let alpha = if variable_alpha.is_some() {
        defaults::ALPHA // unused: each particle carries its own
    } else {
        or_default(df, "viscosity.alpha", alpha, defaults::ALPHA, num)
    };
    non_negative(&vc.key("alpha"), alpha)?;
    let beta = or_default(df, "viscosity.beta", beta, defaults::BETA, num);
    non_negative(&vc.key("beta"), beta)?;
    let balsara = or_default(df, "viscosity.balsara", balsara, defaults::BALSARA, |b| {
        b.to_string()
    });
    let artificial_stress = match &spec.artificial_stress {
        None => {
            df.push(("artificial_stress".into(), "off".into()));
            None
        }
        Some(st) => {
            let c = top.key("artificial_stress");
            let epsilon = or_default(
                df,
                "artificial_stress.epsilon",
                st.epsilon,
                defaults::ARTIFICIAL_STRESS_EPSILON,
                num,
            );
            positive(&c.key("epsilon"), epsilon)?;
            let n = or_default(
                df,
                "artificial_stress.exponent",
                st.exponent,
                defaults::ARTIFICIAL_STRESS_N,
                num,
            );
            if !(n.is_finite() && (1.0..=16.0).contains(&n) && n.fract() == 0.0) {
                return Err(c
                    .key("exponent")
                    .err(format!("expected an integer in [1, 16], found {n}")));
            }
            Some(seawall_fluid::ArtificialStress {
                epsilon,
                n: n as i32,
            })
        }
    };
    let eps = spec.xsph.as_ref().and_then(|x| x.eps);
    let xsph_eps = or_default(df, "xsph.eps", eps, defaults::XSPH_EPS, num);
    let (lo, hi) = defaults::XSPH_EPS_RANGE;
    in_range(
        &top.key("xsph").key("eps"),
        xsph_eps,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;
    let density = match or_default(df, "density", spec.density, defaults::DENSITY, |d| {
        match d {
            DensityChoice::Continuity => "continuity",
            DensityChoice::Summation => "summation",
        }
        .into()
    }) {
        DensityChoice::Continuity => DensityMode::Continuity,
        DensityChoice::Summation => DensityMode::Summation,
    };
    let density_diffusion = match &spec.density_diffusion {
        None => None,
        Some(d) => {
            let dc = top.key("density_diffusion");
            if density == DensityMode::Summation {
                return Err(dc.err(
                    "density diffusion acts on the continuity equation; with `density: \
                     summation` it would do nothing",
                ));
            }
            let delta = or_default(
                df,
                "density_diffusion.delta",
                d.delta,
                defaults::DIFFUSION_DELTA,
                num,
            );
            let (lo, hi) = defaults::DIFFUSION_DELTA_RANGE;
            if !(delta > lo && delta <= hi) {
                return Err(dc
                    .key("delta")
                    .err(format!("expected a number in ({lo}, {hi}], found {delta}")));
            }
            Some(seawall_fluid::DensityDiffusion {
                delta,
                hydrostatic: d.method == DiffusionChoice::Fourtakas,
            })
        }
    };

    // time
    let tc = top.key("time");
    let end = positive(&tc.key("end"), spec.time.end)?;
    let cfl = or_default(df, "time.cfl", spec.time.cfl, defaults::CFL, num);
    if !(cfl.is_finite() && cfl > 0.0 && cfl <= 1.0) {
        return Err(tc
            .key("cfl")
            .err(format!("expected a number in (0, 1], found {cfl}")));
    }
    let integrator = match or_default(
        df,
        "time.integrator",
        spec.time.integrator,
        defaults::INTEGRATOR,
        |i| {
            match i {
                IntegratorChoice::Leapfrog => "leapfrog",
                IntegratorChoice::PredictorCorrector => "predictor_corrector",
            }
            .into()
        },
    ) {
        IntegratorChoice::Leapfrog => IntegratorKind::Leapfrog,
        IntegratorChoice::PredictorCorrector => IntegratorKind::PredictorCorrector,
    };

    // output
    let oc = top.key("output");
    let (interval, fields) = match &spec.output {
        Some(o) => (o.interval, o.fields.clone()),
        None => (None, None),
    };
    let output_interval = match interval {
        Some(i) => {
            let c = oc.key("interval");
            positive(&c, i)?;
            if i > end {
                return Err(c.err(format!(
                    "expected at most time.end ({end}), found {i}: no frame would follow the first"
                )));
            }
            i
        }
        None => {
            let i = defaults::output_interval(end);
            df.push((
                "output.interval".into(),
                format!("{i} (time.end / {})", defaults::OUTPUT_FRAMES),
            ));
            i
        }
    };
    let output_fields = or_default(
        df,
        "output.fields",
        fields,
        defaults::OUTPUT_FIELDS.to_vec(),
        |f| {
            let names: Vec<&str> = f.iter().map(|x| x.name()).collect();
            format!("[{}]", names.join(", "))
        },
    );
    for (i, f) in output_fields.iter().enumerate() {
        if output_fields[..i].contains(f) {
            return Err(oc
                .key("fields")
                .idx(i)
                .err(format!("`{}` is listed twice", f.name())));
        }
    }

    // limits
    let band = spec.limits.as_ref().and_then(|l| l.density_band);
    let density_band = or_default(df, "limits.density_band", band, defaults::DENSITY_BAND, num);
    let bc = top.key("limits").key("density_band");
    if !(density_band.is_finite() && density_band > 1.0) {
        return Err(bc.err(format!("expected a number > 1, found {density_band}")));
    }
    let stop = spec.limits.as_ref().and_then(|l| l.stop_on_penetration);
    let stop_on_penetration = or_default(
        df,
        "limits.stop_on_penetration",
        stop,
        defaults::STOP_ON_PENETRATION,
        |b| b.to_string(),
    );

    // boundary
    let bdc = top.key("boundary");
    let (method, ratio, k, wall_viscosity) = match &spec.boundary {
        Some(b) => (b.method, b.spacing_ratio, b.k, b.wall_viscosity),
        None => (None, None, None, None),
    };
    let method = or_default(
        df,
        "boundary.method",
        method,
        defaults::BOUNDARY_METHOD,
        |m| {
            match m {
                BoundaryMethod::MonaghanKajtar => "monaghan_kajtar",
                BoundaryMethod::MonaghanKos => "monaghan_kos",
                BoundaryMethod::Adami => "adami",
            }
            .into()
        },
    );
    let method = match method {
        BoundaryMethod::MonaghanKajtar => seawall_boundary::BoundaryMethod::MonaghanKajtar,
        BoundaryMethod::MonaghanKos => seawall_boundary::BoundaryMethod::MonaghanKos,
        BoundaryMethod::Adami => seawall_boundary::BoundaryMethod::Adami,
    };
    if method == seawall_boundary::BoundaryMethod::Adami && density == DensityMode::Summation {
        return Err(bdc.key("method").err(
            "`adami` wall particles enter the continuity equation; with `density: summation` \
             they would be left out of the density: use `density: continuity`",
        ));
    }
    let wall_viscosity = if method == seawall_boundary::BoundaryMethod::Adami {
        or_default(
            df,
            "boundary.wall_viscosity",
            wall_viscosity,
            defaults::WALL_VISCOSITY,
            |b| b.to_string(),
        )
    } else if wall_viscosity.is_some() {
        return Err(bdc.key("wall_viscosity").err(
            "`wall_viscosity` acts between fluid and `adami` wall particles: leave it out with \
             the repulsive methods, or use `method: adami`",
        ));
    } else {
        false
    };
    let spacing_ratio = or_default(
        df,
        "boundary.spacing_ratio",
        ratio,
        defaults::SPACING_RATIO,
        num,
    );
    let (lo, hi) = defaults::SPACING_RATIO_RANGE;
    in_range(
        &bdc.key("spacing_ratio"),
        spacing_ratio,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;
    let k = match k {
        Some(BoundaryK::Value(k)) => Some(positive(&bdc.key("k"), k)?),
        Some(BoundaryK::Auto) | None => None,
    };

    // walls
    let wc = top.key("walls");
    let mut walls = Vec::new();
    for (i, w) in spec.walls.iter().flatten().enumerate() {
        walls.push(wall(&wc.idx(i), w, d, df, &base)?);
    }

    // bodies
    let bc = top.key("bodies");
    let mut bodies: Vec<BodySpec> = Vec::new();
    for (i, b) in spec.bodies.iter().flatten().enumerate() {
        let c = bc.idx(i);
        if bodies.iter().any(|o| o.name == b.name) {
            return Err(c.key("name").err(format!(
                "expected a name no other body has, found `{}` a second time",
                b.name
            )));
        }
        let around = Surroundings {
            fluid_depth: depth,
            gravity: g_abs,
            case_file: Path::new(file),
        };
        let spec = body(&c, b, d, &around, df)?;
        stroke_within_walls(&c, b, &spec, &walls, g_abs)?;
        bodies.push(spec);
    }

    // relaxation (its defaults need depth and c0, so they are resolved in `build`)
    let relaxation = match &spec.relaxation {
        None => None,
        Some(r) => {
            let xc = top.key("relaxation");
            let duration = match r.duration {
                Some(t) => Some(positive(&xc.key("duration"), t)?),
                None => None,
            };
            let damping_time = match r.damping_time {
                Some(t) => Some(positive(&xc.key("damping_time"), t)?),
                None => None,
            };
            let gc = xc.key("gates");
            let mut gates = Vec::new();
            for (i, w) in r.gates.iter().flatten().enumerate() {
                gates.push(wall(&gc.idx(i), w, d, df, &base)?);
            }
            Some(RelaxationSettings {
                duration,
                damping_time,
                gates,
                repulsive_gates: r.gate_force == Some(GateForce::MonaghanKos),
            })
        }
    };

    // checkpoint
    let cc = top.key("checkpoint");
    let (steps, minutes) = match &spec.checkpoint {
        Some(c) => (c.every_steps, c.every_minutes),
        None => (None, None),
    };
    let every_steps = match steps {
        Some(0) => {
            return Err(cc
                .key("every_steps")
                .err("expected an integer >= 1, found 0"));
        }
        Some(n) => Some(n),
        None => defaults::CHECKPOINT_EVERY_STEPS,
    };
    let every_minutes = match minutes {
        Some(m) => Some(positive(&cc.key("every_minutes"), m)?),
        None => {
            let m = defaults::CHECKPOINT_EVERY_MINUTES;
            df.push(("checkpoint.every_minutes".into(), num(&m)));
            Some(m)
        }
    };
    let checkpoint = CheckpointPolicy {
        every_steps,
        every_minutes,
    };

    // fluid regions
    let frc = top.key("fluid_regions");
    if spec.fluid_regions.is_empty() {
        return Err(frc.err("expected at least one fluid region, found an empty list"));
    }
    let mut regions = Vec::new();
    for (i, r) in spec.fluid_regions.iter().enumerate() {
        regions.push(region(&frc.idx(i), r, (d, dp, g_abs), df, i, &base)?);
    }

    // gauges (their positions are checked against the walls and the regions)
    let (lo, hi) = domain_box(&walls, &regions, d);
    let gc = top.key("gauges");
    let mut gauges: Vec<GaugeSettings> = Vec::new();
    for (i, g) in spec.gauges.iter().flatten().enumerate() {
        let c = gc.idx(i);
        if gauges.iter().any(|o| o.name == g.name) {
            return Err(c.key("name").err(format!(
                "expected a name no other gauge has, found `{}` a second time",
                g.name
            )));
        }
        let domain = Domain {
            lo: &lo,
            hi: &hi,
            dp,
        };
        gauges.push(gauge(
            &c,
            g,
            d,
            &domain,
            (output_interval, end),
            df,
            (&walls, &regions, &bodies),
        )?);
    }

    // diagnostics (the default follows the gauges)
    let intervals: Vec<f64> = gauges.iter().map(|g| g.interval).collect();
    let diagnostics_interval = match spec.diagnostics.as_ref().and_then(|x| x.interval) {
        Some(i) => {
            let ic = top.key("diagnostics").key("interval");
            positive(&ic, i)?;
            if i > end {
                return Err(ic.err(format!(
                    "expected at most time.end ({end}), found {i}: no sample would follow the \
                     first"
                )));
            }
            i
        }
        None => {
            let (i, rule) = defaults::diagnostics_interval(&intervals, output_interval);
            df.push(("diagnostics.interval".into(), format!("{i} ({rule})")));
            i
        }
    };
    let lc = top.key("diagnostics").key("circulation");
    let mut circulation_loops = Vec::new();
    for (i, l) in spec
        .diagnostics
        .iter()
        .flat_map(|x| x.circulation.iter().flatten())
        .enumerate()
    {
        let c = lc.idx(i);
        if d != 2 {
            return Err(c.err("circulation loops are 2D only (a circle in the plane)"));
        }
        let center = vector(&c.key("center"), &l.center, 2)?;
        let radius = positive(&c.key("radius"), l.radius)?;
        circulation_loops.push(([center[0], center[1]], radius));
    }

    // sponge
    let sponge = match &spec.sponge {
        None => None,
        Some(z) => {
            let zc = top.key("sponge");
            let x_start = finite(&zc.key("x_start"), z.x_start)?;
            let x_end = finite(&zc.key("x_end"), z.x_end)?;
            if x_end == x_start {
                return Err(zc.key("x_end").err(format!(
                    "expected a value other than x_start ({x_start}): the zone needs a length"
                )));
            }
            let sigma_max = or_default(
                df,
                "sponge.sigma_max",
                z.sigma_max,
                defaults::SPONGE_SIGMA_MAX,
                num,
            );
            positive(&zc.key("sigma_max"), sigma_max)?;
            Some(Sponge {
                x_start,
                x_end,
                sigma_max,
            })
        }
    };

    Ok(Settings {
        name,
        description: spec.description.clone(),
        dimension: d,
        dimension_place: dc.place(),
        dp,
        h_factor,
        kernel,
        rho0,
        sound,
        depth,
        gamma,
        alpha,
        beta,
        balsara,
        variable_alpha,
        artificial_stress,
        xsph_eps,
        density,
        density_diffusion,
        gravity,
        end,
        cfl,
        integrator,
        output_interval,
        output_fields,
        density_band,
        stop_on_penetration,
        spacing_ratio,
        wall_viscosity,
        boundary_method: method,
        k,
        walls,
        bodies,
        relaxation,
        checkpoint,
        regions,
        gauges,
        sponge,
        diagnostics_interval,
        circulation_loops,
        defaults,
    })
}

/// The case-file name of a kernel.
pub(crate) fn kernel_name(k: KernelChoice) -> &'static str {
    match k {
        KernelChoice::CubicSpline => "cubic_spline",
        KernelChoice::WendlandC2 => "wendland_c2",
        KernelChoice::Gaussian => "gaussian",
    }
}

/// One entry of `walls:` (or of `relaxation.gates:`) at `c`; defaults are recorded under
/// `c`'s path.
fn wall(
    c: &Ctx,
    w: &WallEntry,
    d: usize,
    df: &mut Vec<(String, String)>,
    base: &Path,
) -> R<WallSpec> {
    let present = [
        ("min", w.min.is_some()),
        ("max", w.max.is_some()),
        ("open_top", w.open_top.is_some()),
        ("points", w.points.is_some()),
        ("vertices", w.vertices.is_some()),
        ("triangles", w.triangles.is_some()),
        ("file", w.file.is_some()),
    ];
    let what = format!("a `{}` wall", w.kind.name());
    match w.kind {
        WallType::Tank => {
            reject_extra(c, &what, &present, &["type", "min", "max", "open_top"])?;
            let (min, max) = min_max(c, &w.min, &w.max, &what, d)?;
            let open_top = or_default(
                df,
                &join(&c.path, "open_top"),
                w.open_top,
                defaults::OPEN_TOP,
                bool::to_string,
            );
            Ok(WallSpec::Tank { min, max, open_top })
        }
        WallType::Polyline => {
            if d != 2 {
                return Err(c.key("type").err(
                    "`polyline` is a 2D wall but the case has dimension 3; use `mesh` in 3D",
                ));
            }
            if let Some(f) = &w.file {
                reject_extra(c, &what, &present, &["type", "file"])?;
                let fc = c.key("file");
                let points = geometry::read_polyline_csv(geometry_path(&fc, base, f)?)
                    .map_err(|e| fc.err(e.in_file(f.as_str()).to_string()))?;
                return Ok(WallSpec::Polyline { points });
            }
            reject_extra(c, &what, &present, &["type", "points"])?;
            let pc = c.key("points");
            let points = polyline(&pc, required(&pc, &w.points, &what)?)?;
            Ok(WallSpec::Polyline { points })
        }
        WallType::Mesh => {
            if d != 3 {
                return Err(c.key("type").err(
                    "`mesh` is a 3D wall but the case has dimension 2; use `polyline` in 2D",
                ));
            }
            if let Some(f) = &w.file {
                reject_extra(c, &what, &present, &["type", "file"])?;
                let fc = c.key("file");
                let mesh = geometry::read_stl(geometry_path(&fc, base, f)?)
                    .map_err(|e| fc.err(e.in_file(f.as_str()).to_string()))?;
                return Ok(mesh.into());
            }
            reject_extra(c, &what, &present, &["type", "vertices", "triangles"])?;
            let vc = c.key("vertices");
            let verts = points(&vc, required(&vc, &w.vertices, &what)?, 3, 3)?;
            let tc = c.key("triangles");
            let tris = required(&tc, &w.triangles, &what)?;
            if tris.is_empty() {
                return Err(tc.err("expected at least one triangle, found an empty list"));
            }
            for (j, t) in tris.iter().enumerate() {
                for (m, &v) in t.iter().enumerate() {
                    if v as usize >= verts.len() {
                        return Err(tc.idx(j).idx(m).err(format!(
                            "expected a vertex index below {} (the number of vertices), found {v}",
                            verts.len()
                        )));
                    }
                }
                if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                    return Err(tc.idx(j).err("expected three different vertex indices"));
                }
            }
            Ok(WallSpec::TriMesh {
                vertices: verts.iter().map(|p| triple(p)).collect(),
                triangles: tris.clone(),
            })
        }
    }
}

/// A 2D polyline given inline at `c`: at least two points, none repeating the one before,
/// not crossing itself ([`geometry::check_polyline`]).
fn polyline(c: &Ctx, pts: &[Vec<f64>]) -> R<Vec<[f64; 2]>> {
    let pts = points(c, pts, 2, 2)?;
    for (j, pq) in pts.windows(2).enumerate() {
        if pq[0] == pq[1] {
            return Err(c
                .idx(j + 1)
                .err("expected a point different from the one before"));
        }
    }
    let pts: Vec<[f64; 2]> = pts.iter().map(|p| pair(p)).collect();
    geometry::check_polyline(&pts).map_err(|e| c.err(e.to_string()))?;
    Ok(pts)
}

/// The path of a geometry file named at `c`, relative to the case file's directory `base`;
/// an error if it does not exist.
fn geometry_path(c: &Ctx, base: &Path, name: &str) -> R<PathBuf> {
    let path = base.join(name);
    if !path.is_file() {
        return Err(c.err(format!(
            "expected a geometry file (relative to the case file's directory), but {} does \
             not exist",
            path.display()
        )));
    }
    Ok(path)
}

/// What a body's motion law needs from the rest of the case.
struct Surroundings<'a> {
    /// `fluid.depth`, the default depth of a wave maker.
    fluid_depth: Option<f64>,
    /// The magnitude of gravity \[m/s^2\].
    gravity: f64,
    /// The case file: a law's `file` is relative to its folder.
    case_file: &'a Path,
}

/// One entry of `bodies:` at `c`.
fn body(
    c: &Ctx,
    b: &BodyEntry,
    d: usize,
    around: &Surroundings,
    df: &mut Vec<(String, String)>,
) -> R<BodySpec> {
    let what = format!("a `{}` body", b.shape.name());
    let present = [
        ("size", b.size.is_some()),
        ("points", b.points.is_some()),
        ("radius", b.radius.is_some()),
    ];
    let shape = match b.shape {
        BodyShapeKind::Box => {
            reject_extra(c, &what, &present, &["size"])?;
            let sc = c.key("size");
            let size = vector(&sc, required(&sc, &b.size, &what)?, d)?;
            for (k, x) in size.iter().enumerate() {
                positive(&sc.idx(k), *x)?;
            }
            BodyShape::Cuboid {
                half_extents: size.iter().map(|x| 0.5 * x).collect(),
            }
        }
        BodyShapeKind::ConvexHull => {
            reject_extra(c, &what, &present, &["points"])?;
            let pc = c.key("points");
            let pts = points(&pc, required(&pc, &b.points, &what)?, d + 1, d)?;
            BodyShape::ConvexHull { points: pts }
        }
        BodyShapeKind::Ball => {
            reject_extra(c, &what, &present, &["radius"])?;
            let rc = c.key("radius");
            BodyShape::Ball {
                radius: positive(&rc, *required(&rc, &b.radius, &what)?)?,
            }
        }
    };
    let rot_n = if d == 2 { 1 } else { 3 };
    let angles = |key: &str, v: &Option<Vec<f64>>| -> R<Vec<f64>> {
        let kc = c.key(key);
        match v {
            None => Ok(vec![0.0; rot_n]),
            Some(v) if v.len() != rot_n => Err(kc.err(format!(
                "expected {rot_n} entries ({}), found {}",
                if d == 2 {
                    "one angle about z"
                } else {
                    "a vector about x, y, z"
                },
                v.len()
            ))),
            Some(v) => {
                for (k, x) in v.iter().enumerate() {
                    finite(&kc.idx(k), *x)?;
                }
                Ok(v.clone())
            }
        }
    };
    let position = vector(&c.key("position"), &b.position, d)?;
    let rotation = angles("rotation", &b.rotation)?;
    let angular_velocity = angles("angular_velocity", &b.angular_velocity)?;
    let velocity = match &b.velocity {
        Some(v) => vector(&c.key("velocity"), v, d)?,
        None => vec![0.0; d],
    };
    let mass = match (b.mass, b.density) {
        (Some(_), Some(_)) => {
            return Err(c
                .key_token("density")
                .err("give `mass` or `density`, not both"));
        }
        (Some(m), None) => BodyMass::Mass(positive(&c.key("mass"), m)?),
        (None, Some(r)) => BodyMass::Density(positive(&c.key("density"), r)?),
        (None, None) => {
            return Err(c.err(format!("{what} needs `mass` [kg] or `density` [kg/m^3]")));
        }
    };
    let kind = or_default(
        df,
        &join(&c.path, "motion"),
        b.motion,
        MotionKind::Free,
        |_| "free".into(),
    );
    let motion_fields = [
        ("locked", b.locked.is_some()),
        ("times", b.times.is_some()),
        ("offsets", b.offsets.is_some()),
        ("law", b.law.is_some()),
    ];
    let motion = match (kind, &b.law) {
        (MotionKind::Free, _) => {
            reject_extra(c, "a `free` body", &motion_fields, &["locked"])?;
            let names: &[&str] = if d == 2 {
                &["x", "y", "rotation"]
            } else {
                &["x", "y", "z", "rx", "ry", "rz"]
            };
            let lc = c.key("locked");
            let mut locked = vec![false; names.len()];
            for (k, n) in b.locked.iter().flatten().map(|n| &n.0).enumerate() {
                match names.iter().position(|m| m == n) {
                    Some(j) => locked[j] = true,
                    None => {
                        return Err(lc
                            .idx(k)
                            .err(format!("expected {}, found `{n}`", one_of(names))));
                    }
                }
            }
            BodyMotion::Free {
                locked_translation: locked[..d].to_vec(),
                locked_rotation: locked[d..].to_vec(),
            }
        }
        (MotionKind::Fixed, _) => {
            if let Some((field, _)) = motion_fields.iter().find(|(_, present)| *present) {
                return Err(c.key_token(field).err(format!(
                    "a `fixed` body does not move: `{field}` is for `free` or `prescribed` bodies"
                )));
            }
            BodyMotion::Fixed
        }
        (MotionKind::Prescribed, Some(l)) => {
            let table = motion_fields
                .iter()
                .find(|(f, present)| *present && ["times", "offsets"].contains(f));
            if let Some((field, _)) = table {
                return Err(c
                    .key_token(field)
                    .err("give either `law` or the table `times` / `offsets`, not both"));
            }
            reject_extra(c, "a `prescribed` body", &motion_fields, &["law"])?;
            BodyMotion::Prescribed {
                law: law(&c.key("law"), l, d, around, df)?,
            }
        }
        (MotionKind::Prescribed, None) => {
            reject_extra(
                c,
                "a `prescribed` body",
                &motion_fields,
                &["times", "offsets"],
            )?;
            let what = "a `prescribed` body";
            let tc = c.key("times");
            let times = required(&tc, &b.times, what)?;
            if times.first() != Some(&0.0) {
                return Err(tc.err("expected times starting at 0"));
            }
            for (k, w) in times.windows(2).enumerate() {
                if w[1].is_nan() || w[1] <= w[0] {
                    return Err(tc.idx(k + 1).err("expected a time after the one before"));
                }
            }
            let oc = c.key("offsets");
            let offsets = points(&oc, required(&oc, &b.offsets, what)?, 1, d)?;
            if offsets.len() != times.len() {
                return Err(oc.err(format!(
                    "expected one offset per time ({}), found {}",
                    times.len(),
                    offsets.len()
                )));
            }
            BodyMotion::Prescribed {
                law: MotionLaw::Table {
                    times: times.clone(),
                    offsets,
                },
            }
        }
    };
    Ok(BodySpec {
        name: b.name.clone(),
        shape,
        position,
        rotation,
        mass,
        velocity,
        angular_velocity,
        motion,
    })
}

/// The `law:` of a prescribed body at `c`.
fn law(
    c: &Ctx,
    l: &LawEntry,
    d: usize,
    around: &Surroundings,
    df: &mut Vec<(String, String)>,
) -> R<MotionLaw> {
    let what = format!("a `{}` law", l.kind.name());
    if l.kind != LawType::File && around.gravity == 0.0 {
        return Err(c
            .key("type")
            .err(format!("{what} makes gravity waves, but gravity is zero")));
    }
    let present = [
        ("height", l.height.is_some()),
        ("period", l.period.is_some()),
        ("depth", l.depth.is_some()),
        ("direction", l.direction.is_some()),
        ("ramp_periods", l.ramp_periods.is_some()),
        ("file", l.file.is_some()),
    ];
    let allowed: &[&str] = match l.kind {
        LawType::Solitary => &["type", "height", "depth", "direction"],
        LawType::Regular => &[
            "type",
            "height",
            "period",
            "depth",
            "direction",
            "ramp_periods",
        ],
        LawType::File => &["type", "file", "direction"],
    };
    reject_extra(c, &what, &present, allowed)?;
    let dc = c.key("direction");
    let direction = match &l.direction {
        Some(v) => {
            let v = vector(&dc, v, d)?;
            if v.iter().all(|x| *x == 0.0) {
                return Err(dc.err("expected a non-zero direction"));
            }
            v
        }
        None => {
            let v = defaults::wave_direction(d);
            df.push((dc.path.clone(), format!("{} (along +x)", vec_text(&v))));
            v
        }
    };
    let given = |key: &str, v: Option<f64>| -> R<f64> {
        let kc = c.key(key);
        positive(&kc, *required(&kc, &v, &what)?)
    };
    let wave = |df: &mut Vec<(String, String)>| -> R<(f64, f64)> {
        let height = given("height", l.height)?;
        let kc = c.key("depth");
        let depth = match (l.depth, around.fluid_depth) {
            (Some(h), _) => positive(&kc, h)?,
            (None, Some(h)) => {
                df.push((kc.path.clone(), format!("{h} (fluid.depth)")));
                h
            }
            (None, None) => {
                return Err(kc.err(format!(
                    "missing: {what} needs the still-water depth at the paddle [m]; give it \
                     here or as `fluid.depth`"
                )));
            }
        };
        if height >= depth {
            return Err(c.key("height").err(format!(
                "expected a wave height below the depth ({depth} m), found {height}"
            )));
        }
        Ok((height, depth))
    };
    match l.kind {
        LawType::Solitary => {
            let (height, depth) = wave(df)?;
            Ok(MotionLaw::Solitary {
                height,
                depth,
                direction,
            })
        }
        LawType::Regular => {
            let (height, depth) = wave(df)?;
            let period = given("period", l.period)?;
            let ramp_periods = or_default(
                df,
                &join(&c.path, "ramp_periods"),
                l.ramp_periods,
                defaults::RAMP_PERIODS,
                num,
            );
            positive(&c.key("ramp_periods"), ramp_periods)?;
            Ok(MotionLaw::Regular {
                height,
                period,
                depth,
                direction,
                ramp_periods,
            })
        }
        LawType::File => {
            let fc = c.key("file");
            let name = required(&fc, &l.file, &what)?;
            let folder = around.case_file.parent().unwrap_or(Path::new(""));
            let path = folder.join(name);
            let (times, x) = series::read_displacement_csv(&path, name).map_err(|e| fc.err(e))?;
            // The body is at `position` at the first row, and moves by the change in
            // displacement along the unit direction.
            let norm = direction.iter().map(|u| u * u).sum::<f64>().sqrt();
            let x0 = x.first().copied().unwrap_or(0.0);
            let offsets = x
                .iter()
                .map(|xi| direction.iter().map(|u| (xi - x0) * u / norm).collect())
                .collect();
            Ok(MotionLaw::Table { times, offsets })
        }
    }
}

/// An error at the law (or the table) of body `b` at `c` if its prescribed motion takes its
/// shape out of the bounding box of the walls along an axis it moves on (a stroke that
/// leaves the domain); `g` is the magnitude of gravity.
fn stroke_within_walls(
    c: &Ctx,
    b: &BodyEntry,
    spec: &BodySpec,
    walls: &[WallSpec],
    g: f64,
) -> R<()> {
    let BodyMotion::Prescribed { law } = &spec.motion else {
        return Ok(());
    };
    if walls.is_empty() {
        return Ok(());
    }
    let lc = c.key(if b.law.is_some() { "law" } else { "offsets" });
    let d = spec.position.len();
    let (move_lo, move_hi) = Trajectory::new(law, d, g).map_err(|e| lc.err(e))?.bounds();
    let (shape_lo, shape_hi) = shape_bounds(spec, d);
    let (wall_lo, wall_hi) = domain_box(walls, &[], d);
    for a in 0..d {
        let (lo, hi) = (shape_lo[a] + move_lo[a], shape_hi[a] + move_hi[a]);
        let moves = move_lo[a] != 0.0 || move_hi[a] != 0.0;
        if moves && (lo < wall_lo[a] || hi > wall_hi[a]) {
            let axis = ["x", "y", "z"][a];
            return Err(lc.err(format!(
                "the body `{}` sweeps {axis} from {lo:.4} to {hi:.4} m over its motion (its \
                 shape at `position` moved by the law), outside the bounding box of the \
                 walls, {axis} from {} to {} m: move the body or shorten the stroke",
                spec.name, wall_lo[a], wall_hi[a]
            )));
        }
    }
    Ok(())
}

fn region(
    c: &Ctx,
    r: &RegionEntry,
    (d, dp, g): (usize, f64, f64),
    df: &mut Vec<(String, String)>,
    i: usize,
    base: &Path,
) -> R<Region> {
    let kind = r.shape;
    let sc = c.key("shape");
    if !kind.fits(d) {
        let fits: Vec<&str> = [
            ShapeKind::Rectangle,
            ShapeKind::Polygon,
            ShapeKind::Circle,
            ShapeKind::Ellipse,
            ShapeKind::Box,
            ShapeKind::Sphere,
            ShapeKind::Ellipsoid,
            ShapeKind::Solid,
        ]
        .into_iter()
        .filter(|s| s.fits(d))
        .map(ShapeKind::name)
        .collect();
        return Err(sc.err(format!(
            "`{}` is a {}D shape but the case has dimension {d}; {d}D shapes are {} \
             (and `still_water`)",
            kind.name(),
            5 - d,
            one_of(&fits).replace(" or ", " and ")
        )));
    }
    let present = [
        ("min", r.min.is_some()),
        ("max", r.max.is_some()),
        ("points", r.points.is_some()),
        ("center", r.center.is_some()),
        ("radius", r.radius.is_some()),
        ("semi_axes", r.semi_axes.is_some()),
        ("level", r.level.is_some()),
        ("bed", r.bed.is_some()),
        ("wave", r.wave.is_some()),
        ("file", r.file.is_some()),
    ];
    let what = format!("shape `{}`", kind.name());
    let shape = match kind {
        ShapeKind::Rectangle | ShapeKind::Box => {
            reject_extra(c, &what, &present, &["shape", "min", "max", "velocity"])?;
            let (min, max) = min_max(c, &r.min, &r.max, &what, d)?;
            Shape::Aabb { min, max }
        }
        ShapeKind::Circle | ShapeKind::Sphere => {
            reject_extra(
                c,
                &what,
                &present,
                &["shape", "center", "radius", "velocity"],
            )?;
            let cc = c.key("center");
            let center = vector(&cc, required(&cc, &r.center, &what)?, d)?;
            let rc = c.key("radius");
            let radius = positive(&rc, *required(&rc, &r.radius, &what)?)?;
            Shape::Ball { center, radius }
        }
        ShapeKind::Ellipse | ShapeKind::Ellipsoid => {
            reject_extra(
                c,
                &what,
                &present,
                &["shape", "center", "semi_axes", "velocity"],
            )?;
            let cc = c.key("center");
            let center = vector(&cc, required(&cc, &r.center, &what)?, d)?;
            let ac = c.key("semi_axes");
            let semi_axes = vector(&ac, required(&ac, &r.semi_axes, &what)?, d)?;
            for (a, x) in semi_axes.iter().enumerate() {
                positive(&ac.idx(a), *x)?;
            }
            Shape::Ellipsoid { center, semi_axes }
        }
        ShapeKind::Polygon => {
            reject_extra(c, &what, &present, &["shape", "points", "velocity"])?;
            let pc = c.key("points");
            let pts: Vec<[f64; 2]> = points(&pc, required(&pc, &r.points, &what)?, 3, 2)?
                .iter()
                .map(|p| pair(p))
                .collect();
            let n = pts.len();
            let twice_area: f64 = (0..n)
                .map(|k| {
                    let (a, b) = (pts[k], pts[(k + 1) % n]);
                    a[0] * b[1] - b[0] * a[1]
                })
                .sum();
            if twice_area.abs() <= f64::EPSILON * bbox_scale(&pts) {
                return Err(
                    pc.err("expected a polygon with non-zero area (the points are collinear)")
                );
            }
            Shape::Polygon { points: pts }
        }
        ShapeKind::Solid => {
            reject_extra(c, &what, &present, &["shape", "file", "velocity"])?;
            let fc = c.key("file");
            let f = required(&fc, &r.file, &what)?;
            let mesh = geometry::read_stl(geometry_path(&fc, base, f)?)
                .and_then(|m| geometry::check_closed(&m).map(|()| m))
                .map_err(|e| fc.err(e.in_file(f.as_str()).to_string()))?;
            Shape::Solid {
                surface: SurfaceIndex::new(&mesh),
            }
        }
        ShapeKind::StillWater => {
            let own = ["shape", "min", "max", "level", "bed", "wave", "velocity"];
            reject_extra(c, &what, &present, &own)?;
            let (min, max) = min_max(c, &r.min, &r.max, &what, d)?;
            let lc = c.key("level");
            let level = finite(&lc, *required(&lc, &r.level, &what)?)?;
            if level <= min[d - 1] {
                return Err(lc.err(format!(
                    "expected a level above the region's bottom, min[{}] = {}, found {level}",
                    d - 1,
                    min[d - 1]
                )));
            }
            let bc = c.key("bed");
            let bed = bed(&bc, required(&bc, &r.bed, &what)?, d, base)?;
            let wave = match &r.wave {
                None => None,
                Some(w) => {
                    // The crest's vertical line, through the middle of the box in 3D.
                    let mut at: Vec<f64> = (0..d).map(|a| 0.5 * (min[a] + max[a])).collect();
                    at[0] = w.crest;
                    Some((solitary(&c.key("wave"), w, level, &bed, &at)?, g))
                }
            };
            Shape::StillWater {
                min,
                max,
                level,
                bed,
                clearance: 0.5 * dp,
                wave,
            }
        }
    };

    let vc = c.key("velocity");
    let (v0, gradient) = match &r.velocity {
        None => {
            df.push((
                format!("fluid_regions[{i}].velocity"),
                format!("{} (at rest)", vec_text(&vec![defaults::VELOCITY; d])),
            ));
            (vec![defaults::VELOCITY; d], vec![vec![0.0; d]; d])
        }
        Some(VelocitySpec::Uniform(v)) => (vector(&vc, v, d)?, vec![vec![0.0; d]; d]),
        Some(VelocitySpec::Affine(a)) => {
            let v0 = vector(&vc.key("v0"), &a.v0, d)?;
            let gc = vc.key("gradient");
            if a.gradient.len() != d {
                return Err(gc.err(format!(
                    "expected a {d} x {d} matrix ({d} rows of {d}), found {} rows",
                    a.gradient.len()
                )));
            }
            let g = a
                .gradient
                .iter()
                .enumerate()
                .map(|(k, row)| vector(&gc.idx(k), row, d))
                .collect::<R<_>>()?;
            (v0, g)
        }
    };
    Ok(Region {
        shape,
        v0,
        gradient,
        place: c.place(),
    })
}

/// `bed:` at `c`: a profile from a polyline CSV or inline points (2D), or a surface from an
/// STL file (3D).
fn bed(c: &Ctx, b: &crate::schema::BedEntry, d: usize, base: &Path) -> R<Bed> {
    match (&b.file, &b.points, d) {
        (Some(_), Some(_), _) => Err(c
            .key_token("points")
            .err("give either `file` or `points`, not both")),
        (None, None, _) => {
            Err(c.err("expected `file` (a polyline CSV in 2D, an STL file in 3D) or `points` (2D)"))
        }
        (None, Some(pts), 2) => Ok(Bed::Profile(polyline(&c.key("points"), pts)?)),
        (None, Some(_), _) => Err(c
            .key("points")
            .err("inline `points` are a 2D profile; in 3D give an STL `file`")),
        (Some(f), None, 2) => {
            let fc = c.key("file");
            let pts = geometry::read_polyline_csv(geometry_path(&fc, base, f)?)
                .map_err(|e| fc.err(e.in_file(f.as_str()).to_string()))?;
            Ok(Bed::Profile(pts))
        }
        (Some(f), None, _) => {
            let fc = c.key("file");
            let mesh = geometry::read_stl(geometry_path(&fc, base, f)?)
                .map_err(|e| fc.err(e.in_file(f.as_str()).to_string()))?;
            Ok(Bed::Surface(SurfaceIndex::new(&mesh)))
        }
    }
}

/// `wave:` at `c` on still water at `level` over `bed`: the depth is the still-water
/// depth under the crest.
fn solitary(
    c: &Ctx,
    w: &crate::schema::WaveEntry,
    level: f64,
    bed: &Bed,
    at: &[f64],
) -> R<SolitaryWave> {
    match w.kind {
        WaveType::Solitary => {}
    }
    let hc = c.key("height");
    positive(&hc, w.height)?;
    let xc = c.key("crest");
    let crest = finite(&xc, w.crest)?;
    let dc = c.key("direction");
    if w.direction != 1.0 && w.direction != -1.0 {
        return Err(dc.err(format!(
            "expected 1 or -1 (travel towards +x or -x), found {}",
            w.direction
        )));
    }
    let Some((b, _)) = bed.height(at).filter(|(b, _)| *b < level) else {
        return Err(xc.err(format!(
            "expected a crest over water: the bed at x = {crest} is missing or above the \
             level {level}"
        )));
    };
    let depth = level - b;
    if w.height > depth {
        return Err(hc.err(format!(
            "expected a height below the still-water depth under the crest, {depth}, found {}",
            w.height
        )));
    }
    Ok(SolitaryWave {
        height: w.height,
        depth,
        crest,
        direction: w.direction,
    })
}

/// Points along the polyline `points` at most `step` apart, its vertices included, in order.
fn samples_along(points: &[[f64; 2]], step: f64) -> Vec<[f64; 2]> {
    let mut out = vec![points[0]];
    for s in points.windows(2) {
        let (a, b) = (s[0], s[1]);
        let n = ((b[0] - a[0]).hypot(b[1] - a[1]) / step).ceil().max(1.0) as usize;
        out.extend((1..=n).map(|k| {
            let t = k as f64 / n as f64;
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        }));
    }
    out
}

/// The squared size of a point set, for a relative zero-area test.
fn bbox_scale(pts: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let s = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    16.0 * s * s
}

/// The bounding box of the walls and the fluid regions in `d` dimensions: where gauges
/// may be.
fn domain_box(walls: &[WallSpec], regions: &[Region], d: usize) -> (Vec<f64>, Vec<f64>) {
    let mut lo = vec![f64::INFINITY; d];
    let mut hi = vec![f64::NEG_INFINITY; d];
    let mut add = |p: &[f64]| {
        for a in 0..d {
            let x = p.get(a).copied().unwrap_or(0.0);
            lo[a] = lo[a].min(x);
            hi[a] = hi[a].max(x);
        }
    };
    for w in walls {
        match w {
            WallSpec::Tank { min, max, .. } => {
                add(min);
                add(max);
            }
            WallSpec::Polyline { points } => points.iter().for_each(|p| add(p)),
            WallSpec::TriMesh { vertices, .. } => vertices.iter().for_each(|p| add(p)),
        }
    }
    for r in regions {
        let (a, b) = r.shape.bounds();
        add(&a);
        add(&b);
    }
    (lo, hi)
}

/// The domain gauges must lie in: its box, and the particle spacing.
struct Domain<'a> {
    lo: &'a [f64],
    hi: &'a [f64],
    dp: f64,
}

impl Domain<'_> {
    /// An error at `c` unless the first `p.len()` components of `p` lie in the box.
    fn check(&self, c: &Ctx, name: &str, p: &[f64]) -> R<()> {
        let n = p.len();
        for (a, x) in p.iter().enumerate() {
            if *x < self.lo[a] || *x > self.hi[a] {
                return Err(c.err(format!(
                    "gauge `{name}` at {} lies outside the domain, the bounding box {} to {} \
                     of the walls and fluid regions (component {a}: {x} not in [{}, {}])",
                    vec_text(p),
                    vec_text(&self.lo[..n]),
                    vec_text(&self.hi[..n]),
                    self.lo[a],
                    self.hi[a]
                )));
            }
        }
        Ok(())
    }
}

impl Domain<'_> {
    /// An error at `c` unless the panel of `width` across the unit `normal` at `centre`
    /// lies in the box: along axis `a` the segment (2D) or disc (3D) reaches
    /// `width / 2 * sqrt(1 - normal[a]^2)` either side of its centre.
    fn check_panel(&self, c: &Ctx, name: &str, centre: &[f64], normal: &[f64], w: f64) -> R<()> {
        let reach = |sign: f64| -> Vec<f64> {
            centre
                .iter()
                .zip(normal)
                .map(|(x, n)| x + sign * 0.5 * w * (1.0 - n * n).max(0.0).sqrt())
                .collect()
        };
        let (lo, hi) = (reach(-1.0), reach(1.0));
        for a in 0..centre.len() {
            if lo[a] < self.lo[a] || hi[a] > self.hi[a] {
                return Err(c.err(format!(
                    "panel `{name}` of width {w} at {} reaches {} to {}, outside the domain, \
                     the bounding box {} to {} of the walls and fluid regions (component \
                     {a}: [{}, {}] not in [{}, {}])",
                    vec_text(centre),
                    vec_text(&lo),
                    vec_text(&hi),
                    vec_text(self.lo),
                    vec_text(self.hi),
                    lo[a],
                    hi[a],
                    self.lo[a],
                    self.hi[a]
                )));
            }
        }
        Ok(())
    }
}

/// One entry of `gauges:` at `c`; `(output_interval, end)` give the default interval and
/// its upper bound.
fn gauge(
    c: &Ctx,
    g: &GaugeEntry,
    d: usize,
    domain: &Domain,
    (output_interval, end): (f64, f64),
    df: &mut Vec<(String, String)>,
    (walls, regions, bodies): (&[WallSpec], &[Region], &[BodySpec]),
) -> R<GaugeSettings> {
    let name = file_name(&c.key("name"), &g.name)?;
    let what = match g.kind {
        GaugeType::Elevation => "an `elevation` gauge",
        GaugeType::Pressure => "a `pressure` gauge",
        GaugeType::Panel => "a `panel` gauge",
        GaugeType::Front => "a `front` gauge",
        GaugeType::Runup => "a `runup` gauge",
        GaugeType::Force => "a `force` gauge",
    };
    let present = [
        ("x", g.x.is_some()),
        ("point", g.point.is_some()),
        ("min_fraction", g.min_fraction.is_some()),
        ("wall", g.wall.is_some()),
        ("body", g.body.is_some()),
        ("level", g.level.is_some()),
        ("beach", g.beach.is_some()),
        ("width", g.width.is_some()),
        ("normal", g.normal.is_some()),
        ("offset", g.offset.is_some()),
    ];
    let min_fraction = |df: &mut Vec<(String, String)>| -> R<f64> {
        let f = or_default(
            df,
            &join(&c.path, "min_fraction"),
            g.min_fraction,
            defaults::GAUGE_MIN_FRACTION,
            num,
        );
        if f.is_finite() && f > 0.0 && f <= 1.0 {
            Ok(f)
        } else {
            Err(c
                .key("min_fraction")
                .err(format!("expected a number in (0, 1], found {f}")))
        }
    };
    let common = ["name", "type", "interval"];
    let allowed =
        |own: &[&'static str]| -> Vec<&'static str> { common.iter().chain(own).copied().collect() };
    let kind = match g.kind {
        GaugeType::Elevation => {
            reject_extra(c, what, &present, &allowed(&["x"]))?;
            let xc = c.key("x");
            let column = match (required(&xc, &g.x, what)?, d) {
                (GaugeColumn::Number(x), 2) => vec![finite(&xc, *x)?],
                (GaugeColumn::Vector(v), 3) if v.len() == 2 => {
                    vec![finite(&xc.idx(0), v[0])?, finite(&xc.idx(1), v[1])?]
                }
                (GaugeColumn::Vector(v), 2) => {
                    return Err(xc.err(format!(
                        "expected one number, the x of the vertical line (the case has \
                         dimension 2), found a list of {}",
                        v.len()
                    )));
                }
                (GaugeColumn::Vector(v), _) => {
                    return Err(xc.err(format!(
                        "expected 2 entries [x, y], the vertical line's horizontal position \
                         (the case has dimension 3), found {}",
                        v.len()
                    )));
                }
                (GaugeColumn::Number(_), _) => {
                    return Err(xc.err(
                        "expected [x, y], the vertical line's horizontal position (the case \
                         has dimension 3), found one number",
                    ));
                }
            };
            domain.check(&xc, &name, &column)?;
            let mut point = column;
            point.push(0.0);
            GaugeSetting::Elevation {
                column: point,
                z_range: (domain.lo[d - 1], domain.hi[d - 1]),
                dz: defaults::GAUGE_DZ_PER_DP * domain.dp,
            }
        }
        GaugeType::Pressure => {
            reject_extra(c, what, &present, &allowed(&["point", "min_fraction"]))?;
            let pc = c.key("point");
            let point = vector(&pc, required(&pc, &g.point, what)?, d)?;
            domain.check(&pc, &name, &point)?;
            GaugeSetting::Pressure {
                point,
                min_fraction: min_fraction(df)?,
            }
        }
        GaugeType::Panel => {
            let own = ["point", "width", "normal", "offset", "min_fraction"];
            reject_extra(c, what, &present, &allowed(&own))?;
            let pc = c.key("point");
            let centre = vector(&pc, required(&pc, &g.point, what)?, d)?;
            let wc = c.key("width");
            let width = positive(&wc, *required(&wc, &g.width, what)?)?;
            let nc = c.key("normal");
            let normal = vector(&nc, required(&nc, &g.normal, what)?, d)?;
            let length = normal.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !(length.is_finite() && length > 0.0) {
                return Err(nc.err(format!(
                    "expected a non-zero vector (the wall's normal, into the fluid), found {}",
                    vec_text(&normal)
                )));
            }
            let normal: Vec<f64> = normal.iter().map(|x| x / length).collect();
            domain.check(&pc, &name, &centre)?;
            domain.check_panel(&wc, &name, &centre, &normal, width)?;
            let offset = or_default(
                df,
                &join(&c.path, "offset"),
                g.offset,
                defaults::GAUGE_PANEL_OFFSET_PER_DP * domain.dp,
                num,
            );
            non_negative(&c.key("offset"), offset)?;
            GaugeSetting::Panel {
                centre,
                normal,
                width,
                offset,
                spacing: defaults::GAUGE_PANEL_SPACING_PER_DP * domain.dp,
                min_fraction: min_fraction(df)?,
            }
        }
        GaugeType::Front => {
            if d != 2 {
                return Err(c.key("type").err(
                    "`front` is a 2D gauge (the surge front along x) but the case has \
                     dimension 3",
                ));
            }
            reject_extra(c, what, &present, &allowed(&[]))?;
            GaugeSetting::Front
        }
        GaugeType::Runup => {
            if d != 2 {
                return Err(c.key("type").err(
                    "`runup` is a 2D gauge (the shoreline on a polyline beach) but the case \
                     has dimension 3",
                ));
            }
            reject_extra(c, what, &present, &allowed(&["wall", "level", "beach"]))?;
            let wc = c.key("wall");
            let i = *required(&wc, &g.wall, what)?;
            let beach = match walls.get(i) {
                Some(WallSpec::Polyline { points }) => points,
                Some(_) => {
                    return Err(wc.err(format!(
                        "expected the index of a `polyline` wall (the beach); walls[{i}] is not \
                         a polyline"
                    )));
                }
                None => {
                    return Err(wc.err(format!(
                        "expected the index of a wall below {}, the number of walls, found {i}",
                        walls.len()
                    )));
                }
            };
            let lc = c.key("level");
            let level = match g.level {
                Some(l) => finite(&lc, l)?,
                None => {
                    let Some(l) = regions.iter().find_map(|r| match &r.shape {
                        Shape::StillWater { level, .. } => Some(*level),
                        _ => None,
                    }) else {
                        return Err(lc.err(
                            "required: the still-water level the run-up is measured from (no \
                             `still_water` region gives one)",
                        ));
                    };
                    df.push((
                        join(&c.path, "level"),
                        format!("{l} (the first still_water region's level)"),
                    ));
                    l
                }
            };
            let mut samples = samples_along(beach, defaults::RUNUP_SAMPLE_PER_DP * domain.dp);
            if let Some(range) = &g.beach {
                let bc = c.key("beach");
                let r = vector(&bc, range, 2)?;
                if r[0] >= r[1] {
                    return Err(bc.err(format!(
                        "expected [x_min, x_max] with x_min < x_max, found {}",
                        vec_text(&r)
                    )));
                }
                samples.retain(|p| r[0] <= p[0] && p[0] <= r[1]);
                if samples.is_empty() {
                    return Err(bc.err(format!(
                        "expected a range that meets the wall, walls[{i}]; none of it lies in \
                         x = {} to {}",
                        r[0], r[1]
                    )));
                }
            }
            GaugeSetting::Runup { samples, level }
        }
        GaugeType::Force => {
            reject_extra(c, what, &present, &allowed(&["body"]))?;
            let bc = c.key("body");
            let name = required(&bc, &g.body, what)?;
            let Some(body) = bodies.iter().position(|b| &b.name == name) else {
                let names: Vec<&str> = bodies.iter().map(|b| b.name.as_str()).collect();
                return Err(bc.err(format!(
                    "expected the name of a body in `bodies:` ({}), found `{name}`",
                    if names.is_empty() {
                        "the case has none".to_string()
                    } else {
                        names.join(", ")
                    }
                )));
            };
            GaugeSetting::Force { body }
        }
    };
    let ic = c.key("interval");
    let interval = match g.interval {
        Some(i) => {
            positive(&ic, i)?;
            if i > end {
                return Err(ic.err(format!(
                    "expected at most time.end ({end}), found {i}: no sample would follow the \
                     first"
                )));
            }
            i
        }
        None => {
            df.push((
                join(&c.path, "interval"),
                format!("{output_interval} (output.interval)"),
            ));
            output_interval
        }
    };
    Ok(GaugeSettings {
        name,
        interval,
        kind,
    })
}
