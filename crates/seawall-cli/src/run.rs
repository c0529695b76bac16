//! One run of a scene: the step loop, output, progress and the summary.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use seawall_boundary::{BodyDim, Boundary, BoundaryMethod, BoundaryParams, Dim, WallSpec, Walls};
use seawall_case::{CheckpointPolicy, Relaxation, Scene};
use seawall_fluid::{Particles, PhaseTimes, Simulation, StepError, Vector, checkpoint};
use serde_json::json;

use crate::body_output::{BodyWriter, restore};
use crate::diagnostics::DiagnosticsWriter;
use crate::gauges::GaugeWriter;
use crate::output::{FrameWriter, write_json, write_walls};
use crate::restart::{Progress, checkpoint_due, checkpoint_path, settings_hash, write_checkpoint};

/// Set by the Ctrl-C / SIGTERM handler of the `seawall` binary: the step loop then writes
/// a checkpoint and the summary and stops with [`RunError::Interrupted`].
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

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

/// Why a run stopped early.
#[derive(Debug)]
pub enum RunError {
    /// The scene could not be built (bad walls, say).
    Setup(String),
    /// Writing output failed.
    Io(std::io::Error),
    /// A step failed a check; the last good frame and the summary were written.
    Diverged(StepError),
    /// A step of the relaxation before t = 0 failed a check.
    Relaxation(StepError),
    /// Stopped by Ctrl-C or SIGTERM; a checkpoint of this step was written.
    Interrupted {
        /// The last step taken (of the relaxation, when `relaxation`).
        step: u64,
        /// Stopped during the relaxation before t = 0.
        relaxation: bool,
    },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Setup(e) => write!(f, "{e}"),
            RunError::Io(e) => write!(f, "writing output: {e}"),
            RunError::Diverged(e) => write!(f, "run diverged at {e}"),
            RunError::Relaxation(e) => write!(f, "relaxation before t = 0 diverged at {e}"),
            RunError::Interrupted {
                step,
                relaxation: false,
            } => {
                write!(f, "interrupted after step {step}; a checkpoint was written")
            }
            RunError::Interrupted {
                step,
                relaxation: true,
            } => {
                write!(
                    f,
                    "interrupted during the relaxation before t = 0, after its step {step}; a \
                     checkpoint was written"
                )
            }
        }
    }
}

impl From<std::io::Error> for RunError {
    fn from(e: std::io::Error) -> Self {
        RunError::Io(e)
    }
}

/// The initial positions of a scene's fluid particles.
fn positions_of<const D: usize>(scene: &Scene<D>) -> Vec<Vector<D>> {
    scene
        .positions
        .iter()
        .map(|p| Vector::<D>::from(*p))
        .collect()
}

/// The fluid particles of a scene.
pub fn particles_of<const D: usize>(scene: &Scene<D>) -> Particles<D> {
    let x = positions_of(scene);
    let v = scene
        .velocities
        .iter()
        .map(|p| Vector::<D>::from(*p))
        .collect();
    Particles::new(x, v, scene.params.rho0, scene.mass)
}

/// The walls of a scene; an error if fluid starts outside a tank.
pub fn walls_of<const D: usize>(scene: &Scene<D>) -> Result<Walls<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let walls = build_walls(scene)?;
    let outside = walls.escaped(&positions_of(scene));
    if let Some(&i) = outside.first() {
        return Err(RunError::Setup(format!(
            "{} fluid particles start outside the tank, the first (particle {i}) at {:?}: \
             move the fluid regions inside the walls",
            outside.len(),
            scene.positions[i]
        )));
    }
    Ok(walls)
}

fn build_walls<const D: usize>(scene: &Scene<D>) -> Result<Walls<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    Walls::new(&scene.walls, &scene.boundary, &scene.params, scene.mass).map_err(RunError::Setup)
}

/// The walls (with `extra` walls, the gates of the relaxation), bodies and sponge of a
/// scene.
pub fn boundary_of<const D: usize>(
    scene: &Scene<D>,
    extra: &[WallSpec],
) -> Result<Boundary<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    let specs: Vec<_> = scene.walls.iter().chain(extra).cloned().collect();
    let p = &scene.params;
    let walls = Walls::<D>::new(&specs, &scene.boundary, p, scene.mass).map_err(RunError::Setup)?;
    if let Some(wp) = &walls.wall_particles
        && let Some((i, w)) = wp.first_overlap(&scene.positions, p.dp)
    {
        return Err(RunError::Setup(format!(
            "walls: the `adami` wall particles fill space the fluid occupies: fluid particle \
             {i} at {:?} is closer than dp/2 to the wall particle at {:?}. A polyline holds \
             the fluid on its left, walking from its first point to its last, and a triangle \
             mesh on the side its normals (b - a) x (c - a) point to: give the points (or \
             each triangle's vertices) in the other order, or move the fluid regions off the \
             walls (wall particles fill the solid side to the kernel support); a relaxation \
             gate with fluid on both sides needs `relaxation.gate_force: monaghan_kos`",
            scene.positions[i],
            w.as_slice()
        )));
    }
    let mut boundary = Boundary::new(walls, &scene.bodies, &scene.boundary, p, scene.mass)
        .map_err(RunError::Setup)?;
    boundary.sponge = scene.sponge;
    Ok(boundary)
}

