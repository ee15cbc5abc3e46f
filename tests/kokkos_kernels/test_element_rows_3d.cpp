// 3D element rows (the 8-node hexahedron) in the one row traversal
// (coupled_rows_detail.hpp, issue #12 item 6), alone and coupled to 3D PD rows: each
// rank's CSR rows against a dense matrix assembled here from the definitions (the
// coupling rule and its complement, kokkos_kernels/coupling_rule.hpp), the patch
// tests (linear fields: no force inside the grid; quadratic fields: Navier's force
// in every interior row, FEM and PD, with moment-matched weights), the balance of
// K + K_c, and the out-of-balance e_r of a cubic field as the grid is refined.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "kokkos_kernels/fem_elements.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "rows_3d_support.hpp"

using namespace fempd;
using test3d::make_problem;
using test3d::Problem3D;

namespace {

// The PD box of node indices [lo, hi] in every axis.
test3d::RegionOf pd_box(GO lo, GO hi) {
  return [lo, hi](GO i, GO j, GO k) { return i >= lo && i <= hi && j >= lo && j <= hi && k >= lo && k <= hi; };
}

bool no_pd(GO, GO, GO) { return false; }

// Sums over every rank's rows of f and |f| per component.
void global_sums(const std::vector<double>& f, double sum[3], double sum_abs[3]) {
  double local[6] = {};
  for (size_t r = 0; r < f.size(); ++r) {
    local[r % 3] += f[r];
    local[3 + r % 3] += std::fabs(f[r]);
  }
  double all[6];
  MPI_Allreduce(local, all, 6, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  for (int c = 0; c < 3; ++c) sum[c] = all[c], sum_abs[c] = all[3 + c];
}

// The seed's e_r of an imposed field, per component: sum f / (0.5 sum |f|), f = K u.
std::array<double, 3> out_of_balance(const std::vector<double>& f) {
  double sum[3], sum_abs[3];
  global_sums(f, sum, sum_abs);
  return {sum[0] / (0.5 * sum_abs[0]), sum[1] / (0.5 * sum_abs[1]), sum[2] / (0.5 * sum_abs[2])};
}

double largest_of(const std::array<double, 3>& e) {
  return std::max({std::fabs(e[0]), std::fabs(e[1]), std::fabs(e[2])});
}

bool farther_than(const GridDesc& g, GO n, GO R) {
  return g.ix(n) >= R && g.ix(n) < g.nx - R && g.iy(n) >= R && g.iy(n) < g.ny - R && g.iz(n) >= R &&
         g.iz(n) < g.nz - R;
}

}  // namespace

// Every entry of the rank's rows equals the definition's, and no entry is missing:
// FEM only, coupled (HHB and moment weights), and the complement.
TEST(ElementRows3D, CsrRowsMatchTheDenseDefinition) {
  struct Case {
    test3d::RegionOf region;
    bool moment;
    CouplingRule rule;
    const char* name;
  };
  const Case cases[] = {{no_pd, false, kCoupledRule, "FEM only"},
                        {pd_box(2, 4), false, kCoupledRule, "coupled, HHB"},
                        {pd_box(2, 4), true, kCoupledRule, "coupled, moment"},
                        {pd_box(2, 4), false, kComplementRule, "complement"}};
  for (const Case& c : cases) {
    const Problem3D p = make_problem(7, 6, 5, 2.0, c.moment, c.region, c.rule);
    double scale = 0;
    const auto want = test3d::dense_rows(p, scale);
    const auto got = test3d::rows_by_global_dof(p, assemble_coupled_rows(p.in));
    if (p.own.count > 0) {
      EXPECT_GT(scale, 0.0) << c.name;
    }
    EXPECT_LT(test3d::largest_difference(got, want), 1e-13 * scale) << c.name;
  }
}

// The linear patch test: K u = 0 in every row farther than a horizon from the
// boundary, FEM only, PD only and coupled, and the coupled block in balance
// (e_r at round-off).
TEST(ElementRows3D, LinearFieldsLeaveNoForceInsideTheGrid) {
  const double A[3][3] = {{0.3, -0.2, 0.5}, {0.1, 0.4, -0.6}, {-0.7, 0.2, 0.25}};
  for (const auto& [region, name] : {std::pair{test3d::RegionOf(no_pd), "FEM only"},
                                     std::pair{test3d::RegionOf(test3d::all_pd), "PD only"},
                                     std::pair{pd_box(3, 5), "coupled"}}) {
    const Problem3D p = make_problem(9, 9, 9, 2.0, true, region);
    const GridDesc& g = p.grid;
    auto u = [&](GO n, int a) { return A[a][0] * g.x(n) + A[a][1] * g.y(n) + A[a][2] * g.z(n) + 0.1 * a; };
    std::vector<double> terms;
    const auto f = test3d::apply_rows(p, assemble_coupled_rows(p.in), u, &terms);
    const GO R = pd::stencil_radius(p.m);
    for (size_t r = 0; r < f.size(); ++r)
      if (farther_than(g, p.own.first + GO(r / 3), R)) {
        ASSERT_LT(std::fabs(f[r]), 1e-13 * terms[r]) << name << ", row " << p.own.first * 3 + GO(r);
      }
    EXPECT_LT(largest_of(out_of_balance(f)), 1e-13) << name;
  }
}

// The quadratic patch test with moment-matched weights: every interior row, FEM or
// PD, gives -V times Navier's force (the hexahedron on a uniform grid is exact on
// quadratics; so are the weights, tests/kokkos_kernels/test_families_3d.cpp), and the
// coupled block is in balance. PA-HHB's PD rows miss it, and so does its balance.
TEST(ElementRows3D, QuadraticFieldsBalanceWithMomentWeights) {
  const test3d::QuadraticField u;  // rows_3d_support.hpp
  for (const bool moment : {true, false}) {
    const Problem3D p = make_problem(11, 11, 11, 2.0, moment, pd_box(3, 7));
    const GridDesc& g = p.grid;
    const auto navier = u.navier(0.4 * p.E, 0.4 * p.E);  // nu = 1/4: lambda = mu = 2 E / 5
    const double V = p.in.node_volume;
    const double scale = V * std::sqrt(navier[0] * navier[0] + navier[1] * navier[1] + navier[2] * navier[2]);
    const auto f = test3d::apply_rows(p, assemble_coupled_rows(p.in), [&](GO n, int a) { return u(g, n, a); });
    const GO R = pd::stencil_radius(p.m);
    double worst_fem = 0, worst_pd = 0;
    for (size_t r = 0; r < f.size(); ++r) {
      const GO n = p.own.first + GO(r / 3);
      if (!farther_than(g, n, R)) continue;
      double& worst = p.region[size_t(n)] ? worst_pd : worst_fem;
      worst = std::max(worst, std::fabs(f[r] + V * navier[r % 3]) / scale);
    }
    const double e_r = largest_of(out_of_balance(f));
    EXPECT_LT(worst_fem, 1e-12) << "the hexahedron rows";
    if (moment) {
      EXPECT_LT(worst_pd, 1e-12);
      EXPECT_LT(e_r, 1e-12);
    } else {
      EXPECT_GT(e_r, 1e-4) << "PA-HHB should leave the coupled block out of balance";
    }
  }
}

// K + K_c acts with every bond and element on all its nodes, so its column sums
// vanish: 1^T K u = -1^T K_c u for any u (the out-of-balance force o = -K_c u sums
// to the imbalance; coupled_csr.hpp).
TEST(ElementRows3D, TheComplementCarriesTheImbalance) {
  auto u = [](GO n, int a) { return std::sin(0.37 * double(n) + a) + 0.01 * double(n % 7); };
  for (const bool moment : {false, true}) {
    const Problem3D p = make_problem(8, 7, 9, 2.0, moment, pd_box(2, 5));
    const Problem3D pc = make_problem(8, 7, 9, 2.0, moment, pd_box(2, 5), kComplementRule);
    const auto f = test3d::apply_rows(p, assemble_coupled_rows(p.in), u);
    const auto fc = test3d::apply_rows(pc, assemble_coupled_rows(pc.in), u);
    double sum[3], sum_abs[3], sum_c[3], sum_abs_c[3];
    global_sums(f, sum, sum_abs);
    global_sums(fc, sum_c, sum_abs_c);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(std::fabs(sum[c]), 1e-6 * sum_abs[c]) << "a random field is out of balance, component " << c;
      EXPECT_LT(std::fabs(sum[c] + sum_c[c]), 1e-13 * (sum_abs[c] + sum_abs_c[c])) << "component " << c;
    }
  }
}

