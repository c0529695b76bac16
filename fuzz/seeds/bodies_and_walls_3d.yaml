# Seed: every 3D wall (a tank, an inline mesh, a mesh file) and body (box, ball, convex
# hull; free with locks, fixed, prescribed by a table and by a regular wave law), with
# elevation, pressure, panel and force gauges, Adami walls and the terms of the equations.
version: 1
dimension: 3
resolution: { dp: 0.05, h_factor: 1.5 }
kernel: wendland_c2
fluid: { depth: 0.3, gamma: 7 }
viscosity: { variable: { alpha_min: 0.05 }, balsara: true }
artificial_stress: { epsilon: 0.2 }
density_diffusion: { method: fourtakas, delta: 0.1 }
xsph: { eps: 0.5 }
time: { end: 0.5, integrator: predictor_corrector }
output: { interval: 0.1, fields: [velocity, pressure, id] }
boundary: { method: adami, wall_viscosity: false }
walls:
  - { type: tank, min: [0, 0, 0], max: [2, 1, 1] }
  - type: mesh
    vertices: [[1, 0, 0], [2, 0, 0], [2, 1, 0.5], [1, 1, 0]]
    triangles: [[0, 1, 2], [0, 2, 3]]
  - { type: mesh, file: ../geometry/ramp.stl }
bodies:
  - { name: crate, shape: box, size: [0.1, 0.1, 0.1], position: [0.5, 0.5, 0.6], density: 500, locked: [x, rz] }
  - { name: buoy, shape: ball, radius: 0.05, position: [1, 0.5, 0.5], mass: 0.2, velocity: [0, 0, -1] }
  - { name: rock, shape: convex_hull, points: [[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]], position: [1.5, 0.2, 0.1], mass: 3, motion: fixed }
  - { name: lift, shape: box, size: [0.1, 0.1, 0.1], position: [1.5, 0.7, 0.5], mass: 1, motion: prescribed, times: [0, 0.25, 0.5], offsets: [[0, 0, 0], [0, 0, 0.05], [0, 0, 0]] }
  - { name: piston, shape: box, size: [0.05, 0.9, 0.5], position: [0.05, 0.5, 0.3], mass: 1, motion: prescribed, law: { type: regular, height: 0.02, period: 1, ramp_periods: 2 } }
fluid_regions:
  - { shape: box, min: [0.4, 0, 0], max: [0.9, 1, 0.3] }
  - { shape: solid, file: ../geometry/cube.stl }
  - { shape: ellipsoid, center: [1.2, 0.5, 0.8], semi_axes: [0.1, 0.1, 0.05], velocity: { v0: [0, 0, -1], gradient: [[0, 0, 0], [0, 0, 0], [0, 0, 0.5]] } }
gauges:
  - { name: eta, type: elevation, x: [0.5, 0.5] }
  - { name: p, type: pressure, point: [0, 0.5, 0.1], min_fraction: 0.3 }
  - { name: disc, type: panel, point: [2, 0.5, 0.1], width: 0.1, normal: [-1, 0, 0], offset: 0.02 }
  - { name: f, type: force, body: crate }
