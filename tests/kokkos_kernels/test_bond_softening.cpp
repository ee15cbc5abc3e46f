// The softening bond's factors (kokkos_kernels/bond_softening.hpp; the law itself:
// test_softening_law.cpp). On a 3D grid half PD, for a linear branch and a bilinear
// one: the tangent rows applied to du equal the central difference of the secant forces
// K_s(u) u (what Newton needs of them, src/app/softening_step.cpp), with bonds on
// every branch; bonds with a FEM end keep their factor; a commit is irreversible.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "kokkos_kernels/bond_softening.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "hand_lists.hpp"
#include "rows_3d_support.hpp"

namespace fempd::test3d {
namespace {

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

// The half-PD grid with its rows and stretch input, and a history of its bonds.
void make_fields(Fields& f, pd::BondHistory& history) {
  Problem3D& p = f.p;
  p.in.families.factor = pd::bond_factors(p.grid, p.own.first, p.in.families, MaterialZones{}, 0.0, {}, true);
  history = pd::make_bond_history(p.in.families);
  f.rows = assemble_coupled_rows(p.in);
  f.ghosts = to_host_vector(f.rows.columns.ghosts);
  f.in.grid = p.grid;
  f.in.n0 = p.own.first;
  f.in.families = p.in.families;
  f.in.stencil = p.in.stencil;
  f.in.regions = p.in.regions;
  f.in.columns = f.rows.columns;
}

// The linearised stretch of bond (a, b) under u, by hand.
double hand_stretch(const GridDesc& g, GO a, GO b, const std::function<double(GO, int)>& u) {
  const double d[3] = {g.x(b) - g.x(a), g.y(b) - g.y(a), g.z(b) - g.z(a)};
  const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double s = 0;
  for (int c = 0; c < 3; ++c) s += d[c] * (u(b, c) - u(a, c));
  return s / r2;
}

// The tangent rows of `law` against the central difference of its secant forces.
void check_tangent_rows(const pd::SofteningLaw& law) {
  Fields f{make_problem(9, 7, 6, 2.0, true, left_half), {}, {}, {}};
  Problem3D& p = f.p;
  const GridDesc& g = p.grid;
  pd::BondHistory history;
  make_fields(f, history);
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
  set_u(f, u1);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Commit);

