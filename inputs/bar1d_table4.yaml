# Seed paper, Table 4 and Fig. 7: case (c) of Table 3 (the cubic across the coupling
# zone) under horizon refinement at fixed m = 3: delta = 0.06, 0.03, 0.015, 0.0075
# (dx = delta / 3 = 0.02, 0.01, 0.005, 0.0025; 51 to 401 nodes). The cubic stays on
# [0.4, 0.6] and the PD region on x >= 0.5 (see inputs/bar1d_table3.yaml for u).
#   fempd run inputs/bar1d_table4.yaml --set parameters.horizon=0.03
# Expected: e_r falls as delta^2, a ratio of 4 per halving (paper: 6.94e-4, 1.73e-4,
# 4.34e-5, 1.08e-5 with its own cubic; fempd: 6.67e-4, 1.67e-4, 4.17e-5, 1.04e-5).
parameters:
  horizon: 0.06   # 0.06 | 0.03 | 0.015 | 0.0075, see variants
  s1: 0.009
  s2: 0.010
  x1: 0.4
  x2: 0.6
variants:
  horizon:
    "0.06": {domain.spacing: 0.02}
    "0.03": {domain.spacing: 0.01}
    "0.015": {domain.spacing: 0.005}
    "0.0075": {domain.spacing: 0.0025}
domain:
  dimension: 1
  x: [0, 1]
  spacing: 0.02
material:
  E: 1
  area: 1
regions:
  pd:
    - x: [0.5, 1.0]
peridynamics:
  m: 3
  partial_volume: hhb   # the seed's tables (in 1D at integer m the default, moment, equals it)
job:
  type: imposed_displacement
  displacement:
    u: >-
      x < x1 ? s1 * x :
      (x <= x2 ? s1 * x + (s2 - s1) * (x - x1)^3 / (3 * (x2 - x1)^2)
               : s1 * x2 + (s2 - s1) * (x2 - x1) / 3 + s2 * (x - x2))
