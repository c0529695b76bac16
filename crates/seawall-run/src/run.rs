//! One run of a scene: the step loop, output, progress and the summary.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use seawall_boundary::{BodyDim, Boundary, Dim};
use seawall_case::Scene;
use seawall_fluid::{PhaseTimes, Simulation, StepError, checkpoint};
use serde_json::json;

use crate::assemble::{boundary_of, carve, domain_of, gated_boundary_of, particles_of, walls_of};
use crate::body_output::{BodyWriter, restore};
use crate::checkpoints::{
    Progress, checkpoint_due, checkpoint_path, settings_hash, write_checkpoint,
};
use crate::diagnostics::DiagnosticsWriter;
use crate::error::RunError;
use crate::frames::{FrameWriter, write_json, write_walls};
use crate::gauges::GaugeWriter;
use crate::interrupt::Interrupt;
use crate::invocation::{Invocation, holds_a_run};
use crate::progress::Indicator;
use crate::relaxation::relax;

/// How to run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// The run directory.
    pub out: PathBuf,
    /// Stop after this many steps.
    pub max_steps: Option<u64>,
    /// No progress bar.
    pub quiet: bool,
    /// Continue from the checkpoint in `out`.
    pub restart: bool,
    /// Stops the run between steps, with a checkpoint, when triggered.
    pub interrupt: Interrupt,
    /// Start a new run even where `out` holds one (else [`RunError::Exists`]).
    pub overwrite: bool,
    /// How the run was started, recorded in `out` for a restart.
    pub invocation: Option<Invocation>,
}

impl RunOptions {
    /// Run into `out` from t = 0 to the case's end time, with a progress bar on a terminal.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Self {
            out: out.into(),
            max_steps: None,
            quiet: false,
            restart: false,
            interrupt: Interrupt::new(),
            overwrite: false,
            invocation: None,
        }
    }
}

/// What a finished run measured.
#[derive(Clone, Debug)]
pub struct RunReport {
    /// Fluid particles.
    pub particles: usize,
    /// Boundary particles on the walls.
    pub boundary_particles: usize,
    /// Steps taken.
    pub steps: u64,
    /// Simulated time [s].
    pub simulated_time: f64,
    /// Wall time of the step loop alone [s].
    pub wall_seconds: f64,
    /// Wall time spent writing output [s].
    pub output_seconds: f64,
    /// Steps of the relaxation before t = 0.
    pub relaxation_steps: u64,
    /// Wall time of the relaxation [s].
    pub relaxation_seconds: f64,
    /// Fluid particles times steps over `wall_seconds`.
    pub particle_steps_per_second: f64,
    /// Most fluid particles found beyond a tank wall or inside a body at any frame.
    pub escaped_particles: usize,
    /// Fluid particles taken out of the run after they spilled over an open tank's wall.
    pub spilled_particles: usize,
    /// Where the step loop's time went (this process's steps only, after a restart).
    pub phases: PhaseTimes,
    /// The summary as written to `summary.json`.
    pub summary: serde_json::Value,
}

