// 3D bond-based PD rows through the one traversal (coupled_rows_detail.hpp,
// issue #12 item 6): each rank's CSR rows against a dense matrix assembled here from
// the definition (every node pair within the horizon, k = c beta V^2 / r, blocks
// k e (x) e), the six rigid-body modes annihilated, the rows on a quadratic field
// against Navier's operator (moment-matched weights), a values-only refill bit for
// bit, and what 3D rows cannot be yet refused.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/coupled_csr.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/rigid_body_modes.hpp"

using namespace fempd;
using pd::PartialVolumeRule;

namespace {

struct Problem3D {
  GridDesc grid;
  double m = 2.0, E = 5.0;
  PartialVolumeRule rule = PartialVolumeRule::HHB;
  bool moment = false;
  BlockRange own;
  CoupledRowsInput in;
};

Problem3D make_problem(GO nx, GO ny, GO nz, double m, bool moment, bool first_node_fem = false) {
  Problem3D p;
  p.grid.dim = 3;
  p.grid.nx = nx;
  p.grid.ny = ny;
  p.grid.nz = nz;
  p.grid.dx = 0.1;
  p.grid.x0 = -0.05 * double(nx - 1);  // centred: the quadratic field stays of order one
  p.grid.y0 = -0.05 * double(ny - 1);
  p.grid.z0 = -0.05 * double(nz - 1);
  p.m = m;
  p.moment = moment;
  p.own = block_partition(p.grid.num_nodes(), mpi_rank(MPI_COMM_WORLD), mpi_size(MPI_COMM_WORLD));
  std::vector<std::uint8_t> flags(size_t(p.own.count), 1);
  if (first_node_fem && !flags.empty()) flags[0] = 0;
  CoupledRowsInput& in = p.in;
  in.grid = p.grid;
  in.n0 = p.own.first;
  in.n_owned = p.own.count;
  in.owned_is_pd = to_device("is_pd", flags);
  in.stencil = pd::make_stencil(3, m, p.rule, moment);
  in.families = pd::build_neighbor_list(p.grid, in.n0, in.n_owned, in.owned_is_pd, in.stencil);
  in.micromodulus = pd::micromodulus_3d(p.E, m * p.grid.dx);
  in.node_volume = p.grid.dx * p.grid.dx * p.grid.dx;
  in.horizon_ratio = m;
  return p;
}

// The rank's rows as (global row dof, global column dof) -> value.
std::map<std::pair<GO, GO>, double> rows_by_global_dof(const Problem3D& p, const CoupledRows& rows) {
  const auto row_ptr = to_host_vector(rows.csr.row_ptr);
  const auto col = to_host_vector(rows.csr.col);
  const auto val = to_host_vector(rows.csr.val);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  std::map<std::pair<GO, GO>, double> out;
  for (GO r = 0; r < p.own.count * 3; ++r)
    for (size_t q = row_ptr[size_t(r)]; q < row_ptr[size_t(r) + 1]; ++q) {
      const LO lc = col[q], node = lc / 3;
      const GO g = node < LO(p.own.count) ? p.own.first + node : ghosts[size_t(node - LO(p.own.count))];
      out[{p.own.first * 3 + r, g * 3 + lc % 3}] += val[q];
    }
  return out;
}

}  // namespace

// Every entry of the rank's rows equals the dense reference, and no entry is missing.
TEST(Rows3D, CsrRowsMatchTheDenseDefinition) {
  for (const bool moment : {false, true}) {
    const Problem3D p = make_problem(7, 6, 5, 2.0, moment);
    const CoupledRows rows = assemble_coupled_rows(p.in);
    const auto got = rows_by_global_dof(p, rows);
    const auto st = to_host_vector(p.in.stencil);
    std::map<std::tuple<int, int, int>, double> beta;  // moment: the weights as built (tested apart)
    for (const pd::StencilEntry& e : st) beta[{e.di, e.dj, e.dk}] = e.beta;
    const GridDesc& g = p.grid;
    const double c = p.in.micromodulus, V = p.in.node_volume;
    std::map<std::pair<GO, GO>, double> want;
    double scale = 0;
    for (GO i = p.own.first; i < p.own.first + p.own.count; ++i)
      for (GO j = 0; j < g.num_nodes(); ++j) {
        const int di = int(g.ix(j) - g.ix(i)), dj = int(g.iy(j) - g.iy(i)), dk = int(g.iz(j) - g.iz(i));
        const double b = moment ? (beta.count({di, dj, dk}) ? beta[{di, dj, dk}] : 0.0)
                                : pd::partial_volume(p.rule, 3, di, dj, p.m, dk);
        if (j == i || b <= 0) continue;
        const double xi[3] = {di * g.dx, dj * g.dx, dk * g.dx};
        const double r = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
        const double k = c * b * V * V / r;
        for (int a = 0; a < 3; ++a)
          for (int d = 0; d < 3; ++d) {
            const double blk = k * xi[a] * xi[d] / (r * r);
            want[{i * 3 + a, i * 3 + d}] += blk;
            want[{i * 3 + a, j * 3 + d}] -= blk;
            scale = std::max(scale, std::fabs(blk));
          }
      }
    double worst = 0;
    for (const auto& [key, v] : want) {
      const auto it = got.find(key);
      worst = std::max(worst, std::fabs((it == got.end() ? 0.0 : it->second) - v));
    }
    for (const auto& [key, v] : got)
      if (!want.count(key)) worst = std::max(worst, std::fabs(v));
    if (p.own.count > 0) {
      EXPECT_GT(scale, 0.0);
    }
    EXPECT_LT(worst, 1e-13 * scale) << "moment " << moment;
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
  double H[3][3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int d = b; d < 3; ++d) H[a][b][d] = H[a][d][b] = 0.5 - 0.3 * a + 0.9 * b * d - 0.4 * d;
  for (const bool moment : {true, false}) {
    const Problem3D p = make_problem(9, 9, 9, 2.0, moment);
    const GridDesc& g = p.grid;
    const double mu = 0.4 * p.E, lambda = 0.4 * p.E, V = p.in.node_volume;
    std::array<double, 3> navier{};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) navier[size_t(a)] += mu * H[a][b][b] + (lambda + mu) * H[b][b][a];
    const double scale = V * std::sqrt(navier[0] * navier[0] + navier[1] * navier[1] + navier[2] * navier[2]);
    auto u = [&](GO node, int a) {
      const double x[3] = {g.x(node), g.y(node), g.z(node)};
      double s = 0;
      for (int b = 0; b < 3; ++b)
        for (int d = 0; d < 3; ++d) s += 0.5 * H[a][b][d] * x[b] * x[d];
      return s;
    };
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

// What 3D rows are not yet (FEM nodes: hexahedra; the complement; state-based rows)
// is refused by every rank, each for its own rows.
TEST(Rows3D, WhatIsNotBuiltYetIsRefused) {
  const Problem3D fem = make_problem(5, 5, 5, 2.0, false, true);
  if (fem.own.count > 0) {
    EXPECT_THROW(assemble_coupled_rows(fem.in), std::logic_error);
  }
  Problem3D p = make_problem(5, 5, 5, 2.0, false);
  p.in.rule = kComplementRule;
  EXPECT_THROW(assemble_coupled_rows(p.in), std::logic_error);
  p.in.rule = kCoupledRule;
  p.in.state_based = true;
  EXPECT_THROW(assemble_coupled_rows(p.in), std::logic_error);
}
