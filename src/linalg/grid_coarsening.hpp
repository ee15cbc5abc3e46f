// The grid hierarchy of fempd's geometric multigrid (src/linalg/precond_geometric.cpp):
// which nodes of a structured grid (kokkos_kernels/grid.hpp) a coarser level keeps,
// and the linear interpolation from them. Free of Trilinos, so it is tested alone
// (tests/linalg/test_grid_coarsening.cpp).
//
// Along each direction a coarser level halves the number of intervals: where the
// count is even it keeps every other node; where it is odd it lays (count + 1) / 2
// equal intervals between the same ends, whose inner nodes fall between fine nodes.
// Either way the ends (where supports and loads sit) stay nodes of every level, every
// level is uniform, and a line of 2 nodes is not coarsened. Interpolation is the
// tensor product of 1D linear interpolation between the coarse neighbours: it
// reproduces every bilinear field, the rigid-body modes among them (translations,
// the in-plane rotation), which is what the coarse levels must represent for
// elasticity.
#pragma once

#include <array>
#include <vector>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd {

// One direction of one level: the positions (in fine-grid node indices of level 0,
// so the spacing about doubles per level) of its nodes.
struct GridLine {
  std::vector<double> position;
  GO size() const { return GO(position.size()); }
};

// The next coarser line: positions ascending, both ends included.
GridLine coarser(const GridLine& fine);

// A fine node's interpolation from the coarse line: one (a coarse node at the same
// place) or two (the coarse neighbours) (coarse index, weight) pairs, weights summing
// to one.
struct LineWeights {
  int count = 0;
  std::array<GO, 2> coarse{};
  std::array<double, 2> weight{};
};
// `coarse`: coarser(fine); `i`: the fine node.
LineWeights line_weights(const GridLine& fine, const GridLine& coarse, GO i);

// The index of the node of `line` nearest to `position` (ties to the lower index).
// A coarse node belongs to the rank that owns its nearest fine node.
GO nearest_node(const GridLine& line, double position);

// A level of the hierarchy: its lines along x and y (ny = 1 in 1D).
struct GridLevel {
  GridLine x, y;
  GO num_nodes() const { return x.size() * y.size(); }
};

// Levels from `finest` down, each coarser along every direction with more than
// 2 nodes, until a level holds at most max_coarse_nodes nodes or none can coarsen.
std::vector<GridLevel> grid_hierarchy(GO nx, GO ny, GO max_coarse_nodes);

}  // namespace fempd
