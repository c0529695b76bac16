//! The particle fill: the fluid regions on the global lattice `(i + 1/2) dp`.

use crate::error::CaseError;
use crate::settings::Region;

/// Fills the regions on the global lattice `(i + 1/2) dp`: a point belongs to the first
/// region that contains it. Returns positions and velocities.
#[allow(clippy::type_complexity)]
pub(crate) fn fill<const D: usize>(
    regions: &[Region],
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
