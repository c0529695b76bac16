# What `seawall validate` needs to know of this validation beyond its case file.
title: SPHERIC Test 2, dam break on a box (Kleefsman et al. 2005)
metric: largest height-gauge error H1-H4 (mean_abs_error_over_column_height)
target_key: tolerance_height
quick:
  expect: runs
  checks: the SPHERIC box in 3D at dp = 0.05 m to t = 1.5 s, with wall particles, a fixed body, panel and height gauges; the targets are judged over 0-6 s at full resolution only
