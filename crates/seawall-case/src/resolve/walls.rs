//! `boundary`, `walls` (and the walls of `relaxation.gates`) and `sponge`.

use seawall_boundary::{Sponge, WallSpec};
use seawall_fluid::DensityMode;
use std::path::{Path, PathBuf};

use super::Input;
use super::ctx::{
    Ctx, R, finite, in_range, min_max, num, or_default, pair, points, positive, reject_extra,
    required, triple,
};
use crate::de::join;
use crate::defaults;
use crate::geometry;
use crate::schema::{BoundaryK, BoundaryMethod, WallEntry, WallType};
use crate::settings::{BoundarySettings, Region};

/// `boundary:`, which needs `density`.
pub(super) fn boundary(
    i: &Input,
    density: DensityMode,
    df: &mut Vec<(String, String)>,
) -> R<BoundarySettings> {
    let (top, spec) = (&i.top, i.spec);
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
    let solids = [
        spec.walls.as_ref().map(Vec::len),
        spec.bodies.as_ref().map(Vec::len),
    ]
    .iter()
    .any(|n| n.unwrap_or(0) > 0);
    if method == seawall_boundary::BoundaryMethod::Adami
        && density == DensityMode::Summation
        && solids
    {
        let why = "`adami` wall particles enter the continuity equation; with `density: \
                   summation` they would be left out of the density: use `density: continuity`";
        return Err(match spec.boundary.as_ref().and_then(|b| b.method) {
            Some(_) => bdc.key("method").err(why),
            None => top.key("density").err(format!(
                "{why}, or a repulsive `boundary.method` (the default is `adami`)"
            )),
        });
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
    Ok(BoundarySettings {
        method,
        spacing_ratio,
        wall_viscosity,
        k,
    })
}

/// `walls:`.
pub(super) fn walls(i: &Input, df: &mut Vec<(String, String)>) -> R<Vec<WallSpec>> {
    let (top, spec, d, base) = (&i.top, i.spec, i.d, &i.base);
    let wc = top.key("walls");
    let mut walls = Vec::new();
    for (i, w) in spec.walls.iter().flatten().enumerate() {
        walls.push(wall(&wc.idx(i), w, d, df, base)?);
    }
    Ok(walls)
}

/// `sponge:`.
pub(super) fn sponge(i: &Input, df: &mut Vec<(String, String)>) -> R<Option<Sponge>> {
    let (top, spec) = (&i.top, i.spec);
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
    Ok(sponge)
}

/// One entry of `walls:` (or of `relaxation.gates:`) at `c`; defaults are recorded under
/// `c`'s path.
pub(super) fn wall(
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
pub(super) fn polyline(c: &Ctx, pts: &[Vec<f64>]) -> R<Vec<[f64; 2]>> {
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
pub(super) fn geometry_path(c: &Ctx, base: &Path, name: &str) -> R<PathBuf> {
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

/// The bounding box of the walls and the fluid regions in `d` dimensions: where gauges
/// may be.
pub(super) fn domain_box(walls: &[WallSpec], regions: &[Region], d: usize) -> (Vec<f64>, Vec<f64>) {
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
