// 3D bond-based PD rows through the one traversal (coupled_rows_detail.hpp,
// issue #12 item 6): each rank's CSR rows against a dense matrix assembled here from
// the definition (every node pair within the horizon, k = c beta V^2 / r, blocks
// k e (x) e), the six rigid-body modes annihilated, the rows on a quadratic field
// against Navier's operator (moment-matched weights), a values-only refill bit for
// bit, and what 3D rows cannot be yet refused (element rows: test_element_rows_3d.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "kokkos_kernels/rigid_body_modes.hpp"
#include "rows_3d_support.hpp"

using namespace fempd;
using pd::PartialVolumeRule;

using test3d::make_problem;
using test3d::Problem3D;
using test3d::rows_by_global_dof;

// Every entry of the rank's rows equals the dense reference, and no entry is missing.
TEST(Rows3D, CsrRowsMatchTheDenseDefinition) {
  for (const bool moment : {false, true}) {
    const Problem3D p = make_problem(7, 6, 5, 2.0, moment);
    double scale = 0;
    const auto want = test3d::dense_rows(p, scale);
    const auto got = rows_by_global_dof(p, assemble_coupled_rows(p.in));
    if (p.own.count > 0) {
      EXPECT_GT(scale, 0.0);
    }
    EXPECT_LT(test3d::largest_difference(got, want), 1e-13 * scale) << "moment " << moment;
  }
}

// K v = 0 for each rigid-body mode v: no bond of a row is stretched by it.
TEST(Rows3D, RowsAnnihilateTheSixRigidBodyModes) {
  const Problem3D p = make_problem(7, 6, 5, 2.0, true);
  const auto got = rows_by_global_dof(p, assemble_coupled_rows(p.in));
  for (int k = 0; k < 6; ++k) {
    std::map<GO, double> Kv;
    double scale = 0;
    for (const auto& [key, v] : got) {
      const double mode = rigid_body_mode(p.grid, key.second / 3, int(key.second % 3), k);
      Kv[key.first] += v * mode;
      scale = std::max(scale, std::fabs(v * mode));
    }
    for (const auto& [row, f] : Kv) EXPECT_LT(std::fabs(f), 1e-12 * scale) << "mode " << k << " row " << row;
  }
}

// On u_a = H_abc x_b x_c / 2, a bulk row gives (K u)_i = -V (mu lap u + (lambda + mu)
// grad div u)_a with lambda = mu = 2 E / 5 (nu = 1/4): K u = sum_j k e e^T (u_i - u_j)
// is -V times the PD force density, which the moment-matched weights make Navier's
// (docs/theory.md, "Balanced coupling"). PA-HHB alone misses it visibly.
TEST(Rows3D, BulkRowsAreNaviersOnQuadraticFieldsWithMomentWeights) {
  const test3d::QuadraticField field;
  for (const bool moment : {true, false}) {
    const Problem3D p = make_problem(9, 9, 9, 2.0, moment);
    const GridDesc& g = p.grid;
    const double mu = 0.4 * p.E, lambda = 0.4 * p.E, V = p.in.node_volume;
    const std::array<double, 3> navier = field.navier(mu, lambda);
    const double scale = V * std::sqrt(navier[0] * navier[0] + navier[1] * navier[1] + navier[2] * navier[2]);
    auto u = [&](GO node, int a) { return field(g, node, a); };
    std::map<GO, double> Ku;
    for (const auto& [key, v] : rows_by_global_dof(p, assemble_coupled_rows(p.in)))
      Ku[key.first] += v * u(key.second / 3, int(key.second % 3));
    const int R = pd::stencil_radius(p.m);
    double worst = 0;
    int bulk_rows = 0;
    for (const auto& [row, f] : Ku) {
      const GO n = row / 3;
      const bool bulk = g.ix(n) >= R && g.ix(n) < g.nx - R && g.iy(n) >= R && g.iy(n) < g.ny - R &&
                        g.iz(n) >= R && g.iz(n) < g.nz - R;
      if (!bulk) continue;
      ++bulk_rows;
      worst = std::max(worst, std::fabs(f + V * navier[size_t(row % 3)]) / scale);
    }
    if (bulk_rows == 0) continue;  // this rank owns no bulk node
    if (moment) {
      EXPECT_LT(worst, 1e-13);  // measured 1.1e-15
    } else {
      EXPECT_GT(worst, 1e-3) << "PA-HHB should miss the continuum";
    }
  }
}

// A values-only refill writes the same values, bit for bit, into the same graph.
TEST(Rows3D, RefillReproducesTheValues) {
  const Problem3D p = make_problem(6, 5, 7, 2.5, true);
  CoupledRows rows = assemble_coupled_rows(p.in);
  const auto before = to_host_vector(rows.csr.val);
  Kokkos::deep_copy(rows.csr.val, 0.0);
  fill_coupled_rows(p.in, rows, true);
  const auto after = to_host_vector(rows.csr.val);
  ASSERT_EQ(before.size(), after.size());
  for (size_t q = 0; q < before.size(); ++q) ASSERT_EQ(before[q], after[q]) << "entry " << q;
}

// What 3D rows lack (element rows without the hexahedron's matrix) is refused by
// every rank, each for its own rows (state-based rows: test_lps_rows_3d.cpp).
TEST(Rows3D, WhatIsNotBuiltYetIsRefused) {
  Problem3D fem = make_problem(5, 5, 5, 2.0, false, [](GO i, GO, GO) { return i > 0; });
  fem.in.hex8 = {};
  if (fem.own.count >= 5) {  // five consecutive nodes hold one with i = 0, a FEM node
    EXPECT_THROW(assemble_coupled_rows(fem.in), std::logic_error);
  }
  fem.in.rule = kComplementRule;
  EXPECT_THROW(assemble_coupled_rows(fem.in), std::logic_error);
}
