//! What the analyses read from the scene a case builds: the tank, the still-water level,
//! the bodies and the gauges, so that an edited case file changes the analysis with it
//! (or stops it with an error) instead of leaving it comparing the old set-up.

use seawall_boundary::{BodyMass, BodyShape, BodySpec, WallSpec};
use seawall_case::{Gauge, GaugeKind, Scene};

use crate::error::{ValidateError, cannot_analyse};

/// The lower and upper corners of the scene's tank, its first `tank` wall.
pub fn tank<const D: usize>(scene: &Scene<D>) -> Result<(&[f64], &[f64]), ValidateError> {
    scene
        .walls
        .iter()
        .find_map(|w| match w {
            WallSpec::Tank { min, max, .. } => Some((min.as_slice(), max.as_slice())),
            _ => None,
        })
        .ok_or_else(|| cannot_analyse(format!("{}: the case has no tank", scene.name)))
}

/// The still-water level \[m\]: the tank's floor plus the case's `fluid.depth`, which must
/// be the fill's (its top within a spacing of the level). Of a scene before its run, which
/// takes the particles out of it.
pub fn still_water_level<const D: usize>(scene: &Scene<D>) -> Result<f64, ValidateError> {
    let floor = tank(scene)?.0[D - 1];
    let level = floor + scene.depth;
    let top = scene
        .positions
        .iter()
        .map(|p| p[D - 1])
        .fold(f64::NEG_INFINITY, f64::max)
        + 0.5 * scene.params.dp;
    if (top - level).abs() > scene.params.dp {
        return Err(cannot_analyse(format!(
            "{}: the still water's top is at {top} m but fluid.depth puts the level at {level} \
             m: give fluid.depth as the still-water depth",
            scene.name
        )));
    }
    Ok(level)
}

/// The body called `name`.
pub fn body<'a, const D: usize>(
    scene: &'a Scene<D>,
    name: &str,
) -> Result<&'a BodySpec, ValidateError> {
    scene
        .bodies
        .iter()
        .find(|b| b.name == name)
        .ok_or_else(|| cannot_analyse(format!("{}: no body `{name}`", scene.name)))
}

/// The size \[m\] of a box body along each axis.
pub fn box_size(body: &BodySpec) -> Result<Vec<f64>, ValidateError> {
    match &body.shape {
        BodyShape::Cuboid { half_extents } => Ok(half_extents.iter().map(|h| 2.0 * h).collect()),
        _ => Err(cannot_analyse(format!("body `{}`: not a box", body.name))),
    }
}

/// The density \[kg/m^3\] of a box body.
pub fn box_density(body: &BodySpec) -> Result<f64, ValidateError> {
    match body.mass {
        BodyMass::Density(rho) => Ok(rho),
        BodyMass::Mass(m) => Ok(m / box_size(body)?.iter().product::<f64>()),
    }
}

/// The gauge called `name`.
pub fn gauge<'a, const D: usize>(
    scene: &'a Scene<D>,
    name: &str,
) -> Result<&'a Gauge<D>, ValidateError> {
    scene
        .gauges
        .iter()
        .find(|g| g.name == name)
        .ok_or_else(|| cannot_analyse(format!("{}: no gauge `{name}`", scene.name)))
}

/// Where the gauge called `name` reads: the point of its vertical line (the last
/// coordinate 0) for an elevation gauge, the point or panel centre for a pressure gauge.
pub fn gauge_point<const D: usize>(
    scene: &Scene<D>,
    name: &str,
) -> Result<[f64; D], ValidateError> {
    match &gauge(scene, name)?.kind {
        GaugeKind::Elevation { column, .. } => Ok(*column),
        GaugeKind::Pressure { point, .. } => Ok(*point),
        GaugeKind::Panel { centre, .. } => Ok(*centre),
        _ => Err(cannot_analyse(format!(
            "{}: gauge `{name}` reads no point (not an elevation, pressure or panel gauge)",
            scene.name
        ))),
    }
}

/// The names of the gauges that `is` picks, in the case's order.
pub fn gauges_where<const D: usize>(
    scene: &Scene<D>,
    is: impl Fn(&GaugeKind<D>) -> bool,
) -> Vec<&str> {
    scene
        .gauges
        .iter()
        .filter(|g| is(&g.kind))
        .map(|g| g.name.as_str())
        .collect()
}
