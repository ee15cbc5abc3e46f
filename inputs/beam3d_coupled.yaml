# A 3D analogue of the seed's Table 1 plate (issue #12): a block on two line supports
# under two vertical forces, solved FEM only, PD only and coupled, with its reactions
# and out-of-balance error.
#   40 x 14 x 14, E = 1, nu = 1/4 (bond-based PD's in 3D), dx = 1 (41 x 15 x 15 nodes,
#   27 675 dofs); 8-node hexahedra, bond-based PD with m = 3 and moment-matched weights.
#   Supports: w = 0 along the bottom lines x = 5 and x = 35 (y in [0, 14], z = 0);
#   u = 0 at (20, 7, 0); v = 0 at (5, 7, 0) and (35, 7, 0).
#   Loads: F_z = -0.5 at the top points (10, 7, 14) and (30, 7, 14).
#   Coupled: PD box x in [14, 26], y and z in [4, 10], two horizons thick and 4 = delta
#   + dx from every surface, so that no PD family is cut by the surface (a box within
#   delta + dx/2 of it feels PD's surface effect in its sums: e_r 7.9e-2 with a box
#   2 from the surface).
#   Solver: GMRES + MueLu with the six rigid-body modes (the 3D default).
#   fempd run inputs/beam3d_coupled.yaml --set parameters.model=coupled
# Expected e_r[z] = (sum F_z + sum R_z) / |sum F_z| (tests/app/test_beam3d.cpp, at 1-3
# ranks): fem and pd within the solver's accuracy (below 1e-9); coupled -1.33e-3 with
# moment weights and -4.36e-3 with --set peridynamics.partial_volume=hhb.
# Refined (--set domain.spacing=0.5, 200 000 dofs; tests/app/test_beam3d_refinement.cpp):
# moment -2.55e-4 (5.2x smaller), hhb -2.53e-3 (1.7x: its lattice error stays); GMRES
# took 26-30 iterations at dx = 1 (1-3 ranks) and 32 at dx = 0.5 (2 ranks).
# pd_model = lps: state-based PD (LPS) at nu = 0.3, which the hexahedra take too
# (tests/app/test_beam3d_lps.cpp, at 1 and 3 ranks): coupled e_r[z] -9.065e-4 (GMRES
# 32-38 iterations, 8.3e6 nonzeros, 4 s on one rank); the midspan's bottom (20, 7, 0)
# deflects w = -0.179675, 0.18 % from FEM's -0.179999 at nu = 0.3, where nu = 1/4 gives
# -0.181991. A state-based PD row reaches two horizons, so this box (4 from the
# surface, 2 delta = 6) feels the surface through its partners' horizons.
#   fempd run inputs/beam3d_coupled.yaml --set parameters.pd_model=lps
parameters:
  model: coupled   # fem | pd | coupled
  pd_model: bond   # bond (nu = 1/4) | lps (nu = 0.3)
variants:
  model:
    fem: {regions.pd: []}
    pd: {regions.pd: all}
    coupled: {}
  pd_model:
    bond: {}
    lps: {peridynamics.model: lps, material.nu: 0.3}
domain:
  dimension: 3
  x: [0, 40]
  y: [0, 14]
  z: [0, 14]
  spacing: 1
material:
  E: 1
  nu: 0.25
regions:
  pd:
    - {x: [14, 26], y: [4, 10], z: [4, 10]}
peridynamics:
  m: 3
  partial_volume: moment
job:
  type: static
  constraints:
    - {box: {x: [5, 5], y: [0, 14], z: [0, 0]}, w: 0}
    - {box: {x: [35, 35], y: [0, 14], z: [0, 0]}, w: 0}
    - {point: [20, 7, 0], u: 0}
    - {point: [5, 7, 0], v: 0}
    - {point: [35, 7, 0], v: 0}
  loads:
    - {point: [10, 7, 14], fz: -0.5}
    - {point: [30, 7, 14], fz: -0.5}
