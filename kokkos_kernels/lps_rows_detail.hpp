// Internals of the state-based rows, shared by their assembly (lps_rows.cpp) and
// their matrix-free operator (lps_matrix_free.cpp): the row kernel and its setup.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "coupled_rows_detail.hpp"
#include "equilibrium_kernels.hpp"
#include "kernel_error.hpp"
#include "host_vector.hpp"
#include "lps_rows.hpp"
#include "partial_volume.hpp"

namespace fempd::detail {

// A row's blocks are summed in a box of the offsets within two stencil radii of its
// node, on the stack: 29 x 29 blocks at most (stencil radius 7, m <= 6; the scene
// loader refuses more with LPS), 27 KB in 2D.
constexpr int kMaxRadius = 7;
constexpr int kMaxSide = 4 * kMaxRadius + 1;

// One stencil offset with what every row needs of it, computed once (lps_law.hpp):
// the unit vector n, the pair factor w beta V^2, the dilatation factor w beta V^2 r
// (times n: the vector d of a held bond) and the gradient factor d w beta V r (times
// n / m_j: d theta_j / d u_k).
struct LpsOffset {
  int di, dj;
  int box_step;  // di + side dj: the offset's step in a row's box
  double n0, n1;
  double pair, dilatation, gradient;
  double volume_moment;  // w beta V r^2: the offset's share of a weighted volume
};

template <int Dim>
struct LpsRowKernel {
  GridDesc grid;
  GO n0, n1;
  DeviceView<LpsOffset*> offsets;
  DeviceView<int*> bulk_pattern;  // box entries of a row far from the grid's edges, ascending
  DeviceView<GO*> bulk_delta;     // their global-id offsets from the row node
  DeviceView<double* [4]> bulk_values;  // that row's blocks, per pattern entry (the same for all)
  double m_bulk = 0.0;            // the weighted volume of a whole horizon
  DeviceView<double*> m_window;   // weighted volumes of nodes [m_lo, ...)
  GO m_lo;
  RegionMap regions;
  pd::LpsMaterial mat;
  // Bonds with a state: their factors over the partners' range, and which owned rows
  // have an intact neighbourhood (their own and their partners' bonds), as bulk needs.
  bool has_state = false;
  pd::BondWindow bonds;
  DeviceView<std::uint8_t*> whole_rows;
  CouplingRule rule;
  int R2, side;  // two stencil radii; the box's side

  static constexpr int kBoxSize = Dim == 1 ? kMaxSide : kMaxSide * kMaxSide;

  // Entries of the box in use (the arrays are sized for the largest radius).
  KOKKOS_INLINE_FUNCTION int box_entries() const { return Dim == 1 ? side : side * side; }
  KOKKOS_INLINE_FUNCTION int box(int oi, int oj) const { return (oi + R2) + (Dim == 1 ? 0 : side * (oj + R2)); }
  KOKKOS_INLINE_FUNCTION double m_of(GO g) const { return m_window(g - m_lo); }

  // A coupled row whose partners' horizons all lie inside the grid, with every bond
  // in them intact: every partner is held, every weighted volume is m_bulk, theta_i's
  // and each theta_j's own terms vanish (their factors sum to zero over a whole
  // horizon), and the columns are bulk_pattern. In one material (what lps_rows.hpp
  // takes) all such rows are the same: they are computed once, into bulk_values, and
  // copied.
  KOKKOS_INLINE_FUNCTION bool bulk(GO g) const {
    if (rule.complement() || (has_state && !whole_rows(g - n0))) return false;
    const GO i = grid.ix(g), j = grid.iy(g);
    return i >= R2 && i + R2 < grid.nx && (Dim == 1 || (j >= R2 && j + R2 < grid.ny));
  }

