//! `seawall validate spheric2`: the SPHERIC test 2 dam break on a box (Kleefsman et al.
//! 2005) in 3D, against the MARIN experiment: water heights H1-H4 and pressures P1, P3 on
//! the box over 0-6 s. See `validation/spheric2/README.md`.

use std::path::Path;
use std::time::SystemTime;

use serde_json::json;

use crate::chart::{Panel, line_panels};
use crate::metrics::{first_crossing, mean_abs_error, peak, time_average};
use crate::reference::Series;
use crate::runner::{Control, gauge_rows, print_verdict, run_case, stopped_run, write_metrics};
use seawall_run::frames::write_json;
use seawall_run::memory::peak_resident_bytes;

/// The case, embedded so that validation runs from any directory.
pub const CASE: &str = include_str!("../../../validation/spheric2/case.yaml");
/// The case file's absolute path: the label of its errors, and where the geometry files it
/// names are read from, from any directory.
pub const FILE: &str = concat!(env!("SEAWALL_REPOSITORY"), "/validation/spheric2/case.yaml");
const REFERENCE: &str =
    include_str!("../../../validation/spheric2/reference/spheric_test2_kleefsman2005_subset.csv");
const REFERENCE_FILE: &str = "spheric_test2_kleefsman2005_subset.csv";

/// The case's height gauges: name, x \[m\], and the reference column it is compared with.
/// The file's H1 and H3 are swapped: its "H1" is wet first (0.19 s) and its "H3" last
/// (0.92 s), while the gauge nearest the column, at x = 1.488 m, must be wet first and the
/// one behind the box, at 0.496 m, last (README.md; the run's own wetting order agrees).
const HEIGHTS: [(&str, f64, &str); 4] = [
    ("H1", 0.496, "H3_m"),
    ("H2", 0.992, "H2_m"),
    ("H3", 1.488, "H1_m"),
    ("H4", 2.638, "H4_m"),
];
/// The case's pressure gauges, their height above the floor \[m\] and reference columns.
const PRESSURES: [(&str, f64, &str); 2] = [("P1", 0.021, "P1_Pa"), ("P3", 0.101, "P3_Pa")];
/// The end of the comparison window \[s\].
const WINDOW_END: f64 = 6.0;
/// The column height the height errors are relative to \[m\].
const COLUMN_HEIGHT: f64 = 0.55;
/// A height gauge is reached when the water there first stands this deep \[m\].
const WET_DEPTH: f64 = 0.02;
/// The box is reached when P1 first reads this \[Pa\].
const IMPACT_PRESSURE: f64 = 1000.0;
/// The P1 plateau: the time average over this window \[s\], after the impact has passed
/// and before the wave reflected from the tank's end returns.
const PLATEAU: (f64, f64) = (1.0, 2.0);
/// Targets: mean absolute height error over the column height, arrival time \[s\], and
/// the relative error of the P1 plateau.
const TOLERANCE_HEIGHT: f64 = 0.05;
const TOLERANCE_ARRIVAL: f64 = 0.05;
const TOLERANCE_PLATEAU: f64 = 0.15;
/// The quick (CI) mode: dp = 0.05 m (about 5 000 particles) up to t = 1.5 s, past the
/// impact and the front's arrival at every gauge.
const QUICK: [&str; 2] = ["resolution.dp=0.05", "time.end=1.5"];

/// One gauge's record against the experiment.
struct Gauge {
    name: &'static str,
    label: String,
    sim: Vec<(f64, f64)>,
    reference: Vec<(f64, f64)>,
    /// The first time the gauge reads its arrival threshold: seawall, experiment.
    arrival: [Option<f64>; 2],
}

impl Gauge {
    /// The arrival error \[s\], seawall minus experiment.
    fn arrival_error(&self) -> Option<f64> {
        Some(self.arrival[0]? - self.arrival[1]?)
    }
}

/// The gauge records of a run and the figures compared.
struct Analysis {
    resolution: String,
    t_end: f64,
    heights: Vec<Gauge>,
    pressures: Vec<Gauge>,
    /// Mean absolute height error over the column height, per height gauge.
    height_errors: Vec<Option<f64>>,
    /// The same for H1 and H3 compared with the file's columns as labelled.
    as_labelled: [Option<f64>; 2],
    /// The P1 plateau \[Pa\]: seawall, experiment.
    plateau: [Option<f64>; 2],
}

/// `(t, value)` of the reference column `column`.
fn reference(series: &Series, column: &str) -> Result<Vec<(f64, f64)>, String> {
    series
        .pairs("t_s", column)
        .ok_or(format!("{REFERENCE_FILE}: no t_s, {column} columns"))
}

