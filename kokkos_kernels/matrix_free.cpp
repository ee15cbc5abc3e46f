#include "matrix_free.hpp"

#include "coupled_rows_detail.hpp"
#include "equilibrium_kernels.hpp"
#include "lps_rows.hpp"
#include "mirror_pairs.hpp"

#include <stdexcept>

namespace fempd {

using namespace detail;

MatrixFreeRows make_matrix_free_rows(const CoupledRowsInput& in) {
  if (in.grid.dim == 3)
    throw std::logic_error("fempd: the matrix-free operator is 1D and 2D (3D rows: assemble_coupled_rows)");
  MatrixFreeRows op;
  op.input = in;
  if (in.state_based) {  // lps_matrix_free.cpp
    op.columns = lps_column_layout(in);
    return op;
  }
  op.columns = mark_columns(in, DeviceView<size_t*>());
  op.bond_blocks = bond_block_table(in);
  return op;
}

namespace {

template <bool Scaled>
struct CrossingFunctor : DoubleDoubleReduceBase {
  RowRules rules;
  BondBlockTable coef;
  fem::ElementMatrix Ke;
  ColumnLayout cols;
  DeviceView<const double*> u;
  bool pd_rows;
  double cut;
  int comp;

  KOKKOS_INLINE_FUNCTION void operator()(const GO n, value_type& acc) const {
    if ((rules.is_pd(n) != 0) != pd_rows) return;
    const GridDesc& grid = rules.grid;
    const int dim = grid.dim;
    const GO g = rules.n0 + n;
    const bool right = grid.x(g) > cut;
    const double side = right ? 1.0 : -1.0;
    for_each_row_entry<Scaled>(rules, coef, Ke, n, [&](int, GO col, const Block<2>& blk) {
      if ((grid.x(col) > cut) == right) return;
      const LO lc = cols.local(col);
      double f = 0;
      for (int c = 0; c < dim; ++c) f += blk.v[comp][c] * (u(n * dim + c) - u(lc * dim + c));
      acc.add(-side * f);  // the force col exerts on g, tension positive
    });
  }
};


template <bool Scaled>
void apply_rows(const MatrixFreeRows& op, const DeviceView<const double*>& u_col, const DeviceView<double*>& f) {
  const RowRules rules(op.input);
  const auto coef = op.bond_blocks;
  const fem::ElementMatrix Ke = op.input.element;
  const ColumnLayout cols = op.columns;
  const int dim = op.input.grid.dim;
  Kokkos::parallel_for(
      "fempd::matrix_free::apply", RangePolicy(0, op.input.n_owned), KOKKOS_LAMBDA(const GO n) {
        // Difference form, as ordered_apply: f_i = sum_j K_ij (u_j - u_i), and as
        // there in mirror pairs of columns (mirror_pairs.hpp).
        const GO g = rules.n0 + n;
        const double ux_i = u_col(n * dim), uy_i = dim == 2 ? u_col(n * dim + 1) : 0.0;
        auto term = [&](GO col, const Block<2>& b, double& t0, double& t1) {
          const LO lc = cols.local(col);
          const double ux = u_col(lc * dim) - ux_i, uy = dim == 2 ? u_col(lc * dim + 1) - uy_i : 0.0;
          t0 = b.v[0][0] * ux + b.v[0][1] * uy;
          t1 = b.v[1][0] * ux + b.v[1][1] * uy;
        };
        double f0 = 0, f1 = 0;
        if (rules.bond_row(n) && rules.rule.partners_are_family()) {
          // The family in global order: entry q mirrors entry count - 1 - q.
          const size_t q0 = rules.fam_off(n), q1 = rules.fam_off(n + 1);
          auto bond = [&](size_t q, double& t0, double& t1) {
            const GO col = rules.fam_nbr(q);
            const int st = rules.fam_st(q);
            double s = 1.0;
            if constexpr (Scaled) s = rules.fam_factor(q);
            const Block<2> b{{{-s * coef(st, 0), -s * coef(st, 1)}, {-s * coef(st, 1), -s * coef(st, 2)}}};
            term(col, b, t0, t1);
          };
          for_mirror_pairs(
              q1 - q0,
              [&](size_t k, size_t m) {
                double a0, a1, b0, b1;
                bond(q0 + k, a0, a1);
                bond(q0 + m, b0, b1);
                f0 += a0 + b0;
                f1 += a1 + b1;
              },
              [&](size_t k) {
                double a0, a1;
                bond(q0 + k, a0, a1);
                f0 += a0;
                f1 += a1;
              });
        } else if (!rules.bond_row(n)) {
          // Element rows: the 3 x 3 box, position p (absent ones zero); the middle
          // one is the node itself, whose difference term is zero and is left out.
          double t0[9] = {}, t1[9] = {};
          for_each_row_entry<Scaled>(rules, coef, Ke, n, [&](int, GO col, const Block<2>& b) {
            const GO di = rules.grid.ix(col) - rules.grid.ix(g), dj = rules.grid.iy(col) - rules.grid.iy(g);
            const int p = int(di + 1) + 3 * int(dj + 1);
            term(col, b, t0[p], t1[p]);
          });
          for_mirror_pairs(
              9,
              [&](size_t p, size_t m) {
                f0 += t0[p] + t0[m];
                f1 += t1[p] + t1[m];
              },
              [&](size_t) {});
        } else {
          // Complement bond rows (out-of-balance forces): in visiting order.
          for_each_row_entry<Scaled>(rules, coef, Ke, n, [&](int, GO col, const Block<2>& b) {
            double a0, a1;
            term(col, b, a0, a1);
            f0 += a0;
            f1 += a1;
          });
        }
        f(n * dim) = f0;
        if (dim == 2) f(n * dim + 1) = f1;
      });
}

template <bool Scaled>
DoubleDouble crossing_force(const MatrixFreeRows& op, bool pd_rows, const DeviceView<const double*>& u_col,
                            double cut, double reach, int comp) {
  CrossingFunctor<Scaled> functor{{}, RowRules(op.input), op.bond_blocks, op.input.element, op.columns, u_col,
                                 pd_rows, cut, comp};
  DoubleDouble out;
  const RowWindow w = rows_near_cut(op.input.grid, op.input.n0, op.input.n_owned, cut, reach);
  Kokkos::parallel_reduce("fempd::matrix_free::crossing_force", RangePolicy(w.first, w.last), functor, out);
  return out;
}

}  // namespace

void matrix_free_apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col,
                       const DeviceView<double*>& f) {
  if (op.input.state_based) return lps_matrix_free_apply(op.input, op.columns, u_col, f);
  if (scaled_rows(op.input)) apply_rows<true>(op, u_col, f);
  else apply_rows<false>(op, u_col, f);
}

DoubleDouble matrix_free_crossing_force(const MatrixFreeRows& op, bool pd_rows,
                                        const DeviceView<const double*>& u_col, double cut, double reach,
                                        int comp) {
  if (op.input.state_based) return lps_crossing_force(op.input, op.columns, pd_rows, u_col, cut, reach, comp);
  return scaled_rows(op.input) ? crossing_force<true>(op, pd_rows, u_col, cut, reach, comp)
                               : crossing_force<false>(op, pd_rows, u_col, cut, reach, comp);
}

}  // namespace fempd
