// PD families from the stencil kernels against a brute-force O(N^2) search, on
// each rank's owned range (so uneven splits at 2 and 3 ranks are covered).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/neighbor_list.hpp"

using namespace fempd;
using pd::PartialVolumeRule;

namespace {

// Membership straight from each rule's definition (docs/partial_volumes.md).
bool in_family(PartialVolumeRule rule, double s, double m, double di, double dj) {
  const double tol = 1e-9;
  switch (rule) {
    case PartialVolumeRule::FullArea: return s <= m + tol;
    case PartialVolumeRule::HHB: return s < m + 0.5 - tol;
    case PartialVolumeRule::PDLAMMPS: return s <= m + tol;
    case PartialVolumeRule::AnalyticArea: {
      // The cell reaches inside the disk: its nearest point is closer than delta.
      const double nx = std::max(0.0, std::fabs(di) - 0.5), ny = std::max(0.0, std::fabs(dj) - 0.5);
      return nx * nx + ny * ny < m * m - tol;
    }
  }
  return false;
}

// beta from each rule's definition, for the rules with a closed form in |xi| / dx.
double expected_beta(PartialVolumeRule rule, double s, double m) {
  const double tol = 1e-9;
  switch (rule) {
    case PartialVolumeRule::FullArea: return s <= m + tol ? 1.0 : 0.0;
    case PartialVolumeRule::HHB:
      return s <= m - 0.5 + tol ? 1.0 : (s < m + 0.5 - tol ? m + 0.5 - s : 0.0);
    case PartialVolumeRule::PDLAMMPS:
      return s <= m - 0.5 + tol ? 1.0 : (s <= m + tol ? m + 0.5 - s : 0.0);
    case PartialVolumeRule::AnalyticArea: return -1.0;  // checked against quadrature elsewhere
  }
  return 0.0;
}

struct Case {
  int dim;
  long long nx, ny;
  double m;
  PartialVolumeRule rule;
};

class NeighborList : public ::testing::TestWithParam<Case> {};

// The case's grid (offset from the origin so coordinates are not integers) and this
// rank's owned range.
GridDesc grid_of(const Case& c) {
  GridDesc grid;
  grid.dim = c.dim;
  grid.nx = c.nx;
  grid.ny = c.ny;
  grid.dx = 0.1;
  grid.x0 = -0.3;
  grid.y0 = 0.7;
  return grid;
}

BlockRange owned_range(const GridDesc& grid) {
  return block_partition(grid.num_nodes(), mpi_rank(MPI_COMM_WORLD), mpi_size(MPI_COMM_WORLD));
}

}  // namespace

