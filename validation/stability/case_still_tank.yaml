# The still tank of `seawall validate stability` (studies 3, 5, 6): water H = 0.1 m deep in a
# tank 2H long, starting at the hydrostatic pressure (the default initial state), left
# alone for 100 acoustic crossings H/c0: 100 H/c0 = 100 x 0.1 / (10 sqrt(9.81 x 0.1)) = 1.0096 s. Nothing
# should move; the study reads the pressure at mid-depth, the free surface and the kinetic
# energy.
version: 1
name: stability_still_tank
description: "Still water, 0.1 m deep in a 0.2 m tank, 100 acoustic crossings, 2D"
dimension: 2

resolution:
  dp: 0.005             # H / 20

fluid:
  rho0: 1000.0
  depth: 0.1
  gamma: 7.0

gravity: [0.0, -9.81]

time:
  end: 1.0096           # 100 H/c0

output:
  interval: 0.1

limits:
  density_band: 2.0

diagnostics:
  interval: 0.01

walls:
  - type: tank
    min: [0.0, 0.0]
    max: [0.2, 0.15]
    open_top: true

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [0.2, 0.1]
