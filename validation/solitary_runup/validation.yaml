# What `seawall validate` needs to know of this validation beyond its case file.
title: Solitary-wave run-up on a 1:19.85 beach (Synolakis 1987)
code: solitary_runup   # the analysis in Rust (crates/seawall-validate/src/solitary_runup.rs)
metric: largest |run-up error| of the two waves (runs[].relative_error)
error_keys: ["runs.*.relative_error"]
targets:
  tolerance_law: 0.05     # the non-breaking wave's run-up against the run-up law
  tolerance_lab: 0.10     # the breaking wave's against the lab's measured run-ups
analysis:
  lab_window: 0.1         # lab runs within this relative distance of a wave's H/d make its measured run-up
  # The waves of the lab runs compared: H/d, the lab's profile times t/T (T = sqrt(d/g)),
  # the end of the run (t/T), and whether the run-up law applies (a non-breaking wave).
  waves:
    - { height: 0.0185, profile_times: [30, 40, 50, 60, 70], end: 75.0, non_breaking: true }
    - { height: 0.3, profile_times: [15, 20, 25, 30], end: 37.5, non_breaking: false }
quick:
  set: ["resolution.dp=0.1"]   # d/dp = 10
  expect: pass
  checks: the breaking wave at d/dp = 10 runs up the beach with no particle lost; its run-up error is printed but not judged at this resolution, and the non-breaking wave (a fifth of a spacing high there) is left out
results:
  metrics: metrics_d20.json
