//! The `run` and `check` commands on a loaded case: what they print and their exit status.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use seawall_boundary::rigid::Kinematics;
use seawall_boundary::{BodyDim, Dim};
use seawall_case::{Case, CaseError};
use seawall_fluid::Simulation;

use seawall_run::assemble::{boundary_of, carve, particles_of, walls_of};
use seawall_run::{RunError, RunOptions, RunReport};

/// `seawall run`: run `case` into `opts.out`; exit status 0 when it ran to its end time, 1
/// when it diverged or could not write its output, 2 on a case error, 130 after Ctrl-C.
pub fn run_case(case: &Case, opts: &RunOptions) -> ExitCode {
    report_run(case.name(), opts, seawall_run::run_case(case, opts))
}

/// `seawall check`: print the scene `case` builds, with every default applied, and what
/// `opts` asks for; exit status 0, or 2 on an error.
pub fn check_case(case: &Case, opts: &CheckOptions) -> ExitCode {
    match case.dimension() {
        2 => check_dim::<2>(case, opts),
        _ => check_dim::<3>(case, opts),
    }
}

/// Print a case error; exit status 2.
pub fn case_error(e: &CaseError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(2)
}

/// Print what a run of the case `name` did, or why it stopped; its exit status.
fn report_run(name: &str, opts: &RunOptions, result: Result<RunReport, RunError>) -> ExitCode {
    match result {
        Ok(r) => {
            println!(
                "{}: {} particles ({} boundary), {} steps to t = {:.4} s in {:.2} s ({:.3e} particle-steps/s), output {:.2} s",
                name,
                r.particles,
                r.boundary_particles,
                r.steps,
                r.simulated_time,
                r.wall_seconds,
                r.particle_steps_per_second,
                r.output_seconds
            );
            if r.spilled_particles > 0 {
                println!(
                    "{} particles spilled out of an open tank and were taken out of the run",
                    r.spilled_particles
                );
            }
            println!("wrote {}", opts.out.display());
            ExitCode::SUCCESS
        }
        Err(e @ RunError::Interrupted { .. }) => {
            eprintln!("{e}");
            eprintln!(
                "continue with: seawall run --restart {}",
                opts.out.display()
            );
            ExitCode::from(130)
        }
        Err(RunError::Case(e)) => case_error(&e),
        Err(e @ RunError::Exists(_)) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Err(RunError::Diverged(e)) => {
            eprintln!("error: run diverged: {e}");
            eprintln!(
                "the last good frame and summary.json are in {}",
                opts.out.display()
            );
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

/// What `seawall check` was asked beyond the case.
pub struct CheckOptions {
    /// Measure the costs.
    pub costs: bool,
    /// The target error and the sweep to read (`None`: the default places).
    pub target_error: Option<(f64, Option<PathBuf>)>,
    /// The case file, for the default sweep beside it.
    pub case_file: PathBuf,
}

fn check_dim<const D: usize>(case: &Case, opts: &CheckOptions) -> ExitCode
where
    Dim<D>: BodyDim<D>,
{
    let mut scene = match case.build::<D>() {
        Ok(s) => s,
        Err(e) => return case_error(&e),
    };
    let built = walls_of(&scene).and_then(|_| boundary_of(&scene, &[]));
    let mut boundary = match built {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    carve(&mut scene, &boundary);
    let p = &scene.params;
    let mut sim = Simulation::new(p.clone(), particles_of(&scene));
    sim.initialise(&mut boundary);
    let n = scene.positions.len();
    let bytes = seawall_run::records::particles_estimate(&scene, (n, boundary.len()));
    println!("case: {} ({}D)", scene.name, D);
    println!("fluid particles: {n}");
    println!("boundary particles: {}", boundary.len());
    println!(
        "dp = {} m, h = {} m ({} dp), kernel {:?}",
        p.dp,
        p.h,
        p.h / p.dp,
        p.kernel
    );
    println!(
        "rho0 = {} kg/m^3, c0 = {:.4} m/s, gamma = {}, depth H = {} m",
        p.rho0, p.c0, p.gamma, scene.depth
    );
    println!(
        "alpha = {}, beta = {}, xsph eps = {}, density {:?}, integrator {:?}",
        p.alpha, p.beta, p.xsph_eps, p.density, p.integrator
    );
    match p.variable_alpha {
        None => println!(
            "viscosity switches: Balsara (eq 33) {}, variable alpha (eq 34) off",
            if p.balsara { "on" } else { "off" }
        ),
        Some(va) => println!(
            "viscosity switches: Balsara (eq 33) {}, variable alpha (Morris & Monaghan 1997, \
             eq 34) in [{}, {}], tau = h / ({} c), alpha above unused",
            if p.balsara { "on" } else { "off" },
            va.alpha_min,
            va.alpha_max,
            va.decay
        ),
    }
    match p.artificial_stress {
        None => println!("artificial stress: off"),
        Some(st) => println!(
            "artificial stress (Monaghan 2000): epsilon = {}, n = {}, on negative pressures",
            st.epsilon, st.n
        ),
    }
    match p.density_diffusion {
        None => println!("density diffusion: off"),
        Some(d) => println!(
            "density diffusion: Molteni & Colagrossi (2009), delta = {}{}",
            d.delta,
            if d.hydrostatic {
                ", hydrostatic part taken out (Fourtakas et al. 2019)"
            } else {
                ""
            }
        ),
    }
    if scene.boundary.method == seawall_boundary::BoundaryMethod::Adami {
        println!(
            "boundary: Adami et al. (2012) wall particles to the kernel support, behind the \
             walls on the fluid's lattice, inside each body on its own (whole cells of about \
             dp across its bounding box)"
        );
    } else if scene.boundary.method == seawall_boundary::BoundaryMethod::MonaghanKos {
        println!(
            "boundary: Monaghan & Kos (1999) wall force B Gamma(y/h) / y, B = {:.4} m^2/s^2",
            scene.boundary.kos_scale
        );
    } else {
        println!(
            "boundary: {:?}, K = {:.4} m^2/s^2, spacing ratio {}",
            scene.boundary.method, scene.boundary.k, scene.boundary.spacing_ratio
        );
    }
    for b in &boundary.bodies {
        let motion = match &b.rigid.kinematics {
            Kinematics::Prescribed { law, .. } => format!("prescribed: {law}"),
            other => format!("{other:?}"),
        };
        println!(
            "body {}: mass {:.4} kg, {} boundary particles, {motion}",
            b.name,
            b.rigid.mass,
            b.len(),
        );
    }
    if let Some(s) = &scene.sponge {
        println!(
            "sponge: a = -sigma(x) v, sigma rising as the square from 0 at x = {} m to {} 1/s \
             at x = {} m and beyond",
            s.x_start, s.sigma_max, s.x_end
        );
    }
    println!(
        "end time {} s, output every {} s, diagnostics every {} s, CFL {}",
        scene.end_time, scene.output_interval, scene.diagnostics_interval, p.cfl
    );
    println!(
        "first dt = {:.4e} s (about {:.0} steps)",
        sim.dt,
        scene.end_time / sim.dt
    );
    let mib = |b: usize| b as f64 / (1024.0 * 1024.0);
    println!(
        "memory estimate: {:.1} MiB (the gauges' and diagnostics' rows of one output \
         interval included)",
        mib(seawall_run::records::estimate(&scene, bytes))
    );
    for g in &scene.gauges {
        match &g.kind {
            seawall_case::GaugeKind::Runup { samples, level } => println!(
                "gauge {}: Runup {{ {} samples along the beach, level: {level} }}, every {} s",
                g.name,
                samples.len(),
                g.interval
            ),
            kind => println!("gauge {}: {kind:?}, every {} s", g.name, g.interval),
        }
    }
    for w in seawall_run::advice::warnings(&scene) {
        println!("warning: {w}");
    }
    if !scene.defaults_applied.is_empty() {
        println!("defaults applied:");
        for (k, v) in &scene.defaults_applied {
            println!("  {k} = {v}");
        }
    }
    if opts.costs {
        let costs = seawall_run::costs::measure(&scene, &mut boundary, COST_BUDGET_S);
        for line in costs.lines() {
            println!("cost: {line}");
        }
    }
    if let Some((target, sweep)) = &opts.target_error {
        let default = [
            Path::new("validation")
                .join(&scene.name)
                .join("results/sweep/sweep.csv"),
            opts.case_file
                .parent()
                .unwrap_or(Path::new("."))
                .join("sweep/sweep.csv"),
        ];
        let file = match sweep {
            Some(f) => Some(f.clone()),
            None => default.into_iter().find(|f| f.exists()),
        };
        let Some(file) = file else {
            eprintln!(
                "error: --target-error: no sweep of `{}` found (validation/{}/results/sweep/sweep.csv \
                 or sweep/sweep.csv beside the case); run `seawall sweep` or give --sweep FILE",
                scene.name, scene.name
            );
            return ExitCode::from(2);
        };
        match seawall_validate::sweep::suggestion(&file, *target) {
            Ok(text) => println!("{text}"),
            Err(e) => {
                eprintln!("error: {}: {e}", file.display());
                return ExitCode::from(2);
            }
        }
    }
    ExitCode::SUCCESS
}

/// Wall seconds `seawall check` spends measuring the costs.
const COST_BUDGET_S: f64 = 2.0;
