# What `seawall validate` needs to know of this study beyond its case files.
title: Stability map, every method pushed to where it breaks
code: stability   # the analysis in Rust (crates/seawall-validate/src/stability.rs)
quick:
  # Each case at half its resolution: a/dp = 10, H/dp = 10, 10 particles across the block.
  cases:
    case_dam_break: ["resolution.dp=0.005715"]
    case_still_tank: ["resolution.dp=0.01"]
    case_wall_impact: ["resolution.dp=0.01"]
  expect: runs
  checks: every study's grid at the coarse resolution, stability.csv and stability_map.svg; several recommended settings miss the studies' accuracy criteria
results:
  metrics: metrics.json
# Each study's grid: its rows and columns, each a label and the `--set` overrides it stands
# for, as `seawall sweep --vary` takes them; `full: true` marks the settings only the full
# (not the quick) run has. `recommended` names the cells (row, column) of the recommended
# settings, which must be stable. What each study measures and how it judges accuracy is
# its module in crates/seawall-validate/src/stability/.
analysis:
  studies:
    cfl:
      rows:
        - { label: leapfrog, set: [time.integrator=leapfrog] }
        - { label: predictor-corrector, set: [time.integrator=predictor_corrector] }
      cols:
        - { label: "0.1", set: [time.cfl=0.1], full: true }
        - { label: "0.2", set: [time.cfl=0.2] }
        - { label: "0.3", set: [time.cfl=0.3], full: true }
        - { label: "0.4", set: [time.cfl=0.4], full: true }
        - { label: "0.6", set: [time.cfl=0.6], full: true }
        - { label: "0.8", set: [time.cfl=0.8], full: true }
        - { label: "1", set: [time.cfl=1] }
        - { label: "1.2", set: [time.cfl=1.2], full: true }
        - { label: "1.5", set: [time.cfl=1.5], full: true }
        - { label: "2", set: [time.cfl=2], full: true }
        - { label: "3", set: [time.cfl=3] }
      recommended: [[leapfrog, "0.2"], [predictor-corrector, "0.2"]]
    sound:
      rows:
        - { label: dam break }
      cols:
        - { label: "2", set: [fluid.coef_sound=2] }
        - { label: "3", set: [fluid.coef_sound=3], full: true }
        - { label: "5", set: [fluid.coef_sound=5] }
        - { label: "10", set: [fluid.coef_sound=10] }
        - { label: "20", set: [fluid.coef_sound=20], full: true }
      recommended: [[dam break, "10"]]
    viscosity:
      rows:
        - { label: "α = 0.1", set: [viscosity.alpha=0.1] }
        - { label: "α = 0.03", set: [viscosity.alpha=0.03], full: true }
        - { label: "α = 0.01", set: [viscosity.alpha=0.01], full: true }
        - { label: "α = 0", set: [viscosity.alpha=0] }
        - { label: "Balsara, α = 0.1", set: [viscosity.alpha=0.1, viscosity.balsara=true] }
        - { label: "variable α 0.1-1", set: [viscosity.alpha=null, "viscosity.variable={}"] }
        - { label: "Balsara, α = 1", set: [viscosity.alpha=1, viscosity.balsara=true], full: true }
        - label: "variable α 0.01-1"
          set: [viscosity.alpha=null, "viscosity.variable={alpha_min: 0.01}"]
          full: true
        - { label: "α = 0, artificial stress", set: [viscosity.alpha=0, "artificial_stress={}"], full: true }
      cols:
        - { label: no XSPH, set: [xsph.eps=0] }
        - { label: "XSPH ε = 0.5", set: [xsph.eps=0.5] }
      recommended: [["α = 0.1", no XSPH]]
    penetration:
      rows:
        - { label: Monaghan & Kajtar, set: [boundary.method=monaghan_kajtar] }
        - { label: Monaghan & Kos, set: [boundary.method=monaghan_kos] }
        - { label: Adami et al., set: [boundary.method=adami] }
      # c0 = 10 U: the impact at the same Mach number.
      cols:
        - { label: 2 m/s, set: ["fluid_regions[0].velocity=[2,0]", fluid.c0=20] }
        - { label: 5 m/s, set: ["fluid_regions[0].velocity=[5,0]", fluid.c0=50], full: true }
        - { label: 10 m/s, set: ["fluid_regions[0].velocity=[10,0]", fluid.c0=100] }
      recommended: [[Adami et al., 10 m/s]]
    rest:
      rows:
        - { label: recommended settings }
      cols:
        - { label: leapfrog, set: [time.integrator=leapfrog] }
        - { label: predictor-corrector, set: [time.integrator=predictor_corrector] }
      recommended: [[recommended settings, leapfrog]]
    noise:
      # The rows are the two cases: still tank, then dam break.
      rows:
        - { label: still tank }
        - { label: dam break }
      cols:
        - { label: none, set: ["density_diffusion={method: none}"] }
        - { label: "Fourtakas δ = 0.1", set: ["density_diffusion={method: fourtakas, delta: 0.1}"] }
      recommended: [[still tank, "Fourtakas δ = 0.1"], [dam break, "Fourtakas δ = 0.1"]]
    tensile:
      rows:
        - { label: no artificial stress }
        - { label: "artificial stress ε = 0.2, n = 4", set: ["artificial_stress={}"] }
      cols:
        - { label: patch under tension }
      recommended: [["artificial stress ε = 0.2, n = 4", patch under tension]]
