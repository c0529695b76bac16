# Martin & Moyce (1952), "An experimental study of the collapse of liquid columns on a rigid
# horizontal plane", Phil. Trans. R. Soc. A 244: the n^2 = 2 dam break with a = 2.25 in.
# A water column a wide and n^2 a = 2a high stands against the back wall (x = 0) of a tank
# and collapses along the floor. Reference data: reference/martin_moyce_1952_surge_n2_2_table.csv
# (surge front Z = z/a against T = t*sqrt(2g/a)). The case `seawall validate dam_break_2d` runs;
# cases/dam_break_2d.yaml is its gallery copy, which must build the same scene
# (tests/case_files.rs).
version: 1
name: dam_break_2d
description: "Martin & Moyce (1952) dam break, n^2 = 2, a = 0.05715 m (2.25 in), 2D"
dimension: 2

resolution:
  dp: 0.00142875        # a / 40: 40 particles across the column, 80 up it

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  gamma: 7.0            # Tait exponent for water, [Monaghan 2002, eq. 35]

gravity: [0.0, -9.81]   # [m/s^2]

time:
  end: 0.175            # T = t sqrt(2g/a) = 3.24: front near Z = 4, short of the far wall (Z = 6)

output:
  interval: 0.005       # 36 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0     # stop if rho leaves [rho0/2, 2 rho0]
  stop_on_penetration: true   # stop when a particle crosses a wall or enters a body

checkpoint:
  every_minutes: 10.0    # write runs/<case>/checkpoint every 10 min of wall time (restart: --restart DIR)

diagnostics:
  interval: 0.005       # mass, momentum and energy totals in runs/<case>/diagnostics.csv, per frame

walls:
  - type: tank              # 6a long, 3a high, open top
    min: [0.0, 0.0]
    max: [0.3429, 0.1715]
    open_top: true

# The surge front: the largest x of the fluid within 2h (the kernel support) of the floor,
# every 0.25 ms (0.0046 in T = t sqrt(2g/a)); gauges/front.csv, columns time_s,x_front_m.
gauges:
  - { name: front, type: front, interval: 0.00025 }

fluid_regions:
  - shape: rectangle        # the column: a wide, 2a high, at the back wall
    min: [0.0, 0.0]
    max: [0.05715, 0.1143]
    velocity: [0.0, 0.0]    # at rest and hydrostatic at t = 0, as when the gate is lifted
