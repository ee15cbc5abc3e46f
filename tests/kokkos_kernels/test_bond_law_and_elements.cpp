// Micromoduli, bond blocks and element matrices against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/fem_elements.hpp"

using namespace fempd;

TEST(BondLaw, MicromoduliFromConventions) {
  EXPECT_NEAR(pd::micromodulus_1d(1.0, 1.0, 0.06), 555.5555555555555, 1e-9);  // seed Sec. 4
  EXPECT_NEAR(pd::micromodulus_2d(2.0, 0.5, 3.0, pd::PlaneModel::Stress), 9 * 2.0 / (M_PI * 0.5 * 27), 1e-14);
  EXPECT_NEAR(pd::micromodulus_2d(2.0, 0.5, 3.0, pd::PlaneModel::Strain), 48 * 2.0 / (5 * M_PI * 0.5 * 27), 1e-14);
}

TEST(BondLaw, BlockIsStiffnessTimesDyadOfTheBondDirection) {
  double blk[kMaxDim][kMaxDim];
  pd::bond_block(2, 2.0, 3.0, 4.0, 5.0, blk);
  EXPECT_DOUBLE_EQ(blk[0][0], 2.0 * 0.36);
  EXPECT_DOUBLE_EQ(blk[0][1], 2.0 * 0.48);
  EXPECT_DOUBLE_EQ(blk[1][0], 2.0 * 0.48);
  EXPECT_DOUBLE_EQ(blk[1][1], 2.0 * 0.64);
  EXPECT_DOUBLE_EQ(pd::bond_stiffness(555.5, 0.5, 0.02, 0.02, 0.06), 555.5 * 0.5 * 0.0004 / 0.06);
}

TEST(FemElements, BarElement) {
  const fem::ElementMatrix K = fem::bar_element(2.0, 3.0, 0.5);
  EXPECT_EQ(K.ndofs, 2);
  EXPECT_DOUBLE_EQ(K.k[0][0], 12.0);
  EXPECT_DOUBLE_EQ(K.k[0][1], -12.0);
  EXPECT_DOUBLE_EQ(K.k[1][1], 12.0);
}

class Quad4 : public ::testing::TestWithParam<pd::PlaneModel> {};

TEST_P(Quad4, SymmetricRigidBodyNullSpaceAndExactUniformStrainEnergy) {
  const double E = 3.0, nu = 0.3, t = 0.7, h = 2.0;
  const fem::ElementMatrix K = fem::quad4_element(E, nu, t, h, GetParam());
  double D[3][3];
  fem::plane_elasticity(E, nu, GetParam(), D);
  ASSERT_EQ(K.ndofs, 8);
  for (int p = 0; p < 8; ++p)
    for (int q = 0; q < 8; ++q) EXPECT_NEAR(K.k[p][q], K.k[q][p], 1e-13);
  // Local nodes in tensor order: b = bx + 2 by at (bx h, by h).
  auto field = [&](auto ux, auto uy) {
    std::array<double, 8> u{};
    for (int b = 0; b < 4; ++b) {
      const double x = (b % 2) * h, y = (b / 2) * h;
      u[2 * b] = ux(x, y);
      u[2 * b + 1] = uy(x, y);
    }
    return u;
  };
  auto Ku = [&](const std::array<double, 8>& u) {
    std::array<double, 8> f{};
    for (int p = 0; p < 8; ++p)
      for (int q = 0; q < 8; ++q) f[p] += K.k[p][q] * u[q];
    return f;
  };
  auto energy = [&](const std::array<double, 8>& u) {
    const auto f = Ku(u);
    double e = 0;
    for (int p = 0; p < 8; ++p) e += u[p] * f[p];
    return e;
  };
  // Rigid-body modes: two translations and a rotation give no force.
  for (const auto& u : {field([](double, double) { return 1.0; }, [](double, double) { return 0.0; }),
                        field([](double, double) { return 0.0; }, [](double, double) { return 1.0; }),
                        field([](double, double y) { return -y; }, [](double x, double) { return x; })})
    for (double f : Ku(u)) EXPECT_NEAR(f, 0.0, 1e-13);
  // Uniform strains are represented exactly: u^T K u = eps^T D eps * area * t.
  const double area = h * h;
  EXPECT_NEAR(energy(field([](double x, double) { return x; }, [](double, double) { return 0.0; })),
              D[0][0] * area * t, 1e-12);
  EXPECT_NEAR(energy(field([](double, double) { return 0.0; }, [](double, double y) { return y; })),
              D[1][1] * area * t, 1e-12);
  EXPECT_NEAR(energy(field([](double, double y) { return y; }, [](double, double) { return 0.0; })),
              D[2][2] * area * t, 1e-12);
}

