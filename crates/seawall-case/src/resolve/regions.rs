//! `fluid_regions`: their shapes (still water over a bed, with its wave) and initial
//! velocities.

use seawall_fluid::waves::SolitaryWave;
use std::path::Path;

use super::Input;
use super::ctx::{Ctx, R, finite, min_max, pair, points, positive, reject_extra, required, vector};
use super::walls::{geometry_path, polyline};
use crate::bed::{Bed, SurfaceIndex};
use crate::de::one_of;
use crate::defaults;
use crate::error::vec_text;
use crate::geometry;
use crate::schema::{RegionEntry, ShapeKind, VelocitySpec, WaveType};
use crate::settings::{FluidSettings, Region, Shape};

/// `fluid_regions:`, at least one.
pub(super) fn regions(
    i: &Input,
    fluid: &FluidSettings,
    df: &mut Vec<(String, String)>,
) -> R<Vec<Region>> {
    let (top, spec, d, base) = (&i.top, i.spec, i.d, &i.base);
    let (dp, g_abs) = (fluid.dp, fluid.g_abs());
    let frc = top.key("fluid_regions");
    if spec.fluid_regions.is_empty() {
        return Err(frc.err("expected at least one fluid region, found an empty list"));
    }
    let mut regions = Vec::new();
    for (i, r) in spec.fluid_regions.iter().enumerate() {
        regions.push(region(&frc.idx(i), r, (d, dp, g_abs), df, i, base)?);
    }
    Ok(regions)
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
