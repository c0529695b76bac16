# The box drop of validation/box_drop_2d in 3D: a narrow tank 0.4 m wide, the box spanning
# its whole width against the side and end walls (its translation across the tank is locked),
# at a coarse resolution (dp = D/10). `seawall validate box_drop_3d` compares the penetration
# and the wave at x = 1 m and 2 m with the 2D case (see README.md).
version: 1
name: box_drop_3d
description: "Box (0.3 x 0.4 x 0.3 m, 2000 kg/m^3) dropped from 0.1 m above water 0.2 m deep in a 0.4 m wide tank"
dimension: 3

resolution:
  dp: 0.02              # D / 10 (coarse)

fluid:
  rho0: 1000.0
  depth: 0.2
  gamma: 7.0

gravity: [0.0, 0.0, -9.81]

time:
  end: 2.0

output:
  interval: 0.02
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # 3 m long, 0.4 m wide, 0.6 m high, open top
    min: [0.0, 0.0, 0.0]
    max: [3.0, 0.4, 0.6]
    open_top: true

bodies:
  - name: box
    shape: box
    size: [0.3, 0.4, 0.3]         # across the tank's width
    position: [0.15, 0.2, 0.45]   # against the end and side walls, no fluid between; bottom 0.1 m above the water
    density: 2000.0
    motion: free
    locked: [x, "y", rx, ry, rz]  # slides down the end wall (y in quotes: YAML reads a bare y as true)

gauges:                     # free-surface elevation 5 D and 10 D from the end wall, mid-width
  - { name: eta_1m, type: elevation, x: [1.0, 0.2], interval: 0.005 }
  - { name: eta_2m, type: elevation, x: [2.0, 0.2], interval: 0.005 }

fluid_regions:
  - shape: box
    min: [0.0, 0.0, 0.0]
    max: [3.0, 0.4, 0.2]
