// The reductions behind the out-of-balance diagnostics straight from the kernels:
// compensated component sums against a long double sum, the force across a cut
// (CSR and matrix-free) against the dense rows. Their order of combination follows
// the schedule, so the digest holds them as values with a round-off tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "digest.hpp"
#include "kokkos_kernels/equilibrium_kernels.hpp"
#include "kernel_problem.hpp"
#include "kokkos_kernels/matrix_free.hpp"

namespace fempd::direct {
namespace {

const char* kReordered = "parallel_reduce joins partial double-double sums in the schedule's order";

TEST(DirectSums, ComponentSumsEqualALongDoubleSum) {
  const PlateSpec spec;
  const std::vector<double> u = test_field(spec.grid());
  const auto v = to_device("direct::v", u);
  for (int comp = 0; comp < 2; ++comp) {
    long double sum = 0, abs_sum = 0;
    for (size_t k = size_t(comp); k < u.size(); k += 2) {
      sum += u[k];
      abs_sum += std::abs(u[k]);
    }
    const ComponentSums s = component_sums(v, 2, comp);
    EXPECT_NEAR(s.sum.value(), double(sum), 1e-15 * double(abs_sum));
    EXPECT_NEAR(s.sum_abs.value(), double(abs_sum), 1e-15 * double(abs_sum));
    const std::string tag = "sums.comp" + std::to_string(comp);
    record_close(tag + ".sum", s.sum.value(), double(abs_sum), 1e-15, kReordered);
    record_close(tag + ".abs", s.sum_abs.value(), double(abs_sum), 1e-15, kReordered);
  }
}

// Force across x = 1.05 by the rows of each region: for row i on one side and
// column j on the other, sign(x_i - cut) (-K_ij) (u_i - u_j), summed (equilibrium_kernels.hpp).
TEST(DirectSums, CrossingForcesEqualTheDenseRows) {
  const PlateSpec spec;
  const GridDesc grid = spec.grid();
  const int dim = 2;
  const double cut = 1.05, reach = 4 * spec.dx;
  const std::vector<double> u = test_field(grid);
  const DenseMatrix K = dense_rows(spec, false, [](GO, GO) { return 1.0; });
  for (bool pd_rows : {true, false})
    for (int comp = 0; comp < dim; ++comp) {
      long double expect = 0, scale = 0;
      for (GO i = 0; i < grid.num_nodes(); ++i) {
        if (spec.is_pd(i) != pd_rows) continue;
        const double side = grid.x(i) > cut ? 1.0 : -1.0;
        for (GO j = 0; j < grid.num_nodes(); ++j) {
          if ((grid.x(j) > cut) == (grid.x(i) > cut)) continue;
          for (int c = 0; c < dim; ++c) {
            const double t = -side * K.at(i * dim + comp, j * dim + c) * (u[size_t(i * dim + c)] - u[size_t(j * dim + c)]);
            expect += t;
            scale += std::abs(t);
          }
        }
      }
      ASSERT_GT(scale, 0.0L);
      double csr_total = 0, mf_total = 0;
      for (const RankPart& p : make_partition(spec, 3)) {
        const CoupledRowsInput in = p.input(false);
        const CoupledRows rows = assemble_coupled_rows(in);
        csr_total += crossing_force(grid, rows, p.owned_is_pd, pd_rows, on_columns(rows.columns, dim, u), cut, reach, comp).value();
        const MatrixFreeRows op = make_matrix_free_rows(in);
        mf_total += matrix_free_crossing_force(op, pd_rows, on_columns(op.columns, dim, u), cut, reach, comp).value();
      }
      EXPECT_NEAR(csr_total, double(expect), 1e-14 * double(scale));
      EXPECT_NEAR(mf_total, double(expect), 1e-14 * double(scale));
      const std::string tag = std::string("crossing.") + (pd_rows ? "pd" : "fem") + std::to_string(comp);
      record_close(tag + ".csr", csr_total, double(scale), 1e-15, kReordered);
      record_close(tag + ".matrix_free", mf_total, double(scale), 1e-15, kReordered);
    }
}

}  // namespace
}  // namespace fempd::direct
