// Internals shared by the CSR assembly (coupled_csr.cpp) and the matrix-free
// operator (matrix_free.cpp): which columns a row has and what its blocks are
// (for_each_row_column, for_each_row_entry).
#pragma once

#include "coupled_csr.hpp"

namespace fempd::detail {

// One dim x dim block of K at a node column, as every traversal hands it on. BD is 2
// for 1D and 2D rows (a 1D block is v[0][0], its other entries 0) and 3 in 3D.
template <int BD>
struct Block {
  double v[BD][BD];
};

// The block size of a grid dimension's rows.
template <int Dim>
inline constexpr int kBlockDim = Dim == 3 ? 3 : 2;

// Bond blocks k e (x) e per stencil offset, symmetric: (xx, xy, yy, xz, yz, zz); the
// last three are 0 below 3D.
using BondBlockTable = DeviceView<double* [6]>;

// One layer (fixed k) of the box of nodes around node (i, j, k): f(p0 + (ox + 1) +
// 3 (oy + 1), node) for oy in -1..1 (0 in 1D) and ox in -1..1, inside the grid.
template <bool Three, class F>
KOKKOS_INLINE_FUNCTION void for_each_box_layer_node(const GridDesc& grid, GO i, GO j, GO k, int p0, F&& f) {
  const int oy_lo = grid.dim == 1 ? 0 : -1, oy_hi = grid.dim == 1 ? 0 : 1;
  for (int oy = oy_lo; oy <= oy_hi; ++oy)
    for (int ox = -1; ox <= 1; ++ox) {
      const int p = p0 + (ox + 1) + 3 * (oy + 1);
      if constexpr (Three) {
        if (grid.inside(i + ox, j + oy, k)) f(p, grid.node(i + ox, j + oy, k));
      } else if (grid.inside(i + ox, j + oy)) {
        f(p, grid.node(i + ox, j + oy));
      }
    }
}

// The box of nodes around a FEM node g: 3 (1D), 3 x 3 (2D) or 3 x 3 x 3 (3D), at
// offsets o in {-1, 0, 1}, box position p = (ox + 1) + 3 (oy + 1) + 9 (oz + 1) in 3D;
// oy = 0 in 1D and p < 9 below 3D. Visits in increasing global id. The planar walk
// has no third loop: with one, the 2D patch's column marking took 3 % more
// instructions (callgrind, inputs/plate2d_patch.yaml at spacing 0.1).
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_box_node(const GridDesc& grid, GO g, F&& f) {
  const GO i = grid.ix(g), j = grid.iy(g);
  if (grid.dim != 3) return for_each_box_layer_node<false>(grid, i, j, 0, 0, f);
  const GO k = grid.iz(g);
  for (int oz = -1; oz <= 1; ++oz) for_each_box_layer_node<true>(grid, i, j, k + oz, 9 * (oz + 1), f);
}

// Sum of the element blocks of every element around node (i, j), per box node.
// An element is a cell with at least one FEM node: around a FEM node every cell is
// one (check_cells = false); around a PD node each cell is checked.
// Elements inside a material zone are scaled by its modulus ratio. Zoned is a
// template parameter so that scenes without zones pay nothing in the hot loops (a
// run-time test there cost 45 % of the values phase, by fempd_bench_assembly on a
// 1e6-node grid against the build before zones). Forced inline: once the box walk
// knew 3D, GCC called it out of line from the matrix-free apply, whose 2D element
// rows then took 15 % more instructions (callgrind, inputs/plate2d_patch.yaml at
// spacing 0.1; benchmarks/notes.md, "3D element rows").
template <bool Zoned>
KOKKOS_FORCEINLINE_FUNCTION void fem_row_blocks(const GridDesc& grid, const fem::ElementMatrix& Ke,
                                           const MaterialZones& zones, GO i, GO j, bool check_cells,
                                           const RegionMap& regions, double acc[9][fem::kMaxElementDim][fem::kMaxElementDim]) {
  const int dim = grid.dim;
  for (int p = 0; p < 9; ++p)
    for (int a = 0; a < fem::kMaxElementDim; ++a)
      for (int b = 0; b < fem::kMaxElementDim; ++b) acc[p][a][b] = 0.0;
  const int cy_lo = dim == 1 ? 0 : -1;
  const int nbx = 2, nby = dim == 1 ? 1 : 2;  // nodes per element along each axis
  for (int cy = cy_lo; cy <= 0; ++cy)
    for (int cx = -1; cx <= 0; ++cx) {
      const GO ci = i + cx, cj = j + cy;  // element's lower-left node
      if (ci < 0 || ci >= grid.nx - 1) continue;
      if (dim == 2 && (cj < 0 || cj >= grid.ny - 1)) continue;
      if (check_cells && regions.cell_all_pd(grid, ci, cj)) continue;
      const int a = int(i - ci) + 2 * int(j - cj);  // this node inside the element
      double s = 1.0;
      if constexpr (Zoned) s = zones.element_scale(grid, ci, cj);
      for (int by = 0; by < nby; ++by)
        for (int bx = 0; bx < nbx; ++bx) {
          const int b = bx + 2 * by;
          const int p = (cx + bx + 1) + 3 * (cy + by + 1);
          for (int r = 0; r < dim; ++r)
            for (int c = 0; c < dim; ++c) acc[p][r][c] += s * Ke.k[dim * a + r][dim * b + c];
        }
    }
}

// The 3D element row of node (i, j, k): the summed hexahedron blocks of every cell
// around it, per box node p (for_each_box_node's numbering). Cells as in
// fem_row_blocks: around a PD node (check_cells) a cell of eight PD nodes is no
// element; a cell in a material zone is scaled by its modulus ratio (Zoned).
template <bool Zoned>
KOKKOS_INLINE_FUNCTION void hex8_row_blocks(const GridDesc& grid, const fem::Hex8Table& Ke, const MaterialZones& zones,
                                            GO i, GO j, GO k, bool check_cells, const RegionMap& regions,
                                            double acc[27][3][3]) {
  for (int p = 0; p < 27; ++p)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) acc[p][a][b] = 0.0;
  for (int cz = -1; cz <= 0; ++cz)
    for (int cy = -1; cy <= 0; ++cy)
      for (int cx = -1; cx <= 0; ++cx) {
        const GO ci = i + cx, cj = j + cy, ck = k + cz;  // the cell's lowest corner
        if (ci < 0 || ci >= grid.nx - 1 || cj < 0 || cj >= grid.ny - 1 || ck < 0 || ck >= grid.nz - 1) continue;
        if (check_cells && regions.cell_all_pd(grid, ci, cj, ck)) continue;
        const int a = -cx + 2 * -cy + 4 * -cz;  // this node inside the cell
        double s = 1.0;
        if constexpr (Zoned) s = zones.element_scale_3d(grid, ci, cj, ck);
        for (int b = 0; b < 8; ++b) {
          const int p = (cx + b % 2 + 1) + 3 * (cy + (b / 2) % 2 + 1) + 9 * (cz + b / 4 + 1);
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) acc[p][r][c] += s * Ke(3 * a + r, 3 * b + c);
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

// Counts one row's columns and marks its ghost columns in a column window. Only
// ghosts need a mark: every owned node is a column (its own diagonal), and
// finalize_column_layout numbers the owned range without reading marks. Only rows
// within reach of the owned range's ends (edge_row) can have ghosts, so the bulk
// tests nothing per column. Rows share ghosts, so the mark is atomic - and rare: an
// atomic per column made a threaded build's graph phase 5x the Serial build's (2D,
// 4e4 nodes; Serial Kokkos compiles atomics to plain stores; docs/threads.md).
struct ColumnMarker {
  int* marks;  // the window's marks (ColumnLayout::marks.data())
  GO lo, n0, n1;
  bool edge_row;
  size_t count = 0;

  KOKKOS_INLINE_FUNCTION void operator()(GO col) {
    if (edge_row && (col < n0 || col >= n1)) Kokkos::atomic_exchange(&marks[col - lo], 1);
    ++count;
  }
};

// Writes dim x dim blocks of node rows into the local CSR (the layout
// build_coupled_graph makes): a row's first entry `begin`, its column count `ncols`.
// ValuesOnly leaves the column indices as they are (a refill). Made once per kernel
// and captured: made per row, it copied its Views (reference counts) per row, and the
// bond refill took 1.16-1.74x the build before it (fempd_bench_assembly, 1e6 nodes,
// m = 3, 2 ranks, three alternating pairs); made once, 0.80-1.06x in four pairs.
template <int Dim, bool ValuesOnly>
struct RowWriter {
  ColumnLayout local_col;
  DeviceView<LO*> colv;
  DeviceView<double*> valv;
  GO n0, n1;

  KOKKOS_INLINE_FUNCTION void operator()(size_t begin, int ncols, int slot, GO col_node,
                                         const Block<kBlockDim<Dim>>& blk) const {
    LO lc = 0;
    if constexpr (!ValuesOnly) lc = col_node >= n0 && col_node < n1 ? LO(col_node - n0) : local_col.local(col_node);
    for (int r = 0; r < Dim; ++r) {
      const size_t base = size_t(Dim) * (size_t(Dim) * begin + size_t(r) * ncols) + size_t(slot) * Dim;
      for (int cc = 0; cc < Dim; ++cc) {
        if constexpr (!ValuesOnly) colv(base + cc) = lc * Dim + cc;
        valv(base + cc) = blk.v[r][cc];
      }
    }
  }
};

// The element row of node g in global column order: visit(q, col, block) with the
// summed element blocks of fem_row_blocks (1D and 2D).
template <bool Zoned, class Visit>
KOKKOS_INLINE_FUNCTION void for_each_element_row_entry(const GridDesc& grid, const fem::ElementMatrix& Ke,
                                                       const MaterialZones& zones, GO g, bool check_cells,
                                                       const RegionMap& regions, Visit&& visit) {
  double acc[9][fem::kMaxElementDim][fem::kMaxElementDim];
  fem_row_blocks<Zoned>(grid, Ke, zones, grid.ix(g), grid.iy(g), check_cells, regions, acc);
  const bool two = grid.dim == 2;
  int q = 0;
  for_each_box_node(grid, g, [&](int p, GO col) {
    const Block<2> b{{{acc[p][0][0], two ? acc[p][0][1] : 0.0}, {two ? acc[p][1][0] : 0.0, two ? acc[p][1][1] : 0.0}}};
    visit(q++, col, b);
  });
}

// The 3D element row of node g in global column order: visit(q, col, block) with the
// summed hexahedron blocks of hex8_row_blocks.
template <bool Zoned, class Visit>
KOKKOS_INLINE_FUNCTION void for_each_hex8_row_entry(const GridDesc& grid, const fem::Hex8Table& Ke,
                                                    const MaterialZones& zones, GO g, bool check_cells,
                                                    const RegionMap& regions, Visit&& visit) {
  double acc[27][3][3];
  hex8_row_blocks<Zoned>(grid, Ke, zones, grid.ix(g), grid.iy(g), grid.iz(g), check_cells, regions, acc);
  int q = 0;
  for_each_box_node(grid, g, [&](int p, GO col) {
    Block<3> b;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b.v[r][c] = acc[p][r][c];
    visit(q++, col, b);
  });
}

// How many of FEM node g's box columns lie left of the owned range [n0, n1) and
// inside it: what sorted_slot needs (write_element_box, lps_rows_detail.hpp).
KOKKOS_INLINE_FUNCTION void count_box_sides(const GridDesc& grid, GO g, GO n0, GO n1, int& n_left, int& n_mine) {
  n_left = n_mine = 0;
  for_each_box_node(grid, g, [&](int, GO col) {
    if (col < n0) ++n_left;
    else if (col < n1) ++n_mine;
  });
}

// Row pointers and storage for rows whose node column counts sit at node_ptr(n + 1)
// (turned into offsets here); recycle as in build_coupled_graph.
void allocate_rows(CoupledRows& out, GO n_owned, const CoupledRows* recycle);

// A new graph for `in`'s rows: the column layout mark(node_ptr) returns, having
// stored each row node's column count at node_ptr(n + 1) (a model's mark_columns,
// model_rows.hpp), then row pointers and storage (allocate_rows).
template <class Mark>
CoupledRows new_graph(const CoupledRowsInput& in, const CoupledRows* recycle, Mark&& mark) {
  CoupledRows out;
  out.grid = in.grid;
  out.node_ptr = DeviceView<size_t*>("fempd::node_row_ptr", in.n_owned + 1);
  out.columns = mark(out.node_ptr);
  allocate_rows(out, in.n_owned, recycle);
  return out;
}

// Which columns a row has, shared by the graph and the fill kernels.
struct RowRules {
  GridDesc grid;
  GO n0, n1;
  DeviceView<std::uint8_t*> is_pd;
  DeviceView<size_t*> fam_off;
  DeviceView<GO*> fam_nbr;
  DeviceView<int*> fam_st;
  DeviceView<double*> fam_factor;  // empty unless the rows are Scaled
  DeviceView<pd::StencilEntry*> stencil;
  CouplingRule rule;
  RegionMap regions;
  MaterialZones zones;
  pd::SurfaceFactors surface;  // empty: no surface correction
  fem::Hex8Table hex8;  // 3D element rows

  explicit RowRules(const CoupledRowsInput& in)
      : grid(in.grid), n0(in.n0), n1(in.n0 + in.n_owned), is_pd(in.owned_is_pd),
        fam_off(in.families.offsets), fam_nbr(in.families.neighbor), fam_st(in.families.stencil),
        fam_factor(in.families.factor), stencil(in.stencil), rule(in.rule), regions(in.regions),
        zones(in.zones), surface(in.surface), hex8(in.hex8) {}

  // Rows with bonds: PD rows (coupled) or FEM rows (complement).
  KOKKOS_INLINE_FUNCTION bool bond_row(GO n) const { return rule.bond_row(is_pd(n) != 0); }

  // Bond partners of owned node n in increasing global id, as (node, stencil
  // entry, factor): the PD family (coupled), or the PD nodes whose horizon holds n
  // (complement). The factor is the bond's state (bond_state.hpp) where Scaled,
  // else 1. Complement bonds end at a FEM node, which no crack reaches (the model
  // refuses it: model/crack_checks.hpp), so their factor is the zones' scale times
  // the surface correction's, as the PD end's family has it.
  template <bool Scaled, class F>
  KOKKOS_INLINE_FUNCTION void for_each_bond(GO n, F&& f) const {
    if (rule.partners_are_family()) {
      for (size_t q = fam_off(n); q < fam_off(n + 1); ++q) {
        if constexpr (Scaled) f(fam_nbr(q), fam_st(q), fam_factor(q));
        else f(fam_nbr(q), fam_st(q), 1.0);
      }
      return;
    }
    const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    for (int s = 0; s < int(stencil.extent(0)); ++s) {
      const GO ii = i + stencil(s).di, jj = j + stencil(s).dj, kk = k + stencil(s).dk;
      if (!grid.inside(ii, jj, kk)) continue;
      const GO col = grid.node(ii, jj, kk);
      if (!regions.is_pd(col)) continue;
      if constexpr (Scaled) {
        const double c = surface.empty() ? 1.0 : surface.bond(grid, g, col, stencil(s));
        f(col, s, zones.bond_scale(grid, g, col) * c);
      } else {
        f(col, s, 1.0);
      }
    }
  }
};

// The one traversal of a row (node n's rows), used by the graph, the CSR fill and
// refill (coupled_csr.cpp), the matrix-free apply and the crossing forces
// (matrix_free.cpp), and through those by the out-of-balance operator. Columns come
// in increasing global id; a column's place in that order is its q.
//
// for_each_row_column: f(col) for every column of the row, the diagonal included.
template <class F>
KOKKOS_INLINE_FUNCTION void for_each_row_column(const RowRules& rules, GO n, F&& f) {
  const GO g = rules.n0 + n;
  if (rules.bond_row(n)) {
    bool self_done = false;
    rules.for_each_bond<false>(n, [&](GO col, int, double) {
      if (!self_done && col > g) f(g), self_done = true;
      f(col);
    });
    if (!self_done) f(g);
    return;
  }
  for_each_box_node(rules.grid, g, [&](int, GO col) { f(col); });
}

// The block of stencil offset st scaled by s (a bond's factor), and its negative.
template <int BD>
KOKKOS_INLINE_FUNCTION Block<BD> bond_block_of(const BondBlockTable& coef, int st, double s) {
  Block<BD> b;
  b.v[0][0] = s * coef(st, 0);
  b.v[0][1] = b.v[1][0] = s * coef(st, 1);
  b.v[1][1] = s * coef(st, 2);
  if constexpr (BD == 3) {
    b.v[0][2] = b.v[2][0] = s * coef(st, 3);
    b.v[1][2] = b.v[2][1] = s * coef(st, 4);
    b.v[2][2] = s * coef(st, 5);
  }
  return b;
}

// for_each_row_entry: visit(q, col, block), K's block at column col (BD: kBlockDim).
// Element rows visit in global order. A bond row visits its bonds (blocks -k e e^T)
// in global order and then its diagonal (the sum of their k e e^T) with the
// diagonal's own q, so that the diagonal's value is known when it is visited.
// Element rows are bars and Q4s (BD = 2) or hexahedra (BD = 3).
template <bool Scaled, int BD = 2, class Visit>
KOKKOS_INLINE_FUNCTION void for_each_row_entry(const RowRules& rules, const BondBlockTable& coef,
                                               const fem::ElementMatrix& Ke, GO n, Visit&& visit) {
  const GridDesc& grid = rules.grid;
  const GO g = rules.n0 + n;
  if (rules.bond_row(n)) {
    Block<BD> sum{};
    int q = 0, self_q = -1;
    rules.for_each_bond<Scaled>(n, [&](GO col, int st, double s) {
      if (self_q < 0 && col > g) self_q = q++;
      const Block<BD> b = bond_block_of<BD>(coef, st, s);
      Block<BD> minus;
      for (int a = 0; a < BD; ++a)
        for (int c = 0; c < BD; ++c) {
          sum.v[a][c] += b.v[a][c];
          minus.v[a][c] = -b.v[a][c];
        }
      visit(q, col, minus);
      ++q;
    });
    visit(self_q < 0 ? q : self_q, g, sum);
    return;
  }
  if constexpr (BD == 2)
    for_each_element_row_entry<Scaled>(grid, Ke, rules.zones, g, rules.rule.element_cells_tested(), rules.regions,
                                       visit);
  else
    for_each_hex8_row_entry<Scaled>(grid, rules.hex8, rules.zones, g, rules.rule.element_cells_tested(), rules.regions,
                                    visit);
}

// Rows need per-bond and per-element scales when bonds carry factors or elements
// sit in zones. Zones come with factors (model/model.cpp builds both); a zoned
// input without them is a caller's error, refused rather than assembled unzoned.
bool scaled_rows(const CoupledRowsInput& in);

// Bond blocks k e (x) e per stencil offset (BondBlockTable), k = c beta V^2 / r.
BondBlockTable bond_block_table(const CoupledRowsInput& in);

// What 3D rows need: hexahedra (whose matrix, in.hex8, element rows take) wherever a
// row holds elements. Throws std::logic_error otherwise; a no-op below 3D.
void check_3d_rows(const CoupledRowsInput& in);

// The farthest column any row of `in` can have, in global-id distance.
GO row_column_reach(const CoupledRowsInput& in);

}  // namespace fempd::detail
