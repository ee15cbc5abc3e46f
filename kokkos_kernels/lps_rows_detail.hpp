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
// node, on the stack: in 2D 29 x 29 blocks at most (stencil radius 7, m <= 6; the
// scene loader refuses more with LPS), 27 KB; in 3D 17^3 blocks of 3 x 3 (radius 4,
// m <= 3), 354 KB.
constexpr int kMaxRadius = 7;
constexpr int kMaxSide = 4 * kMaxRadius + 1;
constexpr int kMaxRadius3D = 4;
constexpr int kMaxSide3D = 4 * kMaxRadius3D + 1;

// Grid queries at integer coordinates for a grid of dimension Dim; the third
// coordinate is 0 below 3D.
template <int Dim>
KOKKOS_INLINE_FUNCTION bool inside_grid(const GridDesc& grid, GO i, GO j, GO k) {
  if constexpr (Dim == 3) return grid.inside(i, j, k);
  else return grid.inside(i, j);
}
template <int Dim>
KOKKOS_INLINE_FUNCTION GO grid_node(const GridDesc& grid, GO i, GO j, GO k) {
  if constexpr (Dim == 3) return grid.node(i, j, k);
  else return grid.node(i, j);
}

// One stencil offset with what every row needs of it, computed once (lps_law.hpp):
// the unit vector n, the pair factor w beta V^2, the dilatation factor w beta V^2 r
// (times n: the vector d of a held bond) and the gradient factor d w beta V r (times
// n / m_j: d theta_j / d u_k).
struct LpsOffset {
  int di, dj, dk;
  int box_step;  // di + side (dj + side dk): the offset's step in a row's box
  double n[3];   // components beyond the grid's dimension are 0
  double pair, dilatation, gradient;
  double volume_moment;  // w beta V r^2: the offset's share of a weighted volume
};

template <int Dim>
struct LpsRowKernel {
  static constexpr int BD = kBlockDim<Dim>;  // a block's side: 2 in 1D and 2D (1D uses [0][0])
  GridDesc grid;
  GO n0, n1;
  DeviceView<LpsOffset*> offsets;
  DeviceView<int*> bulk_pattern;  // box entries of a row far from the grid's edges, ascending
  DeviceView<GO*> bulk_delta;     // their global-id offsets from the row node
  DeviceView<double* [BD * BD]> bulk_values;  // that row's blocks, per pattern entry (the same for all)
  double m_bulk = 0.0;            // the weighted volume of a whole horizon
  DeviceView<double*> m_window;   // weighted volumes of nodes [m_lo, ...)
  GO m_lo;
  // Material zones: each node's force state takes its own modulus scale
  // (MaterialZones::node_scale) over the same window as m_window, and bulk rows are
  // copied times bulk_scale, their partners' common scale (-1: not one, so no bulk
  // row). Empty with one material, where every scale is 1.
  bool zoned = false;
  DeviceView<double*> s_window;
  DeviceView<double*> bulk_scale;  // per owned row
  RegionMap regions;
  pd::LpsMaterial mat;
  // Bonds with a state: their factors over the partners' range, and which owned rows
  // have an intact neighbourhood (their own and their partners' bonds), as bulk needs.
  bool has_state = false;
  pd::BondWindow bonds;
  DeviceView<std::uint8_t*> whole_rows;
  CouplingRule rule;
  int R2, side;  // two stencil radii; the box's side

  static constexpr int kBoxSize =
      Dim == 1 ? kMaxSide : Dim == 2 ? kMaxSide * kMaxSide : kMaxSide3D * kMaxSide3D * kMaxSide3D;

