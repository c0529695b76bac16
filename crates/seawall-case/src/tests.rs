//! Unit tests: parsing, defaults, overrides, fill counts, velocities.

use super::*;
use crate::schema::{KernelChoice, VelocitySpec};
use seawall_fluid::{DensityMode, IntegratorKind, KernelKind};
use std::f64::consts::PI;

const DAM_2D: &str = include_str!("../../../cases/dam_break_2d.yaml");
const DAM_3D: &str = include_str!("../../../cases/dam_break_3d.yaml");

/// The smallest valid 2D case: everything else is defaulted.
const MINI: &str = "version: 1
dimension: 2
resolution: { dp: 0.01 }
time: { end: 0.5 }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.2, 0.4] }
";

fn ov(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn err(text: &str, overrides: &[&str]) -> String {
    match parse_str(text, "t.yaml", &ov(overrides)) {
        Ok(case) => match case.dimension() {
            2 => case.build::<2>().map(|_| ()),
            _ => case.build::<3>().map(|_| ()),
        }
        .expect_err("expected an error")
        .to_string(),
        Err(e) => e.to_string(),
    }
}

fn default_of<'a>(scene_defaults: &'a [(String, String)], key: &str) -> Option<&'a str> {
    scene_defaults
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

#[test]
fn dam_break_2d_parses_and_fills_40_by_80() {
    let case = parse_str(DAM_2D, "cases/dam_break_2d.yaml", &[]).unwrap();
    assert_eq!(case.dimension(), 2);
    assert_eq!(case.name(), "dam_break_2d");
    let s = case.build::<2>().unwrap();
    let dp = 0.05715 / 40.0;
    assert_eq!(s.params.dp, 0.00142875);
    assert!((s.params.dp - dp).abs() < 1e-15);
    assert_eq!(s.positions.len(), 3200);
    assert_eq!(s.velocities.len(), 3200);
    assert!(s.velocities.iter().all(|v| *v == [0.0, 0.0]));
    // First particle dp/2 from both walls; lexicographic order, last axis fastest.
    assert!((s.positions[0][0] - dp / 2.0).abs() < 1e-15);
    assert!((s.positions[0][1] - dp / 2.0).abs() < 1e-15);
    assert!((s.positions[1][1] - 1.5 * dp).abs() < 1e-15);
    assert!((s.positions[80][0] - 1.5 * dp).abs() < 1e-15);
    let xmax = s.positions.iter().map(|p| p[0]).fold(0.0, f64::max);
    assert!((xmax - 39.5 * dp).abs() < 1e-12);
    // Derived values.
    assert!((s.depth - 0.1143).abs() < 1e-12, "depth {}", s.depth);
    assert!((s.params.c0 - 10.0 * (9.81f64 * 0.1143).sqrt()).abs() < 1e-9);
    assert!((s.boundary.k - 9.81 * 0.1143).abs() < 1e-9);
    assert_eq!(s.boundary.spacing_ratio, 2.0);
    assert!((s.params.h - 1.3 * dp).abs() < 1e-15);
    assert!((s.mass - 1000.0 * dp * dp).abs() < 1e-15);
    assert_eq!(s.params.kernel, KernelKind::CubicSpline);
    assert_eq!(s.params.density, DensityMode::Continuity);
    assert_eq!(s.params.integrator, IntegratorKind::Leapfrog);
    assert_eq!(s.params.gravity, [0.0, -9.81]);
    assert_eq!(s.end_time, 0.175);
    assert_eq!(s.output_interval, 0.005);
    assert_eq!(
        s.output_fields,
        vec![
            OutputField::Velocity,
            OutputField::Density,
            OutputField::Pressure
        ]
    );
    assert_eq!(
        s.walls,
        vec![seawall_boundary::WallSpec::Tank {
            min: vec![0.0, 0.0],
            max: vec![0.3429, 0.1715],
            open_top: true
        }]
    );
    // The column starts hydrostatic: no relaxation.
    assert!(s.relaxation.is_none());
    // Everything the case sets is physics, geometry, resolution and output: the method is
    // the defaults', and the fill decides the depth.
    let keys: Vec<&str> = s.defaults_applied.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(
        keys,
        [
            "resolution.h_factor",
            "kernel",
            "fluid.coef_sound",
            "viscosity.form",
            "viscosity.variable",
            "viscosity.alpha",
            "viscosity.beta",
            "viscosity.balsara",
            "artificial_stress",
            "xsph.eps",
            "density",
            "density_diffusion.method",
            "density_diffusion.delta",
            "time.cfl",
            "time.integrator",
            "boundary.method",
            "boundary.wall_viscosity",
            "boundary.spacing_ratio",
            "fluid.depth",
            "fluid.c0",
            "boundary.k"
        ]
    );
}

#[test]
fn dam_break_3d_fills_10_by_15_by_20() {
    let case = parse_str(DAM_3D, "cases/dam_break_3d.yaml", &[]).unwrap();
    assert_eq!(case.dimension(), 3);
    let s = case.build::<3>().unwrap();
    assert_eq!(s.positions.len(), 3000);
    assert!((s.depth - 0.4).abs() < 1e-12);
    assert_eq!(s.params.gravity, [0.0, 0.0, -9.81]);
    assert!((s.mass - 1000.0 * 0.02f64.powi(3)).abs() < 1e-15);
    assert!(s.relaxation.is_none());
    let e = case.build::<2>().unwrap_err();
    assert!(
        e.to_string()
            .contains("dimension: the case has dimension 3"),
        "{e}"
    );
}

