#include "coupled_csr.hpp"

#include "bond_law.hpp"
#include "streaming_alloc.hpp"

namespace fempd {

namespace {

// The 3 (1D) or 3x3 (2D) box of nodes around a FEM node: box position
// p = (ox + 1) + 3 (oy + 1). Visits in increasing global id.
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_box_node(const GridDesc& grid, GO i, GO j, F&& f) {
  const int oy_lo = grid.dim == 1 ? 0 : -1, oy_hi = grid.dim == 1 ? 0 : 1;
  for (int oy = oy_lo; oy <= oy_hi; ++oy)
    for (int ox = -1; ox <= 1; ++ox)
      if (grid.inside(i + ox, j + oy)) f((ox + 1) + 3 * (oy + 1), grid.node(i + ox, j + oy));
}

// Sum of the element blocks of every element around node (i, j), per box node.
// An element is a cell with at least one FEM node: around a FEM node every cell is
// one (check_cells = false); around a PD node each cell is checked.
KOKKOS_INLINE_FUNCTION void fem_row_blocks(const GridDesc& grid, const fem::ElementMatrix& Ke,
                                           GO i, GO j, bool check_cells, const RegionMap& regions,
                                           double acc[9][kMaxDim][kMaxDim]) {
  const int dim = grid.dim;
  for (int p = 0; p < 9; ++p)
    for (int a = 0; a < kMaxDim; ++a)
      for (int b = 0; b < kMaxDim; ++b) acc[p][a][b] = 0.0;
  const int cy_lo = dim == 1 ? 0 : -1;
  const int nbx = 2, nby = dim == 1 ? 1 : 2;  // nodes per element along each axis
  for (int cy = cy_lo; cy <= 0; ++cy)
    for (int cx = -1; cx <= 0; ++cx) {
      const GO ci = i + cx, cj = j + cy;  // element's lower-left node
      if (ci < 0 || ci >= grid.nx - 1) continue;
      if (dim == 2 && (cj < 0 || cj >= grid.ny - 1)) continue;
      if (check_cells) {
        bool all_pd = regions.is_pd(grid.node(ci, cj)) && regions.is_pd(grid.node(ci + 1, cj));
        if (dim == 2)
          all_pd = all_pd && regions.is_pd(grid.node(ci, cj + 1)) && regions.is_pd(grid.node(ci + 1, cj + 1));
        if (all_pd) continue;
      }
      const int a = int(i - ci) + 2 * int(j - cj);  // this node inside the element
      for (int by = 0; by < nby; ++by)
        for (int bx = 0; bx < nbx; ++bx) {
          const int b = bx + 2 * by;
          const int p = (cx + bx + 1) + 3 * (cy + by + 1);
          for (int r = 0; r < dim; ++r)
            for (int c = 0; c < dim; ++c) acc[p][r][c] += Ke.k[dim * a + r][dim * b + c];
        }
    }
}

// Position of a column inside a row whose columns, in global order, split into
// left ghosts (gid < n0), owned, and right ghosts: local order is owned, left, right.
KOKKOS_INLINE_FUNCTION int sorted_slot(int q, GO gid, GO n0, GO n1, int n_left, int n_owned) {
  if (gid < n0) return n_owned + q;
  if (gid < n1) return q - n_left;
  return q;
}

}  // namespace

GO column_reach(const GridDesc& grid, double horizon_ratio, bool any_pd) {
  const GO r = any_pd ? std::max<GO>(1, pd::stencil_radius(horizon_ratio)) : 1;
  return grid.dim == 1 ? r : r * grid.nx + r;
}

namespace {

// Which columns a row has, shared by the graph and the fill kernels.
struct RowRules {
  GridDesc grid;
  GO n0, n1;
  DeviceView<std::uint8_t*> is_pd;
  DeviceView<size_t*> fam_off;
  DeviceView<GO*> fam_nbr;
  DeviceView<int*> fam_st;
  DeviceView<pd::StencilEntry*> stencil;
  bool complement;
  RegionMap regions;

