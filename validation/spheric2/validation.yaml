# What `seawall validate` needs to know of this validation beyond its case file.
title: SPHERIC Test 2, dam break on a box (Kleefsman et al. 2005)
code: spheric2   # the analysis in Rust (crates/seawall-validate/src/spheric2.rs)
metric: largest height-gauge error H1-H4 (mean_abs_error_over_column_height)
error_keys: [gauges.H1.mean_abs_error_over_column_height, gauges.H2.mean_abs_error_over_column_height, gauges.H3.mean_abs_error_over_column_height, gauges.H4.mean_abs_error_over_column_height]
target_key: tolerance_height
targets:
  tolerance_height: 0.05      # mean absolute height error over the column height, per gauge
  tolerance_arrival_s: 0.05   # the front's arrival at H1-H3 and P1 [s]
  tolerance_plateau: 0.15     # relative error of the P1 plateau
analysis:
  window_end_s: 6.0           # the benchmark's comparison window, from t = 0
  wet_depth_m: 0.02           # a height gauge is reached when the water there first stands this deep
  impact_pressure_pa: 1000.0  # the box is reached when P1 first reads this
  plateau_s: [1.0, 2.0]       # the P1 plateau: after the impact, before the wave reflected from the tank's end returns
quick:
  # dp = 0.05 m (about 5 000 particles) up to t = 1.5 s, past the impact and the front's
  # arrival at every gauge.
  set: ["resolution.dp=0.05", "time.end=1.5"]
  expect: runs
  checks: the SPHERIC box in 3D at dp = 0.05 m to t = 1.5 s, with wall particles, a fixed body, panel and height gauges; the targets are judged over 0-6 s at full resolution only
results:
  metrics: metrics_dp0019_adami.json
