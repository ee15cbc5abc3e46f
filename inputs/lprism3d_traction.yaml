# A body with a cut-out in 3D (domain.cutouts): an L-shaped prism in uniaxial stress.
#   The block [0, 2.5] x [0, 1.25] x [0, 2.5] less x in [1.25, 2.5], z in [1.25, 2.5]
#   (an L in x-z, through y), dx = 0.125 (21 x 11 x 21 nodes, 1 100 of them removed),
#   E = 2; 8-node hexahedra.
#   On rollers at z = 0 (w = 0; u = v = 0 at (0, 0, 0), v = 0 at (2.5, 0, 0)), pulled
#   by tz = 0.3 on both of its top faces: z = 2.5 (x in [0, 1.25]) and the step
#   z = 1.25 (x in [1.25, 2.5]). Its faces normal to x and y, the cut-out's wall
#   included, are free, so the exact solution is uniaxial stress:
#   u = (-nu x, -nu y, z) sigma / E.
#   Coupled: PD in an L of two boxes, x in [0.5, 2] at z in [0.5, 0.75] and z in
#   [0.75, 2] at x in [0.5, 0.75] (y in [0.5, 0.75]), two horizons (m = 2) from every
#   face, so that no PD node's horizon, nor its partners', meets a surface.
#   fempd run inputs/lprism3d_traction.yaml
#   fempd run inputs/lprism3d_traction.yaml --set parameters.pd_model=lps
# Expected (tests/app/test_cutouts_3d.cpp, at 1-4 ranks): u as above at every node of
# the body to the solver's accuracy (below 1e-9 of w at the top), FEM (model = fem),
# coupled bond-based (nu = 1/4) and coupled state-based (pd_model = lps, nu = 0.3);
# the reactions at z = 0 sum to -0.9375 (sigma times the top faces' 3.125); 3000
# elements (FEM) less the 88 all-PD cells (coupled).
parameters:
  model: coupled   # fem | coupled
  pd_model: bond   # bond (nu = 1/4) | lps (nu = 0.3)
variants:
  model:
    fem: {regions.pd: []}
    coupled: {}
  pd_model:
    bond: {}
    lps: {peridynamics.model: lps, material.nu: 0.3}
domain:
  dimension: 3
  x: [0, 2.5]
  y: [0, 1.25]
  z: [0, 2.5]
  spacing: 0.125
  cutouts:
    - {x: [1.25, 2.5], y: [0, 1.25], z: [1.25, 2.5]}
material:
  E: 2
  nu: 0.25
regions:
  pd:
    - {x: [0.5, 2], y: [0.5, 0.75], z: [0.5, 0.75]}
    - {x: [0.5, 0.75], y: [0.5, 0.75], z: [0.75, 2]}
peridynamics:
  m: 2
job:
  type: static
  constraints:
    - {box: {x: [0, 2.5], y: [0, 1.25], z: [0, 0]}, w: 0}
    - {point: [0, 0, 0], u: 0, v: 0}
    - {point: [2.5, 0, 0], v: 0}
  tractions:
    - {box: {x: [0, 1.25], y: [0, 1.25], z: [2.5, 2.5]}, tz: 0.3}
    - {box: {x: [1.25, 2.5], y: [0, 1.25], z: [1.25, 1.25]}, tz: 0.3}
