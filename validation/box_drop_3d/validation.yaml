# What `seawall validate` needs to know of this validation beyond its case file.
title: Box dropped into a narrow tank, the wave it makes (3D)
code: box_drop_3d   # the analysis in Rust (crates/seawall-validate/src/box_drop.rs)
metric: "|crest speed between the gauges over sqrt(g (D + A)) - 1| (celerity_error), as box_drop_2d"
error_keys: [celerity_error]
quick:
  set: ["resolution.dp=0.04"]
  expect: pass
  checks: the same as box_drop_2d in 3D at dp = D/5; the box reaches the bed, no fluid leaves the tank, a crest passes both gauges
results:
  metrics: metrics_dp002.json
