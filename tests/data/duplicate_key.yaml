# material.E given twice: yaml-cpp keeps both and readers would take the first.
domain:
  dimension: 1
  x: [0, 1]
  spacing: 0.01
material:
  E: 1
  E: 200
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
