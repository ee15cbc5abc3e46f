// Linearised ordinary state-based PD (LPS, Silling et al. 2007; in 2D after Le,
// Silling and Bobaru, IJNME 2014): any Poisson ratio. Derivation: docs/theory.md,
// "State-based peridynamics (LPS)".
//
// With the influence function w(r) = 1 / r (any constant factor cancels between m
// and t), partial volumes beta and V_j = V:
//   weighted volume  m_i     = sum_j w beta V r^2
//   dilatation       theta_i = (d / m_i) sum_j w beta V r e_ij,  e_ij = n_ij . (u_j - u_i)
//   scalar force     t_ij    = (A / m_i) w r theta_i + (B / m_i) w e_ij
//   force density    F_i     = sum_j beta V (t_ij + t_ji) n_ij
// with d = 2, A = 2 kappa - 4 mu, B = 8 mu in 2D (kappa the in-plane bulk modulus:
// E / (2 (1 - nu)) in plane stress, lambda + mu in plane strain), and d = 1, A = E,
// B = 0 in 1D. theta is exact on linear fields wherever the horizon is whole.
// At nu = 1/3 (plane stress) or 1/4 (plane strain) A = 0 and the rows are the
// bond-based ones times m_continuum / m_i (tests/kokkos_kernels/test_lps_rows.cpp).
#pragma once

#include "bond_law.hpp"

namespace fempd::pd {

struct LpsMaterial {
  double A = 0.0, B = 0.0;  // dilatation and deviatoric constants (above)
  int theta_factor = 2;     // d: the dimension of the dilatation's normalisation
};

// A 2D material: the in-plane bulk modulus of plane stress or plane strain.
inline LpsMaterial lps_material_2d(double E, double nu, PlaneModel plane) {
  const double mu = E / (2.0 * (1.0 + nu));
  const double kappa = plane == PlaneModel::Stress ? E / (2.0 * (1.0 - nu))
                                                   : E / (2.0 * (1.0 + nu) * (1.0 - 2.0 * nu));
  return {2.0 * kappa - 4.0 * mu, 8.0 * mu, 2};
}

inline LpsMaterial lps_material_1d(double E) { return {E, 0.0, 1}; }

// w(r) = 1 / r: with it the deviatoric bond stiffness falls as 1 / r, as the
// bond-based micromodulus does, so the moment-matched weights (moment_weights.hpp)
// that make the bond-based lattice sums continuum-exact do the same here.
KOKKOS_INLINE_FUNCTION double lps_influence(double r) { return 1.0 / r; }

}  // namespace fempd::pd
