// Node selectors at the edges of the number range: extents of 1e20 are clamped in
// double precision before any conversion to an index (no integer overflow).
#include <gtest/gtest.h>

#include "bc/node_selection.hpp"
#include "core/error.hpp"

using namespace fempd;

namespace {
GridDesc plate_grid() {
  GridDesc g;
  g.dim = 2;
  g.nx = 5;
  g.ny = 3;
  g.dx = 0.5;
  return g;
}
}  // namespace

TEST(NodeSelection, HugeBoxSelectsTheWholeGrid) {
  NodeSelector sel;
  sel.kind = NodeSelector::Kind::Box;
  sel.box = {-1e20, 1e20, -1e300, 1e300};
  sel.where = "job.constraints[0].box";
  const std::vector<GO> nodes = select_nodes(plate_grid(), sel);
  ASSERT_EQ(nodes.size(), 15u);
  for (GO g = 0; g < 15; ++g) EXPECT_EQ(nodes[g], g);
}

TEST(NodeSelection, HugeSegmentSelectsTheNodesOnIt) {
  NodeSelector sel;
  sel.kind = NodeSelector::Kind::Segment;
  sel.x = -1e20, sel.y = 0.5, sel.x2 = 1e20, sel.y2 = 0.5;  // the middle grid line
  sel.where = "job.tractions[0].segment";
  const std::vector<GO> nodes = select_nodes(plate_grid(), sel);
  ASSERT_EQ(nodes.size(), 5u);
  for (GO i = 0; i < 5; ++i) EXPECT_EQ(nodes[i], 5 + i);
}

TEST(NodeSelection, BoxFarOutsideIsAClearError) {
  NodeSelector sel;
  sel.kind = NodeSelector::Kind::Box;
  sel.box = {1e20, 2e20, 0, 1};
  sel.where = "job.loads[0].box";
  try {
    select_nodes(plate_grid(), sel);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'job.loads[0].box': the box lies outside the domain"), std::string::npos);
  }
}
