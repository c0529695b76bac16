# Seed: walls, beds and solids from geometry files that are refused (a crossing polyline,
# a CSV with a bad row, an open and a degenerate STL surface), for the fuzzer to vary.
version: 1
dimension: 2
resolution: { dp: 0.02 }
time: { end: 0.5 }
walls:
  - { type: polyline, file: ../geometry/crossing.csv }
  - { type: polyline, file: ../../../crates/seawall-case/tests/geometry/bad_line.csv }
fluid_regions:
  - shape: still_water
    min: [0, 0]
    max: [1, 0.5]
    level: 0.2
    bed: { file: ../../../crates/seawall-case/tests/geometry/cube_open.stl }
    wave: { type: solitary, height: 0.05, crest: 0.5, direction: 1 }