  // The row of node g: flags of the box entries it touches (unless Bulk) and, when
  // Values, their blocks K_g,k (K u = -V_g F_g). Broken bonds touch their entries
  // too (with nothing), so that the graph is the intact one.
  template <bool Values, bool Bulk>
  KOKKOS_INLINE_FUNCTION void row(GO g, bool touched[], double blk[][2][2]) const {
    const GO i = grid.ix(g), j = grid.iy(g);
    const int self = box(0, 0), n_off = int(offsets.extent(0));
    // The factor of bond (node, offset s): 1 unless bonds have a state.
    auto mu = [&](GO node, int s) { return Bulk || !Values || !has_state ? 1.0 : bonds(node, s); };
    auto add = [&](int p, double b00, double b01, double b10, double b11) {
      if constexpr (!Bulk) touched[p] = true;
      if constexpr (Values) blk[p][0][0] += b00, blk[p][0][1] += b01, blk[p][1][0] += b10, blk[p][1][1] += b11;
    };
    auto inside = [&](GO ii, GO jj) { return Bulk || grid.inside(ii, jj); };
    if constexpr (!Bulk) touched[self] = true;
    const double m_i = Bulk ? m_bulk : m_of(g), a_i = mat.A / m_i, b_i = mat.B / m_i;
    double D[2] = {0.0, 0.0};  // sum over held bonds of a_i d_ij: the theta_i term's direction
    bool any = false;
    for (int s = 0; s < n_off; ++s) {
      const LpsOffset& e = offsets(s);
      if (!inside(i + e.di, j + e.dj)) continue;
      const GO pj = Bulk ? 0 : grid.node(i + e.di, j + e.dj);
      if (!Bulk && rule.partners_must_be_pd() && !regions.is_pd(pj)) continue;
      any = true;
      const int pb = self + e.box_step;
      const double m_j = Bulk ? m_bulk : m_of(pj), a_j = mat.A / m_j, mu_ij = mu(g, s);
      // Pair term (b_i + b_j) w beta V^2 n n^T (u_j - u_i).
      if constexpr (Values) {
        const double kp = mu_ij * (b_i + mat.B / m_j) * e.pair;
        const double p00 = kp * e.n0 * e.n0, p01 = kp * e.n0 * e.n1, p11 = kp * e.n1 * e.n1;
        add(pb, -p00, -p01, -p01, -p11);
        add(self, p00, p01, p01, p11);
      } else {
        add(pb, 0, 0, 0, 0);
      }
      // Dilatation terms: d = w beta V^2 r n times a_i theta_i and a_j theta_j; the
      // latter's gradient is sum_k mu_jk (grad_k / m_j) n_jk (u_k - u_j).
      const double d0 = mu_ij * e.dilatation * e.n0, d1 = mu_ij * e.dilatation * e.n1;
      D[0] += a_i * d0, D[1] += a_i * d1;
      const double g0 = a_j / m_j * d0, g1 = a_j / m_j * d1;
      double sum_c0 = 0.0, sum_c1 = 0.0;
      for (int s2 = 0; s2 < n_off; ++s2) {
        const LpsOffset& f = offsets(s2);
        if (!inside(i + e.di + f.di, j + e.dj + f.dj)) continue;
        const double mu_jk = mu(pj, s2), c0 = mu_jk * f.gradient * f.n0, c1 = mu_jk * f.gradient * f.n1;
        if constexpr (!Bulk) sum_c0 += c0, sum_c1 += c1;
        add(pb + f.box_step, -g0 * c0, -g0 * c1, -g1 * c0, -g1 * c1);
      }
      if constexpr (!Bulk) add(pb, g0 * sum_c0, g0 * sum_c1, g1 * sum_c0, g1 * sum_c1);
    }
    if (Bulk || !any) return;
    double sum_c0 = 0.0, sum_c1 = 0.0;
    const double h0 = D[0] / m_i, h1 = D[1] / m_i;
    for (int s2 = 0; s2 < n_off; ++s2) {
      const LpsOffset& f = offsets(s2);
      if (!inside(i + f.di, j + f.dj)) continue;
      const double mu_ik = mu(g, s2), c0 = mu_ik * f.gradient * f.n0, c1 = mu_ik * f.gradient * f.n1;
      sum_c0 += c0, sum_c1 += c1;
      add(self + f.box_step, -h0 * c0, -h0 * c1, -h1 * c0, -h1 * c1);
    }
    add(self, h0 * sum_c0, h0 * sum_c1, h1 * sum_c0, h1 * sum_c1);
  }

  // Any row's flags and blocks (the general path: edge rows, complement rows), into
  // the caller's arrays, cleared here.
  KOKKOS_INLINE_FUNCTION void general_row(GO g, bool touched[], double blk[][2][2]) const {
    for (int p = 0; p < box_entries(); ++p) {
      touched[p] = false;
      blk[p][0][0] = blk[p][0][1] = blk[p][1][0] = blk[p][1][1] = 0.0;
    }
    row<true, false>(g, touched, blk);
  }