#[test]
fn defaults_fill_every_optional_field() {
    let case = parse_str(MINI, "dir/mini_case.yaml", &[]).unwrap();
    assert_eq!(case.name(), "mini_case");
    let s = case.build::<2>().unwrap();
    assert_eq!(s.positions.len(), 20 * 40);
    let p = &s.params;
    assert_eq!(p.h, defaults::H_FACTOR * 0.01);
    assert_eq!(p.kernel, KernelKind::CubicSpline);
    assert_eq!(p.rho0, defaults::RHO0);
    assert_eq!(p.gamma, defaults::GAMMA);
    assert_eq!(p.alpha, defaults::ALPHA);
    assert_eq!(p.beta, defaults::BETA);
    assert_eq!(p.xsph_eps, defaults::XSPH_EPS);
    assert_eq!(p.balsara, defaults::BALSARA);
    assert_eq!(p.variable_alpha, None);
    assert_eq!(p.artificial_stress, None);
    assert_eq!(p.cfl, defaults::CFL);
    assert_eq!(p.density_band, defaults::DENSITY_BAND);
    assert_eq!(p.gravity, defaults::GRAVITY_2D);
    assert!((s.depth - 0.4).abs() < 1e-12);
    assert!((p.c0 - defaults::COEF_SOUND * (9.81f64 * 0.4).sqrt()).abs() < 1e-12);
    assert!((s.boundary.k - 9.81 * 0.4).abs() < 1e-12);
    assert_eq!(s.boundary.spacing_ratio, defaults::SPACING_RATIO);
    assert_eq!(s.output_interval, 0.5 / 50.0);
    assert_eq!(s.output_fields, defaults::OUTPUT_FIELDS.to_vec());
    assert!(s.walls.is_empty());
    let d = &s.defaults_applied;
    assert_eq!(default_of(d, "fluid.gamma"), Some("7"));
    assert_eq!(default_of(d, "resolution.h_factor"), Some("1.3"));
    assert_eq!(default_of(d, "kernel"), Some("cubic_spline"));
    assert_eq!(default_of(d, "gravity"), Some("[0, -9.81]"));
    assert_eq!(
        default_of(d, "output.fields"),
        Some("[velocity, density, pressure]")
    );
    assert_eq!(default_of(d, "name"), Some("mini_case (the file stem)"));
    for key in [
        "fluid.rho0",
        "fluid.coef_sound",
        "fluid.depth",
        "fluid.c0",
        "viscosity.alpha",
        "viscosity.beta",
        "xsph.eps",
        "density",
        "time.cfl",
        "time.integrator",
        "output.interval",
        "limits.density_band",
        "boundary.method",
        "boundary.spacing_ratio",
        "boundary.k",
        "fluid_regions[0].velocity",
    ] {
        assert!(
            default_of(d, key).is_some(),
            "no default recorded for {key}: {d:?}"
        );
    }
    // 3D gravity default.
    let mini3 = "version: 1\ndimension: 3\nresolution: {dp: 0.1}\ntime: {end: 1}\n\
                 fluid_regions: [{shape: box, min: [0, 0, 0], max: [1, 1, 1]}]\n";
    let s3 = parse_str(mini3, "m3.yaml", &[])
        .unwrap()
        .build::<3>()
        .unwrap();
    assert_eq!(s3.params.gravity, defaults::GRAVITY_3D);
    assert_eq!(s3.positions.len(), 1000);
}

/// `boundary.k` is the force scale of the case's repulsive walls: with Monaghan & Kos walls
/// their 0.01 c0^2 when auto (recorded as such), the given value otherwise; the Monaghan &
/// Kajtar walls leave the Monaghan & Kos scale (of the relaxation's gates) at 0.01 c0^2.
#[test]
fn boundary_k_scales_the_monaghan_kos_force() {
    let build = |sets: &[&str]| {
        parse_str(DAM_3D, "cases/dam_break_3d.yaml", &ov(sets))
            .unwrap()
            .build::<3>()
            .unwrap()
    };
    let s = build(&["boundary.method=monaghan_kos"]);
    let c0 = s.params.c0;
    assert_eq!(s.boundary.kos_scale, 0.01 * c0 * c0);
    let recorded = default_of(&s.defaults_applied, "boundary.k").unwrap();
    assert!(recorded.contains("0.01 c0^2, Monaghan & Kos"), "{recorded}");
    let s = build(&["boundary.method=monaghan_kos", "boundary.k=19.6"]);
    assert_eq!(s.boundary.kos_scale, 19.6);
    let s = build(&["boundary.method=monaghan_kajtar", "boundary.k=19.6"]);
    assert_eq!((s.boundary.k, s.boundary.kos_scale), (19.6, 0.01 * c0 * c0));
}

#[test]
fn c0_given_and_zero_gravity() {
    let text = format!("{MINI}fluid: {{ c0: 30 }}\ngravity: [0, 0]\n");
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.params.c0, 30.0);
    assert_eq!(s.boundary.k, 30.0 * 30.0 / defaults::K_NO_GRAVITY_DIVISOR);
    let e = err(&format!("{MINI}gravity: [0, 0]\n"), &[]);
    assert!(e.contains("fluid.c0: required when gravity is zero"), "{e}");
    let e = err(&format!("{MINI}fluid: {{ c0: 30, coef_sound: 10 }}\n"), &[]);
    assert_eq!(
        e,
        "t.yaml:7:18: fluid.coef_sound: give either `c0` or `coef_sound`, not both"
    );
}

#[test]
fn a_null_override_removes_a_list_entry() {
    let two = ov(&["fluid_regions[1]={shape: rectangle, min: [0.5, 0.0], max: [0.7, 0.1]}"]);
    let with = parse_str(MINI, "t.yaml", &two).unwrap();
    assert_eq!(with.spec().fluid_regions.len(), 2);
    let mut removed = two.clone();
    removed.push("fluid_regions[1]=null".into());
    let case = parse_str(MINI, "t.yaml", &removed).unwrap();
    assert_eq!(
        case.spec().fluid_regions,
        parse_str(MINI, "t.yaml", &[]).unwrap().spec().fluid_regions
    );
    let e = parse_str(MINI, "t.yaml", &ov(&["fluid_regions[3]=null"]))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fluid_regions[3]") && e.contains("out of range: the list has 1 entries"),
        "{e}"
    );
}

#[test]
fn overrides_apply_before_validation() {
    let o = ov(&[
        "resolution.dp=0.02",
        "time.end=0.1",
        "kernel=wendland_c2",
        "fluid_regions[0].velocity=[1, 0]",
        "viscosity.alpha=0.05",
        "walls[0]={type: tank, min: [0, 0], max: [1, 1]}",
    ]);
    let case = parse_str(MINI, "t.yaml", &o).unwrap();
    assert_eq!(case.spec().kernel, Some(KernelChoice::WendlandC2));
    assert_eq!(
        case.spec().fluid_regions[0].velocity,
        Some(VelocitySpec::Uniform(vec![1.0, 0.0]))
    );
    let s = case.build::<2>().unwrap();
    assert_eq!(s.positions.len(), 10 * 20);
    assert_eq!(s.end_time, 0.1);
    assert_eq!(s.params.kernel, KernelKind::WendlandC2);
    assert_eq!(s.params.alpha, 0.05);
    assert!(s.velocities.iter().all(|v| *v == [1.0, 0.0]));
    assert_eq!(s.walls.len(), 1);
    // Overriding the same key twice: the last one wins.
    let s = parse_str(MINI, "t.yaml", &ov(&["time.end=1", "time.end=2"]))
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.end_time, 2.0);
}

