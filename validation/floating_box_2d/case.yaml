# A 0.2 m square box of density 500 kg/m^3, released at rest with its bottom on the still
# water, floats in heave, sway and roll in a 2 m tank of water 1 m deep. It settles at the
# Archimedes draft 0.5 x 0.2 m, its heave oscillation decays; see README.md for the analytic
# draft and heave period.
version: 1
name: floating_box_2d
description: "Floating box, 0.2 m square, 500 kg/m^3, released at zero draft in 1 m of water"
dimension: 2

resolution:
  dp: 0.01              # 20 particles across the box, 100 down the water depth

fluid:
  rho0: 1000.0
  depth: 1.0
  gamma: 7.0

gravity: [0.0, -9.81]

time:
  end: 6.0              # about six heave periods (analytic estimate 0.94 s)

output:
  interval: 0.01        # body CSV every 10 ms
  fields: [velocity, pressure]

limits:
  density_band: 2.0
  stop_on_penetration: true

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # 2 m long, 1.5 m high, open top
    min: [0.0, 0.0]
    max: [2.0, 1.5]
    open_top: true

bodies:
  - name: box
    shape: box
    size: [0.2, 0.2]
    position: [1.0, 1.105]  # centre: the bottom half a dp above the still-water level 1.0 m
    density: 500.0
    motion: free            # heave, sway and roll

gauges:                     # the free surface away from the box, for the draft
  - { name: eta_left, type: elevation, x: 0.4, interval: 0.01 }
  - { name: eta_right, type: elevation, x: 1.6, interval: 0.01 }

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [2.0, 1.0]
