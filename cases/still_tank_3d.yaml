# Still water at rest in 3D: 0.15 m deep in a tank 0.3 x 0.3 m, dp = 0.01 m (H/dp = 15), 2.5 s.
# As cases/still_tank_2d.yaml: the pressure should stay hydrostatic and the surface still
# (docs/method.md, "The wall models measured side by side").
version: 1
name: still_tank_3d
description: "Still water, 0.15 m deep in a 0.3 x 0.3 m tank, 2.5 s, 3D"
dimension: 3

resolution:                 # dp and h = 1.3 dp
  dp: 0.01

fluid:                      # water; c0 = 10 sqrt(g H); depth: the still-water depth H
  rho0: 1000.0
  depth: 0.15
  gamma: 7.0

gravity: [0.0, 0.0, -9.81]

time:
  end: 2.5

output:                     # a frame every 0.5 s
  interval: 0.5
  fields: [velocity, density, pressure]

limits:                     # stop when the density leaves [rho0/2, 2 rho0] or a particle crosses a wall
  density_band: 2.0
  stop_on_penetration: true

walls:                      # open-topped, taller than the water
  - type: tank
    min: [0.0, 0.0, 0.0]
    max: [0.3, 0.3, 0.25]
    open_top: true

gauges:                     # floor and side pressure panels, points above the floor and at mid-depth, the surface
  - { name: floor, type: panel, point: [0.15, 0.15, 0.0], width: 0.1, normal: [0, 0, 1], interval: 0.005 }
  - { name: floor_mid, type: pressure, point: [0.15, 0.15, 0.005], interval: 0.005 }
  - { name: mid_depth, type: pressure, point: [0.15, 0.15, 0.075], interval: 0.005 }
  - { name: side, type: panel, point: [0.0, 0.15, 0.0375], width: 0.03, normal: [1, 0, 0], interval: 0.005 }
  - { name: eta, type: elevation, x: [0.15, 0.15], interval: 0.005 }

fluid_regions:              # the water, from the floor to the depth H
  - shape: box
    min: [0.0, 0.0, 0.0]
    max: [0.3, 0.3, 0.15]
