//! What each part of a step costs, as `seawall check` measures it on the case's own initial
//! state: the phases of a few steps (neighbour search, fluid pass, boundary forces,
//! integration), and the fluid pass with each optional term the case switches on switched
//! off in turn.

use std::time::Instant;

use seawall_boundary::{BodyDim, Boundary, Dim};
use seawall_case::Scene;
use seawall_fluid::{DensityMode, FluidParams, PhaseTimes, Simulation};

use crate::assemble::particles_of;

/// Timing rounds per variant of the fluid pass; the fastest counts (the least disturbed).
const ROUNDS: usize = 3;

/// Most steps timed.
const MAX_STEPS: u64 = 200;

/// The measured costs of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Costs {
    /// Steps timed.
    pub steps: u64,
    /// Where their wall time went [s].
    pub phases: PhaseTimes,
    /// Each optional term: its name and its share of the fluid pass (the pass's time with
    /// it on less the time with it off, over the time with it on).
    pub terms: Vec<(&'static str, f64)>,
    /// The timing noise: the spread of the full pass's rounds over their fastest.
    pub noise: f64,
}

impl Costs {
    /// Wall time of the timed steps [s].
    pub fn step_seconds(&self) -> f64 {
        let p = &self.phases;
        p.neighbour_search + p.fluid_interactions + p.boundary_forces + p.integration
    }

    /// Wall time of one step [s]: the mean of the timed steps.
    pub fn per_step(&self) -> f64 {
        self.step_seconds() / self.steps.max(1) as f64
    }

    /// The report's lines.
    pub fn lines(&self) -> Vec<String> {
        let total = self.step_seconds().max(1e-300);
        let p = &self.phases;
        let pct = |s: f64| 100.0 * s / total;
        let fluid = p.fluid_interactions / total;
        let mut out = vec![format!(
            "measured over {} steps ({:.3e} s per step): neighbour search {:.1} %, fluid pass \
             {:.1} %, boundary forces (walls, bodies, sponge) {:.1} %, integration and checks \
             {:.1} %",
            self.steps,
            self.per_step(),
            pct(p.neighbour_search),
            pct(p.fluid_interactions),
            pct(p.boundary_forces),
            pct(p.integration),
        )];
        for (name, share) in &self.terms {
            let noisy = if share.abs() < self.noise {
                format!(" (within the timing noise, {:.1} %)", 100.0 * self.noise)
            } else {
                String::new()
            };
            out.push(format!(
                "  {name}: {:.1} % of the fluid pass, {:.1} % of the step{noisy}",
                100.0 * share,
                100.0 * share * fluid
            ));
        }
        out
    }
}

/// The optional terms of the fluid pass that `params` switches on, each with the
/// parameters that switch it (alone) off.
pub fn optional_terms<const D: usize>(
    params: &FluidParams<D>,
) -> Vec<(&'static str, FluidParams<D>)> {
    let mut out = Vec::new();
    if params.xsph_eps > 0.0 {
        let mut off = params.clone();
        off.xsph_eps = 0.0;
        out.push(("XSPH", off));
    }
    if params.density_diffusion.is_some() && params.density == DensityMode::Continuity {
        let mut off = params.clone();
        off.density_diffusion = None;
        out.push(("density diffusion (delta-SPH)", off));
    }
    if params.balsara {
        let mut off = params.clone();
        off.balsara = false;
        out.push(("Balsara switch (eq 33)", off));
    }
    if let Some(v) = params.variable_alpha {
        // A constant alpha at the variable one's floor.
        let mut off = params.clone();
        off.variable_alpha = None;
        off.alpha = v.alpha_min;
        out.push(("variable alpha (eq 34)", off));
    }
    if params.artificial_stress.is_some() {
        let mut off = params.clone();
        off.artificial_stress = None;
        out.push(("artificial stress (Monaghan 2000)", off));
    }
    out
}

