// The state of the PD bonds, stored with the families (NeighborList::factor): one
// stiffness factor per bond, 1 intact, 0 broken, times the series-mean modulus scale
// of the material zones the bond runs through (material_zones.hpp). Every row
// traversal multiplies a bond's block by it, so a new factor and the values-only
// refill (coupled_csr.hpp) give the new matrix on the same graph.
//
// Pre-cracks are line segments: a bond is broken when it crosses one. Node damage
// is phi = 1 - sum_j mu_j beta_j V / sum_j beta_j V over the family (mu = 1 intact,
// 0 broken; beta the partial-volume factor), 0 for an intact family and for FEM nodes.
#pragma once

#include "compensated_sum.hpp"
#include "material_zones.hpp"
#include "neighbor_list.hpp"

namespace fempd::pd {

// A crack segment (x0, y0) -> (x1, y1). on_line: how near (a length) a point must be
// to a line to count as on it. Node coordinates carry round-off (x0 + i dx), so a node
// on the crack's line, or a bond through a crack's end point, would otherwise fall on
// one side or the other by the sign of that round-off, and mirror images of one bond
// differently: a symmetric pre-crack came out asymmetric at its tips. make_crack
// sets it to the grid's region tolerance (kOnGridTolerance dx, or the coordinates'
// resolution where that is coarser: grid.hpp).
struct CrackSegment {
  double x0, y0, x1, y1;
  double on_line = 0.0;
};

inline CrackSegment make_crack(double x0, double y0, double x1, double y1, const GridDesc& grid) {
  return {x0, y0, x1, y1, region_tolerance(grid)};
}

// The sign of a cross product whose length factor is `length`: 0 within on_line.
KOKKOS_INLINE_FUNCTION int side(double cross, double length, double on_line) {
  const double t = on_line * length;
  return cross > t ? 1 : cross < -t ? -1 : 0;
}

// Which side of the crack's line (x0, y0) -> (x1, y1) a point lies on: true on the
// left or on the line. A node on the line counts as left, so each node has one side
// whatever bond is tested, and a crack drawn through a row of nodes leaves no bond
// across it intact (it acts as a crack a hair to the right of that row).
KOKKOS_INLINE_FUNCTION bool left_of(const CrackSegment& c, double x, double y) {
  const double cx = c.x1 - c.x0, cy = c.y1 - c.y0;
  return side(cx * (y - c.y0) - cy * (x - c.x0), Kokkos::Experimental::sqrt(cx * cx + cy * cy), c.on_line) >= 0;
}

// A bond a -> b crosses the crack when its ends lie on two sides of the crack's line
// and the crack's ends lie on two sides of (or on) the bond's line: the segments meet,
// the crack's end points included (a bond through an end point is cut).
KOKKOS_INLINE_FUNCTION bool bond_crosses(const CrackSegment& c, double xa, double ya, double xb, double yb) {
  if (left_of(c, xa, ya) == left_of(c, xb, yb)) return false;
  const double ex = xb - xa, ey = yb - ya, len = Kokkos::Experimental::sqrt(ex * ex + ey * ey);
  const int s0 = side(ex * (c.y0 - ya) - ey * (c.x0 - xa), len, c.on_line);
  const int s1 = side(ex * (c.y1 - ya) - ey * (c.x1 - xa), len, c.on_line);
  return s0 * s1 <= 0;
}

// The factor of every bond of `list` (owned nodes from n0): zone scale (bond_scale,
// or the row's shared scale: reach is the farthest bond component, as
// MaterialZones::row_scale takes it), times 0 where a crack crosses the bond.
// Empty when there are neither zones nor cracks (every factor 1), unless the bonds
// must keep a state anyway (stateful: they may break under load).
DeviceView<double*> bond_factors(const GridDesc& grid, GO n0, const NeighborList& list,
                                 const MaterialZones& zones, double reach,
                                 const DeviceView<CrackSegment*>& cracks, bool stateful = false);

// The PD region grew (src/model/region_growth.hpp): the state of `from`'s bonds
// written into `to`, the same owned nodes' new families. A node PD in both has the
// same family in the same order (a family depends on the stencil and the cut-outs,
// not on the regions: neighbor_list.cpp), so its factors are copied as they are; a
// node new to the PD region keeps the factors `to` was built with. Returns the
// number of nodes whose families differ in length or members (0 unless the caller
// broke that rule; those nodes are left as built).
long long carry_bond_factors(const NeighborList& from, const NeighborList& to);
// The same for any value per bond (a softening bond's largest stretch, say:
// bond_softening.hpp): from_values of `from`'s bonds into to_values of `to`'s.
long long carry_bond_values(const NeighborList& from, const NeighborList& to,
                            const DeviceView<const double*>& from_values, const DeviceView<double*>& to_values);

// phi of each owned node (see above); all zeros without factors.
DeviceView<double*> node_damage(const NeighborList& list, const DeviceView<StencilEntry*>& stencil);

// How much crack the broken bonds make. Each broken (node, member) pair of `list`
// counts |xi| / dx beta, its share of the energy a bond holds at s0 (1/2 c s0^2 |xi|
// beta V^2, docs/theory.md "Critical stretch") up to a constant; this rank's sum,
// compensated so that the ranks' total does not depend on how they split the bonds.
DoubleDouble broken_bond_measure(const NeighborList& list, const DeviceView<StencilEntry*>& stencil);

// sum over the stencil's offsets that cross a cut normal to the last axis (di > 0 in
// 1D, dj > 0 in 2D, dk > 0 in 3D) of that component times |xi| / dx beta: how many node
// rows (planes) each offset's bonds span across the cut, weighted as broken_bond_measure
// weights them. The cut's bond measure below and its energy at s0 (bond_failure.hpp)
// are this sum scaled.
double cut_crossing_sum(const DeviceView<StencilEntry*>& stencil, int dim);

// The same sum over the bonds a straight cut crosses in an infinite grid, per unit of
// cut: in 2D between two rows, per unit length (2 sum_{dj > 0} dj |xi|/dx beta / dx,
// both ends of each bond); in 3D between two node planes, per unit area (dk, dx^2);
// in 1D one cut (di). broken / this is the length (2D) or area (3D) of the straight
// crack that would break the same bonds: exact for a straight crack between rows far
// from its ends and the body's edges, more where damage spreads off the path.
double cut_bond_measure(const DeviceView<StencilEntry*>& stencil, int dim, double dx);

// The bond factors of the nodes [lo, hi) as a dense table, one entry per stencil
// offset s: what state-based rows read, since a row's dilatations take its partners'
// bonds too, ghost nodes' included (src/model/bond_window.hpp fills the ghosts from
// their owners). A FEM node's bonds, and every bond with a FEM end, are 1: they
// never break (model/crack_checks.hpp, bond_failure.hpp). Empty: every bond intact.
struct BondWindow {
  DeviceView<double*> factor;  // (g - lo) * width + s
  GO lo = 0, hi = 0;
  int width = 0;               // the stencil's offsets

  bool empty() const { return factor.extent(0) == 0; }
  KOKKOS_INLINE_FUNCTION bool holds(GO g) const { return g >= lo && g < hi; }
  KOKKOS_INLINE_FUNCTION double operator()(GO g, int s) const { return factor((g - lo) * width + s); }
};

// A window over [lo, hi) for the stencil's offsets, every factor 1.
BondWindow make_bond_window(GO lo, GO hi, int width);

// Sets to 0 the window's bonds that cut-outs cut (cutouts.hpp): the families never
// hold them, so no copy from a list reaches them, and a state-based row must read
// them as absent, for FEM nodes too. reach: the farthest offset component, in length.
void cut_bonds_in_window(const BondWindow& window, const GridDesc& grid, const DeviceView<StencilEntry*>& stencil,
                         double reach, const Cutouts& cutouts);

// Copies the factors of the list's nodes (owned from n0) that the window holds into
// it; FEM nodes' entries, and those of nodes the list does not have, stay as they are.
void copy_owned_bonds(const NeighborList& list, GO n0, const BondWindow& window);

}  // namespace fempd::pd