  explicit RowRules(const CoupledRowsInput& in)
      : grid(in.grid), n0(in.n0), n1(in.n0 + in.n_owned), is_pd(in.owned_is_pd),
        fam_off(in.families.offsets), fam_nbr(in.families.neighbor), fam_st(in.families.stencil),
        stencil(in.stencil), complement(in.complement), regions(in.regions) {}

  // Rows with bonds: PD rows (coupled) or FEM rows (complement).
  KOKKOS_INLINE_FUNCTION bool bond_row(GO n) const { return (is_pd(n) != 0) != complement; }

  // Bond partners of owned node n in increasing global id, as (node, stencil entry):
  // the PD family (coupled), or the PD nodes whose horizon holds n (complement).
  template <class F>
  KOKKOS_INLINE_FUNCTION void for_each_bond(GO n, F&& f) const {
    if (!complement) {
      for (size_t q = fam_off(n); q < fam_off(n + 1); ++q) f(fam_nbr(q), fam_st(q));
      return;
    }
    const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g);
    for (int s = 0; s < int(stencil.extent(0)); ++s) {
      const GO ii = i + stencil(s).di, jj = j + stencil(s).dj;
      if (grid.inside(ii, jj) && regions.is_pd(grid.node(ii, jj))) f(grid.node(ii, jj), s);
    }
  }
};

}  // namespace

CoupledRows build_coupled_graph(const CoupledRowsInput& in, const CoupledRows* recycle) {
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const int dim = grid.dim;
  const GO n0 = in.n0, n_owned = in.n_owned;

  CoupledRows out;
  out.grid = grid;
  const bool any_pd = in.families.neighbor.extent(0) > 0 || (in.complement && in.stencil.extent(0) > 0);
  out.columns = make_column_window(n0, n_owned, grid.num_nodes(),
                                   column_reach(grid, in.horizon_ratio, any_pd));
  ColumnLayout& cols = out.columns;
  auto marks = cols.marks;
  const GO lo = cols.lo;

  // Count column nodes per row node and mark them in the column window.
  out.node_ptr = DeviceView<size_t*>("fempd::node_row_ptr", n_owned + 1);
  auto node_ptr = out.node_ptr;
  Kokkos::parallel_for(
      "fempd::coupled::count_columns", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        size_t count = 0;
        auto mark = [&](GO col) {
          Kokkos::atomic_exchange(&marks(col - lo), 1);
          ++count;
        };
        if (rules.bond_row(n)) {
          mark(g);
          rules.for_each_bond(n, [&](GO col, int) { mark(col); });
        } else {
          for_each_box_node(grid, grid.ix(g), grid.iy(g), [&](int, GO col) { mark(col); });
        }
        node_ptr(n + 1) = count;
      });
  Kokkos::parallel_scan(
      "fempd::coupled::scan_columns", RangePolicy(0, n_owned + 1),
      KOKKOS_LAMBDA(const GO n, size_t& partial, const bool final) {
        partial += node_ptr(n);
        if (final) node_ptr(n) = partial;
      });
  finalize_column_layout(cols);

  size_t node_entries = 0;
  Kokkos::deep_copy(node_entries, Kokkos::subview(node_ptr, n_owned));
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
  return out;
}

