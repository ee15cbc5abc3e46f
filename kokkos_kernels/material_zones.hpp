// Zones of another Young's modulus inside the base material (same Poisson ratio):
// a stiffness scale s = E_zone / E_base per axis-aligned box. Both the element
// stiffness and the PD micromodulus are proportional to E, so one scale serves both.
//
// An element takes the scale of the zone holding its centre. A bond takes the
// series mean of the scales along its segment, 1 / s_bond = sum_z f_z / s_z + f_0
// (f_z: the fraction of the bond inside zone z, f_0 the rest): the bond is springs
// in series. In a layered bar under uniform stress every bond then carries the same
// force, so the PD equilibrium of a piecewise-linear field is exact as it is for a
// homogeneous bar; a bond-averaged modulus would leave the interfaces unbalanced.
//
// Cut-outs (cutouts.hpp) ride along as scale 0: a cut cell is no element and a cut
// bond no bond. The families never hold a cut bond (neighbor_list.hpp), so only the
// rows that walk the stencil instead (complement rows) meet the bond test here, and
// row_scale, which serves the families' bonds alone (bond_state.cpp), ignores them.
#pragma once

#include "cutouts.hpp"
#include "grid.hpp"

namespace fempd {

struct MaterialZones {
  DeviceView<Box*> boxes;      // non-overlapping (checked by the scene reader)
  DeviceView<double*> scale;   // E_zone / E_base, one per box
  Cutouts cutouts;

  bool empty() const { return boxes.extent(0) == 0 && cutouts.empty(); }

  // The scale of the zone holding the centre of the cell with lowest corner (ci, cj,
  // ck) (ck and cj unread below their dimension), cut-outs aside: 1 outside all zones.
  KOKKOS_INLINE_FUNCTION double cell_zone_scale(const GridDesc& grid, GO ci, GO cj, GO ck) const {
    const double xc = grid.x0 + grid.dx * (double(ci) + 0.5);
    const double yc = grid.y0 + grid.dx * (double(cj) + 0.5);
    const double zc = grid.z0 + grid.dx * (double(ck) + 0.5);
    for (size_t z = 0; z < boxes.extent(0); ++z)
      if (box_contains(boxes(z), grid.dim, xc, yc, 0.0, zc)) return scale(z);
    return 1.0;
  }

  // 3D: the hexahedron with lowest corner (ci, cj, ck), by its centre.
  KOKKOS_INLINE_FUNCTION double element_scale_3d(const GridDesc& grid, GO ci, GO cj, GO ck) const {
    if (cutouts.count() > 0 && cutouts.cell_cut(grid, ci, cj, ck)) return 0.0;
    return cell_zone_scale(grid, ci, cj, ck);
  }

  KOKKOS_INLINE_FUNCTION double element_scale(const GridDesc& grid, GO ci, GO cj) const {
    if (cutouts.count() > 0 && cutouts.cell_cut(grid, ci, cj)) return 0.0;
    return cell_zone_scale(grid, ci, cj, 0);
  }

  // The scale of node g as a material point of state-based PD (lps_rows_detail.hpp):
  // the mean of the zone scales of the cells around it that lie in the grid (2, 4 or
  // 8), each taken at the cell's centre as element_scale takes it, so that a node on
  // an interface is half of each material, as its volume is. Cut-outs do not count
  // here: their nodes have no bonds. Where every cell has one scale that scale is
  // returned as it is, not as a sum divided.
  KOKKOS_INLINE_FUNCTION double node_scale(const GridDesc& grid, GO g) const {
    if (boxes.extent(0) == 0) return 1.0;
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    const int dim = grid.dim;
    double sum = 0.0, first = -1.0;
    bool same = true;
    int count = 0;
    for (GO ck = dim == 3 ? k - 1 : 0; ck <= k; ++ck)
      for (GO cj = dim >= 2 ? j - 1 : 0; cj <= j; ++cj)
        for (GO ci = i - 1; ci <= i; ++ci) {
          if (ci < 0 || ci >= grid.nx - 1) continue;
          if (dim >= 2 && (cj < 0 || cj >= grid.ny - 1)) continue;
          if (dim == 3 && (ck < 0 || ck >= grid.nz - 1)) continue;
          const double s = cell_zone_scale(grid, ci, cj, ck);
          if (count == 0) first = s;
          same = same && s == first;
          sum += s;
          ++count;
        }
    if (count == 0) return 1.0;  // a grid of one node has no cells
    return same ? first : sum / double(count);
  }

