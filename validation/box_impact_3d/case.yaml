# Yeh & Petroff (unpublished; as given in Raad & Bidoae 2005, J. Comput. Phys. 203, 668-699):
# a 3D dam break over a thin wet bed hits a tall square column fixed to the bed. A water
# column 0.4 m long and 0.3 m high fills the tank's width behind a gate at x = 0.4 m; the
# column (0.12 x 0.12 m, the tank's full height) stands at x = 0.90-1.02 m, y = 0.25-0.37 m.
# `seawall validate box_impact_3d` compares the streamwise force on it with the measured
# record (see README.md for every dimension and its source).
version: 1
name: box_impact_3d
description: "Yeh & Petroff dam break (0.4 x 0.61 x 0.3 m column, 1 cm wet bed) on a square column, tank 1.6 x 0.61 x 0.75 m"
dimension: 3

resolution:
  dp: 0.01              # 40 x 61 x 30 particles in the column; the 1 cm wet bed is one layer

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  depth: 0.3            # the column height
  gamma: 7.0            # Tait exponent for water, seed eq (35)

gravity: [0.0, 0.0, -9.81]   # [m/s^2], z up

time:
  end: 1.2              # past the peak (0.40 s) and the mean-force window (0.8 to 1.2 s)

output:
  interval: 0.1         # 12 frames, the pressure only (3D frames are large)
  fields: [pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # x along the tank, y across, z up; the top is open
    min: [0.0, 0.0, 0.0]
    max: [1.6, 0.61, 0.75]
    open_top: true

bodies:
  - name: column            # 0.12 x 0.12 m, the tank's full height, at x 0.90-1.02, y 0.25-0.37
    shape: box
    size: [0.12, 0.12, 0.75]
    position: [0.96, 0.31, 0.375]
    density: 1000.0         # unused: a fixed body does not move
    motion: fixed

# The streamwise fluid force on the column, every 2 ms (the digitized record is about 5 ms
# apart at the peak).
gauges:
  - { name: F, type: force, body: column, interval: 0.002 }

fluid_regions:
  - shape: box              # the column, against the upstream wall, across the tank's width
    min: [0.0, 0.0, 0.0]
    max: [0.4, 0.61, 0.3]
  - shape: box              # the wet bed downstream of the gate (the body's place is left out)
    min: [0.4, 0.0, 0.0]
    max: [1.6, 0.61, 0.01]
