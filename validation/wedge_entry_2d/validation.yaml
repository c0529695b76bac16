# What `seawall validate` needs to know of this validation beyond its case file.
title: Free-falling wedge entering still water (Yettou et al. 2006)
metric: wedge velocity error (error)
target_key: tolerance
quick:
  expect: runs
  checks: a free-falling wedge with wall particles inside a moving body at dp = 0.02 m; the velocity target is met from dp = 0.01 m, not at this resolution
