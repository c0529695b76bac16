# SPHERIC benchmark test 2 (Kleefsman et al. 2005, J. Comput. Phys. 206, 363-393; the MARIN
# experiment, Issa & Violeau 2006): a water column 1.228 m long, 1 m wide and 0.55 m high at the
# far end of a 3.22 x 1 x 1 m tank collapses and hits a 0.161 x 0.403 x 0.161 m box on the
# floor. Pressure sensors on the box's face towards the column (P1 at z = 0.021 m, P3 at
# 0.101 m) and four water-height gauges along the tank's centre line. About 10^5 fluid
# particles. The gallery copy of validation/spheric2/case.yaml, which `seawall validate
# spheric2` runs against the experiment (validation/spheric2/README.md has every dimension and
# its source): both must build the same scene (tests/case_files.rs), so change both.
version: 1
name: spheric2_dam_break_3d
description: "SPHERIC test 2: 3D dam break (column 1.228 x 1 x 0.55 m) on a box obstacle, tank 3.22 x 1 x 1 m"
dimension: 3

resolution:
  dp: 0.019             # 65 x 53 x 29 particles in the column: about 10^5

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  gamma: 7.0            # Tait exponent for water, [Monaghan 2002, eq. 35]

gravity: [0.0, 0.0, -9.81]   # [m/s^2], z up

time:
  end: 6.0              # the benchmark's comparison window, 0 to 6 s

output:
  interval: 0.25        # 24 frames; 3D frames are large, so only the pressure is written
  fields: [pressure]

limits:
  density_band: 2.0
  stop_on_penetration: false  # count, at each frame, particles past a wall's first row of wall
                              # particles (none in the 0-6 s run at dp = 0.019 m), not stop on one

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # x along the tank, y across, z up; the top is open
    min: [0.0, 0.0, 0.0]
    max: [3.22, 1.0, 1.0]
    open_top: true

bodies:
  - name: box               # the obstacle: x 0.6635-0.8245, y 0.2985-0.7015 (centred), z 0-0.161
    shape: box
    size: [0.161, 0.403, 0.161]
    position: [0.744, 0.5, 0.0805]
    density: 1000.0         # unused: a fixed body does not move
    motion: fixed

# Pressure: the mean over a sensor face 9 mm across on the box's face towards the column
# (normal +x), 29 mm off the centre line (y = 0.471 m), read dp/2 into the fluid, every 1 ms.
# P1 sits 0.021 m above the floor, in the corner of the box face and the floor, where the
# fluid fraction of a wet point is about 1/4 (as Lobovsky's P1), so it counts as wet from 0.1.
# Water height: the free-surface elevation on vertical lines at y = 0.5 m, every 2 ms.
# Force: the fluid force on the box, every 1 ms (reported only; the experiment has none).
gauges:
  - { name: P1, type: panel, point: [0.8245, 0.471, 0.021], width: 0.009, normal: [1, 0, 0], min_fraction: 0.1, interval: 0.001 }
  - { name: P3, type: panel, point: [0.8245, 0.471, 0.101], width: 0.009, normal: [1, 0, 0], interval: 0.001 }
  - { name: H1, type: elevation, x: [0.496, 0.5], interval: 0.002 }
  - { name: H2, type: elevation, x: [0.992, 0.5], interval: 0.002 }
  - { name: H3, type: elevation, x: [1.488, 0.5], interval: 0.002 }
  - { name: H4, type: elevation, x: [2.638, 0.5], interval: 0.002 }
  - { name: F, type: force, body: box, interval: 0.001 }   # the fluid force on the box (no reference)

fluid_regions:
  - shape: box              # the column, against the far wall, across the tank's width
    min: [1.992, 0.0, 0.0]
    max: [3.22, 1.0, 0.55]
    velocity: [0.0, 0.0, 0.0]