/// Run `scene` to its end time, writing frames, walls, checkpoints and `summary.json`
/// under `opts.out`; `probe` sees the simulation after every step (gauges, validation).
/// With `opts.restart`, continue from `opts.out/checkpoint` instead of starting at t = 0.
/// The scene's fluid particles move into the run: it returns the scene without them
/// (empty `positions` and `velocities`), so that they are not held twice.
pub fn run_scene<const D: usize>(
    scene: &mut Scene<D>,
    opts: &RunOptions,
    probe: &mut dyn FnMut(&Simulation<D>),
) -> Result<RunReport, RunError>
where
    Dim<D>: BodyDim<D>,
{
    if !opts.restart && !opts.overwrite && holds_a_run(&opts.out) {
        return Err(RunError::Exists(opts.out.clone()));
    }
    std::fs::create_dir_all(&opts.out).map_err(|e| {
        RunError::Setup(format!(
            "{}: cannot create the run directory: {e}",
            opts.out.display()
        ))
    })?;
    walls_of(scene)?;
    let boundary = boundary_of(scene, &[])?;
    carve(scene, &boundary);
    let hash = settings_hash(scene);
    let (mut sim, mut boundary, mut frames, mut bodies, mut gauges, mut diagnostics, mut prog) =
        if opts.restart {
            resume(scene, opts, boundary, hash, probe)?
        } else {
            start(scene, opts, boundary, hash, probe)?
        };

    let mut shown = Indicator::new(opts.quiet, sim.time, scene.end_time);
    let max_steps = opts.max_steps.unwrap_or(u64::MAX);
    let end = scene.end_time;
    let mut failure = None;
    let mut good_time = sim.time;
    let mut last_checkpoint = (sim.step, Instant::now());
    let mut interrupted = false;
    while sim.time < end * (1.0 - 1e-12) && sim.step < max_steps {
        if opts.interrupt.is_triggered() {
            write_checkpoint(
                &opts.out,
                &sim,
                hash,
                &mut prog,
                (&frames, &boundary, &bodies, &mut gauges, &mut diagnostics),
            )?;
            interrupted = true;
            break;
        }
        sim.dt = sim.dt.min(end - sim.time);
        good_time = sim.time;
        let t0 = Instant::now();
        let result = sim.step(&mut boundary).map(|()| {
            // Water splashed out of an open tank is gone from it: the run takes it out (timed
            // as integration, so that the phases add up to the step loop).
            let t = Instant::now();
            let spilled = boundary.spilled(&sim.particles.x);
            sim.remove(&spilled);
            sim.phases.integration += t.elapsed().as_secs_f64();
            spilled.len()
        });
        // The step loop's time includes taking out the spilled water.
        prog.wall_seconds += t0.elapsed().as_secs_f64();
        match result {
            Ok(spilled) => prog.spilled += spilled,
            Err(e) => {
                failure = Some(e);
                break;
            }
        }
        probe(&sim);
        let t0 = Instant::now();
        gauges.sample(&sim, &boundary.bodies);
        diagnostics.sample(&sim, &boundary);
        prog.output_seconds += t0.elapsed().as_secs_f64();
        if sim.time >= prog.next_frame * (1.0 - 1e-12) || sim.time >= end * (1.0 - 1e-12) {
            let t0 = Instant::now();
            frames.write(&sim.particles, &sim.params, sim.time)?;
            bodies.write(&boundary, sim.time)?;
            gauges.flush()?;
            diagnostics.flush()?;
            prog.escaped = prog.escaped.max(boundary.penetrated(&sim.particles.x));
            prog.last_frame_time = sim.time;
            while prog.next_frame <= sim.time * (1.0 + 1e-12) {
                prog.next_frame += scene.output_interval;
            }
            prog.output_seconds += t0.elapsed().as_secs_f64();
        }
        if checkpoint_due(
            &scene.checkpoint,
            sim.step - last_checkpoint.0,
            last_checkpoint.1.elapsed().as_secs_f64(),
        ) {
            let t0 = Instant::now();
            write_checkpoint(
                &opts.out,
                &sim,
                hash,
                &mut prog,
                (&frames, &boundary, &bodies, &mut gauges, &mut diagnostics),
            )?;
            prog.output_seconds += t0.elapsed().as_secs_f64();
            last_checkpoint = (sim.step, Instant::now());
        }
        if sim.step % 20 == 0 {
            let n = sim.particles.len();
            shown.update((sim.time, end), sim.step, n, prog.wall_seconds);
        }
    }
    shown.finish();

    let n = sim.particles.len();
    let mut report = RunReport {
        particles: n,
        boundary_particles: boundary.len(),
        steps: sim.step,
        simulated_time: sim.time,
        wall_seconds: prog.wall_seconds,
        output_seconds: prog.output_seconds,
        relaxation_steps: prog.relaxation_steps,
        relaxation_seconds: prog.relaxation_seconds,
        particle_steps_per_second: n as f64 * sim.step as f64 / prog.wall_seconds.max(1e-12),
        escaped_particles: prog.escaped,
        spilled_particles: prog.spilled,
        phases: sim.phases,
        summary: json!(null),
    };
    if failure.is_some() {
        // The last state that passed every check, as the final frame.
        if good_time > prog.last_frame_time && sim.rewind() {
            frames.write(&sim.particles, &sim.params, good_time)?;
        }
    } else {
        diagnostics.sample_last(&sim, &boundary);
    }
    gauges.flush()?;
    diagnostics.flush()?;
    report.summary = summary(scene, &report, frames.count(), failure.as_ref());
    report.summary["diagnostics"] = diagnostics.summary(D);
    if interrupted {
        report.summary["status"] = json!("interrupted");
    }
    write_json(&opts.out.join("summary.json"), &report.summary)?;
    match failure {
        Some(e) => Err(RunError::Diverged(e)),
        None if interrupted => Err(RunError::Interrupted {
            step: sim.step,
            relaxation: false,
        }),
        None => Ok(report),
    }
}

/// What the step loop carries: the simulation, the writers of frames, bodies, gauges and
/// diagnostics, and the run's bookkeeping.
type RunState<const D: usize> = (
    Simulation<D>,
    Boundary<D>,
    FrameWriter,
    BodyWriter,
    GaugeWriter<D>,
    DiagnosticsWriter,
    Progress,
);

