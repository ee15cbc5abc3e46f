#include "model/crack_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

std::string point_text(const GridDesc& grid, GO g) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << grid.x(g) << ", " << grid.y(g);
  if (grid.dim == 3) os << ", " << grid.z(g);
  os << ")";
  return os.str();
}

// The first finite element (a cell with a FEM node) whose interior the crack
// passes through, by its lower-left node; -1 if none. In 3D the crack runs through
// the thickness, so every layer of cells over the segment is tested. Every rank tests
// the same cells (the regions are known everywhere), so every rank answers alike.
GO element_on_crack(const GridDesc& grid, const std::vector<Box>& boxes, const CrackSpec& c) {
  const double tol = region_tolerance(grid);
  auto is_pd = [&](GO i, GO j, GO k) {
    const double x = grid.x0 + grid.dx * double(i), y = grid.y0 + grid.dx * double(j),
                 z = grid.z0 + grid.dx * double(k);
    for (const Box& b : boxes)
      if (box_contains(b, grid.dim, x, y, tol, z)) return true;
    return false;
  };
  auto cell_is_pd = [&](GO i, GO j, GO k) {
    for (GO dk = 0; dk <= (grid.dim == 3 ? 1 : 0); ++dk)
      for (GO dj = 0; dj <= 1; ++dj)
        for (GO di = 0; di <= 1; ++di)
          if (!is_pd(i + di, j + dj, k + dk)) return false;
    return true;
  };
  // Cells of the segment's bounding box, clamped to the grid.
  auto cell_range = [&](double a, double b, double origin, GO cells) {
    const double lo = std::floor((std::min(a, b) - origin) / grid.dx) - 1;
    const double hi = std::ceil((std::max(a, b) - origin) / grid.dx) + 1;
    return std::pair<GO, GO>{GO(std::clamp(lo, 0.0, double(cells))), GO(std::clamp(hi, 0.0, double(cells)))};
  };
  const auto [i0, i1] = cell_range(c.x0, c.x1, grid.x0, grid.nx - 1);
  const auto [j0, j1] = cell_range(c.y0, c.y1, grid.y0, grid.ny - 1);
  const double shrink = kOnGridTolerance * grid.dx;  // a crack along a cell's edge or through its corner misses it
  const GO layers = grid.dim == 3 ? grid.nz - 1 : 1;
  for (GO k = 0; k < layers; ++k)
    for (GO j = j0; j < j1; ++j)
      for (GO i = i0; i < i1; ++i) {
        if (cell_is_pd(i, j, k)) continue;
        const double x = grid.x0 + grid.dx * double(i), y = grid.y0 + grid.dx * double(j);
        const Box cell{x + shrink, x + grid.dx - shrink, y + shrink, y + grid.dx - shrink};
        if (segment_fraction_in_box(cell, 2, c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0) > 0.0)
          return grid.dim == 3 ? grid.node(i, j, k) : grid.node(i, j);
      }
  return -1;
}

}  // namespace

std::vector<long long> check_cracks(const Model& model, const pd::NeighborList& families, MPI_Comm comm) {
  std::vector<long long> cut(model.cracks.size(), 0);
  if (model.cracks.empty()) return cut;
  const GridDesc grid = model.grid;
  const RegionMap regions = model.regions;
  const GO n0 = model.owned.first, n_owned = model.owned.count;
  const std::string keep_inside = "; elements do not break, so a crack must keep a horizon (delta = " +
                                  [&] { std::ostringstream os; os << model.delta; return os.str(); }() +
                                  ") of PD nodes on every side: widen regions.pd";
  const auto off = families.offsets;
  const auto nbr = families.neighbor;
  for (size_t k = 0; k < model.cracks.size(); ++k) {
    const CrackSpec& spec = model.cracks[k];
    if (const GO e = element_on_crack(grid, model.pd_boxes, spec); e >= 0)
      throw Error("scene key '" + spec.where + "': the crack runs through the finite element with lower-left node " +
                  point_text(grid, e) + keep_inside);
    const pd::CrackSegment seg = pd::make_crack(spec.x0, spec.y0, spec.x1, spec.y1, grid);
    long long mine = 0, fem_end = 0;
    Kokkos::parallel_reduce(
        "fempd::cracks::census", RangePolicy(0, n_owned),
        KOKKOS_LAMBDA(const GO n, long long& all, long long& to_fem) {
          const GO g = n0 + n;
          for (size_t q = off(n); q < off(n + 1); ++q) {
            const GO col = nbr(q);
            if (!pd::bond_crosses(seg, grid.x(g), grid.y(g), grid.x(col), grid.y(col))) continue;
            ++all;
            if (!regions.is_pd(col)) ++to_fem;
          }
        },
        mine, fem_end);
    cut[k] = sum_over_ranks(mine, comm);
    fem_end = sum_over_ranks(fem_end, comm);
    if (fem_end > 0)
      throw Error("scene key '" + spec.where + "': the crack cuts " + std::to_string(fem_end) +
                  " bond(s) between a PD node and a FEM node" + keep_inside);
    if (cut[k] == 0)
      throw Error("scene key '" + spec.where + "': the crack cuts no bond; it lies between no two PD nodes of "
                  "the grid (check its end points against regions.pd and the domain)");
  }
  // A PD node with bonds, none of them intact, has no stiffness.
  const auto factor = families.factor;
  GO lonely = std::numeric_limits<GO>::max();
  Kokkos::parallel_reduce(
      "fempd::cracks::isolated_nodes", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, GO& first) {
        if (off(n) == off(n + 1)) return;
        for (size_t q = off(n); q < off(n + 1); ++q)
          if (factor(q) != 0.0) return;
        if (n0 + n < first) first = n0 + n;
      },
      Kokkos::Min<GO>(lonely));
  GO global = lonely;
  MPI_Allreduce(&lonely, &global, 1, MPI_LONG_LONG, MPI_MIN, comm);
  if (global != std::numeric_limits<GO>::max())
    throw Error("scene key 'cracks': the cracks break every bond of the PD node at " +
                point_text(grid, global) +
                ", which then has no stiffness; move the cracks apart or refine the grid");
  return cut;
}

}  // namespace fempd
