// The grid hierarchy of the geometric multigrid (src/linalg/grid_coarsening.hpp):
// where each level's nodes lie, which rank's node a coarse node belongs to, and that
// its interpolation is exact on linear fields, checked by hand-counted sizes and
// positions and by evaluating fields on both levels.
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

TEST(GridCoarsening, EvenCountsKeepEveryOtherNodeOddCountsLayEqualIntervals) {
  EXPECT_EQ(coarser(line(5)).position, (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(coarser(line(3)).position, (std::vector<double>{0, 2}));
  EXPECT_EQ(coarser(line(2)).position, (std::vector<double>{0, 1}));  // nothing to drop
  EXPECT_EQ(coarser(line(1)).position, (std::vector<double>{0}));
  // 5 intervals become 3 of 5/3 each, between the same ends.
  const GridLine c = coarser(line(6));
  ASSERT_EQ(c.size(), 4);
  EXPECT_EQ(c.position.front(), 0.0);
  EXPECT_EQ(c.position.back(), 5.0);
  EXPECT_NEAR(c.position[1], 5.0 / 3, 1e-15);
  EXPECT_NEAR(c.position[2], 10.0 / 3, 1e-15);
}

TEST(GridCoarsening, ACoarseNodeBelongsToItsNearestFineNode) {
  EXPECT_EQ(nearest_node(line(12), 11.0 / 6), 2);
  EXPECT_EQ(nearest_node(line(12), 11.0 / 3), 4);
  EXPECT_EQ(nearest_node(line(4), 1.5), 1);  // a tie goes to the lower node
  EXPECT_EQ(nearest_node(line(4), 0.0), 0);
  EXPECT_EQ(nearest_node(line(4), 3.0), 3);
  EXPECT_EQ(nearest_node(line(4), 3.0 + 1e-13), 3);
}

TEST(GridCoarsening, LinearInterpolationReproducesLinearFieldsOnOddAndEvenLines) {
  // 12 nodes (11 intervals) -> 7 nodes at multiples of 11/6 -> 4 nodes at 0, 11/3,
  // 22/3, 11: an odd count, then an even one.
  GridLine fine = line(12);
  for (int level = 0; level < 2; ++level) {
    const GridLine coarse = coarser(fine);
    for (GO i = 0; i < fine.size(); ++i) {
      const LineWeights w = line_weights(fine, coarse, i);
      double value = 0, sum = 0;
      for (int k = 0; k < w.count; ++k) {
        EXPECT_GE(w.weight[size_t(k)], 0.0);
        value += w.weight[size_t(k)] * (3.0 - 0.7 * coarse.position[size_t(w.coarse[size_t(k)])]);
        sum += w.weight[size_t(k)];
      }
      EXPECT_NEAR(sum, 1.0, 1e-15) << "level " << level << " node " << i;
      EXPECT_NEAR(value, 3.0 - 0.7 * fine.position[size_t(i)], 1e-13) << "level " << level << " node " << i;
      // One weight exactly where a coarse node sits on the fine node: the ends of the
      // odd line, every other node of the even one.
      const bool shared = level == 0 ? (i == 0 || i == 11) : (i % 2 == 0);
      EXPECT_EQ(w.count, shared ? 1 : 2) << "level " << level << " node " << i;
    }
    fine = coarse;
  }
  ASSERT_EQ(fine.size(), 4);
  EXPECT_NEAR(fine.position[1], 11.0 / 3, 1e-14);
  EXPECT_EQ(fine.position.back(), 11.0);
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

TEST(GridCoarsening, EveryLevelOfTheMillionDofPlateIsUniform) {
  // dx = 0.08 on 80 x 40: 1001 x 501 nodes, 1000 and 500 intervals; 125 intervals along
  // y after two halvings, 125 along x after three.
  const std::vector<GridLevel> levels = grid_hierarchy(1001, 501, 200);
  ASSERT_EQ(levels.size(), 7u);
  EXPECT_EQ(levels[3].y.size(), 64);  // 125 -> 63 intervals
  EXPECT_EQ(levels[3].x.size(), 126);
  for (const GridLevel& l : levels)
    for (const GridLine* g : {&l.x, &l.y}) {
      const double h = (g->position.back() - g->position.front()) / double(g->size() - 1);
      for (GO i = 0; i + 1 < g->size(); ++i)
        EXPECT_NEAR(g->position[size_t(i) + 1] - g->position[size_t(i)], h, 1e-12 * h);
      EXPECT_EQ(g->position.front(), 0.0);
    }
  EXPECT_EQ(levels.back().x.position.back(), 1000.0);
  EXPECT_EQ(levels.back().y.position.back(), 500.0);
}
