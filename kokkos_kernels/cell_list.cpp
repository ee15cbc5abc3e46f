#include "cell_list.hpp"

#include <cmath>

#include "grid.hpp"
#include "offsets.hpp"

namespace fempd::pd {

PointFamilies build_neighbor_list_cells(int dim, const DeviceView<double* [2]>& points, GO n0, GO n_owned,
                                        const DeviceView<std::uint8_t*>& owned_is_pd, double dx, double m,
                                        PartialVolumeRule rule) {
  const GO n_points = GO(points.extent(0));
  // Bounding box and cells of side h >= delta + dx / 2 (the farthest beta > 0).
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  Kokkos::parallel_reduce(
      "fempd::cells::bounds", RangePolicy(0, n_points),
      KOKKOS_LAMBDA(const GO k, double& a, double& b, double& c, double& d) {
        a = points(k, 0) < a ? points(k, 0) : a;
        b = points(k, 0) > b ? points(k, 0) : b;
        c = points(k, 1) < c ? points(k, 1) : c;
        d = points(k, 1) > d ? points(k, 1) : d;
      },
      Kokkos::Min<double>(xmin), Kokkos::Max<double>(xmax), Kokkos::Min<double>(ymin), Kokkos::Max<double>(ymax));
  const double h = (m + 0.5 + kOnGridTolerance) * dx;
  const GO ncx = GO(std::floor((xmax - xmin) / h)) + 1;
  const GO ncy = dim == 2 ? GO(std::floor((ymax - ymin) / h)) + 1 : 1;
  auto cell_of = KOKKOS_LAMBDA(double x, double y, GO& cx, GO& cy) {
    cx = GO((x - xmin) / h);
    cy = dim == 2 ? GO((y - ymin) / h) : 0;
  };

  // Bin: count per cell, scan, scatter point ids.
  DeviceView<GO*> cell_start("fempd::cells::start", ncx * ncy + 1);
  Kokkos::parallel_for(
      "fempd::cells::count", RangePolicy(0, n_points), KOKKOS_LAMBDA(const GO k) {
        GO cx, cy;
        cell_of(points(k, 0), points(k, 1), cx, cy);
        Kokkos::atomic_increment(&cell_start(cx + ncx * cy + 1));
      });
  Kokkos::parallel_scan(
      "fempd::cells::scan", RangePolicy(0, ncx * ncy + 1), KOKKOS_LAMBDA(const GO c, GO& partial, const bool final) {
        partial += cell_start(c);
        if (final) cell_start(c) = partial;
      });
  DeviceView<GO*> cursor("fempd::cells::cursor", ncx * ncy), members("fempd::cells::members", n_points);
  Kokkos::parallel_for(
      "fempd::cells::scatter", RangePolicy(0, n_points), KOKKOS_LAMBDA(const GO k) {
        GO cx, cy;
        cell_of(points(k, 0), points(k, 1), cx, cy);
        const GO c = cx + ncx * cy;
        members(cell_start(c) + Kokkos::atomic_fetch_add(&cursor(c), GO(1))) = k;
      });

  // Families: the same search twice, counting then filling.
  auto search = KOKKOS_LAMBDA(const GO n, auto&& found) {
    const GO i = n0 + n;
    const double x = points(i, 0), y = points(i, 1);
    GO cx, cy;
    cell_of(x, y, cx, cy);
    const GO cy_lo = dim == 2 ? cy - 1 : 0, cy_hi = dim == 2 ? cy + 1 : 0;
    for (GO yy = cy_lo; yy <= cy_hi; ++yy)
      for (GO xx = cx - 1; xx <= cx + 1; ++xx) {
        if (xx < 0 || xx >= ncx || yy < 0 || yy >= ncy) continue;
        const GO c = xx + ncx * yy;
        for (GO q = cell_start(c); q < cell_start(c + 1); ++q) {
          const GO j = members(q);
          if (j == i) continue;
          const double beta = partial_volume_at(rule, dim, (points(j, 0) - x) / dx, (points(j, 1) - y) / dx, m);
          if (beta > 0.0) found(j, beta);
        }
      }
  };
  PointFamilies fam;
  fam.offsets = DeviceView<size_t*>("fempd::cells::offsets", n_owned + 1);
  auto offsets = fam.offsets;
  Kokkos::parallel_for(
      "fempd::cells::family_count", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        size_t count = 0;
        if (owned_is_pd(n)) search(n, [&](GO, double) { ++count; });
        offsets(n + 1) = count;
      });
  const size_t total = counts_to_offsets(offsets, "fempd::cells::family_scan");
  fam.neighbor = DeviceView<GO*>(Kokkos::view_alloc("fempd::cells::neighbors", Kokkos::WithoutInitializing), total);
  fam.beta = DeviceView<double*>(Kokkos::view_alloc("fempd::cells::beta", Kokkos::WithoutInitializing), total);
  auto neighbor = fam.neighbor;
  auto beta_out = fam.beta;
  Kokkos::parallel_for(
      "fempd::cells::family_fill", RangePolicy(0, n_owned), KOKKOS_LAMBDA(const GO n) {
        if (!owned_is_pd(n)) return;
        const size_t begin = offsets(n);
        size_t q = begin;
        search(n, [&](GO j, double beta) {
          // Insertion into the sorted prefix: families come out in increasing id.
          size_t at = q++;
          while (at > begin && neighbor(at - 1) > j) {
            neighbor(at) = neighbor(at - 1);
            beta_out(at) = beta_out(at - 1);
            --at;
          }
          neighbor(at) = j;
          beta_out(at) = beta;
        });
      });
  return fam;
}

}  // namespace fempd::pd
