#include "ordered_apply.hpp"

#include "mirror_pairs.hpp"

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
        // Entry k of the row in global column order.
        const size_t n_left = right_begin - ghost_begin, n_own = ghost_begin - begin;
        const bool all_owned = ghost_begin == end;  // the bulk: storage order is global order
        auto at = [&](size_t k) {
          if (all_owned) return begin + k;
          if (k < n_left) return ghost_begin + k;
          if (k < n_left + n_own) return begin + (k - n_left);
          return right_begin + (k - n_left - n_own);
        };
        // Mirror pairs of column nodes, component by component (mirror_pairs.hpp).
        double sum = 0.0;
        for_mirror_pairs(
            (end - begin) / dim,
            [&](size_t k, size_t m) {
              for (int c = 0; c < dim; ++c) sum += term(at(k * dim + c)) + term(at(m * dim + c));
            },
            [&](size_t k) {
              for (int c = 0; c < dim; ++c) sum += term(at(k * dim + c));
            });
        y(r) = sum;
      });
}

}  // namespace fempd
