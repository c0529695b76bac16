//! The particle fill: the fluid regions on the global lattice `(i + 1/2) dp`, each checked
//! against the tanks of the walls as it is filled.

use seawall_boundary::WallSpec;

use crate::bed::Bed;
use crate::error::{CaseError, vec_text};
use crate::settings::{Region, Shape};

/// Fills the regions on the global lattice `(i + 1/2) dp`: a point belongs to the first
/// region that contains it. Returns positions and velocities. A region whose particles
/// lie outside a tank of `walls` ([`outside_tanks`]), or that yields none, is an error at
/// the region.
#[allow(clippy::type_complexity)]
pub(crate) fn fill<const D: usize>(
    regions: &[Region],
    walls: &[WallSpec],
    dp: f64,
    file: &str,
    max_points: f64,
) -> Result<(Vec<[f64; D]>, Vec<[f64; D]>), CaseError> {
    let mut positions: Vec<[f64; D]> = Vec::new();
    let mut velocities: Vec<[f64; D]> = Vec::new();
    for (r, region) in regions.iter().enumerate() {
        let (lo, hi) = region.shape.bounds();
        let mut first = [0i64; D];
        let mut count = [0i64; D];
        let mut total = 1.0f64;
        for a in 0..D {
            let (l, h) = (
                lo.get(a).copied().unwrap_or(0.0),
                hi.get(a).copied().unwrap_or(0.0),
            );
            // Lattice indices whose points (i + 1/2) dp may fall in [l, h], with a margin.
            let i0 = (l / dp - 0.5).floor() - 1.0;
            let i1 = (h / dp - 0.5).ceil() + 1.0;
            if !(i0.abs() < 1e15 && i1.abs() < 1e15) {
                return Err(region.place.err(
                    file,
                    format!("the region lies too far from the origin for dp = {dp}"),
                ));
            }
            first[a] = i0 as i64;
            count[a] = (i1 - i0) as i64 + 1;
            total *= count[a] as f64;
        }
        if total > max_points {
            return Err(region.place.err(
                file,
                format!(
                    "the region spans {total:.3e} lattice points at dp = {dp}, more than the \
                     {:.0e} allowed; is dp right?",
                    max_points
                ),
            ));
        }
        let before = positions.len();
        let mut covered_by_earlier = false;
        let mut idx = first;
        'lattice: loop {
            let p: [f64; D] = std::array::from_fn(|a| (idx[a] as f64 + 0.5) * dp);
            if region.shape.contains(&p) {
                if regions[..r].iter().any(|q| q.shape.contains(&p)) {
                    covered_by_earlier = true;
                } else {
                    positions.push(p);
                    velocities.push(std::array::from_fn(|i| {
                        let row = region.gradient.get(i);
                        let gx: f64 = (0..D)
                            .map(|j| row.and_then(|g| g.get(j)).copied().unwrap_or(0.0) * p[j])
                            .sum();
                        region.v0.get(i).copied().unwrap_or(0.0)
                            + gx
                            + region.shape.own_velocity(&p, i)
                    }));
                }
            }
            // Next index, last axis fastest (lexicographic order).
            let mut a = D;
            loop {
                if a == 0 {
                    break 'lattice;
                }
                a -= 1;
                idx[a] += 1;
                if idx[a] < first[a] + count[a] {
                    break;
                }
                idx[a] = first[a];
            }
        }
        if positions.len() == before {
            let why = if covered_by_earlier {
                "all its lattice points already belong to earlier regions".to_owned()
            } else if let Some(why) = why_no_water(&region.shape, walls, dp) {
                why
            } else {
                format!(
                    "it contains no lattice point (points sit at (i + 1/2) * dp, dp = {dp}); it \
                     is smaller than dp or lies between lattice points"
                )
            };
            return Err(region
                .place
                .err(file, format!("the region yields no particles: {why}")));
        }
        if let Some(why) = outside_tanks(&positions[before..], walls) {
            return Err(region.place.err(file, why));
        }
        if positions.len() as f64 > max_points {
            return Err(region.place.err(
                file,
                format!(
                    "more than {:.0e} particles in all; is dp right?",
                    max_points
                ),
            ));
        }
    }
    Ok((positions, velocities))
}

