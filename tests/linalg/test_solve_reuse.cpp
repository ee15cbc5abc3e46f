// SolveOptions (src/linalg/linear_system.hpp): a solve that starts from the last u
// and applies the last solve's preconditioner after the matrix changed (bonds broken
// by a crack, values refilled in place) reaches the solution a fresh solve reaches.
#include <gtest/gtest.h>

#include <cmath>

#include "bc/boundary_conditions.hpp"
#include "core/mpi_utils.hpp"
#include "model/model.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

const char* kPlate = R"(
domain: {dimension: 2, x: [0, 6], y: [0, 6.3], spacing: 0.3}
material: {E: 1, nu: 0.3333333333333333, thickness: 1, plane: stress}
regions: {pd: [{x: [1.2, 4.8], y: [1.2, 5.1]}]}
peridynamics: {m: 3}
cracks: [{segment: [[2.1, 3.15], [3.9, 3.15]]}]
job:
  type: static
  constraints: [{segment: [[0, 0], [6, 0]], u: 0, v: 0}]
  tractions: [{segment: [[0, 6.3], [6, 6.3]], ty: 1}]
)";

}  // namespace

TEST(SolveReuse, AStalePreconditionerAndAWarmStartReachTheFreshSolution) {
  const Scene scene = testkit::scene_from(kPlate);
  const Model model = build_model(scene, testkit::world());
  const Families cracked = build_families(model, testkit::world());
  Families intact = cracked;
  intact.list.factor = DeviceView<double*>("test::ones", cracked.list.neighbor.extent(0));
  Kokkos::deep_copy(intact.list.factor, 1.0);
  CoupledRows rows = assemble_coupled_rows(rows_input(model, intact));
  const LinearSystem system(testkit::world(), model.dim(), model.num_nodes(), rows);
  const BoundaryConditions bc = build_boundary_conditions(scene, model);
  SolverSpec spec = scene.solver;
  spec.residual_check = 1e-9;

  // Intact plate, a preconditioner kept.
  DeviceView<double*> u("test::u", model.owned_dofs());
  SolveOptions keep;
  keep.keep_preconditioner = true;
  const SolveReport first = system.solve(spec, bc.fixed, bc.value, bc.loads, u, keep);
  ASSERT_TRUE(first.converged);
  EXPECT_FALSE(first.preconditioner_reused);

  const auto before = testkit::host_copy(u);
  // The crack's bonds broken in place, then solved twice: reusing, from the intact u,
  // and fresh, from zero.
  Kokkos::deep_copy(intact.list.factor, cracked.list.factor);
  fill_coupled_rows(rows_input(model, intact), rows, true);
  SolveOptions reuse = keep;
  reuse.warm_start = true;
  reuse.reuse_preconditioner = true;
  const SolveReport again = system.solve(spec, bc.fixed, bc.value, bc.loads, u, reuse);
  DeviceView<double*> fresh_u("test::fresh", model.owned_dofs());
  const SolveReport fresh = system.solve(spec, bc.fixed, bc.value, bc.loads, fresh_u);
  ASSERT_TRUE(again.converged);
  ASSERT_TRUE(fresh.converged);
  EXPECT_TRUE(again.preconditioner_reused);
  EXPECT_FALSE(fresh.preconditioner_reused);
  EXPECT_GT(again.iterations, 0);
  const auto a = testkit::host_copy(u), b = testkit::host_copy(fresh_u);
  double diff = 0, norm = 0, change = 0;
  for (size_t d = 0; d < a.extent(0); ++d) {
    diff = std::max(diff, std::fabs(a(d) - b(d)));
    norm = std::max(norm, std::fabs(b(d)));
    change = std::max(change, std::fabs(b(d) - before(d)));
  }
  diff = max_over_ranks(diff, testkit::world());
  norm = max_over_ranks(norm, testkit::world());
  change = max_over_ranks(change, testkit::world());
  EXPECT_LT(diff, 1e-7 * norm);
  // The crack did change the answer (the test is not of an unchanged system).
  EXPECT_GT(change, 1e-3 * norm);
}
