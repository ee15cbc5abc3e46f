// The assembled coupled matrix of a small bar against the seed's Eq. (5), entry by
// entry, at 1, 2 and 3 ranks.
#include <gtest/gtest.h>

#include <cmath>

#include "linalg/linear_system.hpp"
#include "kokkos_kernels/ordered_apply.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// 10 nodes, dx = 1, E = A = 1, PD for x >= 4, delta = 2 dx: a = EA/dx = 1 and
// b = c V_i V_j / dx = 0.5 with c = 2 E A / delta^2 = 0.5 (seed Sec. 2.2).
const char* kBar = R"(
domain: {dimension: 1, x: [0, 9], spacing: 1}
material: {E: 1, area: 1}
regions: {pd: [{x: [4, 9]}]}
peridynamics: {m: 2}
job: {type: imposed_displacement, displacement: {u: "0"}}
)";

}  // namespace

TEST(CoupledCsr, SmallBarMatchesEq5EntryByEntry) {
  const Scene scene = testkit::scene_from(kBar);
  const Model model = build_model(scene, testkit::world());
  const AssembledRows rows = assemble_rows(model, testkit::world());
  const auto K = testkit::gather_matrix(rows.rows, 1, testkit::world());

  const double a = 1.0, b = 0.5, q = b / 4;
  // Rows 0-3: FEM (Eq. 5 first four rows). Rows 4-9: PD; rows 8, 9 lose the
  // bonds that would leave the bar (derived by hand from the same rule).
  const double expected[10][10] = {
      {a, -a, 0, 0, 0, 0, 0, 0, 0, 0},
      {-a, 2 * a, -a, 0, 0, 0, 0, 0, 0, 0},
      {0, -a, 2 * a, -a, 0, 0, 0, 0, 0, 0},
      {0, 0, -a, 2 * a, -a, 0, 0, 0, 0, 0},
      {0, 0, -q, -b, 2.5 * b, -b, -q, 0, 0, 0},
      {0, 0, 0, -q, -b, 2.5 * b, -b, -q, 0, 0},
      {0, 0, 0, 0, -q, -b, 2.5 * b, -b, -q, 0},
      {0, 0, 0, 0, 0, -q, -b, 2.5 * b, -b, -q},
      {0, 0, 0, 0, 0, 0, -q, -b, b + b + q, -b},
      {0, 0, 0, 0, 0, 0, 0, -q, -b, b + q}};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const auto it = K.find({i, j});
      const double got = it == K.end() ? 0.0 : it->second;
      EXPECT_NEAR(got, expected[i][j], 1e-15) << "K(" << i << ", " << j << ")";
    }
  // Nothing outside the 10 x 10 pattern, and the coupling makes it nonsymmetric.
  EXPECT_EQ(K.size(), 11u + 4 * 5 + 4 + 3);  // FEM rows 2+3+3+3, PD rows 4x5, 4, 3
  EXPECT_NE(K.at({3, 4}), K.at({4, 3}));
  EXPECT_EQ(rows.bonds, 4 * 4 + 3 + 2);
}

TEST(CoupledCsr, RowsAreSortedByLocalColumnOwnedFirst) {
  const Scene scene = testkit::scene_from(kBar);
  const Model model = build_model(scene, testkit::world());
  const AssembledRows rows = assemble_rows(model, testkit::world());
  const auto row_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.rows.csr.row_ptr);
  const auto col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.rows.csr.col);
  for (size_t r = 0; r + 1 < row_ptr.extent(0); ++r)
    for (size_t q = row_ptr(r) + 1; q < row_ptr(r + 1); ++q) EXPECT_LT(col(q - 1), col(q));
}

TEST(OrderedApply, AgreesWithTpetraAndIsBitwiseRankIndependent) {
  // Imposed u = x^3 on the bar: the kernel's f against Tpetra's apply on the same
  // rows, and against the same computation on this rank alone.
  const Scene scene = testkit::scene_from(kBar);
  auto f_of = [&](MPI_Comm comm) {
    const Model model = build_model(scene, comm);
    const AssembledRows rows = assemble_rows(model, comm);
    const LinearSystem system(comm, 1, model.num_nodes(), rows.rows);
    DeviceView<double*> u("u", model.owned.count), f("f", model.owned.count), g("g", model.owned.count);
    auto hu = Kokkos::create_mirror_view(u);
    for (GO n = 0; n < model.owned.count; ++n) {
      const double x = model.grid.x(model.owned.first + n);
      hu(n) = 0.3 * x * x * x - x;
    }
    Kokkos::deep_copy(u, hu);
    ordered_apply(rows.rows, 1, system.to_columns(u), f);
    system.apply(u, g);
    auto hf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f);
    auto hg = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), g);
    std::map<GO, double> out;
    for (GO n = 0; n < model.owned.count; ++n) {
      EXPECT_NEAR(hf(n), hg(n), 1e-13 * (1 + std::fabs(hg(n))));
      out[model.owned.first + n] = hf(n);
    }
    return out;
  };
  const auto distributed = f_of(testkit::world());
  const auto alone = f_of(MPI_COMM_SELF);
  for (const auto& [g, value] : distributed) EXPECT_EQ(value, alone.at(g)) << "node " << g;
}

TEST(CoupledCsr, ValuesOnlyRefillReusesTheGraph) {
  // Refilling with the same input reproduces the values bit for bit; with E and the
  // micromodulus doubled every entry doubles (both are linear in them).
  // A real copy: on a host build a "mirror" of a host View is the View itself.
  auto copy_of = [](const auto& v) {
    auto h = Kokkos::create_mirror(Kokkos::HostSpace(), v);
    Kokkos::deep_copy(h, v);
    return h;
  };
  const Scene scene = testkit::scene_from(kBar);
  Model model = build_model(scene, testkit::world());
  AssembledRows rows = assemble_rows(model, testkit::world());
  const auto before = copy_of(rows.rows.csr.val);
  const auto col_before = copy_of(rows.rows.csr.col);
  CoupledRowsInput in;
  in.grid = model.grid;
  in.n0 = model.owned.first;
  in.n_owned = model.owned.count;
  in.owned_is_pd = model.owned_is_pd;
  in.families = rows.families;
  in.stencil = pd::make_stencil(1, model.m, model.rule);
  in.micromodulus = model.micromodulus;
  in.node_volume = model.node_volume;
  in.horizon_ratio = model.m;
  in.element = model.element;
  in.regions = model.regions;
  const double* data = rows.rows.csr.val.data();
  fill_coupled_rows(in, rows.rows, true);
  EXPECT_EQ(rows.rows.csr.val.data(), data) << "same storage";
  auto same = copy_of(rows.rows.csr.val);
  for (size_t q = 0; q < same.extent(0); ++q) EXPECT_EQ(same(q), before(q));
  in.micromodulus *= 2;
  in.element = fem::bar_element(2.0, 1.0, model.grid.dx);
  fill_coupled_rows(in, rows.rows, true);
  auto doubled = copy_of(rows.rows.csr.val);
  const auto col_after = copy_of(rows.rows.csr.col);
  for (size_t q = 0; q < doubled.extent(0); ++q) {
    EXPECT_DOUBLE_EQ(doubled(q), 2 * before(q));
    EXPECT_EQ(col_after(q), col_before(q));
  }
}
