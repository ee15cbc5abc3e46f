// Structured uniform grid (1D or 2D) and the PD/FEM region predicate.
//
// Node numbering is row-major: g = i + nx * j, so a user reads a node back from its
// integer coordinates. In 1D ny = 1 and j = 0. Ranks own contiguous ranges of g.
#pragma once

#include "kokkos_types.hpp"

namespace fempd {

struct GridDesc {
  int dim = 1;
  GO nx = 1, ny = 1;
  double x0 = 0.0, y0 = 0.0, dx = 1.0;

  KOKKOS_INLINE_FUNCTION GO num_nodes() const { return nx * ny; }
  KOKKOS_INLINE_FUNCTION GO num_cells() const {
    return dim == 1 ? nx - 1 : (nx - 1) * (ny - 1);
  }
  KOKKOS_INLINE_FUNCTION GO ix(GO g) const { return g % nx; }
  KOKKOS_INLINE_FUNCTION GO iy(GO g) const { return g / nx; }
  KOKKOS_INLINE_FUNCTION GO node(GO i, GO j) const { return i + nx * j; }
  KOKKOS_INLINE_FUNCTION bool inside(GO i, GO j) const {
    return i >= 0 && i < nx && j >= 0 && j < ny;
  }
  KOKKOS_INLINE_FUNCTION double x(GO g) const { return x0 + dx * double(ix(g)); }
  KOKKOS_INLINE_FUNCTION double y(GO g) const { return y0 + dx * double(iy(g)); }
};

// Axis-aligned box; in 1D only [xmin, xmax] matters.
struct Box {
  double xmin, xmax, ymin, ymax;
};

KOKKOS_INLINE_FUNCTION bool box_contains(const Box& B, int dim, double x, double y, double tol) {
  return x >= B.xmin - tol && x <= B.xmax + tol &&
         (dim == 1 || (y >= B.ymin - tol && y <= B.ymax + tol));
}

// Which nodes are peridynamic: those inside any PD box (boundaries included, with
// a tolerance relative to dx). Everything else is FEM.
struct RegionMap {
  GridDesc grid;
  DeviceView<Box*> boxes;
  double tol = 0.0;  // absolute, set to a small fraction of dx

  KOKKOS_INLINE_FUNCTION bool is_pd(GO g) const {
    const double x = grid.x(g), y = grid.y(g);
    for (size_t b = 0; b < boxes.extent(0); ++b)
      if (box_contains(boxes(b), grid.dim, x, y, tol)) return true;
    return false;
  }
};

}  // namespace fempd
