# What `seawall validate` needs to know of this validation beyond its case file.
title: Floating box, draft and heave decay (Archimedes)
metric: "|draft error| (error)"
target_key: tolerance
quick:
  expect: pass
  checks: the draft of a floating box within its target at dp = 0.02 m, and the heave decays