#[test]
fn bad_overrides_name_the_override() {
    assert_eq!(
        err(MINI, &["resolution.dp=-1"]),
        "--set resolution.dp=-1: resolution.dp: expected a positive number, found -1"
    );
    assert_eq!(
        err(MINI, &["resolution.dpp=1"]),
        "--set resolution.dpp=1: resolution.dpp: unknown field `dpp`, expected `dp` or `h_factor`"
    );
    let e = err(MINI, &["foo.bar=1"]);
    assert!(
        e.starts_with("--set foo.bar=1: foo: unknown field `foo`, expected one of"),
        "{e}"
    );
    assert_eq!(
        err(MINI, &["kernel=cubic"]),
        "--set kernel=cubic: kernel: unknown variant `cubic`, expected one of `cubic_spline`, \
         `wendland_c2`, `gaussian`"
    );
    assert_eq!(
        err(MINI, &["time.end=abc"]),
        "--set time.end=abc: time.end: string \"abc\", expected a number"
    );
    assert_eq!(
        err(MINI, &["fluid_regions[0].velocity=[1, 0, 0]"]),
        "--set fluid_regions[0].velocity=[1, 0, 0]: fluid_regions[0].velocity: expected 2 entries \
         (one per axis, the case has dimension 2), found 3"
    );
    let e = err(MINI, &["fluid_regions[3].shape=circle"]);
    assert!(
        e.contains("index 3 is out of range: the list has 1 entries"),
        "{e}"
    );
    let e = err(MINI, &["time.end.x=1"]);
    assert!(
        e.contains("time.end: cannot set key `x` inside the number `0.5`"),
        "{e}"
    );
    let e = err(MINI, &["time.end"]);
    assert!(e.contains("expected KEY=VALUE"), "{e}");
    let e = err(MINI, &["time.end=[1"]);
    assert!(
        e.starts_with("--set time.end=[1: time.end: the value is not valid YAML"),
        "{e}"
    );
    let e = err(MINI, &["version=2"]);
    assert!(
        e.contains("--set version=2: version: unsupported case-file version 2"),
        "{e}"
    );
}

#[test]
fn overrides_keep_line_numbers_elsewhere() {
    // An error in a line the overrides did not touch still names that line.
    let text = MINI.replace("max: [0.2, 0.4]", "max: [0.2, -0.4]");
    let e = err(
        &text,
        &[
            "resolution.dp=0.02",
            "walls[0]={type: tank, min: [0, 0], max: [1, 1]}",
        ],
    );
    assert_eq!(
        e,
        "t.yaml:6:49: fluid_regions[0].max[1]: expected min < max in every component; component 1 \
         has min 0 >= max -0.4"
    );
    // An appended region points at the override that created it.
    let e = err(
        MINI,
        &["fluid_regions[1]={shape: circle, center: [5, 5], radius: 0.001}"],
    );
    assert!(
        e.starts_with("--set fluid_regions[1]={shape: circle"),
        "{e}"
    );
    assert!(
        e.contains(": fluid_regions[1]: the region yields no particles"),
        "{e}"
    );
}

