# What `seawall validate` needs to know of this validation beyond its case file.
title: Solitary-wave run-up on a 1:19.85 beach (Synolakis 1987)
metric: largest |run-up error| of the two waves (runs[].relative_error)
quick:
  expect: pass
  checks: the breaking wave at d/dp = 10 runs up the beach with no particle lost; its run-up error is printed but not judged at this resolution, and the non-breaking wave (a fifth of a spacing high there) is left out
