// "Moment" partial volumes: weights w_j = beta_j (a + b q_j), q_j = xi_x^2 xi_y^2 / |xi|^4,
// with a and b chosen so that the lattice sums of the bond-based micro-elastic tensor
// equal their continuum integrals over the horizon (docs/theory.md, "Balanced
// coupling"). On a square lattice the fourth-order tensor sum_j w_j xi (x) xi (x) xi (x) xi / |xi|^3
// has two independent entries; in units of dx (cell area 1)
//   S_xxxx = sum_j w_j xi_x^4 / |xi|^3        = pi m^3 / 4
//   S_xxyy = sum_j w_j xi_x^2 xi_y^2 / |xi|^3 = pi m^3 / 12.
// With both matched the discrete PD operator equals the continuum one on every
// quadratic field (exact elastic force in the bulk). In 1D the one condition
// sum_j w_j |xi| = m^2 gives w = a beta (a = 1 for PA-HHB at integer m).
// In 3D (cell volume 1) the cubic lattice's tensor also has two entries; with
// q_j = (xi_x^2 xi_y^2 + xi_y^2 xi_z^2 + xi_z^2 xi_x^2) / |xi|^4, the cubic invariant,
// they are matched to the sphere's integrals
//   S_xxxx = int xi_x^4 / |xi|^3 dV        = (m^4 / 4)(4 pi / 5)  = pi m^4 / 5
//   S_xxyy = int xi_x^2 xi_y^2 / |xi|^3 dV = (m^4 / 4)(4 pi / 15) = pi m^4 / 15.
#pragma once

#include <vector>

namespace fempd::pd {

struct Offset {
  int di, dj;
  double beta;  // base rule's factor
  int dk = 0;   // 3D only
};

// Rescales the offsets' beta in place; throws KernelError (kernel_error.hpp) when the
// system is singular or a weight comes out non-positive.
void apply_moment_weights(int dim, double m, std::vector<Offset>& offsets);

}  // namespace fempd::pd
