//! `stability.csv` and `metrics.json` of the studies.

use serde_json::{Value, json};

use super::Study;

/// A CSV field, quoted where it holds a comma or a quote.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A study's further measures as `key=value` pairs separated by spaces.
fn measures(extra: &Value) -> String {
    extra.as_object().map_or(String::new(), |m| {
        m.iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect::<Vec<_>>()
            .join(" ")
    })
}

/// `stability.csv`: one row per point.
pub(super) fn csv(studies: &[Study]) -> String {
    let mut text = String::from(
        "study,row,column,settings,classification,indicator,indicator_name,measures,steps,\
         wall_seconds,recommended,error\n",
    );
    for s in studies {
        for p in &s.points {
            let m = &p.measured;
            let fields = [
                s.name.to_string(),
                s.rows[p.cell.0].label.clone(),
                s.cols[p.cell.1].label.clone(),
                p.settings.join(" "),
                m.class.name().into(),
                m.indicator.map_or(String::new(), |v| format!("{v:e}")),
                s.indicator.into(),
                measures(&m.extra),
                m.steps.to_string(),
                format!("{:.3}", p.wall_seconds),
                p.recommended.to_string(),
                m.error.clone().unwrap_or_default(),
            ];
            let line: Vec<String> = fields.iter().map(|f| csv_field(f)).collect();
            text.push_str(&line.join(","));
            text.push('\n');
        }
    }
    text
}

/// The `metrics.json` of the studies.
pub(super) fn metrics(studies: &[Study], quick: bool, wall_seconds: f64) -> Value {
    let list: Vec<Value> = studies
        .iter()
        .map(|s| {
            let points: Vec<Value> = s
                .points
                .iter()
                .map(|p| {
                    json!({
                        "row": s.rows[p.cell.0].label,
                        "column": s.cols[p.cell.1].label,
                        "settings": p.settings,
                        "classification": p.measured.class.name(),
                        "indicator": p.measured.indicator,
                        "steps": p.measured.steps,
                        "wall_seconds": p.wall_seconds,
                        "recommended": p.recommended,
                        "error": p.measured.error,
                        "measures": p.measured.extra,
                    })
                })
                .collect();
            json!({
                "study": s.name,
                "title": s.title,
                "indicator": s.indicator,
                "criterion": s.criterion,
                "passed": s.passed(),
                "points": points,
            })
        })
        .collect();
    json!({
        "case": "stability",
        "metric": "each point stable / unstable (diverged) / inaccurate (the study's criterion); \
                   passed: every recommended setting stable",
        "quick": quick,
        "passed": studies.iter().all(Study::passed),
        "threads": rayon::current_num_threads(),
        "wall_seconds": wall_seconds,
        "studies": list,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_with_commas_or_quotes_are_quoted() {
        assert_eq!(csv_field("time.cfl=0.2"), "time.cfl=0.2");
        assert_eq!(
            csv_field("density_diffusion={method: fourtakas, delta: 0.1}"),
            "\"density_diffusion={method: fourtakas, delta: 0.1}\""
        );
        assert_eq!(csv_field("a \"b\""), "\"a \"\"b\"\"\"");
        assert_eq!(measures(&json!({"x": 1, "y": null})), "x=1 y=null");
    }
}
