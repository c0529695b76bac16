# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break on a wall, pressure and water levels (Lobovsky et al. 2014)
metric: "|P1 plateau error| (plateau_error)"
target_key: tolerance_plateau
targets:                      # relative errors against event 5
  tolerance_plateau: 0.10
  tolerance_impact_time: 0.05
analysis:
  plateau: [3.0, 5.5]         # the quasi-static plateau: the time average of p/(rho g H) over this window of T = t sqrt(g/H)
  impact_threshold: 0.5       # the impact time: the first T at which p/(rho g H) reaches this
  impact_window: [2.0, 3.5]   # the impact chart's window of T
quick:
  set: ["resolution.dp=0.01"] # H/dp = 30
  expect: runs
  checks: wall pressure and water levels at H/dp = 30; the pressure targets are not met at this resolution
results:
  metrics: metrics_h60.json
