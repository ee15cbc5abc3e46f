# Crack growth in 3D: a centre-cracked slab pulled apart by its top and bottom faces
# (displacement control), the crack's path PD and the rest 8-node hexahedra
# (docs/fracture.md, "In 3D").
#   10 x 10.2 x 1 slab, E = 1, nu = 1/4 (bond-based PD in 3D), dx = 0.2; node planes
#   at y = +-0.1, +-0.3, ... so the crack plane y = 0 runs between two of them.
#   Pre-crack through the thickness: the segment x in [-2, 2] at y = 0, all z
#   (2a = 4, a / W = 0.2, W the full width). PD band y in [-1.1, 1.1] across the width
#   and the thickness, m = 3 (delta = 0.6), moment-matched weights; fracture energy
#   G0 = 1e-3, so s0 = sqrt(5 G0 / (6 E delta)) = 0.0373 (docs/theory.md, "Critical
#   stretch"). Top face v = lambda 0.3, bottom face v = 0, over 60 load steps; u = 0
#   on the bottom face's centre line and w = 0 at one of its ends.
#   fempd run inputs/slab3d_fracture.yaml                    (2 ranks: ~65 s)
#   fempd run inputs/slab3d_fracture.yaml --set parameters.model=pd
# Expected (LEFM, plane stress, Feddersen's finite-width factor): the running crack at
# the nominal stress sigma_c = sqrt(E G0 / (pi a sec(pi a / W))) = 0.011347, a grip
# force sigma_c W t = 0.1135. fempd (coupled): first bonds break between grip forces
# 0.0825 and 0.0863 (step 23), the peak 0.10303 at step 28 (0.908 of LEFM), then the
# crack runs through the width and the load falls to zero (complete failure, step 30;
# 58068 bonds broken). PD everywhere: peak 0.11432 at step 30 (1.008 of LEFM). The
# first break comes at about 0.76 of LEFM at dx = 0.2 and 0.1 alike, and the coupled
# peak is below the all-PD one because the slab is thinner than two horizons (the PD
# surface effect through the thickness; 0.963 of it at twice the thickness): both in
# docs/fracture.md, "In 3D".
# --set peridynamics.surface_correction=energy (docs/theory.md, "The surface correction"):
# coupled and all-PD elastic slopes 0.22549 and 0.22502 per unit load factor (0.22505 and
# 0.23284 without), first bonds at step 23 in both, peaks 0.10332 (step 28) and 0.10964
# (step 30): coupled / PD 0.942 (0.901 without).
# State-based PD (--set peridynamics.model=lps, s0 from the 3D LPS formula): at
# nu = 1/4 (A = 0) the slab breaks as the bond-based one, first bonds at step 23, peak
# 0.103006 at step 28, within 3e-4 (tests/app/test_fracture_3d.cpp), in 320 s on 2
# ranks (the bond-based run took 80 s that day); with --set material.nu=0.3 as well,
# first bonds at step 22, peak 0.098883 at step 27 (0.871 of LEFM), complete failure
# at step 29, 396 s (docs/fracture.md, "State-based PD in the slab").
# model = grow: PD x in [-3.2, 3.2] at first, two horizons past the tips, growing where
# the hexahedra strain past 0.5 s0 (fracture.grow_pd): peak 0.103457 at step 28, PD
# nodes 2376 -> 5712 in five growths as the crack runs out (docs/fracture.md, "A PD
# region that grows").
parameters:
  model: coupled   # coupled | pd | grow
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
    grow: {regions.pd: [{x: [-3.2, 3.2], y: [-1.1, 1.1], z: [0, 1]}], fracture.grow_pd: {strain: 0.5, margin: 2}}
domain:
  dimension: 3
  x: [-5, 5]
  y: [-5.1, 5.1]
  z: [0, 1]
  spacing: 0.2
material:
  E: 1
  nu: 0.25
regions:
  pd:
    - {x: [-5, 5], y: [-1.1, 1.1], z: [0, 1]}
peridynamics:
  m: 3
cracks:
  - segment: [[-2, 0], [2, 0]]   # in x-y; through the whole thickness
fracture:
  fracture_energy: 1.0e-3
  load_steps: 60
job:
  type: static
  constraints:
    - {box: {x: [-5, 5], y: [5.1, 5.1], z: [0, 1]}, v: 0.3}
    - {box: {x: [-5, 5], y: [-5.1, -5.1], z: [0, 1]}, v: 0}
    - {box: {x: [0, 0], y: [-5.1, -5.1], z: [0, 1]}, u: 0}
    - {point: [0, -5.1, 0], w: 0}
