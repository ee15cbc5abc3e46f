// Moment-matched partial volumes (kokkos_kernels/moment_weights.cpp) checked against
// their definition: after the rescaling, the lattice sums of the bond-based
// micro-elastic tensor equal the continuum integrals over the horizon, summed here by
// brute force over the offsets; each weight is the base factor times a + b q; and the
// singular and non-positive cases are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "kokkos_kernels/kernel_error.hpp"
#include "kokkos_kernels/moment_weights.hpp"
#include "kokkos_kernels/partial_volume.hpp"

using fempd::pd::Offset;
using fempd::pd::PartialVolumeRule;

namespace {

const double kPi = 3.14159265358979323846;

// The base rule's offsets of a square lattice, as the stencil builder lists them.
std::vector<Offset> base_offsets(int dim, double m, PartialVolumeRule rule) {
  std::vector<Offset> out;
  const int R = fempd::pd::stencil_radius(m);
  for (int dj = (dim == 1 ? 0 : -R); dj <= (dim == 1 ? 0 : R); ++dj)
    for (int di = -R; di <= R; ++di) {
      const double beta = fempd::pd::partial_volume(rule, dim, di, dj, m);
      if (beta > 0) out.push_back({di, dj, beta});
    }
  return out;
}

struct Sums {
  double xxxx = 0, xxyy = 0, yyyy = 0, xxxy = 0;
};

Sums lattice_sums(const std::vector<Offset>& offsets) {
  Sums s;
  for (const Offset& o : offsets) {
    const double x = o.di, y = o.dj, r3 = std::pow(x * x + y * y, 1.5);
    s.xxxx += o.beta * x * x * x * x / r3;
    s.xxyy += o.beta * x * x * y * y / r3;
    s.yyyy += o.beta * y * y * y * y / r3;
    s.xxxy += o.beta * x * x * x * y / r3;
  }
  return s;
}

}  // namespace

// Continuum integrals over the disk of radius m (cell area 1):
// int r^4 cos^4 / r^3 r dr dtheta = m^3 / 3 * 3 pi / 4 = pi m^3 / 4, and with
// cos^2 sin^2 (integral pi / 4) pi m^3 / 12.
TEST(MomentWeights, LatticeSumsEqualTheContinuumIntegralsIn2D) {
  for (const PartialVolumeRule rule : {PartialVolumeRule::HHB, PartialVolumeRule::FullArea})
    for (const double m : {2.0, 3.0, 4.0, 3.5}) {
      std::vector<Offset> offsets = base_offsets(2, m, rule);
      const Sums before = lattice_sums(offsets);
      fempd::pd::apply_moment_weights(2, m, offsets);
      const Sums after = lattice_sums(offsets);
      const double target = kPi * m * m * m / 4;
      SCOPED_TRACE("m = " + std::to_string(m));
      // The base rule alone misses one of the sums by more than 1e-3: the weights matter.
      EXPECT_GT(std::max(std::fabs(before.xxxx / target - 1), std::fabs(before.xxyy / (target / 3) - 1)), 1e-3);
      EXPECT_NEAR(after.xxxx / target, 1.0, 1e-13);
      EXPECT_NEAR(after.xxyy / (target / 3), 1.0, 1e-13);
      // The square lattice's symmetry keeps the other entries of the tensor right.
      EXPECT_NEAR(after.yyyy / target, 1.0, 1e-13);
      EXPECT_NEAR(after.xxxy / target, 0.0, 1e-14);
    }
}

// w_j / beta_j = a + b q_j, q = x^2 y^2 / |xi|^4: read a off an axis bond (q = 0) and b
// off the diagonal (q = 1/4), then every other bond must follow.
TEST(MomentWeights, EachWeightIsTheBaseFactorTimesOneQuadraticInQ) {
  const double m = 3.0;
  const std::vector<Offset> base = base_offsets(2, m, PartialVolumeRule::HHB);
  std::vector<Offset> scaled = base;
  fempd::pd::apply_moment_weights(2, m, scaled);
  ASSERT_EQ(scaled.size(), base.size());
  double a = 0, b = 0;
  for (size_t k = 0; k < base.size(); ++k) {
    if (base[k].di == 1 && base[k].dj == 0) a = scaled[k].beta / base[k].beta;
    if (base[k].di == 1 && base[k].dj == 1) b = 4 * (scaled[k].beta / base[k].beta - a);
  }
  ASSERT_GT(a, 0);
  for (size_t k = 0; k < base.size(); ++k) {
    const double x2 = double(base[k].di) * base[k].di, y2 = double(base[k].dj) * base[k].dj;
    const double q = x2 * y2 / ((x2 + y2) * (x2 + y2));
    EXPECT_NEAR(scaled[k].beta, base[k].beta * (a + b * q), 1e-14) << base[k].di << ", " << base[k].dj;
  }
}

// 1D: the one condition sum_j w_j |xi_j| = int_{-m}^{m} |xi| dxi = m^2.
TEST(MomentWeights, OneDimensionalSumEqualsTheContinuumIntegral) {
  for (const double m : {3.0, 2.5, 4.0}) {
    std::vector<Offset> offsets = base_offsets(1, m, PartialVolumeRule::HHB);
    fempd::pd::apply_moment_weights(1, m, offsets);
    double sum = 0;
    for (const Offset& o : offsets) sum += o.beta * std::fabs(double(o.di));
    EXPECT_NEAR(sum, m * m, 1e-12 * m * m) << "m = " << m;
  }
}

namespace {

std::string message_of(std::vector<Offset> offsets, int dim, double m) {
  try {
    fempd::pd::apply_moment_weights(dim, m, offsets);
  } catch (const fempd::KernelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// As a KernelError, naming m and no scene key (src/model/model.cpp adds the key).
TEST(MomentWeights, RefusesSingularAndNonPositiveCases) {
  // Axis bonds only: q = 0 everywhere, so a and b cannot be told apart.
  const std::string singular = message_of({{1, 0, 1.0}, {0, 1, 1.0}, {-1, 0, 1.0}, {0, -1, 1.0}}, 2, 1.0);
  EXPECT_NE(singular.find("moment weights for m = 1"), std::string::npos) << singular;
  EXPECT_NE(singular.find("singular"), std::string::npos) << singular;
  EXPECT_EQ(singular.find("peridynamics"), std::string::npos) << singular;
  // By hand, {(1,0), (0,1), (3,1)} at m = 1: the xxyy condition needs b q large while
  // the (3,1) bond adds nine times as much to xxxx as to xxyy, so a = -1.57 < 0.
  const std::string negative = message_of({{1, 0, 1.0}, {0, 1, 1.0}, {3, 1, 1.0}}, 2, 1.0);
  EXPECT_NE(negative.find("not positive"), std::string::npos) << negative;
  EXPECT_NE(negative.find("(1, 0)"), std::string::npos) << negative;
  // No bonds in 1D.
  EXPECT_NE(message_of({}, 1, 3.0).find("no bonds"), std::string::npos);
}