impl Analysis {
    /// Reads the gauges of the run in `out` up to `t_end` \[s\] and the experiment.
    fn new(out: &Path, dp: f64, t_end: f64) -> Result<Self, String> {
        let series = Series::parse("spheric2", REFERENCE, REFERENCE_FILE)?;
        // A dry height gauge stands at zero depth (the floor is z = 0); a dry pressure
        // gauge reads zero.
        let record = |name: &str, column: &str| -> Result<Vec<(f64, f64)>, String> {
            Ok(gauge_rows(out, name, column)?
                .into_iter()
                .map(|(t, v)| (t, v.unwrap_or(0.0)))
                .collect())
        };
        let arrival = |pts: &[(f64, f64)], threshold: f64| {
            first_crossing(pts, threshold).filter(|&t| t <= t_end)
        };
        let mut heights = Vec::new();
        for (name, x, column) in HEIGHTS {
            let sim = record(name, "eta_m")?;
            let reference = reference(&series, column)?;
            // The reservoir gauge is wet from the start: no arrival.
            let arrival = if name == "H4" {
                [None, None]
            } else {
                [arrival(&sim, WET_DEPTH), arrival(&reference, WET_DEPTH)]
            };
            heights.push(Gauge {
                name,
                label: format!("{name} (x = {x} m): water height [m]"),
                sim,
                reference,
                arrival,
            });
        }
        let mut pressures = Vec::new();
        for (name, z, column) in PRESSURES {
            let sim = record(name, "p_pa")?;
            let reference = reference(&series, column)?;
            pressures.push(Gauge {
                name,
                label: format!("{name} (z = {z} m): pressure [Pa]"),
                arrival: [
                    arrival(&sim, IMPACT_PRESSURE),
                    arrival(&reference, IMPACT_PRESSURE),
                ],
                sim,
                reference,
            });
        }
        let error = |sim: &[(f64, f64)], reference: &[(f64, f64)]| {
            mean_abs_error(sim, reference, t_end).map(|e| e.0 / COLUMN_HEIGHT)
        };
        let height_errors = heights
            .iter()
            .map(|g| error(&g.sim, &g.reference))
            .collect();
        let as_labelled = [("H1_m", 0), ("H3_m", 2)].map(|(column, i)| {
            reference(&series, column)
                .ok()
                .and_then(|r| error(&heights[i].sim, &r))
        });
        let p1 = &pressures[0];
        let plateau = [&p1.sim, &p1.reference].map(|pts| time_average(pts, PLATEAU.0, PLATEAU.1));
        Ok(Self {
            resolution: format!("dp = {dp} m"),
            t_end,
            heights,
            pressures,
            height_errors,
            as_labelled,
            plateau,
        })
    }

    /// The P1 plateau's relative error.
    fn plateau_error(&self) -> Option<f64> {
        Some((self.plateau[0]? - self.plateau[1]?) / self.plateau[1]?)
    }

    /// Whether every height error, every arrival and the P1 plateau meet their targets
    /// (the plateau only where the record reaches its window).
    fn targets_met(&self) -> bool {
        let heights = self
            .height_errors
            .iter()
            .all(|e| e.is_some_and(|e| e <= TOLERANCE_HEIGHT));
        let arrivals = self
            .heights
            .iter()
            .filter(|g| g.name != "H4")
            .chain(&self.pressures[..1])
            .all(|g| {
                g.arrival_error()
                    .is_some_and(|e| e.abs() <= TOLERANCE_ARRIVAL)
            });
        let plateau = self.t_end < PLATEAU.1
            || self
                .plateau_error()
                .is_some_and(|e| e.abs() <= TOLERANCE_PLATEAU);
        heights && arrivals && plateau
    }

    /// Writes `heights.svg` and `pressures.svg` into `out`.
    fn charts(&self, out: &Path) -> Result<(), String> {
        let sim_label = format!("seawall, {}", self.resolution);
        for (file, title, gauges) in [
            (
                "heights.svg",
                "SPHERIC test 2: water heights",
                &self.heights,
            ),
            (
                "pressures.svg",
                "SPHERIC test 2: pressure on the box",
                &self.pressures,
            ),
        ] {
            let panels: Vec<Panel> = gauges
                .iter()
                .map(|g| Panel {
                    y_label: &g.label,
                    curves: vec![
                        (sim_label.as_str(), g.sim.as_slice()),
                        ("experiment (Kleefsman et al. 2005)", g.reference.as_slice()),
                    ],
                })
                .collect();
            line_panels(&out.join(file), title, "t [s]", (0.0, self.t_end), &panels)?;
        }
        Ok(())
    }

