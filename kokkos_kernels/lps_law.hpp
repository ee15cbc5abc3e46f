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
// with d = 3, A = 3 K - 5 mu, B = 15 mu in 3D (K the bulk modulus), d = 2,
// A = 2 kappa - 4 mu, B = 8 mu in 2D (kappa the in-plane bulk modulus:
// E / (2 (1 - nu)) in plane stress, lambda + mu in plane strain), and d = 1, A = E,
// B = 0 in 1D. theta is exact on linear fields wherever the horizon is whole.
// At nu = 1/3 (plane stress) or 1/4 (plane strain, 3D) A = 0 and the rows are the
// bond-based ones times m_continuum / m_i (tests/kokkos_kernels/test_lps_rows.cpp,
// test_lps_rows_3d.cpp).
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

// The in-plane Poisson ratio of a 2D material: nu in plane stress, nu / (1 - nu) in plane
// strain. Plane strain at (E, nu) is plane stress at (E / (1 - nu^2), nu / (1 - nu)): the
// same kappa and mu here, the same D in the elements (fem_elements.hpp). So a 2D lattice's
// stiffness ratios, and every energy of a crack's history in units of G0, depend on this
// ratio alone (src/scene/measured_dissipation.cpp; tests/kokkos_kernels/test_lps_rows.cpp).
KOKKOS_INLINE_FUNCTION constexpr double in_plane_poisson_ratio(double nu, PlaneModel plane) {
  return plane == PlaneModel::Stress ? nu : nu / (1.0 - nu);
}

inline LpsMaterial lps_material_1d(double E) { return {E, 0.0, 1}; }

// A 3D material: t = (3 K / m) theta w r + (15 mu / m) w (e - theta r / 3), the
// LPS force state of Silling et al. (2007), collected into A and B (docs/theory.md).
inline LpsMaterial lps_material_3d(double E, double nu) {
  const double mu = E / (2.0 * (1.0 + nu)), K = E / (3.0 * (1.0 - 2.0 * nu));
  return {3.0 * K - 5.0 * mu, 15.0 * mu, 3};
}

// The material of a dim-dimensional grid (plane: 2D only).
inline LpsMaterial lps_material(int dim, double E, double nu, PlaneModel plane) {
  return dim == 1 ? lps_material_1d(E) : dim == 2 ? lps_material_2d(E, nu, plane) : lps_material_3d(E, nu);
}

// w(r) = 1 / r: with it the deviatoric bond stiffness falls as 1 / r, as the
// bond-based micromodulus does, so the moment-matched weights (moment_weights.hpp)
// that make the bond-based lattice sums continuum-exact do the same here.
KOKKOS_INLINE_FUNCTION double lps_influence(double r) { return 1.0 / r; }

// G0 / (s0^2 delta): the energy per unit crack area that breaking the bonds across
// a straight cut releases, each crossing bond at the critical stretch s0 and every
// other bond unstretched, in the continuum (docs/theory.md, "Critical stretch with
// the state-based model"): the pair term gives 3 B / (4 pi) (9 E / (4 pi) at
// nu = 1/3, the bond-based value), the dilatation term 9 A J / (2 pi^2) with
// J = int_0^1 I(z)^2 dz and I(z) = int_z^1 2 r^2 acos(z / r) dr. In 1D, 2 A / 15.
// In 3D, B / 5 (6 E / 5 at nu = 1/4, the bond-based value) + 26 A / 135: a node at
// distance t delta from the plane has theta = (3 s0 / m) 2 pi delta^4 c(t) with
// c(t) = 1/4 - t / 3 + t^4 / 12, and int_0^1 c^2 dt = 13 / 810.
inline double lps_fracture_energy_factor(const LpsMaterial& mat, int dim) {
  constexpr double pi = 3.14159265358979323846, J = 0.35377020854741;
  if (dim == 1) return 2.0 * mat.A / 15.0;
  if (dim == 3) return mat.B / 5.0 + 26.0 * mat.A / 135.0;
  return 3.0 * mat.B / (4.0 * pi) + 9.0 * mat.A * J / (2.0 * pi * pi);
}

}  // namespace fempd::pd