#[test]
fn circle_and_sphere_counts_match_their_area() {
    let r = 0.1;
    let dp = 0.005;
    let text = format!(
        "version: 1\ndimension: 2\nresolution: {{dp: {dp}}}\ntime: {{end: 1}}\n\
         fluid_regions: [{{shape: circle, center: [0.3, 0.2], radius: {r}}}]\n"
    );
    let n = parse_str(&text, "c.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap()
        .positions
        .len() as f64;
    let expect = PI * r * r / (dp * dp);
    assert!((n / expect - 1.0).abs() < 0.03, "{n} vs {expect}");

    let dp = 0.01;
    let text = format!(
        "version: 1\ndimension: 3\nresolution: {{dp: {dp}}}\ntime: {{end: 1}}\n\
         fluid_regions: [{{shape: sphere, center: [0, 0, 0.5], radius: {r}}}]\n"
    );
    let n = parse_str(&text, "s.yaml", &[])
        .unwrap()
        .build::<3>()
        .unwrap()
        .positions
        .len() as f64;
    let expect = 4.0 / 3.0 * PI * r * r * r / (dp * dp * dp);
    assert!((n / expect - 1.0).abs() < 0.03, "{n} vs {expect}");

    let text = "version: 1\ndimension: 2\nresolution: {dp: 0.005}\ntime: {end: 1}\n\
                fluid_regions: [{shape: ellipse, center: [0, 0], semi_axes: [0.2, 0.1]}]\n";
    let n = parse_str(text, "e.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap()
        .positions
        .len() as f64;
    let expect = PI * 0.2 * 0.1 / (0.005 * 0.005);
    assert!((n / expect - 1.0).abs() < 0.03, "{n} vs {expect}");
}

#[test]
fn polygon_fill_and_overlaps_are_counted_once() {
    // Right triangle with legs 1: area 1/2.
    let text = "version: 1\ndimension: 2\nresolution: {dp: 0.01}\ntime: {end: 1}\n\
                fluid_regions: [{shape: polygon, points: [[0, 0], [1, 0], [0, 1]]}]\n";
    let n = parse_str(text, "p.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap()
        .positions
        .len() as f64;
    assert!((n / 5000.0 - 1.0).abs() < 0.02, "{n}");
    // Two overlapping rectangles [0, 0.2]^2 and [0.1, 0.3]^2: union 0.07 m^2 = 700 particles.
    let text = "version: 1\ndimension: 2\nresolution: {dp: 0.01}\ntime: {end: 1}\n\
                fluid_regions:\n  - {shape: rectangle, min: [0, 0], max: [0.2, 0.2]}\n  \
                - {shape: rectangle, min: [0.1, 0.1], max: [0.3, 0.3], velocity: [1, 0]}\n";
    let s = parse_str(text, "o.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.positions.len(), 700);
    assert_eq!(s.velocities.iter().filter(|v| v[0] == 1.0).count(), 300);
    // A region wholly inside an earlier one is an error.
    let text = text.replace(
        "min: [0.1, 0.1], max: [0.3, 0.3]",
        "min: [0.05, 0.05], max: [0.15, 0.15]",
    );
    let e = err(&text, &[]);
    assert!(
        e.contains("fluid_regions[1]: the region yields no particles: all its lattice points"),
        "{e}"
    );
}

#[test]
fn affine_velocity_is_evaluated_at_each_particle() {
    let text = "version: 1\ndimension: 2\nresolution: {dp: 0.1}\ntime: {end: 1}\n\
                fluid_regions:\n  - shape: rectangle\n    min: [0, 0]\n    max: [1, 0.5]\n    \
                velocity: {v0: [1, 2], gradient: [[0.5, 0], [0, -2]]}\n";
    let s = parse_str(text, "a.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.positions.len(), 50);
    for (p, v) in s.positions.iter().zip(&s.velocities) {
        assert!((v[0] - (1.0 + 0.5 * p[0])).abs() < 1e-14);
        assert!((v[1] - (2.0 - 2.0 * p[1])).abs() < 1e-14);
    }
    let e = err(&text.replace("[[0.5, 0], [0, -2]]", "[[0.5, 0]]"), &[]);
    assert!(
        e.contains("fluid_regions[0].velocity.gradient: expected a 2 x 2 matrix"),
        "{e}"
    );
    let e = err(
        &text.replace("gradient: [[0.5, 0], [0, -2]]", "grad: 1"),
        &[],
    );
    assert!(
        e.contains("fluid_regions[0].velocity.grad: unknown field `grad`"),
        "{e}"
    );
}

#[test]
fn messages_point_at_the_right_place() {
    assert_eq!(
        err(&MINI.replace("dp: 0.01", "dp: 0"), &[]),
        "t.yaml:3:19: resolution.dp: expected a positive number, found 0"
    );
    assert_eq!(
        err(
            &MINI.replace("resolution: { dp: 0.01 }", "resolution: { h_factor: 1.3 }"),
            &[]
        ),
        "t.yaml:3:13: resolution.dp: missing required field `dp`"
    );
    assert_eq!(
        err(
            &MINI.replace("time: { end: 0.5 }", "time: { end: 0.5, cfl: 1.5 }"),
            &[]
        ),
        "t.yaml:4:24: time.cfl: expected a number in (0, 1], found 1.5"
    );
    assert_eq!(
        err("", &[]),
        "t.yaml:1:1: (document): expected a mapping of case settings (version, dimension, resolution, ...), found nothing (null)"
    );
    let e = err(&MINI.replace("dimension: 2", "dimension: 4"), &[]);
    assert_eq!(e, "t.yaml:2:12: dimension: expected 2 or 3, found 4");
    let e = err(&MINI.replace("dimension: 2", "dimension: two"), &[]);
    assert_eq!(
        e,
        "t.yaml:2:12: dimension: string \"two\", expected a whole number >= 0"
    );
    let e = err(
        &format!("{MINI}output: {{ fields: [velocity, velocity] }}\n"),
        &[],
    );
    assert_eq!(
        e,
        "t.yaml:7:30: output.fields[1]: `velocity` is listed twice"
    );
    let e = err(&format!("{MINI}boundary: {{ k: often }}\n"), &[]);
    assert!(e.starts_with("t.yaml:7:16: boundary.k: invalid value: string \"often\", expected a positive number or `auto`"), "{e}");
    let e = err(
        &format!("{MINI}walls: [{{type: tank, min: [0, 0], max: [1, 1], points: [[0, 0]]}}]\n"),
        &[],
    );
    assert_eq!(
        e,
        "t.yaml:7:48: walls[0].points: a `tank` wall does not take `points`; it takes `type`, `min`, `max` and `open_top`"
    );
    let e = err(
        &format!("{MINI}walls: [{{type: mesh, vertices: [[0, 0, 0]], triangles: [[0, 1, 2]]}}]\n"),
        &[],
    );
    assert!(
        e.contains("walls[0].type: `mesh` is a 3D wall but the case has dimension 2"),
        "{e}"
    );
    let e = err(
        &MINI.replace(
            "{ shape: rectangle, min: [0, 0], max: [0.2, 0.4] }",
            "{ shape: circle, center: [0, 0] }",
        ),
        &[],
    );
    assert_eq!(
        e,
        "t.yaml:6:5: fluid_regions[0].radius: missing required field for shape `circle`"
    );
}

#[test]
fn key_order_and_flow_or_block_style_do_not_matter() {
    let block = "fluid_regions:\n  - shape: rectangle\n    max: [0.2, 0.4]\n    min: [0, 0]\n\
                 time:\n  end: 0.5\nresolution:\n  dp: 0.01\ndimension: 2\nversion: 1\n";
    let a = parse_str(block, "a.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let b = parse_str(MINI, "a.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(a, b);
}

#[test]
fn no_input_makes_it_panic() {
    // Every prefix of the real case, and a few byte substitutions in it: errors, never panics.
    let text = DAM_2D;
    for (i, _) in text.char_indices() {
        let _ = err_or_ok(&text[..i]);
    }
    let subs = [
        ":", "-", "[", "]", "{", "}", "\"", "'", "&a", "*a", "\t", " ", "\n", "0", "-1e999",
        "!!str", "~",
    ];
    let bytes: Vec<usize> = text.char_indices().map(|(i, _)| i).step_by(7).collect();
    for (k, &i) in bytes.iter().enumerate() {
        let s = subs[k % subs.len()];
        let mutated = format!("{}{}{}", &text[..i], s, &text[i..]);
        let _ = err_or_ok(&mutated);
    }
    for o in [
        "=",
        "a=",
        "=1",
        "[0]=1",
        "a[0]=1",
        "a.b[99999999999999999999]=1",
        "...=1",
        "fluid_regions[0][0]=1",
    ] {
        let _ = parse_str(MINI, "t.yaml", &[o.to_string()]);
    }
}

#[test]
fn relaxation_is_off_when_absent_and_defaults_to_crossing_times() {
    let s = parse_str(MINI, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.relaxation, None);
    assert!(
        s.defaults_applied
            .iter()
            .all(|(k, _)| !k.starts_with("relaxation")),
        "{:?}",
        s.defaults_applied
    );

    let text = format!("{MINI}relaxation: {{}}\n");
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let r = s.relaxation.as_ref().unwrap();
    let crossing = s.depth / s.params.c0;
    assert!((s.depth - 0.4).abs() < 1e-12);
    assert_eq!(
        r.duration,
        defaults::RELAXATION_CROSSINGS * s.depth / s.params.c0
    );
    assert!((r.duration - 10.0 * crossing).abs() < 1e-15);
    assert!((r.damping_time - crossing).abs() < 1e-15);
    assert!(r.gates.is_empty());
    let d = &s.defaults_applied;
    assert_eq!(
        default_of(d, "relaxation.duration"),
        Some(format!("{} (10 depth / c0)", crate::display::num(r.duration)).as_str())
    );
    assert_eq!(
        default_of(d, "relaxation.damping_time"),
        Some(format!("{} (depth / c0)", crate::display::num(r.damping_time)).as_str())
    );

    // An explicit fluid.c0 and depth drive the rule too.
    let s = parse_str(&text, "t.yaml", &ov(&["fluid={c0: 20, depth: 0.5}"]))
        .unwrap()
        .build::<2>()
        .unwrap();
    let r = s.relaxation.unwrap();
    assert!((r.duration - 10.0 * 0.5 / 20.0).abs() < 1e-15);
    assert!((r.damping_time - 0.5 / 20.0).abs() < 1e-15);
}

#[test]
fn relaxation_explicit_values_and_gates() {
    let text = format!(
        "{MINI}relaxation:\n  duration: 0.25\n  damping_time: 0.02\n  gates:\n    \
         - {{type: polyline, points: [[0.2, 0], [0.2, 0.5]]}}\n    \
         - {{type: tank, min: [0, 0], max: [0.2, 0.5]}}\n"
    );
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let r = s.relaxation.as_ref().unwrap();
    assert_eq!(r.duration, 0.25);
    assert_eq!(r.damping_time, 0.02);
    assert_eq!(
        r.gates,
        vec![
            seawall_boundary::WallSpec::Polyline {
                points: vec![[0.2, 0.0], [0.2, 0.5]]
            },
            seawall_boundary::WallSpec::Tank {
                min: vec![0.0, 0.0],
                max: vec![0.2, 0.5],
                open_top: true
            }
        ]
    );
    // Gates are not walls.
    assert!(s.walls.is_empty());
    let d = &s.defaults_applied;
    assert_eq!(default_of(d, "relaxation.duration"), None);
    assert_eq!(default_of(d, "relaxation.damping_time"), None);
    assert_eq!(default_of(d, "relaxation.gates[1].open_top"), Some("true"));
    // Overrides reach into the section.
    let s = parse_str(&text, "t.yaml", &ov(&["relaxation.duration=0.5"]))
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.relaxation.unwrap().duration, 0.5);
}

#[test]
fn relaxation_errors_are_located() {
    let text = format!(
        "{MINI}relaxation:\n  gates:\n    \
         - {{type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}}\n"
    );
    assert_eq!(
        err(&text, &[]),
        "t.yaml:9:14: relaxation.gates[0].type: `mesh` is a 3D wall but the case has \
         dimension 2; use `polyline` in 2D"
    );
    let text = format!(
        "{MINI}relaxation:\n  gates:\n    - {{type: polyline, points: [[0, 0], [0, 0]]}}\n"
    );
    assert_eq!(
        err(&text, &[]),
        "t.yaml:9:41: relaxation.gates[0].points[1]: expected a point different from the one \
         before"
    );
    let text = format!("{MINI}relaxation: {{duration: -1}}\n");
    assert_eq!(
        err(&text, &[]),
        "t.yaml:7:24: relaxation.duration: expected a positive number, found -1"
    );
    assert_eq!(
        err(
            &text,
            &["relaxation.duration=1", "relaxation.damping_time=0"]
        ),
        "--set relaxation.damping_time=0: relaxation.damping_time: expected a positive number, \
         found 0"
    );
    let e = err(&text, &["relaxation.gate=[]"]);
    assert!(
        e.contains("relaxation.gate: unknown field `gate`, expected one of"),
        "{e}"
    );
}

#[test]
fn checkpoint_defaults_when_absent() {
    let s = parse_str(MINI, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(
        s.checkpoint,
        CheckpointPolicy {
            every_steps: defaults::CHECKPOINT_EVERY_STEPS,
            every_minutes: Some(defaults::CHECKPOINT_EVERY_MINUTES),
        }
    );
    assert_eq!(s.checkpoint.every_steps, None);
    assert_eq!(s.checkpoint.every_minutes, Some(10.0));
    let d = &s.defaults_applied;
    assert_eq!(default_of(d, "checkpoint.every_minutes"), Some("10"));
    assert_eq!(default_of(d, "checkpoint.every_steps"), None);
    // An empty or null section is the same as none.
    for section in ["checkpoint: {}\n", "checkpoint:\n"] {
        let t = parse_str(&format!("{MINI}{section}"), "t.yaml", &[])
            .unwrap()
            .build::<2>()
            .unwrap();
        assert_eq!(t.checkpoint, s.checkpoint, "{section}");
        assert_eq!(t.defaults_applied, s.defaults_applied, "{section}");
    }
}

#[test]
fn checkpoint_explicit_values() {
    let text = format!("{MINI}checkpoint:\n  every_steps: 1000\n  every_minutes: 2.5\n");
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(
        s.checkpoint,
        CheckpointPolicy {
            every_steps: Some(1000),
            every_minutes: Some(2.5),
        }
    );
    assert!(
        s.defaults_applied
            .iter()
            .all(|(k, _)| !k.starts_with("checkpoint")),
        "{:?}",
        s.defaults_applied
    );
    // Only steps given: the wall-time rule keeps its default.
    let text = format!("{MINI}checkpoint: {{ every_steps: 1 }}\n");
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.checkpoint.every_steps, Some(1));
    assert_eq!(s.checkpoint.every_minutes, Some(10.0));
    assert_eq!(
        default_of(&s.defaults_applied, "checkpoint.every_minutes"),
        Some("10")
    );
    // An integer number of minutes is a number.
    let text = format!("{MINI}checkpoint: {{ every_minutes: 30 }}\n");
    let s = parse_str(&text, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.checkpoint.every_minutes, Some(30.0));
    assert_eq!(s.checkpoint.every_steps, None);
}

#[test]
fn checkpoint_override_creates_the_section() {
    assert!(!MINI.contains("checkpoint"));
    let case = parse_str(MINI, "t.yaml", &ov(&["checkpoint.every_steps=60"])).unwrap();
    assert_eq!(
        case.spec().checkpoint.as_ref().and_then(|c| c.every_steps),
        Some(60)
    );
    let s = case.build::<2>().unwrap();
    assert_eq!(s.checkpoint.every_steps, Some(60));
    assert_eq!(s.checkpoint.every_minutes, Some(10.0));
    // The shipped case has no `checkpoint:` section either.
    let s = parse_str(
        DAM_2D,
        "cases/dam_break_2d.yaml",
        &ov(&["checkpoint.every_steps=60"]),
    )
    .unwrap()
    .build::<2>()
    .unwrap();
    assert_eq!(s.checkpoint.every_steps, Some(60));
    let s = parse_str(
        MINI,
        "t.yaml",
        &ov(&["checkpoint.every_minutes=0.5", "checkpoint.every_steps=7"]),
    )
    .unwrap()
    .build::<2>()
    .unwrap();
    assert_eq!(
        s.checkpoint,
        CheckpointPolicy {
            every_steps: Some(7),
            every_minutes: Some(0.5),
        }
    );
    assert_eq!(
        err(MINI, &["checkpoint.every_steps=0"]),
        "--set checkpoint.every_steps=0: checkpoint.every_steps: expected an integer >= 1, found 0"
    );
}

#[test]
fn checkpoint_errors_are_located() {
    let e = |section: &str| err(&format!("{MINI}checkpoint: {section}\n"), &[]);
    assert_eq!(
        e("{ every_steps: 0 }"),
        "t.yaml:7:28: checkpoint.every_steps: expected an integer >= 1, found 0"
    );
    assert_eq!(
        e("{ every_steps: -3 }"),
        "t.yaml:7:28: checkpoint.every_steps: expected an integer >= 1, found -3"
    );
    assert_eq!(
        e("{ every_steps: 2.5 }"),
        "t.yaml:7:28: checkpoint.every_steps: expected an integer >= 1, found 2.5"
    );
    assert_eq!(
        e("{ every_steps: many }"),
        "t.yaml:7:28: checkpoint.every_steps: string \"many\", expected an integer >= 1"
    );
    assert_eq!(
        e("{ every_minutes: 0 }"),
        "t.yaml:7:30: checkpoint.every_minutes: expected a positive number, found 0"
    );
    assert_eq!(
        e("{ every_minutes: -5 }"),
        "t.yaml:7:30: checkpoint.every_minutes: expected a positive number, found -5"
    );
    // The YAML reader already rejects non-finite numbers, at the value.
    let got = e("{ every_minutes: .inf }");
    assert!(got.starts_with("t.yaml:7:30: "), "{got}");
    let got = e("{ every_hours: 1 }");
    assert!(
        got.starts_with(
            "t.yaml:7:15: checkpoint.every_hours: unknown field `every_hours`, expected \
             `every_steps` or `every_minutes`"
        ),
        "{got}"
    );
}

/// The checkpoint files of `tests/cases/bad` fail with their `.expected` text, as the
/// `case_files` test of the workspace checks (it needs the CLI to build).
#[test]
fn checkpoint_bad_case_files_match_their_expected_text() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/cases/bad");
    for name in [
        "checkpoint_zero_steps",
        "checkpoint_negative_minutes",
        "unknown_top_level_field",
    ] {
        let path = dir.join(format!("{name}.yaml"));
        let expected = std::fs::read_to_string(dir.join(format!("{name}.expected"))).unwrap();
        let got = match load(&path, &[]) {
            Ok(case) => case.build::<2>().map(|_| ()).unwrap_err(),
            Err(e) => e,
        }
        .to_string();
        assert!(got.contains(expected.trim()), "{name}: {got}");
    }
}

fn err_or_ok(text: &str) -> Result<(), CaseError> {
    let case = parse_str(text, "t.yaml", &[])?;
    match case.dimension() {
        2 => case.build::<2>().map(|_| ()),
        _ => case.build::<3>().map(|_| ()),
    }
}

#[test]
fn gauges_resolve_with_their_defaults_in_2d_and_3d() {
    let text = format!(
        "{MINI}walls:\n  - {{ type: tank, min: [0, 0], max: [1, 0.5] }}\ngauges:\n  \
         - {{ name: eta, type: elevation, x: 0.5 }}\n  \
         - {{ name: p, type: pressure, point: [0.1, 0.0], interval: 0.002 }}\n  \
         - {{ name: q, type: pressure, point: [0.1, 0.2], min_fraction: 0.5 }}\n  \
         - {{ name: front, type: front }}\n"
    );
    let s = parse_str(&text, "g.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.gauges.len(), 4);
    // The interval defaults to the output interval (end / 50), dz to dp / 4, z to the
    // domain's bottom and top, min_fraction to 0.2.
    assert_eq!(s.gauges[0].interval, s.output_interval);
    assert_eq!(
        s.gauges[0].kind,
        GaugeKind::Elevation {
            column: [0.5, 0.0],
            z_range: (0.0, 0.5),
            dz: 0.0025
        }
    );
    assert_eq!(s.gauges[1].interval, 0.002);
    assert_eq!(
        s.gauges[1].kind,
        GaugeKind::Pressure {
            point: [0.1, 0.0],
            min_fraction: defaults::GAUGE_MIN_FRACTION
        }
    );
    assert_eq!(
        s.gauges[2].kind,
        GaugeKind::Pressure {
            point: [0.1, 0.2],
            min_fraction: 0.5
        }
    );
    assert_eq!(s.gauges[3].kind, GaugeKind::Front);
    let d = &s.defaults_applied;
    assert_eq!(
        default_of(d, "gauges[0].interval"),
        Some("0.01 (output.interval)")
    );
    assert_eq!(default_of(d, "gauges[1].min_fraction"), Some("0.2"));
    assert_eq!(default_of(d, "gauges[2].min_fraction"), None);
    // Without gauges: none. In 3D the column is [x, y] and z spans the fluid and walls.
    assert!(
        parse_str(MINI, "m.yaml", &[])
            .unwrap()
            .build::<2>()
            .unwrap()
            .gauges
            .is_empty()
    );
    let s3 = parse_str(
        DAM_3D,
        "cases/dam_break_3d.yaml",
        &ov(&["gauges=[{name: eta, type: elevation, x: [0.3, 0.1]}]"]),
    )
    .unwrap()
    .build::<3>()
    .unwrap();
    match &s3.gauges[0].kind {
        GaugeKind::Elevation { column, .. } => assert_eq!(*column, [0.3, 0.1, 0.0]),
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_diagnostics_interval_defaults_to_the_finest_gauge_else_the_frames() {
    let build = |sets: &[&str]| {
        parse_str(MINI, "m.yaml", &ov(sets))
            .unwrap()
            .build::<2>()
            .unwrap()
    };
    // No gauges: one sample per frame (end / 50).
    let s = build(&[]);
    assert_eq!(s.diagnostics_interval, s.output_interval);
    assert_eq!(
        default_of(&s.defaults_applied, "diagnostics.interval"),
        Some("0.01 (output.interval)")
    );
    // Gauges: the smallest of their intervals (one of them defaulted to output.interval).
    let s = build(&[
        "walls=[{type: tank, min: [0, 0], max: [1, 0.5]}]",
        "gauges=[{name: a, type: front, interval: 0.004}, {name: b, type: front, \
         interval: 0.002}, {name: c, type: front}]",
    ]);
    assert_eq!(s.diagnostics_interval, 0.002);
    assert_eq!(
        default_of(&s.defaults_applied, "diagnostics.interval"),
        Some("0.002 (the smallest gauges[i].interval)")
    );
    // Given: used, and no default recorded.
    let s = build(&["diagnostics={interval: 0.05}"]);
    assert_eq!(s.diagnostics_interval, 0.05);
    assert_eq!(
        default_of(&s.defaults_applied, "diagnostics.interval"),
        None
    );
    let e = err(MINI, &["diagnostics={interval: 0}"]);
    assert!(
        e.contains("diagnostics.interval") && e.contains("expected a positive number"),
        "{e}"
    );
    let e = err(MINI, &["diagnostics={interval: 1}"]);
    assert!(e.contains("expected at most time.end (0.5)"), "{e}");
}

#[test]
fn panel_gauges_resolve_with_their_defaults_and_errors() {
    let base = format!("{MINI}walls:\n  - {{ type: tank, min: [0, 0], max: [1, 0.5] }}\n");
    let text = format!(
        "{base}gauges:\n  \
         - {{ name: p1, type: panel, point: [1, 0.003], width: 0.0042, normal: [-2, 0] }}\n  \
         - {{ name: p2, type: panel, point: [0, 0.1], width: 0.02, normal: [1, 0], \
         offset: 0, min_fraction: 0.1 }}\n"
    );
    let s = parse_str(&text, "g.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    // The normal is normalised; offset dp/2, spacing dp/4 and min_fraction 0.2 by default.
    assert_eq!(
        s.gauges[0].kind,
        GaugeKind::Panel {
            centre: [1.0, 0.003],
            normal: [-1.0, 0.0],
            width: 0.0042,
            offset: 0.005,
            spacing: 0.0025,
            min_fraction: defaults::GAUGE_MIN_FRACTION,
        }
    );
    let d = &s.defaults_applied;
    assert_eq!(default_of(d, "gauges[0].offset"), Some("0.005"));
    assert_eq!(default_of(d, "gauges[0].min_fraction"), Some("0.2"));
    assert_eq!(default_of(d, "gauges[1].offset"), None);
    match &s.gauges[1].kind {
        GaugeKind::Panel {
            offset,
            min_fraction,
            ..
        } => assert_eq!((*offset, *min_fraction), (0.0, 0.1)),
        other => panic!("{other:?}"),
    }
    // 3D: a disc on the floor.
    let s3 = parse_str(
        DAM_3D,
        "cases/dam_break_3d.yaml",
        &ov(&[
            "gauges=[{name: p, type: panel, point: [0.3, 0.1, 0], width: 0.01, normal: [0, 0, 1]}]",
        ]),
    )
    .unwrap()
    .build::<3>()
    .unwrap();
    match &s3.gauges[0].kind {
        GaugeKind::Panel { normal, .. } => assert_eq!(*normal, [0.0, 0.0, 1.0]),
        other => panic!("{other:?}"),
    }
    // Errors: the panel's reach, a zero normal, a missing width, a field of another type.
    let bad = |g: &str| err(&format!("{base}gauges:\n  - {g}\n"), &[]);
    let e = bad("{ name: p, type: panel, point: [1, 0.499], width: 0.01, normal: [-1, 0] }");
    assert!(
        e.contains("gauges[0].width: panel `p` of width 0.01 at [1, 0.499] reaches [1, 0.494] to [1, 0.504], outside the domain"),
        "{e}"
    );
    // Along the normal the panel has no extent: on the wall is inside.
    let e = bad("{ name: p, type: panel, point: [1, 0.2], width: 0.01, normal: [0, 0] }");
    assert!(
        e.contains("gauges[0].normal: expected a non-zero vector"),
        "{e}"
    );
    let e = bad("{ name: p, type: panel, point: [1, 0.2], normal: [-1, 0] }");
    assert!(
        e.contains("missing required field for a `panel` gauge"),
        "{e}"
    );
    let e = bad("{ name: p, type: panel, point: [1, 0.2], width: 0.01, normal: [-1], offset: 0 }");
    assert!(e.contains("gauges[0].normal: expected 2 entries"), "{e}");
    let e =
        bad("{ name: p, type: panel, point: [1, 0.2], width: 0.01, normal: [-1, 0], offset: -1 }");
    assert!(
        e.contains("gauges[0].offset: expected a number >= 0"),
        "{e}"
    );
    let e = bad("{ name: p, type: pressure, point: [1, 0.2], width: 0.01 }");
    assert!(
        e.contains("a `pressure` gauge does not take `width`"),
        "{e}"
    );
    let e = bad("{ name: p, type: panel, point: [1, 0.2], width: 0.01, normal: [-1, 0], x: 1 }");
    assert!(e.contains("a `panel` gauge does not take `x`"), "{e}");
}

#[test]
fn a_gauge_on_the_domain_boundary_is_inside() {
    // The floor and a wall of the tank are part of the domain; a hair below is not.
    let base = format!("{MINI}walls:\n  - {{ type: tank, min: [0, 0], max: [1, 0.5] }}\n");
    let ok = format!("{base}gauges:\n  - {{ name: p, type: pressure, point: [0.0, 0.0] }}\n");
    assert!(parse_str(&ok, "g.yaml", &[]).is_ok());
    let e = err(
        &format!("{base}gauges:\n  - {{ name: p, type: pressure, point: [0.5, -1e-9] }}\n"),
        &[],
    );
    assert!(
        e.contains("gauges[0].point: gauge `p`") && e.contains("outside the domain"),
        "{e}"
    );
    // Without walls the fluid regions make the domain.
    let e = err(
        &format!("{MINI}gauges:\n  - {{ name: eta, type: elevation, x: 0.3 }}\n"),
        &[],
    );
    assert!(e.contains("[0] to [0.2]"), "{e}");
}

/// A 2D flume with a prescribed paddle whose `law` is `law` (inline YAML).
fn flume(law: &str) -> String {
    format!(
        "version: 1
dimension: 2
resolution: {{ dp: 0.01 }}
fluid: {{ depth: 0.2 }}
time: {{ end: 0.5 }}
walls:
  - {{ type: tank, min: [0, 0], max: [3, 0.4] }}
bodies:
  - {{ name: paddle, shape: box, size: [0.02, 0.3], position: [0.3, 0.16], mass: 1,
      motion: prescribed, law: {law} }}
fluid_regions:
  - {{ shape: rectangle, min: [0.31, 0], max: [3, 0.2] }}
"
    )
}

#[test]
fn wave_maker_laws_resolve_with_their_defaults() {
    let s = parse_str(
        &flume("{ type: regular, height: 0.03, period: 1.5 }"),
        "t.yaml",
        &[],
    )
    .unwrap()
    .build::<2>()
    .unwrap();
    let law = match &s.bodies[0].motion {
        seawall_boundary::BodyMotion::Prescribed { law } => law.clone(),
        m => panic!("{m:?}"),
    };
    assert_eq!(
        law,
        seawall_boundary::MotionLaw::Regular {
            height: 0.03,
            period: 1.5,
            depth: 0.2,
            direction: vec![1.0, 0.0],
            ramp_periods: 2.0,
        }
    );
    let d = &s.defaults_applied;
    assert_eq!(
        default_of(d, "bodies[0].law.depth"),
        Some("0.2 (fluid.depth)")
    );
    assert_eq!(
        default_of(d, "bodies[0].law.direction"),
        Some("[1, 0] (along +x)")
    );
    assert_eq!(default_of(d, "bodies[0].law.ramp_periods"), Some("2"));
    let explicit = flume("{ type: solitary, height: 0.02, depth: 0.25, direction: [-1, 0] }")
        .replace("position: [0.3,", "position: [2.7,");
    let s = parse_str(&explicit, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert!(default_of(&s.defaults_applied, "bodies[0].law.depth").is_none());
    assert!(matches!(
        &s.bodies[0].motion,
        seawall_boundary::BodyMotion::Prescribed {
            law: seawall_boundary::MotionLaw::Solitary { depth, direction, .. }
        } if *depth == 0.25 && direction == &vec![-1.0, 0.0]
    ));
}

#[test]
fn a_file_law_is_read_relative_to_the_case_file_along_its_unit_direction() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("geometry")).unwrap();
    std::fs::write(
        dir.path().join("geometry/paddle.csv"),
        "time_s,displacement_m\n0,0.5\n1,0.55\n2,0.45\n",
    )
    .unwrap();
    let case_file = dir.path().join("flume.yaml");
    let text = flume("{ type: file, file: geometry/paddle.csv, direction: [3, 4] }")
        .replace("position: [0.3, 0.16]", "position: [0.3, 0.2]");
    let s = parse_str(&text, &case_file.display().to_string(), &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    let seawall_boundary::BodyMotion::Prescribed {
        law: seawall_boundary::MotionLaw::Table { times, offsets },
    } = &s.bodies[0].motion
    else {
        panic!("{:?}", s.bodies[0].motion);
    };
    assert_eq!(times, &vec![0.0, 1.0, 2.0]);
    let expect = [[0.0, 0.0], [0.03, 0.04], [-0.03, -0.04]];
    for (o, e) in offsets.iter().zip(expect) {
        assert!(
            (o[0] - e[0]).abs() < 1e-12 && (o[1] - e[1]).abs() < 1e-12,
            "{o:?}"
        );
    }
    // Relative to the case file's folder, not the working directory.
    let e = err(&text, &[]);
    assert!(
        e.contains("bodies[0].law.file: cannot read geometry/paddle.csv"),
        "{e}"
    );
}

#[test]
fn wave_maker_law_errors_are_located() {
    let cases = [
        (
            "{ type: file, file: p.csv, height: 0.02 }",
            "bodies[0].law.height: a `file` law does not take `height`; it takes `type`, `file` and `direction`",
        ),
        (
            "{ type: solitary, height: 0.2 }",
            "bodies[0].law.height: expected a wave height below the depth (0.2 m), found 0.2",
        ),
        (
            "{ type: solitary, height: -0.01 }",
            "bodies[0].law.height: expected a positive number, found -0.01",
        ),
        (
            "{ type: solitary, height: 0.02, direction: [0, 0] }",
            "bodies[0].law.direction: expected a non-zero direction",
        ),
        (
            "{ type: solitary, height: 0.02, direction: [1, 0, 0] }",
            "bodies[0].law.direction: expected 2 entries",
        ),
        (
            "{ type: regular, height: 0.02, period: 1, ramp_periods: 0 }",
            "bodies[0].law.ramp_periods: expected a positive number, found 0",
        ),
        (
            "{ type: regular, height: 0.02 }",
            "bodies[0].law.period: missing required field for a `regular` law",
        ),
    ];
    for (law, expected) in cases {
        let e = err(&flume(law), &[]);
        assert!(e.contains(expected), "{law}: {e}");
        assert!(e.starts_with("t.yaml:"), "{e}");
    }
    let e = err(
        &flume("{ type: solitary, height: 0.02 }"),
        &["gravity=[0, 0]", "fluid.c0=10"],
    );
    assert!(
        e.contains("bodies[0].law.type: a `solitary` law makes gravity waves, but gravity is zero"),
        "{e}"
    );
    // A law on a free body, and a table whose stroke leaves the walls.
    let e = err(
        &flume("{ type: solitary, height: 0.02 }"),
        &["bodies[0].motion=free"],
    );
    assert!(
        e.contains("bodies[0].law: a `free` body does not take `law`"),
        "{e}"
    );
    let table = flume("{ type: solitary, height: 0.02 }").replace(
        "law: { type: solitary, height: 0.02 }",
        "times: [0, 1], offsets: [[0, 0], [0, 0.2]]",
    );
    let e = err(&table, &[]);
    assert!(
        e.contains("bodies[0].offsets: the body `paddle` sweeps y from 0.0100 to 0.5100 m"),
        "{e}"
    );
}

#[test]
fn a_sponge_is_off_when_absent_and_resolves_with_its_default_rate() {
    let s = parse_str(MINI, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(s.sponge, None);
    assert!(default_of(&s.defaults_applied, "sponge.sigma_max").is_none());
    let with = format!("{MINI}sponge: {{ x_start: 0.5, x_end: 0.1 }}\n");
    let s = parse_str(&with, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(
        s.sponge,
        Some(seawall_boundary::Sponge {
            x_start: 0.5,
            x_end: 0.1,
            sigma_max: 10.0
        })
    );
    assert_eq!(
        default_of(&s.defaults_applied, "sponge.sigma_max"),
        Some("10")
    );
    let s = parse_str(
        DAM_3D,
        "d.yaml",
        &["sponge={x_start: 1, x_end: 2, sigma_max: 4}".into()],
    )
    .unwrap()
    .build::<3>()
    .unwrap();
    assert_eq!(s.sponge.map(|z| z.sigma_max), Some(4.0));
    let e = err(&with, &["sponge.x_end=0.5"]);
    assert!(
        e.contains("--set sponge.x_end=0.5: sponge.x_end: expected a value other"),
        "{e}"
    );
    let e = err(&with, &["sponge.width=1"]);
    assert!(e.contains("sponge.width"), "{e}");
}

#[test]
fn the_viscosity_switches_and_the_artificial_stress_take_their_defaults() {
    let text =
        format!("{MINI}viscosity: {{ balsara: true, variable: {{}} }}\nartificial_stress: {{}}\n");
    let case = parse_str(&text, "t.yaml", &[]).unwrap();
    let scene = case.build::<2>().unwrap();
    let p = &scene.params;
    assert!(p.balsara);
    assert_eq!(
        p.variable_alpha,
        Some(seawall_fluid::VariableAlpha {
            alpha_min: defaults::VARIABLE_ALPHA_MIN,
            alpha_max: defaults::VARIABLE_ALPHA_MAX,
            decay: defaults::VARIABLE_ALPHA_DECAY,
        })
    );
    assert_eq!(
        p.artificial_stress,
        Some(seawall_fluid::ArtificialStress {
            epsilon: defaults::ARTIFICIAL_STRESS_EPSILON,
            n: defaults::ARTIFICIAL_STRESS_N as i32,
        })
    );
    let echoed: Vec<&str> = scene
        .defaults_applied
        .iter()
        .map(|(k, _)| k.as_str())
        .collect();
    for key in [
        "viscosity.variable.alpha_min",
        "viscosity.variable.alpha_max",
        "artificial_stress.epsilon",
        "artificial_stress.exponent",
    ] {
        assert!(echoed.contains(&key), "{key} not echoed: {echoed:?}");
    }
}

#[test]
fn the_monaghan_1992_viscosity_takes_its_own_alpha_and_beta() {
    let case = parse_str(MINI, "t.yaml", &ov(&["viscosity.form=monaghan_1992"])).unwrap();
    let s = case.build::<2>().unwrap();
    let p = &s.params;
    assert_eq!(p.viscosity_form, seawall_fluid::ViscosityForm::Monaghan1992);
    assert_eq!((p.alpha, p.beta), (0.01, 0.0));
    assert_eq!(
        default_of(&s.defaults_applied, "viscosity.alpha"),
        Some("0.01")
    );
    // Without `form`, the signal-velocity form and its defaults.
    let s = parse_str(MINI, "t.yaml", &[])
        .unwrap()
        .build::<2>()
        .unwrap();
    assert_eq!(
        s.params.viscosity_form,
        seawall_fluid::ViscosityForm::SignalVelocity
    );
    assert_eq!(
        default_of(&s.defaults_applied, "viscosity.form"),
        Some("signal_velocity")
    );
    // The switches scale the linear term: with beta = 0 they are taken.
    let sets = ov(&["viscosity.form=monaghan_1992", "viscosity.balsara=true"]);
    let s = parse_str(MINI, "t.yaml", &sets)
        .unwrap()
        .build::<2>()
        .unwrap();
    assert!(s.params.balsara);
}

#[test]
fn wall_viscosity_is_on_with_adami_walls_and_refused_without_them() {
    let case = parse_str(MINI, "t.yaml", &ov(&["boundary.method=adami"])).unwrap();
    let s = case.build::<2>().unwrap();
    assert!(s.boundary.wall_viscosity);
    assert_eq!(
        default_of(&s.defaults_applied, "boundary.wall_viscosity"),
        Some("true")
    );
    let off = ["boundary.method=adami", "boundary.wall_viscosity=false"];
    let s = parse_str(MINI, "t.yaml", &ov(&off))
        .unwrap()
        .build::<2>()
        .unwrap();
    assert!(!s.boundary.wall_viscosity);
    let repulsive = ["boundary.method=monaghan_kajtar"];
    let s = parse_str(MINI, "t.yaml", &ov(&repulsive))
        .unwrap()
        .build::<2>()
        .unwrap();
    assert!(!s.boundary.wall_viscosity);
    let e = err(
        MINI,
        &[
            "boundary.method=monaghan_kajtar",
            "boundary.wall_viscosity=true",
        ],
    );
    assert!(
        e.contains("boundary.wall_viscosity") && e.contains("adami"),
        "{e}"
    );
}
