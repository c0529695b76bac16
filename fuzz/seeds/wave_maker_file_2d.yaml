# Seed: a piston paddle moved by a displacement file, a beach from a file with still water
# over it, a run-up gauge on it, a force gauge on the paddle, a sponge, a relaxation gate.
version: 1
dimension: 2
resolution: { dp: 0.02 }
fluid: { depth: 0.1 }
time: { end: 0.5 }
boundary: { method: monaghan_kos }
walls:
  - { type: tank, min: [0, 0], max: [4, 1], open_top: true }
  - { type: polyline, file: ../geometry/beach.csv }
bodies:
  - name: paddle
    shape: box
    size: [0.02, 0.3]
    position: [0.1, 0.16]
    mass: 1
    motion: prescribed
    law: { type: file, file: ../../../crates/seawall-case/tests/geometry/paddle.csv, direction: [1, 0] }
fluid_regions:
  - shape: still_water
    min: [0.12, 0]
    max: [4, 0.4]
    level: 0.1
    bed: { file: ../geometry/beach.csv }
relaxation:
  duration: 0.01
  gate_force: monaghan_kos
  gates:
    - { type: polyline, points: [[0.5, 0], [0.5, 1]] }
sponge: { x_start: 3, x_end: 4 }
gauges:
  - { name: runup, type: runup, wall: 1, beach: [1, 4] }
  - { name: push, type: force, body: paddle, interval: 0.01 }
  - { name: front, type: front }
diagnostics: { interval: 0.05, circulation: [{ center: [1, 0.05], radius: 0.03 }] }
checkpoint: { every_steps: 100, every_minutes: 1 }
