# The Synolakis (1987) run-up case of case.yaml with the wave made as in the
# laboratory: by a piston paddle at the offshore end following Goring's (1978) law for a
# solitary wave of H/d = 0.3 (stroke sqrt(16 H d / 3) = 1.26 d), instead of the initial
# condition. Run with `seawall run`; the wave height reaching the beach is read at the
# elevation gauge 5 d before the toe, the run-up at the `runup` gauge (see README.md).
version: 1
name: solitary_runup_piston
description: "Synolakis (1987) run-up on a 1:19.85 beach, d = 1 m, H/d = 0.3 made by a piston paddle (Goring 1978), 2D"
dimension: 2

resolution:
  dp: 0.05              # d / 20
  h_factor: 1.3         # h = 1.3 dp (standard WCSPH choice)

kernel: cubic_spline    # Monaghan (1992), the seed's default

fluid:
  rho0: 1000.0
  coef_sound: 10.0      # c0 = 10 sqrt(g d) = 31.3 m/s
  depth: 1.0            # d, the still-water depth (for c0 and the wall force K = g d)
  gamma: 7.0            # Tait exponent, seed eq (35)

viscosity:
  alpha: 0.1            # seed eq (30); alpha_0 ~ 0.1 (Morris & Monaghan)
  beta: 2.0             # seed eq (31)

xsph:
  eps: 0.0              # XSPH off

density: continuity     # seed eq (9)
density_diffusion:      # delta-SPH, Molteni & Colagrossi (2009) with the hydrostatic
  method: fourtakas     # correction of Fourtakas et al. (2019)
  delta: 0.1            # the standard coefficient of both papers

gravity: [0.0, -9.81]

time:
  end: 30.0             # t/T = 94: the wave crosses 50 d of flat bed (crest at x = 45 d at 14.8 s), then runs up
  cfl: 0.2
  integrator: leapfrog

output:
  interval: 0.25
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

boundary:
  method: monaghan_kajtar   # Monaghan & Kajtar (2009) repulsive boundary particles
  spacing_ratio: 2.0
  k: auto                   # K = g d

walls:
  - type: polyline          # the offshore wall, the flat bed and the beach
    file: ../../geometry/synolakis_flume.csv

# The still water settles at rest for ten acoustic crossings of the depth, with damped
# velocities and the paddle held, before the paddle starts at t = 0.
relaxation: {}

bodies:
  - name: paddle            # a piston wave maker 0.1 m thick in front of the offshore wall
    shape: box
    size: [0.1, 2.4]
    position: [0.15, 1.205] # 0.005 m above the bed
    mass: 1.0
    motion: prescribed
    law: { type: solitary, height: 0.3, direction: [1, 0] }   # Goring (1978); depth: fluid.depth

fluid_regions:
  - shape: still_water
    min: [0.2, 0.0]
    max: [89.7, 2.0]
    level: 1.0
    bed: { file: ../../geometry/synolakis_flume.csv }

gauges:
  - { name: runup, type: runup, wall: 0, beach: [50.0, 89.7], interval: 0.01 }   # the slope only
  - { name: eta_20, type: elevation, x: 20.0, interval: 0.02 }
  - { name: eta_45, type: elevation, x: 45.0, interval: 0.02 }   # 5 d before the toe
