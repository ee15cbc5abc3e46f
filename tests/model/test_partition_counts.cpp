// The partition's counts (src/model/partition_counts.hpp) that summary.json reports:
// on all-PD grids in 2D and 3D, each rank's ghost nodes and the ranks they come from
// against a brute-force walk of its owned nodes' families (every in-grid stencil
// offset of every owned node, minus the owned range); and block_owner against
// block_partition.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

struct Case {
  const char* name;
  const char* yaml;
  int dim;
  GO nx, ny, nz;
};

// An all-PD plate (m = 3: stencil radius 4 rows) and an all-PD cube (m = 2), imposed
// fields: the rows' columns are their families.
const Case kCases[] = {
    {"plate", R"(
domain: {dimension: 2, x: [0, 3], y: [0, 2.2], spacing: 0.1}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: all}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: x, v: 0}}
)", 2, 31, 23, 1},
    {"cube", R"(
domain: {dimension: 3, x: [0, 1], y: [0, 0.75], z: [0, 1.25], spacing: 0.125}
material: {E: 1, nu: 0.25}
regions: {pd: all}
peridynamics: {m: 2}
job: {type: imposed_displacement, displacement: {u: x, v: 0, w: z}}
)", 3, 9, 7, 11},
};

class PartitionCounts : public ::testing::TestWithParam<Case> {};

TEST_P(PartitionCounts, GhostsAndNeighboursMatchABruteForceWalk) {
  const Case& c = GetParam();
  const RunResult r = testkit::run_quiet(c.yaml);
  const int size = mpi_size(testkit::world());
  const GO n = c.nx * c.ny * c.nz;
  ASSERT_EQ(r.nodes, n);
  ASSERT_EQ(int(r.partition.owned.size()), size);
  const auto st = Kokkos::create_mirror_view_and_copy(
      Kokkos::HostSpace(), pd::make_stencil(c.dim, c.dim == 2 ? 3.0 : 2.0, pd::PartialVolumeRule::HHB, true));
  double largest = 0;
  for (int q = 0; q < size; ++q) {
    const BlockRange own = block_partition(n, q, size);
    std::set<GO> ghosts;
    std::set<int> from;
    for (GO g = own.first; g < own.first + own.count; ++g) {
      const GO i = g % c.nx, j = (g / c.nx) % c.ny, k = g / (c.nx * c.ny);
      for (size_t s = 0; s < st.extent(0); ++s) {
        const GO ii = i + st(s).di, jj = j + st(s).dj, kk = k + st(s).dk;
        if (ii < 0 || ii >= c.nx || jj < 0 || jj >= c.ny || kk < 0 || kk >= c.nz) continue;
        const GO h = ii + c.nx * (jj + c.ny * kk);
        if (h >= own.first && h < own.first + own.count) continue;
        ghosts.insert(h);
        for (int p = 0; p < size; ++p) {
          const BlockRange theirs = block_partition(n, p, size);
          if (h >= theirs.first && h < theirs.first + theirs.count) from.insert(p);
        }
      }
    }
    EXPECT_EQ(r.partition.owned[size_t(q)], own.count) << c.name << " rank " << q;
    EXPECT_EQ(r.partition.ghosts[size_t(q)], (long long)ghosts.size()) << c.name << " rank " << q;
    EXPECT_EQ(r.partition.neighbours[size_t(q)], int(from.size())) << c.name << " rank " << q;
    if (own.count > 0) largest = std::max(largest, double(ghosts.size()) / double(own.count));
  }
  EXPECT_DOUBLE_EQ(r.partition.largest_ghost_ratio(), largest);
  if (size == 1) {
    EXPECT_EQ(r.partition.ghosts[0], 0);
  } else {
    EXPECT_GT(largest, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, PartitionCounts, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PartitionCounts, BlockOwnerIsTheRankWhoseRangeHoldsTheItem) {
  for (long long n : {1LL, 5LL, 7LL, 64LL, 1000LL})
    for (int size : {1, 2, 3, 4, 7, 8, 13})
      for (int p = 0; p < size; ++p) {
        const BlockRange own = block_partition(n, p, size);
        for (long long g = own.first; g < own.first + own.count; ++g)
          ASSERT_EQ(block_owner(n, g, size), p) << "n " << n << " size " << size << " g " << g;
      }
}

}  // namespace
