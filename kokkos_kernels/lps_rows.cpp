#include "lps_rows.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "coupled_rows_detail.hpp"
#include "lps_rows_detail.hpp"
#include "model_rows.hpp"

namespace fempd {

using namespace detail;

namespace {

// Columns and values of every owned row into the graph of `out` (which the marking
// pass sized): a refill writes the same columns again.
template <int Dim>
void fill_lps_rows(const LpsRowKernel<Dim>& k, const CoupledRowsInput& in, CoupledRows& out) {
  constexpr int BD = LpsRowKernel<Dim>::BD;
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const RowRules rules(in);
  const bool cells_tested = in.rule.element_cells_tested();
  const GO reach = column_reach(grid, in.horizon_ratio, true, pd::ForceModel::StateBased);
  const auto node_ptr = out.node_ptr;
  constexpr int kBox = LpsRowKernel<Dim>::kBoxSize;
  const ColumnLayout local_col = out.columns;
  const auto colv = out.csr.col;
  const auto valv = out.csr.val;
  const fem::ElementMatrix Ke = in.element;
  const fem::Hex8Table He = in.hex8;
  const MaterialZones zones = in.zones;
  const bool scaled_cells = !zones.empty();  // cut-outs' cells or material zones
  const RegionMap regions = in.regions;
  const RowWriter<Dim, false> writer{local_col, colv, valv, n0, n1};
  Kokkos::parallel_for(
      "fempd::lps::fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        const size_t begin = node_ptr(n);
        const int ncols = int(node_ptr(n + 1) - begin);
        auto write = [&](int slot, GO col, const Block<BD>& b) { writer(begin, ncols, slot, col, b); };
        if (!rules.bond_row(n)) {
          ElementBox<Dim> box;
          lps_element_blocks<Dim>(grid, Ke, He, zones, scaled_cells, g, cells_tested, regions, box);
          write_element_box<Dim>(grid, g, n0, n1, box, write);
          return;
        }
        if (k.bulk(g)) {
          // Columns in bulk_pattern order, which is global order; local order too
          // where they are all owned (rows farther than the reach from the ends).
          int n_left = 0, n_mine = 0;
          const bool all_owned = g - n0 >= reach && n1 - g > reach;
          if (!all_owned)
            k.for_each_bulk_entry(g, [&](int, GO col) {
              if (col < n0) ++n_left;
              else if (col < n1) ++n_mine;
            });
          else
            n_mine = int(k.bulk_pattern.extent(0));
          int q = 0;
          const double s = k.zoned ? k.bulk_scale(n) : 1.0;  // the partners' one modulus scale
          k.for_each_bulk_entry(g, [&](int, GO col) {
            const int slot = sorted_slot(q, col, n0, n1, n_left, n_mine);
            Block<BD> b;
            for (int c = 0; c < BD * BD; ++c) b.v[c / BD][c % BD] = s * k.bulk_values(q, c);
            write(slot, col, b);
            ++q;
          });
          return;
        }
        bool touched[kBox];
        double blk[kBox][BD][BD];
        k.general_row(g, touched, blk);
        int n_left = 0, n_mine = 0;
        k.for_each_touched(g, touched, [&](int, GO col) {
          if (col < n0) ++n_left;
          else if (col < n1) ++n_mine;
        });
        int q = 0;
        k.for_each_touched(g, touched, [&](int p, GO col) {
          Block<BD> b;
          for (int r = 0; r < BD; ++r)
            for (int c = 0; c < BD; ++c) b.v[r][c] = blk[p][r][c];
          write(sorted_slot(q++, col, n0, n1, n_left, n_mine), col, b);
        });
      });
}

// Graph and fill with one kernel: its pre-pass (weighted volumes, the bulk row)
// serves both.
template <int Dim>
CoupledRows assemble_with(const LpsRowKernel<Dim>& k, const CoupledRowsInput& in, const CoupledRows* recycle) {
  CoupledRows out =
      new_graph(in, recycle, [&](const DeviceView<size_t*>& node_ptr) { return lps_mark_columns(k, in, node_ptr); });
  fill_lps_rows(k, in, out);
  return out;
}

void check_input(const CoupledRowsInput& in) {
  if (in.force_model != pd::ForceModel::StateBased)
    throw std::logic_error("fempd: the state-based rows need in.force_model = StateBased");
  if (!in.zones.cutouts.empty() && in.bond_window.empty())
    throw std::logic_error("fempd: state-based rows with cut-outs need their bonds' state in in.bond_window");
  if (in.families.factor.extent(0) > 0 && in.bond_window.empty())
    throw std::logic_error("fempd: state-based rows with bond factors need them in in.bond_window");
}

}  // namespace

