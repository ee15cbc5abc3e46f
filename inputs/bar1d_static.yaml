# The README's default scene: a FEM | PD | FEM bar under an end load (static).
#   Bar [0, 1], 101 nodes (dx = 0.01), E = 1, A = 1, conventional units.
#   PD in the middle, x in [0.4, 0.6]; delta = 3 dx = 0.03 (m = 3), PA-HHB.
#   u = 0 at x = 0, axial load F = 1 at x = 1.
# Expected: the uniform-strain solution u(x) = F x / (E A) (u(1) = 1) in FEM and PD
# alike, reaction R = -1 at x = 0, e_r at round-off (the field is linear, so the
# coupling is balanced), FEM force = PD flux = 1 at both transitions.
domain:
  dimension: 1
  x: [0, 1]
  spacing: 0.01
material:
  E: 1
  area: 1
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
  type: iterative
  method: GMRES
  preconditioner: RILUK
  tolerance: 1.0e-12
