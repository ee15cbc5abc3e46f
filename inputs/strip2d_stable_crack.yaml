# Stable crack growth: an edge crack along the middle of a long strip whose grips
# open less and less along its length (a tapered pure-shear test), displacement
# control, the crack's path PD and the arms finite elements (docs/fracture.md,
# "Stable growth").
#   10 x 2.1 strip, E = 1, nu = 1/3, thickness 1, plane stress, dx = 0.1; node rows
#   at y = +-0.05, ... so the crack line y = 0 runs between two rows. Pre-crack
#   from the left edge to x = 2 along y = 0. PD band y in [-0.65, 0.65], m = 3
#   (delta = 0.3), moment-matched weights; G0 = 1e-3 (s0 = 0.0682).
#   Top edge u = 0, v = +g(x); bottom edge u = 0, v = -g(x); g = lambda 0.1 (1 - x / 10),
#   lambda = k / 100, k = 1 .. 100.
#   fempd run inputs/strip2d_stable_crack.yaml
#   finer: --set domain.spacing=0.05 --set 'domain.y=[-1.025, 1.025]' and the two grip
#   segments at y = +-1.025 (docs/fracture.md gives the figures down to dx = 0.025)
# Why stable: far from the ends a strip held by fixed grips releases G = W0 H per
# unit crack advance, W0 = E eps^2 / (2 (1 - nu^2)) the energy density ahead of the
# tip (eps = 2 g / H, H = 2.1): G = 1.07 g(x_tip)^2 here. It falls as the tip moves
# on to where the grips open less, so at each load factor the crack stops where G
# equals its resistance. The stress along the crack, sigma_xx - sigma_yy < 0 ahead
# of the tip, keeps the path straight (a double cantilever beam's bending does not:
# its crack kinks).
# Expected (measured by fempd, docs/fracture.md): growth starts at lambda = 0.38
# (G = 0.99 G0); the crack stays on y = 0 and reaches x = 6.2 at lambda = 1 (where
# G = 1.55 G0) without a load step that breaks more than 1 % of the bonds; the
# potential energy falls in every breaking round (history.csv energy_rise < 0); the
# dissipated energy is 1.58 G0 times the new crack area (1.45 and 1.48 at dx = 0.05
# and 0.025: a lattice of brittle bonds releases more than their stored energy each time
# one snaps).
# pd_model = lps: state-based PD at nu = 0.2 (s0 = 0.0676 from G0, kokkos_kernels/
# lps_law.hpp), G = 2 E g^2 / (H (1 - nu^2)) = 0.99 g^2.
#   fempd run inputs/strip2d_stable_crack.yaml --set parameters.pd_model=lps
# Expected (docs/fracture.md, "State-based fracture"): growth starts at lambda = 0.38
# (G = 0.92 G0), straight, to x = 6.4 at lambda = 1 (G = 1.29 G0); no step breaks more
# than 1 % of the bonds; dissipated 1.39 G0 times the new crack area.
# s0 = growth: s0 / sqrt(R), R measured for the lattice (fracture.dissipation_ratio:
# measured; 1.45 bond-based, 1.37 state-based at nu = 0.2; docs/fracture.md,
# "Calibrating s0 for growth"): the dissipated energy is then G0 per unit of new crack
# to within 10 % (1.08 at dx = 0.1, 0.99 at dx = 0.05), and the tip reaches x = 7.0.
#   fempd run inputs/strip2d_stable_crack.yaml --set parameters.s0=growth
parameters:
  model: coupled   # coupled | pd
  pd_model: bond   # bond (nu = 1/3) | lps (nu = 0.2)
  s0: classical    # classical | growth (R measured for the lattice: 1.45 bond, 1.37 lps)
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
  pd_model:
    bond: {}
    lps: {peridynamics.model: lps, material.nu: 0.2}
  s0:
    classical: {}
    growth: {fracture.dissipation_ratio: measured}
domain:
  dimension: 2
  x: [0, 10]
  y: [-1.05, 1.05]
  spacing: 0.1
material:
  E: 1
  nu: 0.3333333333333333
  thickness: 1
  plane: stress
regions:
  pd:
    - {x: [0, 10], y: [-0.65, 0.65]}
peridynamics:
  m: 3
cracks:
  - segment: [[-1, 0], [2, 0]]
fracture:
  fracture_energy: 1.0e-3
  load_steps: 100
job:
  type: static
  constraints:
    - {segment: [[0, 1.05], [10, 1.05]], u: 0, v: "0.1 * (1 - x / 10)"}
    - {segment: [[0, -1.05], [10, -1.05]], u: 0, v: "-0.1 * (1 - x / 10)"}
