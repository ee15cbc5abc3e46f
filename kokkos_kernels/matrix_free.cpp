#include "matrix_free.hpp"

#include "coupled_rows_detail.hpp"
#include "equilibrium_kernels.hpp"
#include "mirror_pairs.hpp"
#include "model_rows.hpp"

#include <stdexcept>

namespace fempd {

using namespace detail;

MatrixFreeRows make_matrix_free_rows(const CoupledRowsInput& in) {
  check_3d_rows(in);
  return pd::with_force_model(in.force_model,
                              [&](auto model) { return ModelRows<decltype(model)>::matrix_free(in); });
}

namespace detail {

MatrixFreeRows ModelRows<pd::BondBased>::matrix_free(const CoupledRowsInput& in) {
  MatrixFreeRows op;
  op.input = in;
  op.columns = mark_columns(in, DeviceView<size_t*>());
  op.bond_blocks = bond_block_table(in);
  return op;
}

}  // namespace detail

namespace {

// BD: the rows' block size (kBlockDim).
template <bool Scaled, int BD>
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
    for_each_row_entry<Scaled, BD>(rules, coef, Ke, n, [&](int, GO col, const Block<BD>& blk) {
      if ((grid.x(col) > cut) == right) return;
      const LO lc = cols.local(col);
      double f = 0;
      for (int c = 0; c < dim; ++c) f += blk.v[comp][c] * (u(n * dim + c) - u(lc * dim + c));
      acc.add(-side * f);  // the force col exerts on g, tension positive
    });
  }
};


// t = b (u_j - u_i), u_j at local column lc; components past dim are 0. Forced
// inline: as a lambda GCC left it out of line in some builds, and the 2D apply took
// 5 % more instructions (callgrind, inputs/plate2d_patch.yaml at spacing 0.1).
template <int BD>
KOKKOS_FORCEINLINE_FUNCTION void difference_term(const Block<BD>& b, const DeviceView<const double*>& u_col, LO lc,
                                                 int dim, const double* u_i, double* t) {
  double d[BD];
  d[0] = u_col(lc * dim) - u_i[0];
  for (int c = 1; c < BD; ++c) d[c] = c < dim ? u_col(lc * dim + c) - u_i[c] : 0.0;
  for (int a = 0; a < BD; ++a) {
    double s = b.v[a][0] * d[0];
    for (int c = 1; c < BD; ++c) s += b.v[a][c] * d[c];
    t[a] = s;
  }
}

template <bool Scaled, int BD>
void apply_rows(const MatrixFreeRows& op, const DeviceView<const double*>& u_col, const DeviceView<double*>& f) {
  const RowRules rules(op.input);
  const auto coef = op.bond_blocks;
  const fem::ElementMatrix Ke = op.input.element;
  const ColumnLayout cols = op.columns;
  const int dim = op.input.grid.dim;
  constexpr int kBox = BD == 3 ? 27 : 9;  // an element row's box (for_each_box_node)
  Kokkos::parallel_for(
      "fempd::matrix_free::apply", RangePolicy(0, op.input.n_owned), KOKKOS_LAMBDA(const GO n) {
        // Difference form, as ordered_apply: f_i = sum_j K_ij (u_j - u_i), and as
        // there in mirror pairs of columns (mirror_pairs.hpp). Components past dim
        // (a 1D row's y) are 0.
        const GO g = rules.n0 + n;
        double u_i[BD];
        u_i[0] = u_col(n * dim);
        for (int c = 1; c < BD; ++c) u_i[c] = c < dim ? u_col(n * dim + c) : 0.0;
        auto term = [&](GO col, const Block<BD>& b, double* t) { difference_term(b, u_col, cols.local(col), dim, u_i, t); };
        double out[BD] = {};
        if (rules.bond_row(n) && rules.rule.partners_are_family()) {
          // The family in global order: entry q mirrors entry count - 1 - q.
          const size_t q0 = rules.fam_off(n), q1 = rules.fam_off(n + 1);
          auto bond = [&](size_t q, double* t) {
            double s = 1.0;
            if constexpr (Scaled) s = rules.fam_factor(q);
            term(rules.fam_nbr(q), bond_block_of<BD>(coef, rules.fam_st(q), -s), t);
          };
          for_mirror_pairs(
              q1 - q0,
              [&](size_t k, size_t m) {
                double a[BD], b[BD];
                bond(q0 + k, a);
                bond(q0 + m, b);
                for (int c = 0; c < BD; ++c) out[c] += a[c] + b[c];
              },
              [&](size_t k) {
                double a[BD];
                bond(q0 + k, a);
                for (int c = 0; c < BD; ++c) out[c] += a[c];
              });
        } else if (!rules.bond_row(n)) {
          // Element rows: the box, position p (absent ones zero); the middle one is
          // the node itself, whose difference term is zero and is left out.
          double t[kBox][BD] = {};
          const GridDesc& grid = rules.grid;
          for_each_row_entry<Scaled, BD>(rules, coef, Ke, n, [&](int, GO col, const Block<BD>& b) {
            const GO di = grid.ix(col) - grid.ix(g), dj = grid.iy(col) - grid.iy(g);
            int p = int(di + 1) + 3 * int(dj + 1);
            if constexpr (BD == 3) p += 9 * int(grid.iz(col) - grid.iz(g) + 1);
            term(col, b, t[p]);
          });
          for_mirror_pairs(
              kBox,
              [&](size_t p, size_t m) {
                for (int c = 0; c < BD; ++c) out[c] += t[p][c] + t[m][c];
              },
              [&](size_t) {});
        } else {
          // Complement bond rows (out-of-balance forces): in visiting order.
          for_each_row_entry<Scaled, BD>(rules, coef, Ke, n, [&](int, GO col, const Block<BD>& b) {
            double a[BD];
            term(col, b, a);
            for (int c = 0; c < BD; ++c) out[c] += a[c];
          });
        }
        for (int c = 0; c < dim; ++c) f(n * dim + c) = out[c];
      });
}

