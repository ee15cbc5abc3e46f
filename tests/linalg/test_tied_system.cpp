// A linear system with tied nodes (LinearSystem::tie_nodes, src/linalg/tied_operator.hpp)
// keeps K_r = T^T K T as K's values change in place: after bonds break (PD rows,
// copied) and after element values change (recomputed), its solution is the one a
// system built afresh on the changed rows gives, and scaling K by 2 halves u.
#include <gtest/gtest.h>

#include <cmath>

#include "bc/boundary_conditions.hpp"
#include "core/mpi_utils.hpp"
#include "model/fem_coarsening.hpp"
#include "model/model.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A cracked PD box inside a plate whose sides are coarse elements at k = 2.
const char* kPlate = R"(
domain: {dimension: 2, x: [0, 9.6], y: [0, 6.3], spacing: 0.3}
material: {E: 1, nu: 0.3333333333333333, thickness: 1, plane: stress}
regions: {pd: [{x: [3.6, 6.0], y: [1.2, 5.1]}], fem_coarsening: 2}
peridynamics: {m: 3}
cracks: [{segment: [[4.2, 3.15], [5.4, 3.15]]}]
job:
  type: static
  constraints: [{segment: [[0, 0], [9.6, 0]], u: 0, v: 0}]
  tractions: [{segment: [[0, 6.3], [9.6, 6.3]], ty: 1}]
)";

// max |a - b| / max |b| over every rank.
template <class A, class B>
double relative_difference(const A& a, const B& b) {
  double diff = 0, norm = 0;
  for (size_t d = 0; d < a.extent(0); ++d) {
    diff = std::max(diff, std::fabs(a(d) - b(d)));
    norm = std::max(norm, std::fabs(b(d)));
  }
  return max_over_ranks(diff, testkit::world()) / max_over_ranks(norm, testkit::world());
}

struct Plate {
  Scene scene = testkit::scene_from(kPlate);
  Model model = build_model(scene, testkit::world());
  Families cracked = build_families(model, testkit::world());
  BoundaryConditions bc = build_boundary_conditions(scene, model);
  NodeTies ties = tie_coarse_cells(model, scene, bc.fixed, bc.loads, testkit::world());
  SolverSpec spec = scene.solver;
  Plate() { spec.residual_check = 1e-9; }
  DeviceView<double*> solve(const LinearSystem& system) const {
    DeviceView<double*> u("test::u", model.owned_dofs());
    const SolveReport r = system.solve(spec, bc.fixed, bc.value, bc.loads, u);
    EXPECT_TRUE(r.converged) << r.solver_status;
    return u;
  }
};

}  // namespace

TEST(TiedSystem, BrokenBondsReachTheReducedOperator) {
  const Plate s;
  ASSERT_GT(s.ties.counts.tied_nodes, 100);
  Families intact = s.cracked;
  intact.list.factor = DeviceView<double*>("test::ones", s.cracked.list.neighbor.extent(0));
  Kokkos::deep_copy(intact.list.factor, 1.0);
  CoupledRows rows = assemble_coupled_rows(rows_input(s.model, intact));
  LinearSystem system(testkit::world(), s.model.dim(), s.model.num_nodes(), rows);
  system.tie_nodes(s.ties);
  EXPECT_EQ(system.solved_dofs(), s.model.num_dofs() - 2 * s.ties.counts.tied_nodes);
  const auto u_intact = testkit::host_copy(s.solve(system));

  // The crack's bonds broken in place and the values refilled, as a breaking round does.
  Kokkos::deep_copy(intact.list.factor, s.cracked.list.factor);
  fill_coupled_rows(rows_input(s.model, intact), rows, true);
  const auto u_cracked = testkit::host_copy(s.solve(system));

  CoupledRows fresh_rows = assemble_coupled_rows(rows_input(s.model, s.cracked));
  LinearSystem fresh(testkit::world(), s.model.dim(), s.model.num_nodes(), fresh_rows);
  fresh.tie_nodes(s.ties);
  const auto u_fresh = testkit::host_copy(s.solve(fresh));
  EXPECT_LT(relative_difference(u_cracked, u_fresh), 1e-8);
  EXPECT_GT(relative_difference(u_intact, u_fresh), 1e-3);  // the crack opened
}

TEST(TiedSystem, ChangedElementValuesAreRecomputed) {
  const Plate s;
  CoupledRows rows = assemble_coupled_rows(rows_input(s.model, s.cracked));
  LinearSystem system(testkit::world(), s.model.dim(), s.model.num_nodes(), rows);
  system.tie_nodes(s.ties);
  const auto u = testkit::host_copy(s.solve(system));
  // Every value doubled in place, the elements' included (rows K_r does not copy
  // from K): the same loads then give half the displacement.
  const auto vals = rows.csr.val;
  Kokkos::parallel_for(
      "test::double", RangePolicy(0, GO(vals.extent(0))), KOKKOS_LAMBDA(const GO q) { vals(q) *= 2.0; });
  const auto u_stiff = testkit::host_copy(s.solve(system));
  auto half = testkit::host_copy(DeviceView<double*>("test::half", u.extent(0)));
  for (size_t d = 0; d < u.extent(0); ++d) half(d) = 0.5 * u(d);
  EXPECT_LT(relative_difference(u_stiff, half), 1e-8);
}