/// Why some of a region's `particles` lie outside a tank of `walls`, if they do: how many,
/// where, and which tank. A particle is outside a tank beyond its faces, or above its top
/// if it is closed; above an open tank's walls it is the tank's (as the run counts it,
/// `Walls::escaped` of `seawall-boundary`). The faces are those of the case file, not the
/// first row of `adami` wall particles behind them, which the run's check allows for.
fn outside_tanks<const D: usize>(particles: &[[f64; D]], walls: &[WallSpec]) -> Option<String> {
    walls.iter().enumerate().find_map(|(w, wall)| {
        let WallSpec::Tank { min, max, open_top } = wall else {
            return None;
        };
        let open = |a: usize| *open_top && a == D - 1;
        let outside = |p: &&[f64; D]| {
            let held = (0..D).all(|a| min[a] <= p[a] && (p[a] <= max[a] || open(a)));
            let spilled = *open_top && p[D - 1] > max[D - 1];
            !(held || spilled)
        };
        let (mut n, mut lo, mut hi) = (0, [f64::INFINITY; D], [f64::NEG_INFINITY; D]);
        for p in particles.iter().filter(outside) {
            n += 1;
            for a in 0..D {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        (n > 0).then(|| {
            format!(
                "{n} of its {} particles lie outside the tank walls[{w}] ({} to {}{}), from {} \
                 to {}: move the region inside the walls",
                particles.len(),
                vec_text(min),
                vec_text(max),
                if *open_top { ", open top" } else { "" },
                vec_text(&lo),
                vec_text(&hi)
            )
        })
    })
}

/// Why still water (`shape`) holds no lattice point at `dp`, where a reason is found: its
/// box lies outside a tank of `walls`, or beyond its bed, or its bed lies above its level
/// (less the clearance) wherever the box reaches; `None` for other shapes and reasons.
fn why_no_water(shape: &Shape, walls: &[WallSpec], dp: f64) -> Option<String> {
    let Shape::StillWater {
        min,
        max,
        level,
        bed,
        clearance,
        ..
    } = shape
    else {
        return None;
    };
    let d = min.len();
    let boxed = format!("its box, {} to {},", vec_text(min), vec_text(max));
    for (w, wall) in walls.iter().enumerate() {
        if let WallSpec::Tank {
            min: t_lo,
            max: t_hi,
            ..
        } = wall
            && (0..d).any(|a| max[a] <= t_lo[a] || min[a] >= t_hi[a])
        {
            return Some(format!(
                "{boxed} lies outside the tank walls[{w}], {} to {}",
                vec_text(t_lo),
                vec_text(t_hi)
            ));
        }
    }
    let (b_lo, b_hi) = bed.extent();
    if let Some(a) = (0..d - 1).find(|&a| max[a] <= b_lo[a] || min[a] >= b_hi[a]) {
        let axis = ["x", "y"][a];
        return Some(format!(
            "{boxed} spans {axis} from {} to {}, beyond its bed, which spans {axis} from {} to \
             {}: the water must lie over its bed",
            min[a], max[a], b_lo[a], b_hi[a]
        ));
    }
    let (z, at) = lowest_bed(bed, &min[..d - 1], &max[..d - 1], dp)?;
    (z + clearance >= *level).then(|| {
        format!(
            "the region lies below its bed: the lowest point of the bed under {boxed} z = {z} \
             at {}, is not below the level {level} by the clearance dp / 2 = {clearance}",
            vec_text(&at)
        )
    })
}

/// The lowest elevation of `bed` over the horizontal box `lo`..`hi` and where it is, among
/// columns at most `dp` apart (and at most 1000 along an axis); `None` where the bed does not
/// reach under any of them.
fn lowest_bed(bed: &Bed, lo: &[f64], hi: &[f64], dp: f64) -> Option<(f64, Vec<f64>)> {
    let n: Vec<usize> = (0..lo.len())
        .map(|a| ((hi[a] - lo[a]) / dp).ceil().clamp(1.0, 1000.0) as usize)
        .collect();
    let at = |a: usize, k: usize| lo[a] + (k as f64 + 0.5) * (hi[a] - lo[a]) / n[a] as f64;
    let columns = n.iter().product::<usize>();
    (0..columns)
        .filter_map(|c| {
            let mut p: Vec<f64> = (0..lo.len())
                .map(|a| at(a, c / n[..a].iter().product::<usize>() % n[a]))
                .collect();
            p.push(0.0);
            let (z, _) = bed.height(&p)?;
            p.pop();
            Some((z, p))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The depth \[m\] of each particle of a fill on the lattice `(i + 1/2) dp` below the free
/// surface of its fluid column, along `down` (the direction of gravity, taken as the
/// lattice axis nearest it; zero gravity gives zeros): `(k + 1/2) dp` for a particle with
/// `k` particles above it without a gap, so that the surface lies half a spacing above
/// the top particle of the column. Computed from the particles themselves, so it holds
/// for any shape and for several regions, each column its own surface (a column behind a
/// gate its own top, still water over a sloping bed its still-water level).
pub(crate) fn column_depths<const D: usize>(
    positions: &[[f64; D]],
    dp: f64,
    down: &[f64; D],
) -> Vec<f64> {
    let Some(axis) = (0..D)
        .filter(|&a| down[a] != 0.0)
        .max_by(|&a, &b| down[a].abs().total_cmp(&down[b].abs()))
    else {
        return vec![0.0; positions.len()];
    };
    // Lattice index along gravity: 0 at the top of a column, growing downwards.
    let sign: i64 = if down[axis] < 0.0 { -1 } else { 1 };
    let index = |p: &[f64; D]| -> [i64; D] {
        std::array::from_fn(|a| {
            let i = (p[a] / dp - 0.5).round() as i64;
            if a == axis { sign * i } else { i }
        })
    };
    let keys: Vec<[i64; D]> = positions.iter().map(index).collect();
    let mut order: Vec<usize> = (0..positions.len()).collect();
    // Columns together, each from its top down.
    order.sort_unstable_by(|&a, &b| {
        let (ka, kb) = (&keys[a], &keys[b]);
        (0..D)
            .filter(|&d| d != axis)
            .map(|d| ka[d].cmp(&kb[d]))
            .find(|o| o.is_ne())
            .unwrap_or_else(|| ka[axis].cmp(&kb[axis]))
    });
    let mut depths = vec![0.0; positions.len()];
    let mut above = 0i64;
    for (n, &i) in order.iter().enumerate() {
        let continues = n > 0 && {
            let (prev, key) = (&keys[order[n - 1]], &keys[i]);
            (0..D).all(|d| d == axis || prev[d] == key[d]) && key[axis] == prev[axis] + 1
        };
        above = if continues { above + 1 } else { 0 };
        depths[i] = (above as f64 + 0.5) * dp;
    }
    depths
}
