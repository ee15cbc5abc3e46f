# Seed paper, Section 3 and Table 1: a plate under two vertical forces, solved three
# ways - FEM only, PD only, coupled - with reactions and the out-of-balance error.
#   80 x 40, E = 1, nu = 1/3, thickness 1, plane stress, dx = dy = 1 (81 x 41 nodes).
#   Loads: F = -0.5 (vertical) at the top-edge points x = 30 and x = 50 (the paper
#   does not give their position; these load the span between the supports).
#   Supports: v = 0 at the bottom-edge points x = 10 and x = 70; u = 0 at x = 40.
#   Coupled model (the paper gives neither): PD box x in [30, 50], y in [10, 30] at
#   the centre of the plate, delta = 3 dx (m = 3), PA-HHB partial volumes.
#   fempd run inputs/plate2d_table1.yaml --set parameters.model=coupled
# Expected e_r[1] = (sum F_y + sum R_y) / |sum F_y| (paper: FEM only 2.52e-14, PD only
# 4.27e-14, coupled 6.99e-3): fem and pd at round-off, coupled of order 1e-3.
# material = nu03 (beyond the paper): nu = 0.3 with state-based PD (peridynamics.model:
# lps) and moment-matched weights, which bond-based PD cannot model (its nu is 1/3).
#   fempd run inputs/plate2d_table1.yaml --set parameters.material=nu03
# Expected: fem and pd balanced (imbalance 1e-13 and 1e-12, the direct solve's accuracy),
# coupled e_r[1] = -1.1e-4 (falling as dx^2 under
# refinement at fixed m: docs/benchmarks.md, "State-based PD"); bond-based PD coupled to
# this FEM gives 4.6e-2 (two materials).
# model = pd with --set peridynamics.surface_correction=energy: the PD plate's free edges
# corrected (docs/theory.md, "The surface correction"); with partial_volume: moment its
# deflection measure is 1.03 % from converged at dx = 1 instead of 1.96 %
# (tests/app/test_surface_correction.cpp, docs/benchmarks.md "Run time against error").
parameters:
  model: coupled   # fem | pd | coupled
  material: paper  # paper | nu03
variants:
  model:
    fem: {regions.pd: []}
    pd: {regions.pd: all}
    coupled: {}
  material:
    paper: {}
    nu03: {material.nu: 0.3, peridynamics.model: lps, peridynamics.partial_volume: moment}
domain:
  dimension: 2
  x: [0, 80]
  y: [0, 40]
  spacing: 1
material:
  E: 1
  nu: 0.3333333333333333
  thickness: 1
  plane: stress
regions:
  pd:
    - {x: [30, 50], y: [10, 30]}
peridynamics:
  m: 3
  partial_volume: hhb
job:
  type: static
  constraints:
    - {point: [10, 0], v: 0}
    - {point: [70, 0], v: 0}
    - {point: [40, 0], u: 0}
  loads:
    - {point: [30, 40], fy: -0.5}
    - {point: [50, 40], fy: -0.5}
# A direct solve (KLU2, gathered to one rank under MPI): the static e_r is as
# small as the residual at the free dofs, so an iterative tolerance would show in it.
solver:
  type: direct
  direct: KLU2
