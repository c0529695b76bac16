# Gallery: a floating box in 2D. Derived from validation/floating_box_2d/case.yaml
# with the same physics and comments added for users; validation/floating_box_2d/README.md
# has the analytic draft and heave period and the current result.
#
# A 0.2 m square box of density 500 kg/m^3, released at rest with its bottom on the still
# water, floats free (heave, sway and roll) in a 2 m tank of water 1 m deep. It settles at
# the Archimedes draft 0.5 x 0.2 m = 0.1 m, and its heave oscillation decays.
#
# Quick look:  seawall run cases/floating_box_2d.yaml --set time.end=0.1
# Output: bodies/box.csv (the box's position, angle, velocities and the fluid force on it),
# gauges/eta_left.csv and eta_right.csv (the free surface away from the box).
version: 1
name: floating_box_2d
description: "Floating box, 0.2 m square, 500 kg/m^3, released at zero draft in 1 m of water"
dimension: 2

# Spacing (the smoothing length is the default h = 1.3 dp): 20 particles across the box,
# 100 down the water depth.
resolution:
  dp: 0.01

# Water; c0 = 10 sqrt(g * depth) = 31.3 m/s (the default rule).
fluid:
  rho0: 1000.0
  depth: 1.0
  gamma: 7.0            # Tait exponent [Monaghan 2002, eq. 35]

gravity: [0.0, -9.81]

# About six heave periods (the analytic estimate of the period is 0.94 s).
time:
  end: 6.0

# A frame every 10 ms; the body CSV is written at each frame.
output:
  interval: 0.01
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

# The box: free in all three degrees of freedom; its mass from its density.
bodies:
  - name: box
    shape: box
    size: [0.2, 0.2]
    position: [1.0, 1.105]  # centre: the bottom half a dp above the still-water level 1.0 m
    density: 500.0
    motion: free

# The free surface away from the box, from which the draft is measured.
gauges:
  - { name: eta_left, type: elevation, x: 0.4, interval: 0.01 }
  - { name: eta_right, type: elevation, x: 1.6, interval: 0.01 }

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [2.0, 1.0]
