# Two materials in series with state-based PD across their interface.
#   4 x 2 plate, plane stress, nu = 0, thickness 1, dx = 0.05; E = 1 on x < 2 and
#   E = 10 on x > 2 (material.zones); PD (peridynamics.model: lps, m = 3) on
#   1.4 <= x <= 2.6, across the interface, FEM elsewhere. u = 0 on x = 0 (v = 0 at
#   the origin), traction tx = 1 on x = 4.
# Expected: at nu = 0 the two layers do not pull on each other sideways, so the
# exact field is u = x / E(x) piecewise, v = 0: u(4) = 2 + 2 / 10 = 2.2. Each PD node's
# force state takes its own node's modulus (docs/theory.md, "Material zones"), so the
# bonds that cross the interface are as stiff as the mean of their ends, and the soft
# side's last horizon stretches less than the exact field: u(4) falls short by
# 0.53 delta (1 / E1 - 1 / E2), first order in delta. Measured (2 ranks):
#   dx = 0.05    u(4) = 2.1280 (-3.27 %)   e_r 2.5e-4
#   dx = 0.025   u(4) = 2.1641 (-1.63 %)   e_r 8.0e-5
#   dx = 0.0125  u(4) = 2.1821 (-0.81 %)   e_r 2.3e-5
# and the strain three horizons from the interface within 3e-4 of each layer's
# (tests/app/test_state_based.cpp, LayeredPlate...). The e_r is not round-off: the
# interface's layer reaches the transitions' fields a little. model = fem: the same
# plate all FEM, exact to round-off.
#   fempd run inputs/plate2d_layered.yaml
#   fempd run inputs/plate2d_layered.yaml --set domain.spacing=0.025
parameters:
  contrast: 10
  model: coupled   # coupled | fem
variants:
  model:
    coupled: {}
    fem: {regions.pd: []}
domain:
  dimension: 2
  x: [0, 4]
  y: [0, 2]
  spacing: 0.05
material:
  E: 1
  nu: 0
  thickness: 1
  plane: stress
  zones:
    - {x: [2, 4], y: [0, 2], E: contrast}
regions:
  pd:
    - {x: [1.4, 2.6], y: [0, 2]}
peridynamics:
  m: 3
  model: lps
job:
  type: static
  constraints:
    - {segment: [[0, 0], [0, 2]], u: 0}
    - {point: [0, 0], v: 0}
  tractions:
    - {segment: [[4, 0], [4, 2]], tx: 1}
