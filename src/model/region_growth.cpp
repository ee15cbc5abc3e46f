#include "model/region_growth.hpp"

#include <cmath>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/element_strain.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd {

std::vector<long long> strained_fem_nodes(const Model& model, const ColumnLayout& columns,
                                          const DeviceView<const double*>& u_col, double limit) {
  const GridDesc grid = model.grid;
  const GO n0 = model.owned.first;
  const auto is_pd = model.owned_is_pd;
  const Cutouts cutouts = model.zones.cutouts;
  const bool has_cutouts = !cutouts.empty();
  const ColumnLayout cols = columns;
  DeviceView<std::uint8_t*> hit("fempd::strained_fem_nodes", size_t(model.owned.count));
  Kokkos::parallel_for(
      "fempd::region_growth::strained", RangePolicy(0, model.owned.count), KOKKOS_LAMBDA(const GO n) {
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g);
        if (is_pd(n) || (has_cutouts && cutouts.node_removed(grid, g))) return;
        if (grid.dim == 3) {
          for_each_cell_at_node_3d(grid, i, j, grid.iz(g), [&](GO ci, GO cj, GO ck) {
            if (has_cutouts && cutouts.cell_cut(grid, ci, cj, ck)) return;
            if (cell_principal_strain_3d(grid, cols, u_col, ci, cj, ck) >= limit) hit(n) = 1;
          });
          return;
        }
        for_each_cell_at_node(grid, i, j, [&](GO ci, GO cj) {
          if (has_cutouts && cutouts.cell_cut(grid, ci, cj)) return;
          if (cell_principal_strain(grid, cols, u_col, ci, cj) >= limit) hit(n) = 1;
        });
      });
  const std::vector<std::uint8_t> flags = to_host_vector<std::uint8_t>(hit);
  std::vector<long long> out;
  for (size_t n = 0; n < flags.size(); ++n)
    if (flags[n]) out.push_back(n0 + (long long)n);
  return out;
}

long long grow_pd_region(Model& model, const std::vector<long long>& seeds, double radius,
                         const std::vector<Box>& exclude, MPI_Comm comm) {
  // Every rank needs every seed: its window holds flags of its neighbours' nodes.
  const int size = mpi_size(comm);
  const int mine = int(seeds.size());
  std::vector<int> counts(static_cast<size_t>(size)), offsets(static_cast<size_t>(size) + 1, 0);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) offsets[size_t(r) + 1] = offsets[size_t(r)] + counts[size_t(r)];
  if (offsets.back() == 0) return 0;
  std::vector<long long> all(size_t(offsets.back()));
  MPI_Allgatherv(seeds.data(), mine, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, comm);

  const GridDesc& grid = model.grid;
  auto flags = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.regions.flags);
  const GO lo = model.regions.lo, hi = lo + GO(flags.extent(0));
  const double r_cells = radius / grid.dx;
  const GO R = GO(std::floor(r_cells + kOnGridTolerance));
  const double r2 = (r_cells + kOnGridTolerance) * (r_cells + kOnGridTolerance);
  const double tol = region_tolerance(grid);
  auto excluded = [&](GO g) {
    for (const Box& b : exclude)
      if (box_contains(b, grid.dim, grid.x(g), grid.y(g), tol, grid.z(g))) return true;
    return false;
  };
  for (long long s : all) {
    const GO i = grid.ix(s), j = grid.iy(s), k = grid.iz(s);
    const GO dj_max = grid.dim >= 2 ? R : 0, dk_max = grid.dim == 3 ? R : 0;
    for (GO dk = -dk_max; dk <= dk_max; ++dk)
      for (GO dj = -dj_max; dj <= dj_max; ++dj)
        for (GO di = -R; di <= R; ++di) {
          if (double(di * di + dj * dj + dk * dk) > r2 || !grid.inside(i + di, j + dj, k + dk)) continue;
          const GO g = grid.node(i + di, j + dj, k + dk);
          if (g >= lo && g < hi && !excluded(g)) flags(size_t(g - lo)) = 1;
        }
  }
  Kokkos::deep_copy(model.regions.flags, flags);
  const long long before = model.pd_nodes;
  classify_nodes(model, comm);
  return model.pd_nodes - before;
}

}  // namespace fempd
