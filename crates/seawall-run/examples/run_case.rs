//! Run a case file from Rust: `cargo run --release -p seawall-run --example run_case --
//! cases/dam_break_2d.yaml runs/example`, with `--set`-style overrides after the two paths.

use std::error::Error;

fn main() -> Result<(), Box<dyn Error>> {
    let mut args = std::env::args().skip(1);
    let case_file = args
        .next()
        .unwrap_or_else(|| "cases/dam_break_2d.yaml".into());
    let out = args.next().unwrap_or_else(|| "runs/example".into());
    let overrides: Vec<String> = args.collect();

    let case = seawall_case::load(case_file.as_ref(), &overrides)?;
    let report = seawall_run::run_case(&case, &seawall_run::RunOptions::new(&out))?;

    println!(
        "{}: {} particles, {} steps to t = {:.3} s, {:.3e} particle-steps/s; wrote {out}",
        case.name(),
        report.particles,
        report.steps,
        report.simulated_time,
        report.particle_steps_per_second
    );
    Ok(())
}