/// The boundary of the relaxation: the walls with the gates, or with
/// [`Relaxation::repulsive_gates`] the walls beside the gates as Monaghan & Kos walls.
fn gated_boundary_of<const D: usize>(
    scene: &Scene<D>,
    r: &Relaxation,
) -> Result<Boundary<D>, RunError>
where
    Dim<D>: BodyDim<D>,
{
    if !r.repulsive_gates {
        return boundary_of(scene, &r.gates);
    }
    let mut boundary = boundary_of(scene, &[])?;
    let params = BoundaryParams {
        method: BoundaryMethod::MonaghanKos,
        ..scene.boundary
    };
    let gates = Walls::<D>::new(&r.gates, &params, &scene.params, scene.mass)
        .map_err(|e| RunError::Setup(format!("relaxation.gates: {e}")))?;
    boundary.gates = Some(gates);
    Ok(boundary)
}

/// Take out of the scene the fluid particles that a body covers (inside it or within `dp/2`
/// of its surface; one exactly `dp/2` off, beside a face midway between two rows of the
/// fill, is kept on both sides alike): the fill of the fluid regions ignores bodies.
pub fn carve<const D: usize>(scene: &mut Scene<D>, boundary: &Boundary<D>)
where
    Dim<D>: BodyDim<D>,
{
    if boundary.bodies.is_empty() {
        return;
    }
    let gap = 0.5 * scene.params.dp * (1.0 - 1e-9);
    let keep: Vec<bool> = scene
        .positions
        .iter()
        .map(|p| {
            let x = Vector::<D>::from(*p);
            !boundary.bodies.iter().any(|b| b.near(&x, gap))
        })
        .collect();
    for v in [&mut scene.positions, &mut scene.velocities] {
        let mut k = keep.iter();
        v.retain(|_| *k.next().unwrap_or(&true));
    }
}

/// The damped settling phase before t = 0 (see [`Relaxation`]): step with the walls and
/// the gates, multiplying velocities by `exp(-dt / damping_time)` after each step, until
/// `sim`'s clock reaches `duration` (from 0, or from a checkpoint of the relaxation); then
/// give every particle its initial velocity back and restart the clock. `save` writes a
/// checkpoint: when `policy` says one is due, and at Ctrl-C (which then stops it with
/// [`RunError::Interrupted`]). Returns the number of steps taken in all.
fn relax<const D: usize>(
    (r, mut boundary): (&Relaxation, Boundary<D>),
    velocities: &[[f64; D]],
    sim: &mut Simulation<D>,
    policy: &CheckpointPolicy,
    save: &mut dyn FnMut(&Simulation<D>, &Boundary<D>) -> Result<(), RunError>,
) -> Result<u64, RunError>
where
    Dim<D>: BodyDim<D>,
{
    boundary.held = true;
    let mut last_checkpoint = (sim.step, Instant::now());
    while sim.time < r.duration {
        if INTERRUPTED.load(Ordering::Relaxed) {
            save(sim, &boundary)?;
            return Err(RunError::Interrupted {
                step: sim.step,
                relaxation: true,
            });
        }
        let since = last_checkpoint.1.elapsed().as_secs_f64();
        if checkpoint_due(policy, sim.step - last_checkpoint.0, since) {
            save(sim, &boundary)?;
            last_checkpoint = (sim.step, Instant::now());
        }
        sim.step(&mut boundary).map_err(RunError::Relaxation)?;
        let f = (-sim.dt / r.damping_time).exp();
        sim.particles.v.iter_mut().for_each(|v| *v *= f);
    }
    let steps = sim.step;
    let mut settled = std::mem::take(&mut sim.particles);
    // The variable viscosity restarts from alpha_min with the flow.
    settled.alpha.clear();
    for (v, &id) in settled.v.iter_mut().zip(&settled.id) {
        *v = Vector::<D>::from(velocities[id as usize]);
    }
    let (domain, params) = (sim.domain, sim.params.clone());
    // The relaxation's rates are dropped before the run's are made.
    *sim = Simulation::new(params.clone(), Particles::default());
    *sim = Simulation::new(params, settled);
    sim.domain = domain;
    Ok(steps)
}

