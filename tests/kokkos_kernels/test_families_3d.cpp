// 3D PD families (issue #12 item 6, the kernels' first part): the grid's 3D
// numbering, the stencil and neighbour lists against a brute-force search on each
// rank's owned range, the moment-matched weights against the sphere's integrals,
// and the bond-based force they give on quadratic fields against Navier's operator
// at nu = 1/4 (c = 12 E / (pi delta^4), kokkos_kernels/bond_law.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/kernel_error.hpp"
#include "kokkos_kernels/neighbor_list.hpp"

using namespace fempd;
using pd::PartialVolumeRule;

namespace {

const double kPi = 3.14159265358979323846;

GridDesc grid_3d(GO nx, GO ny, GO nz) {
  GridDesc g;
  g.dim = 3;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  g.dx = 0.1;
  g.x0 = -0.3;
  g.y0 = 0.7;
  g.z0 = 2.1;
  return g;
}

// beta from each radial rule's definition (docs/theory.md, "Partial volumes").
double expected_beta(PartialVolumeRule rule, double s, double m) {
  const double tol = 1e-9;
  switch (rule) {
    case PartialVolumeRule::FullArea: return s <= m + tol ? 1.0 : 0.0;
    case PartialVolumeRule::HHB: return s <= m - 0.5 + tol ? 1.0 : (s < m + 0.5 - tol ? m + 0.5 - s : 0.0);
    case PartialVolumeRule::PDLAMMPS: return s <= m - 0.5 + tol ? 1.0 : (s <= m + tol ? m + 0.5 - s : 0.0);
    case PartialVolumeRule::AnalyticArea: break;
  }
  return -1.0;
}

struct Case3 {
  double m;
  PartialVolumeRule rule;
};

class Families3D : public ::testing::TestWithParam<Case3> {};

}  // namespace

TEST(Grid3D, NumberingRoundTripsAndCountsCells) {
  const GridDesc g = grid_3d(5, 4, 3);
  EXPECT_EQ(g.num_nodes(), 60);
  EXPECT_EQ(g.num_cells(), 4 * 3 * 2);
  for (GO k = 0; k < 3; ++k)
    for (GO j = 0; j < 4; ++j)
      for (GO i = 0; i < 5; ++i) {
        const GO n = g.node(i, j, k);
        EXPECT_EQ(n, i + 5 * j + 20 * k);
        EXPECT_EQ(g.ix(n), i);
        EXPECT_EQ(g.iy(n), j);
        EXPECT_EQ(g.iz(n), k);
        EXPECT_DOUBLE_EQ(g.z(n), 2.1 + 0.1 * double(k));
      }
  EXPECT_EQ(g.offset(1, -1, 2), 1 - 5 + 40);
  EXPECT_FALSE(g.inside(0, 0, 3));
  EXPECT_TRUE(g.inside(4, 3, 2));
}

// Every node of the grid is PD but one in three (FEM rows get no family); the
// families of the owned nodes equal the brute-force search over all node pairs.
TEST_P(Families3D, NeighborListMatchesBruteForce) {
  const Case3 c = GetParam();
  const GridDesc grid = grid_3d(9, 8, 7);
  const BlockRange own = block_partition(grid.num_nodes(), mpi_rank(MPI_COMM_WORLD), mpi_size(MPI_COMM_WORLD));
  std::vector<std::uint8_t> flags(size_t(own.count));
  for (GO n = 0; n < own.count; ++n) flags[size_t(n)] = (own.first + n) % 3 != 1;
  const auto is_pd = to_device("is_pd", flags);
  const auto stencil = pd::make_stencil(3, c.m, c.rule);
  const pd::NeighborList list = pd::build_neighbor_list(grid, own.first, own.count, is_pd, stencil);
  const auto off = to_host_vector(list.offsets);
  const auto nbr = to_host_vector(list.neighbor);
  const auto which = to_host_vector(list.stencil);
  const auto st = to_host_vector(stencil);
  size_t checked = 0;
  for (GO n = 0; n < own.count; ++n) {
    const GO g = own.first + n;
    std::set<GO> expected;
    if (flags[size_t(n)])
      for (GO k = 0; k < grid.num_nodes(); ++k) {
        if (k == g) continue;
        const double a = (grid.x(k) - grid.x(g)) / grid.dx, b = (grid.y(k) - grid.y(g)) / grid.dx,
                     z = (grid.z(k) - grid.z(g)) / grid.dx;
        if (expected_beta(c.rule, std::sqrt(a * a + b * b + z * z), c.m) > 0) expected.insert(k);
      }
    std::set<GO> got;
    for (size_t q = off[size_t(n)]; q < off[size_t(n) + 1]; ++q) {
      got.insert(nbr[q]);
      const pd::StencilEntry& e = st[size_t(which[q])];
      EXPECT_EQ(grid.ix(nbr[q]) - grid.ix(g), e.di);
      EXPECT_EQ(grid.iy(nbr[q]) - grid.iy(g), e.dj);
      EXPECT_EQ(grid.iz(nbr[q]) - grid.iz(g), e.dk);
      const double s = std::sqrt(double(e.di * e.di + e.dj * e.dj + e.dk * e.dk));
      EXPECT_NEAR(e.s, s, 1e-14);
      EXPECT_NEAR(e.beta, expected_beta(c.rule, s, c.m), 1e-12);
      if (q > off[size_t(n)]) {
        EXPECT_LT(nbr[q - 1], nbr[q]) << "neighbours in increasing global id";
      }
    }
    EXPECT_EQ(got, expected) << "node " << g;
    checked += got.size();
  }
  // The interior nodes' families are whole stencils: the list is not trivially empty.
  if (own.count > 0) {
    EXPECT_GT(checked, size_t(0));
  }
}