  // Entries of the box in use (the arrays are sized for the largest radius).
  KOKKOS_INLINE_FUNCTION int box_entries() const { return Dim == 1 ? side : Dim == 2 ? side * side : side * side * side; }
  KOKKOS_INLINE_FUNCTION int box(int oi, int oj, int ok) const {
    return (oi + R2) + (Dim == 1 ? 0 : side * ((oj + R2) + (Dim == 3 ? side * (ok + R2) : 0)));
  }
  KOKKOS_INLINE_FUNCTION double m_of(GO g) const { return m_window(g - m_lo); }
  KOKKOS_INLINE_FUNCTION double s_of(GO g) const { return zoned ? s_window(g - m_lo) : 1.0; }
  KOKKOS_INLINE_FUNCTION bool inside(GO i, GO j, GO k) const { return inside_grid<Dim>(grid, i, j, k); }
  KOKKOS_INLINE_FUNCTION GO node(GO i, GO j, GO k) const { return grid_node<Dim>(grid, i, j, k); }

  // A coupled row whose partners' horizons all lie inside the grid, with every bond
  // in them intact: every partner is held, every weighted volume is m_bulk, theta_i's
  // and each theta_j's own terms vanish (their factors sum to zero over a whole
  // horizon), and the columns are bulk_pattern. Where the node and its partners are
  // one material all such rows are the same up to that material's modulus scale:
  // they are computed once, into bulk_values, and copied times the scale.
  KOKKOS_INLINE_FUNCTION bool bulk(GO g) const {
    if (rule.complement() || (has_state && !whole_rows(g - n0))) return false;
    if (zoned && bulk_scale(g - n0) < 0.0) return false;
    const GO i = grid.ix(g), j = grid.iy(g);
    if (i < R2 || i + R2 >= grid.nx) return false;
    if (Dim >= 2 && (j < R2 || j + R2 >= grid.ny)) return false;
    if constexpr (Dim == 3) {
      const GO k = grid.iz(g);
      if (k < R2 || k + R2 >= grid.nz) return false;
    }
    return true;
  }