/// The box a run's particles must stay in: the bounding box of the walls and the initial
/// fluid, widened on every side by its largest extent (room for splashes above an open
/// tank, and for free jets), so that a runaway particle stops the run with a message
/// instead of growing the neighbour grid without bound.
pub fn domain_of<const D: usize>(scene: &Scene<D>, walls: &Walls<D>) -> ([f64; D], [f64; D])
where
    Dim<D>: BodyDim<D>,
{
    let mut lo = [f64::INFINITY; D];
    let mut hi = [f64::NEG_INFINITY; D];
    let corners = walls
        .bounds()
        .map(|(l, h)| [l, h].map(|c| std::array::from_fn(|d| c[d])));
    for p in scene.positions.iter().chain(corners.iter().flatten()) {
        for d in 0..D {
            lo[d] = lo[d].min(p[d]);
            hi[d] = hi[d].max(p[d]);
        }
    }
    let size = (0..D)
        .map(|d| hi[d] - lo[d])
        .fold(scene.params.dp, f64::max);
    (lo.map(|l| l - size), hi.map(|h| h + size))
}

/// Run `scene` to its end time, writing frames, walls, checkpoints and `summary.json`
/// under `opts.out`; `probe` sees the simulation after every step (gauges, validation).
/// With `opts.restart`, continue from `opts.out/checkpoint` instead of starting at t = 0.
/// The scene's fluid particles move into the run: it returns the scene without them
/// (empty `positions` and `velocities`), so that they are not held twice.
pub fn run<const D: usize>(
    scene: &mut Scene<D>,
    opts: &RunOptions,
    probe: &mut dyn FnMut(&Simulation<D>),
) -> Result<RunReport, RunError>
where
    Dim<D>: BodyDim<D>,
{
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

    let bar = progress_bar(opts.quiet, scene.end_time);
    let max_steps = opts.max_steps.unwrap_or(u64::MAX);
    let end = scene.end_time;
    let mut failure = None;
    let mut good_time = sim.time;
    let mut last_checkpoint = (sim.step, Instant::now());
    let mut interrupted = false;
    while sim.time < end * (1.0 - 1e-12) && sim.step < max_steps {
        if INTERRUPTED.load(Ordering::Relaxed) {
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
            bar.set_position((sim.time / end * 1000.0) as u64);
            let rate = sim.step as f64 / prog.wall_seconds.max(1e-9);
            bar.set_message(format!(
                "t = {:.4} s, {} steps, {rate:.0} steps/s",
                sim.time, sim.step
            ));
        }
    }
    bar.finish_and_clear();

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
    let at = |e: &dyn std::fmt::Display| RunError::Setup(format!("{}: {e}", path.display()));
    let file = std::fs::File::open(&path).map_err(|e| at(&e))?;
    let len = file.metadata().map_err(|e| at(&e))?.len();
    let mut file = std::io::BufReader::new(file);
    let (mut sim, extra) =
        checkpoint::read::<D>(&mut file, len, scene.params.clone(), hash).map_err(|e| at(&e))?;
    let prog: Progress = serde_json::from_slice(&extra)
        .map_err(|e| RunError::Setup(format!("{}: bad run state: {e}", path.display())))?;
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
    let gauges = GaugeWriter::new(&opts.out, scene, None).map_err(RunError::Setup)?;
    let diagnostics =
        DiagnosticsWriter::new(&opts.out, scene, &boundary, None).map_err(RunError::Setup)?;
    let mut prog = Progress {
        next_frame: scene.output_interval,
        ..Progress::default()
    };
    // The particles live in `sim` now. A relaxation checks its gates against the scene's
    // positions and gives the initial velocities back at its end.
    if scene.relaxation.is_none() {
        (scene.positions, scene.velocities) = (Vec::new(), Vec::new());
    }
    let t_out = Instant::now();
    write_walls(&opts.out, &boundary.walls.points())?;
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
                restore(&mut gated, &prog.bodies).map_err(RunError::Setup)?;
            }
            // The particles live in `sim` now (the relaxation still needs their velocities).
            scene.positions = Vec::new();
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
                &scene.checkpoint,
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

fn progress_bar(quiet: bool, end: f64) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(1000);
    let style = ProgressStyle::with_template("{bar:30} {percent:>3}% {msg} eta {eta}")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_message(format!("t = 0 of {end} s"));
    bar
}
