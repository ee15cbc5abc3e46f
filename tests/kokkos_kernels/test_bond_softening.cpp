// The softening bond (kokkos_kernels/bond_softening.hpp). The law against its
// definition: continuous, its tangent the derivative of its force, its work of
// separation the brittle bond's 1/2 s0^2. The factors on a 3D grid half PD: the
// tangent rows applied to du equal the central difference of the secant forces
// K_s(u) u (what Newton needs of them, src/app/softening_step.cpp), with bonds on
// every branch; bonds with a FEM end keep their factor; a commit is irreversible.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kokkos_kernels/bond_softening.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/kernel_error.hpp"
#include "rows_3d_support.hpp"

namespace fempd::test3d {
namespace {

TEST(BondSoftening, LawIsContinuousItsTangentIsTheDerivativeAndItsWorkIsTheBrittleBonds) {
  const double s0 = 1.0e-3;
  const pd::SofteningLaw law = pd::softening_law(s0, 2.5e-4);
  EXPECT_DOUBLE_EQ(law.s_final, 4.0e-3);  // s0^2 / s_peak
  // The force on first loading (kappa = s) by its definition: c s up to s_peak, then a
  // line to 0 at s_final.
  auto by_hand = [&](double s) {
    return s <= law.s_peak ? s : s < law.s_final ? law.s_peak * (law.s_final - s) / (law.s_final - law.s_peak) : 0.0;
  };
  for (double s : {-1e-3, 0.0, 1e-4, 2.5e-4, 1e-3, 3.9e-3, 4e-3, 5e-3})
    EXPECT_NEAR(law.force(s, s), by_hand(s), 1e-18) << "s = " << s;
  // Tangent = derivative: on the loading branch (kappa below s), and unloading from
  // kappa = 2e-3 (secant to the origin), by central differences away from the kinks.
  const double h = 1e-9;
  for (double s : {1e-4, 5e-4, 2e-3, 3.5e-3}) {
    const double fd = (law.force(s + h, s + h) - law.force(s - h, s - h)) / (2 * h);
    EXPECT_NEAR(law.tangent(s, s - 2 * h), fd, 1e-6) << "loading at s = " << s;
  }
  for (double s : {-1e-3, 5e-4, 1.5e-3}) {
    const double fd = (law.force(s + h, 2e-3) - law.force(s - h, 2e-3)) / (2 * h);
    EXPECT_NEAR(law.tangent(s, 2e-3), fd, 1e-6) << "unloading at s = " << s;
    EXPECT_NEAR(law.secant(2e-3), fd, 1e-6);
  }
  EXPECT_LT(law.tangent(1e-3, 0.0), 0.0);  // softening
  EXPECT_EQ(law.tangent(5e-3, 0.0), 0.0);  // broken
  // Work of separation: the trapezoid rule is exact on a piecewise-linear force whose
  // kinks (s_peak, s_final) are nodes of the partition.
  const int n = 16000;  // s_final / n = 2.5e-7: s_peak is node 1000
  double work = 0;
  for (int k = 0; k < n; ++k) {
    const double a = law.s_final * k / n, b = law.s_final * (k + 1) / n;
    work += 0.5 * (law.force(a, a) + law.force(b, b)) * (b - a);
  }
  EXPECT_NEAR(work, 0.5 * s0 * s0, 1e-12 * s0 * s0);
  EXPECT_THROW(pd::softening_law(s0, s0), KernelError);
  EXPECT_THROW(pd::softening_law(s0, 0.0), KernelError);
}

// x < 0 PD, the rest FEM: bonds with a FEM end exist on the PD side's edge.
bool left_half(GO i, GO, GO) { return i < 5; }

struct Fields {
  Problem3D p;
  CoupledRows rows;
  pd::StretchInput in;
  std::vector<GO> ghosts;
};

// The stretch input for the column-layout displacement of u(n, c).
void set_u(Fields& f, const std::function<double(GO, int)>& u) {
  const LO n_cols = LO(f.p.own.count) + LO(f.ghosts.size());
  std::vector<double> u_col(size_t(n_cols) * 3);
  for (LO lc = 0; lc < n_cols; ++lc)
    for (int c = 0; c < 3; ++c) u_col[size_t(lc) * 3 + size_t(c)] = u(column_node(f.p, f.ghosts, lc), c);
  f.in.u_col = to_device("test::u_col", u_col);
}

TEST(BondSoftening, TangentRowsAreTheDerivativeOfTheSecantForces) {
  Fields f{make_problem(9, 7, 6, 2.0, true, left_half), {}, {}, {}};
  Problem3D& p = f.p;
  const GridDesc& g = p.grid;
  p.in.families.factor = pd::bond_factors(g, p.own.first, p.in.families, MaterialZones{}, 0.0, {}, true);
  const pd::BondHistory history = pd::make_bond_history(p.in.families);
  f.rows = assemble_coupled_rows(p.in);
  f.ghosts = to_host_vector(f.rows.columns.ghosts);
  f.in.grid = g;
  f.in.n0 = p.own.first;
  f.in.families = p.in.families;
  f.in.stencil = p.in.stencil;
  f.in.regions = p.in.regions;
  f.in.columns = f.rows.columns;
  // Two fields with stretches of order 1e-3 that vary from bond to bond: the first
  // sets kappa (a commit), the second is where the tangent is taken, so that some
  // bonds unload from kappa, some soften further, some are broken, some elastic.
  auto u1 = [&](GO n, int c) {
    const double x = g.x(n), y = g.y(n), z = g.z(n);
    return 1e-3 * (c == 0 ? x + 0.3 * std::sin(7 * y) : c == 1 ? 0.5 * y * std::cos(5 * x) : 0.2 * z + 0.1 * x * y);
  };
  auto u2 = [&](GO n, int c) {
    const double x = g.x(n), y = g.y(n), z = g.z(n);
    return 1e-3 * (c == 0 ? 0.8 * x + 0.4 * std::cos(6 * z) : c == 1 ? 0.9 * y + 0.3 * std::sin(4 * x)
                                                                : 0.5 * z * std::cos(3 * y));
  };
  auto du = [&](GO n, int c) {
    return 1e-3 * std::sin(1.0 + 3.0 * double(n) + double(c));
  };
  const pd::SofteningLaw law{3e-4, 1.2e-3};
  set_u(f, u1);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Commit);

