# A YAML 'billion laughs' (9^9 scalars once expanded) inside solver.belos:
# fempd must refuse it, not expand it (tests/CMakeLists.txt, cli.alias_bomb).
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
  belos:
    a0: &a0 [x, x, x, x, x, x, x, x, x]
    a1: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]
    a2: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]
    a3: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]
    a4: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]
    a5: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]
    a6: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]
    a7: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]
    a8: &a8 [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]
