# What `seawall validate` needs to know of this study beyond its case files.
title: Stability map, every method pushed to where it breaks
quick:
  expect: runs
  checks: every study's grid at the coarse resolution, stability.csv and stability_map.svg; several recommended settings miss the studies' accuracy criteria
