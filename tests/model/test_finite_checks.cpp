// NaN / Inf in the assembled matrix, the loads and the results: detected and
// reported with the node, its coordinates and the component where it appeared.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "model/finite_checks.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {


// Writes `value` into the entry (row node, column node), component (0, 0), on the rank owning the row.
void poke(CoupledRows& rows, const Model& model, GO row_node, GO col_node, double value) {
  if (row_node < model.owned.first || row_node >= model.owned.first + model.owned.count) return;
  auto row_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.row_ptr);
  auto col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.col);
  auto val = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.val);
  auto ghosts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.columns.ghosts);
  const int dim = model.dim();
  const GO r = (row_node - model.owned.first) * dim;
  for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q) {
    const LO lc = col(q) / dim;
    const GO node = lc < rows.columns.n_owned ? rows.columns.n0 + lc : ghosts(lc - rows.columns.n_owned);
    if (node == col_node && col(q) % dim == 0) {
      val(q) = value;
      Kokkos::deep_copy(rows.csr.val, val);
      return;
    }
  }
  FAIL() << "no entry (" << row_node << ", " << col_node << ")";
}

}  // namespace

TEST(FiniteChecks, NaNInjectedIntoTheMatrixIsReportedWithRowAndColumn) {
  // Bar of 101 nodes, PD on [0.4, 0.6]: node 50 is a PD node, bonded to node 52.
  const Model model = build_model(load_scene("inputs/bar1d_static.yaml"), MPI_COMM_WORLD);
  AssembledRows a = assemble_rows(model, MPI_COMM_WORLD);
  require_finite_matrix(a.rows.csr, a.rows, model, MPI_COMM_WORLD);  // clean: no throw
  poke(a.rows, model, 50, 52, std::numeric_limits<double>::quiet_NaN());
  poke(a.rows, model, 70, 71, std::numeric_limits<double>::infinity());  // a later row: not the one named
  const std::string msg = testkit::error_of([&] { require_finite_matrix(a.rows.csr, a.rows, model, MPI_COMM_WORLD); });
  EXPECT_NE(msg.find("stiffness matrix is not finite (NaN or Inf) in the row of node 50 (x = 0.500000), "
                     "component 0, at its column for node 52 (x = 0.520000)"),
            std::string::npos)
      << msg;
}

TEST(FiniteChecks, NaNInAVectorNamesTheNodeAndComponent) {
  const Model model = build_model(load_scene("inputs/plate2d_patch.yaml"), MPI_COMM_WORLD);
  DeviceView<double*> v("v", model.owned_dofs());
  require_finite(v, "test vector", model, MPI_COMM_WORLD);
  const GO node = model.num_nodes() / 2 + 3;
  auto h = Kokkos::create_mirror_view(v);
  Kokkos::deep_copy(h, v);
  if (node >= model.owned.first && node < model.owned.first + model.owned.count)
    h((node - model.owned.first) * 2 + 1) = -std::numeric_limits<double>::infinity();
  Kokkos::deep_copy(v, h);
  const std::string msg = testkit::error_of([&] { require_finite(v, "test vector", model, MPI_COMM_WORLD); });
  const std::string where = "at node " + std::to_string(node) + " (x = " + std::to_string(model.grid.x(node)) +
                            ", y = " + std::to_string(model.grid.y(node)) + "), component 1";
  EXPECT_NE(msg.find("the test vector is not finite (NaN or Inf) " + where), std::string::npos) << msg;
}

TEST(FiniteChecks, OverflowingStiffnessStopsBeforeTheSolve) {
  // E A / dx = 1e308 / 1e-3 overflows: the matrix holds Inf from the first row on.
  SceneOptions o;
  o.overrides = {"material.E=1e308", "domain.spacing=0.001"};
  const std::string msg = testkit::error_of([&] { testkit::run_file_quiet("inputs/bar1d_static.yaml", o); });
  EXPECT_NE(msg.find("stiffness matrix is not finite (NaN or Inf) in the row of node 0 (x = 0.000000)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("check the material's magnitudes"), std::string::npos) << msg;
}

TEST(FiniteChecks, LoadsThatOverflowWhenSummedAreReported) {
  // Each load is a finite number; two at the same node add up to Inf.
  SceneOptions o;
  o.overrides = {"job.loads=[{point: [1.0], fx: 1e308}, {point: [1.0], fx: 1e308}]"};
  const std::string msg = testkit::error_of([&] { testkit::run_file_quiet("inputs/bar1d_static.yaml", o); });
  EXPECT_NE(msg.find("the applied nodal load is not finite (NaN or Inf) at node 100 (x = 1.000000), component 0"),
            std::string::npos)
      << msg;
}
