// Nodes picked by coordinate (scene `point` / `box` selectors).
#pragma once

#include <vector>

#include "kokkos_kernels/grid.hpp"
#include "scene/scene.hpp"

namespace fempd {

// Global ids of the selected nodes: ascending for a box, in order along a segment.
// A point must coincide with a node (within kCoordinateResolution dx, grid.hpp); a segment or box must hold
// at least one node. Otherwise Error naming the scene key.
std::vector<GO> select_nodes(const GridDesc& grid, const NodeSelector& sel);

}  // namespace fempd
