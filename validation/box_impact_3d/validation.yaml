# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam-break surge on a square column, force (Yeh & Petroff)
metric: "|peak force error| (peak_error)"
target_key: tolerance_peak
targets:
  tolerance_peak: 0.20          # relative error of the peak streamwise force
  tolerance_peak_time_s: 0.05   # error of its time [s]
analysis:
  mean_window_s: [0.8, 1.2]     # the reported mean force: after the impact, before the record ends
  arrival_force_n: 5.0          # the surge counts as arrived at this force (reported)
quick:
  # dp = 0.02 m (about 9 000 particles) up to t = 0.6 s, past the peak, with a dry bed (the
  # column alone: one layer of 2 cm would be twice the wet bed's depth).
  set: ["resolution.dp=0.02", "time.end=0.6"]
  expect: runs
  checks: a fixed body's force gauge in 3D at dp = 0.02 m on a dry bed to t = 0.6 s; the force target is not judged at this resolution
results:
  metrics: metrics_dp01.json
