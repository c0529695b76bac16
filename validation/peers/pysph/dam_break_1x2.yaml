# The peer-comparison dam break: a water column L = 1 m wide and 2 m high against
# the back wall of a 4 m x 4 m tank, the set-up PySPH's dam_break_2d example uses, with
# seawall's standard settings (those of cases/dam_break_2d.yaml). The front at
# T = t sqrt(2g/L) = 2 is compared with Koshizuka & Oka (1996), which has the same aspect.
version: 1
name: dam_break_1x2
description: "Peer comparison with PySPH: a 1 m x 2 m column in a 4 m x 4 m tank, 2D"
dimension: 2

resolution:
  dp: 0.03              # the peer script sets 0.03, 0.02, 0.01 with --set
  h_factor: 1.3         # h = 1.3 dp (standard WCSPH choice)

kernel: cubic_spline    # Monaghan (1992), the seed's default

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  coef_sound: 10.0      # c0 = 10 sqrt(g H), H = column height 2a (fluid.depth left to the fill)
  gamma: 7.0            # Tait exponent for water, seed eq (35)

viscosity:
  alpha: 0.1            # seed eq (30); alpha_0 ~ 0.1 (Morris & Monaghan, after seed eq 34)
  beta: 2.0             # factor of |v_ab . j| in the signal velocity, seed eq (31)

xsph:
  eps: 0.0              # XSPH off

density: continuity     # seed eq (9)

gravity: [0.0, -9.81]   # [m/s^2]

time:
  end: 0.4525           # T = t sqrt(2g/L) = 2.004 with L = 1 m
  cfl: 0.2              # standard conservative Courant number
  integrator: leapfrog  # kick-drift-kick, one force evaluation per step

output:
  interval: 0.05        # 10 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0     # stop if rho leaves [rho0/2, 2 rho0]
  stop_on_penetration: true   # stop when a particle crosses a wall or enters a body

checkpoint:
  every_minutes: 10.0    # write runs/<case>/checkpoint every 10 min of wall time (restart: --restart DIR)

boundary:
  method: monaghan_kajtar   # Monaghan & Kajtar (2009) repulsive boundary particles
  spacing_ratio: 2.0        # two boundary particles per fluid spacing
  k: auto                   # K = |g| * H

walls:
  - type: tank              # 6a long, 3a high, open top
    min: [0.0, 0.0]
    max: [4.0, 4.0]
    open_top: true

# Before t = 0 the column settles, with damped velocities, for ten acoustic crossings of its
# depth behind a gate at x = a, as the experiment's column stood at rest behind its gate; the
# gate is removed at t = 0. Without it the repulsive wall forces kick the fluid filled right
# up to the walls at the first step.
relaxation:
  # duration: 10 depth / c0 (default; ten acoustic crossings of the depth H = 2a)
  # damping_time: depth / c0 (default; v *= exp(-dt / damping_time) each step)
  gates:
    - type: polyline        # the gate: x = a, from the floor to the top of the tank
      points: [[1.0, 0.0], [1.0, 4.0]]

fluid_regions:
  - shape: rectangle        # the column: a wide, 2a high, at the back wall
    min: [0.0, 0.0]
    max: [1.0, 2.0]
    velocity: [0.0, 0.0]    # at rest; the gate is removed at t = 0