void fill_coupled_rows(const CoupledRowsInput& in, CoupledRows& rows, bool values_only) {
  const RowRules rules(in);
  const GridDesc grid = in.grid;
  const int dim = grid.dim;
  const GO n0 = in.n0, n_owned = in.n_owned, n1 = n0 + n_owned;
  const fem::ElementMatrix Ke = in.element;
  const bool complement = in.complement;
  const RegionMap regions = in.regions;
  const ColumnLayout local_col = rows.columns;
  const auto node_ptr = rows.node_ptr;
  const auto colv = rows.csr.col;
  const auto valv = rows.csr.val;

  // Bond blocks per stencil entry, k e (x) e with k = c beta V^2 / r (bond_law.hpp),
  // computed once: the fill then only copies and sums them.
  const auto stencil = in.stencil;
  const int n_stencil = int(stencil.extent(0));
  DeviceView<double* [3]> coef("fempd::coupled::bond_blocks", n_stencil);
  {
    const double c = in.micromodulus, V = in.node_volume, dx = grid.dx;
    Kokkos::parallel_for(
        "fempd::coupled::bond_block_table", RangePolicy(0, n_stencil), KOKKOS_LAMBDA(const int s) {
          const pd::StencilEntry& e = stencil(s);
          const double r = e.s * dx;
          double blk[kMaxDim][kMaxDim];
          pd::bond_block(dim, pd::bond_stiffness(c, e.beta, V, V, r), e.di * dx, e.dj * dx, r, blk);
          coef(s, 0) = blk[0][0];
          coef(s, 1) = dim == 2 ? blk[0][1] : 0.0;
          coef(s, 2) = dim == 2 ? blk[1][1] : 0.0;
        });
  }

  Kokkos::parallel_for(
      "fempd::coupled::fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n;
        const size_t begin = node_ptr(n);
        const int ncols = int(node_ptr(n + 1) - begin);
        auto write_block = [&](int slot, GO col_node, double b00, double b01, double b10, double b11) {
          const double blk[2][2] = {{b00, b01}, {b10, b11}};
          LO lc = 0;
          if (!values_only) lc = col_node >= n0 && col_node < n1 ? LO(col_node - n0) : local_col.local(col_node);
          for (int r = 0; r < dim; ++r) {
            const size_t base = size_t(dim) * (size_t(dim) * begin + size_t(r) * ncols) + size_t(slot) * dim;
            for (int cc = 0; cc < dim; ++cc) {
              if (!values_only) colv(base + cc) = lc * dim + cc;
              valv(base + cc) = blk[r][cc];
            }
          }
        };
        if (rules.bond_row(n)) {
          // Columns in global order are: partners below g, g, partners above. Local
          // order puts owned columns first; rows whose partners are all owned (the
          // bulk) keep global order and need no count.
          int n_left = 0, n_mine = 0;
          bool all_owned = true;
          rules.for_each_bond(n, [&](GO col, int) {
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
          rules.for_each_bond(n, [&](GO col, int st) {
            if (!self_placed && col > g) {
              self_q = q++;  // the diagonal's slot
              self_placed = true;
            }
            const double b00 = coef(st, 0), b01 = coef(st, 1), b11 = coef(st, 2);
            s00 += b00;
            s01 += b01;
            s11 += b11;
            write_block(slot_of(q, col), col, -b00, -b01, -b01, -b11);
            ++q;
          });
          if (!self_placed) self_q = q;
          write_block(slot_of(self_q, g), g, s00, s01, s01, s11);
        } else {
          double acc[9][kMaxDim][kMaxDim];
          const GO i = grid.ix(g), j = grid.iy(g);
          fem_row_blocks(grid, Ke, i, j, complement, regions, acc);
          int n_left = 0, n_mine = 0;
          for_each_box_node(grid, i, j, [&](int, GO col) {
            if (col < n0) ++n_left;
            else if (col < n1) ++n_mine;
          });
          int q = 0;
          for_each_box_node(grid, i, j, [&](int p, GO col) {
            write_block(sorted_slot(q, col, n0, n1, n_left, n_mine), col, acc[p][0][0],
                        dim == 2 ? acc[p][0][1] : 0.0, dim == 2 ? acc[p][1][0] : 0.0,
                        dim == 2 ? acc[p][1][1] : 0.0);
            ++q;
          });
        }
      });
}

CoupledRows assemble_coupled_rows(const CoupledRowsInput& in) {
  CoupledRows rows = build_coupled_graph(in);
  fill_coupled_rows(in, rows, false);
  return rows;
}

}  // namespace fempd
