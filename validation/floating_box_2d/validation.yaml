# What `seawall validate` needs to know of this validation beyond its case file.
title: Floating box, draft and heave decay (Archimedes)
code: floating_box_2d   # the analysis in Rust (crates/seawall-validate/src/floating_box.rs)
metric: "|draft error| (error)"
error_keys: [error]
target_key: tolerance
targets:
  tolerance: 0.02         # relative error of the mean draft over the last two periods
analysis:
  heave_period_estimate_s: 0.938   # the analytic heave period (README): the draft is averaged over the last two
quick:
  # The box's position follows the spacing (its bottom dp/2 above the still water).
  set: ["resolution.dp=0.02"]
  expect: pass
  checks: the draft of a floating box within its target at dp = 0.02 m, and the heave decays
results:
  metrics: metrics_dp01.json