    /// The figures as JSON, with `passed`.
    fn metrics(&self, passed: bool) -> serde_json::Value {
        let gauge = |g: &Gauge, error: Option<f64>| {
            let peak_of = |pts: &[(f64, f64)]| peak(pts, self.t_end);
            json!({
                "arrival_s": g.arrival[0],
                "arrival_experiment_s": g.arrival[1],
                "arrival_error_s": g.arrival_error(),
                "mean_abs_error_over_column_height": error,
                "peak": peak_of(&g.sim).map(|p| p.1),
                "peak_time_s": peak_of(&g.sim).map(|p| p.0),
                "peak_experiment": peak_of(&g.reference).map(|p| p.1),
                "peak_experiment_time_s": peak_of(&g.reference).map(|p| p.0),
            })
        };
        let mut gauges = serde_json::Map::new();
        for (g, e) in self.heights.iter().zip(&self.height_errors) {
            gauges.insert(g.name.into(), gauge(g, *e));
        }
        for g in &self.pressures {
            gauges.insert(g.name.into(), gauge(g, None));
        }
        json!({
            "case": "spheric2",
            "metric": "water heights H1-H4: mean absolute error over 0-6 s relative to the 0.55 m column; arrival: first time a height gauge reads 0.02 m or P1 reads 1 kPa, against the experiment; P1 plateau: time average over 1-2 s, relative error; peaks reported, not judged",
            "resolution": self.resolution,
            "t_end": self.t_end,
            "gauges": gauges,
            "h1_h3_as_labelled_in_the_file": self.as_labelled,
            "plateau_window_s": PLATEAU,
            "plateau_pa": self.plateau[0],
            "plateau_experiment_pa": self.plateau[1],
            "plateau_error": self.plateau_error(),
            "tolerance_height": TOLERANCE_HEIGHT,
            "tolerance_arrival_s": TOLERANCE_ARRIVAL,
            "tolerance_plateau": TOLERANCE_PLATEAU,
            "passed": passed,
        })
    }

    /// Prints the figures against the targets.
    fn print(&self) {
        let pct = |e: Option<f64>| e.map_or("-".into(), |e| format!("{:.1} %", e * 100.0));
        let secs = |t: Option<f64>| t.map_or("-".into(), |t| format!("{t:.3} s"));
        for (g, e) in self.heights.iter().zip(&self.height_errors) {
            print!(
                "  {}: mean |height error| / 0.55 m over t <= {:.2} s: {} (target {:.0} %)",
                g.label.split(':').next().unwrap_or(g.name),
                self.t_end,
                pct(*e),
                TOLERANCE_HEIGHT * 100.0
            );
            if g.name == "H4" {
                println!(", in the reservoir (no arrival)");
            } else {
                println!(
                    "; reached (>= {WET_DEPTH} m) at {} against {} ({})",
                    secs(g.arrival[0]),
                    secs(g.arrival[1]),
                    g.arrival_error()
                        .map_or("-".into(), |e| format!("{:+.3} s", e))
                );
            }
        }
        println!(
            "  the file's H1/H3 labels as given (x = 0.496 m against its H1, 1.488 m against \
             its H3): {} and {}",
            pct(self.as_labelled[0]),
            pct(self.as_labelled[1])
        );
        let p1 = &self.pressures[0];
        println!(
            "  P1 reached (>= {IMPACT_PRESSURE} Pa) at {} against {} ({}; target {} s)",
            secs(p1.arrival[0]),
            secs(p1.arrival[1]),
            p1.arrival_error()
                .map_or("-".into(), |e| format!("{:+.3} s", e)),
            TOLERANCE_ARRIVAL
        );
        let pa = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.0} Pa"));
        println!(
            "  P1 plateau (mean over {}-{} s): {} against {}: {} (target {:.0} %)",
            PLATEAU.0,
            PLATEAU.1,
            pa(self.plateau[0]),
            pa(self.plateau[1]),
            self.plateau_error()
                .map_or("-".into(), |e| format!("{:+.1} %", e * 100.0)),
            TOLERANCE_PLATEAU * 100.0
        );
        for g in &self.pressures {
            let show = |p: Option<(f64, f64)>| {
                p.map_or("-".into(), |(t, v)| format!("{v:.0} Pa at {t:.3} s"))
            };
            println!(
                "  {} peak (reported, not judged): {} against {}",
                g.name,
                show(peak(&g.sim, self.t_end)),
                show(peak(&g.reference, self.t_end))
            );
        }
    }
}

