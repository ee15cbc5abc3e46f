// The surface correction of bond-based PD (the energy method: Madenci and Oterkus,
// "Peridynamic Theory and Its Applications", 2014, section 4.2; compared with other
// corrections by Le and Bobaru, Comput. Mech. 61, 2018). docs/theory.md, "The surface
// correction", derives it.
//
// fempd's nodes lie on the body's faces, shared with the finite elements, so a node on
// a face stands for the part of its cell inside the body: w_i V, with w_i the fraction
// of the 2^dim cells around it that are in the body (1/2 on a face, 1/4 at a 2D
// corner, 3/4 at a re-entrant one). Uncorrected, every node is a whole cell, so the PD
// body is half a spacing larger than the domain on every side, while its nodes near a
// face miss part of their families and store less energy: two errors of opposite
// sign (docs/theory.md, "The surface correction", has what each does alone).
//
// The correction takes both. Per node i and axis a, the energy a uniform stretch eps
// along a stores in i's bonds is proportional to
//   D_i^a = sum_j w_j beta_ij (n_a)^4 |xi|,   n = xi / |xi|
// (a bond's energy is c s^2 |xi| beta w_i w_j V^2 / 4 with s = eps n_a^2, half to
// each end), and g_i^a = D_bulk^a / D_i^a restores the bulk's energy per unit of i's
// volume. A bond takes the mean of its ends' factors per axis, G^a = (g_i^a + g_j^a)
// / 2, combined over its direction as the ellipsoid G = (sum_a (n_a / G^a)^2)^(-1/2)
// (the energy method: Madenci and Oterkus, "Peridynamic Theory and Its
// Applications", 2014, section 4.2, whose nodes sit at cell centres; Le and Bobaru,
// Comput. Mech. 61, 2018, compare it with other corrections), and its stiffness is
// scaled by w_i w_j G. The factor is symmetric in i and j, so K stays symmetric. In 1D
// the energy of a uniform stretch is then exactly the bulk density times the domain's
// volume: sum_i sum_j (g_i + g_j) / 2 w_i w_j e_ij = sum_i g_i w_i D_i = sum_i w_i
// D_bulk (e_ij = e_ji). It does not make the uniform stretch an equilibrium: a family
// cut by a face stays lopsided, and a node near it keeps a force under that stretch.
//
// The factors come from the geometry alone (the grid's bounds and the cut-outs, not the
// regions or the cracks): a pre-crack or a broken bond is damage, not a surface, and a
// PD region that grows keeps its bonds' factors (bond_state.hpp, carry_bond_factors).
// They are folded into the bonds' state once, when the families are built; the
// complement rows, which walk the stencil instead of families, read them here.
#pragma once

#include "cutouts.hpp"
#include "neighbor_list.hpp"

namespace fempd::pd {

// g^a and w of the nodes [lo, hi); empty: no correction.
struct SurfaceFactors {
  GO lo = 0;
  DeviceView<double**> g;  // (node - lo, axis) for g^a, (node - lo, 3) for w

  bool empty() const { return g.extent(0) == 0; }

  // The factor w_a w_b G of the bond from node a to node b, stencil offset st
  // (a -> b). 1 exactly where both ends are whole cells with whole families.
  KOKKOS_INLINE_FUNCTION double bond(const GridDesc& grid, GO a, GO b, const StencilEntry& st) const {
    const int dim = grid.dim;
    bool bulk = g(a - lo, 3) == 1.0 && g(b - lo, 3) == 1.0;
    for (int x = 0; x < dim; ++x) bulk = bulk && g(a - lo, x) == 1.0 && g(b - lo, x) == 1.0;
    if (bulk) return 1.0;
    const double d[3] = {double(st.di), double(st.dj), double(st.dk)};
    double r2 = 0.0;
    for (int x = 0; x < dim; ++x) r2 += d[x] * d[x];
    double sum = 0.0;  // sum_a (n_a / G^a)^2
    for (int x = 0; x < dim; ++x) {
      if (d[x] == 0.0) continue;  // an axis the bond has no component along
      const double G = 0.5 * (g(a - lo, x) + g(b - lo, x));
      sum += d[x] * d[x] / (r2 * G * G);
    }
    return g(a - lo, 3) * g(b - lo, 3) / Kokkos::Experimental::sqrt(sum);
  }
};

// The factors of nodes [lo, hi) on `grid`, whose families are the stencil's offsets
// that stay on the grid and that no cut-out cuts (neighbor_list.hpp). Nodes farther
// than the stencil's reach plus a spacing from every face and cut-out get 1 without a
// sum.
SurfaceFactors surface_factors(const GridDesc& grid, const DeviceView<StencilEntry*>& stencil, const Cutouts& cutouts,
                               GO lo, GO hi);

// Multiplies every bond factor of `list` (owned nodes from n0; the factors must exist)
// by its surface factor.
void apply_surface_factors(const GridDesc& grid, GO n0, const NeighborList& list,
                           const DeviceView<StencilEntry*>& stencil, const SurfaceFactors& factors);

}  // namespace fempd::pd