// The out-of-balance of a quartic field on a coupled cube (side 2, PD cube of side 1
// in its middle, m = 2) at three spacings. With moment-matched weights the rows are
// exact on quadratics, and what is left at the interface is of order dx^2 times the
// third derivatives; a cubic's are constant and cancel over the closed interface
// (measured: e_r at round-off), so the field is quartic. e_r then falls as dx^2
// (measured 6.7x and 5.3x per halving: 1.46e-2, 2.18e-3, 4.10e-4), 3D's analogue of
// the seed's Table 4 and docs/balance.md's 2D study. PA-HHB's lattice error on the
// second derivatives does not shrink with dx (4.22e-2, 1.63e-2, 1.03e-2).
TEST(ElementRows3D, OutOfBalanceFallsAsDxSquaredWithMomentWeights) {
  auto u = [](const GridDesc& g, GO n, int a) {
    const double x = g.x(n), y = g.y(n), z = g.z(n);
    if (a == 0) return x * x * x * x + 0.5 * x * x * y * y - 0.3 * y * z * z + 0.2 * x * y * z + 0.4 * x * x;
    if (a == 1) return y * y * y * x - 0.6 * x * x * z * z + 0.3 * y * z * z + 0.1 * x * y;
    return z * z * z * z + 0.7 * x * x * y * z - 0.2 * x * y * z + 0.5 * y * y;
  };
  std::map<bool, std::vector<double>> e_r;
  for (const bool moment : {false, true})
    for (const GO n : {9, 17, 33}) {
      const double dx = 2.0 / double(n - 1);
      const Problem3D p = make_problem(n, n, n, 2.0, moment, pd_box((n - 1) / 4, 3 * (n - 1) / 4), kCoupledRule, dx);
      const GridDesc& g = p.grid;
      const auto f = test3d::apply_rows(p, assemble_coupled_rows(p.in), [&](GO node, int a) { return u(g, node, a); });
      e_r[moment].push_back(largest_of(out_of_balance(f)));
    }
  const auto& hhb = e_r[false];
  const auto& balanced = e_r[true];
  EXPECT_GT(balanced[0] / balanced[1], 3.0);
  EXPECT_GT(balanced[1] / balanced[2], 3.0);
  EXPECT_LT(hhb[1] / hhb[2], 2.0) << "PA-HHB's e_r should level off";
  EXPECT_GT(hhb[2], 10.0 * balanced[2]);
}

