# Tutorial case (docs/tutorial.md): a 2D wave flume with a sloping beach.
#
# A piston paddle at the left end of a flume with 0.2 m of still water makes one solitary
# wave 0.04 m high (Goring 1978). The wave crosses 3 m of flat bed, runs up a 1:10 beach and
# washes back. Three elevation gauges record the wave on its way, and a run-up gauge follows
# the shoreline on the beach.
#
#   z [m]
#   0.5 |<- back wall
#       |                                              __/ 0.3 m at x = 6 m
#   0.2 |paddle~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~__/   <- still water, shoreline at x = 5 m
#       ||                          toe       __/
#   0.0 +===========================+======__/             -> x [m]
#       0         1         2       3         4         5         6
#
# Quick look: seawall run cases/wave_flume_beach_2d.yaml --set time.end=0.5
version: 1
name: wave_flume_beach_2d
description: "Tutorial: 2D flume, 0.2 m of water, piston solitary wave H = 0.04 m, 1:10 beach, gauges"
dimension: 2

# Particle spacing dp = d / 20; the wave is 4 dp high.
resolution:
  dp: 0.01

# Water. The depth sets the speed of sound, c0 = 10 sqrt(g * depth) = 14.0 m/s (the default
# rule), and the paddle's law (its depth).
fluid:
  rho0: 1000.0
  depth: 0.2

time:
  end: 7.0              # the run-up peaks near 5.7 s; the last second is the backwash

output:
  interval: 0.1         # 70 frames for ParaView

# The flume as one polyline: the back wall (from its top down), the flat bed, the 1:10 beach.
# A polyline holds the fluid on its left, walking from its first point to its last.
walls:
  - type: polyline
    points: [[0.0, 0.5], [0.0, 0.0], [3.0, 0.0], [6.0, 0.3]]

# The wave maker: a thin box that follows Goring's (1978) piston law for one solitary wave
# of height 0.04 m in fluid.depth of water, moving along +x (stroke sqrt(16 H d / 3) = 0.21 m).
bodies:
  - name: paddle
    shape: box
    size: [0.02, 0.36]
    position: [0.05, 0.185]   # its centre: 0.04-0.06 m in x, 0.005-0.365 m in z
    mass: 1.0                 # every body needs a mass or a density; this one's motion is prescribed
    motion: prescribed
    law: { type: solitary, height: 0.04 }

# The water: everything above the bed (the same points as the wall) and below z = 0.2 m,
# from just in front of the paddle to the end of the beach.
fluid_regions:
  - shape: still_water
    min: [0.06, 0.0]
    max: [6.0, 0.5]
    level: 0.2
    bed: { points: [[0.0, 0.0], [3.0, 0.0], [6.0, 0.3]] }

# Elevation gauges: the free surface on a vertical line, every 10 ms (gauges/<name>.csv).
# The run-up gauge samples the beach (walls[0] between x = 3 and 6 m) and writes the
# shoreline's height and the run-up above the still-water level 0.2 m.
gauges:
  - { name: eta_1m, type: elevation, x: 1.0, interval: 0.01 }
  - { name: eta_2_5m, type: elevation, x: 2.5, interval: 0.01 }
  - { name: eta_4m, type: elevation, x: 4.0, interval: 0.01 }
  - { name: runup, type: runup, wall: 0, beach: [3.0, 6.0], level: 0.2, interval: 0.01 }
