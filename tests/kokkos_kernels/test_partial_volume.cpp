// Partial-volume factors against their definitions (Seleson 2014; docs/theory.md, "Partial volumes").
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/partial_volume.hpp"

using fempd::pd::PartialVolumeRule;
using fempd::pd::partial_volume;

TEST(PartialVolume1D, ConventionsRuleGivesEq5Quarter) {
  // delta = 2 dx: neighbours at dx and 2 dx get beta 1 and 1/2 (Eq. 5: b and b/4).
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 1, 0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 2, 0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, -2, 0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 3, 0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 0, 0, 2.0), 0.0);
}

TEST(PartialVolume1D, HorizonOnAGridDistanceIsToleratedInFloatingPoint) {
  const double m = (3 * 0.1) / 0.1;  // 3.0000000000000004
  ASSERT_NE(m, 3.0);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 2, 0, m), 1.0);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::HHB, 1, 3, 0, m), 0.5, 1e-14);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 4, 0, m), 0.0);
}

TEST(PartialVolume1D, NonIntegerHorizonRamp) {
  // m = 2.7: node 3 dx away has 0.2 of its cell inside [x - delta, x + delta].
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 1, 2, 0, 2.7), 1.0);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::HHB, 1, 3, 0, 2.7), 0.2, 1e-14);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::FullArea, 1, 3, 0, 2.7), 0.0);
}

TEST(PartialVolume2D, RulesAtTheHorizonEdge) {
  const double m = 3.0;
  const double s22 = std::sqrt(8.0), s31 = std::sqrt(10.0);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::HHB, 2, 2, 2, m), 3.5 - s22, 1e-14);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::HHB, 2, 3, 1, m), 3.5 - s31, 1e-14);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::HHB, 2, 0, 3, m), 0.5, 1e-14);
  // PDLAMMPS drops what lies beyond delta; FA keeps whole cells up to delta.
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::PDLAMMPS, 2, 3, 1, m), 0.0);
  EXPECT_NEAR(partial_volume(PartialVolumeRule::PDLAMMPS, 2, 2, 2, m), 3.5 - s22, 1e-14);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::FullArea, 2, 3, 0, m), 1.0);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::FullArea, 2, 3, 1, m), 0.0);
  EXPECT_DOUBLE_EQ(partial_volume(PartialVolumeRule::HHB, 2, 1, 1, m), 1.0);
}

TEST(PartialVolume2D, AnalyticAreaWeightsTileTheDisk) {
  // The cells of a full neighbourhood cover the disk exactly: sum = pi m^2 - 1
  // (the source's own cell, wholly inside, is not a neighbour).
  for (double m : {1.0, 2.0, 2.5, 3.0, 3.015, 4.7, 6.0}) {
    const int R = fempd::pd::stencil_radius(m);
    double sum = 0.0;
    for (int dj = -R; dj <= R; ++dj)
      for (int di = -R; di <= R; ++di) sum += partial_volume(PartialVolumeRule::AnalyticArea, 2, di, dj, m);
    EXPECT_NEAR(sum, M_PI * m * m - 1.0, 1e-11 * m * m) << "m = " << m;
  }
}

TEST(PartialVolume2D, AnalyticAreaMatchesBruteForceQuadrature) {
  // Independent check: midpoint rule on a fine sub-grid of the cell.
  const double m = 3.0;
  const int offsets[][2] = {{3, 0}, {2, 2}, {3, 1}, {1, 3}, {2, 3}, {0, 1}};
  for (const auto& o : offsets) {
    const int n = 1000;
    double inside = 0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const double x = o[0] - 0.5 + (a + 0.5) / n, y = o[1] - 0.5 + (b + 0.5) / n;
        if (x * x + y * y <= m * m) inside += 1.0;
      }
    EXPECT_NEAR(partial_volume(PartialVolumeRule::AnalyticArea, 2, o[0], o[1], m), inside / (n * n), 2e-4)
        << o[0] << "," << o[1];
  }
}
