// Dissipation control (fracture.softening.control; src/app/dissipation_step.hpp) on a
// chain of softening bonds with one weak link, inputs/bar1d_snapback.yaml, whose whole
// curve is known in closed form (the scene's header): at m = 1 the bar is N = 20
// springs in series, each of stiffness E A / dx, the link's beta = 0.9 times that.
// Checked against the closed form, not a run:
// - the elastic branch's stiffness and the elastic limit (the link at s_peak);
// - past it, every state on the snap-back curve: the link's stretch from the force,
//   the grip displacement from both;
// - every step dissipates tau (the history's work less its stored energy), and the
//   dissipation so far is the link's own, from its law alone (the area under its
//   envelope less the energy its secant gives back);
// and, beside it, the same bar under load control, which cannot follow the curve and
// counts the chain's released elastic energy as dissipated.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.hpp"

using namespace fempd;

namespace {

// The scene's figures.
constexpr double kDx = 0.05, kBeta = 0.9, kGrip = 0.01, kTau = 2.25e-8;
constexpr int kSprings = 20;
const double kPeak = 0.01 / std::sqrt(3.0), kFinal = 3 * kPeak;  // s_peak = s0 / sqrt(k), s_final = k s_peak
const double kPeakForce = kBeta * kPeak;                          // beta E A s_peak

// The link's stretch on its branch at force F, and the energy it has dissipated.
double link_stretch(double force) { return kFinal - force / kPeakForce * (kFinal - kPeak); }
double link_dissipation(double s) {
  const double f = kPeak * (kFinal - s) / (kFinal - kPeak);  // the force over beta E A
  const double envelope_work = 0.5 * kPeak * kPeak + 0.5 * (s - kPeak) * (kPeak + f);
  return kBeta * kDx * (envelope_work - 0.5 * f * s);
}
double dissipated(const LoadStep& s) { return s.external_work - s.stored_energy; }

SceneOptions quiet(const std::string& control) {
  SceneOptions o;
  o.overrides = {"parameters.control=" + control, "output.csv=false", "output.vtu=false", "output.exodus=false"};
  return o;
}

}  // namespace

TEST(DissipationControl, ChainFollowsItsSnapBackCurveAndEachStepDissipatesTau) {
  const RunResult r = testkit::run_file_quiet("inputs/bar1d_snapback.yaml", quiet("dissipation"));
  ASSERT_TRUE(r.fracture);
  const FractureResult& fr = *r.fracture;
  const auto& h = fr.history;
  EXPECT_TRUE(fr.failed);
  EXPECT_NE(fr.stop.find("complete failure"), std::string::npos) << fr.stop;
  // The 10 load steps to 0.5, the one to the elastic limit, then dissipation control.
  ASSERT_EQ(fr.dissipation_from_step, 12);
  ASSERT_GT(h.size(), 60u);
  EXPECT_EQ(fr.dissipation_cuts, 0);
  EXPECT_EQ(fr.dissipation_held_steps, 0);
  const double compliance = kDx * ((kSprings - 1) + 1 / kBeta);  // grip / F, E A = 1
  for (int k = 0; k < 10; ++k) {
    EXPECT_DOUBLE_EQ(h[size_t(k)].load_factor, 0.05 * (k + 1));
    EXPECT_NEAR(h[size_t(k)].load_measure, kGrip * h[size_t(k)].load_factor / compliance, 1e-12 * kPeakForce);
  }
  const double peak_grip = kDx * kPeak * ((kSprings - 1) * kBeta + 1);
  EXPECT_NEAR(h[10].load_factor * kGrip, peak_grip, 1e-8 * peak_grip);
  EXPECT_NEAR(h[10].load_measure, kPeakForce, 1e-8 * kPeakForce);
  EXPECT_NEAR(fr.peak_load, kPeakForce, 1e-8 * kPeakForce);
  for (size_t k = 11; k < h.size(); ++k) {
    const LoadStep& s = h[k];
    const double force = s.load_measure, link = link_stretch(force);
    EXPECT_NEAR(s.load_factor * kGrip, kDx * ((kSprings - 1) * force + link), 1e-9 * peak_grip) << "step " << s.step;
    EXPECT_LT(s.load_factor, h[k - 1].load_factor) << "snap-back: the grip goes back, step " << s.step;
    EXPECT_LT(force, h[k - 1].load_measure) << "step " << s.step;
    EXPECT_NEAR(dissipated(s) - dissipated(h[k - 1]), kTau, 1e-6 * kTau) << "step " << s.step;
    EXPECT_NEAR(dissipated(s), link_dissipation(link), 1e-9 * link_dissipation(kFinal)) << "step " << s.step;
  }
  // Stopped below fracture.failure_fraction (0.05) of the peak, the link not yet broken.
  EXPECT_LT(h.back().load_measure, 0.05 * kPeakForce);
  EXPECT_GE(h[h.size() - 2].load_measure, 0.05 * kPeakForce);
  EXPECT_EQ(fr.dissipation_steps, int(h.size()) - 11);
  EXPECT_LT(dissipated(h.back()), link_dissipation(kFinal));  // 1/2 beta dx s0^2 = 2.25e-6, the link's all
  EXPECT_NEAR(link_dissipation(kFinal), 2.25e-6, 1e-18);
}

// Load control on the same bar: no state past the peak has a larger grip
// displacement, so the step past it jumps to complete failure, and the history's
// dissipated energy is the stored energy the chain released, not the link's work of
// separation.
TEST(DissipationControl, LoadControlJumpsPastTheSnapBackAndCountsTheReleasedEnergy) {
  const RunResult r = testkit::run_file_quiet("inputs/bar1d_snapback.yaml", quiet("load"));
  ASSERT_TRUE(r.fracture);
  const FractureResult& fr = *r.fracture;
  EXPECT_TRUE(fr.failed);
  EXPECT_EQ(fr.dissipation_from_step, 0);
  const LoadStep& last = fr.history.back();
  EXPECT_LT(last.load_measure, 0.05 * kPeakForce);
  const double peak_grip = kDx * kPeak * ((kSprings - 1) * kBeta + 1);
  EXPECT_GT(last.load_factor * kGrip, peak_grip);  // the grip never came back
  EXPECT_GT(dissipated(last), 5 * link_dissipation(kFinal));
  EXPECT_NEAR(dissipated(last), 0.5 * kPeakForce * peak_grip, 0.02 * 0.5 * kPeakForce * peak_grip);
}
