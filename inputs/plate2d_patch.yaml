# Patch tests on a coupled plate: imposed linear and quadratic displacement fields.
#   20 x 10 plate, dx = 0.5 (41 x 21 nodes), E = 1, nu = 1/3, thickness 1, plane
#   stress; PD box x in [7, 13], y in [3, 7]; delta = 3 dx (m = 3), PA-HHB.
#   field = linear:    u = 1e-3 (x + 0.5 y),  v = 1e-3 (0.3 x - y)
#   field = quadratic: u = 1e-3 x^2,          v = 1e-3 x y
#   fempd run inputs/plate2d_patch.yaml --set parameters.field=quadratic
# Expected: linear - zero internal force (round-off) at every node farther than the
# horizon from the outer edge, FEM and PD alike, and e_r at round-off (the coupling
# is balanced for linear fields). Quadratic - FEM nodes away from the edge carry the
# exact nodal force -t dx^2 div(sigma); PD nodes miss it by the lattice error of the
# partial-volume rule (docs/partial_volumes.md), and the coupling is out of balance.
parameters:
  field: linear    # linear | quadratic
  a: 1.0e-3
variants:
  field:
    linear: {job.displacement.u: "a * (x + 0.5 * y)", job.displacement.v: "a * (0.3 * x - y)"}
    quadratic: {job.displacement.u: "a * x^2", job.displacement.v: "a * x * y"}
domain:
  dimension: 2
  x: [0, 20]
  y: [0, 10]
  spacing: 0.5
material:
  E: 1
  nu: 0.3333333333333333
  thickness: 1
  plane: stress
regions:
  pd:
    - {x: [7, 13], y: [3, 7]}
peridynamics:
  m: 3
  partial_volume: hhb   # --set peridynamics.partial_volume=moment: the quadratic field balances too
job:
  type: imposed_displacement
  displacement:
    u: "0"
    v: "0"
