#include "coupled_csr.hpp"

#include "bond_law.hpp"
#include "coupled_rows_detail.hpp"
#include "model_rows.hpp"
#include "offsets.hpp"
#include "streaming_alloc.hpp"

#include <stdexcept>
#include <string>

namespace fempd {

using namespace detail;

GO column_reach(const GridDesc& grid, double horizon_ratio, bool any_pd, pd::ForceModel model) {
  const GO r = any_pd ? std::max<GO>(1, pd::reach_horizons(model) * pd::stencil_radius(horizon_ratio)) : 1;
  if (grid.dim == 1) return r;
  return grid.dim == 2 ? r * grid.nx + r : r * grid.nx * grid.ny + r * grid.nx + r;
}

namespace detail {

GO row_column_reach(const CoupledRowsInput& in) {
  const bool any_pd = in.families.neighbor.extent(0) > 0 || (in.rule.complement() && in.stencil.extent(0) > 0);
  return column_reach(in.grid, in.horizon_ratio, any_pd, pd::ForceModel::BondBased);
}

ColumnLayout ModelRows<pd::BondBased>::mark_columns(const CoupledRowsInput& in, const DeviceView<size_t*>& node_ptr) {
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const GO n0 = in.n0, n_owned = in.n_owned;
  const GO reach = row_column_reach(in);
  ColumnLayout cols = make_column_window(n0, n_owned, grid.num_nodes(), reach);
  auto marks = cols.marks;
  const GO lo = cols.lo, n1 = n0 + n_owned;
  const bool counting = node_ptr.extent(0) > 0;
  Kokkos::parallel_for(
      "fempd::coupled::count_columns", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        ColumnMarker mark{marks.data(), lo, n0, n1, g - n0 < reach || n1 - g <= reach};
        if (!mark.edge_row && rules.bond_row(n) && rules.rule.partners_are_family())
          mark.count = rules.fam_off(n + 1) - rules.fam_off(n) + 1;  // the family and the diagonal
        else
          for_each_row_column(rules, n, mark);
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
  if ((!in.zones.empty() || !in.surface.empty()) && bonds > 0 && factors == 0)
    throw std::logic_error("fempd: material zones and the surface correction need the bonds' factors "
                           "(pd::bond_factors, bond_state.hpp)");
  return factors > 0 || !in.zones.empty() || !in.surface.empty();
}

BondBlockTable bond_block_table(const CoupledRowsInput& in) {
  const auto stencil = in.stencil;
  const int n_stencil = int(stencil.extent(0));
  const int dim = in.grid.dim;
  BondBlockTable coef("fempd::coupled::bond_blocks", n_stencil);
  const double c = in.micromodulus, V = in.node_volume, dx = in.grid.dx;
  Kokkos::parallel_for(
      "fempd::coupled::bond_block_table", RangePolicy(0, n_stencil), KOKKOS_LAMBDA(const int s) {
        const pd::StencilEntry& e = stencil(s);
        const double r = e.s * dx;
        double blk[kMaxDim][kMaxDim] = {};
        pd::bond_block(dim, pd::bond_stiffness(c, e.beta, V, V, r), e.di * dx, e.dj * dx, r, blk, e.dk * dx);
        const bool plane = dim >= 2, three = dim == 3;
        coef(s, 0) = blk[0][0];
        coef(s, 1) = plane ? blk[0][1] : 0.0;
        coef(s, 2) = plane ? blk[1][1] : 0.0;
        coef(s, 3) = three ? blk[0][2] : 0.0;
        coef(s, 4) = three ? blk[1][2] : 0.0;
        coef(s, 5) = three ? blk[2][2] : 0.0;
      });
  return coef;
}

void check_3d_rows(const CoupledRowsInput& in) {
  if (in.grid.dim != 3) return;
  auto refuse = [](const std::string& why) {
    throw std::logic_error("fempd: 3D rows are PD rows and hexahedra (issue #12): " + why);
  };
  if (in.hex8.is_allocated()) return;
  if (in.rule.complement()) refuse("the complement's PD rows hold hexahedra: in.hex8 is not set (fem::hex8_table)");
  const auto is_pd = in.owned_is_pd;
  GO fem_nodes = 0;
  Kokkos::parallel_reduce(
      "fempd::coupled::count_fem_rows_3d", RangePolicy(0, in.n_owned),
      KOKKOS_LAMBDA(const GO n, GO& count) { count += is_pd(n) ? 0 : 1; }, fem_nodes);
  if (fem_nodes > 0)
    refuse(std::to_string(fem_nodes) + " owned nodes are FEM and in.hex8 is not set (fem::hex8_table)");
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
  check_3d_rows(in);
  return pd::with_force_model(in.force_model, [&](auto model) {
    return new_graph(in, recycle, [&](const DeviceView<size_t*>& node_ptr) {
      return ModelRows<decltype(model)>::mark_columns(in, node_ptr);
    });
  });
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
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const fem::ElementMatrix Ke = in.element;
  const ColumnLayout local_col = rows.columns;
  const auto node_ptr = rows.node_ptr;
  const auto colv = rows.csr.col;
  const auto valv = rows.csr.val;

  const RowWriter<Dim, ValuesOnly> writer{local_col, colv, valv, n0, n1};
  const GO reach = row_column_reach(in);
  // Bond blocks per stencil offset, computed once: the fill only copies and sums them.
  const auto coef = bond_block_table(in);

  Kokkos::parallel_for(
      "fempd::coupled::fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const size_t begin = node_ptr(n);
        const int ncols = int(node_ptr(n + 1) - begin);
        // Local order puts owned columns first, then the left and right ghosts
        // (sorted_slot); rows whose columns are all owned keep global order. Rows
        // farther than the reach from the owned range's ends (the bulk) are such
        // rows without counting (a count per row cost the all-PD fill 13 %:
        // fempd_bench_assembly, 2D, 1e6 nodes, m = 3, five alternating pairs).
        const GO g = n0 + n;
        int n_left = 0, n_mine = 0;
        bool all_owned = true;
        if (g - n0 < reach || n1 - g <= reach) {
          int n_all = 0;
          for_each_row_column(rules, n, [&](GO col) {
            if (col < n0) ++n_left;
            else if (col < n1) ++n_mine;
            ++n_all;
          });
          all_owned = n_mine == n_all;
        }
        for_each_row_entry<Scaled, kBlockDim<Dim>>(rules, coef, Ke, n, [&](int q, GO col, const auto& b) {
          writer(begin, ncols, all_owned ? q : sorted_slot(q, col, n0, n1, n_left, n_mine), col, b);
        });
      });
}

template <bool Scaled, bool ValuesOnly>
void fill_rows_of_dim(const CoupledRowsInput& in, CoupledRows& rows) {
  if (in.grid.dim == 1) fill_rows<Scaled, 1, ValuesOnly>(in, rows);
  else if (in.grid.dim == 2) fill_rows<Scaled, 2, ValuesOnly>(in, rows);
  else fill_rows<Scaled, 3, ValuesOnly>(in, rows);
}

}  // namespace

namespace detail {

void ModelRows<pd::BondBased>::fill(const CoupledRowsInput& in, CoupledRows& rows, bool values_only) {
  const bool scaled = scaled_rows(in);
  if (scaled && values_only) fill_rows_of_dim<true, true>(in, rows);
  else if (scaled) fill_rows_of_dim<true, false>(in, rows);
  else if (values_only) fill_rows_of_dim<false, true>(in, rows);
  else fill_rows_of_dim<false, false>(in, rows);
}

CoupledRows ModelRows<pd::BondBased>::assemble(const CoupledRowsInput& in, const CoupledRows* recycle) {
  CoupledRows rows =
      new_graph(in, recycle, [&](const DeviceView<size_t*>& node_ptr) { return mark_columns(in, node_ptr); });
  fill(in, rows, false);
  return rows;
}

}  // namespace detail

void fill_coupled_rows(const CoupledRowsInput& in, CoupledRows& rows, bool values_only) {
  check_3d_rows(in);
  pd::with_force_model(in.force_model,
                       [&](auto model) { ModelRows<decltype(model)>::fill(in, rows, values_only); });
}

CoupledRows assemble_coupled_rows(const CoupledRowsInput& in, const CoupledRows* recycle) {
  check_3d_rows(in);
  return pd::with_force_model(in.force_model,
                              [&](auto model) { return ModelRows<decltype(model)>::assemble(in, recycle); });
}

}  // namespace fempd
