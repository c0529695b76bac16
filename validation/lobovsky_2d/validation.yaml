# What `seawall validate` needs to know of this validation beyond its case file.
title: Dam break on a wall, pressure and water levels (Lobovsky et al. 2014)
metric: "|P1 plateau error| (plateau_error)"
target_key: tolerance_plateau
quick:
  expect: runs
  checks: wall pressure and water levels at H/dp = 30; the pressure targets are not met at this resolution
