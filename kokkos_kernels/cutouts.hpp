// Cut-outs: open boxes taken out of the grid's rectangle (2D) or block (3D), so that a
// body need not be one (an L-shaped panel is a square with one:
// inputs/lpanel2d_winkler.yaml). Their faces lie on grid planes (the scene loader
// checks it), so a cell is in the body or out of it whole. What the body keeps is
// what a rectangle or block of its shape would have:
//   - a cell is cut when its centre lies inside a cut-out;
//   - a node is removed when every cell around it is cut; a node on a cut-out's edge
//     or face stays, as a node on the domain's edge does;
//   - a bond is kept when its whole segment lies in the body, the closed union of the
//     uncut cells: a bond along a cut-out's edge or in its face, with material on its
//     other side, stays, as one along the domain's edge does; a bond with a removed
//     end, through a cut-out, or along the domain's edge across a notch's mouth is cut.
// Removed nodes keep their place in the grid's numbering, with no element and no bond:
// their rows are empty, and the boundary conditions fix them at zero
// (src/bc/boundary_conditions.cpp). docs/scenes.md, "domain.cutouts".
//
// The predicates take the boxes as a pointer and a count, so that host code (the boundary
// conditions, the scene loader) and kernels share one definition.
#pragma once

#include "grid.hpp"

namespace fempd {

// A cell's centre lies half a spacing from every grid line, so from every edge. The
// cell (ci, cj) in 2D, (ci, cj, ck) in 3D, by its lowest corner.
KOKKOS_INLINE_FUNCTION bool cell_is_cut(const Box* boxes, size_t n, const GridDesc& grid, GO ci, GO cj, GO ck = 0) {
  const double xc = grid.x0 + grid.dx * (double(ci) + 0.5), yc = grid.y0 + grid.dx * (double(cj) + 0.5);
  const double zc = grid.z0 + grid.dx * (double(ck) + 0.5);
  for (size_t k = 0; k < n; ++k)
    if (box_contains(boxes[k], grid.dim, xc, yc, 0.0, zc)) return true;
  return false;
}

KOKKOS_INLINE_FUNCTION bool node_is_removed(const Box* boxes, size_t n, const GridDesc& grid, GO g) {
  if (n == 0) return false;
  bool all_cut = true;
  for_each_cell_around(grid, g,
                       [&](GO ci, GO cj, GO ck) { all_cut = all_cut && cell_is_cut(boxes, n, grid, ci, cj, ck); });
  return all_cut;
}

// Whether bond a -> b leaves the body, the closed union of the uncut cells. Its segment
// crosses grid planes at t = m / |d| along each axis (d: the bond in cells, m =
// 1 .. |d| - 1); each piece between consecutive crossings lies in the closure of one
// cell, or of the 2 or 4 that share the plane or line a bond with a zero component
// runs in. The piece is in the body when one of those is an uncut cell of the grid.
// So a bond along a cut-out's face with material on its other side stays, as one
// along the domain's face does; a bond with a removed end, through a cut-out's
// interior, or along the domain's face across a notch's mouth (cut cells on one side,
// nothing on the other) is cut.
KOKKOS_INLINE_FUNCTION bool bond_is_cut(const Box* boxes, size_t n, const GridDesc& grid, GO a, GO b) {
  if (n == 0) return false;
  const int dim = grid.dim;
  const GO at[3] = {grid.ix(a), grid.iy(a), grid.iz(a)};
  const GO d[3] = {grid.ix(b) - at[0], grid.iy(b) - at[1], grid.iz(b) - at[2]};
  const GO cells[3] = {grid.nx - 1, grid.ny - 1, grid.nz - 1};
  GO steps[3], crossed[3] = {0, 0, 0};
  for (int x = 0; x < 3; ++x) steps[x] = x < dim ? (d[x] < 0 ? -d[x] : d[x]) : 0;
  // The next crossing of axis x (1 when it has none left). Equal fractions m / |d|
  // of two axes give the same double (division is correctly rounded).
  auto next = [&](int x) {
    return steps[x] > 0 && crossed[x] + 1 < steps[x] ? double(crossed[x] + 1) / double(steps[x]) : 1.0;
  };
  while (true) {
    double t[3] = {1.0, 1.0, 1.0}, t1 = 1.0;  // each axis' next crossing, and the nearest
    for (int x = 0; x < dim; ++x) {
      t[x] = next(x);
      t1 = t[x] < t1 ? t[x] : t1;
    }
    // The piece's cells: along an axis it crosses, the one between its crossed[x]-th
    // and next plane; along an axis it has no component, the two sides of its plane.
    GO lo[3] = {0, 0, 0};
    int free_axes = 0;  // bit x: axis x has no component
    for (int x = 0; x < dim; ++x) {
      if (d[x] == 0) {
        lo[x] = at[x] - 1;
        free_axes |= 1 << x;
      } else {
        lo[x] = d[x] > 0 ? at[x] + crossed[x] : at[x] - crossed[x] - 1;
      }
    }
    bool in_body = false;
    for (int pick = 0; pick < (1 << dim) && !in_body; ++pick) {
      if ((pick & ~free_axes) != 0) continue;  // only the free axes choose a side
      GO c[3] = {0, 0, 0};
      bool on_grid = true;
      for (int x = 0; x < dim; ++x) {
        c[x] = lo[x] + ((pick >> x) & 1);
        on_grid = on_grid && c[x] >= 0 && c[x] < cells[x];
      }
      in_body = on_grid && !cell_is_cut(boxes, n, grid, c[0], c[1], c[2]);
    }
    if (!in_body) return true;
    if (t1 >= 1.0) return false;
    for (int x = 0; x < dim; ++x)
      if (t[x] == t1) ++crossed[x];
  }
}

struct Cutouts {
  DeviceView<Box*> boxes;  // 2D or 3D; may overlap one another

  bool empty() const { return boxes.extent(0) == 0; }
  KOKKOS_INLINE_FUNCTION size_t count() const { return boxes.extent(0); }
  KOKKOS_INLINE_FUNCTION bool cell_cut(const GridDesc& grid, GO ci, GO cj, GO ck = 0) const {
    return cell_is_cut(boxes.data(), count(), grid, ci, cj, ck);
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
    const double x = grid.x(g), y = grid.y(g), z = grid.z(g);
    reach += grid.dx;
    const bool three = grid.dim == 3;
    for (size_t k = 0; k < count(); ++k) {
      const Box& B = boxes(k);
      if (x + reach >= B.xmin && x - reach <= B.xmax && y + reach >= B.ymin && y - reach <= B.ymax &&
          (!three || (z + reach >= B.zmin && z - reach <= B.zmax)))
        return true;
    }
    return false;
  }
};

}  // namespace fempd
