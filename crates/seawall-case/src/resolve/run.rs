//! How the run goes: `time`, `output`, `limits`, `relaxation`, `checkpoint` and
//! `diagnostics`.

use seawall_fluid::IntegratorKind;

use super::Input;
use super::ctx::{R, num, or_default, positive, vector};
use super::walls::wall;
use crate::defaults;
use crate::schema::{GateForce, IntegratorChoice};
use crate::settings::{
    CheckpointPolicy, DiagnosticsSettings, GaugeSettings, Limits, OutputSettings,
    RelaxationSettings, TimeSettings,
};

/// `time:`.
pub(super) fn time(i: &Input, df: &mut Vec<(String, String)>) -> R<TimeSettings> {
    let (top, spec) = (&i.top, i.spec);
    let tc = top.key("time");
    let end = positive(&tc.key("end"), spec.time.end)?;
    let cfl = or_default(df, "time.cfl", spec.time.cfl, defaults::CFL, num);
    if !(cfl.is_finite() && cfl > 0.0 && cfl <= 1.0) {
        return Err(tc
            .key("cfl")
            .err(format!("expected a number in (0, 1], found {cfl}")));
    }
    let integrator = match or_default(
        df,
        "time.integrator",
        spec.time.integrator,
        defaults::INTEGRATOR,
        |i| {
            match i {
                IntegratorChoice::Leapfrog => "leapfrog",
                IntegratorChoice::PredictorCorrector => "predictor_corrector",
            }
            .into()
        },
    ) {
        IntegratorChoice::Leapfrog => IntegratorKind::Leapfrog,
        IntegratorChoice::PredictorCorrector => IntegratorKind::PredictorCorrector,
    };
    Ok(TimeSettings {
        end,
        cfl,
        integrator,
    })
}

/// `output:`; `end` bounds its interval.
pub(super) fn output(i: &Input, end: f64, df: &mut Vec<(String, String)>) -> R<OutputSettings> {
    let (top, spec) = (&i.top, i.spec);
    let oc = top.key("output");
    let (interval, fields) = match &spec.output {
        Some(o) => (o.interval, o.fields.clone()),
        None => (None, None),
    };
    let output_interval = match interval {
        Some(i) => {
            let c = oc.key("interval");
            positive(&c, i)?;
            if i > end {
                return Err(c.err(format!(
                    "expected at most time.end ({end}), found {i}: no frame would follow the first"
                )));
            }
            i
        }
        None => {
            let i = defaults::output_interval(end);
            df.push((
                "output.interval".into(),
                format!("{i} (time.end / {})", defaults::OUTPUT_FRAMES),
            ));
            i
        }
    };
    let output_fields = or_default(
        df,
        "output.fields",
        fields,
        defaults::OUTPUT_FIELDS.to_vec(),
        |f| {
            let names: Vec<&str> = f.iter().map(|x| x.name()).collect();
            format!("[{}]", names.join(", "))
        },
    );
    for (i, f) in output_fields.iter().enumerate() {
        if output_fields[..i].contains(f) {
            return Err(oc
                .key("fields")
                .idx(i)
                .err(format!("`{}` is listed twice", f.name())));
        }
    }
    Ok(OutputSettings {
        interval: output_interval,
        fields: output_fields,
    })
}

/// `limits:`.
pub(super) fn limits(i: &Input, df: &mut Vec<(String, String)>) -> R<Limits> {
    let (top, spec) = (&i.top, i.spec);
    let band = spec.limits.as_ref().and_then(|l| l.density_band);
    let density_band = or_default(df, "limits.density_band", band, defaults::DENSITY_BAND, num);
    let bc = top.key("limits").key("density_band");
    if !(density_band.is_finite() && density_band > 1.0) {
        return Err(bc.err(format!("expected a number > 1, found {density_band}")));
    }
    let stop = spec.limits.as_ref().and_then(|l| l.stop_on_penetration);
    let stop_on_penetration = or_default(
        df,
        "limits.stop_on_penetration",
        stop,
        defaults::STOP_ON_PENETRATION,
        |b| b.to_string(),
    );
    Ok(Limits {
        density_band,
        stop_on_penetration,
    })
}

