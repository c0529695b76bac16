# What `seawall validate` needs to know of this validation beyond its case file.
title: Box dropped into a tank, the wave it makes (2D)
code: box_drop_2d   # the analysis in Rust (crates/seawall-validate/src/box_drop.rs)
metric: "|crest speed between the gauges over sqrt(g (D + A)) - 1| (celerity_error): no measurement exists, the solitary celerity is the analytic reference"
error_keys: [celerity_error]
quick:
  set: ["resolution.dp=0.01"]
  expect: pass
  checks: bodies, wall contact and gauges at dp = 0.01 m; the box reaches the bed, no fluid leaves the tank, a crest passes both gauges
results:
  metrics: metrics_dp005.json
