// The grid hierarchy of fempd's geometric multigrid (src/linalg/precond_geometric.cpp):
// which nodes of a structured grid (kokkos_kernels/grid.hpp) a coarser level keeps,
// and the linear interpolation from them. Free of Trilinos, so it is tested alone
// (tests/linalg/test_grid_coarsening.cpp).
//
// Along each direction the coarse level keeps every other node and always the last,
// so the ends (where supports and loads sit) stay nodes of every level; a grid of
// 2 nodes along a direction is not coarsened along it. Interpolation is the tensor
// product of 1D linear interpolation between the kept neighbours: it reproduces
// every bilinear field, the rigid-body modes among them (translations, the in-plane
// rotation), which is what the coarse levels must represent for elasticity.
#pragma once

#include <array>
#include <vector>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd {

// One direction of one level: the positions (in fine-grid node indices of level 0,
// so the spacing doubles per level) of its nodes.
struct GridLine {
  std::vector<double> position;
  GO size() const { return GO(position.size()); }
};

// The kept nodes of `fine` (indices into it), ascending, ends included.
std::vector<GO> kept_nodes(const GridLine& fine);
GridLine coarser(const GridLine& fine);

// A fine node's interpolation from the coarse line: one or two (coarse index, weight)
// pairs, weights summing to one.
struct LineWeights {
  int count = 0;
  std::array<GO, 2> coarse{};
  std::array<double, 2> weight{};
};
// `kept`: kept_nodes(fine); `i`: the fine node.
LineWeights line_weights(const GridLine& fine, const std::vector<GO>& kept, GO i);

// A level of the hierarchy: its lines along x and y (ny = 1 in 1D).
struct GridLevel {
  GridLine x, y;
  GO num_nodes() const { return x.size() * y.size(); }
};

// Levels from `finest` down, each coarser along every direction with more than
// 2 nodes, until a level holds at most max_coarse_nodes nodes or none can coarsen.
std::vector<GridLevel> grid_hierarchy(GO nx, GO ny, GO max_coarse_nodes);

}  // namespace fempd
