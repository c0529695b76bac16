# A 25 deg deadrise wedge, 1.2 m wide, 94 kg per metre of span, enters still water 1.1 m deep
# at 5.05 m/s and falls freely (vertical translation only). Reference: Yettou, Desrochers &
# Champoux (2006), wedge_entry_yettou2006_velocity.csv here (see README.md for the set-up and
# what could not be checked against the paper).
version: 1
name: wedge_entry_2d
description: "Free-falling 25 deg wedge, 94 kg/m, entering still water at 5.05 m/s (Yettou et al. 2006)"
dimension: 2

resolution:
  dp: 0.01              # 120 particles across the wedge, 110 down the water depth

fluid:
  rho0: 1000.0          # fresh water [kg/m^3]
  c0: 170.0             # 10 x the largest speed expected (the seed's rule): Wagner's (1932) spray
                        # root, (pi/2) V cot(25 deg) = 17.0 m/s at V = 5.05 m/s (10 V = 50.5 m/s
                        # let the jets reach Mach 0.32; README)
  depth: 1.1            # still-water depth [m] (the hydrostatic start's and the diffusion's H)
  gamma: 7.0            # Tait exponent for water, seed eq (35)

gravity: [0.0, -9.81]

time:
  end: 0.042            # the 40 ms record plus the 1 dp / 5.05 m/s before the apex reaches the surface

output:
  interval: 0.0005      # the body CSV gets a row every 0.5 ms
  fields: [velocity, pressure]

limits:
  density_band: 2.0

checkpoint:
  every_minutes: 10.0

walls:
  - type: tank              # 2.5 m wide, 1.3 m high, open top
    min: [0.0, 0.0]
    max: [2.5, 1.3]
    open_top: true

bodies:
  - name: wedge
    shape: convex_hull      # apex at the body origin, the 1.2 m top 0.6 tan 25 deg = 0.2798 m above it
    points: [[0.0, 0.0], [0.6, 0.27978], [-0.6, 0.27978]]
    position: [1.25, 1.11]  # apex one dp above the still-water level 1.1 m
    mass: 94.0              # kg per metre of span
    velocity: [0.0, -5.05]
    motion: free
    locked: [x, rotation]   # the experiment's wedge falls along guides

fluid_regions:
  - shape: rectangle
    min: [0.0, 0.0]
    max: [2.5, 1.1]
