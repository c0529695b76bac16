# The default wall particles enter the continuity equation; summation density would leave them out.
version: 1
dimension: 2
resolution: { dp: 0.02 }
density: summation
time: { end: 0.5 }
walls:
  - { type: tank, min: [0, 0], max: [1, 1] }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.2, 0.2] }
