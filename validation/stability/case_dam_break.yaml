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
  h_factor: 1.3

kernel: cubic_spline

fluid:
  rho0: 1000.0
  coef_sound: 10.0      # c0 = 10 sqrt(g H), H = 2a
  gamma: 7.0

viscosity:
  alpha: 0.1
  beta: 2.0

xsph:
  eps: 0.0

density: continuity

gravity: [0.0, -9.81]

time:
  end: 0.175            # T = t sqrt(2g/a) = 3.24: the front short of the far wall
  cfl: 0.2
  integrator: leapfrog

output:
  interval: 0.025       # 8 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0

diagnostics:
  interval: 0.005

boundary:
  method: monaghan_kajtar
  spacing_ratio: 2.0
  k: auto

walls:
  - type: tank
    min: [0.0, 0.0]
    max: [0.3429, 0.1715]
    open_top: true

relaxation:
  gates:
    - type: polyline
      points: [[0.05715, 0.0], [0.05715, 0.1715]]

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [0.05715, 0.1143]
