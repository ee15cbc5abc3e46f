#include "coupled_csr.hpp"

#include "bond_law.hpp"
#include "coupled_rows_detail.hpp"
#include "lps_rows.hpp"
#include "offsets.hpp"
#include "streaming_alloc.hpp"

#include <stdexcept>
#include <string>

namespace fempd {

using namespace detail;

GO column_reach(const GridDesc& grid, double horizon_ratio, bool any_pd, bool state_based) {
  const GO r = any_pd ? std::max<GO>(1, (state_based ? 2 : 1) * pd::stencil_radius(horizon_ratio)) : 1;
  return grid.dim == 1 ? r : r * grid.nx + r;
}

namespace detail {

ColumnLayout mark_columns(const CoupledRowsInput& in, const DeviceView<size_t*>& node_ptr) {
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned;
  const bool any_pd = in.families.neighbor.extent(0) > 0 || (in.complement && in.stencil.extent(0) > 0);
  const GO reach = column_reach(grid, in.horizon_ratio, any_pd);
  ColumnLayout cols = make_column_window(n0, n_owned, grid.num_nodes(), reach);
  auto marks = cols.marks;
  const GO lo = cols.lo, n1 = n0 + n_owned;
  const bool counting = node_ptr.extent(0) > 0;
  Kokkos::parallel_for(
      "fempd::coupled::count_columns", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        ColumnMarker mark{marks.data(), lo, n0, n1, g - n0 < reach || n1 - g <= reach};
        if (!mark.edge_row && rules.bond_row(n) && !rules.complement) {
          mark.count = rules.fam_off(n + 1) - rules.fam_off(n) + 1;  // the family and the diagonal
        } else if (rules.bond_row(n)) {
          mark(g);
          rules.for_each_bond<false>(n, [&](GO col, int, double) { mark(col); });
        } else {
          for_each_box_node(grid, grid.ix(g), grid.iy(g), [&](int, GO col) { mark(col); });
        }
        if (counting) node_ptr(n + 1) = mark.count;
      });
  finalize_column_layout(cols);
  return cols;
}

bool scaled_rows(const CoupledRowsInput& in) {
  const size_t bonds = in.families.neighbor.extent(0), factors = in.families.factor.extent(0);
  if (factors != 0 && factors != bonds)
    throw std::logic_error("fempd: the families carry " + std::to_string(factors) + " bond factors for " +
                           std::to_string(bonds) + " bonds");
  if (!in.zones.empty() && bonds > 0 && factors == 0)
    throw std::logic_error("fempd: material zones need the bonds' factors (pd::bond_factors, bond_state.hpp)");
  return factors > 0 || !in.zones.empty();
}

DeviceView<double* [3]> bond_block_table(const CoupledRowsInput& in) {
  const auto stencil = in.stencil;
  const int n_stencil = int(stencil.extent(0));
  const int dim = in.grid.dim;
  DeviceView<double* [3]> coef("fempd::coupled::bond_blocks", n_stencil);
  const double c = in.micromodulus, V = in.node_volume, dx = in.grid.dx;
  Kokkos::parallel_for(
      "fempd::coupled::bond_block_table", RangePolicy(0, n_stencil), KOKKOS_LAMBDA(const int s) {
        const pd::StencilEntry& e = stencil(s);
        const double r = e.s * dx;
        double blk[kMaxDim][kMaxDim] = {};
        pd::bond_block(dim, pd::bond_stiffness(c, e.beta, V, V, r), e.di * dx, e.dj * dx, r, blk);
        coef(s, 0) = blk[0][0];
        coef(s, 1) = dim == 2 ? blk[0][1] : 0.0;
        coef(s, 2) = dim == 2 ? blk[1][1] : 0.0;
      });
  return coef;
}

}  // namespace detail

namespace detail {

void allocate_rows(CoupledRows& out, GO n_owned, const CoupledRows* recycle) {
  const int dim = out.grid.dim;
  auto node_ptr = out.node_ptr;
  const size_t node_entries = counts_to_offsets(node_ptr, "fempd::coupled::scan_columns");
  const size_t nnz = node_entries * size_t(dim * dim);
  const LocalCsr old = recycle ? recycle->csr : LocalCsr{};
  out.csr.row_ptr = streaming_alloc<size_t>("fempd::csr_row_ptr", n_owned * dim + 1, old.row_ptr);
  out.csr.col = streaming_alloc<LO>("fempd::csr_col", nnz, old.col);
  out.csr.val = streaming_alloc<double>("fempd::csr_val", nnz, old.val);
  // Row pointers: node n's dim rows, each with dim entries per column node.
  auto row_ptr = out.csr.row_ptr;
  Kokkos::parallel_for(
      "fempd::coupled::row_ptr", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const size_t begin = node_ptr(n), ncols = node_ptr(n + 1) - begin;
        if (n == 0) row_ptr(0) = 0;
        for (int r = 0; r < dim; ++r)
          row_ptr(n * dim + r + 1) = size_t(dim) * (size_t(dim) * begin + size_t(r + 1) * ncols);
      });
}

}  // namespace detail

