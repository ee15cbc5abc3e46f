# Crack growth: a centre-cracked plate pulled apart by its top and bottom edges
# (displacement control), the crack's path PD and the rest finite elements
# (docs/fracture.md).
#   10 x 10.1 plate, E = 1, nu = 1/3, thickness 1, plane stress, dx = 0.1; node rows
#   at y = +-0.05, +-0.15, ... so the crack line y = 0 runs between two rows.
#   Pre-crack 2a = 4 along y = 0 (a / W = 0.2, W the full width). PD band
#   y in [-0.55, 0.55] across the width, m = 3 (delta = 0.3), moment-matched weights;
#   fracture energy G0 = 1e-3, so s0 = sqrt(4 pi G0 / (9 E delta)) = 0.0682.
#   Top edge v = lambda 0.3, bottom edge v = 0, over 60 load steps; u = 0 at the
#   bottom edge's centre.
#   fempd run inputs/plate2d_fracture.yaml
# pd_model = lps: state-based PD (peridynamics.model: lps) at nu = 0.2, which
# bond-based PD cannot model; s0 from G0 by kokkos_kernels/lps_law.hpp (0.0676).
#   fempd run inputs/plate2d_fracture.yaml --set parameters.pd_model=lps
# Expected (LEFM, Feddersen's finite-width factor): the crack starts to grow at the
# nominal stress sigma_c = sqrt(E G0 / (pi a sec(pi a / W))) = 0.01135, i.e. the
# reaction on the top edge peaks near sigma_c W = 0.1135; then the crack runs to
# both edges and the reaction falls to zero (complete failure). Figures measured by
# fempd: docs/fracture.md.
# model = grow: PD only around the pre-crack, two horizons past its tips
# (x in [-2.6, 2.6]), growing where the finite elements strain past 0.5 s0
# (fracture.grow_pd, docs/fracture.md, "A PD region that grows"). Measured: peak
# 0.130373 (the band's 0.130358), the same bonds broken through the peak, 636 PD nodes
# growing to 1712 as the crack runs out (the band has 1212).
#   fempd run inputs/plate2d_fracture.yaml --set parameters.model=grow
# model = coarse: the coupled model with 4 x 4 cells one bilinear element wherever
# they are more than a row's reach from the band and the grips
# (regions.fem_coarsening, docs/theory.md, "Coarse finite elements"): 6696 of 20604
# dofs solved. Measured (2 ranks): peak 0.130458 (the fine coupled model's 0.130358),
# the same 5788 bonds broken, 1.99 s against 3.67 s (PD everywhere: 6.17 s; medians
# of 3, benchmarks/run_fracture_cost.sh, docs/fracture.md).
#   fempd run inputs/plate2d_fracture.yaml --set parameters.model=coarse
# s0 = growth: s0 calibrated for a growing crack (fracture.dissipation_ratio: measured,
# the energy per unit area a growing crack of these bonds dissipates over G0, measured on
# inputs/strip2d_stable_crack.yaml: 1.45 for bond-based PD at m = 3, 1.37 for the
# state-based model at nu = 0.2; docs/fracture.md, "Calibrating s0 for growth").
# Measured (coupled, 120 load steps, 2 ranks): peak 0.947 of LEFM at dx = 0.1, 0.960 at
# dx = 0.05, 0.995 at 0.025 (the classical s0: 1.149, 1.162), the error falling with
# each refinement; state-based, 0.925 at dx = 0.1 and 0.960 at 0.05.
#   fempd run inputs/plate2d_fracture.yaml --set parameters.s0=growth
parameters:
  model: coupled   # coupled | pd | grow | coarse
  pd_model: bond   # bond (nu = 1/3) | lps (nu = 0.2)
  s0: classical    # classical | growth (R measured for the lattice: 1.45 bond, 1.37 lps)
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
    grow: {regions.pd: [{x: [-2.6, 2.6], y: [-0.55, 0.55]}], fracture.grow_pd: {strain: 0.5, margin: 2}}
    coarse: {regions.fem_coarsening: 4}
  pd_model:
    bond: {}
    lps: {peridynamics.model: lps, material.nu: 0.2}
  s0:
    classical: {}
    growth: {fracture.dissipation_ratio: measured}
domain:
  dimension: 2
  x: [-5, 5]
  y: [-5.05, 5.05]
  spacing: 0.1
material:
  E: 1
  nu: 0.3333333333333333
  thickness: 1
  plane: stress
regions:
  pd:
    - {x: [-5, 5], y: [-0.55, 0.55]}
peridynamics:
  m: 3
cracks:
  - segment: [[-2, 0], [2, 0]]
fracture:
  fracture_energy: 1.0e-3
  load_steps: 60
job:
  type: static
  constraints:
    - {segment: [[-5, 5.05], [5, 5.05]], v: 0.3}
    - {segment: [[-5, -5.05], [5, -5.05]], v: 0}
    - {point: [0, -5.05], u: 0}
