//! What `seawall check` warns about: settings a scene does not need ("model no more than a
//! scene needs").

use std::collections::{BTreeSet, HashMap};

use seawall_boundary::{BodyMotion, WallSpec};
use seawall_case::{GaugeKind, Scene};

/// `seawall check` warns when c0 exceeds the expected flow speed by more than this factor.
/// Monaghan (2002) takes c0 about 10 times the largest speed expected in the flow (after eq
/// 35), which keeps the density variation near M^2 = 1 % (Monaghan 1994); twice that is
/// left as margin for speeds the estimate misses.
pub const C0_RATIO_WARNING: f64 = 20.0;

/// The flow speed a scene can be expected to reach \[m/s\]: free fall over the fluid's depth,
/// `sqrt(2 |g| H)`, or the fastest initial fluid or body velocity where that is larger.
pub fn expected_speed<const D: usize>(scene: &Scene<D>) -> f64 {
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let g = norm(&scene.params.gravity);
    let fall = (2.0 * g * scene.depth).sqrt();
    let fluid = scene.velocities.iter().map(|v| norm(v)).fold(0.0, f64::max);
    let bodies = scene
        .bodies
        .iter()
        .map(|b| norm(&b.velocity))
        .fold(0.0, f64::max);
    fall.max(fluid).max(bodies)
}

/// The warnings `seawall check` prints for `scene`: a speed of sound far above what the flow
/// needs (which only shortens the time step), and a fixed body no `force` gauge reads (a wall
/// of the same shape does the same without the body's reaction sums).
pub fn warnings<const D: usize>(scene: &Scene<D>) -> Vec<String> {
    let mut out = Vec::new();
    let c0 = scene.params.c0;
    let speed = expected_speed(scene);
    if speed > 0.0 && c0 > C0_RATIO_WARNING * speed {
        let body_moves = scene
            .bodies
            .iter()
            .any(|b| b.velocity.iter().any(|v| *v != 0.0));
        out.push(format!(
            "c0 = {c0:.4} m/s is {:.0} times the expected flow speed {speed:.4} m/s (free fall \
             over the depth, or the fastest initial velocity); about 10 times keeps the density \
             within 1 %, and the time step grows as 1/c0, so a smaller c0 runs faster{}",
            c0 / speed,
            if body_moves {
                "; a body entering the water throws jets faster than itself, which this \
                 estimate leaves out (Wagner 1932: (pi/2) V cot(deadrise) at a wedge's spray root)"
            } else {
                ""
            }
        ));
    }
    for (i, b) in scene.bodies.iter().enumerate() {
        let read = scene
            .gauges
            .iter()
            .any(|g| matches!(g.kind, GaugeKind::Force { body } if body == i));
        if matches!(b.motion, BodyMotion::Fixed) && !read {
            out.push(format!(
                "body `{}` never moves and no `force` gauge reads it: a wall of the same shape \
                 (a closed polyline in 2D, an STL mesh in 3D) does the same without the body's \
                 reaction sums",
                b.name
            ));
        }
    }
    if let Some(layers) = uniform_across_y(scene) {
        out.push(format!(
            "the scene is the same in every plane y = const (tank walls with one y range, \
             fluid filling it in {layers} layers, no bodies, gravity and velocities without a \
             y part): a 2D case in (x, z) gives the same flow with {layers} times fewer \
             particles"
        ));
    }
    out
}

