// Linearized bond-based PMB law: the stiffness block one bond contributes.
//
// Pairwise force on node i from node j (seed Eq. 3, small deformation):
//   f_ij = c * beta * V_i V_j / |xi| * (e . (u_j - u_i)) e,   e = xi / |xi|.
// The equilibrium row of PD node i holds sum_j k_ij (e (x) e) (u_i - u_j), with
// k_ij = c beta V_i V_j / |xi|: positive diagonal block, negative off-diagonal.
// Micromoduli from E (docs/theory.md, "Peridynamics"):
//   1D:            c = 2 E / (A delta^2)
//   plane stress:  c = 9 E / (pi t delta^3)      (nu = 1/3 implied)
//   plane strain:  c = 48 E / (5 pi t delta^3)   (nu = 1/4 implied)
//   3D:            c = 12 E / (pi delta^4)       (nu = 1/4 implied)
#pragma once

#include "kokkos_types.hpp"

namespace fempd::pd {

enum class PlaneModel : int { Stress = 0, Strain = 1 };

inline double micromodulus_1d(double E, double area, double delta) {
  return 2.0 * E / (area * delta * delta);
}

inline double micromodulus_2d(double E, double thickness, double delta, PlaneModel plane) {
  const double pi = 3.14159265358979323846;
  const double d3 = delta * delta * delta;
  return plane == PlaneModel::Stress ? 9.0 * E / (pi * thickness * d3)
                                     : 48.0 * E / (5.0 * pi * thickness * d3);
}

// c = 18 kappa / (pi delta^4) with kappa = E / (3 (1 - 2 nu)) at nu = 1/4
// (docs/theory.md, "Peridynamics").
inline double micromodulus_3d(double E, double delta) {
  const double pi = 3.14159265358979323846;
  return 12.0 * E / (pi * delta * delta * delta * delta);
}

// Scalar bond stiffness k_ij = c beta V_i V_j / r.
KOKKOS_INLINE_FUNCTION double bond_stiffness(double c, double beta, double Vi, double Vj,
                                             double r) {
  return c * beta * Vi * Vj / r;
}

// Block k (e (x) e) of a bond with relative position (xi_x, xi_y, xi_z); dim 1, 2
// or 3 (xi_z read in 3D only).
KOKKOS_INLINE_FUNCTION void bond_block(int dim, double k, double xi_x, double xi_y,
                                       double r, double block[kMaxDim][kMaxDim], double xi_z = 0.0) {
  const double e[3] = {xi_x / r, dim >= 2 ? xi_y / r : 0.0, dim == 3 ? xi_z / r : 0.0};
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b) block[a][b] = k * e[a] * e[b];
}

}  // namespace fempd::pd