INSTANTIATE_TEST_SUITE_P(Rules, Families3D,
                         ::testing::Values(Case3{2.0, PartialVolumeRule::HHB}, Case3{2.5, PartialVolumeRule::FullArea},
                                           Case3{2.0, PartialVolumeRule::PDLAMMPS},
                                           Case3{2.015, PartialVolumeRule::HHB}));

TEST(Families3D, TheCellInSphereRuleIsRefused) {
  EXPECT_THROW(pd::make_stencil(3, 3.0, PartialVolumeRule::AnalyticArea), KernelError);
}

// The stencil's count against the lattice points strictly inside the sphere of
// radius m + 1/2 (HHB) or m (FA), counted here by hand-derivable shells: m = 2
// under FA holds |xi|^2 <= 4: 6 (1) + 12 (2) + 8 (3) + 6 (4) = 32 offsets.
TEST(Families3D, StencilSizeIsTheLatticeCountInTheSphere) {
  EXPECT_EQ(pd::make_stencil(3, 2.0, PartialVolumeRule::FullArea).extent(0), 32u);
  // m = 1: the 6 face neighbours only.
  EXPECT_EQ(pd::make_stencil(3, 1.0, PartialVolumeRule::FullArea).extent(0), 6u);
}

// Moment-matched weights in 3D (moment_weights.hpp): the cubic lattice's fourth-order
// sums equal the sphere's, pi m^4 / 5 and pi m^4 / 15, in every axis and pairing, the
// odd ones vanish, and each weight is beta (a + b q) with q the cubic invariant.
TEST(MomentWeights3D, LatticeSumsEqualTheSphereIntegrals) {
  for (const PartialVolumeRule rule : {PartialVolumeRule::HHB, PartialVolumeRule::FullArea})
    for (const double m : {2.0, 3.0, 2.5}) {
      const auto base = to_host_vector(pd::make_stencil(3, m, rule, false));
      const auto w = to_host_vector(pd::make_stencil(3, m, rule, true));
      ASSERT_EQ(base.size(), w.size());
      std::array<double, 3> diag{}, pair{};
      double odd = 0;
      for (const pd::StencilEntry& e : w) {
        const double x[3] = {double(e.di), double(e.dj), double(e.dk)};
        const double r3 = std::pow(x[0] * x[0] + x[1] * x[1] + x[2] * x[2], 1.5);
        for (int a = 0; a < 3; ++a) {
          diag[size_t(a)] += e.beta * std::pow(x[a], 4) / r3;
          pair[size_t(a)] += e.beta * x[a] * x[a] * x[(a + 1) % 3] * x[(a + 1) % 3] / r3;
        }
        odd += e.beta * x[0] * x[0] * x[0] * x[1] / r3;
      }
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(diag[size_t(a)], kPi * std::pow(m, 4) / 5, 1e-11 * std::pow(m, 4)) << "m " << m;
        EXPECT_NEAR(pair[size_t(a)], kPi * std::pow(m, 4) / 15, 1e-11 * std::pow(m, 4)) << "m " << m;
      }
      EXPECT_NEAR(odd, 0.0, 1e-11 * std::pow(m, 4));
      // w / beta = a + b q: read a and b off two offsets with different q.
      auto q_of = [](const pd::StencilEntry& e) {
        const double x2 = double(e.di * e.di), y2 = double(e.dj * e.dj), z2 = double(e.dk * e.dk), s2 = x2 + y2 + z2;
        return (x2 * y2 + y2 * z2 + z2 * x2) / (s2 * s2);
      };
      size_t i0 = 0, i1 = 0;
      for (size_t k = 0; k < w.size(); ++k) {
        if (q_of(w[k]) == 0.0) i0 = k;
        if (q_of(w[k]) > q_of(w[i1])) i1 = k;
      }
      const double a = w[i0].beta / base[i0].beta;
      const double b = (w[i1].beta / base[i1].beta - a) / q_of(w[i1]);
      for (size_t k = 0; k < w.size(); ++k)
        EXPECT_NEAR(w[k].beta, base[k].beta * (a + b * q_of(w[k])), 1e-12) << "offset " << k;
    }
}

