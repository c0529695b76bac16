# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break, surge front (Martin & Moyce 1952, n² = 2)
# The primary error: what `seawall sweep` and the report show, and the key of metrics.json
# that holds its target.
metric: surge-front error after the best time shift (error_shifted)
target_key: tolerance_shifted
# The targets: mean absolute relative error of the front Z over the measured points, without
# a time shift and after the best shift in [0, 0.3] T.
targets:
  tolerance: 0.12
  tolerance_shifted: 0.03
analysis:
  t_max: 3.0              # the measured points compared: T = t sqrt(2g/a) up to this
quick:
  set: ["resolution.dp=0.0028575"]   # a/dp = 20, the coarse resolution of the convergence table
  # pass: the quick run must meet its targets; runs: it must run to its end without error
  # (its targets are met only at finer resolutions).
  expect: pass
  checks: the surge front against Martin & Moyce at a/dp = 20
results:
  metrics: metrics_a40.json   # results/metrics_a40.json: the README's status table
