# What `seawall validate` needs to know of this validation beyond its case file.
title: Free-falling wedge entering still water (Yettou et al. 2006)
code: wedge_entry_2d   # the analysis in Rust (crates/seawall-validate/src/wedge_entry.rs)
metric: wedge velocity error (error)
error_keys: [error]
target_key: tolerance
targets:
  tolerance: 0.05         # mean relative error of the downward velocity over the measured record
quick:
  set: ["resolution.dp=0.02"]
  expect: runs
  checks: a free-falling wedge with wall particles inside a moving body at dp = 0.02 m; the velocity target is met from dp = 0.01 m, not at this resolution
results:
  metrics: metrics_dp01.json
