# Seed paper, Table 3 (and Fig. 5): a cubic piece of displacement, joined C1 to two
# linear pieces, placed (a) in the FEM-only region, (b) in the PD-only region,
# (c) across the FEM-PD coupling zone. f = K u on the bar of Table 2.
#   Bar [0, 1], dx = 0.02 (51 nodes), E = 1, A = 1; PD for x >= 0.5; delta = 0.06, m = 3.
#   The paper does not give the cubic's position; fempd places it on [x1, x2]:
#     (a) [0.10, 0.30]  - FEM only, > delta from the coupling zone around x = 0.49
#     (b) [0.70, 0.90]  - PD only, > delta from the coupling zone and the free end
#     (c) [0.40, 0.60]  - across the coupling zone (default case)
#   u(x) = s1 x                                for x < x1
#        = s1 x + (s2 - s1) (x - x1)^3 / (3 L^2)   on [x1, x2], L = x2 - x1
#        = u(x2) + s2 (x - x2)                 for x > x2
#   so u' goes from s1 to s2 (C1 at both joints), u''' = 2 (s2 - s1) / L^2.
# Expected (paper: (a) -2.51e-14, (b) -2.00e-14, (c) 6.94e-4 with its own placement):
#   (a), (b): e_r at round-off; (c): e_r clearly above it (fempd: sum_f 6.67e-6, e_r 6.67e-4).
#   fempd run inputs/bar1d_table3.yaml --set parameters.case=a     (or --case a)
parameters:
  case: c        # a | b | c, see variants
  s1: 0.009
  s2: 0.010
  x1: 0.4
  x2: 0.6
variants:
  case:
    a: {parameters.x1: 0.1, parameters.x2: 0.3}
    b: {parameters.x1: 0.7, parameters.x2: 0.9}
    c: {parameters.x1: 0.4, parameters.x2: 0.6}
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
