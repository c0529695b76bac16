# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam-break surge on a square column, force (Yeh & Petroff)
metric: "|peak force error| (peak_error)"
target_key: tolerance_peak
quick:
  expect: runs
  checks: a fixed body's force gauge in 3D at dp = 0.02 m on a dry bed to t = 0.6 s; the force target is not judged at this resolution