  // The scale every bond of node g shares when all of them (reach: the farthest
  // bond component, in length) lie strictly inside one zone or strictly outside
  // all; -1 when some bond may cross or touch a zone edge. One test per row
  // spares the bulk rows any per-bond work.
  KOKKOS_INLINE_FUNCTION double row_scale(const GridDesc& grid, GO g, double reach) const {
    if (grid.dim == 3) return row_scale_3d(grid, g, reach);
    const double x = grid.x(g), y = grid.y(g);
    for (size_t z = 0; z < boxes.extent(0); ++z) {
      const Box& B = boxes(z);
      const bool inside = x - reach > B.xmin && x + reach < B.xmax &&
                          (grid.dim == 1 || (y - reach > B.ymin && y + reach < B.ymax));
      if (inside) return scale(z);
      const bool apart = x + reach < B.xmin || x - reach > B.xmax ||
                         (grid.dim == 2 && (y + reach < B.ymin || y - reach > B.ymax));
      if (!apart) return -1.0;
    }
    return 1.0;
  }

  // Where the extent [lo, hi] (per axis) lies against zone box B in 3D: strictly
  // inside it, strictly apart from it, or touching or crossing its faces (row_scale_3d
  // and bond_scale_3d).
  enum class Placement { Inside, Apart, Touching };
  KOKKOS_INLINE_FUNCTION static Placement place_3d(const Box& B, const double lo[3], const double hi[3]) {
    const double blo[3] = {B.xmin, B.ymin, B.zmin}, bhi[3] = {B.xmax, B.ymax, B.zmax};
    bool inside = true, apart = false;
    for (int k = 0; k < 3; ++k) {
      inside = inside && lo[k] > blo[k] && hi[k] < bhi[k];
      apart = apart || hi[k] < blo[k] || lo[k] > bhi[k];
    }
    return inside ? Placement::Inside : apart ? Placement::Apart : Placement::Touching;
  }

  KOKKOS_INLINE_FUNCTION double row_scale_3d(const GridDesc& grid, GO g, double reach) const {
    const double p[3] = {grid.x(g), grid.y(g), grid.z(g)};
    const double lo[3] = {p[0] - reach, p[1] - reach, p[2] - reach}, hi[3] = {p[0] + reach, p[1] + reach, p[2] + reach};
    for (size_t z = 0; z < boxes.extent(0); ++z) {
      const Placement where = place_3d(boxes(z), lo, hi);
      if (where == Placement::Inside) return scale(z);
      if (where == Placement::Touching) return -1.0;
    }
    return 1.0;
  }

  // Series mean along the segment between nodes a and b. In 2D a bond may run
  // along a zone's edge (an interface on a grid line): the mean is taken on both
  // sides of the bond, a hair (kCoordinateResolution dx) off its line, and averaged - the two
  // materials then act side by side, as the elements on both sides of that line do.
  KOKKOS_INLINE_FUNCTION double bond_scale(const GridDesc& grid, GO a, GO b) const {
    if (grid.dim == 3) return bond_scale_3d(grid, a, b);
    if (cutouts.count() > 0 && cutouts.bond_cut(grid, a, b)) return 0.0;
    if (boxes.extent(0) == 0) return 1.0;
    const double xa = grid.x(a), ya = grid.y(a), ex = grid.x(b) - xa, ey = grid.y(b) - ya;
    // Most bonds lie strictly inside one zone or strictly outside all: their
    // bounding box says so without clipping (zones do not overlap).
    {
      const double x0 = ex < 0 ? xa + ex : xa, x1 = ex < 0 ? xa : xa + ex;
      const double y0 = ey < 0 ? ya + ey : ya, y1 = ey < 0 ? ya : ya + ey;
      bool near_an_edge = false;
      for (size_t z = 0; z < boxes.extent(0); ++z) {
        const Box& B = boxes(z);
        const bool inside = x0 > B.xmin && x1 < B.xmax && (grid.dim == 1 || (y0 > B.ymin && y1 < B.ymax));
        if (inside) return scale(z);
        const bool apart = x1 < B.xmin || x0 > B.xmax || (grid.dim == 2 && (y1 < B.ymin || y0 > B.ymax));
        near_an_edge = near_an_edge || !apart;
      }
      if (!near_an_edge) return 1.0;
    }
    // Only an axis-parallel bond can lie along an edge: the others need one mean.
    if (grid.dim == 1 || (ex != 0.0 && ey != 0.0)) return series_mean(grid.dim, xa, ya, ex, ey);
    const double len = Kokkos::Experimental::sqrt(ex * ex + ey * ey), h = kCoordinateResolution * grid.dx;
    const double nx = -ey / len * h, ny = ex / len * h;
    return 0.5 * (series_mean(2, xa + nx, ya + ny, ex, ey) + series_mean(2, xa - nx, ya - ny, ex, ey));
  }

