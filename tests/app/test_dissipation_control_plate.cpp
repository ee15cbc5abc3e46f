// Dissipation control (src/app/dissipation_step.hpp) on the coarse centre-cracked
// plate (tests/app/fracture_support.hpp: dx = 0.2) with softening bonds, k = 3,
// beside load control of the same plate: past its peak the plate's load falls at a
// nearly fixed grip displacement, which load steps jump across (a few steps from the
// peak to complete failure) and dissipation control follows (docs/fracture.md,
// "Dissipation control"). Checked:
// - the same peak (the two controls meet the same states before it);
// - the drop followed: ten times the steps from the peak to failure, none losing
//   half the peak load, where a load step loses more than 0.7 of it;
// - each step dissipates the control's energy or a halving of it, but for the steps
//   that held the load of a stalled Newton solve (counted), to the Newton solves'
//   accuracy (|D - tau| / tau <= 1e-3: the free residual, 1e-6 of ||K u||, times the
//   stored energy over tau);
// - the dissipation per unit of crack below load control's, which counts the energy
//   its jumps release, and at least G0 (every broken bond dissipated its work).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fracture_support.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

struct Drop {
  size_t peak = 0, steps_after = 0;
  double largest = 0;  // the largest fall of the load in one step after the peak, over the peak
};
Drop drop_of(const FractureResult& fr) {
  Drop d;
  const auto& h = fr.history;
  for (size_t k = 0; k < h.size(); ++k)
    if (h[k].load_measure > h[d.peak].load_measure) d.peak = k;
  d.steps_after = h.size() - 1 - d.peak;
  for (size_t k = d.peak + 1; k < h.size(); ++k)
    d.largest = std::max(d.largest, (h[k - 1].load_measure - h[k].load_measure) / h[d.peak].load_measure);
  return d;
}

}  // namespace

TEST(DissipationControl, CentreCrackedPlateFollowsItsDropWithLoadControlsPeak) {
  SceneOptions o = testkit::coarse_centre_crack();
  for (const char* s : {"output.csv=false", "output.vtu=false", "output.exodus=false"}) o.overrides.push_back(s);
  SceneOptions load = o, dissipation = o;
  load.overrides.push_back("fracture.softening={ratio: 3}");
  constexpr double kTau = 2e-5;
  dissipation.overrides.push_back("fracture.softening={ratio: 3, control: {dissipation: 2e-5}}");
  const RunResult rl = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", load);
  const RunResult rd = testkit::run_file_quiet("inputs/plate2d_fracture.yaml", dissipation);
  ASSERT_TRUE(rl.fracture && rd.fracture);
  const FractureResult &l = *rl.fracture, &d = *rd.fracture;
  ASSERT_TRUE(l.failed) << l.stop;
  ASSERT_TRUE(d.failed) << d.stop;
  EXPECT_NE(d.stop.find("complete failure"), std::string::npos) << d.stop;
  EXPECT_NEAR(d.peak_load / l.peak_load, 1.0, 0.01);

  const Drop dl = drop_of(l), dd = drop_of(d);
  EXPECT_GT(dl.largest, 0.7);
  EXPECT_LT(dd.largest, 0.5);  // a held step's (0.27 on 2 ranks, 0.35 on 1)
  EXPECT_GT(dd.steps_after, 10 * dl.steps_after);

  ASSERT_GT(d.dissipation_from_step, 1);
  int off = 0;
  const auto& h = d.history;
  for (size_t k = size_t(d.dissipation_from_step - 1); k < h.size(); ++k) {
    const double step = (h[k].external_work - h[k].stored_energy) - (h[k - 1].external_work - h[k - 1].stored_energy);
    bool halving = false;
    for (int j = 0; j <= 4; ++j) halving = halving || std::fabs(step - kTau / (1 << j)) <= 1e-3 * kTau / (1 << j);
    off += halving ? 0 : 1;
  }
  EXPECT_LE(off, d.dissipation_held_steps);
  EXPECT_LT(d.dissipation_held_steps, d.dissipation_steps / 5);

  const double G0 = 1e-3;
  EXPECT_GT(d.dissipated, G0 * d.new_crack_area);
  EXPECT_LT(d.dissipated / d.new_crack_area, 0.9 * l.dissipated / l.new_crack_area);
}