/// `relaxation:` (its defaults need depth and c0, so they are resolved in `build`).
pub(super) fn relaxation(
    i: &Input,
    df: &mut Vec<(String, String)>,
) -> R<Option<RelaxationSettings>> {
    let (top, spec, d, base) = (&i.top, i.spec, i.d, &i.base);
    let relaxation = match &spec.relaxation {
        None => None,
        Some(r) => {
            let xc = top.key("relaxation");
            let duration = match r.duration {
                Some(t) => Some(positive(&xc.key("duration"), t)?),
                None => None,
            };
            let damping_time = match r.damping_time {
                Some(t) => Some(positive(&xc.key("damping_time"), t)?),
                None => None,
            };
            let gc = xc.key("gates");
            let mut gates = Vec::new();
            for (i, w) in r.gates.iter().flatten().enumerate() {
                gates.push(wall(&gc.idx(i), w, d, df, base)?);
            }
            Some(RelaxationSettings {
                duration,
                damping_time,
                gates,
                repulsive_gates: r.gate_force == Some(GateForce::MonaghanKos),
            })
        }
    };
    Ok(relaxation)
}

/// `checkpoint:`.
pub(super) fn checkpoint(i: &Input, df: &mut Vec<(String, String)>) -> R<CheckpointPolicy> {
    let (top, spec) = (&i.top, i.spec);
    let cc = top.key("checkpoint");
    let (steps, minutes) = match &spec.checkpoint {
        Some(c) => (c.every_steps, c.every_minutes),
        None => (None, None),
    };
    let every_steps = match steps {
        Some(0) => {
            return Err(cc
                .key("every_steps")
                .err("expected an integer >= 1, found 0"));
        }
        Some(n) => Some(n),
        None => defaults::CHECKPOINT_EVERY_STEPS,
    };
    let every_minutes = match minutes {
        Some(m) => Some(positive(&cc.key("every_minutes"), m)?),
        None => {
            let m = defaults::CHECKPOINT_EVERY_MINUTES;
            df.push(("checkpoint.every_minutes".into(), num(&m)));
            Some(m)
        }
    };
    let checkpoint = CheckpointPolicy {
        every_steps,
        every_minutes,
    };
    Ok(checkpoint)
}

/// `diagnostics:` (the default interval follows the `gauges`); `(output_interval, end)`
/// give the fallback and the upper bound of the interval.
pub(super) fn diagnostics(
    i: &Input,
    gauges: &[GaugeSettings],
    (output_interval, end): (f64, f64),
    df: &mut Vec<(String, String)>,
) -> R<DiagnosticsSettings> {
    let (top, spec, d) = (&i.top, i.spec, i.d);
    let intervals: Vec<f64> = gauges.iter().map(|g| g.interval).collect();
    let diagnostics_interval = match spec.diagnostics.as_ref().and_then(|x| x.interval) {
        Some(i) => {
            let ic = top.key("diagnostics").key("interval");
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
            let (i, rule) = defaults::diagnostics_interval(&intervals, output_interval);
            df.push(("diagnostics.interval".into(), format!("{i} ({rule})")));
            i
        }
    };
    let lc = top.key("diagnostics").key("circulation");
    let mut circulation_loops = Vec::new();
    for (i, l) in spec
        .diagnostics
        .iter()
        .flat_map(|x| x.circulation.iter().flatten())
        .enumerate()
    {
        let c = lc.idx(i);
        if d != 2 {
            return Err(c.err("circulation loops are 2D only (a circle in the plane)"));
        }
        let center = vector(&c.key("center"), &l.center, 2)?;
        let radius = positive(&c.key("radius"), l.radius)?;
        circulation_loops.push(([center[0], center[1]], radius));
    }
    Ok(DiagnosticsSettings {
        interval: diagnostics_interval,
        circulation_loops,
    })
}