  // 3D. A bond may lie in a zone's face plane or along its edge line only where a
  // component of the bond is zero: the mean is taken a hair off the bond on both
  // sides of each such axis (2 or 4 samples) and averaged, so that the materials
  // around it act side by side as the elements there do.
  KOKKOS_INLINE_FUNCTION double bond_scale_3d(const GridDesc& grid, GO a, GO b) const {
    if (cutouts.count() > 0 && cutouts.bond_cut(grid, a, b)) return 0.0;
    if (boxes.extent(0) == 0) return 1.0;
    const double p[3] = {grid.x(a), grid.y(a), grid.z(a)};
    const double e[3] = {grid.x(b) - p[0], grid.y(b) - p[1], grid.z(b) - p[2]};
    double lo[3], hi[3];  // the bond's bounding box
    for (int k = 0; k < 3; ++k) lo[k] = e[k] < 0 ? p[k] + e[k] : p[k], hi[k] = e[k] < 0 ? p[k] : p[k] + e[k];
    bool near_an_edge = false;
    for (size_t z = 0; z < boxes.extent(0); ++z) {
      const Placement where = place_3d(boxes(z), lo, hi);
      if (where == Placement::Inside) return scale(z);
      near_an_edge = near_an_edge || where == Placement::Touching;
    }
    if (!near_an_edge) return 1.0;
    const double h = kCoordinateResolution * grid.dx;
    int axes[3], n_flat = 0;  // the axes the bond has no component along
    for (int k = 0; k < 3; ++k)
      if (e[k] == 0.0) axes[n_flat++] = k;
    const int samples = n_flat >= 2 ? 4 : n_flat == 1 ? 2 : 1;  // n_flat = 3 is no bond
    double sum = 0.0;
    for (int m = 0; m < samples; ++m) {
      double q[3] = {p[0], p[1], p[2]};
      for (int f = 0; f < n_flat && f < 2; ++f) q[axes[f]] += ((m >> f) & 1) ? h : -h;
      sum += series_mean_3d(q, e);
    }
    return sum / double(samples);
  }

  KOKKOS_INLINE_FUNCTION double series_mean_3d(const double q[3], const double e[3]) const {
    double compliance = 1.0;
    for (size_t z = 0; z < boxes.extent(0); ++z) {
      const double f = segment_fraction_in_box(boxes(z), 3, q[0], q[1], e[0], e[1], q[2], e[2]);
      compliance += f * (1.0 / scale(z) - 1.0);
    }
    return 1.0 / compliance;
  }

  KOKKOS_INLINE_FUNCTION double series_mean(int dim, double xa, double ya, double ex, double ey) const {
    double compliance = 1.0;  // sum of fractions / scales, starting from all-base
    for (size_t z = 0; z < boxes.extent(0); ++z) {
      const double f = segment_fraction_in_box(boxes(z), dim, xa, ya, ex, ey);
      compliance += f * (1.0 / scale(z) - 1.0);
    }
    return 1.0 / compliance;
  }
};

}  // namespace fempd
