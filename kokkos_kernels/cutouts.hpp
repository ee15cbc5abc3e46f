// Cut-outs: open boxes taken out of the grid's rectangle, so that a body need not be
// a rectangle (an L-shaped panel is a square with one: inputs/lpanel2d_winkler.yaml).
// Their edges lie on grid lines (the scene loader checks it), so a cell is in the body
// or out of it whole. What the body keeps is what a rectangle of its shape would have:
//   - a cell is cut when its centre lies inside a cut-out;
//   - a node is removed when every cell around it is cut; a node on a cut-out's edge
//     stays, as a node on the domain's edge does;
//   - a bond is cut when an end is removed or its segment passes through a cut-out's
//     open interior; a bond along a cut-out's edge stays, as one along the domain's
//     edge does.
// Removed nodes keep their place in the grid's numbering, with no element and no bond:
// their rows are empty, and the boundary conditions fix them at zero
// (src/bc/boundary_conditions.cpp). docs/scenes.md, "domain.cutouts".
//
// The predicates take the boxes as a pointer and a count, so that host code (the boundary
// conditions, the scene loader) and kernels share one definition.
#pragma once

#include "grid.hpp"

namespace fempd {

// A cell's centre lies half a spacing from every grid line, so from every edge.
KOKKOS_INLINE_FUNCTION bool cell_is_cut(const Box* boxes, size_t n, const GridDesc& grid, GO ci, GO cj) {
  const double xc = grid.x0 + grid.dx * (double(ci) + 0.5), yc = grid.y0 + grid.dx * (double(cj) + 0.5);
  for (size_t k = 0; k < n; ++k)
    if (box_contains(boxes[k], 2, xc, yc, 0.0)) return true;
  return false;
}

KOKKOS_INLINE_FUNCTION bool node_is_removed(const Box* boxes, size_t n, const GridDesc& grid, GO g) {
  if (n == 0) return false;
  bool all_cut = true;
  for_each_cell_at_node(grid, grid.ix(g), grid.iy(g),
                        [&](GO ci, GO cj) { all_cut = all_cut && cell_is_cut(boxes, n, grid, ci, cj); });
  return all_cut;
}

KOKKOS_INLINE_FUNCTION bool bond_is_cut(const Box* boxes, size_t n, const GridDesc& grid, GO a, GO b) {
  if (n == 0) return false;
  if (node_is_removed(boxes, n, grid, a) || node_is_removed(boxes, n, grid, b)) return true;
  const double xa = grid.x(a), ya = grid.y(a), ex = grid.x(b) - xa, ey = grid.y(b) - ya;
  // The box shrunk by a hair: a segment along an edge line lies outside it.
  const double h = kCoordinateResolution * grid.dx;
  for (size_t k = 0; k < n; ++k) {
    const Box& B = boxes[k];
    if (segment_fraction_in_box({B.xmin + h, B.xmax - h, B.ymin + h, B.ymax - h}, 2, xa, ya, ex, ey) > 0.0) return true;
  }
  return false;
}

struct Cutouts {
  DeviceView<Box*> boxes;  // 2D only; may overlap one another

  bool empty() const { return boxes.extent(0) == 0; }
  KOKKOS_INLINE_FUNCTION size_t count() const { return boxes.extent(0); }
  KOKKOS_INLINE_FUNCTION bool cell_cut(const GridDesc& grid, GO ci, GO cj) const {
    return cell_is_cut(boxes.data(), count(), grid, ci, cj);
  }
  KOKKOS_INLINE_FUNCTION bool node_removed(const GridDesc& grid, GO g) const {
    return node_is_removed(boxes.data(), count(), grid, g);
  }
  KOKKOS_INLINE_FUNCTION bool bond_cut(const GridDesc& grid, GO a, GO b) const {
    return bond_is_cut(boxes.data(), count(), grid, a, b);
  }
  // Whether any bond of node g (reaching `reach` along each axis) can be cut, its far
  // end removed included (a spacing more): the bulk of a grid with cut-outs skips the
  // per-bond tests.
  KOKKOS_INLINE_FUNCTION bool near(const GridDesc& grid, GO g, double reach) const {
    const double x = grid.x(g), y = grid.y(g);
    reach += grid.dx;
    for (size_t k = 0; k < count(); ++k) {
      const Box& B = boxes(k);
      if (x + reach >= B.xmin && x - reach <= B.xmax && y + reach >= B.ymin && y - reach <= B.ymax) return true;
    }
    return false;
  }
};

}  // namespace fempd
