# A small 3D dam break: a water column in the corner of a box tank collapses across the floor.
# A smoke test of the 3D path (about 3000 particles), not a validation case.
version: 1
name: dam_break_3d
description: "Small 3D dam break: 0.2 x 0.3 x 0.4 m column in a 0.8 x 0.3 x 0.6 m tank"
dimension: 3

resolution:
  dp: 0.02              # 10 x 15 x 20 particles in the column
  h_factor: 1.3         # h = 1.3 dp (standard WCSPH choice)

kernel: cubic_spline    # Monaghan (1992), the default

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  coef_sound: 10.0      # c0 = 10 sqrt(g H), H = column height 0.4 m (fluid.depth left to the fill)
  gamma: 7.0            # Tait exponent for water, [Monaghan 2002, eq. 35]

viscosity:
  alpha: 0.1            # [Monaghan 2002, eq. 30]; alpha_0 ~ 0.1 (Morris & Monaghan, quoted after [Monaghan 2002, eq. 34])
  beta: 2.0             # factor of |v_ab . j| in the signal velocity, [Monaghan 2002, eq. 31]

xsph:
  eps: 0.0              # XSPH off

density: continuity     # [Monaghan 2002, eq. 9]
# No density diffusion: the surge front does not need it (validation/dam_break_2d/README.md:
# no consistent change of the front error at a/dp = 20 to 80).

gravity: [0.0, 0.0, -9.81]   # [m/s^2], z up

time:
  end: 0.4              # about 1.4 free-fall times of the column, sqrt(2 H / g) = 0.29 s
  cfl: 0.2              # standard conservative Courant number
  integrator: leapfrog  # kick-drift-kick, one force evaluation per step

output:
  interval: 0.02        # 20 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0     # stop if rho leaves [rho0/2, 2 rho0]
  stop_on_penetration: true   # stop when a particle crosses a wall or enters a body

checkpoint:
  every_minutes: 10.0    # write runs/<case>/checkpoint every 10 min of wall time (restart: --restart DIR)

boundary:
  # Monaghan & Kos (1999): a wall-normal force B Gamma(y/h) / y from the distance y to the
  # wall, with their B = 0.01 c0^2 (k: auto). In 3D the Monaghan & Kajtar (2009) particle
  # force r/r^2 W summed over a plane of boundary particles weakens as a particle nears the
  # plane, and lets particles through at the tank's corners; this force grows as 1/y and
  # holds them.
  method: monaghan_kos
  spacing_ratio: 2.0        # boundary particles for display only with this method
  k: auto                   # B = 0.01 c0^2 (Monaghan & Kos 1999)

walls:
  - type: tank              # open-top box tank
    min: [0.0, 0.0, 0.0]
    max: [0.8, 0.3, 0.6]
    open_top: true

# Before t = 0 the column settles, with damped velocities, behind a gate at x = 0.2 (its
# front face); the gate is removed at t = 0.
relaxation:
  # duration: 10 depth / c0 (default; ten acoustic crossings of the depth H = 0.4 m)
  # damping_time: depth / c0 (default; v *= exp(-dt / damping_time) each step)
  gates:
    - type: mesh            # the gate: x = 0.2, y in [0, 0.3], z in [0, 0.6]
      vertices: [[0.2, 0.0, 0.0], [0.2, 0.3, 0.0], [0.2, 0.3, 0.6], [0.2, 0.0, 0.6]]
      triangles: [[0, 2, 1], [0, 3, 2]]   # normals (b - a) x (c - a) towards the column (-x)

fluid_regions:
  - shape: box              # the column, in the corner at x = 0, spanning the tank's width
    min: [0.0, 0.0, 0.0]
    max: [0.2, 0.3, 0.4]
    velocity: [0.0, 0.0, 0.0]   # at rest
