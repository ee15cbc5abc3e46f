# A centre crack in a plate under uniaxial tension, the crack inside a PD region and
# the plate around it finite elements (docs/cracks.md).
#   20 x 20.1 plate, E = 1, nu = 1/3, thickness 1, plane stress, dx = 0.1. The node
#   rows sit at y = +-0.05, +-0.15, ...: the crack line y = 0 runs between two rows.
#   Crack: 2a = 2 along y = 0 (a / half-width = 0.1). Traction sigma = 1 (tension)
#   on the top and bottom edges; three point supports take no load (the tractions
#   balance) and remove the rigid-body motions.
#   Coupled model: PD box x in [-1.5, 1.5], y in [-0.55, 0.55] around the crack,
#   m = 3 (delta = 0.3), moment-matched partial volumes; model=pd makes it all PD.
#   fempd run inputs/plate2d_precrack.yaml
# Expected: crack opening at the centre v(0, 0.05) - v(0, -0.05) near Westergaard's
# 4 sigma a / E = 4 (4.022 with Tada's finite-width factor at a / b = 0.1); fempd gives
# 4.282 coupled and 4.279 PD-only at this dx (+6.5 %, falling about 2x per halving of
# dx: docs/cracks.md). 1052 bonds broken ((PD node, member) pairs), damage 0.414 on
# both crack faces (summary.json model.cracks); the static imbalance is the coupling's.
parameters:
  model: coupled   # coupled | pd
variants:
  model:
    pd: {regions.pd: all}
    coupled: {}
domain:
  dimension: 2
  x: [-10, 10]
  y: [-10.05, 10.05]
  spacing: 0.1
material:
  E: 1
  nu: 0.3333333333333333
  thickness: 1
  plane: stress
regions:
  pd:
    - {x: [-1.5, 1.5], y: [-0.55, 0.55]}
peridynamics:
  m: 3
cracks:
  - segment: [[-1, 0], [1, 0]]
job:
  type: static
  constraints:
    - {point: [-10, -10.05], u: 0, v: 0}
    - {point: [10, -10.05], v: 0}
  tractions:
    - {segment: [[-10, 10.05], [10, 10.05]], ty: 1}
    - {segment: [[-10, -10.05], [10, -10.05]], ty: -1}
