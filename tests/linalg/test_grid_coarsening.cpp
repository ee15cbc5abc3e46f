// The grid hierarchy of the geometric multigrid (src/linalg/grid_coarsening.hpp):
// which nodes each level keeps, and that its interpolation is exact on linear
// fields, checked by hand-counted sizes and by evaluating fields on both levels.
#include <gtest/gtest.h>

#include <cmath>

#include "linalg/grid_coarsening.hpp"

using namespace fempd;

namespace {

GridLine line(GO n) {
  GridLine l;
  for (GO i = 0; i < n; ++i) l.position.push_back(double(i));
  return l;
}

}  // namespace

TEST(GridCoarsening, EveryOtherNodeAndBothEndsAreKept) {
  EXPECT_EQ(kept_nodes(line(5)), (std::vector<GO>{0, 2, 4}));
  EXPECT_EQ(kept_nodes(line(6)), (std::vector<GO>{0, 2, 4, 5}));  // the last interval is one step
  EXPECT_EQ(kept_nodes(line(3)), (std::vector<GO>{0, 2}));
  EXPECT_EQ(kept_nodes(line(2)), (std::vector<GO>{0, 1}));  // nothing to drop
  EXPECT_EQ(kept_nodes(line(1)), (std::vector<GO>{0}));
  const GridLine c = coarser(line(6));
  EXPECT_EQ(c.position, (std::vector<double>{0, 2, 4, 5}));
}

TEST(GridCoarsening, LinearInterpolationReproducesLinearFieldsOnUnevenLines) {
  // Three levels from 12 nodes: 12 -> 7 (0, 2, ..., 10, 11) -> 4 (0, 4, 8, 11), so
  // intervals of unequal length appear at the end.
  GridLine fine = line(12);
  for (int level = 0; level < 2; ++level) {
    const std::vector<GO> kept = kept_nodes(fine);
    const GridLine coarse = coarser(fine);
    for (GO i = 0; i < fine.size(); ++i) {
      const LineWeights w = line_weights(fine, kept, i);
      double value = 0, sum = 0;
      for (int k = 0; k < w.count; ++k) {
        EXPECT_GE(w.weight[size_t(k)], 0.0);
        value += w.weight[size_t(k)] * (3.0 - 0.7 * coarse.position[size_t(w.coarse[size_t(k)])]);
        sum += w.weight[size_t(k)];
      }
      EXPECT_NEAR(sum, 1.0, 1e-15) << "level " << level << " node " << i;
      EXPECT_NEAR(value, 3.0 - 0.7 * fine.position[size_t(i)], 1e-13) << "level " << level << " node " << i;
      EXPECT_EQ(w.count, std::binary_search(kept.begin(), kept.end(), i) ? 1 : 2);
    }
    fine = coarse;
  }
  EXPECT_EQ(fine.position, (std::vector<double>{0, 4, 8, 11}));
}

TEST(GridCoarsening, TheTable1PlateCoarsensToSixBySixNodes) {
  // dx = 0.125 on 80 x 40: 641 x 321 nodes. Halving (ends kept) gives 321 x 161, 161 x 81,
  // 81 x 41, 41 x 21, 21 x 11 (231 nodes > 200) and 11 x 6 = 66 nodes.
  const std::vector<GridLevel> levels = grid_hierarchy(641, 321, 200);
  ASSERT_EQ(levels.size(), 7u);
  EXPECT_EQ(levels[1].x.size(), 321);
  EXPECT_EQ(levels[1].y.size(), 161);
  EXPECT_EQ(levels.back().x.size(), 11);
  EXPECT_EQ(levels.back().y.size(), 6);
  EXPECT_EQ(levels.back().y.position.back(), 320.0);  // the top edge stays a node
  // 1D: y stays one node; a 2-node-wide strip coarsens along x alone.
  const std::vector<GridLevel> bar = grid_hierarchy(101, 1, 4);
  EXPECT_EQ(bar.back().x.size(), 3);  // 101, 51, 26, 14, 8, 5, 3
  EXPECT_EQ(bar.size(), 7u);
  EXPECT_EQ(grid_hierarchy(9, 2, 1).back().num_nodes(), 4);
}
