//! `seawall bench`: the step loop of a fixed dam-break scene at a chosen particle count,
//! timed by phase, as one JSON object.

use serde_json::json;

use seawall_boundary::{BodyDim, Dim};

use crate::embedded::{DAM_BREAK_2D, DAM_BREAK_2D_FILE, DAM_BREAK_3D, DAM_BREAK_3D_FILE};
use crate::error::RunError;
use crate::memory::peak_resident_bytes;
use crate::run::{RunOptions, RunReport, run_scene};

/// What to benchmark.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// 2 or 3.
    pub dimension: usize,
    /// Approximate number of fluid particles.
    pub particles: usize,
    /// Steps to time.
    pub steps: u64,
    /// Kernel name as in case files.
    pub kernel: String,
    /// `h / dp`.
    pub h_factor: f64,
}

/// Run the benchmark and return its JSON report.
pub fn bench(o: &BenchOptions) -> Result<serde_json::Value, RunError> {
    // The column is a x 2a (2D) or 0.2 x 0.3 x 0.4 m (3D): pick dp for the particle count.
    let n = o.particles.max(8) as f64;
    let (text, label, dp) = if o.dimension == 2 {
        (DAM_BREAK_2D, DAM_BREAK_2D_FILE, 0.05715 / (n / 2.0).sqrt())
    } else {
        (DAM_BREAK_3D, DAM_BREAK_3D_FILE, (0.024 / n).cbrt())
    };
    let sets = vec![
        format!("resolution.dp={dp}"),
        format!("resolution.h_factor={}", o.h_factor),
        format!("kernel={}", o.kernel),
        "relaxation=null".into(),
        "time.end=1000".into(),
        "output.interval=1000".into(),
        "checkpoint.every_minutes=1000".into(),
    ];
    let case = seawall_case::parse_str(text, label, &sets)?;
    let out = std::env::temp_dir().join(format!("seawall-bench-{}", std::process::id()));
    let opts = RunOptions {
        max_steps: Some(o.steps),
        quiet: true,
        ..RunOptions::new(&out)
    };
    let report = if o.dimension == 2 {
        timed::<2>(&case, &opts)
    } else {
        timed::<3>(&case, &opts)
    };
    let _ = std::fs::remove_dir_all(&out);
    let (r, neighbours, estimate) = report?;
    let peak = peak_resident_bytes();
    let p = r.phases;
    Ok(json!({
        "dimension": o.dimension,
        "particles": r.particles,
        "boundary_particles": r.boundary_particles,
        "steps": r.steps,
        "wall_seconds": r.wall_seconds,
        "particle_steps_per_second": r.particle_steps_per_second,
        "mean_neighbours": neighbours,
        "force_passes_per_step": 1,
        "pair_interactions_per_second": neighbours * r.particle_steps_per_second,
        "bytes_per_particle": peak.map(|b| b as f64 / r.particles as f64),
        "peak_resident_bytes": peak,
        "memory_estimate_bytes": estimate,
        "threads": rayon::current_num_threads(),
        "kernel": o.kernel,
        "h_factor": o.h_factor,
        "dp_m": dp,
        "phases": {
            "neighbour_search": p.neighbour_search,
            "fluid_interactions": p.fluid_interactions,
            "boundary_forces": p.boundary_forces,
            "integration": p.integration,
            "output": r.output_seconds,
        },
    }))
}

/// The run of `case` to `opts.max_steps`, the mean number of neighbours at its last step,
/// and the memory estimate of its particles and walls ([`seawall_fluid::memory::estimate`],
/// as `seawall check` gives it less the records, which the bench hardly keeps).
fn timed<const D: usize>(
    case: &seawall_case::Case,
    opts: &RunOptions,
) -> Result<(RunReport, f64, usize), RunError>
where
    Dim<D>: BodyDim<D>,
{
    let mut scene = case.build::<D>()?;
    let steps = opts.max_steps;
    let mut neighbours = 0.0;
    let r = run_scene(&mut scene, opts, &mut |sim| {
        if Some(sim.step) == steps {
            neighbours = sim.mean_neighbours();
        }
    })?;
    let estimate = crate::records::particles_estimate(&scene, (r.particles, r.boundary_particles));
    Ok((r, neighbours, estimate))
}
