# A variant value with '/' and '..': the default output folder must stay in out/.
parameters:
  where: ../escape
variants:
  where:
    ../escape: {}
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
