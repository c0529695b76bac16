# A 2D wave flume 3 m long with 0.2 m of water: a piston paddle at the left end makes one
# solitary wave of height 0.04 m (Goring 1978), which runs to the end wall and back; a sponge
# (damping zone, the DualSPHysics form: Altomare et al. 2017) over the last metre absorbs
# part of it. Elevation gauges at 0.6 m and 1.5 m. Coarse (H = 4 dp): about a minute.
# Compare with the bare end wall: `seawall run cases/solitary_flume_2d.yaml --set sponge=null`.
version: 1
dimension: 2
resolution: { dp: 0.01 }
fluid: { depth: 0.2 }
time: { end: 4.6 }
output: { interval: 0.5 }
walls:
  - { type: tank, min: [0, 0], max: [3, 0.4] }
bodies:
  - name: paddle
    shape: box
    size: [0.02, 0.36]
    position: [0.05, 0.185]
    mass: 1
    motion: prescribed
    law: { type: solitary, height: 0.04, direction: [1, 0] }
sponge: { x_start: 2.0, x_end: 3.0 }   # sigma_max: 10 1/s (default)
fluid_regions:
  - { shape: rectangle, min: [0.06, 0], max: [3, 0.2] }
gauges:
  - { name: eta_0_6, type: elevation, x: 0.6, interval: 0.01 }
  - { name: eta_1_5, type: elevation, x: 1.5, interval: 0.01 }
