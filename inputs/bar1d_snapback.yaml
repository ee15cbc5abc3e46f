# Snap-back: a chain of softening bonds with one weak link, pulled by its end under
# dissipation control (fracture.softening.control; docs/fracture.md, "Dissipation
# control"). A checkable case for the coupled model's crack growth solver: with m = 1
# every node has two bonds, so the bar is 20 springs in series, and the whole curve
# is known in closed form.
#   Bar [0, 1], dx = 0.05 (N = 20 bonds), all PD, m = 1 (each bond a spring of
#   stiffness E A / dx: the moment-matched weights reproduce E), E = 1, A = 1.
#   The link x in [0.5, 0.55] has E = 0.9 (material.zones), beta = 0.9.
#   s0 = 0.01, softening ratio k = 3: s_peak = s0 / sqrt(3) = 0.0057735,
#   s_final = 3 s_peak = 0.0173205, linear branch.
#   u = 0 at x = 0; u = 0.01 lambda at x = 1 (the grip).
# Expected (tests/app/test_dissipation_control.cpp checks each):
# - elastic up to the link's peak: F = beta E A s_peak = 0.00519615 at the grip
#   displacement dx s_peak ((N - 1) beta + 1) = 0.00522502 (lambda = 0.522502);
# - past it the link softens and the other 19 springs unload: with the link's stretch
#   s on its branch, F = beta E A s_peak (s_final - s) / (s_final - s_peak) and the grip
#   at dx ((N - 1) F / (E A) + s). The grip displacement falls as F falls (snap-back:
#   (N - 1) beta s_peak > s_final - s_peak), to dx s_final = 0.000866 at F = 0;
# - each step dissipates `dissipation` (2.25e-8) exactly: the link's work of
#   separation, 1/2 beta E A dx s0^2 = 2.25e-6, in 100 steps; the run stops at
#   complete failure (F below fracture.failure_fraction = 0.05 of the peak) after 96.
# With `control: load` the same bar takes load steps: no state past the peak has a
# grip displacement above the peak's, so the step past it ends the run at complete
# failure (the link breaks in rounds at a fixed load), with the curve's tail unknown.
parameters:
  control: dissipation   # dissipation | load
variants:
  control:
    dissipation: {fracture.softening.control: {dissipation: 2.25e-8}}
    load: {}
domain:
  dimension: 1
  x: [0, 1]
  spacing: 0.05
material:
  E: 1
  area: 1
  zones:
    - {x: [0.5, 0.55], E: 0.9}
regions:
  pd: all
peridynamics:
  m: 1
fracture:
  critical_stretch: 0.01
  load_steps: 20
  softening: {ratio: 3}
job:
  type: static
  constraints:
    - point: [0]
      u: 0
    - point: [1]
      u: 0.01
solver:
  type: direct
