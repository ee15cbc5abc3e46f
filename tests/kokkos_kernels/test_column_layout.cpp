// The local column numbering of one rank's rows (kokkos_kernels/column_layout.cpp)
// on hand-made windows: owned nodes first in global order, then the marked ghosts in
// increasing global id, unmarked nodes -1, and the window clamped at the grid's ends.
#include <gtest/gtest.h>

#include <vector>

#include "kokkos_kernels/column_layout.hpp"

using namespace fempd;

namespace {

void mark(ColumnLayout& L, const std::vector<GO>& nodes) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), L.marks);
  for (GO g : nodes) h(g - L.lo) = 1;
  Kokkos::deep_copy(L.marks, h);
}

std::vector<LO> window(const ColumnLayout& L) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), L.window_local);
  return std::vector<LO>(h.data(), h.data() + h.extent(0));
}

std::vector<GO> ghosts(const ColumnLayout& L) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), L.ghosts);
  return std::vector<GO>(h.data(), h.data() + h.extent(0));
}

}  // namespace

TEST(ColumnLayout, OwnedFirstThenMarkedGhostsAscending) {
  // Owned [10, 15) of 30 nodes, reach 4: window [6, 19).
  ColumnLayout L = make_column_window(10, 5, 30, 4);
  EXPECT_EQ(L.lo, 6);
  EXPECT_EQ(L.hi, 19);
  // Ghosts 18, 7, 17 marked out of order; an owned node marked too must stay owned.
  mark(L, {18, 7, 17, 12});
  finalize_column_layout(L);
  //                          6   7   8   9  10 11 12 13 14  15  16 17 18
  const std::vector<LO> expected{-1, 5, -1, -1, 0, 1, 2, 3, 4, -1, -1, 6, 7};
  EXPECT_EQ(window(L), expected);
  EXPECT_EQ(ghosts(L), (std::vector<GO>{7, 17, 18}));
  EXPECT_EQ(L.num_columns(), 8);
  EXPECT_EQ(L.marks.extent(0), 0u);  // the build-time marks are released
  for (GO g = 10; g < 15; ++g) EXPECT_EQ(L.local(g), LO(g - 10));
}

TEST(ColumnLayout, WindowIsClampedAtBothEndsOfTheGrid) {
  // One rank owning everything: no ghosts, the window is the whole grid.
  ColumnLayout all = make_column_window(0, 12, 12, 5);
  EXPECT_EQ(all.lo, 0);
  EXPECT_EQ(all.hi, 12);
  finalize_column_layout(all);
  EXPECT_EQ(all.num_columns(), 12);
  EXPECT_EQ(all.ghosts.extent(0), 0u);
  // The last rank: the window stops at the last node.
  ColumnLayout last = make_column_window(8, 4, 12, 5);
  EXPECT_EQ(last.lo, 3);
  EXPECT_EQ(last.hi, 12);
  mark(last, {3, 7});
  finalize_column_layout(last);
  EXPECT_EQ(ghosts(last), (std::vector<GO>{3, 7}));
  EXPECT_EQ(last.local(3), 4);
  EXPECT_EQ(last.local(7), 5);
  EXPECT_EQ(last.local(5), -1);
  EXPECT_EQ(last.local(11), 3);
}