TEST(Quad4Closed, PlaneStressSquareMatchesClosedForm) {
  // Hand integration on the unit square, N0 = (1-x)(1-y), N1 = x(1-y), N2 = (1-x)y,
  // N3 = xy (tensor order), f = E t / (1 - nu^2); the result does not depend on h.
  const double E = 1.5, nu = 1.0 / 3.0, t = 2.0;
  const fem::ElementMatrix K = fem::quad4_element(E, nu, t, 0.25, pd::PlaneModel::Stress);
  const double f = E * t / (1 - nu * nu);
  EXPECT_NEAR(K.k[0][0], f * (0.5 - nu / 6), 1e-14);     // u0 u0
  EXPECT_NEAR(K.k[0][1], f * (1 + nu) / 8, 1e-14);       // u0 v0
  EXPECT_NEAR(K.k[0][2], f * (-0.25 - nu / 12), 1e-14);  // u0 u1 (neighbour along x)
  EXPECT_NEAR(K.k[0][3], f * (3 * nu - 1) / 8, 1e-14);   // u0 v1
  EXPECT_NEAR(K.k[0][4], f * nu / 6, 1e-14);             // u0 u2 (neighbour along y)
  EXPECT_NEAR(K.k[0][6], f * (-0.25 + nu / 12), 1e-14);  // u0 u3 (opposite corner)
}

INSTANTIATE_TEST_SUITE_P(PlaneModels, Quad4,
                         ::testing::Values(pd::PlaneModel::Stress, pd::PlaneModel::Strain));

namespace {

// (1/2) u^T K u of the hexahedron for nodal values u_c(x_b) = f(c, x, y, z), the
// nodes at the cube's corners (0 or h along each axis, b = bx + 2 by + 4 bz).
template <class F>
double hex8_energy(const fem::Hex8Matrix& K, double h, F&& f) {
  double u[24];
  for (int b = 0; b < 8; ++b)
    for (int c = 0; c < 3; ++c) u[3 * b + c] = f(c, h * (b % 2), h * ((b / 2) % 2), h * (b / 4));
  double e = 0;
  for (int p = 0; p < 24; ++p)
    for (int q = 0; q < 24; ++q) e += 0.5 * u[p] * K.k[p][q] * u[q];
  return e;
}

}  // namespace

// The hexahedron (fem_elements.hpp) against energies integrated by hand: symmetric,
// no energy in the six rigid-body modes, (h^3 / 2) eps : C : eps for a uniform
// strain, and h^5 (lambda + 3 mu) / 6 for u_x = x y (a field of varying strain that
// trilinear shape functions hold exactly and 2x2x2 Gauss integrates exactly).
TEST(FemElements, Hex8EnergiesMatchTheContinuum) {
  const double E = 2.5, nu = 0.3, h = 0.4;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const fem::Hex8Matrix K = fem::hex8_element(E, nu, h);
  double scale = 0;
  for (int p = 0; p < 24; ++p)
    for (int q = 0; q < 24; ++q) {
      EXPECT_NEAR(K.k[p][q], K.k[q][p], 1e-14 * E * h);
      scale = std::max(scale, std::fabs(K.k[p][q]));
    }
  EXPECT_GT(scale, 0.1 * E * h);
  // Rigid-body modes: three translations, three rotations (u = w x x).
  for (int k = 0; k < 6; ++k) {
    const double e = hex8_energy(K, h, [&](int c, double x, double y, double z) {
      if (k < 3) return c == k ? 1.0 : 0.0;
      const double w[3] = {k == 3 ? 1.0 : 0.0, k == 4 ? 1.0 : 0.0, k == 5 ? 1.0 : 0.0};
      const double r[3] = {x, y, z};
      return w[(c + 1) % 3] * r[(c + 2) % 3] - w[(c + 2) % 3] * r[(c + 1) % 3];
    });
    EXPECT_NEAR(e, 0.0, 1e-14 * scale * h * h) << "mode " << k;
  }
  // A uniform strain (and a rotation mixed in: G not symmetric).
  const double G[3][3] = {{1e-3, 4e-4, -2e-4}, {1e-4, -5e-4, 3e-4}, {6e-4, -1e-4, 2e-4}};
  double eps[3][3], tr = 0, ee = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) eps[a][b] = 0.5 * (G[a][b] + G[b][a]);
  for (int a = 0; a < 3; ++a) {
    tr += eps[a][a];
    for (int b = 0; b < 3; ++b) ee += eps[a][b] * eps[a][b];
  }
  const double uniform = hex8_energy(K, h, [&](int c, double x, double y, double z) {
    return G[c][0] * x + G[c][1] * y + G[c][2] * z;
  });
  EXPECT_NEAR(uniform, h * h * h * (0.5 * lambda * tr * tr + mu * ee), 1e-13 * uniform);
  const double bending = hex8_energy(K, h, [](int c, double x, double y, double) { return c == 0 ? x * y : 0.0; });
  const double expected = std::pow(h, 5) * (lambda + 3 * mu) / 6;
  EXPECT_NEAR(bending, expected, 1e-13 * expected);
}
