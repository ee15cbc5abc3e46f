// output.matrix (LinearSystem::write_system): the MatrixMarket files hold the very
// system fempd solved. Read back here with a reader of our own and checked against
// the assembled matrix, the constraints, fempd's solution and the rigid-body modes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A MatrixMarket file: coordinate (1-based) or dense array (column-major).
struct MatrixMarket {
  long long rows = 0, cols = 0;
  std::map<std::pair<long long, long long>, double> entries;  // coordinate
  std::vector<double> dense;                                   // array
};

MatrixMarket read_mtx(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const bool coordinate = line.find("coordinate") != std::string::npos;
  while (std::getline(in, line) && line[0] == '%') {
  }
  MatrixMarket m;
  std::istringstream size(line);
  long long nnz = 0;
  size >> m.rows >> m.cols;
  if (coordinate) {
    size >> nnz;
    for (long long k = 0; k < nnz; ++k) {
      long long i, j;
      double v;
      in >> i >> j >> v;
      m.entries[{i - 1, j - 1}] += v;
    }
  } else {
    m.dense.resize(size_t(m.rows * m.cols));
    for (double& v : m.dense) in >> v;
  }
  return m;
}

}  // namespace

TEST(WriteSystem, MatrixMarketFilesHoldTheSolvedSystem) {
  const std::string dir = "build/test_output/matrix-np" + std::to_string(mpi_size(testkit::world()));
  SceneOptions o;
  o.overrides = {"parameters.model=coupled", "output.matrix=true"};
  const Scene scene = load_scene("inputs/plate2d_table1.yaml", o);
  RunOptions run;
  run.quiet = true;
  run.out_dir = dir;
  const RunResult r = run_scene(scene, testkit::world(), run);

  // The assembled matrix, gathered, against the file row by row.
  const Model model = build_model(scene, testkit::world());
  const AssembledRows rows = assemble_rows(model, testkit::world());
  const auto K = testkit::gather_matrix(rows.rows, 2, testkit::world());
  if (mpi_rank(testkit::world()) != 0) return;
  const MatrixMarket A = read_mtx(dir + "/matrix.mtx"), b = read_mtx(dir + "/rhs.mtx");
  const MatrixMarket u = read_mtx(dir + "/solution.mtx"), modes = read_mtx(dir + "/near_null_space.mtx");
  const long long n = r.dofs;
  ASSERT_EQ(A.rows, n);
  ASSERT_EQ(b.rows, n);
  ASSERT_EQ(u.rows, n);
  ASSERT_EQ(modes.rows, n);
  ASSERT_EQ(modes.cols, 3);
  std::vector<char> fixed(size_t(n), 0);
  for (size_t d = 0; d < r.nodes_table.fixed.size(); ++d) fixed[d] = char(r.nodes_table.fixed[d]);
  double kmax = 0;
  for (const auto& [ij, v] : K) kmax = std::max(kmax, std::fabs(v));
  int constrained = 0;
  for (const auto& [ij, v] : K) {
    const auto it = A.entries.find(ij);
    const double written = it == A.entries.end() ? 0.0 : it->second;
    if (fixed[size_t(ij.first)]) {
      // A constrained row keeps its diagonal only.
      EXPECT_NEAR(written, ij.first == ij.second ? v : 0.0, 1e-14 * kmax) << ij.first << "," << ij.second;
      constrained += ij.first == ij.second;
    } else {
      EXPECT_NEAR(written, v, 1e-14 * kmax) << ij.first << "," << ij.second;
    }
  }
  EXPECT_EQ(constrained, 3);  // the Table 1 plate's three supported dofs
  // fempd's solution solves the written system to the residual it reported.
  std::vector<double> Au(size_t(n), 0.0);
  for (const auto& [ij, v] : A.entries) Au[size_t(ij.first)] += v * u.dense[size_t(ij.second)];
  double rr = 0, bb = 0;
  for (long long i = 0; i < n; ++i) {
    rr += (b.dense[size_t(i)] - Au[size_t(i)]) * (b.dense[size_t(i)] - Au[size_t(i)]);
    bb += b.dense[size_t(i)] * b.dense[size_t(i)];
  }
  EXPECT_LE(std::sqrt(rr / bb), 2.0 * r.solve->relative_residual + 1e-14);
  // The loads are the right-hand side away from the supports.
  for (long long i = 0; i < n; ++i)
    if (!fixed[size_t(i)]) {
      EXPECT_EQ(b.dense[size_t(i)], r.nodes_table.external[size_t(i)]) << i;
    }
  // Rigid-body modes are the null space of the unconstrained K (rows sum to zero
  // against translations and, for the linear rotation field, vanish too).
  for (int mode = 0; mode < 3; ++mode) {
    std::vector<double> Km(size_t(n), 0.0);
    for (const auto& [ij, v] : K) Km[size_t(ij.first)] += v * modes.dense[size_t(mode * n + ij.second)];
    for (long long i = 0; i < n; ++i) EXPECT_NEAR(Km[size_t(i)], 0.0, 1e-12 * kmax) << "mode " << mode << " row " << i;
  }
}
