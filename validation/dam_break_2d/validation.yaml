# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break, surge front (Martin & Moyce 1952, n² = 2)
# The primary error: what `seawall sweep` and the report show, and the key of metrics.json
# that holds its target.
metric: surge-front error after the best time shift (error_shifted)
target_key: tolerance_shifted
quick:
  # pass: the quick run must meet its targets; runs: it must run to its end without error
  # (its targets are met only at finer resolutions).
  expect: pass
  checks: the surge front against Martin & Moyce at a/dp = 20