  // The row of node g: flags of the box entries it touches (unless Bulk) and, when
  // Values, their blocks K_g,k (K u = -V_g F_g). Broken bonds touch their entries
  // too (with nothing), so that the graph is the intact one.
  template <bool Values, bool Bulk>
  KOKKOS_INLINE_FUNCTION void row(GO g, bool touched[], double blk[][BD][BD]) const {
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    const int self = box(0, 0, 0), n_off = int(offsets.extent(0));
    // The factor of bond (node, offset s): 1 unless bonds have a state.
    auto mu = [&](GO node, int s) { return Bulk || !Values || !has_state ? 1.0 : bonds(node, s); };
    auto touch = [&](int p) {
      if constexpr (!Bulk) touched[p] = true;
    };
    // blk[p] += sign x (outer) y, each entry sign (x_a y_b).
    auto add_outer = [&](int p, double sign, const double x[BD], const double y[BD]) {
      touch(p);
      if constexpr (Values)
        for (int a = 0; a < BD; ++a)
          for (int b = 0; b < BD; ++b) blk[p][a][b] += sign * (x[a] * y[b]);
    };
    auto at = [&](GO ii, GO jj, GO kk) { return Bulk || inside(ii, jj, kk); };
    touch(self);
    // A node's force state carries its own modulus scale (1 in one material, and in
    // the bulk row, which fill scales as a whole): s A / m and s B / m.
    const double s_i = Bulk ? 1.0 : s_of(g);
    const double m_i = Bulk ? m_bulk : m_of(g), a_i = s_i * mat.A / m_i, b_i = s_i * mat.B / m_i;
    double D[BD] = {};  // sum over held bonds of a_i d_ij: the theta_i term's direction
    bool any = false;
    for (int s = 0; s < n_off; ++s) {
      const LpsOffset& e = offsets(s);
      if (!at(i + e.di, j + e.dj, k + e.dk)) continue;
      const GO pj = Bulk ? 0 : node(i + e.di, j + e.dj, k + e.dk);
      if (!Bulk && rule.partners_must_be_pd() && !regions.is_pd(pj)) continue;
      any = true;
      const int pb = self + e.box_step;
      const double s_j = Bulk ? 1.0 : s_of(pj);
      const double m_j = Bulk ? m_bulk : m_of(pj), a_j = s_j * mat.A / m_j, mu_ij = mu(g, s);
      // Pair term (b_i + b_j) w beta V^2 n n^T (u_j - u_i), symmetric: the upper
      // triangle computed, the lower mirrored.
      touch(pb);
      if constexpr (Values) {
        const double kp = mu_ij * (b_i + s_j * mat.B / m_j) * e.pair;
        for (int a = 0; a < BD; ++a)
          for (int b = a; b < BD; ++b) {
            const double pab = kp * e.n[a] * e.n[b];
            blk[pb][a][b] += -pab, blk[self][a][b] += pab;
            if (b != a) blk[pb][b][a] += -pab, blk[self][b][a] += pab;
          }
      }
      // Dilatation terms: d = w beta V^2 r n times a_i theta_i and a_j theta_j; the
      // latter's gradient is sum_k mu_jk (grad_k / m_j) n_jk (u_k - u_j).
      double gv[BD], sum_c[BD] = {};
      for (int a = 0; a < BD; ++a) {
        const double d = mu_ij * e.dilatation * e.n[a];
        D[a] += a_i * d;
        gv[a] = a_j / m_j * d;
      }
      for (int s2 = 0; s2 < n_off; ++s2) {
        const LpsOffset& f = offsets(s2);
        if (!at(i + e.di + f.di, j + e.dj + f.dj, k + e.dk + f.dk)) continue;
        const double mu_jk = mu(pj, s2);
        double c[BD];
        for (int b = 0; b < BD; ++b) c[b] = mu_jk * f.gradient * f.n[b];
        if constexpr (!Bulk)
          for (int b = 0; b < BD; ++b) sum_c[b] += c[b];
        add_outer(pb + f.box_step, -1.0, gv, c);
      }
      if constexpr (!Bulk) add_outer(pb, 1.0, gv, sum_c);
    }
    if (Bulk || !any) return;
    double sum_c[BD] = {}, h[BD];
    for (int a = 0; a < BD; ++a) h[a] = D[a] / m_i;
    for (int s2 = 0; s2 < n_off; ++s2) {
      const LpsOffset& f = offsets(s2);
      if (!inside(i + f.di, j + f.dj, k + f.dk)) continue;
      const double mu_ik = mu(g, s2);
      double c[BD];
      for (int b = 0; b < BD; ++b) c[b] = mu_ik * f.gradient * f.n[b], sum_c[b] += c[b];
      add_outer(self + f.box_step, -1.0, h, c);
    }
    add_outer(self, 1.0, h, sum_c);
  }

  // Any row's flags and blocks (the general path: edge rows, complement rows), into
  // the caller's arrays, cleared here.
  KOKKOS_INLINE_FUNCTION void general_row(GO g, bool touched[], double blk[][BD][BD]) const {
    for (int p = 0; p < box_entries(); ++p) {
      touched[p] = false;
      for (int a = 0; a < BD; ++a)
        for (int b = 0; b < BD; ++b) blk[p][a][b] = 0.0;
    }
    row<true, false>(g, touched, blk);
  }

  // The touched entries in increasing global id, as (box index, node).
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_touched(GO g, const bool touched[], F&& f) const {
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    const int oj_hi = Dim == 1 ? 0 : R2, ok_hi = Dim == 3 ? R2 : 0;
    for (int ok = -ok_hi; ok <= ok_hi; ++ok)
      for (int oj = -oj_hi; oj <= oj_hi; ++oj)
        for (int oi = -R2; oi <= R2; ++oi) {
          const int p = box(oi, oj, ok);
          if (touched[p]) f(p, node(i + oi, j + oj, k + ok));
        }
  }
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_bulk_entry(GO g, F&& f) const {
    for (size_t q = 0; q < bulk_pattern.extent(0); ++q) f(bulk_pattern(q), g + bulk_delta(q));
  }
};

