// The rigid-body modes of a grid's body: the translations along each axis and, in
// 2D, the in-plane rotation about the domain's centre, scaled by the domain's size
// so that every mode's entries are of order one. One definition for the two places
// that need them: the check that constraints stop every mode
// (src/bc/boundary_conditions.cpp) and the near-null space handed to MueLu
// (src/linalg/linear_system.cpp).
#pragma once

#include "grid.hpp"

namespace fempd {

KOKKOS_INLINE_FUNCTION int rigid_body_mode_count(int dim) { return dim == 1 ? 1 : 3; }

// Mode k (0 <= k < rigid_body_mode_count) at node g, component c: k < dim the
// translation along axis k, k = 2 the rotation (-(y - yc), x - xc) / L.
KOKKOS_INLINE_FUNCTION double rigid_body_mode(const GridDesc& grid, GO g, int c, int k) {
  if (k < grid.dim) return c == k ? 1.0 : 0.0;
  const double xc = grid.x0 + 0.5 * grid.dx * double(grid.nx - 1);
  const double yc = grid.y0 + 0.5 * grid.dx * double(grid.ny - 1);
  const double L = grid.dx * double(grid.nx > grid.ny ? grid.nx : grid.ny);
  return c == 0 ? -(grid.y(g) - yc) / L : (grid.x(g) - xc) / L;
}

}  // namespace fempd
