# The wall impact of `seawall validate stability` (study 4): a 0.1 m square block of water on
# the floor of a closed 0.4 m x 0.2 m box is thrown at the far wall with speed U (the study
# sets `fluid_regions[0].velocity` and c0 = 10 U, the seed's rule of c0 about ten times the
# largest flow speed). It hits the wall 0.3 m away, runs up it, hits the lid and sloshes; the
# study counts the particles that end up outside the box. Every wall is closed, so a particle
# outside it went through a wall.
version: 1
name: stability_wall_impact
description: "A 0.1 m block of water thrown at a wall at U m/s in a closed box, 2D"
dimension: 2

resolution:
  dp: 0.005             # 20 particles across the block

fluid:
  rho0: 1000.0
  c0: 20.0              # 10 U for U = 2 m/s; the study sets it per speed
  depth: 0.1            # the block's height: K = g H of the repulsive walls (boundary.k: auto)
  gamma: 7.0

gravity: [0.0, -9.81]

time:
  end: 0.3

output:
  interval: 0.01

limits:
  density_band: 2.0
  stop_on_penetration: false   # go on past the first crossing: the study counts them all

diagnostics:
  interval: 0.01

walls:
  - type: tank
    min: [0.0, 0.0]
    max: [0.4, 0.2]
    open_top: false

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [0.1, 0.1]
    velocity: [2.0, 0.0]
