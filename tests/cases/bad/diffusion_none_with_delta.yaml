# `method: none` switches the density diffusion off: it has no coefficient.
version: 1
dimension: 2
resolution: { dp: 0.02 }
density_diffusion: { method: none, delta: 0.1 }
time: { end: 0.5 }
fluid_regions:
  - { shape: rectangle, min: [0, 0], max: [0.2, 0.2] }
