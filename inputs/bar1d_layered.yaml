# A two-material bar: a stiffness contrast of 1e6 across x = 0.5, inside the PD region.
#   Bar [0, 1], dx = 0.01, A = 1; E = 1 on [0, 0.5], E = 1e6 on [0.5, 1] (material.zones).
#   PD on [0.4, 0.6] (straddling the interface), m = 3, PA-HHB; FEM elsewhere.
#   u = 0 at x = 0, axial load F = 1 at x = 1.
# Expected: the series-spring solution u(x) = x for x <= 0.5 and
# u(x) = 0.5 + (x - 0.5) / 1e6 beyond, so u(1) = 0.5000005; reaction -1, e_r at
# round-off: bonds across the interface take the series mean of the two moduli,
# under which every bond of the uniform-stress state carries the same force
# (docs/theory.md, "Material zones"). Round-off, not coupling error, is what is left:
# the stiff half carries F through differences of u of 1e-8 stored to eps |u|, so
# e_r and u / u(1) are off by ~4e-8, the floor the run prints (docs/stability.md).
parameters:
  contrast: 1e6
domain:
  dimension: 1
  x: [0, 1]
  spacing: 0.01
material:
  E: 1
  area: 1
  zones:
    - x: [0.5, 1]
      E: contrast
regions:
  pd:
    - x: [0.4, 0.6]
peridynamics:
  m: 3
job:
  type: static
  constraints:
    - point: [0.0]
      u: 0
  loads:
    - point: [1.0]
      fx: 1
solver:
  type: direct
