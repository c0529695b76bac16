# A small 3D dam break: a water column in the corner of a box tank collapses across the floor.
# A smoke test of the 3D path (about 3000 particles), not a validation case.
version: 1
name: dam_break_3d
description: "Small 3D dam break: 0.2 x 0.3 x 0.4 m column in a 0.8 x 0.3 x 0.6 m tank"
dimension: 3

resolution:
  dp: 0.02              # 10 x 15 x 20 particles in the column

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  gamma: 7.0            # Tait exponent for water, [Monaghan 2002, eq. 35]

gravity: [0.0, 0.0, -9.81]   # [m/s^2], z up

time:
  end: 0.4              # about 1.4 free-fall times of the column, sqrt(2 H / g) = 0.29 s

output:
  interval: 0.02        # 20 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0     # stop if rho leaves [rho0/2, 2 rho0]
  stop_on_penetration: true   # stop when a particle crosses a wall or enters a body

checkpoint:
  every_minutes: 10.0    # write runs/<case>/checkpoint every 10 min of wall time (restart: --restart DIR)

walls:
  - type: tank              # open-top box tank
    min: [0.0, 0.0, 0.0]
    max: [0.8, 0.3, 0.6]
    open_top: true

fluid_regions:
  - shape: box              # the column, in the corner at x = 0, spanning the tank's width
    min: [0.0, 0.0, 0.0]
    max: [0.2, 0.3, 0.4]
    velocity: [0.0, 0.0, 0.0]   # at rest
