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

}  // namespace fempd
