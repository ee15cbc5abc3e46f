// Strains of the finite elements, for deciding where the FEM region no longer
// serves (the PD region's growth, src/model/region_growth.hpp): a bond in direction
// n stretches by n . eps n, so the largest principal strain of an element bounds the
// stretch of every bond that could run through it.
#pragma once

#include "column_layout.hpp"
#include "grid.hpp"

namespace fempd {

// The largest principal strain at the centre of cell (i, j) (its lower-left node),
// from u on the column layout `cols` (every corner must be a column). Q4 at its centre:
// du/dx is the mean of the differences along its two x edges, du/dy along its two y
// edges. 1D: the bar's strain. Tension positive.
KOKKOS_INLINE_FUNCTION double cell_principal_strain(const GridDesc& grid, const ColumnLayout& cols,
                                                    const DeviceView<const double*>& u, GO i, GO j) {
  const int dim = grid.dim;
  if (dim == 1) {
    const LO a = cols.local(grid.node(i, 0)), b = cols.local(grid.node(i + 1, 0));
    return (u(b) - u(a)) / grid.dx;
  }
  const LO n00 = cols.local(grid.node(i, j)), n10 = cols.local(grid.node(i + 1, j)),
           n01 = cols.local(grid.node(i, j + 1)), n11 = cols.local(grid.node(i + 1, j + 1));
  auto d = [&](LO a, LO b, int c) { return u(b * 2 + c) - u(a * 2 + c); };
  const double h = 2.0 * grid.dx;
  const double ux = (d(n00, n10, 0) + d(n01, n11, 0)) / h, uy = (d(n00, n01, 0) + d(n10, n11, 0)) / h;
  const double vx = (d(n00, n10, 1) + d(n01, n11, 1)) / h, vy = (d(n00, n01, 1) + d(n10, n11, 1)) / h;
  const double mean = 0.5 * (ux + vy), half = 0.5 * (ux - vy), shear = 0.5 * (uy + vx);
  return mean + Kokkos::Experimental::sqrt(half * half + shear * shear);
}

// The largest eigenvalue of the symmetric 3 x 3 matrix e (the trigonometric form of
// the cubic's roots: Smith, CACM 4 (1961) 168).
KOKKOS_INLINE_FUNCTION double largest_eigenvalue_sym3(const double e[3][3]) {
  const double off = e[0][1] * e[0][1] + e[0][2] * e[0][2] + e[1][2] * e[1][2];
  if (off == 0.0) {
    const double a = e[0][0] > e[1][1] ? e[0][0] : e[1][1];
    return a > e[2][2] ? a : e[2][2];
  }
  const double q = (e[0][0] + e[1][1] + e[2][2]) / 3.0;
  const double d0 = e[0][0] - q, d1 = e[1][1] - q, d2 = e[2][2] - q;
  const double p = Kokkos::Experimental::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
  // det((e - q I) / p) / 2, in [-1, 1] up to round-off.
  const double b01 = e[0][1] / p, b02 = e[0][2] / p, b12 = e[1][2] / p, b0 = d0 / p, b1 = d1 / p, b2 = d2 / p;
  double r = 0.5 * (b0 * (b1 * b2 - b12 * b12) - b01 * (b01 * b2 - b12 * b02) + b02 * (b01 * b12 - b1 * b02));
  r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
  return q + 2.0 * p * Kokkos::Experimental::cos(Kokkos::Experimental::acos(r) / 3.0);
}

// The largest principal strain at the centre of the hexahedron with lowest corner
// (i, j, k), from u on the column layout `cols` (every corner a column): the trilinear
// field's gradient there, du_c/dx_a the mean of the differences along the cell's four
// edges in a. Tension positive.
KOKKOS_INLINE_FUNCTION double cell_principal_strain_3d(const GridDesc& grid, const ColumnLayout& cols,
                                                       const DeviceView<const double*>& u, GO i, GO j, GO k) {
  LO corner[8];  // b = bx + 2 by + 4 bz
  for (int b = 0; b < 8; ++b) corner[b] = cols.local(grid.node(i + b % 2, j + (b / 2) % 2, k + b / 4));
  double G[3][3];  // G[c][a] = du_c / dx_a
  for (int a = 0; a < 3; ++a) {
    const int step = a == 0 ? 1 : a == 1 ? 2 : 4;
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0;
      for (int b = 0; b < 8; ++b)
        if ((b & step) == 0) sum += u(corner[b + step] * 3 + c) - u(corner[b] * 3 + c);
      G[c][a] = sum / (4.0 * grid.dx);
    }
  }
  double eps[3][3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) eps[a][c] = 0.5 * (G[a][c] + G[c][a]);
  return largest_eigenvalue_sym3(eps);
}

}  // namespace fempd