/// The state of a run continued from the checkpoint in `opts.out` (one written during the
/// relaxation continues the relaxation, then starts the run at t = 0).
fn resume<const D: usize>(
    scene: &mut Scene<D>,
    opts: &RunOptions,
    mut boundary: Boundary<D>,
    hash: u64,
    probe: &mut dyn FnMut(&Simulation<D>),
) -> Result<RunState<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let path = checkpoint_path(&opts.out);
    let at = |e: &dyn std::fmt::Display| RunError::Checkpoint {
        path: path.clone(),
        reason: e.to_string(),
    };
    let file = std::fs::File::open(&path).map_err(|e| at(&e))?;
    let len = file.metadata().map_err(|e| at(&e))?.len();
    let mut file = std::io::BufReader::new(file);
    let (mut sim, extra) =
        checkpoint::read::<D>(&mut file, len, scene.params.clone(), hash).map_err(|e| at(&e))?;
    let prog: Progress =
        serde_json::from_slice(&extra).map_err(|e| at(&format!("bad run state: {e}")))?;
    let frames = FrameWriter::resume(&opts.out, &scene.output_fields, prog.frames.clone())?;
    let bodies = BodyWriter::new(
        &opts.out,
        &body_names(&boundary),
        prog.body_rows.clone(),
        prog.body_frames.clone(),
    )?;
    let gauges =
        GaugeWriter::new(&opts.out, scene, Some(prog.gauges.clone())).map_err(|e| at(&e))?;
    let diagnostics = DiagnosticsWriter::new(&opts.out, scene, &boundary, prog.diagnostics.clone())
        .map_err(|e| at(&e))?;
    sim.domain = Some(domain_of(scene, &boundary.walls));
    let writers = (frames, bodies, gauges, diagnostics);
    if prog.relaxing {
        return settle_and_begin(scene, opts, hash, boundary, sim, writers, prog, probe);
    }
    restore(&mut boundary, &prog.bodies).map_err(|e| at(&e))?;
    // The particles live in `sim` now.
    (scene.positions, scene.velocities) = (Vec::new(), Vec::new());
    scene.depths = Vec::new();
    let (frames, bodies, gauges, diagnostics) = writers;
    Ok((sim, boundary, frames, bodies, gauges, diagnostics, prog))
}

/// The state of a new run at t = 0: walls written, the relaxation done, the first
/// rates evaluated and frame 0 written.
fn start<const D: usize>(
    scene: &mut Scene<D>,
    opts: &RunOptions,
    boundary: Boundary<D>,
    hash: u64,
    probe: &mut dyn FnMut(&Simulation<D>),
) -> Result<RunState<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let mut sim = Simulation::new(scene.params.clone(), particles_of(scene));
    sim.domain = Some(domain_of(scene, &boundary.walls));
    let frames = FrameWriter::new(&opts.out, &scene.output_fields)?;
    let bodies = BodyWriter::new(&opts.out, &body_names(&boundary), Vec::new(), Vec::new())?;
    let gauges = GaugeWriter::new(&opts.out, scene, None)?;
    let diagnostics = DiagnosticsWriter::new(&opts.out, scene, &boundary, None)?;
    let mut prog = Progress {
        next_frame: scene.output_interval,
        ..Progress::default()
    };
    // The particles live in `sim` now. A relaxation checks its gates against the scene's
    // positions and gives the initial velocities back at its end.
    if scene.relaxation.is_none() {
        (scene.positions, scene.velocities) = (Vec::new(), Vec::new());
        scene.depths = Vec::new();
    }
    let t_out = Instant::now();
    write_walls(&opts.out, &boundary.walls.points())?;
    match &opts.invocation {
        Some(invocation) => invocation.write(&opts.out)?,
        None => match std::fs::remove_file(opts.out.join(crate::invocation::FILE)) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(e.into()),
            _ => {}
        },
    }
    prog.output_seconds = t_out.elapsed().as_secs_f64();
    let writers = (frames, bodies, gauges, diagnostics);
    settle_and_begin(scene, opts, hash, boundary, sim, writers, prog, probe)
}

/// The writers of frames, bodies, gauges and diagnostics.
type Outputs<const D: usize> = (FrameWriter, BodyWriter, GaugeWriter<D>, DiagnosticsWriter);

