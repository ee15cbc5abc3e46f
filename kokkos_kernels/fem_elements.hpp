// Element stiffness matrices on a uniform grid.
//
// All elements of a uniform grid with one material are identical, so a single
// element matrix is computed once (host) and read by the assembly kernel.
// Local node order is tensor order: node b = bx + 2 by at offset (bx, by) from the
// element's lower-left node; dof index 2 b + component in 2D, b in 1D.
//   1D bar:  K = (E A / dx) [[1, -1], [-1, 1]]
//   2D Q4:   K = t * sum_gauss B^T D B det(J), 2x2 Gauss, plane stress or strain.
#pragma once

#include "bond_law.hpp"
#include "kokkos_types.hpp"

namespace fempd::fem {

inline constexpr int kMaxElementDofs = 8;
// Elements are bars and Q4s (1D, 2D): the element rows' blocks are at most 2 x 2,
// whatever kMaxDim allows the bonds (kokkos_types.hpp).
inline constexpr int kMaxElementDim = 2;

struct ElementMatrix {
  int ndofs = 0;  // 2 (bar) or 8 (Q4)
  double k[kMaxElementDofs][kMaxElementDofs] = {};
};

inline ElementMatrix bar_element(double E, double area, double dx) {
  ElementMatrix K;
  K.ndofs = 2;
  const double a = E * area / dx;
  K.k[0][0] = a;  K.k[0][1] = -a;
  K.k[1][0] = -a; K.k[1][1] = a;
  return K;
}

// Constitutive matrix D (Voigt: xx, yy, xy with engineering shear).
inline void plane_elasticity(double E, double nu, pd::PlaneModel plane, double D[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) D[i][j] = 0.0;
  if (plane == pd::PlaneModel::Stress) {
    const double f = E / (1.0 - nu * nu);
    D[0][0] = D[1][1] = f;
    D[0][1] = D[1][0] = f * nu;
    D[2][2] = f * 0.5 * (1.0 - nu);
  } else {
    const double f = E / ((1.0 + nu) * (1.0 - 2.0 * nu));
    D[0][0] = D[1][1] = f * (1.0 - nu);
    D[0][1] = D[1][0] = f * nu;
    D[2][2] = f * 0.5 * (1.0 - 2.0 * nu);
  }
}

// Square bilinear quadrilateral of side h, thickness t, full 2x2 Gauss.
inline ElementMatrix quad4_element(double E, double nu, double t, double h,
                                   pd::PlaneModel plane) {
  ElementMatrix K;
  K.ndofs = 8;
  double D[3][3];
  plane_elasticity(E, nu, plane, D);
  const double g = 1.0 / 1.7320508075688772;  // 1/sqrt(3)
  const double gauss[2] = {-g, g};
  const double sgn[2] = {-1.0, 1.0};  // reference coordinate of local node bx or by
  const double detJ = 0.25 * h * h;
  for (double xi : gauss) {
    for (double eta : gauss) {
      double B[3][8] = {};
      for (int b = 0; b < 4; ++b) {
        const double sx = sgn[b % 2], sy = sgn[b / 2];
        // N_b = (1 + sx xi)(1 + sy eta) / 4, d/dx = (2/h) d/dxi.
        const double dNdx = 0.25 * sx * (1.0 + sy * eta) * (2.0 / h);
        const double dNdy = 0.25 * sy * (1.0 + sx * xi) * (2.0 / h);
        B[0][2 * b] = dNdx;
        B[1][2 * b + 1] = dNdy;
        B[2][2 * b] = dNdy;
        B[2][2 * b + 1] = dNdx;
      }
      for (int p = 0; p < 8; ++p)
        for (int q = 0; q < 8; ++q) {
          double s = 0.0;
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) s += B[i][p] * D[i][j] * B[j][q];
          K.k[p][q] += t * s * detJ;  // Gauss weights are 1
        }
    }
  }
  return K;
}

// Isotropic elasticity in 3D (Voigt: xx, yy, zz, xy, yz, zx; engineering shears).
inline void solid_elasticity(double E, double nu, double D[6][6]) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) D[i][j] = 0.0;
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), mu = E / (2.0 * (1.0 + nu));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D[i][j] = lambda;
    D[i][i] = lambda + 2.0 * mu;
    D[3 + i][3 + i] = mu;
  }
}

// The 8-node hexahedron (trilinear brick) of a cubic cell of side h, full 2x2x2
// Gauss: K = sum_gauss B^T D B det(J). Local node b = bx + 2 by + 4 bz at offset
// (bx, by, bz) from the cell's lowest corner, dof 3 b + component (the Q4's tensor
// order, one axis more). 24 x 24, so it is its own type rather than an
// ElementMatrix (whose 8 x 8 every 2D kernel captures); the 3D rows read it from a
// Hex8Table. Tested on its own (tests/kokkos_kernels/test_bond_law_and_elements.cpp).
struct Hex8Matrix {
  double k[24][24] = {};
};

inline Hex8Matrix hex8_element(double E, double nu, double h) {
  Hex8Matrix K;
  double D[6][6];
  solid_elasticity(E, nu, D);
  const double g = 1.0 / 1.7320508075688772;  // 1/sqrt(3)
  const double gauss[2] = {-g, g};
  const double detJ = 0.125 * h * h * h;
  for (double xi : gauss)
    for (double eta : gauss)
      for (double zeta : gauss) {
        double B[6][24] = {};
        for (int b = 0; b < 8; ++b) {
          const double sx = b % 2 ? 1.0 : -1.0, sy = (b / 2) % 2 ? 1.0 : -1.0, sz = b / 4 ? 1.0 : -1.0;
          // N_b = (1 + sx xi)(1 + sy eta)(1 + sz zeta) / 8, d/dx = (2/h) d/dxi.
          const double dx = 0.125 * sx * (1.0 + sy * eta) * (1.0 + sz * zeta) * (2.0 / h);
          const double dy = 0.125 * sy * (1.0 + sx * xi) * (1.0 + sz * zeta) * (2.0 / h);
          const double dz = 0.125 * sz * (1.0 + sx * xi) * (1.0 + sy * eta) * (2.0 / h);
          const int c = 3 * b;
          B[0][c] = dx;
          B[1][c + 1] = dy;
          B[2][c + 2] = dz;
          B[3][c] = dy;
          B[3][c + 1] = dx;
          B[4][c + 1] = dz;
          B[4][c + 2] = dy;
          B[5][c] = dz;
          B[5][c + 2] = dx;
        }
        for (int p = 0; p < 24; ++p)
          for (int q = 0; q < 24; ++q) {
            double sum = 0.0;
            for (int i = 0; i < 6; ++i)
              for (int j = 0; j < 6; ++j) sum += B[i][p] * D[i][j] * B[j][q];
            K.k[p][q] += sum * detJ;  // Gauss weights are 1
          }
      }
  return K;
}

// The hexahedron's matrix where the 3D element rows read it (coupled_rows_detail.hpp):
// a View rather than a captured struct, since 4.6 KB is more than a GPU kernel's
// arguments may hold. Unallocated in 1D and 2D.
using Hex8Table = DeviceView<double[24][24]>;

inline Hex8Table hex8_table(const Hex8Matrix& K) {
  Hex8Table t("fempd::hex8_element");
  auto h = Kokkos::create_mirror_view(t);
  for (int p = 0; p < 24; ++p)
    for (int q = 0; q < 24; ++q) h(p, q) = K.k[p][q];
  Kokkos::deep_copy(t, h);
  return t;
}

}  // namespace fempd::fem