// The summed element blocks of a state-based model's element row at node g, per box
// node (for_each_box_node's numbering): bars and Q4s below 3D, hexahedra in 3D. The
// rows take one material (lps_rows.cpp, check_input), so only cut-outs scale cells
// (cut_cells), and the scaled walk runs only where there are some.
template <int Dim>
struct ElementBox {
  static constexpr int kNodes = Dim == 3 ? 27 : 9, kSide = Dim == 3 ? 3 : fem::kMaxElementDim;
  double v[kNodes][kSide][kSide];
};

template <int Dim>
KOKKOS_INLINE_FUNCTION void lps_element_blocks(const GridDesc& grid, const fem::ElementMatrix& Ke,
                                               const fem::Hex8Table& He, const MaterialZones& zones, bool scaled_cells,
                                               GO g, bool check_cells, const RegionMap& regions, ElementBox<Dim>& box) {
  const GO i = grid.ix(g), j = grid.iy(g);
  if constexpr (Dim == 3) {
    if (scaled_cells) hex8_row_blocks<true>(grid, He, zones, i, j, grid.iz(g), check_cells, regions, box.v);
    else hex8_row_blocks<false>(grid, He, zones, i, j, grid.iz(g), check_cells, regions, box.v);
  } else if (scaled_cells) {
    fem_row_blocks<true>(grid, Ke, zones, i, j, check_cells, regions, box.v);
  } else {
    fem_row_blocks<false>(grid, Ke, zones, i, j, check_cells, regions, box.v);
  }
}

// The element row of node g from its ElementBox, written through write(slot, col, block)
// in local column order (sorted_slot): the state-based fill's element rows (lps_rows.cpp).
template <int Dim, class Write>
KOKKOS_INLINE_FUNCTION void write_element_box(const GridDesc& grid, GO g, GO n0, GO n1, const ElementBox<Dim>& box,
                                              const Write& write) {
  constexpr int BD = ElementBox<Dim>::kSide;
  int n_left, n_mine;
  count_box_sides(grid, g, n0, n1, n_left, n_mine);
  int q = 0;
  for_each_box_node(grid, g, [&](int p, GO col) {
    Block<BD> b;
    for (int r = 0; r < BD; ++r)
      for (int c = 0; c < BD; ++c) b.v[r][c] = box.v[p][r][c];
    write(sorted_slot(q++, col, n0, n1, n_left, n_mine), col, b);
  });
}

// The offsets' table on the host (a few hundred entries); `side` is the row box's
// (box_step).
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
    o.dj = Dim >= 2 ? e.dj : 0;
    o.dk = Dim == 3 ? e.dk : 0;
    o.box_step = o.di + (Dim == 1 ? 0 : side * (o.dj + (Dim == 3 ? side * o.dk : 0)));
    o.n[0] = e.di * dx / r;
    o.n[1] = Dim >= 2 ? e.dj * dx / r : 0.0;
    o.n[2] = Dim == 3 ? e.dk * dx / r : 0.0;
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
  constexpr int BD = LpsRowKernel<Dim>::BD;
  const std::vector<LpsOffset> table = lps_offset_table<Dim>(in, k.side);
  std::vector<char> in_pattern(size_t(k.box_entries()), 0);
  const int self = k.box(0, 0, 0);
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
      const GO oi = GO(p % k.side - k.R2), oj = GO((p / k.side) % k.side - k.R2), ok = GO(p / (k.side * k.side) - k.R2);
      delta.push_back(Dim == 1 ? oi : Dim == 2 ? oi + GO(p / k.side - k.R2) * in.grid.nx : in.grid.offset(oi, oj, ok));
    }
  k.offsets = to_device("fempd::lps::offsets", table);
  k.bulk_pattern = to_device("fempd::lps::bulk_pattern", pattern);
  k.bulk_delta = to_device("fempd::lps::bulk_delta", delta);
  // m of a whole horizon, summed as lps_weighted_volumes sums it.
  k.m_bulk = 0.0;
  for (const LpsOffset& o : table) k.m_bulk += o.volume_moment;
  // The bulk row, once (a single-iteration kernel: the row function is device code).
  k.bulk_values = DeviceView<double* [BD * BD]>("fempd::lps::bulk_values", pattern.size());
  const LpsRowKernel<Dim> kernel = k;
  Kokkos::parallel_for(
      "fempd::lps::bulk_row", RangePolicy(0, 1), KOKKOS_LAMBDA(const GO) {
        constexpr int kBox = LpsRowKernel<Dim>::kBoxSize;
        double blk[kBox][BD][BD];
        for (int p = 0; p < kernel.box_entries(); ++p)
          for (int a = 0; a < BD; ++a)
            for (int b = 0; b < BD; ++b) blk[p][a][b] = 0.0;
        kernel.template row<true, true>(0, nullptr, blk);
        for (size_t q = 0; q < kernel.bulk_pattern.extent(0); ++q)
          for (int c = 0; c < BD * BD; ++c) kernel.bulk_values(q, c) = blk[kernel.bulk_pattern(q)][c / BD][c % BD];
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
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g), kz = grid.iz(g);
        bool all = intact(g - w.lo) != 0;
        for (int s = 0; s < n_off && all; ++s) {
          const LpsOffset& e = offsets(s);
          if (k.inside(i + e.di, j + e.dj, kz + e.dk)) all = intact(k.node(i + e.di, j + e.dj, kz + e.dk) - w.lo) != 0;
        }
        whole(n) = all ? 1 : 0;
      });
  return whole;
}