/// Run the scene's relaxation, if it has one, from `sim`'s state (the scene's fluid, or a
/// checkpoint of the relaxation, `prog.relaxing`), checkpointed as the step loop is; then
/// evaluate the first rates with the run's `boundary` and write frame 0.
#[allow(clippy::too_many_arguments)]
fn settle_and_begin<const D: usize>(
    scene: &mut Scene<D>,
    opts: &RunOptions,
    hash: u64,
    boundary: Boundary<D>,
    mut sim: Simulation<D>,
    (mut frames, mut bodies, mut gauges, mut diagnostics): Outputs<D>,
    mut prog: Progress,
    probe: &mut dyn FnMut(&Simulation<D>),
) -> Result<RunState<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let mut boundary = match scene.relaxation.clone() {
        None => boundary,
        Some(r) => {
            // The run's walls are built again after the relaxation, so that their wall
            // particles are not held beside those of the walls with the gates.
            drop(boundary);
            let mut gated = gated_boundary_of(scene, &r)?;
            if prog.relaxing {
                restore(&mut gated, &prog.bodies)?;
            }
            // The particles live in `sim` now (the relaxation still needs their velocities).
            (scene.positions, scene.depths) = (Vec::new(), Vec::new());
            if !opts.quiet && std::io::stderr().is_terminal() {
                eprintln!(
                    "relaxation: the fluid settles for {:.4} s of simulated time before t = 0 \
                     (from {:.4} s)",
                    r.duration, sim.time
                );
            }
            let (t0, before) = (Instant::now(), prog.relaxation_seconds);
            let velocities = std::mem::take(&mut scene.velocities);
            let mut save = |sim: &Simulation<D>, gated: &Boundary<D>| {
                prog.relaxing = true;
                prog.relaxation_steps = sim.step;
                prog.relaxation_seconds = before + t0.elapsed().as_secs_f64();
                let writers = (&frames, gated, &bodies, &mut gauges, &mut diagnostics);
                write_checkpoint(&opts.out, sim, hash, &mut prog, writers)
            };
            match relax(
                (&r, gated),
                &velocities,
                &mut sim,
                (&scene.checkpoint, &opts.interrupt),
                &mut save,
            ) {
                Ok(steps) => {
                    prog.relaxing = false;
                    prog.relaxation_steps = steps;
                    prog.relaxation_seconds = before + t0.elapsed().as_secs_f64();
                }
                Err(RunError::Relaxation(e)) => {
                    // Keep the last good state of the relaxation as frame 0 for inspection.
                    sim.rewind();
                    frames.write(&sim.particles, &sim.params, 0.0)?;
                    let s = json!({"case": scene.name, "dimension": D, "status": "diverged",
                        "error": format!("relaxation before t = 0: {e}")});
                    write_json(&opts.out.join("summary.json"), &s)?;
                    return Err(RunError::Relaxation(e));
                }
                Err(e) => return Err(e),
            }
            // The scene holds no fluid now: the walls were checked against it before.
            boundary_of(scene, &[])?
        }
    };
    sim.initialise(&mut boundary);
    // Phases count the step loop only, like `wall_seconds`.
    sim.phases = PhaseTimes::default();
    let t_out = Instant::now();
    frames.write(&sim.particles, &sim.params, 0.0)?;
    bodies.write(&boundary, 0.0)?;
    gauges.sample(&sim, &boundary.bodies);
    gauges.flush()?;
    diagnostics.sample(&sim, &boundary);
    diagnostics.flush()?;
    prog.output_seconds += t_out.elapsed().as_secs_f64();
    prog.escaped = boundary.penetrated(&sim.particles.x);
    probe(&sim);
    Ok((sim, boundary, frames, bodies, gauges, diagnostics, prog))
}

fn body_names<const D: usize>(boundary: &Boundary<D>) -> Vec<String>
where
    Dim<D>: BodyDim<D>,
{
    boundary.bodies.iter().map(|b| b.name.clone()).collect()
}

fn summary<const D: usize>(
    scene: &Scene<D>,
    r: &RunReport,
    frames: usize,
    failure: Option<&StepError>,
) -> serde_json::Value {
    json!({
        "case": scene.name,
        "dimension": D,
        "particles": r.particles,
        "boundary_particles": r.boundary_particles,
        "steps": r.steps,
        "simulated_time_s": r.simulated_time,
        "wall_seconds": r.wall_seconds,
        "output_seconds": r.output_seconds,
        "relaxation_steps": r.relaxation_steps,
        "relaxation_seconds": r.relaxation_seconds,
        "particle_steps_per_second": r.particle_steps_per_second,
        "threads": rayon::current_num_threads(),
        "frames": frames,
        "escaped_particles": r.escaped_particles,
        "spilled_particles": r.spilled_particles,
        "dp_m": scene.params.dp,
        "h_m": scene.params.h,
        "c0_m_per_s": scene.params.c0,
        "status": if failure.is_some() { "diverged" } else { "finished" },
        "error": failure.map(|e| e.to_string()),
    })
}
