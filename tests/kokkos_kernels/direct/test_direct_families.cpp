// PD families and column layouts straight from the kernels, against an all-pairs
// search; the cell-list path (atomics in its binning, so schedule-dependent order
// inside a cell) against the stencil path.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/cell_list.hpp"
#include "digest.hpp"
#include "kernel_problem.hpp"

namespace fempd::direct {
namespace {

PlateSpec bar_spec() {
  PlateSpec s;
  s.dim = 1;
  s.nx = 41;
  s.dx = 0.025;
  s.m = 3.0;
  s.pd = Box{0.3, 0.7, 0, 0};
  return s;
}

// Every owned PD node's family by brute force: all nodes with beta > 0, in id order.
void expect_all_pairs_families(const PlateSpec& spec, const std::string& tag) {
  const GridDesc grid = spec.grid();
  int part_no = 0;
  for (int parts : {1, 3}) {
    for (const RankPart& p : make_partition(spec, parts)) {
      const auto off = to_host_vector(p.families.offsets);
      const auto nbr = to_host_vector(p.families.neighbor);
      const auto st = to_host_vector(p.families.stencil);
      const auto stencil = to_host_vector(p.stencil);
      ASSERT_EQ(off.size(), size_t(p.n_owned + 1));
      for (GO n = 0; n < p.n_owned; ++n) {
        const GO g = p.n0 + n;
        std::vector<GO> expect;
        if (spec.is_pd(g))
          for (GO j = 0; j < grid.num_nodes(); ++j) {
            const int di = int(grid.ix(j) - grid.ix(g)), dj = int(grid.iy(j) - grid.iy(g));
            if (j != g && pd::partial_volume(spec.rule, spec.dim, di, dj, spec.m) > 0.0) expect.push_back(j);
          }
        ASSERT_EQ(off[size_t(n + 1)] - off[size_t(n)], expect.size()) << tag << " node " << g;
        for (size_t k = 0; k < expect.size(); ++k) {
          const size_t q = off[size_t(n)] + k;
          ASSERT_EQ(nbr[q], expect[k]) << tag << " node " << g;
          const pd::StencilEntry& e = stencil[size_t(st[q])];
          ASSERT_EQ(grid.node(grid.ix(g) + e.di, grid.iy(g) + e.dj), expect[k]);
        }
      }
      const std::string name = tag + ".part" + std::to_string(part_no++);
      record_exact(name + ".offsets", p.families.offsets);
      record_exact(name + ".neighbors", p.families.neighbor);
      record_exact(name + ".stencil", p.families.stencil);
    }
  }
}

TEST(DirectFamilies, StencilListsMatchAnAllPairsSearch) {
  expect_all_pairs_families(PlateSpec{}, "families.plate");
  PlateSpec odd;
  odd.m = 2.5;
  odd.rule = pd::PartialVolumeRule::AnalyticArea;
  expect_all_pairs_families(odd, "families.plate_ac");
  expect_all_pairs_families(bar_spec(), "families.bar");
}

TEST(DirectFamilies, CellListGivesTheStencilFamiliesWithTheirBetas) {
  const PlateSpec spec;
  const GridDesc grid = spec.grid();
  DeviceView<double* [2]> points("direct::points", grid.num_nodes());
  auto hp = Kokkos::create_mirror_view(points);
  for (GO g = 0; g < grid.num_nodes(); ++g) {
    hp(g, 0) = grid.x(g);
    hp(g, 1) = grid.y(g);
  }
  Kokkos::deep_copy(points, hp);
  int part_no = 0;
  for (const RankPart& p : make_partition(spec, 3)) {
    const pd::PointFamilies cells = pd::build_neighbor_list_cells(spec.dim, points, p.n0, p.n_owned, p.owned_is_pd,
                                                                  spec.dx, spec.m, spec.rule);
    const auto off = to_host_vector(p.families.offsets), coff = to_host_vector(cells.offsets);
    const auto nbr = to_host_vector(p.families.neighbor), cnbr = to_host_vector(cells.neighbor);
    const auto st = to_host_vector(p.families.stencil);
    const auto cbeta = to_host_vector(cells.beta);
    const auto stencil = to_host_vector(p.stencil);
    ASSERT_EQ(off, coff);
    ASSERT_EQ(nbr, cnbr);
    for (size_t q = 0; q < nbr.size(); ++q) EXPECT_NEAR(cbeta[q], stencil[size_t(st[q])].beta, 1e-12);
    const std::string name = "cells.part" + std::to_string(part_no++);
    record_exact(name + ".neighbors", cells.neighbor);
    record_exact(name + ".beta", cells.beta);
  }
}

}  // namespace
}  // namespace fempd::direct
