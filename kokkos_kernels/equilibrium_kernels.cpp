#include "equilibrium_kernels.hpp"

namespace fempd {

namespace {

struct ComponentSumFunctor : DoubleDoubleReduceBase {
  DeviceView<const double*> v;
  DeviceView<const std::uint8_t*> mask;  // empty: all dofs
  int dim, comp;
  bool magnitude;
  KOKKOS_INLINE_FUNCTION void operator()(const GO n, value_type& acc) const {
    const GO d = n * dim + comp;
    if (mask.extent(0) > 0 && !mask(d)) return;
    const double x = v(d);
    acc.add(magnitude ? (x < 0.0 ? -x : x) : x);
  }
};

ComponentSums sums_impl(const DeviceView<const double*>& v,
                        const DeviceView<const std::uint8_t*>& mask, int dim, int comp) {
  ComponentSums out;
  const GO n_nodes = GO(v.extent(0)) / dim;
  ComponentSumFunctor f;
  f.v = v;
  f.mask = mask;
  f.dim = dim;
  f.comp = comp;
  f.magnitude = false;
  Kokkos::parallel_reduce("fempd::diag::component_sum", RangePolicy(0, n_nodes), f, out.sum);
  f.magnitude = true;
  Kokkos::parallel_reduce("fempd::diag::component_abs_sum", RangePolicy(0, n_nodes), f,
                          out.sum_abs);
  return out;
}

struct CrossingFunctor : DoubleDoubleReduceBase {
  GridDesc grid;
  LocalCsr csr;
  ColumnLayout cols;
  DeviceView<const std::uint8_t*> is_pd;
  DeviceView<const double*> u;
  bool pd_rows;
  double cut;
  int comp;

  KOKKOS_INLINE_FUNCTION GO column_node(LO lc) const {
    return lc < LO(cols.n_owned) ? cols.n0 + lc : cols.ghosts(lc - cols.n_owned);
  }
  KOKKOS_INLINE_FUNCTION void operator()(const GO n, value_type& acc) const {
    if ((is_pd(n) != 0) != pd_rows) return;
    const int dim = grid.dim;
    const double xi = grid.x(cols.n0 + n);
    const double side = xi > cut ? 1.0 : -1.0;
    const GO row = n * dim + comp;
    for (size_t q = csr.row_ptr(row); q < csr.row_ptr(row + 1); ++q) {
      const LO lc = csr.col(q);
      const LO col_node = lc / dim;
      const double xj = grid.x(column_node(col_node));
      if ((xj > cut) == (xi > cut)) continue;
      const int c = lc % dim;
      // u_i - u_j in the column's component c.
      const double du = u(n * dim + c) - u(lc);
      acc.add(-side * csr.val(q) * du);
    }
  }
};

}  // namespace

ComponentSums component_sums(const DeviceView<const double*>& v, int dim, int comp) {
  return sums_impl(v, DeviceView<const std::uint8_t*>(), dim, comp);
}

ComponentSums masked_component_sums(const DeviceView<const double*>& v,
                                    const DeviceView<const std::uint8_t*>& mask, int dim,
                                    int comp) {
  return sums_impl(v, mask, dim, comp);
}

DoubleDouble crossing_force(const GridDesc& grid, const CoupledRows& rows,
                            const DeviceView<const std::uint8_t*>& owned_is_pd, bool pd_rows,
                            const DeviceView<const double*>& u_col, double cut, double reach, int comp) {
  CrossingFunctor f;
  f.grid = grid;
  f.csr = rows.csr;
  f.cols = rows.columns;
  f.is_pd = owned_is_pd;
  f.u = u_col;
  f.pd_rows = pd_rows;
  f.cut = cut;
  f.comp = comp;
  DoubleDouble out;
  const RowWindow w = rows_near_cut(grid, rows.columns.n0, rows.columns.n_owned, cut, reach);
  Kokkos::parallel_reduce("fempd::diag::crossing_force", RangePolicy(w.first, w.last), f, out);
  return out;
}

}  // namespace fempd