namespace {

// The bond-based PD force density at an interior node of the field
// u_a = H_abc x_b x_c / 2, summed over the stencil from the definition (seed Eq. 3):
// L_a = sum_j c beta V / r e_a e_b (u_b(x + xi) - u_b(x)).
std::array<double, 3> pd_force_on_quadratic(const std::vector<pd::StencilEntry>& st, double c, double dx,
                                            const double H[3][3][3], const double x[3]) {
  auto u = [&](const double* p, int a) {
    double s = 0;
    for (int b = 0; b < 3; ++b)
      for (int d = 0; d < 3; ++d) s += 0.5 * H[a][b][d] * p[b] * p[d];
    return s;
  };
  std::array<double, 3> L{};
  for (const pd::StencilEntry& e : st) {
    const double xi[3] = {e.di * dx, e.dj * dx, e.dk * dx};
    const double r = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
    const double y[3] = {x[0] + xi[0], x[1] + xi[1], x[2] + xi[2]};
    double ext = 0;  // e . (u(y) - u(x))
    for (int b = 0; b < 3; ++b) ext += xi[b] / r * (u(y, b) - u(x, b));
    const double k = c * e.beta * dx * dx * dx / r;
    for (int a = 0; a < 3; ++a) L[size_t(a)] += k * xi[a] / r * ext;
  }
  return L;
}

}  // namespace

// With moment-matched weights the 3D bond-based force equals the Navier operator
// mu lap u + (lambda + mu) grad div u, lambda = mu = 0.4 E at nu = 1/4, on every
// quadratic field: c and the weights together are continuum-exact. The base rule
// alone is not (its error is checked to be visible, so the comparison can fail).
TEST(MomentWeights3D, BondForceIsNaviersOnQuadraticFields) {
  const double E = 7.0, dx = 0.05, mu = 0.4 * E, lambda = 0.4 * E;
  double H[3][3][3];
  for (int a = 0; a < 3; ++a)  // a field with every second derivative distinct
    for (int b = 0; b < 3; ++b)
      for (int d = b; d < 3; ++d) H[a][b][d] = H[a][d][b] = 0.3 + a - 0.7 * b + 1.1 * d * d - 0.2 * a * d;
  std::array<double, 3> navier{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) navier[size_t(a)] += mu * H[a][b][b] + (lambda + mu) * H[b][b][a];
  const double x[3] = {0.31, -0.12, 0.57};  // any point: the field is shifted, its Hessian not
  for (const double m : {2.0, 3.0}) {
    const double c = pd::micromodulus_3d(E, m * dx);
    const auto exact = pd_force_on_quadratic(to_host_vector(pd::make_stencil(3, m, PartialVolumeRule::HHB, true)),
                                             c, dx, H, x);
    const auto base = pd_force_on_quadratic(to_host_vector(pd::make_stencil(3, m, PartialVolumeRule::HHB, false)),
                                            c, dx, H, x);
    const double scale = std::sqrt(navier[0] * navier[0] + navier[1] * navier[1] + navier[2] * navier[2]);
    double err = 0, base_err = 0;
    for (int a = 0; a < 3; ++a) {
      err = std::max(err, std::fabs(exact[size_t(a)] - navier[size_t(a)]) / scale);
      base_err = std::max(base_err, std::fabs(base[size_t(a)] - navier[size_t(a)]) / scale);
    }
    EXPECT_LT(err, 1e-12) << "m " << m;
    EXPECT_GT(base_err, 1e-3) << "m " << m << ": the base rule should miss the continuum";
  }
}