// Material zones: the scale of every node whose state a row reads (the partners'
// window), and per owned row its partners' common scale, or -1 where they differ
// (such a row is computed, not copied from the bulk row).
template <int Dim>
void set_node_scales(LpsRowKernel<Dim>& k, const MaterialZones& zones, const NodeRange& partners) {
  const GridDesc grid = k.grid;
  k.zoned = true;
  k.s_window = DeviceView<double*>("fempd::lps::node_scale", size_t(partners.hi - partners.lo));
  const auto s_window = k.s_window;
  const GO lo = partners.lo;
  Kokkos::parallel_for(
      "fempd::lps::node_scales", RangePolicy(0, partners.hi - partners.lo),
      KOKKOS_LAMBDA(const GO q) { s_window(q) = zones.node_scale(grid, lo + q); });
  const GO n0 = k.n0, n_owned = k.n1 - k.n0;
  k.bulk_scale = DeviceView<double*>("fempd::lps::bulk_scale", size_t(n_owned));
  const auto bulk_scale = k.bulk_scale;
  const LpsRowKernel<Dim> kernel = k;
  Kokkos::parallel_for(
      "fempd::lps::bulk_scales", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g), kz = grid.iz(g);
        const double s = kernel.s_of(g);
        bool one = true;
        for (size_t e = 0; e < kernel.offsets.extent(0) && one; ++e) {
          const LpsOffset& o = kernel.offsets(e);
          if (kernel.inside(i + o.di, j + o.dj, kz + o.dk)) one = kernel.s_of(kernel.node(i + o.di, j + o.dj, kz + o.dk)) == s;
        }
        bulk_scale(n) = one ? s : -1.0;
      });
}

// The kernel for the rows of `in` (state-based), with its tables, the weighted
// volumes of the nodes within one horizon of the owned ones and their bonds' state.
template <int Dim>
LpsRowKernel<Dim> make_lps_kernel(const CoupledRowsInput& in) {
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const int R = pd::stencil_radius(in.horizon_ratio), R_max = Dim == 3 ? kMaxRadius3D : kMaxRadius;
  if (R > R_max)
    throw KernelError(std::string("state-based rows support m <= ") + (Dim == 3 ? "3 in 3D" : "6") +
                      " (stencil radius " + std::to_string(R_max) + "), got m = " + std::to_string(in.horizon_ratio));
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
  if (in.zones.boxes.extent(0) > 0) set_node_scales(k, in.zones, partners);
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
  const GO reach = column_reach(grid, in.horizon_ratio, true, pd::ForceModel::StateBased);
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
