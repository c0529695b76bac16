//! `gauges`: where each measures, checked against the domain (the walls' and the
//! regions' bounding box), and what it needs from the walls, regions and bodies.

use seawall_boundary::{BodySpec, WallSpec};

use super::Input;
use super::ctx::{
    Ctx, R, file_name, finite, non_negative, num, or_default, positive, reject_extra, required,
    vector,
};
use super::walls::domain_box;
use crate::de::join;
use crate::defaults;
use crate::error::vec_text;
use crate::schema::{GaugeColumn, GaugeEntry, GaugeType};
use crate::settings::{GaugeSetting, GaugeSettings, Region, Shape};

/// `gauges:` (their positions are checked against the walls and the regions); `dp` sets
/// their sampling steps, `(output_interval, end)` give the default interval and its upper
/// bound.
pub(super) fn gauges(
    i: &Input,
    (walls, regions, bodies): (&[WallSpec], &[Region], &[BodySpec]),
    dp: f64,
    (output_interval, end): (f64, f64),
    df: &mut Vec<(String, String)>,
) -> R<Vec<GaugeSettings>> {
    let (top, spec, d) = (&i.top, i.spec, i.d);
    let (lo, hi) = domain_box(walls, regions, d);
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
            (walls, regions, bodies),
        )?);
    }
    Ok(gauges)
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
            let step = defaults::RUNUP_SAMPLE_PER_DP * domain.dp;
            let n = sample_count(beach, step);
            let cap = defaults::MAX_LATTICE_POINTS;
            if n.is_nan() || n > cap {
                return Err(wc.err(format!(
                    "expected a beach of at most {cap:.0e} samples dp / 4 apart; walls[{i}] \
                     gives {n:.1e} at dp = {:e}: is dp right?",
                    domain.dp
                )));
            }
            let mut samples = samples_along(beach, step);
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

/// How many points [`samples_along`] gives (as a float, which does not overflow).
fn sample_count(points: &[[f64; 2]], step: f64) -> f64 {
    let segments: f64 = points
        .windows(2)
        .map(|s| {
            ((s[1][0] - s[0][0]).hypot(s[1][1] - s[0][1]) / step)
                .ceil()
                .max(1.0)
        })
        .sum();
    1.0 + segments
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