CoupledRows build_coupled_graph(const CoupledRowsInput& in, const CoupledRows* recycle) {
  if (in.state_based)
    throw std::logic_error("fempd: state-based rows are assembled whole (assemble_lps_rows, lps_rows.hpp)");
  CoupledRows out;
  out.grid = in.grid;
  out.node_ptr = DeviceView<size_t*>("fempd::node_row_ptr", in.n_owned + 1);
  out.columns = mark_columns(in, out.node_ptr);
  allocate_rows(out, in.n_owned, recycle);
  return out;
}

namespace {

// Dim and ValuesOnly are template parameters so that the block loops have fixed
// trip counts and the column writes drop out of a refill at compile time: as
// run-time values they cost the threaded builds 1.46x the instructions of Serial's
// fill (callgrind, 4e4 nodes, m = 3), where the backends' outlined loops call the
// row lambda instead of inlining it into one loop that hoists the tests.
template <bool Scaled, int Dim, bool ValuesOnly>
void fill_rows(const CoupledRowsInput& in, CoupledRows& rows) {
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const fem::ElementMatrix Ke = in.element;
  const bool complement = in.complement;
  const RegionMap regions = in.regions;
  const ColumnLayout local_col = rows.columns;
  const auto node_ptr = rows.node_ptr;
  const auto colv = rows.csr.col;
  const auto valv = rows.csr.val;

  const RowWriter<Dim, ValuesOnly> writer{local_col, colv, valv, n0, n1};
  // Bond blocks per stencil offset, computed once: the fill only copies and sums them.
  const auto coef = bond_block_table(in);

  Kokkos::parallel_for(
      "fempd::coupled::fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        const size_t begin = node_ptr(n);
        const int ncols = int(node_ptr(n + 1) - begin);
        auto write = [&](int slot, GO col, double b00, double b01, double b10, double b11) {
          writer(begin, ncols, slot, col, b00, b01, b10, b11);
        };
        if (rules.bond_row(n)) {
          // Columns in global order are: partners below g, g, partners above. Local
          // order puts owned columns first; rows whose partners are all owned (the
          // bulk) keep global order and need no count.
          int n_left = 0, n_mine = 0;
          bool all_owned = true;
          rules.for_each_bond<false>(n, [&](GO col, int, double) {
            if (col < n0) ++n_left, all_owned = false;
            else if (col < n1) ++n_mine;
            else all_owned = false;
          });
          ++n_mine;  // g itself
          double s00 = 0, s01 = 0, s11 = 0;
          int q = 0;
          bool self_placed = false;
          int self_q = 0;
          auto slot_of = [&](int qq, GO col) {
            return all_owned ? qq : sorted_slot(qq, col, n0, n1, n_left, n_mine);
          };
          rules.for_each_bond<Scaled>(n, [&](GO col, int st, double s) {
            if (!self_placed && col > g) {
              self_q = q++;  // the diagonal's slot
              self_placed = true;
            }
            const double b00 = s * coef(st, 0), b01 = s * coef(st, 1), b11 = s * coef(st, 2);
            s00 += b00;
            s01 += b01;
            s11 += b11;
            write(slot_of(q, col), col, -b00, -b01, -b01, -b11);
            ++q;
          });
          if (!self_placed) self_q = q;
          write(slot_of(self_q, g), g, s00, s01, s01, s11);
        } else {
          write_fem_row<Scaled>(grid, Ke, rules.zones, g, complement, regions, n0, n1, write);
        }
      });
}

template <bool Scaled, bool ValuesOnly>
void fill_rows_of_dim(const CoupledRowsInput& in, CoupledRows& rows) {
  if (in.grid.dim == 1) fill_rows<Scaled, 1, ValuesOnly>(in, rows);
  else fill_rows<Scaled, 2, ValuesOnly>(in, rows);
}

}  // namespace

void fill_coupled_rows(const CoupledRowsInput& in, CoupledRows& rows, bool values_only) {
  if (in.state_based && values_only) return refill_lps_rows(in, rows);
  if (in.state_based)
    throw std::logic_error("fempd: state-based rows are assembled whole (assemble_lps_rows, lps_rows.hpp)");
  const bool scaled = scaled_rows(in);
  if (scaled && values_only) fill_rows_of_dim<true, true>(in, rows);
  else if (scaled) fill_rows_of_dim<true, false>(in, rows);
  else if (values_only) fill_rows_of_dim<false, true>(in, rows);
  else fill_rows_of_dim<false, false>(in, rows);
}

CoupledRows assemble_coupled_rows(const CoupledRowsInput& in) {
  if (in.state_based) return assemble_lps_rows(in);
  CoupledRows rows = build_coupled_graph(in);
  fill_coupled_rows(in, rows, false);
  return rows;
}

}  // namespace fempd