/// For a 3D scene that does not vary across y, the number of fluid particle layers across
/// it; `None` otherwise, or in 2D. Uniform means: walls that are all tanks with one y
/// range, no bodies, gravity and every initial velocity without a y component, and the
/// fluid in whole columns across that range (the same y layers at every (x, z)).
pub fn uniform_across_y<const D: usize>(scene: &Scene<D>) -> Option<usize> {
    if D != 3 || !scene.bodies.is_empty() || scene.walls.is_empty() {
        return None;
    }
    let mut range = None;
    for w in &scene.walls {
        let WallSpec::Tank { min, max, .. } = w else {
            return None;
        };
        match range {
            None => range = Some((min[1], max[1])),
            Some(r) if r == (min[1], max[1]) => {}
            Some(_) => return None,
        }
    }
    let (y0, y1) = range?;
    let dp = scene.params.dp;
    if scene.params.gravity[1] != 0.0 || scene.velocities.iter().any(|v| v[1] != 0.0) {
        return None;
    }
    // Positions on a lattice of dp: key them by tenths of dp.
    let key = |c: f64| (c / dp * 10.0).round() as i64;
    let mut columns: HashMap<(i64, i64), BTreeSet<i64>> = HashMap::new();
    for p in &scene.positions {
        columns
            .entry((key(p[0]), key(p[2])))
            .or_default()
            .insert(key(p[1]));
    }
    let mut sets = columns.values();
    let first = sets.next()?;
    let (lo, hi) = (
        *first.first()? as f64 * dp / 10.0,
        *first.last()? as f64 * dp / 10.0,
    );
    let spans = lo - y0 < dp && y1 - hi < dp;
    (spans && sets.all(|s| s == first)).then_some(first.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    const TANK: &str = "version: 1
dimension: 2
resolution: { dp: 0.02 }
time: { end: 0.1 }
walls:
  - { type: tank, min: [0, 0], max: [1, 0.5] }
bodies:
  - { name: pillar, shape: box, size: [0.05, 0.2], position: [0.6, 0.1], mass: 1, motion: fixed }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }
";

    fn scene(sets: &[&str]) -> Scene<2> {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        seawall_case::parse_str(TANK, "tank.yaml", &sets)
            .unwrap()
            .build::<2>()
            .unwrap()
    }

    #[test]
    fn a_fast_sound_speed_and_an_unread_fixed_body_are_flagged() {
        // The default c0 = 10 sqrt(g H) is 7.1 times sqrt(2 g H): no warning about it.
        let s = scene(&[]);
        let v = expected_speed(&s);
        assert!((v - (2.0 * 9.81 * 0.4_f64).sqrt()).abs() < 1e-9, "{v}");
        let w = warnings(&s);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].contains("body `pillar` never moves"), "{w:?}");
        // A force gauge on the body, and c0 = 100 m/s, 36 times sqrt(2 g H).
        let s = scene(&[
            "gauges=[{name: f, type: force, body: pillar}]",
            "fluid.coef_sound=null",
            "fluid.c0=100",
        ]);
        let w = warnings(&s);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].starts_with("c0 = 100.0000 m/s is 36 times"), "{w:?}");
        assert!(!w[0].contains("jets"), "{w:?}");
        // A body moving into the water: the warning says what the estimate leaves out.
        let s = scene(&[
            "fluid.coef_sound=null",
            "fluid.c0=100",
            "bodies[0].motion=free",
            "bodies[0].velocity=[0, -1]",
        ]);
        let w = warnings(&s);
        assert!(w[0].contains("jets faster than itself"), "{w:?}");
        // A fluid moving at 10 m/s raises the expected speed past c0 / 20.
        let s = scene(&[
            "fluid.coef_sound=null",
            "fluid.c0=100",
            "fluid_regions[0].velocity=[10, 0]",
        ]);
        assert_eq!(expected_speed(&s), 10.0);
        assert!(warnings(&s).iter().all(|w| !w.starts_with("c0")));
    }

    fn scene_3d(sets: &[&str]) -> Scene<3> {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let text = include_str!("../../../cases/dam_break_3d.yaml");
        seawall_case::parse_str(text, "dam_break_3d.yaml", &sets)
            .unwrap()
            .build::<3>()
            .unwrap()
    }

    #[test]
    fn a_3d_scene_uniform_across_y_is_flagged_and_one_that_is_not_is_not() {
        let coarse = "resolution.dp=0.02";
        let s = scene_3d(&[coarse]);
        let layers = uniform_across_y(&s);
        assert!(layers.is_some_and(|n| n >= 2), "{layers:?}");
        assert!(
            warnings(&s)
                .iter()
                .any(|w| w.contains("a 2D case in (x, z)"))
        );
        // A column narrower than the tank, a sideways velocity, a body: not uniform.
        let s = scene_3d(&[coarse, "fluid_regions[0].max=[0.2, 0.15, 0.4]"]);
        assert_eq!(uniform_across_y(&s), None);
        let s = scene_3d(&[coarse, "fluid_regions[0].velocity=[0, 0.1, 0]"]);
        assert_eq!(uniform_across_y(&s), None);
        assert_eq!(uniform_across_y(&scene(&[])), None);
    }
}
