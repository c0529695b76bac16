# Solitary-wave run-up on the 1:19.85 plane beach of Synolakis (1987), "The runup of solitary
# waves", J. Fluid Mech. 185, 523-545, in 2D. The flume is scaled to a still-water depth
# d = 1 m (the lab's d was 15-30 cm; the problem is scaled by d and T = sqrt(d/g)). The wave is
# set as the initial free surface and velocity (eta = H sech^2(gamma (x - X1) / d),
# u = sqrt(g/d) eta towards the shore) with its crest at
# X1 = d cot(beta) + d arccosh(sqrt(20)) / gamma from the
# initial shoreline, where the lab profiles start (t = 0). `seawall validate solitary_runup`
# runs this case at H/d = 0.0185 (non-breaking) and H/d = 0.3 (breaking) and compares the
# maximum run-up and the free-surface profiles with the lab (see README.md).
version: 1
name: solitary_runup
description: "Synolakis (1987) solitary-wave run-up on a 1:19.85 beach, d = 1 m, H/d = 0.3, 2D"
dimension: 2

resolution:
  dp: 0.05              # d / 20

fluid:
  rho0: 1000.0
  depth: 1.0            # d, the still-water depth (for c0)
  gamma: 7.0            # Tait exponent, seed eq (35)

gravity: [0.0, -9.81]

time:
  end: 12.0             # t/T = 37.6 (T = sqrt(d/g) = 0.319 s): past the maximum run-up

output:
  interval: 0.25
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

walls:
  - type: polyline          # the offshore wall, the flat bed and the beach
    file: ../../geometry/synolakis_flume.csv

fluid_regions:
  - shape: still_water
    min: [0.0, 0.0]
    max: [89.7, 2.0]
    level: 1.0
    bed: { file: ../../geometry/synolakis_flume.csv }
    wave: { type: solitary, height: 0.3, crest: 45.4078, direction: 1 }   # X1 = 19.85 + arccosh(sqrt 20) / gamma = 24.4422 d from the shoreline

gauges:
  - { name: runup, type: runup, wall: 0, beach: [50.0, 89.7], interval: 0.01 }   # the slope only
  - { name: eta_toe, type: elevation, x: 50.0, interval: 0.02 }
