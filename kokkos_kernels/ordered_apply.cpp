#include "ordered_apply.hpp"

namespace fempd {

void ordered_apply(const CoupledRows& rows, int dim, const DeviceView<const double*>& x_col,
                   const DeviceView<double*>& y) {
  const LocalCsr csr = rows.csr;
  const ColumnLayout cols = rows.columns;
  const LO owned_cols = LO(cols.n_owned) * dim;
  const GO n0 = cols.n0;
  const LO n_rows = LO(csr.row_ptr.extent(0)) - 1;
  Kokkos::parallel_for(
      "fempd::ordered_apply", RangePolicy(0, n_rows), KOKKOS_LAMBDA(const LO r) {
        // Local order within a row: owned (ascending gid), then ghosts (ascending
        // gid: those left of the owned range, then those right of it).
        const size_t begin = csr.row_ptr(r), end = csr.row_ptr(r + 1);
        size_t ghost_begin = begin;
        while (ghost_begin < end && csr.col(ghost_begin) < owned_cols) ++ghost_begin;
        size_t right_begin = ghost_begin;
        while (right_begin < end && cols.ghosts(csr.col(right_begin) / dim - cols.n_owned) < n0)
          ++right_begin;
        // Difference form y_i = sum_j K_ij (x_j - x_i) per component (the rows of a
        // translation-invariant operator sum to zero): no cancellation of large x.
        const LO node = r / dim;
        auto term = [&](size_t q) {
          const LO c = csr.col(q);
          return csr.val(q) * (x_col(c) - x_col(node * dim + c % dim));
        };
        double sum = 0.0;
        for (size_t q = ghost_begin; q < right_begin; ++q) sum += term(q);
        for (size_t q = begin; q < ghost_begin; ++q) sum += term(q);
        for (size_t q = right_begin; q < end; ++q) sum += term(q);
        y(r) = sum;
      });
}

}  // namespace fempd
