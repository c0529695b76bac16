//! Numbers, points and gauges as `seawall check` prints them for people.

use seawall_boundary::rigid::Kinematics;
use seawall_case::GaugeKind;
pub use seawall_case::display::num;

/// A point as `(x, y)` or `(x, y, z)`, each coordinate by [`num`].
pub fn point(p: &[f64]) -> String {
    let parts: Vec<String> = p.iter().map(|&c| num(c)).collect();
    format!("({})", parts.join(", "))
}

/// What a gauge measures and where, in words.
pub fn gauge<const D: usize>(kind: &GaugeKind<D>, bodies: &[String]) -> String {
    match kind {
        GaugeKind::Elevation {
            column,
            z_range,
            dz,
        } => format!(
            "surface elevation on the vertical line through {}, read from z = {} to {} m every {} m",
            point(&column[..D - 1]),
            num(z_range.0),
            num(z_range.1),
            num(*dz)
        ),
        GaugeKind::Pressure {
            point: at,
            min_fraction,
        } => format!(
            "pressure at {} m (dry below a fluid fraction of {})",
            point(at),
            num(*min_fraction)
        ),
        GaugeKind::Panel {
            centre,
            normal,
            width,
            offset,
            ..
        } => format!(
            "mean pressure over a {} m panel centred at {} m, normal {}, read {} m into the fluid",
            num(*width),
            point(centre),
            point(normal),
            num(*offset)
        ),
        GaugeKind::Front => "surge front: the furthest fluid within 2h of the floor".into(),
        GaugeKind::Runup { samples, level } => format!(
            "run-up along the beach ({} samples), still-water level {} m",
            samples.len(),
            num(*level)
        ),
        GaugeKind::Force { body } => format!(
            "fluid force on body {}",
            bodies.get(*body).map_or("?", String::as_str)
        ),
    }
}

/// How a body moves, in words.
pub fn motion(k: &Kinematics) -> String {
    match k {
        Kinematics::Dynamic { .. } => "free".into(),
        Kinematics::Fixed => "fixed".into(),
        Kinematics::Prescribed { law, .. } => format!("prescribed: {law}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_read_coordinate_by_coordinate() {
        assert_eq!(point(&[0.5, 2.0]), "(0.5, 2)");
        assert_eq!(
            point(&[0.013000000000000001, -1.0, 31.32091952673165]),
            "(0.013, -1, 31.32)"
        );
    }
}
