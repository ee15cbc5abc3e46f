// The softening bond's law (kokkos_kernels/softening_law.hpp) against its
// definition, for a linear branch and a bilinear one: continuous, its tangent the
// derivative of its force (central differences), its work of separation the brittle
// bond's 1/2 s0^2 (the trapezoid rule, exact with the kinks as nodes); bad laws throw.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/kernel_error.hpp"
#include "kokkos_kernels/softening_law.hpp"

namespace fempd {
namespace {

TEST(SofteningLaw, LawIsContinuousItsTangentIsTheDerivativeAndItsWorkIsTheBrittleBonds) {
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

// The bilinear branch (Petersson's kink: 2/9 of the way, 1/3 of the peak force) by
// its definition: s_final and s_kink from the work of separation, the force through
// the three points, its tangent the derivative on each segment, its work the
// brittle bond's; the default shape is the linear law bit for bit; bad shapes throw.
TEST(SofteningLaw, BilinearBranchHasItsKinkWhereGivenAndTheBrittleBondsWork) {
  const double s0 = 1.0e-3, sp = 2.5e-4;
  const pd::SofteningLaw law = pd::softening_law(s0, sp, {2.0 / 9.0, 1.0 / 3.0});
  ASSERT_TRUE(law.bilinear());
  // 1/2 sp^2 + sp (s_final - sp) (t + psi) / 2 = 1/2 s0^2: s_final - sp = 3.75e-3 / (5/9).
  EXPECT_NEAR(law.s_final, 7.0e-3, 1e-18);
  EXPECT_NEAR(law.s_kink, 1.75e-3, 1e-18);  // sp + 2/9 x 6.75e-3
  EXPECT_NEAR(law.f_kink, sp / 3, 1e-20);
  auto by_hand = [&](double s) {
    if (s <= sp) return s;
    if (s <= 1.75e-3) return sp + (sp / 3 - sp) * (s - sp) / (1.75e-3 - sp);
    return s < 7e-3 ? (sp / 3) * (7e-3 - s) / (7e-3 - 1.75e-3) : 0.0;
  };
  for (double s : {-1e-3, 0.0, 1e-4, 2.5e-4, 1e-3, 1.75e-3, 3e-3, 6.9e-3, 7e-3, 8e-3})
    EXPECT_NEAR(law.force(s, s), by_hand(s), 1e-18) << "s = " << s;
  const double h = 1e-9;
  for (double s : {1e-4, 5e-4, 1.5e-3, 2e-3, 6e-3}) {
    const double fd = (law.force(s + h, s + h) - law.force(s - h, s - h)) / (2 * h);
    EXPECT_NEAR(law.tangent(s, s - 2 * h), fd, 1e-6) << "loading at s = " << s;
  }
  EXPECT_NEAR(law.tangent(1e-3, 0.0), -(2.0 / 3.0) * sp / 1.5e-3, 1e-12);      // steeper first
  EXPECT_NEAR(law.tangent(3e-3, 0.0), -(1.0 / 3.0) * sp / 5.25e-3, 1e-12);     // then shallower
  for (double s : {-1e-3, 5e-4, 2.5e-3}) {  // unloading from kappa = 3e-3, past the kink
    const double fd = (law.force(s + h, 3e-3) - law.force(s - h, 3e-3)) / (2 * h);
    EXPECT_NEAR(law.tangent(s, 3e-3), fd, 1e-6) << "unloading at s = " << s;
  }
  const int n = 28000;  // s_final / n = 2.5e-7: s_peak and s_kink are nodes 1000 and 7000
  double work = 0;
  for (int k = 0; k < n; ++k) {
    const double a = law.s_final * k / n, b = law.s_final * (k + 1) / n;
    work += 0.5 * (law.force(a, a) + law.force(b, b)) * (b - a);
  }
  EXPECT_NEAR(work, 0.5 * s0 * s0, 1e-12 * s0 * s0);
  // The ratio that gives this law back: s_final / s_peak = 28.
  EXPECT_NEAR(pd::peak_stretch_for_ratio(s0, 28.0, {2.0 / 9.0, 1.0 / 3.0}), sp, 1e-18);
  EXPECT_EQ(pd::peak_stretch_for_ratio(s0, 16.0), s0 / 4);
  // The default shape is the linear law, its factors bit for bit the two-point law's.
  const pd::SofteningLaw lin = pd::softening_law(s0, sp), two{sp, s0 * s0 / sp};
  EXPECT_FALSE(lin.bilinear());
  for (double k : {1e-4, 3e-4, 1e-3, 3.99e-3})
    EXPECT_EQ(lin.secant(k), two.secant(k)) << "kappa = " << k;
  EXPECT_THROW(pd::softening_law(s0, sp, {0.0, 0.5}), KernelError);
  EXPECT_THROW(pd::softening_law(s0, sp, {0.5, 1.0}), KernelError);
  EXPECT_THROW(pd::softening_law(s0, sp, {1.0, 0.5}), KernelError);
  EXPECT_THROW(pd::peak_stretch_for_ratio(s0, 1.0), KernelError);
}

// The loading tangent (the dissipation-controlled step's predictor) is the
// one-sided derivative of the force in the direction of further stretch: at a
// committed state (s = kappa past the peak) the branch's slope by a forward
// difference, where tangent() takes the secant; everywhere else it is tangent().
TEST(SofteningLaw, LoadingTangentAtAJustCommittedStretchIsTheBranchsSlope) {
  const double s0 = 1.0e-3, sp = 2.5e-4, h = 1e-10;
  for (const pd::SofteningLaw& law : {pd::softening_law(s0, sp), pd::softening_law(s0, sp, {2.0 / 9.0, 1.0 / 3.0})}) {
    for (double k : {5e-4, 1.2e-3, 3e-3}) {
      const double forward = (law.force(k + h, k) - law.force(k, k)) / h;  // kappa follows s past k
      EXPECT_NEAR(law.loading_tangent(k, k), forward, 1e-6) << "kappa = s = " << k;
      EXPECT_LT(law.loading_tangent(k, k), 0.0);
      EXPECT_EQ(law.tangent(k, k), law.secant(k));  // tangent() unloads at s = kappa
      for (double s : {0.5 * k, k + 1e-5, 2 * k})   // off kappa both agree
        EXPECT_EQ(law.loading_tangent(s, k), law.tangent(s, k)) << "s = " << s << ", kappa = " << k;
    }
    EXPECT_EQ(law.loading_tangent(1e-4, 1e-4), 1.0);  // below the peak: elastic
  }
}

}  // namespace
}  // namespace fempd
