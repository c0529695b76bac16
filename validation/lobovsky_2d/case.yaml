# Lobovsky, Botia-Vera, Castellana, Mas-Soler & Souto-Iglesias (2014), "Experimental
# investigation of dynamic pressure loads during dam break", J. Fluids Struct. 48, 407-434:
# the H = 300 mm dam break in 2D. A column 600 mm long and 300 mm high at the left end of a
# tank 1610 mm long collapses and hits the right (downstream) wall, where pressure sensors
# 4.2 mm across sit at z = 3 (P1), 30 (P3) and 80 mm (P4); water-level gauges at
# x = 300, 865, 1114 and 1362 mm. Reference data: the CSV files beside this file (see README.md).
version: 1
name: lobovsky_2d
description: "Lobovsky et al. (2014) dam break, H = 0.3 m, column 0.6 m, tank 1.61 m, 2D"
dimension: 2

resolution:
  dp: 0.005             # H / 60: 120 x 60 particles in the column

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  gamma: 7.0            # Tait exponent for water, seed eq (35)

gravity: [0.0, -9.81]   # [m/s^2]

time:
  end: 0.97             # t sqrt(g/H) = 5.55, past the plateau window (3 to 5.5); see README.md

output:
  interval: 0.05        # 25 frames
  fields: [velocity, density, pressure]

limits:
  density_band: 2.0
  # The validation counts any particle that leaves the tank and fails on it; go on so that
  # the pressure record is whole.
  stop_on_penetration: false

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # 1.61 m long, 0.6 m high, open top (the height: see README.md)
    min: [0.0, 0.0]
    max: [1.61, 0.6]
    open_top: true

# Pressure: the mean over each sensor's face, a 4.2 mm panel on the downstream wall read the
# default dp/2 into the fluid, every 0.2 ms (t sqrt(g/H) steps of 0.0011). P1's face reaches
# from 0.9 to 5.1 mm, within a kernel support of the floor: a corner, where the fluid
# fraction of a wet point is about 1/4, so a point counts as wet from 0.1 (defaults.rs).
# Water level: the free-surface elevation on a vertical line, every 2 ms.
gauges:
  - { name: P1, type: panel, point: [1.61, 0.003], width: 0.0042, normal: [-1, 0], min_fraction: 0.1, interval: 0.0002 }
  - { name: P3, type: panel, point: [1.61, 0.030], width: 0.0042, normal: [-1, 0], interval: 0.0002 }
  - { name: P4, type: panel, point: [1.61, 0.080], width: 0.0042, normal: [-1, 0], interval: 0.0002 }
  - { name: H1, type: elevation, x: 0.300, interval: 0.002 }
  - { name: H2, type: elevation, x: 0.865, interval: 0.002 }
  - { name: H3, type: elevation, x: 1.114, interval: 0.002 }
  - { name: H4, type: elevation, x: 1.362, interval: 0.002 }

fluid_regions:
  - shape: rectangle        # the column: 0.6 m long, 0.3 m high, at the left wall
    min: [0.0, 0.0]
    max: [0.6, 0.3]
    velocity: [0.0, 0.0]