  // The touched entries in increasing global id, as (box index, node).
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_touched(GO g, const bool touched[], F&& f) const {
    const GO i = grid.ix(g), j = grid.iy(g);
    const int oj_hi = Dim == 1 ? 0 : R2;
    for (int oj = -oj_hi; oj <= oj_hi; ++oj)
      for (int oi = -R2; oi <= R2; ++oi) {
        const int p = box(oi, oj);
        if (touched[p]) f(p, grid.node(i + oi, j + oj));
      }
  }
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_bulk_entry(GO g, F&& f) const {
    for (size_t q = 0; q < bulk_pattern.extent(0); ++q) f(bulk_pattern(q), g + bulk_delta(q));
  }
};

// The offsets' table and the bulk pattern, on the host (a few hundred entries).
// The offsets' table on the host; `side` is the row box's (box_step).
template <int Dim>
std::vector<LpsOffset> lps_offset_table(const CoupledRowsInput& in, int side) {
  const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), in.stencil);
  const double dx = in.grid.dx, V = in.node_volume;
  std::vector<LpsOffset> table;
  for (size_t s = 0; s < st.extent(0); ++s) {
    const pd::StencilEntry& e = st(s);
    const double r = e.s * dx, w = pd::lps_influence(r);
    LpsOffset o;
    o.di = e.di;
    o.dj = e.dj;
    o.box_step = e.di + (Dim == 1 ? 0 : side * e.dj);
    o.n0 = e.di * dx / r;
    o.n1 = Dim == 2 ? e.dj * dx / r : 0.0;
    o.pair = w * e.beta * V * V;
    o.dilatation = o.pair * r;
    o.gradient = double(in.lps.theta_factor) * w * e.beta * V * r;
    o.volume_moment = pd::lps_influence(r) * e.beta * V * r * r;  // as lps_weighted_volumes sums it
    table.push_back(o);
  }
  return table;
}

template <int Dim>
void set_offsets(LpsRowKernel<Dim>& k, const CoupledRowsInput& in) {
  const std::vector<LpsOffset> table = lps_offset_table<Dim>(in, k.side);
  std::vector<char> in_pattern(size_t(k.box_entries()), 0);
  const int self = k.box(0, 0);
  in_pattern[size_t(self)] = 1;
  for (const LpsOffset& a : table) {
    in_pattern[size_t(self + a.box_step)] = 1;
    for (const LpsOffset& b : table) in_pattern[size_t(self + a.box_step + b.box_step)] = 1;
  }
  std::vector<int> pattern;
  std::vector<GO> delta;
  for (int p = 0; p < k.box_entries(); ++p)
    if (in_pattern[size_t(p)]) {
      pattern.push_back(p);
      delta.push_back(GO(p % k.side - k.R2) + (Dim == 1 ? 0 : GO(p / k.side - k.R2) * in.grid.nx));
    }
  k.offsets = to_device("fempd::lps::offsets", table);
  k.bulk_pattern = to_device("fempd::lps::bulk_pattern", pattern);
  k.bulk_delta = to_device("fempd::lps::bulk_delta", delta);
  // m of a whole horizon, summed as lps_weighted_volumes sums it.
  k.m_bulk = 0.0;
  for (const LpsOffset& o : table) k.m_bulk += o.volume_moment;
  // The bulk row, once (a single-iteration kernel: the row function is device code).
  k.bulk_values = DeviceView<double* [4]>("fempd::lps::bulk_values", pattern.size());
  const LpsRowKernel<Dim> kernel = k;
  Kokkos::parallel_for(
      "fempd::lps::bulk_row", RangePolicy(0, 1), KOKKOS_LAMBDA(const GO) {
        constexpr int kBox = LpsRowKernel<Dim>::kBoxSize;
        double blk[kBox][2][2];
        for (int p = 0; p < kernel.box_entries(); ++p) blk[p][0][0] = blk[p][0][1] = blk[p][1][0] = blk[p][1][1] = 0.0;
        kernel.template row<true, true>(0, nullptr, blk);
        for (size_t q = 0; q < kernel.bulk_pattern.extent(0); ++q)
          for (int c = 0; c < 4; ++c) kernel.bulk_values(q, c) = blk[kernel.bulk_pattern(q)][c / 2][c % 2];
      });
}