template <bool Scaled, int BD>
DoubleDouble crossing_force(const MatrixFreeRows& op, bool pd_rows, const DeviceView<const double*>& u_col,
                            double cut, double reach, int comp) {
  CrossingFunctor<Scaled, BD> functor{{}, RowRules(op.input), op.bond_blocks, op.input.element, op.columns, u_col,
                                     pd_rows, cut, comp};
  DoubleDouble out;
  const RowWindow w = rows_near_cut(op.input.grid, op.input.n0, op.input.n_owned, cut, reach);
  Kokkos::parallel_reduce("fempd::matrix_free::crossing_force", RangePolicy(w.first, w.last), functor, out);
  return out;
}

}  // namespace

namespace detail {

void ModelRows<pd::BondBased>::apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col,
                                     const DeviceView<double*>& f) {
  const bool scaled = scaled_rows(op.input), three = op.input.grid.dim == 3;
  if (three) scaled ? apply_rows<true, 3>(op, u_col, f) : apply_rows<false, 3>(op, u_col, f);
  else scaled ? apply_rows<true, 2>(op, u_col, f) : apply_rows<false, 2>(op, u_col, f);
}

DoubleDouble ModelRows<pd::BondBased>::crossing(const MatrixFreeRows& op, bool pd_rows,
                                                const DeviceView<const double*>& u_col, double cut, double reach,
                                                int comp) {
  const bool scaled = scaled_rows(op.input);
  if (op.input.grid.dim == 3)
    return scaled ? crossing_force<true, 3>(op, pd_rows, u_col, cut, reach, comp)
                  : crossing_force<false, 3>(op, pd_rows, u_col, cut, reach, comp);
  return scaled ? crossing_force<true, 2>(op, pd_rows, u_col, cut, reach, comp)
                : crossing_force<false, 2>(op, pd_rows, u_col, cut, reach, comp);
}

}  // namespace detail

void matrix_free_apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col,
                       const DeviceView<double*>& f) {
  pd::with_force_model(op.input.force_model,
                       [&](auto model) { ModelRows<decltype(model)>::apply(op, u_col, f); });
}

DoubleDouble matrix_free_crossing_force(const MatrixFreeRows& op, bool pd_rows,
                                        const DeviceView<const double*>& u_col, double cut, double reach,
                                        int comp) {
  return pd::with_force_model(op.input.force_model, [&](auto model) {
    return ModelRows<decltype(model)>::crossing(op, pd_rows, u_col, cut, reach, comp);
  });
}

}  // namespace fempd
