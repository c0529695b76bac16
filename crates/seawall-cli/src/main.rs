//! `seawall`: run, check and validate WCSPH cases.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod commands;
mod describe;

use commands::CheckOptions;
use seawall_run::active_wait::ActiveWait;
use seawall_run::embedded::{DAM_BREAK_2D, DAM_BREAK_2D_FILE};
use seawall_run::invocation::Invocation;
use seawall_run::{Interrupt, RunError, RunOptions};
use seawall_validate::error::ValidateError;
use seawall_validate::report::Verdict;
use seawall_validate::runner::Control;

/// Fast weakly-compressible SPH for free-surface and coastal engineering.
#[derive(Parser)]
#[command(name = "seawall", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case (with no CASE, the embedded 2D dam break).
    Run {
        /// The case file (YAML); with `--restart`, the one the run was started with.
        case: Option<PathBuf>,
        /// Run directory [default: runs/<case name>].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a case value before validation, e.g. `--set resolution.dp=0.002`.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Worker threads [default: all cores].
        #[arg(long)]
        threads: Option<usize>,
        /// Stop after this many steps.
        #[arg(long)]
        max_steps: Option<u64>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Continue the run in DIR from its checkpoint (DIR is also the run directory),
        /// with the case file and `--set` overrides it was started with unless given again.
        #[arg(long, value_name = "DIR", conflicts_with = "out")]
        restart: Option<PathBuf>,
        /// Start a new run even where the run directory holds one.
        #[arg(long, conflicts_with = "restart")]
        overwrite: bool,
    },
    /// Print the scene a case builds, with every default applied.
    Check {
        /// The case file (YAML).
        case: PathBuf,
        /// Override a case value before validation.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Skip the measured costs (a few steps of the case, about 2 s).
        #[arg(long)]
        no_costs: bool,
        /// Suggest the cheapest swept setting whose error is at most this (a fraction,
        /// e.g. 0.03), from the case's sweep.
        #[arg(long, value_name = "E")]
        target_error: Option<f64>,
        /// The sweep to read [default: validation/<case name>/results/sweep/sweep.csv, or
        /// sweep/sweep.csv beside the case file].
        #[arg(long, value_name = "FILE", requires = "target_error")]
        sweep: Option<PathBuf>,
    },
    /// Time the step loop of a dam break at a given size; prints one JSON object.
    Bench {
        /// 2 or 3.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        dimension: u8,
        /// Approximate number of fluid particles.
        #[arg(long, default_value_t = 100_000)]
        particles: usize,
        /// Steps to time.
        #[arg(long, default_value_t = 200)]
        steps: u64,
        /// Worker threads [default: all cores].
        #[arg(long)]
        threads: Option<usize>,
        /// Kernel (`cubic_spline`, `wendland_c2`, `gaussian`).
        #[arg(long, default_value = "wendland_c2")]
        kernel: String,
        /// h / dp.
        #[arg(long, default_value_t = 1.3)]
        h_factor: f64,
    },
    /// Run a validation, a folder of `validation/` (such as `dam_break_2d`), and compare with
    /// experiment, or push every method to where it breaks (`stability`); run them all and
    /// write one report (`all`: `report.md`, `report.html`), or print the README's status
    /// table of the committed results, one row per validation (`status`).
    Validate {
        /// The validation (its folder's name), `all` or `status`.
        name: String,
        /// Output directory [default: runs/validate/<name>; with `all`, each validation in
        /// a directory of its own under it].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Coarse resolution, for a quick check (CI).
        #[arg(long)]
        quick: bool,
        /// Override a case value, e.g. `--set resolution.dp=0.000714375` for a/dp = 80.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Worker threads [default: all cores].
        #[arg(long)]
        threads: Option<usize>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Continue the run in the output directory from its checkpoint (after Ctrl-C);
        /// give the same options as the first time.
        #[arg(long)]
        resume: bool,
    },
    /// Run a validation (or a case file) over a grid of settings: `sweep.csv`, a table, and
    /// the charts `error_vs_time.svg` and `convergence.svg` (when `resolution.dp` varies).
    Sweep {
        /// A validation case (the error column is its primary error) or a case file (run
        /// with `seawall run`; no error column).
        case: String,
        /// A key and its values, e.g. `--vary resolution.dp=0.002,0.001` or `--vary
        /// 'density_diffusion={method: none},{method: fourtakas}'` (commas inside brackets, braces
        /// and quotes do not split); repeat for a grid, the first key varying slowest.
        #[arg(
            long = "vary",
            value_name = "KEY=V1,V2,...",
            required = true,
            allow_hyphen_values = true
        )]
        vary: Vec<String>,
        /// Pass `--quick` to every validation run (a varied key overrides its settings).
        #[arg(long)]
        quick: bool,
        /// Output directory [default: runs/sweep/<case>].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Runs at a time. Keep jobs x threads within the cores; parallel runs make the wall
        /// times noisy, so compare speeds with --jobs 1.
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
        jobs: u64,
        /// Worker threads of each run [default: the cores / jobs, at least 1].
        #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
        threads: Option<u64>,
        /// Report the cheapest stable setting whose error is at most this fraction (0.03
        /// for 3 %).
        #[arg(long, value_name = "E")]
        target_error: Option<f64>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let interrupt = Interrupt::new();
    let on_signal = interrupt.clone();
    if let Err(e) = ctrlc::set_handler(move || on_signal.trigger()) {
        eprintln!("warning: Ctrl-C will not write a checkpoint: {e}");
    }
    let threads = match &cli.command {
        Command::Run { threads, .. }
        | Command::Validate { threads, .. }
        | Command::Bench { threads, .. } => *threads,
        // The sweep's own work is in its child processes, which take --threads.
        Command::Check { .. } | Command::Sweep { .. } => None,
    };
    // Run the command itself on a pool thread, so that the parallel loops of each step do
    // not hand work from the main thread to the pool and back, and keep the other threads
    // polling for work while a run steps (`active_wait`).
    let steps = matches!(
        cli.command,
        Command::Run { .. } | Command::Validate { .. } | Command::Bench { .. }
    );
    let mut builder = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        builder = builder.num_threads(n);
    }
    match builder.build() {
        Ok(pool) => pool.install(|| {
            let _polling = steps.then(ActiveWait::start);
            command(cli.command, &interrupt)
        }),
        Err(e) => {
            eprintln!("error: could not start {threads:?} threads: {e}");
            ExitCode::from(2)
        }
    }
}

