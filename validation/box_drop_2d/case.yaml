# A heavy box slides down the end wall of a tank of still water (Scott Russell's wave
# generator; Monaghan & Kos 2000) and sends a solitary-like wave along the tank. The set-up
# is seawall's choice (no dimensions of the experiment were found): see README.md.
version: 1
name: box_drop_2d
description: "Box (0.3 x 0.3 m, 180 kg/m) dropped from 0.1 m above water 0.2 m deep against the end wall"
dimension: 2

resolution:
  dp: 0.005             # D / 40

fluid:
  rho0: 1000.0
  depth: 0.2
  gamma: 7.0

gravity: [0.0, -9.81]

time:
  end: 2.0              # the wave (celerity ~ sqrt(g D) = 1.4 m/s) passes both gauges

output:
  interval: 0.01
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # 3 m long, 0.6 m high, open top
    min: [0.0, 0.0]
    max: [3.0, 0.6]
    open_top: true

bodies:
  - name: box
    shape: box
    size: [0.3, 0.3]
    position: [0.15, 0.45]  # against the end wall, no fluid between; bottom 0.1 m above the still water
    mass: 180.0             # kg per metre (density 2000 kg/m^3)
    motion: free
    locked: [x, rotation]   # slides down the end wall

gauges:                     # free-surface elevation 5 D and 10 D from the end wall
  - { name: eta_1m, type: elevation, x: 1.0, interval: 0.005 }
  - { name: eta_2m, type: elevation, x: 2.0, interval: 0.005 }

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [3.0, 0.2]