// Which owned rows have every bond of their node and of its partners intact.
template <int Dim>
DeviceView<std::uint8_t*> intact_neighbourhoods(const LpsRowKernel<Dim>& k) {
  const pd::BondWindow w = k.bonds;
  const GridDesc grid = k.grid;
  const auto offsets = k.offsets;
  const int n_off = int(offsets.extent(0));
  DeviceView<std::uint8_t*> intact("fempd::lps::intact_family", size_t(w.hi - w.lo));
  Kokkos::parallel_for(
      "fempd::lps::intact_families", RangePolicy(0, w.hi - w.lo), KOKKOS_LAMBDA(const GO q) {
        bool all = true;
        for (int s = 0; s < n_off; ++s) all = all && w.factor(q * w.width + s) != 0.0;
        intact(q) = all ? 1 : 0;
      });
  const GO n0 = k.n0, n_owned = k.n1 - k.n0;
  DeviceView<std::uint8_t*> whole("fempd::lps::whole_rows", size_t(n_owned));
  Kokkos::parallel_for(
      "fempd::lps::whole_rows", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g);
        bool all = intact(g - w.lo) != 0;
        for (int s = 0; s < n_off && all; ++s) {
          const LpsOffset& e = offsets(s);
          if (grid.inside(i + e.di, j + e.dj)) all = intact(grid.node(i + e.di, j + e.dj) - w.lo) != 0;
        }
        whole(n) = all ? 1 : 0;
      });
  return whole;
}

// The kernel for the rows of `in` (in.state_based), with its tables, the weighted
// volumes of the nodes within one horizon of the owned ones and their bonds' state.
template <int Dim>
LpsRowKernel<Dim> make_lps_kernel(const CoupledRowsInput& in) {
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const int R = pd::stencil_radius(in.horizon_ratio);
  if (R > kMaxRadius)
    throw KernelError("state-based rows support m <= 6 (stencil radius " + std::to_string(kMaxRadius) +
                                "), got m = " + std::to_string(in.horizon_ratio));
  LpsRowKernel<Dim> k;
  k.grid = grid;
  k.n0 = n0;
  k.n1 = n1;
  k.regions = in.regions;
  k.mat = in.lps;
  k.rule = in.rule;
  k.R2 = 2 * R;
  k.side = 4 * R + 1;
  set_offsets(k, in);
  // Weighted volumes of the nodes within one horizon of the owned ones.
  const NodeRange partners = lps_partner_range(grid, in.horizon_ratio, n0, n_owned);
  k.m_lo = partners.lo;
  k.m_window = lps_weighted_volumes(in, partners.lo, partners.hi);
  k.has_state = !in.bond_window.empty();
  if (k.has_state) {
    const pd::BondWindow& w = in.bond_window;
    if (w.lo > partners.lo || w.hi < partners.hi || w.width != int(k.offsets.extent(0)))
      throw std::logic_error("fempd: the bond window does not cover the state-based rows' partners");
    k.bonds = w;
    k.whole_rows = intact_neighbourhoods(k);
  }
  return k;
}

// Marks the columns of every owned row in a new column layout and, when node_ptr is
// given, stores each row node's column count at node_ptr(n + 1).
template <int Dim>
ColumnLayout lps_mark_columns(const LpsRowKernel<Dim>& k, const CoupledRowsInput& in,
                              const DeviceView<size_t*>& node_ptr) {
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const RowRules rules(in);
  const GO reach = column_reach(grid, in.horizon_ratio, true, true);
  ColumnLayout cols = make_column_window(n0, n_owned, grid.num_nodes(), reach);
  const auto marks = cols.marks;
  const GO lo = cols.lo;
  const bool counting = node_ptr.extent(0) > 0;
  const size_t bulk_count = k.bulk_pattern.extent(0);
  constexpr int kBox = LpsRowKernel<Dim>::kBoxSize;
  Kokkos::parallel_for(
      "fempd::lps::count_columns", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        ColumnMarker mark{marks.data(), lo, n0, n1, g - n0 < reach || n1 - g <= reach};
        if (rules.bond_row(n) && k.bulk(g)) {
          if (mark.edge_row) k.for_each_bulk_entry(g, [&](int, GO col) { mark(col); });
          mark.count = bulk_count;
        } else if (rules.bond_row(n)) {
          bool touched[kBox];
          for (int p = 0; p < k.box_entries(); ++p) touched[p] = false;
          k.template row<false, false>(g, touched, nullptr);
          k.for_each_touched(g, touched, [&](int, GO col) { mark(col); });
        } else {
          for_each_box_node(grid, g, [&](int, GO col) { mark(col); });
        }
        if (counting) node_ptr(n + 1) = mark.count;
      });
  finalize_column_layout(cols);
  return cols;
}

}  // namespace fempd::detail