fn command(command: Command, interrupt: &Interrupt) -> ExitCode {
    match command {
        Command::Bench {
            dimension,
            particles,
            steps,
            threads: _,
            kernel,
            h_factor,
        } => {
            let o = seawall_run::bench::BenchOptions {
                dimension: dimension.into(),
                particles,
                steps,
                kernel,
                h_factor,
            };
            match seawall_run::bench::bench(&o) {
                Ok(report) => {
                    println!(
                        "{}",
                        serde_json::to_string_pretty(&report).unwrap_or_default()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Command::Run {
            case,
            out,
            set,
            threads: _,
            max_steps,
            quiet,
            restart,
            overwrite,
        } => {
            let (case, set) = match &restart {
                Some(dir) => match restart_invocation(dir, case, set) {
                    Ok(c) => c,
                    Err(e) => {
                        eprintln!("error: {e}");
                        return ExitCode::from(2);
                    }
                },
                None => (case, set),
            };
            let loaded = match &case {
                Some(path) => seawall_case::load(path, &set),
                None => seawall_case::parse_str(DAM_BREAK_2D, DAM_BREAK_2D_FILE, &set),
            };
            let loaded_case = match loaded {
                Ok(c) => c,
                Err(e) => return commands::case_error(&e),
            };
            let restarting = restart.is_some();
            let out = restart
                .or(out)
                .unwrap_or_else(|| Path::new("runs").join(loaded_case.name()));
            let opts = RunOptions {
                max_steps,
                quiet,
                restart: restarting,
                interrupt: interrupt.clone(),
                overwrite,
                invocation: Some(Invocation::new(case.as_deref(), &set)),
                ..RunOptions::new(out)
            };
            commands::run_case(&loaded_case, &opts)
        }
        Command::Check {
            case,
            set,
            no_costs,
            target_error,
            sweep,
        } => match seawall_case::load(&case, &set) {
            Ok(c) => {
                let opts = CheckOptions {
                    costs: !no_costs,
                    target_error: target_error.map(|e| (e, sweep)),
                    case_file: case.clone(),
                };
                commands::check_case(&c, &opts)
            }
            Err(e) => commands::case_error(&e),
        },
        Command::Validate {
            name,
            out,
            quick,
            set,
            threads: _,
            quiet,
            resume,
        } => {
            let out = out.unwrap_or_else(|| Path::new("runs").join("validate").join(&name));
            let ctl = Control {
                quiet,
                resume,
                interrupt: interrupt.clone(),
            };
            if name == "all" {
                return validate_all(&out, quick, &set, &ctl);
            }
            if name == "status" {
                let repository = Path::new(seawall_validate::REPOSITORY);
                return match seawall_validate::status::table(repository) {
                    Ok(table) => {
                        print!("{table}");
                        ExitCode::SUCCESS
                    }
                    Err(e) => {
                        eprintln!("error: {e}");
                        ExitCode::from(2)
                    }
                };
            }
            let result = seawall_validate::registry::run(&name, &out, quick, &set, &ctl);
            if let Err(e) = &result {
                if interrupt.is_triggered() {
                    eprintln!("{e}");
                    return ExitCode::from(130);
                }
                eprintln!("error: {e}");
            }
            let spec = seawall_validate::registry::spec(&name).filter(|_| quick);
            let verdict = Verdict::of(&result, spec.as_ref().map(|s| s.quick.expect));
            if let Some(spec) = spec {
                println!("{}", verdict.quick_statement(&spec.quick));
            }
            ExitCode::from(verdict.status())
        }
        Command::Sweep {
            case,
            vary,
            quick,
            out,
            jobs,
            threads,
            target_error,
        } => sweep_command(
            &case,
            &vary,
            quick,
            out,
            (jobs, threads),
            target_error,
            interrupt,
        ),
    }
}

/// The case file and overrides of a restart of the run in `dir`: those given, else those
/// the run was started with (`DIR/invocation.json`), else the embedded default case.
fn restart_invocation(
    dir: &Path,
    case: Option<PathBuf>,
    set: Vec<String>,
) -> Result<(Option<PathBuf>, Vec<String>), RunError> {
    let recorded = Invocation::read(dir)?;
    let (stored_case, stored_set) =
        recorded.map_or((None, Vec::new()), |r| (r.case_file, r.overrides));
    let set = if set.is_empty() { stored_set } else { set };
    Ok((case.or(stored_case), set))
}

/// `seawall validate all`: every validation into `out/<name>/`, then `out/report.md` and
/// `out/report.html`; exit status 0 when all met what was asked of them, 1 when any missed
/// it, 2 when any could not run, 130 after Ctrl-C.
fn validate_all(out: &Path, quick: bool, sets: &[String], ctl: &Control) -> ExitCode {
    use seawall_validate::report::run_all;
    match run_all(out, quick, sets, ctl) {
        Ok(report) => {
            for row in &report.rows {
                println!("{}: {}", row.name, row.verdict.word());
            }
            println!("wrote {}", out.join("report.md").display());
            println!("wrote {}", out.join("report.html").display());
            ExitCode::from(report.status())
        }
        Err(e) if ctl.interrupt.is_triggered() => {
            eprintln!("{e}");
            ExitCode::from(130)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// `seawall sweep`: exit status 0 when every grid point ran (stable or not), 130 after
/// Ctrl-C, 2 on an error (bad options, a grid point the case refuses, a directory that
/// cannot be written).
fn sweep_command(
    case: &str,
    vary: &[String],
    quick: bool,
    out: Option<PathBuf>,
    (jobs, threads): (u64, Option<u64>),
    target_error: Option<f64>,
    interrupt: &Interrupt,
) -> ExitCode {
    use seawall_validate::sweep::{Ended, SweepOptions, Target, parse_vary, sweep};
    let run = || -> Result<Ended, ValidateError> {
        let target = Target::parse(case)?;
        let varies = vary
            .iter()
            .map(|v| parse_vary(v))
            .collect::<Result<Vec<_>, _>>()?;
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let jobs =
            usize::try_from(jobs).map_err(|e| ValidateError::Sweep(format!("--jobs: {e}")))?;
        let threads = match threads {
            Some(t) => {
                usize::try_from(t).map_err(|e| ValidateError::Sweep(format!("--threads: {e}")))?
            }
            None => (cores / jobs).max(1),
        };
        if jobs.saturating_mul(threads) > cores {
            eprintln!(
                "warning: {jobs} jobs x {threads} threads exceed the {cores} cores: the runs \
                 will slow each other down"
            );
        }
        let exe = std::env::current_exe().map_err(|e| {
            ValidateError::Sweep(format!("cannot find the seawall binary to run: {e}"))
        })?;
        let opts = SweepOptions {
            out: out.unwrap_or_else(|| Path::new("runs").join("sweep").join(target.name())),
            target,
            varies,
            quick,
            jobs,
            threads,
            target_error,
            interrupt: interrupt.clone(),
        };
        sweep(&opts, &exe)
    };
    match run() {
        Ok(Ended::Finished) => ExitCode::SUCCESS,
        Ok(Ended::Interrupted) => {
            eprintln!("interrupted: sweep.csv holds the runs that finished");
            ExitCode::from(130)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
