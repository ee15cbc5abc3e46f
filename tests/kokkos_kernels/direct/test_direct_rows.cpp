// The coupled rows (CSR fill, values-only refill) and the operators on them
// (ordered apply, matrix-free apply), straight from the kernels, against the dense
// brute-force assembly of kernel_problem.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "digest.hpp"
#include "kernel_problem.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "kokkos_kernels/ordered_apply.hpp"

namespace fempd::direct {
namespace {

double unit_factor(GO, GO) { return 1.0; }

// The factor of bond i -> j with a crack along y = yc, x in [xa, xb], between two
// rows of nodes: 0 where the bond's segment meets it (decided here by hand).
std::function<double(GO, GO)> horizontal_crack(const GridDesc& grid, double yc, double xa, double xb) {
  return [=](GO i, GO j) {
    const double yi = grid.y(i), yj = grid.y(j);
    if ((yi - yc) * (yj - yc) > 0) return 1.0;
    const double x = grid.x(i) + (grid.x(j) - grid.x(i)) * (yc - yi) / (yj - yi);
    return x >= xa && x <= xb ? 0.0 : 1.0;
  };
}

// Every entry of the part's rows equals the dense matrix; every nonzero of the
// dense rows is in the graph; the ghosts are the columns outside the owned range.
void expect_rows_equal_dense(const RankPart& p, const CoupledRows& rows, const DenseMatrix& K,
                             const std::string& tag) {
  const int dim = p.spec.dim;
  const auto row_ptr = to_host_vector(rows.csr.row_ptr);
  const auto col = to_host_vector(rows.csr.col);
  const auto val = to_host_vector(rows.csr.val);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  ASSERT_TRUE(std::is_sorted(ghosts.begin(), ghosts.end())) << tag;
  std::set<GO> used_ghosts;
  double scale = 0;
  for (double v : K.a) scale = std::max(scale, std::abs(v));
  for (GO r = 0; r < p.n_owned * dim; ++r) {
    const GO grow = p.n0 * dim + r;
    std::set<GO> seen;
    for (size_t q = row_ptr[size_t(r)]; q < row_ptr[size_t(r + 1)]; ++q) {
      const GO node = column_node(rows.columns, ghosts, col[q] / dim);
      const GO gcol = node * dim + col[q] % dim;
      if (node < p.n0 || node >= p.n0 + p.n_owned) used_ghosts.insert(node);
      ASSERT_TRUE(seen.insert(gcol).second) << tag << ": column " << gcol << " twice in row " << grow;
      ASSERT_NEAR(val[q], K.at(grow, gcol), 1e-13 * scale) << tag << " row " << grow << " column " << gcol;
    }
    for (GO c = 0; c < K.n; ++c)
      if (K.at(grow, c) != 0.0) {
        ASSERT_TRUE(seen.count(c)) << tag << ": row " << grow << " lacks column " << c;
      }
  }
  EXPECT_EQ(std::vector<GO>(used_ghosts.begin(), used_ghosts.end()), ghosts) << tag;
}

TEST(DirectRows, CoupledAndComplementRowsEqualTheDenseAssembly) {
  PlateSpec bar;
  bar.dim = 1;
  bar.nx = 41;
  bar.dx = 0.025;
  bar.pd = Box{0.3, 0.7, 0, 0};
  PlateSpec moment;
  moment.moment = true;
  int case_no = 0;
  for (const PlateSpec& spec : {PlateSpec{}, moment, bar}) {
    for (bool complement : {false, true}) {
      const DenseMatrix K = dense_rows(spec, complement, unit_factor);
      for (int parts : {1, 3})
        for (const RankPart& p : make_partition(spec, parts)) {
          const CoupledRows rows = assemble_coupled_rows(p.input(complement));
          const std::string tag = "rows.case" + std::to_string(case_no++);
          expect_rows_equal_dense(p, rows, K, tag);
          record_exact(tag + ".row_ptr", rows.csr.row_ptr);
          record_exact(tag + ".col", rows.csr.col);
          record_exact(tag + ".val", rows.csr.val);
          record_exact(tag + ".ghosts", rows.columns.ghosts);
        }
    }
  }
}

// A crack breaks bonds; the values-only refill on the uncracked graph gives the
// cracked matrix: the same bits as a fresh assembly, and the dense rows with those
// bonds' factors 0 (crossing decided here by hand: the crack is the horizontal
// segment y = yc, x in [xa, xb], between two rows of nodes).
TEST(DirectRows, RefillAfterACrackEqualsAFreshAssemblyAndTheDenseRows) {
  PlateSpec spec;
  const double yc = 0.85, xa = 0.7613, xb = 1.3387;
  spec.stateful = true;
  PlateSpec cracked = spec;
  cracked.cracks = {pd::CrackSegment{xa, yc, xb, yc}};
  const DenseMatrix K = dense_rows(spec, false, horizontal_crack(spec.grid(), yc, xa, xb));
  int part_no = 0;
  for (int parts : {1, 3}) {
    const auto intact = make_partition(spec, parts);
    const auto broken = make_partition(cracked, parts);
    for (size_t k = 0; k < intact.size(); ++k) {
      CoupledRows rows = assemble_coupled_rows(intact[k].input(false));
      RankPart refilled = intact[k];
      Kokkos::deep_copy(refilled.families.factor, broken[k].families.factor);
      fill_coupled_rows(refilled.input(false), rows, true);
      const CoupledRows fresh = assemble_coupled_rows(broken[k].input(false));
      EXPECT_EQ(to_host_vector(rows.csr.col), to_host_vector(fresh.csr.col));
      EXPECT_EQ(to_host_vector(rows.csr.val), to_host_vector(fresh.csr.val));  // bit for bit
      const std::string tag = "refill.part" + std::to_string(part_no++);
      expect_rows_equal_dense(broken[k], rows, K, tag);
      record_exact(tag + ".val", rows.csr.val);
    }
  }
}

// y = K u by the ordered apply and by the matrix-free apply, against the dense
// product; the ordered product is the same bits on every partition.
TEST(DirectRows, OrderedAndMatrixFreeProductsEqualTheDenseProduct) {
  PlateSpec spec;
  spec.stateful = true;
  spec.cracks = {pd::CrackSegment{0.7613, 0.85, 1.3387, 0.85}};
  const GridDesc grid = spec.grid();
  const int dim = spec.dim;
  const std::vector<double> u = test_field(grid);
  std::vector<double> whole;  // the ordered product on one part
  int part_no = 0;
  for (int parts : {1, 3}) {
    std::vector<double> assembled;
    for (const RankPart& p : make_partition(spec, parts)) {
      const CoupledRowsInput in = p.input(false);
      const CoupledRows rows = assemble_coupled_rows(in);
      const auto u_col = on_columns(rows.columns, dim, u);
      DeviceView<double*> y("direct::y", p.n_owned * dim), y_mf("direct::y_mf", p.n_owned * dim);
      ordered_apply(rows, dim, u_col, y);
      const MatrixFreeRows op = make_matrix_free_rows(in);
      ASSERT_EQ(to_host_vector(op.columns.ghosts), to_host_vector(rows.columns.ghosts));
      matrix_free_apply(op, on_columns(op.columns, dim, u), y_mf);
      const auto hy = to_host_vector(y), hmf = to_host_vector(y_mf);
      assembled.insert(assembled.end(), hy.begin(), hy.end());
      const std::string tag = "apply.part" + std::to_string(part_no++);
      record_exact(tag + ".ordered", y);
      record_exact(tag + ".matrix_free", y_mf);
      double ymax = 0;
      for (double v : hy) ymax = std::max(ymax, std::abs(v));
      for (GO r = 0; r < p.n_owned * dim; ++r)
        EXPECT_NEAR(hmf[size_t(r)], hy[size_t(r)], 1e-12 * ymax) << tag << " dof " << p.n0 * dim + r;
    }
    if (parts == 1) {
      whole = assembled;
    } else {
      EXPECT_EQ(assembled, whole);  // bit for bit across partitions
    }
  }
  // The dense product, row by row with magnitudes as the scale of its round-off.
  const DenseMatrix K = dense_rows(spec, false, horizontal_crack(grid, 0.85, 0.7613, 1.3387));
  for (GO r = 0; r < K.n; ++r) {
    double y = 0, mag = 0;
    for (GO c = 0; c < K.n; ++c) {
      y += K.at(r, c) * u[size_t(c)];
      mag += std::abs(K.at(r, c) * u[size_t(c)]);
    }
    ASSERT_NEAR(whole[size_t(r)], y, 1e-13 * mag + 1e-300) << "dof " << r;
  }
}

// The state-based rows (lps_rows.cpp) against the dense LPS rows: intact and with a
// crack (the bond window filled across parts), coupled, moment-matched weights, at
// nu = 0.2 (A != 0), on 1 and 3 parts; then the values-only refill of the intact
// graph with the crack's factors, and the matrix-free operator on the cracked rows.
TEST(DirectRows, StateBasedRowsWithBrokenBondsEqualTheDenseLpsRows) {
  const double yc = 0.85, xa = 0.7613, xb = 1.3387;
  PlateSpec spec;
  spec.state_based = true;
  spec.moment = true;
  spec.nu = 0.2;
  spec.stateful = true;
  PlateSpec cracked = spec;
  cracked.cracks = {pd::CrackSegment{xa, yc, xb, yc}};
  const GridDesc grid = spec.grid();
  const DenseMatrix K_intact = dense_lps_rows(spec, unit_factor);
  const DenseMatrix K_cracked = dense_lps_rows(cracked, horizontal_crack(grid, yc, xa, xb));
  size_t changed = 0;
  for (size_t q = 0; q < K_intact.a.size(); ++q) changed += std::abs(K_intact.a[q] - K_cracked.a[q]) > 1e-12;
  EXPECT_GT(changed, 500u) << "the crack must change the rows";
  const std::vector<double> u = test_field(grid);
  int part_no = 0;
  for (int parts : {1, 3}) {
    const auto intact = make_partition(spec, parts);
    const auto broken = make_partition(cracked, parts);
    for (size_t k = 0; k < intact.size(); ++k) {
      const std::string tag = "lps.part" + std::to_string(part_no++);
      CoupledRows rows = assemble_coupled_rows(intact[k].input(false));
      expect_rows_equal_dense(intact[k], rows, K_intact, tag + ".intact");
      const CoupledRows fresh = assemble_coupled_rows(broken[k].input(false));
      expect_rows_equal_dense(broken[k], fresh, K_cracked, tag + ".cracked");
      // The refill: the crack's factors into the intact part's families and window.
      RankPart refilled = intact[k];
      Kokkos::deep_copy(refilled.families.factor, broken[k].families.factor);
      Kokkos::deep_copy(refilled.bond_window.factor, broken[k].bond_window.factor);
      fill_coupled_rows(refilled.input(false), rows, true);
      EXPECT_EQ(to_host_vector(rows.csr.col), to_host_vector(fresh.csr.col)) << tag;
      EXPECT_EQ(to_host_vector(rows.csr.val), to_host_vector(fresh.csr.val)) << tag;  // bit for bit
      record_exact(tag + ".row_ptr", rows.csr.row_ptr);
      record_exact(tag + ".col", rows.csr.col);
      record_exact(tag + ".val", rows.csr.val);
      // Matrix-free: f = K u on the cracked part, against the dense product.
      const MatrixFreeRows op = make_matrix_free_rows(broken[k].input(false));
      DeviceView<double*> y("direct::y_lps", broken[k].n_owned * spec.dim);
      matrix_free_apply(op, on_columns(op.columns, spec.dim, u), y);
      const auto hy = to_host_vector(y);
      record_exact(tag + ".matrix_free", y);
      for (GO r = 0; r < broken[k].n_owned * spec.dim; ++r) {
        const GO grow = broken[k].n0 * spec.dim + r;
        double dense = 0, mag = 0;
        for (GO c = 0; c < K_cracked.n; ++c) {
          dense += K_cracked.at(grow, c) * u[size_t(c)];
          mag += std::abs(K_cracked.at(grow, c) * u[size_t(c)]);
        }
        ASSERT_NEAR(hy[size_t(r)], dense, 1e-12 * mag + 1e-300) << tag << " dof " << grow;
      }
    }
  }
}

// The force models (kokkos_kernels/pd_models.hpp) through the same entry points: for
// each, the graph and the fill apart (build_coupled_graph, fill_coupled_rows) give the
// rows of assemble_coupled_rows bit for bit, and equal the dense rows of the model's
// definition. Each model's farthest column, from the dense rows, lies within
// column_reach of its model; the state-based rows reach past one horizon's window,
// which is why the model says two.
TEST(DirectRows, EachForceModelsGraphAndFillGiveItsRowsWithinItsReach) {
  for (const bool lps : {false, true}) {
    PlateSpec spec;
    spec.state_based = lps;
    spec.nu = lps ? 0.2 : 1.0 / 3.0;
    const GridDesc grid = spec.grid();
    const DenseMatrix K = lps ? dense_lps_rows(spec, unit_factor) : dense_rows(spec, false, unit_factor);
    GO farthest = 0;  // in global node id, over every nonzero of the dense rows
    for (GO r = 0; r < K.n; ++r)
      for (GO c = 0; c < K.n; ++c)
        if (K.at(r, c) != 0.0) farthest = std::max<GO>(farthest, std::abs(c / spec.dim - r / spec.dim));
    const GO one = column_reach(grid, spec.m, true, pd::ForceModel::BondBased);
    const GO own = column_reach(grid, spec.m, true, spec.force_model());
    EXPECT_LE(farthest, own) << (lps ? "lps" : "bond");
    if (lps) {
      EXPECT_GT(farthest, one) << "state-based rows reach past one horizon";
    }
    EXPECT_EQ(own, lps ? 2 * 4 * grid.nx + 2 * 4 : 4 * grid.nx + 4);  // stencil radius 4 at m = 3
    int part_no = 0;
    for (const RankPart& part : make_partition(spec, 3)) {
      const std::string tag = std::string(lps ? "lps" : "bond") + ".part" + std::to_string(part_no++);
      const CoupledRowsInput in = part.input(false);
      const CoupledRows whole = assemble_coupled_rows(in);
      CoupledRows phased = build_coupled_graph(in);
      fill_coupled_rows(in, phased, false);
      EXPECT_EQ(to_host_vector(phased.csr.row_ptr), to_host_vector(whole.csr.row_ptr)) << tag;
      EXPECT_EQ(to_host_vector(phased.csr.col), to_host_vector(whole.csr.col)) << tag;
      EXPECT_EQ(to_host_vector(phased.csr.val), to_host_vector(whole.csr.val)) << tag;
      EXPECT_EQ(to_host_vector(phased.columns.ghosts), to_host_vector(whole.columns.ghosts)) << tag;
      expect_rows_equal_dense(part, phased, K, tag);
    }
  }
}

}  // namespace
}  // namespace fempd::direct
