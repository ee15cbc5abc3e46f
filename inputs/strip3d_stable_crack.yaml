# Stable crack growth in 3D: inputs/strip2d_stable_crack.yaml as a slab, 1 thick; an
# edge crack through the thickness along the middle of a long strip whose grips open
# less and less along its length, displacement control, the crack's path PD and the
# arms 8-node hexahedra (docs/fracture.md, "Calibrating s0 for growth").
#   10 x 2.1 x 1 slab, E = 1, nu = 1/4 (bond-based PD in 3D), dx = 0.1; node planes at
#   y = +-0.05, ... so the crack plane y = 0 runs between two of them. Pre-crack from
#   the left face to x = 2 through the thickness. PD band y in [-0.65, 0.65] across the
#   length and thickness, m = 3 (delta = 0.3), moment-matched weights; G0 = 1e-3
#   (s0 = sqrt(5 G0 / (6 E delta)) = 0.0527).
#   Top face u = w = 0, v = +g(x); bottom face u = w = 0, v = -g(x);
#   g = lambda 0.1 (1 - x / 10), lambda = k / 100, k = 1 .. 100.
#   fempd run inputs/strip3d_stable_crack.yaml        (2 ranks: about 20 minutes)
# What it measures: the energy a crack growing through brittle bonds dissipates per unit
# area in 3D, over G0 (R; benchmarks/growth_dissipation.py --dim 3, which reads
# history.csv's crack_area). The slab's faces z = 0 and 1 are free, so the bonds near
# them have cut families; the crack area counts them as it counts the others.
# Expected (measured by fempd on 2 ranks, docs/fracture.md, "Calibrating s0 for growth"):
# the first bonds break at lambda = 0.30 (the 2D strip's: 0.38), at the pre-crack's front
# through the interior planes; the front advances less than a spacing up to lambda = 0.40
# and then runs: crack_area (history.csv) 0.033 at lambda = 0.40, 1.45 at 0.51 and 5.14 at
# lambda = 1 (tip x = 6.5), 160 310 bonds broken, the peak grip force 0.1455 at step 40.
# The dissipated energy is 1.30 G0 per unit of the tip's advance through the thickness
# (steady: 1.25; the front is straight, x = 6.4-6.5 on every node plane) and 1.135 G0 per
# unit of crack_area (steady: 1.131), against 1.41-1.58 and 1.38-1.42 in 2D at m = 3: a
# 3D family holds 122 bonds to a 2D one's 28, and each break loses less of what it held.
# `fracture.dissipation_ratio: measured` takes 1.27 for this lattice. 465 MB per rank.
domain:
  dimension: 3
  x: [0, 10]
  y: [-1.05, 1.05]
  z: [0, 1]
  spacing: 0.1
material:
  E: 1
  nu: 0.25
regions:
  pd:
    - {x: [0, 10], y: [-0.65, 0.65], z: [0, 1]}
peridynamics:
  m: 3
cracks:
  - segment: [[-1, 0], [2, 0]]   # in x-y; through the whole thickness
fracture:
  fracture_energy: 1.0e-3
  load_steps: 100
job:
  type: static
  constraints:
    - {box: {x: [0, 10], y: [1.05, 1.05], z: [0, 1]}, u: 0, v: "0.1 * (1 - x / 10)", w: 0}
    - {box: {x: [0, 10], y: [-1.05, -1.05], z: [0, 1]}, u: 0, v: "-0.1 * (1 - x / 10)", w: 0}