  // The branches at u2, by hand from the committed kappa.
  const auto kappa = to_host_vector(history.kappa);
  set_u(f, u2);
  const auto off = to_host_vector(p.in.families.offsets);
  const auto nbr = to_host_vector(p.in.families.neighbor);
  long long branch[4] = {0, 0, 0, 0};  // elastic, softening further, unloading from damage, broken
  std::vector<bool> fem_end(nbr.size(), false);
  for (GO n = 0; n < p.own.count; ++n)
    for (size_t q = off[size_t(n)]; q < off[size_t(n) + 1]; ++q) {
      const GO a = p.own.first + n, b = nbr[q];
      fem_end[q] = !p.region[size_t(b)];
      if (fem_end[q]) continue;
      const double d[3] = {g.x(b) - g.x(a), g.y(b) - g.y(a), g.z(b) - g.z(a)};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      double s = 0;
      for (int c = 0; c < 3; ++c) s += d[c] * (u2(b, c) - u2(a, c));
      s /= r2;
      const double k = std::max(kappa[q], s);
      branch[k >= law.s_final ? 3 : s > kappa[q] && s > law.s_peak ? 1 : kappa[q] > law.s_peak ? 2 : 0]++;
    }
  for (int b = 0; b < 4; ++b) EXPECT_GT(sum_over_ranks(branch[b], MPI_COMM_WORLD), 10) << "branch " << b << ": " << branch[0] << " " << branch[1] << " " << branch[2] << " " << branch[3];

  // f(v) = K_s(v) v; the tangent rows at u2 applied to du; the central difference.
  auto secant_force = [&](double t) {
    auto v = [&](GO n, int c) { return u2(n, c) + t * du(n, c); };
    set_u(f, v);
    pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Secant);
    fill_coupled_rows(p.in, f.rows, true);
    return apply_rows(p, f.rows, v);
  };
  const double h = 1e-6;
  const std::vector<double> plus = secant_force(h), minus = secant_force(-h);
  set_u(f, u2);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Tangent);
  // Bonds with a FEM end keep their factor (1) whatever their stretch.
  const auto factor = to_host_vector(p.in.families.factor);
  long long fem_bonds = 0;
  for (size_t q = 0; q < factor.size(); ++q)
    if (fem_end[q]) {
      ASSERT_EQ(factor[q], 1.0) << "bond " << q;
      ++fem_bonds;
    }
  EXPECT_GT(sum_over_ranks(fem_bonds, MPI_COMM_WORLD), 100);
  fill_coupled_rows(p.in, f.rows, true);
  const std::vector<double> tangent = apply_rows(p, f.rows, du);
  double scale = 0, error = 0;
  for (size_t r = 0; r < tangent.size(); ++r) {
    scale = std::max(scale, std::fabs(tangent[r]));
    error = std::max(error, std::fabs((plus[r] - minus[r]) / (2 * h) - tangent[r]));
  }
  scale = max_over_ranks(scale, MPI_COMM_WORLD);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(max_over_ranks(error, MPI_COMM_WORLD), 1e-6 * scale);

  // A commit at u2 raises kappa to the stretch where it is larger; a commit at half
  // of u2 then changes nothing, breaks nothing, and leaves the history's secant.
  set_u(f, u2);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Commit);
  const auto kappa2 = to_host_vector(history.kappa);
  for (size_t q = 0; q < kappa.size(); ++q) ASSERT_GE(kappa2[q], kappa[q]);
  set_u(f, [&](GO n, int c) { return 0.5 * u2(n, c); });
  const pd::SofteningCounts again = pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Commit);
  EXPECT_EQ(again.broken, 0);
  EXPECT_EQ(to_host_vector(history.kappa), kappa2);
  const auto committed = to_host_vector(p.in.families.factor);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::History);
  EXPECT_EQ(to_host_vector(p.in.families.factor), committed);
  for (size_t q = 0; q < committed.size(); ++q)
    if (!fem_end[q]) ASSERT_DOUBLE_EQ(committed[q], law.secant(kappa2[q])) << "bond " << q;
}

}  // namespace
}  // namespace fempd::test3d