/// Measure the costs of `scene` with its `boundary` in about `budget` seconds: half on
/// steps (at least two), half on the fluid-pass variants.
pub fn measure<const D: usize>(scene: &Scene<D>, boundary: &mut Boundary<D>, budget: f64) -> Costs
where
    Dim<D>: BodyDim<D>,
{
    let mut sim = Simulation::new(scene.params.clone(), particles_of(scene));
    sim.initialise(boundary);
    sim.phases = PhaseTimes::default();
    let t0 = Instant::now();
    while sim.step < MAX_STEPS && (sim.step < 2 || t0.elapsed().as_secs_f64() < budget / 2.0) {
        if sim.step(boundary).is_err() {
            break;
        }
    }

    let variants = optional_terms(&scene.params);
    let mut sims: Vec<Simulation<D>> = std::iter::once(scene.params.clone())
        .chain(variants.iter().map(|(_, p)| p.clone()))
        .map(|p| {
            let mut s = Simulation::new(p, particles_of(scene));
            s.initialise(boundary);
            s
        })
        .collect();
    let once = sims[0].time_fluid_pass(1).max(1e-9);
    let passes = ((budget / 2.0) / (once * (ROUNDS * sims.len()) as f64)).clamp(1.0, 50.0) as usize;
    let mut best = vec![f64::INFINITY; sims.len()];
    let mut slowest = 0.0f64;
    for _ in 0..ROUNDS {
        for (v, (b, s)) in best.iter_mut().zip(sims.iter_mut()).enumerate() {
            let t = s.time_fluid_pass(passes);
            *b = b.min(t);
            if v == 0 {
                slowest = slowest.max(t);
            }
        }
    }
    let terms = variants
        .iter()
        .zip(&best[1..])
        .map(|((name, _), off)| (*name, (best[0] - off) / best[0]))
        .collect();
    Costs {
        steps: sim.step,
        phases: sim.phases,
        terms,
        noise: (slowest - best[0]) / best[0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_optional_term_is_listed_once_with_only_it_switched_off() {
        let params = |sets: &[&str]| {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            let case = seawall_case::parse_str(
                crate::embedded::DAM_BREAK_2D,
                crate::embedded::DAM_BREAK_2D_FILE,
                &sets,
            );
            case.unwrap().build::<2>().unwrap().params
        };
        let both = ["xsph.eps=0.5", "density_diffusion={method: fourtakas}"];
        let terms = optional_terms(&params(&both));
        let names: Vec<&str> = terms.iter().map(|t| t.0).collect();
        assert_eq!(names, ["XSPH", "density diffusion (delta-SPH)"]);
        assert_eq!(terms[0].1.xsph_eps, 0.0);
        assert!(terms[0].1.density_diffusion.is_some());
        assert_eq!(terms[1].1.xsph_eps, 0.5);
        assert!(terms[1].1.density_diffusion.is_none());
        // Summation density has no continuity rate to diffuse (and takes repulsive walls).
        let summation = [
            "xsph.eps=0.5",
            "density=summation",
            "boundary.method=monaghan_kajtar",
        ];
        assert_eq!(optional_terms(&params(&summation)).len(), 1);
        // The defaults have the delta-SPH on.
        let defaults = optional_terms(&params(&[]));
        assert_eq!(defaults.len(), 1);
        assert_eq!(defaults[0].0, "density diffusion (delta-SPH)");
        assert!(optional_terms(&params(&["density_diffusion.method=none"])).is_empty());
        let switches = [
            "density_diffusion.method=none",
            "viscosity.alpha=null",
            "viscosity.balsara=true",
            "viscosity.variable={alpha_min: 0.05}",
            "artificial_stress={}",
        ];
        let terms = optional_terms(&params(&switches));
        let names: Vec<&str> = terms.iter().map(|t| t.0).collect();
        assert_eq!(
            names,
            [
                "Balsara switch (eq 33)",
                "variable alpha (eq 34)",
                "artificial stress (Monaghan 2000)"
            ]
        );
        assert!(!terms[0].1.balsara && terms[0].1.variable_alpha.is_some());
        assert!(terms[1].1.variable_alpha.is_none() && terms[1].1.alpha == 0.05);
        assert!(terms[2].1.artificial_stress.is_none() && terms[2].1.balsara);
    }
}
