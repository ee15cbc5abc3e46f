// Nodes picked by coordinate (scene `point` / `box` selectors).
#pragma once

#include <vector>

#include "grid.hpp"
#include "scene/scene.hpp"

namespace fempd {

// Global ids of the selected nodes, ascending. A point must coincide with a node
// (within 1e-6 dx); a box must contain at least one node. Otherwise Error.
std::vector<GO> select_nodes(const GridDesc& grid, const NodeSelector& sel);

}  // namespace fempd
