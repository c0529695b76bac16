# Gallery: a 3D dam break on a square column (Yeh & Petroff, as given in Raad & Bidoae 2005).
# Derived from validation/box_impact_3d/case.yaml with the same physics and comments
# added for users; validation/box_impact_3d/README.md has every dimension with its source and
# the current result against the measured force record.
#
# A water column 0.4 m long and 0.3 m high fills the tank's width behind a gate at x = 0.4 m;
# the gate is removed at t = 0 and the surge runs over a 1 cm wet bed onto a square column
# (0.12 x 0.12 m, the tank's full height) at x = 0.90-1.02 m, y = 0.25-0.37 m.
#
# Quick look:  seawall run cases/box_impact_3d.yaml --set time.end=0.05
#              (the full run is about 80 000 particles and 1.2 s simulated: minutes on 2 cores)
# Output: gauges/F.csv (the fluid force on the column), bodies/column.csv, pressure frames.
version: 1
name: box_impact_3d
description: "Yeh & Petroff dam break (0.4 x 0.61 x 0.3 m column, 1 cm wet bed) on a square column, tank 1.6 x 0.61 x 0.75 m"
dimension: 3

# 40 x 61 x 30 particles in the column; the 1 cm wet bed is one layer of particles.
resolution:
  dp: 0.01

# Water; c0 = 10 sqrt(g * 0.3 m) = 17.2 m/s.
fluid:
  rho0: 1000.0
  depth: 0.3            # the column height
  gamma: 7.0            # Tait exponent [Monaghan 2002, eq. 35]

gravity: [0.0, 0.0, -9.81]   # z up

# Past the force peak (0.40 s in the record) and the mean-force window 0.8-1.2 s.
time:
  end: 1.2

# 12 frames with the pressure only (3D frames are large; positions are always written).
output:
  interval: 0.1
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

# The column: a fixed body (it does not move; the force on it is recorded).
bodies:
  - name: column
    shape: box
    size: [0.12, 0.12, 0.75]
    position: [0.96, 0.31, 0.375]
    density: 1000.0         # unused: a fixed body does not move
    motion: fixed

# The fluid force on the column every 2 ms: gauges/F.csv, columns time_s,fx_n,fy_n,fz_n.
gauges:
  - { name: F, type: force, body: column, interval: 0.002 }

fluid_regions:
  - shape: box              # the water column, against the upstream wall, across the tank
    min: [0.0, 0.0, 0.0]
    max: [0.4, 0.61, 0.3]
  - shape: box              # the wet bed downstream of the gate (the column's place is left out)
    min: [0.4, 0.0, 0.0]
    max: [1.6, 0.61, 0.01]
