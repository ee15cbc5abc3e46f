// The rigid-body modes of a grid's body: the translations along each axis and, in
// 2D, the in-plane rotation about the domain's centre (in 3D the rotations about the
// three axes through it), scaled by the domain's size
// so that every mode's entries are of order one. One definition for the two places
// that need them: the check that constraints stop every mode
// (src/bc/boundary_conditions.cpp) and the near-null space handed to MueLu
// (src/linalg/linear_system.cpp).
#pragma once

#include "grid.hpp"

namespace fempd {

KOKKOS_INLINE_FUNCTION int rigid_body_mode_count(int dim) { return dim == 1 ? 1 : dim == 2 ? 3 : 6; }

// Mode k (0 <= k < rigid_body_mode_count) at node g, component c: k < dim the
// translation along axis k; k = dim the rotation about z, (-(y - yc), x - xc, 0) / L;
// in 3D k = 4 and 5 the rotations about x, (0, -(z - zc), y - yc) / L, and about y,
// (z - zc, 0, -(x - xc)) / L.
KOKKOS_INLINE_FUNCTION double rigid_body_mode(const GridDesc& grid, GO g, int c, int k) {
  if (k < grid.dim) return c == k ? 1.0 : 0.0;
  const double xc = grid.x0 + 0.5 * grid.dx * double(grid.nx - 1);
  const double yc = grid.y0 + 0.5 * grid.dx * double(grid.ny - 1);
  GO longest = grid.nx > grid.ny ? grid.nx : grid.ny;
  if (grid.dim == 3 && grid.nz > longest) longest = grid.nz;
  const double L = grid.dx * double(longest);
  const double rx = (grid.x(g) - xc) / L, ry = (grid.y(g) - yc) / L;
  if (grid.dim == 2 || k == 3) return c == 0 ? -ry : c == 1 ? rx : 0.0;
  const double zc = grid.z0 + 0.5 * grid.dx * double(grid.nz - 1), rz = (grid.z(g) - zc) / L;
  if (k == 4) return c == 0 ? 0.0 : c == 1 ? -rz : ry;
  return c == 0 ? rz : c == 1 ? 0.0 : -rx;
}

}  // namespace fempd