  // The branches at u2, by hand from the committed kappa.
  const auto kappa = to_host_vector(history.kappa);
  set_u(f, u2);
  const auto off = to_host_vector(p.in.families.offsets);
  const auto nbr = to_host_vector(p.in.families.neighbor);
  // elastic, softening further (before the kink), unloading from damage, broken, softening past the kink
  long long branch[5] = {0, 0, 0, 0, 0};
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
      branch[k >= law.s_final                ? 3
             : s > kappa[q] && s > law.s_peak ? (s < law.s_kink ? 1 : law.bilinear() ? 4 : 1)
             : kappa[q] > law.s_peak          ? 2
                                              : 0]++;
    }
  for (int b = 0; b < (law.bilinear() ? 5 : 4); ++b)
    EXPECT_GT(sum_over_ranks(branch[b], MPI_COMM_WORLD), 10)
        << "branch " << b << ": " << branch[0] << " " << branch[1] << " " << branch[2] << " " << branch[3] << " "
        << branch[4];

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

// The PD region grew (fracture.grow_pd with softening bonds): node 0 was PD and keeps
// its bonds' largest stretches and base factors; node 1 was PD too, with no bonds
// stretched; node 2 is new to the region: its bonds start unstretched, their built
// factors their base. The new families' factors are those carry_bond_factors left.
TEST(BondSoftening, AGrownRegionCarriesTheHistoryOfItsOldBonds) {
  const auto list = testkit::hand_list;
  const pd::NeighborList from = list({0, 2, 3, 3}, {5, 6, 7}, {0.25, 0.1, 1.0});
  pd::BondHistory old;
  old.kappa = to_device("test::kappa", std::vector<double>{1e-3, 2e-3, 0.0});
  old.base = to_device("test::base", std::vector<double>{1.0, 0.2, 1.0});
  pd::NeighborList to = list({0, 2, 3, 5}, {5, 6, 7, 8, 1}, {0.25, 0.1, 1.0, 0.9, 1.0});
  const pd::BondHistory h = pd::carry_bond_history(from, old, to);
  EXPECT_EQ(to_host_vector(h.kappa), (std::vector<double>{1e-3, 2e-3, 0.0, 0.0, 0.0}));
  EXPECT_EQ(to_host_vector(h.base), (std::vector<double>{1.0, 0.2, 1.0, 0.9, 1.0}));
}

// Where the bonds stand against their loading surface, max(kappa, s_peak), after a
// commit at u1, by brute force over the families: the bonds at or past it (and past
// the peak) at u2, and how far along du the first of the others reaches it.
TEST(BondSoftening, LoadingReachIsTheFirstBondToReachItsSurfaceAlongADirection) {
  const pd::SofteningLaw law{3e-4, 1.2e-3};
  Fields f{make_problem(9, 7, 6, 2.0, true, left_half), {}, {}, {}};
  Problem3D& p = f.p;
  const GridDesc& g = p.grid;
  pd::BondHistory history;
  make_fields(f, history);
  auto u1 = [&](GO n, int c) { return 1e-3 * (c == 0 ? g.x(n) + 0.3 * std::sin(7 * g.y(n)) : 0.4 * g.y(n) * g.z(n)); };
  auto u2 = [&](GO n, int c) { return 0.9 * u1(n, c) + 1e-4 * std::cos(2.0 * double(n) + double(c)); };
  auto du = [&](GO n, int c) { return 1e-3 * std::sin(1.0 + 3.0 * double(n) + double(c)); };
  set_u(f, u1);
  pd::set_softening_factors(f.in, law, history, pd::SofteningFactor::Commit);
  const auto kappa = to_host_vector(history.kappa);
  const auto off = to_host_vector(p.in.families.offsets);
  const auto nbr = to_host_vector(p.in.families.neighbor);
  const double overshoot = 1e-6;
  const auto du_col = [&] {
    Fields d = f;
    set_u(d, du);
    return d.in.u_col;
  }();
  const auto by_hand = [&](const std::function<double(GO, int)>& u) {
    pd::LoadingReach h{0, std::numeric_limits<double>::infinity()};
    for (GO n = 0; n < p.own.count; ++n)
      for (size_t q = off[size_t(n)]; q < off[size_t(n) + 1]; ++q) {
        const GO a = p.own.first + n, b = nbr[q];
        if (!p.region[size_t(b)] || kappa[q] >= law.s_final) continue;
        const double s = hand_stretch(g, a, b, u), sv = hand_stretch(g, a, b, du);
        if (s >= kappa[q] && s > law.s_peak) ++h.loading;
        if (sv > 0) h.reach = std::min(h.reach, ((1 + overshoot) * std::max(kappa[q], law.s_peak) - s) / sv);
      }
    return h;
  };
  // At u2 some bonds are past their surface (a reach <= 0: the first is there already).
  const pd::LoadingReach at_u2 = by_hand(u2);
  set_u(f, u2);
  const pd::LoadingReach along = pd::loading_reach(f.in, du_col, law, history, overshoot);
  EXPECT_EQ(along.loading, at_u2.loading);
  EXPECT_NEAR(along.reach, at_u2.reach, 1e-9 * std::fabs(at_u2.reach));
  EXPECT_LE(along.reach, 0.0);
  const long long all = sum_over_ranks(at_u2.loading, MPI_COMM_WORLD);
  EXPECT_GT(all, 10);  // the field has bonds on both sides of their surface
  EXPECT_GT(sum_over_ranks((long long)kappa.size(), MPI_COMM_WORLD), 2 * all);
  // Without a direction: the count alone.
  const pd::LoadingReach count = pd::loading_reach(f.in, {}, law, history, overshoot);
  EXPECT_EQ(count.loading, at_u2.loading);
  EXPECT_EQ(count.reach, std::numeric_limits<double>::infinity());
  // At half of u1 every bond is inside its surface: none loads, and the reach along du
  // is positive, the first bond there just past its surface.
  auto half = [&](GO n, int c) { return 0.5 * u1(n, c); };
  const pd::LoadingReach inside = by_hand(half);
  set_u(f, half);
  const pd::LoadingReach in_kernel = pd::loading_reach(f.in, du_col, law, history, overshoot);
  EXPECT_EQ(in_kernel.loading, 0);
  EXPECT_EQ(inside.loading, 0);
  EXPECT_GT(in_kernel.reach, 0.0);
  EXPECT_NEAR(in_kernel.reach, inside.reach, 1e-9 * inside.reach);
}

TEST(BondSoftening, TangentRowsAreTheDerivativeOfTheSecantForces) { check_tangent_rows(pd::SofteningLaw{3e-4, 1.2e-3}); }

// The same with a kink: bonds soften on both segments at u2.
TEST(BondSoftening, BilinearTangentRowsAreTheDerivativeOfTheSecantForces) {
  pd::SofteningLaw law{3e-4, 1.4e-3};
  law.s_kink = 6e-4;
  law.f_kink = 1e-4;
  check_tangent_rows(law);
}

}  // namespace
}  // namespace fempd::test3d