TEST_P(NeighborList, MatchesBruteForce) {
  const Case c = GetParam();
  const GridDesc grid = grid_of(c);
  const BlockRange own = owned_range(grid);
  // Every other node is PD, to check that FEM rows get no family.
  DeviceView<std::uint8_t*> is_pd("is_pd", own.count);
  auto h_pd = Kokkos::create_mirror_view(is_pd);
  for (GO n = 0; n < own.count; ++n) h_pd(n) = ((own.first + n) % 3 != 1);
  Kokkos::deep_copy(is_pd, h_pd);

  const auto stencil = pd::make_stencil(c.dim, c.m, c.rule);
  const pd::NeighborList list = pd::build_neighbor_list(grid, own.first, own.count, is_pd, stencil);
  const auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
  const auto nbr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbor);
  const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.stencil);
  const auto h_st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);

  for (GO n = 0; n < own.count; ++n) {
    const GO g = own.first + n;
    std::set<GO> expected;
    if (h_pd(n))
      for (GO k = 0; k < grid.num_nodes(); ++k) {
        if (k == g) continue;
        const double dx = (grid.x(k) - grid.x(g)) / grid.dx, dy = (grid.y(k) - grid.y(g)) / grid.dx;
        if (in_family(c.rule, std::hypot(dx, dy), c.m, dx, dy)) expected.insert(k);
      }
    std::set<GO> got;
    for (size_t q = off(n); q < off(n + 1); ++q) {
      got.insert(nbr(q));
      // The stored stencil entry is the real offset to that neighbour.
      const auto& e = h_st(st(q));
      EXPECT_EQ(grid.ix(nbr(q)) - grid.ix(g), e.di);
      EXPECT_EQ(grid.iy(nbr(q)) - grid.iy(g), e.dj);
      const double s = std::hypot(double(e.di), double(c.dim == 2 ? e.dj : 0));
      EXPECT_NEAR(e.s, s, 1e-14);
      const double beta = expected_beta(c.rule, s, c.m);
      if (beta >= 0) {
        EXPECT_NEAR(e.beta, beta, 1e-12) << "offset " << e.di << "," << e.dj;
      }
      if (q > off(n)) {
        EXPECT_LT(nbr(q - 1), nbr(q)) << "neighbours in increasing order";
      }
    }
    EXPECT_EQ(got, expected) << "node " << g;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grids, NeighborList,
    ::testing::Values(Case{1, 23, 1, 3.0, PartialVolumeRule::HHB},
                      Case{1, 23, 1, 0.06 / 0.02, PartialVolumeRule::HHB},
                      Case{1, 17, 1, 2.5, PartialVolumeRule::FullArea},
                      Case{2, 11, 9, 3.0, PartialVolumeRule::HHB},
                      Case{2, 11, 9, 3.0, PartialVolumeRule::PDLAMMPS},
                      Case{2, 11, 9, 3.0, PartialVolumeRule::FullArea},
                      Case{2, 12, 7, 2.7, PartialVolumeRule::AnalyticArea},
                      Case{2, 10, 10, 3.015, PartialVolumeRule::HHB}));

// The cell-list search for general point sets gives the stencil's families on a grid.
#include "kokkos_kernels/cell_list.hpp"

TEST_P(NeighborList, CellListAgreesWithTheStencil) {
  const Case c = GetParam();
  const GridDesc grid = grid_of(c);
  const BlockRange own = owned_range(grid);
  DeviceView<std::uint8_t*> is_pd("is_pd", own.count);
  Kokkos::deep_copy(is_pd, 1);
  DeviceView<double* [2]> points("points", grid.num_nodes());
  Kokkos::parallel_for("points", RangePolicy(0, grid.num_nodes()), KOKKOS_LAMBDA(const GO g) {
    points(g, 0) = grid.x(g);
    points(g, 1) = grid.y(g);
  });
  const auto stencil = pd::make_stencil(c.dim, c.m, c.rule);
  const pd::NeighborList a = pd::build_neighbor_list(grid, own.first, own.count, is_pd, stencil);
  const pd::PointFamilies b =
      pd::build_neighbor_list_cells(c.dim, points, own.first, own.count, is_pd, grid.dx, c.m, c.rule);
  auto copy = [](const auto& v) {
    auto h = Kokkos::create_mirror(Kokkos::HostSpace(), v);
    Kokkos::deep_copy(h, v);
    return h;
  };
  const auto ao = copy(a.offsets), bo = copy(b.offsets);
  const auto an = copy(a.neighbor);
  const auto bn = copy(b.neighbor);
  const auto as = copy(a.stencil);
  const auto bb = copy(b.beta);
  const auto st = copy(stencil);
  ASSERT_EQ(ao.extent(0), bo.extent(0));
  for (size_t n = 0; n + 1 < ao.extent(0); ++n) {
    ASSERT_EQ(ao(n), bo(n)) << "node " << own.first + n;
    for (size_t q = ao(n); q < ao(n + 1); ++q) {
      EXPECT_EQ(an(q), bn(q));
      EXPECT_NEAR(st(as(q)).beta, bb(q), 1e-9);  // beta from coordinates vs from offsets
    }
  }
}
