# The box drop of validation/box_drop_2d in 3D: a narrow tank 0.4 m wide, the box spanning
# it but for dp/2 on each side (its translation across the tank is locked, so it may touch the
# side and end walls),
# at a coarse resolution (dp = D/10). `seawall validate box_drop_3d` compares the penetration
# and the wave at x = 1 m and 2 m with the 2D case (see README.md).
version: 1
name: box_drop_3d
description: "Box (0.3 x 0.38 x 0.3 m, 2000 kg/m^3) dropped from 0.1 m above water 0.2 m deep in a 0.4 m wide tank"
dimension: 3

resolution:
  dp: 0.02              # D / 10 (coarse)
  h_factor: 1.3

kernel: cubic_spline

fluid:
  rho0: 1000.0
  coef_sound: 10.0      # c0 = 10 sqrt(g D) = 14.0 m/s
  depth: 0.2
  gamma: 7.0

viscosity:
  alpha: 0.1
  beta: 2.0

xsph:
  eps: 0.0

density: continuity
density_diffusion:      # delta-SPH, Molteni & Colagrossi (2009) with the hydrostatic
  method: fourtakas     # correction of Fourtakas et al. (2019)
  delta: 0.1            # the standard coefficient of both papers

gravity: [0.0, 0.0, -9.81]

time:
  end: 2.0
  cfl: 0.2
  integrator: leapfrog

output:
  interval: 0.02
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

boundary:
  method: monaghan_kos      # wall-normal force from parry's projection (the 3D default: see cases/dam_break_3d.yaml)
  spacing_ratio: 2.0
  k: 19.6                   # the force scale B of B Gamma(y/h)/y: c0 V_impact (14.0 x 1.4
                            # m^2/s^2), as K in box_drop_2d, so that the walls hold the impact
                            # pressure rho c0 V; Monaghan & Kos's 0.01 c0^2 (auto, 1.96) = g D
                            # lets water under the plunging box through the floor

walls:
  - type: tank              # 3 m long, 0.4 m wide, 0.6 m high, open top
    min: [0.0, 0.0, 0.0]
    max: [3.0, 0.4, 0.6]
    open_top: true

bodies:
  - name: box
    shape: box
    size: [0.3, 0.38, 0.3]
    position: [0.16, 0.2, 0.45]   # dp/2 off the end and side walls, centred across; bottom 0.1 m above the water
    density: 2000.0
    motion: free
    locked: [x, "y", rx, ry, rz]  # slides down the end wall (y in quotes: YAML reads a bare y as true)

gauges:                     # free-surface elevation 5 D and 10 D from the end wall, mid-width
  - { name: eta_1m, type: elevation, x: [1.0, 0.2], interval: 0.005 }
  - { name: eta_2m, type: elevation, x: [2.0, 0.2], interval: 0.005 }

relaxation: {}

fluid_regions:
  - shape: box
    min: [0.0, 0.0, 0.0]
    max: [3.0, 0.4, 0.2]
