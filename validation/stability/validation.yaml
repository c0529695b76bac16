# What `seawall validate` needs to know of this study beyond its case files.
title: Stability map, every method pushed to where it breaks
quick:
  # Each case at half its resolution: a/dp = 10, H/dp = 10, 10 particles across the block.
  cases:
    case_dam_break: ["resolution.dp=0.005715"]
    case_still_tank: ["resolution.dp=0.01"]
    case_wall_impact: ["resolution.dp=0.01"]
  expect: runs
  checks: every study's grid at the coarse resolution, stability.csv and stability_map.svg; several recommended settings miss the studies' accuracy criteria
results:
  metrics: metrics.json
