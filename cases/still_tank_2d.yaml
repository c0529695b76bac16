# Still water at rest: 0.5 m deep in a tank 1 m wide, dp = 0.01 m (H/dp = 50), 2.5 s (about
# 110 acoustic periods H/c0). Nothing moves in the exact solution: the pressure is hydrostatic,
# p = rho0 g (eta - z), and the surface stays where it starts. It is the first check of a wall
# model and an initial state (docs/method.md, "The wall models measured side by side"): the
# floor panel and the side panel at H/4 read the wall pressure, `mid_depth` the pressure at
# half the depth, `eta` the surface.
version: 1
name: still_tank_2d
description: "Still water, 0.5 m deep in a 1 m tank, 2.5 s, 2D"
dimension: 2

resolution:                 # dp and h = 1.3 dp
  dp: 0.01

fluid:                      # water; c0 = 10 sqrt(g H); depth: the still-water depth H
  rho0: 1000.0
  depth: 0.5
  gamma: 7.0

gravity: [0.0, -9.81]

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
    min: [0.0, 0.0]
    max: [1.0, 0.7]
    open_top: true

gauges:                     # floor and side pressure panels, points above the floor and at mid-depth, the surface
  - { name: floor, type: panel, point: [0.5, 0.0], width: 0.2, normal: [0, 1], interval: 0.005 }
  - { name: floor_mid, type: pressure, point: [0.5, 0.005], interval: 0.005 }
  - { name: mid_depth, type: pressure, point: [0.5, 0.25], interval: 0.005 }
  - { name: side, type: panel, point: [0.0, 0.125], width: 0.05, normal: [1, 0], interval: 0.005 }
  - { name: eta, type: elevation, x: 0.5, interval: 0.005 }

fluid_regions:              # the water, from the floor to the depth H
  - shape: rectangle
    min: [0.0, 0.0]
    max: [1.0, 0.5]
