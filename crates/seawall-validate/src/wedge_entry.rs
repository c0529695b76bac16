//! `seawall validate wedge_entry_2d`: the vertical velocity of a free-falling 25 deg wedge
//! entering still water against the experiment of Yettou et al. (2006). See
//! `validation/wedge_entry_2d/README.md`.

use std::path::Path;

use serde_json::json;

use crate::chart::surge_chart;
use crate::metrics::mean_abs_rel_error;
use crate::reference::{Series, read_csv};
use crate::runner::{Control, print_verdict, run_case, write_metrics};

/// The case, embedded so that validation runs from any directory.
pub const CASE: &str = include_str!("../../../validation/wedge_entry_2d/case.yaml");
const EXPERIMENT: &str = include_str!(
    "../../../validation/wedge_entry_2d/reference/wedge_entry_yettou2006_velocity.csv"
);
const BEM: &str = include_str!(
    "../../../validation/wedge_entry_2d/reference/wedge_entry_zhao_faltinsen1993_bem_velocity.csv"
);

/// The case file's absolute path: the label of its errors, and where the geometry files it
/// names are read from, from any directory.
pub const FILE: &str = concat!(
    env!("SEAWALL_REPOSITORY"),
    "/validation/wedge_entry_2d/case.yaml"
);

/// Target: mean relative error of the downward velocity over the experimental record.
const TOLERANCE: f64 = 0.05;
/// The impact speed [m/s] and the still-water level [m] of the case.
const V0: f64 = 5.05;
const LEVEL: f64 = 1.1;
/// The quick (CI) resolution [m].
const QUICK_DP: f64 = 0.02;

/// Run the validation into `out`; returns whether the target is met.
pub fn validate(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, String> {
    let probe = seawall_case::parse_str(CASE, FILE, overrides).map_err(|e| e.to_string())?;
    let mut dp = probe.build::<2>().map_err(|e| e.to_string())?.params.dp;
    let mut sets = Vec::new();
    if quick {
        dp = QUICK_DP;
        sets.push(format!("resolution.dp={dp}"));
    }
    sets.extend(overrides.iter().cloned());
    // The apex starts one dp above the still water; t = 0 of the experiment is the moment it
    // reaches the surface, dp / V0 later.
    sets.push(format!("bodies[0].position=[1.25,{}]", LEVEL + dp));
    let (_, report) = run_case::<2>(CASE, FILE, &sets, out, ctl)?;

    let body = read_csv(&out.join("bodies").join("wedge.csv"))?;
    let t_sim = body.column("time_s").ok_or("wedge.csv: no time_s column")?;
    let vy = body
        .column("v_y_m_per_s")
        .ok_or("wedge.csv: no v_y_m_per_s column")?;
    let delay = dp / V0;
    let t_ms: Vec<f64> = t_sim.iter().map(|t| (t - delay) * 1e3).collect();
    let down: Vec<f64> = vy.iter().map(|v| -v).collect();
    let exp = Series::parse(
        "yettou_2006",
        EXPERIMENT,
        "wedge_entry_yettou2006_velocity.csv",
    )?;
    let bem = Series::parse(
        "zhao_faltinsen_1993",
        BEM,
        "wedge_entry_zhao_faltinsen1993_bem_velocity.csv",
    )?;
    let (rt, rv) = (
        exp.column("t_ms").ok_or("no t_ms column")?,
        exp.column("v_down_m_s").ok_or("no v_down_m_s column")?,
    );
    let error = mean_abs_rel_error(&t_ms, &down, rt, rv, f64::INFINITY, 0.0)
        .ok_or("the simulated record does not cover the experiment")?;
    let (bt, bv) = (
        bem.column("t_ms").ok_or("no t_ms column")?,
        bem.column("v_down_m_s").ok_or("no v_down_m_s column")?,
    );
    let bem_error = mean_abs_rel_error(bt, bv, rt, rv, f64::INFINITY, 0.0);
    let passed = error <= TOLERANCE && report.escaped_particles == 0;

    let sim: Vec<(f64, f64)> = t_ms.iter().copied().zip(down.iter().copied()).collect();
    let exp_pts = exp
        .pairs("t_ms", "v_down_m_s")
        .ok_or("no t_ms/v_down_m_s")?;
    let bem_pts = bem
        .pairs("t_ms", "v_down_m_s")
        .ok_or("no t_ms/v_down_m_s")?;
    let refs: [(&str, &[(f64, f64)]); 2] = [
        ("Yettou et al. 2006, experiment", &exp_pts),
        ("Zhao & Faltinsen 1993, BEM", &bem_pts),
    ];
    let title = format!(
        "Wedge entry (25°, 94 kg/m, 5.05 m/s): velocity error {:.1} % at dp = {dp} m",
        error * 100.0
    );
    surge_chart(
        &out.join("velocity.svg"),
        &title,
        &sim,
        &format!("seawall, dp = {dp} m"),
        &refs,
        "t [ms] after the apex reaches the still-water level",
        "downward velocity [m/s]",
    )?;
    let metrics = json!({
        "case": "wedge_entry_2d",
        "metric": "mean absolute relative error of the wedge's downward velocity over the Yettou et al. (2006) points",
        "error": error,
        "bem_error": bem_error,
        "tolerance": TOLERANCE,
        "passed": passed,
        "dp_m": dp,
    });
    write_metrics(
        out,
        "wedge_entry_2d",
        &format!("dp = {dp} m"),
        metrics,
        &report,
    )?;
    println!(
        "  velocity error {:.2} % (target {:.0} %; the BEM curve: {})",
        error * 100.0,
        TOLERANCE * 100.0,
        bem_error.map_or("n/a".into(), |e| format!("{:.2} %", e * 100.0)),
    );
    print_verdict(out, &report, passed);
    Ok(passed)
}
