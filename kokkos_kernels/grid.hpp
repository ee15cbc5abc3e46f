// Structured uniform grid (1D, 2D or 3D) and the PD/FEM region flags.
//
// Node numbering is row-major: g = i + nx * (j + ny * k), so a user reads a node back
// from its integer coordinates. In 1D ny = nz = 1 and j = k = 0; in 2D nz = 1 and
// k = 0. Ranks own contiguous ranges of g.
#pragma once

#include "kokkos_types.hpp"

namespace fempd {

struct GridDesc {
  int dim = 1;
  GO nx = 1, ny = 1;
  double x0 = 0.0, y0 = 0.0, dx = 1.0;
  // The third axis (3D only), last so that a 1D or 2D grid is written as before.
  GO nz = 1;
  double z0 = 0.0;

  KOKKOS_INLINE_FUNCTION GO num_nodes() const { return nx * ny * nz; }
  KOKKOS_INLINE_FUNCTION GO num_cells() const {
    return dim == 1 ? nx - 1 : dim == 2 ? (nx - 1) * (ny - 1) : (nx - 1) * (ny - 1) * (nz - 1);
  }
  KOKKOS_INLINE_FUNCTION GO ix(GO g) const { return g % nx; }
  // Below 3D the grid is one plane and j = g / nx; the branch costs the 2D fill
  // nothing measurable (benchmarks/notes.md, "3D families").
  KOKKOS_INLINE_FUNCTION GO iy(GO g) const { return dim == 3 ? (g / nx) % ny : g / nx; }
  KOKKOS_INLINE_FUNCTION GO iz(GO g) const { return dim == 3 ? g / (nx * ny) : 0; }
  KOKKOS_INLINE_FUNCTION GO node(GO i, GO j) const { return i + nx * j; }
  KOKKOS_INLINE_FUNCTION GO node(GO i, GO j, GO k) const { return i + nx * (j + ny * k); }
  KOKKOS_INLINE_FUNCTION bool inside(GO i, GO j) const {
    return i >= 0 && i < nx && j >= 0 && j < ny;
  }
  KOKKOS_INLINE_FUNCTION bool inside(GO i, GO j, GO k) const { return inside(i, j) && k >= 0 && k < nz; }
  // Global-id distance of the grid offset (di, dj, dk).
  KOKKOS_INLINE_FUNCTION GO offset(GO di, GO dj, GO dk) const { return di + nx * (dj + ny * dk); }
  KOKKOS_INLINE_FUNCTION double x(GO g) const { return x0 + dx * double(ix(g)); }
  KOKKOS_INLINE_FUNCTION double y(GO g) const { return y0 + dx * double(iy(g)); }
  KOKKOS_INLINE_FUNCTION double z(GO g) const { return z0 + dx * double(iz(g)); }
};

// Geometric tolerances, as fractions of the grid spacing, one name per purpose:
//   kOnGridTolerance       a coordinate counts as on a grid line or node (regions, box
//                          and zone edges, dx = dy, crack ends, a horizon's reach);
//   kCoordinateResolution  coordinates must resolve this much (scene loader), and
//                          selectors match nodes within it (a point on a node, a
//                          segment through nodes, an edge's element length);
//   kUnbounded             the extent of a box side that has none (y of a 1D box).
inline constexpr double kOnGridTolerance = 1e-9;
inline constexpr double kCoordinateResolution = 1e-6;
inline constexpr double kUnbounded = 1e300;

// How coarsely double precision resolves this grid's coordinates: eps times the
// largest coordinate magnitude (a node's x0 + dx i carries about that error).
inline double coordinate_resolution(const GridDesc& g) {
  auto larger = [](double m, double v) { return m > (v < 0 ? -v : v) ? m : (v < 0 ? -v : v); };
  double m = larger(larger(0.0, g.x0), g.y0);
  m = larger(larger(m, g.x0 + g.dx * double(g.nx - 1)), g.y0 + g.dx * double(g.ny - 1));
  if (g.dim == 3) m = larger(larger(m, g.z0), g.z0 + g.dx * double(g.nz - 1));
  return m * 2.220446049250313e-16;
}

// The tolerance of region membership: kOnGridTolerance dx, or four times the coordinates'
// resolution where that is coarser (domains far from the origin; the scene
// loader refuses those where even this cannot place nodes, docs/stability.md).
inline double region_tolerance(const GridDesc& g) {
  const double t = kOnGridTolerance * g.dx, r = 4.0 * coordinate_resolution(g);
  return t > r ? t : r;
}

// Axis-aligned box; in 1D only [xmin, xmax] matters, below 3D only x and y. z last
// and unbounded unless set, so that 1D and 2D boxes are written as before.
struct Box {
  double xmin, xmax, ymin, ymax;
  double zmin = -kUnbounded, zmax = kUnbounded;
};

// The axis (0, 1, 2) in which a 3D box is flat (min = max: a face), or -1 unless
// exactly one is.
inline int flat_axis(const Box& b) {
  const bool flat[3] = {b.xmin == b.xmax, b.ymin == b.ymax, b.zmin == b.zmax};
  if (int(flat[0]) + int(flat[1]) + int(flat[2]) != 1) return -1;
  return flat[0] ? 0 : flat[1] ? 1 : 2;
}

KOKKOS_INLINE_FUNCTION bool box_contains(const Box& B, int dim, double x, double y, double tol, double z = 0.0) {
  return x >= B.xmin - tol && x <= B.xmax + tol &&
         (dim == 1 || (y >= B.ymin - tol && y <= B.ymax + tol)) &&
         (dim < 3 || (z >= B.zmin - tol && z <= B.zmax + tol));
}

// Length of {t in [0, 1] : (xa, ya) + t (ex, ey) inside the box} (Liang-Barsky).
KOKKOS_INLINE_FUNCTION double segment_fraction_in_box(const Box& B, int dim, double xa, double ya, double ex,
                                                    double ey, double za = 0.0, double ez = 0.0) {
  double t0 = 0.0, t1 = 1.0;
  auto clip = [&](double start, double step, double lo, double hi) {
    if (step == 0.0) {
      if (start < lo || start > hi) t1 = -1.0;  // parallel and outside: empty
      return;
    }
    double ta = (lo - start) / step, tb = (hi - start) / step;
    if (ta > tb) {
      const double t = ta;
      ta = tb;
      tb = t;
    }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
  };
  clip(xa, ex, B.xmin, B.xmax);
  if (dim >= 2) clip(ya, ey, B.ymin, B.ymax);
  if (dim == 3) clip(za, ez, B.zmin, B.zmax);
  // Snap round-off slivers: a zone's series mean (material_zones.hpp) is as
  // sensitive to a soft fraction of 1e-16 as the contrast is large.
  const double f = t1 > t0 ? t1 - t0 : 0.0;
  return f < 1e-12 ? 0.0 : (f > 1.0 - 1e-12 ? 1.0 : f);
}

// The cells (elements) node (i, j) is a corner of, by their lower-left node:
// f(ci, cj) for ci in i - 1 .. i and, in 2D, cj in j - 1 .. j, inside the grid.
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_cell_at_node(const GridDesc& grid, GO i, GO j, F&& f) {
  const GO cj_lo = grid.dim == 2 ? j - 1 : j;
  for (GO cj = cj_lo; cj <= j; ++cj)
    for (GO ci = i - 1; ci <= i; ++ci) {
      if (ci < 0 || ci + 1 >= grid.nx || (grid.dim == 2 && (cj < 0 || cj + 1 >= grid.ny))) continue;
      f(ci, cj);
    }
}

// The same in 3D: f(ci, cj, ck) for the up to eight hexahedra node (i, j, k) is a
// corner of, by their lowest corner.
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_cell_at_node_3d(const GridDesc& grid, GO i, GO j, GO k, F&& f) {
  for (GO ck = k - 1; ck <= k; ++ck)
    for (GO cj = j - 1; cj <= j; ++cj)
      for (GO ci = i - 1; ci <= i; ++ci) {
        if (ci < 0 || cj < 0 || ck < 0 || ci + 1 >= grid.nx || cj + 1 >= grid.ny || ck + 1 >= grid.nz) continue;
        f(ci, cj, ck);
      }
}

// Either of the two by the grid's dimension: f(ci, cj, ck), with ck = 0 below 3D (and
// cj = 0 in 1D).
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_cell_around(const GridDesc& grid, GO g, F&& f) {
  if (grid.dim == 3)
    for_each_cell_at_node_3d(grid, grid.ix(g), grid.iy(g), grid.iz(g), f);
  else
    for_each_cell_at_node(grid, grid.ix(g), grid.iy(g), [&](GO ci, GO cj) { f(ci, cj, GO(0)); });
}

// Which nodes are peridynamic: one flag per node over a window of global ids
// [lo, lo + flags.extent(0)) that holds every node a rank's kernels ask about (its
// owned nodes and those within the reach of its rows' columns: region_window).
// Flags rather than the scene's boxes: a region that grows during a run is new flags
// (then a new owned_is_pd, families and graph), not new geometry in every kernel.
// Everything else is FEM.
struct RegionMap {
  GO lo = 0;
  DeviceView<std::uint8_t*> flags;

