# Patch tests on a coupled cube (issue #12): imposed linear and quadratic fields in 3D.
#   cube [0, 2]^3, dx = 0.125 (17^3 = 4913 nodes), E = 1, nu = 1/4 (bond-based PD's
#   in 3D); PD cube [0.5, 1.5]^3 (729 nodes); delta = 2 dx (m = 2), moment-matched
#   weights on PA-HHB; 8-node hexahedra elsewhere.
#   field = linear:    u = a (x + 0.5 y - 0.2 z), v = a (0.3 x - y + 0.4 z),
#                      w = a (0.1 x + 0.2 y + 0.7 z)
#   field = quadratic: u = a x^2, v = a x y, w = a y z
#   model = coupled | fem | pd (no PD region | PD everywhere)
#   fempd run inputs/cube3d_patch.yaml --set parameters.field=quadratic
# Expected (tests/app/test_cube3d.cpp checks them at 1-4 ranks):
#   linear - no force (round-off) at every node farther than the horizon from the
#   surface, FEM and PD alike; e_r about 1e-16 (the coupling is balanced for linear
#   fields).
#   quadratic - every node farther than the horizon from the surface carries the exact
#   nodal force -dx^3 (mu lap u + (lambda + mu) grad div u) = -dx^3 a (3.2, 0.8, 0)
#   (lambda = mu = E / 2.5), FEM and PD alike, and e_r about 1e-15.
#   --set peridynamics.partial_volume=hhb: the PD nodes miss the quadratic field's force
#   by the rule's lattice error (11 % at m = 2) and the coupled cube is out of balance
#   (e_r about 1e-2 in x).
parameters:
  field: linear    # linear | quadratic
  model: coupled   # coupled | fem | pd
  a: 1.0e-3
variants:
  field:
    linear:
      job.displacement.u: "a * (x + 0.5 * y - 0.2 * z)"
      job.displacement.v: "a * (0.3 * x - y + 0.4 * z)"
      job.displacement.w: "a * (0.1 * x + 0.2 * y + 0.7 * z)"
    quadratic: {job.displacement.u: "a * x^2", job.displacement.v: "a * x * y", job.displacement.w: "a * y * z"}
  model:
    coupled: {}
    fem: {regions.pd: []}
    pd: {regions.pd: all}
domain:
  dimension: 3
  x: [0, 2]
  y: [0, 2]
  z: [0, 2]
  spacing: 0.125
material:
  E: 1
  nu: 0.25
regions:
  pd:
    - {x: [0.5, 1.5], y: [0.5, 1.5], z: [0.5, 1.5]}
peridynamics:
  m: 2
  partial_volume: moment
job:
  type: imposed_displacement
  displacement:
    u: "0"
    v: "0"
    w: "0"