// c = 12 E / (pi delta^4): the PD energy density of a uniform expansion eps,
// (c / 4) eps^2 int_sphere r dV = c pi eps^2 delta^4 / 4, equals the continuum's
// (9 / 2) kappa eps^2 with kappa = E / (3 (1 - 2 nu)) at nu = 1/4.
TEST(BondLaw3D, MicromodulusMatchesTheBulkModulus) {
  const double E = 3.0, delta = 0.4, eps = 1e-3;
  const double c = pd::micromodulus_3d(E, delta);
  const double kappa = E / (3.0 * (1.0 - 2.0 * 0.25));
  EXPECT_NEAR(c * kPi * eps * eps * std::pow(delta, 4) / 4, 4.5 * kappa * eps * eps, 1e-15);
  double blk[kMaxDim][kMaxDim];
  pd::bond_block(3, 2.0, 1.0, 2.0, 3.0, blk, 2.0);  // xi = (1, 2, 2), r = 3
  EXPECT_DOUBLE_EQ(blk[0][0], 2.0 / 9);
  EXPECT_DOUBLE_EQ(blk[1][2], 8.0 / 9);
  EXPECT_DOUBLE_EQ(blk[2][0], 4.0 / 9);
}

#include "kokkos_kernels/rigid_body_modes.hpp"

// The six rigid-body modes of a 3D grid (rigid_body_modes.hpp): each stretches no
// bond of the stencil at any node (e . (u_j - u_i) = 0, so every bond-based row
// annihilates it), and they are independent (their Gram matrix is positive
// definite: Cholesky pivots all clear of zero).
TEST(RigidBodyModes3D, SixModesStretchNoBondAndAreIndependent) {
  GridDesc g = grid_3d(6, 4, 5);
  ASSERT_EQ(rigid_body_mode_count(3), 6);
  const auto st = to_host_vector(pd::make_stencil(3, 2.0, PartialVolumeRule::HHB));
  double worst = 0;
  for (int k = 0; k < 6; ++k)
    for (GO n = 0; n < g.num_nodes(); ++n)
      for (const pd::StencilEntry& e : st) {
        const GO i = g.ix(n) + e.di, j = g.iy(n) + e.dj, l = g.iz(n) + e.dk;
        if (!g.inside(i, j, l)) continue;
        const GO m = g.node(i, j, l);
        double ext = 0;
        for (int c = 0; c < 3; ++c) {
          const double xi = c == 0 ? e.di : c == 1 ? e.dj : e.dk;
          ext += xi * (rigid_body_mode(g, m, c, k) - rigid_body_mode(g, n, c, k));
        }
        worst = std::max(worst, std::fabs(ext));
      }
  EXPECT_LT(worst, 1e-14);
  double G[6][6] = {};
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (GO n = 0; n < g.num_nodes(); ++n)
        for (int c = 0; c < 3; ++c) G[a][b] += rigid_body_mode(g, n, c, a) * rigid_body_mode(g, n, c, b);
  for (int a = 0; a < 6; ++a) {  // in-place Cholesky
    for (int b = 0; b < a; ++b) G[a][a] -= G[a][b] * G[a][b];
    ASSERT_GT(G[a][a], 1e-3 * double(g.num_nodes())) << "mode " << a << " depends on the others";
    G[a][a] = std::sqrt(G[a][a]);
    for (int r = a + 1; r < 6; ++r) {
      for (int b = 0; b < a; ++b) G[r][a] -= G[r][b] * G[a][b];
      G[r][a] /= G[a][a];
    }
  }
  // The rotation about z is the 2D one: on a 2D grid of the same x-y extent it agrees.
  GridDesc flat = g;
  flat.dim = 2;
  flat.nz = 1;
  EXPECT_DOUBLE_EQ(rigid_body_mode(g, g.node(5, 3, 0), 0, 3), rigid_body_mode(flat, flat.node(5, 3), 0, 2));
}
