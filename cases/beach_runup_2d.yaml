# Gallery: a solitary wave running up a plane beach (Synolakis 1987, the breaking wave
# H/d = 0.3 on the 1:19.85 slope). Derived from validation/solitary_runup/case.yaml
# with the same physics and comments added for users; only the geometry file's path differs
# (it is relative to this file). validation/solitary_runup/README.md has the experiment and
# the current result; docs/tutorial.md builds a smaller flume with a piston paddle instead.
#
# The flume is scaled to a still-water depth d = 1 m (the problem scales with d and
# T = sqrt(d/g)). The wave is the initial condition: eta = H sech^2(gamma (x - X1) / d) with
# u = sqrt(g/d) eta towards the shore, its crest X1 = d cot(beta) + d arccosh(sqrt 20) / gamma
# from the initial shoreline, where the lab profiles start.
#
# Quick look:  seawall run cases/beach_runup_2d.yaml --set time.end=0.1
# Output: gauges/runup.csv (the shoreline on the beach), gauges/eta_toe.csv.
version: 1
name: beach_runup_2d
description: "Synolakis (1987) solitary-wave run-up on a 1:19.85 beach, d = 1 m, H/d = 0.3, 2D"
dimension: 2

# d / 20: about 24 000 particles.
resolution:
  dp: 0.05

# c0 = 10 sqrt(g d) = 31.3 m/s.
fluid:
  rho0: 1000.0
  depth: 1.0
  gamma: 7.0            # Tait exponent [Monaghan 2002, eq. 35]

gravity: [0.0, -9.81]

# t/T = 37.6 (T = sqrt(d/g) = 0.319 s): past the maximum run-up.
time:
  end: 12.0

output:
  interval: 0.25
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

# The flume as one polyline from a CSV file (geometry/README.md): the offshore wall, 50 d of
# flat bed, then the 1:19.85 slope up to z = 2 d.
walls:
  - type: polyline
    file: ../geometry/synolakis_flume.csv

# Still water of level d over the same bed, with the solitary wave on it.
fluid_regions:
  - shape: still_water
    min: [0.0, 0.0]
    max: [89.7, 2.0]
    level: 1.0
    bed: { file: ../geometry/synolakis_flume.csv }
    wave: { type: solitary, height: 0.3, crest: 45.4078, direction: 1 }   # X1 = 24.4422 d from the shoreline

# The run-up gauge on the slope only (x >= 50 d), and the free surface at the toe.
gauges:
  - { name: runup, type: runup, wall: 0, beach: [50.0, 89.7], interval: 0.01 }
  - { name: eta_toe, type: elevation, x: 50.0, interval: 0.02 }
