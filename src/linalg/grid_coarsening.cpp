#include "linalg/grid_coarsening.hpp"

#include <algorithm>

namespace fempd {

std::vector<GO> kept_nodes(const GridLine& fine) {
  const GO n = fine.size();
  std::vector<GO> kept;
  if (n <= 2) {
    for (GO i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  for (GO i = 0; i < n; i += 2) kept.push_back(i);
  if (kept.back() != n - 1) kept.push_back(n - 1);
  return kept;
}

GridLine coarser(const GridLine& fine) {
  GridLine out;
  for (GO i : kept_nodes(fine)) out.position.push_back(fine.position[size_t(i)]);
  return out;
}

LineWeights line_weights(const GridLine& fine, const std::vector<GO>& kept, GO i) {
  LineWeights w;
  const GO k = GO(std::lower_bound(kept.begin(), kept.end(), i) - kept.begin());
  if (kept[size_t(k)] == i) {
    w.count = 1;
    w.coarse[0] = k;
    w.weight[0] = 1.0;
    return w;
  }
  // Between kept[k - 1] and kept[k] (k >= 1: node 0 is always kept).
  const double a = fine.position[size_t(kept[size_t(k - 1)])], b = fine.position[size_t(kept[size_t(k)])];
  const double t = (fine.position[size_t(i)] - a) / (b - a);
  w.count = 2;
  w.coarse = {k - 1, k};
  w.weight = {1.0 - t, t};
  return w;
}

std::vector<GridLevel> grid_hierarchy(GO nx, GO ny, GO max_coarse_nodes) {
  GridLevel finest;
  for (GO i = 0; i < nx; ++i) finest.x.position.push_back(double(i));
  for (GO j = 0; j < ny; ++j) finest.y.position.push_back(double(j));
  std::vector<GridLevel> levels{finest};
  while (levels.back().num_nodes() > max_coarse_nodes) {
    const GridLevel& fine = levels.back();
    GridLevel next{coarser(fine.x), coarser(fine.y)};
    if (next.num_nodes() == fine.num_nodes()) break;  // 2 x 2 or smaller: nothing to drop
    levels.push_back(next);
  }
  return levels;
}

}  // namespace fempd
