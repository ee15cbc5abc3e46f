#include "linalg/grid_coarsening.hpp"

#include <algorithm>
#include <cmath>

#include "kokkos_kernels/grid.hpp"

namespace fempd {

GridLine coarser(const GridLine& fine) {
  const GO n = fine.size();
  if (n <= 2) return fine;
  const GO intervals = n - 1;
  GridLine out;
  if (intervals % 2 == 0) {
    for (GO i = 0; i < n; i += 2) out.position.push_back(fine.position[size_t(i)]);
    return out;
  }
  // An odd count: (intervals + 1) / 2 equal intervals between the same ends. Keeping
  // every other node and the last (a short interval at the edge, where the supports
  // sit) took the coupled plate at 1e6 dofs from 9 to 12 iterations (docs/benchmarks.md,
  // "Grids whose intervals do not halve").
  const GO coarse_intervals = (intervals + 1) / 2;
  const double first = fine.position.front(), last = fine.position.back();
  for (GO c = 0; c < coarse_intervals; ++c)
    out.position.push_back(first + (last - first) * double(c) / double(coarse_intervals));
  out.position.push_back(last);
  return out;
}

LineWeights line_weights(const GridLine& fine, const GridLine& coarse, GO i) {
  LineWeights w;
  const double p = fine.position[size_t(i)];
  const auto& cp = coarse.position;
  // The first coarse node at or beyond p (p lies within the coarse line's ends).
  const GO k = std::min<GO>(GO(std::lower_bound(cp.begin(), cp.end(), p) - cp.begin()), coarse.size() - 1);
  // A coarse node at p: nested levels share nodes exactly; a uniform line over an
  // odd count shares only its ends, up to rounding.
  const double spacing = coarse.size() > 1 ? (cp.back() - cp.front()) / double(coarse.size() - 1) : 1.0;
  const double tie = kOnGridTolerance * spacing;
  auto single = [&w](GO c) {
    w.count = 1;
    w.coarse[0] = c;
    w.weight[0] = 1.0;
    return w;
  };
  if (k == 0 || std::abs(cp[size_t(k)] - p) <= tie) return single(k);
  const double a = cp[size_t(k - 1)], b = cp[size_t(k)];
  if (p - a <= tie) return single(k - 1);  // a < p: lower_bound found the first node at or beyond p
  const double t = (p - a) / (b - a);
  w.count = 2;
  w.coarse = {k - 1, k};
  w.weight = {1.0 - t, t};
  return w;
}

GO nearest_node(const GridLine& fine, double position) {
  const auto& fp = fine.position;
  const GO k = GO(std::lower_bound(fp.begin(), fp.end(), position) - fp.begin());
  if (k == 0) return 0;
  if (k >= fine.size()) return fine.size() - 1;
  // Ties go to the lower node, so that every rank decides alike.
  return position - fp[size_t(k - 1)] <= fp[size_t(k)] - position ? k - 1 : k;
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
