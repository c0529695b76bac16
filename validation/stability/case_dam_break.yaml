# The coarse dam break of `seawall validate stability` (studies 1-3, 6): the Martin & Moyce
# (1952) n^2 = 2 column of cases/dam_break_2d.yaml at a/dp = 20 (the convergence table's
# coarsest row), with the same standard settings. The study's grid overrides one or two keys
# per run (time.cfl, time.integrator, fluid.coef_sound, ...).
version: 1
name: stability_dam_break
description: "Martin & Moyce (1952) dam break, n^2 = 2, a = 0.05715 m, a/dp = 20, 2D"
dimension: 2

resolution:
  dp: 0.0028575         # a / 20

fluid:
  rho0: 1000.0
  gamma: 7.0

gravity: [0.0, -9.81]

time:
  end: 0.175            # T = t sqrt(2g/a) = 3.24: the front short of the far wall

output:
  interval: 0.025       # 8 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0

diagnostics:
  interval: 0.005

walls:
  - type: tank
    min: [0.0, 0.0]
    max: [0.3429, 0.1715]
    open_top: true

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [0.05715, 0.1143]