/// Run the validation into `out`; returns whether every target is met and no particle
/// leaves the tank. A run that stops early (interrupted with Ctrl-C, or diverged) is an
/// error, after the figures of its record up to the stop are printed and written
/// (`metrics.json` with `run_error`, the charts); an interrupted run continues with
/// `seawall validate spheric2 --resume` (same options).
pub fn validate(
    out: &Path,
    quick: bool,
    overrides: &[String],
    ctl: &Control,
) -> Result<bool, String> {
    let mut sets: Vec<String> = Vec::new();
    if quick {
        sets.extend(QUICK.iter().map(|s| s.to_string()));
    }
    sets.extend(overrides.iter().cloned());
    let started = SystemTime::now();
    let (scene, report) = match run_case::<3>(CASE, FILE, &sets, out, ctl) {
        Ok(run) => run,
        Err(e) => {
            let Some((t_stop, summary)) = stopped_run(out, started) else {
                return Err(e);
            };
            let dp = summary["dp_m"].as_f64().ok_or("summary.json: no dp_m")?;
            let a = Analysis::new(out, dp, t_stop.min(WINDOW_END))?;
            a.charts(out)?;
            let mut metrics = a.metrics(false);
            metrics["dp_m"] = json!(dp);
            metrics["run_error"] = json!(e);
            metrics["summary"] = summary;
            write_json(&out.join("metrics.json"), &metrics).map_err(|e| e.to_string())?;
            println!(
                "spheric2: {}: the run stopped at t = {t_stop:.3} s; its record up to there:",
                a.resolution
            );
            a.print();
            println!("  wrote {}", out.join("metrics.json").display());
            return Err(format!("{e} (FAILED: the run did not reach the end)"));
        }
    };
    let a = Analysis::new(out, scene.params.dp, scene.end_time.min(WINDOW_END))?;
    a.charts(out)?;
    let passed = a.targets_met() && report.escaped_particles == 0;
    let particles = seawall_run::records::particles_estimate(
        &scene,
        (report.particles, report.boundary_particles),
    );
    let estimate = seawall_run::records::estimate(&scene, particles);
    let peak_rss = peak_resident_bytes();
    let mut metrics = a.metrics(passed);
    metrics["dp_m"] = json!(scene.params.dp);
    metrics["memory_estimate_bytes"] = json!(estimate);
    metrics["peak_resident_bytes"] = json!(peak_rss);
    write_metrics(out, "spheric2", &a.resolution, metrics, &report)?;
    a.print();
    let mib = |b: f64| b / (1024.0 * 1024.0);
    if let Some(peak) = peak_rss {
        println!(
            "  memory: estimate {:.1} MiB (seawall check), peak resident {:.1} MiB: {:+.1} %",
            mib(estimate as f64),
            mib(peak as f64),
            (estimate as f64 / peak as f64 - 1.0) * 100.0
        );
    }
    print_verdict(out, &report, passed);
    Ok(passed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_case_builds_and_the_experiment_gives_its_figures() {
        let scene = seawall_case::parse_str(CASE, FILE, &[])
            .unwrap()
            .build::<3>()
            .unwrap();
        // 65 x 53 x 29 particles in the column: about 10^5.
        assert_eq!(scene.positions.len(), 98_368);
        let names: Vec<&str> = scene.gauges.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["P1", "P3", "H1", "H2", "H3", "H4", "F"]);
        let series = Series::parse("spheric2", REFERENCE, REFERENCE_FILE).unwrap();
        assert_eq!(series.len(), 6100);
        // The wetting order of the file's columns: its H1 first, then H2, the box, its H3.
        let wet = |c: &str| first_crossing(&reference(&series, c).unwrap(), WET_DEPTH).unwrap();
        let (h1, h2, h3) = (wet("H1_m"), wet("H2_m"), wet("H3_m"));
        let p1 = first_crossing(&reference(&series, "P1_Pa").unwrap(), IMPACT_PRESSURE).unwrap();
        assert!(h1 < h2 && h2 < p1 && p1 < h3, "{h1} {h2} {p1} {h3}");
        // The P1 plateau over 1-2 s: 2876.6 Pa (the trapezoidal rule on the subset's rows).
        let plateau = time_average(&reference(&series, "P1_Pa").unwrap(), 1.0, 2.0).unwrap();
        assert!((plateau - 2876.64).abs() < 0.01, "{plateau}");
    }
}
