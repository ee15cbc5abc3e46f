# Seed paper (Zaccariotto et al.), Table 2: imposed u(x) = a0 x^gamma on the
# coupled 1D bar of Section 4; f = K u; out-of-balance error and transition forces.
#   Bar [0, 1], 51 nodes (dx = 0.02), E = 1, A = 1, conventional units.
#   PD for x >= 0.5 (node 25 is the first PD node), FEM below; delta = 0.06, m = 3,
#   c = 2 E / (A delta^2) = 555.555..., partial volumes PA-HHB (shared/CONVENTIONS.md).
# Expected (paper; fempd prints the same digits), choose gamma with
#   fempd run inputs/bar1d_table2.yaml --set parameters.gamma=3
#   gamma | sum_f     | e_r       | FEM force | PD flux
#   1     | ~1e-16    | ~1e-14    | 0.010000  | 0.010000
#   2     | ~1e-16    | ~1e-14    | 0.009800  | 0.009800  (paper prints -0.009800: sign slip)
#   3     | 8.00e-6   | 2.95e-4   | 0.007204  | 0.007212
#   4     | 1.57e-5   | 4.57e-4   | 0.0047079 | 0.0047236
parameters:
  gamma: 3
  a0: 0.01
domain:
  dimension: 1
  x: [0, 1]
  nodes: 51
material:
  E: 1
  area: 1
regions:
  pd:
    - x: [0.5, 1.0]
peridynamics:
  m: 3
  partial_volume: hhb
job:
  type: imposed_displacement
  displacement:
    u: a0 * x^gamma