// The matrix-free operator (matrix_free.cpp) through the same traversal: f = K u
// equals the CSR rows' product, coupled and complement, and the force across a
// plane x = cut equals the one summed from the CSR entries.
TEST(ElementRows3D, MatrixFreeRowsEqualTheCsrRows) {
  auto u = [](GO n, int a) { return std::cos(0.29 * double(n) - a) + 0.02 * double(n % 5); };
  for (const CouplingRule rule : {kCoupledRule, kComplementRule}) {
    const Problem3D p = make_problem(8, 7, 9, 2.0, true, pd_box(2, 5), rule);
    const GridDesc& g = p.grid;
    const CoupledRows rows = assemble_coupled_rows(p.in);
    std::vector<double> terms;
    const auto want = test3d::apply_rows(p, rows, u, &terms);
    const MatrixFreeRows op = make_matrix_free_rows(p.in);
    const auto ghosts = to_host_vector(op.columns.ghosts);
    ASSERT_EQ(ghosts, to_host_vector(rows.columns.ghosts));
    std::vector<double> u_col(size_t(op.columns.num_columns() * 3));
    for (LO lc = 0; lc < op.columns.num_columns(); ++lc)
      for (int a = 0; a < 3; ++a) u_col[size_t(lc * 3 + a)] = u(test3d::column_node(p, ghosts, lc), a);
    const auto u_dev = to_device("u_col", u_col);
    DeviceView<double*> f("f", size_t(p.own.count * 3));
    matrix_free_apply(op, u_dev, f);
    const auto got = to_host_vector(f);
    double worst = 0;  // relative to the row's largest term: measured 3e-15
    for (size_t r = 0; r < got.size(); ++r)
      if (terms[r] > 0) worst = std::max(worst, std::fabs(got[r] - want[r]) / terms[r]);
    EXPECT_LT(worst, 1e-13) << "complement " << rule.complement();
    // The force the nodes right of the cut exert on PD rows left of it, and back.
    const double cut = g.x0 + 3.5 * g.dx;
    const auto row_ptr = to_host_vector(rows.csr.row_ptr);
    const auto col = to_host_vector(rows.csr.col);
    const auto val = to_host_vector(rows.csr.val);
    for (const bool pd_rows : {true, false})
      for (int comp = 0; comp < 3; ++comp) {
        double want_cross = 0, scale = 0;
        for (GO n = 0; n < p.own.count; ++n) {
          const GO gn = p.own.first + n;
          if (bool(p.region[size_t(gn)]) != pd_rows) continue;
          const bool right = g.x(gn) > cut;
          const size_t r = size_t(n * 3 + comp);
          for (size_t q = row_ptr[r]; q < row_ptr[r + 1]; ++q) {
            const GO cn = test3d::column_node(p, ghosts, col[q] / 3);
            if ((g.x(cn) > cut) == right) continue;
            const int c = col[q] % 3;
            const double t = -(right ? 1.0 : -1.0) * val[q] * (u(gn, c) - u(cn, c));
            want_cross += t;
            scale += std::fabs(t);
          }
        }
        const double got_cross = matrix_free_crossing_force(op, pd_rows, u_dev, cut, 3 * g.dx, comp).value();
        // Measured below 5e-17 scale.
        EXPECT_NEAR(got_cross, want_cross, 1e-13 * scale + 1e-300) << "pd rows " << pd_rows << ", component " << comp;
      }
  }
}