namespace {

template <int Dim>
DeviceView<double*> weighted_volumes(const CoupledRowsInput& in, GO lo, GO hi) {
  const GridDesc grid = in.grid;
  const auto stencil = in.stencil;
  const double V = in.node_volume;
  const Cutouts cutouts = in.zones.cutouts;
  const bool has_cutouts = !cutouts.empty();
  const double reach = double(pd::stencil_radius(in.horizon_ratio)) * grid.dx;
  DeviceView<double*> m("fempd::lps::weighted_volume", hi - lo);
  Kokkos::parallel_for(
      "fempd::lps::weighted_volume", RangePolicy(0, hi - lo), KOKKOS_LAMBDA(const GO q) {
        const GO g = lo + q, i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        // The body's horizon: a cut-out's bonds are no part of it (cutouts.hpp); only
        // nodes near one test their bonds.
        const bool near_cutout = has_cutouts && cutouts.near(grid, g, reach);
        double sum = 0.0;
        for (int s = 0; s < int(stencil.extent(0)); ++s) {
          const pd::StencilEntry& e = stencil(s);
          if (!inside_grid<Dim>(grid, i + e.di, j + e.dj, k + e.dk)) continue;
          if (near_cutout && cutouts.bond_cut(grid, g, grid_node<Dim>(grid, i + e.di, j + e.dj, k + e.dk))) continue;
          const double r = e.s * grid.dx;
          sum += pd::lps_influence(r) * e.beta * V * r * r;
        }
        // A removed node has no horizon; 1 keeps the rows that read it finite (every
        // bond to it has factor 0).
        m(q) = sum > 0.0 ? sum : 1.0;
      });
  return m;
}

}  // namespace

DeviceView<double*> lps_weighted_volumes(const CoupledRowsInput& in, GO lo, GO hi) {
  return in.grid.dim == 3 ? weighted_volumes<3>(in, lo, hi) : weighted_volumes<2>(in, lo, hi);
}

NodeRange lps_partner_range(const GridDesc& grid, double horizon_ratio, GO n0, GO n_owned) {
  // A partner is as far, in global id, as a bond-based row's farthest column.
  const GO reach = column_reach(grid, horizon_ratio, true), n1 = n0 + n_owned;
  NodeRange r;
  r.lo = n0 > reach ? n0 - reach : 0;
  r.hi = n1 + reach < grid.num_nodes() ? n1 + reach : grid.num_nodes();
  return r;
}

namespace detail {

// f(kernel) with the kernel of the grid's dimension (make_lps_kernel: the pre-pass).
template <class F>
decltype(auto) with_lps_kernel(const CoupledRowsInput& in, F&& f) {
  if (in.grid.dim == 3) return f(make_lps_kernel<3>(in));
  return in.grid.dim == 1 ? f(make_lps_kernel<1>(in)) : f(make_lps_kernel<2>(in));
}

ColumnLayout ModelRows<pd::StateBased>::mark_columns(const CoupledRowsInput& in, const DeviceView<size_t*>& node_ptr) {
  check_input(in);
  return with_lps_kernel(in, [&](const auto& k) { return lps_mark_columns(k, in, node_ptr); });
}

// The graph's columns are the rows' intact neighbourhood; a fill writes them again.
void ModelRows<pd::StateBased>::fill(const CoupledRowsInput& in, CoupledRows& rows, bool /*values_only*/) {
  check_input(in);
  with_lps_kernel(in, [&](const auto& k) { fill_lps_rows(k, in, rows); });
}

CoupledRows ModelRows<pd::StateBased>::assemble(const CoupledRowsInput& in, const CoupledRows* recycle) {
  check_input(in);
  return with_lps_kernel(in, [&](const auto& k) { return assemble_with(k, in, recycle); });
}

}  // namespace detail

}  // namespace fempd
