// Bond failure by critical stretch (prototype microelastic brittle material, Silling
// and Askari 2005): a bond breaks when its stretch exceeds s0. The stretch is the
// linearised one the stiffness uses (bond_law.hpp), s = e . (u_j - u_i) / |xi|, so
// that s_ij and s_ji are the same double and both halves of a bond break together
// on any rank. Only bonds whose two ends are PD may break (the FEM side keeps no
// bond state: model/crack_checks.hpp).
#pragma once

#include "bond_state.hpp"
#include "column_layout.hpp"
#include "lps_law.hpp"

namespace fempd::pd {

// The linearised stretch of a bond (partner column lc, stencil entry e, length r)
// under the displacement u_col on the column layout.
KOKKOS_INLINE_FUNCTION double bond_stretch(const GridDesc& grid, const DeviceView<const double*>& u_col, LO own,
                                           LO lc, const StencilEntry& e, double r) {
  const int dim = grid.dim;
  double s = (double(e.di) * grid.dx / r) * (u_col(lc * dim) - u_col(own * dim));
  if (dim >= 2) s += (double(e.dj) * grid.dx / r) * (u_col(lc * dim + 1) - u_col(own * dim + 1));
  if (dim == 3) s += (double(e.dk) * grid.dx / r) * (u_col(lc * dim + 2) - u_col(own * dim + 2));
  return s / r;
}

struct StretchInput {
  GridDesc grid;
  GO n0 = 0;
  NeighborList families;                // with factors (bond_state.hpp)
  DeviceView<StencilEntry*> stencil;
  RegionMap regions;                    // which partners are PD
  ColumnLayout columns;                 // where each partner's u sits in u_col
  DeviceView<const double*> u_col;      // displacement on the column layout (owned, then ghosts)
};

// Over this rank's intact bonds: the largest s / s0 of those that may break, and of
// those with a FEM end (which may not).
struct StretchPeak {
  double breakable = 0, fem_end = 0;
};
StretchPeak peak_stretch_ratio(const StretchInput& in, double s0);

// Over this rank's intact bonds between PD nodes: how many have |s / s0 - 1| < margin.
// A breaking decision taken from an inexact u (a re-solve at fracture.round_tolerance,
// src/app/load_stepping.cpp) is the exact u's when this is 0 everywhere and the
// stretch error is below the margin.
long long count_stretch_ratios_near_one(const StretchInput& in, double s0, double margin);

// Over this rank's intact bonds between PD nodes: the largest change of s / s0 that
// adding `change_col` (on the column layout) to in.u_col makes, relative to
// max(1, |s / s0|) (stretch is linear in u): how far from its value a bond's ratio
// may be, on the scale of the decision at 1 (a bond at 10 s0 needs an error of 9 to
// unbreak).
double peak_stretch_ratio_change(const StretchInput& in, const DeviceView<const double*>& change_col, double s0);

// Breaks (factor = 0) every intact bond between PD nodes whose s / s0 is at least
// `ratio_floor` (> 1: exceeding s0; or the global peak, to break only the most
// stretched). Returns the bonds broken on this rank ((node, member) pairs).
long long break_stretched_bonds(const StretchInput& in, double s0, double ratio_floor);

// Energy released by breaking an intact bond at stretch s0, summed over the bonds
// crossing a straight cut between two rows of an infinite grid, per unit length
// of cut and unit thickness: 1/2 c s0^2 t dx^4 sum_{dj > 0} dj |xi|/dx beta (2D);
// what G0 is in the continuum (docs/theory.md, "Critical stretch").
double cut_energy_2d(const DeviceView<StencilEntry*>& stencil, double c, double s0, double thickness, double dx);

// The same in 3D, per unit area of a plane cut between two node planes (dk > 0 crosses
// it; the stencil's symmetry makes every axis alike): dk / dx^2 pairs of each offset
// per unit area, each storing 1/2 c s0^2 |xi| (dx^3)^2 beta, so
// 1/2 c s0^2 dx^5 sum_{dk > 0} dk |xi|/dx beta; against G0 = 6 E s0^2 delta / 5 with
// c = 12 E / (pi delta^4) (docs/theory.md, "Critical stretch").
double cut_energy_3d(const DeviceView<StencilEntry*>& stencil, double c, double s0, double dx);

// The same for the state-based model (lps_law.hpp), per unit cut area: every bond
// crossing the cut at stretch s0, every other bond unstretched, in the whole
// horizons of an infinite grid: the pair energy of the crossing bonds and the
// dilatation energy A / (2 d) theta^2 V of each node whose horizon the cut crosses.
// node_volume V; cut_area: the cut's area per node column (t dx in 2D, A in 1D).
double lps_cut_energy(const DeviceView<StencilEntry*>& stencil, const LpsMaterial& mat, int dim, double s0,
                      double node_volume, double cut_area, double dx);

}  // namespace fempd::pd