  KOKKOS_INLINE_FUNCTION bool is_pd(GO g) const { return flags(g - lo) != 0; }
  // Every corner (2, 4 or 8 by grid.dim) of the cell whose lowest corner is (ci, cj, ck)
  // is PD: such a cell is no finite element (kokkos_kernels/coupling_rule.hpp). Written
  // out, not as a loop over the corners: the loop slowed the 2D bond-based fill, which
  // inlines it, by 10 % (benchmarks/notes.md, "One test for a PD cell").
  KOKKOS_FORCEINLINE_FUNCTION bool cell_all_pd(const GridDesc& grid, GO ci, GO cj = 0, GO ck = 0) const {
    const GO c = grid.node(ci, cj, ck), up = grid.nx, back = grid.nx * grid.ny;
    bool all = is_pd(c) && is_pd(c + 1);
    if (grid.dim >= 2) all = all && is_pd(c + up) && is_pd(c + up + 1);
    if (grid.dim == 3) all = all && is_pd(c + back) && is_pd(c + back + 1) && is_pd(c + back + up) && is_pd(c + back + up + 1);
    return all;
  }
};

// The flags of nodes [lo, hi) from PD boxes: inside any box, boundaries included
// with the absolute tolerance tol (region_tolerance).
inline RegionMap region_map_from_boxes(const GridDesc& grid, const DeviceView<const Box*>& boxes, double tol,
                                       GO lo, GO hi) {
  RegionMap r;
  r.lo = lo;
  r.flags = DeviceView<std::uint8_t*>("fempd::region_flags", size_t(hi - lo));
  auto flags = r.flags;
  Kokkos::parallel_for(
      "fempd::region_flags", RangePolicy(0, hi - lo), KOKKOS_LAMBDA(const GO k) {
        const double x = grid.x(lo + k), y = grid.y(lo + k), z = grid.z(lo + k);
        bool pd = false;
        for (size_t b = 0; b < boxes.extent(0); ++b) pd = pd || box_contains(boxes(b), grid.dim, x, y, tol, z);
        flags(k) = pd ? 1 : 0;
      });
  return r;
}

// The window of region flags a rank with owned nodes [n0, n0 + n_owned) needs when
// its rows reach `reach` global ids: twice that on each side (a state-based row's
// partners' partners are within one reach; the margin keeps every query inside),
// clamped to the grid.
inline void region_window(const GridDesc& grid, GO n0, GO n_owned, GO reach, GO& lo, GO& hi) {
  lo = n0 - 2 * reach < 0 ? 0 : n0 - 2 * reach;
  hi = n0 + n_owned + 2 * reach > grid.num_nodes() ? grid.num_nodes() : n0 + n_owned + 2 * reach;
}

}  // namespace fempd
