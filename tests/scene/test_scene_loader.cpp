// Scene reading: overrides, cases, expressions, and a table of malformed scenes,
// each with the message it must produce.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

const std::string kGood = R"(
parameters: {a0: 0.01, gamma: 3, half: gamma / 2}
domain: {dimension: 1, x: [0, 1], nodes: 51}
material: {E: 1, area: 1}
regions: {pd: [{x: [0.5, 1.0]}]}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: "a0 * x^gamma"}}
)";

const std::string kStatic = R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.1}
material: {E: 1}
regions: {pd: [{x: [0.3, 0.7]}]}
peridynamics: {m: 2}
job:
  type: static
  constraints: [{point: [0], u: 0}]
  loads: [{point: [1], fx: 1}]
)";

// A YAML "billion laughs": nine levels of nine aliases expand to 9^9 scalars.
std::string alias_bomb() {
  std::string y = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < 9; ++k) {
    std::string prev = "*a" + std::to_string(k - 1), list;
    for (int j = 0; j < 9; ++j) list += (j ? ", " : "") + prev;
    y += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + list + "]\n";
  }
  return y;
}

// A plate with a valid pre-crack: PD box [1, 5]^2, delta = 1 (m = 2), the crack
// 1.5 from the FEM region on every side.
// A coupled cube (issue #12's 3D scenes), its PD box inside.
const std::string kCube = R"(
domain: {dimension: 3, x: [0, 1], y: [0, 1], z: [0, 1], spacing: 0.125}
material: {E: 1, nu: 0.25}
regions: {pd: [{x: [0.25, 0.75], y: [0.25, 0.75], z: [0.25, 0.75]}]}
peridynamics: {m: 2}
job: {type: imposed_displacement, displacement: {u: "x * y", v: "z", w: "x * z"}}
)";

// The cube fixed on its bottom face and pulled at a top corner (static, 3D).
const std::string kCubeStatic = R"(
domain: {dimension: 3, x: [0, 1], y: [0, 1], z: [0, 1], spacing: 0.125}
material: {E: 1, nu: 0.25}
regions: {pd: [{x: [0.25, 0.75], y: [0.25, 0.75], z: [0.25, 0.75]}]}
peridynamics: {m: 2}
job:
  type: static
  constraints: [{box: {x: [0, 1], y: [0, 1], z: [0, 0]}, u: 0, v: 0, w: 0}]
  loads: [{point: [1, 1, 1], fz: 1}]
)";

const std::string kCracked = R"(
domain: {dimension: 2, x: [0, 6], y: [0, 6], spacing: 0.5}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [1, 5], y: [1, 5]}]}
peridynamics: {m: 2}
cracks: [{segment: [[2.5, 3.25], [3.5, 3.25]]}]
job: {type: imposed_displacement, displacement: {u: x}}
)";

// A static PD bar with bond failure.
const std::string kFracture = R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.1}
material: {E: 1}
regions: {pd: [{x: [0.3, 0.7]}]}
peridynamics: {m: 2}
fracture: {critical_stretch: 0.01, load_steps: 4}
job:
  type: static
  constraints: [{point: [0], u: 0}, {point: [1], u: 0.02}]
)";

const std::string kFracture2d = R"(
domain: {dimension: 2, x: [0, 2], y: [0, 1], spacing: 0.25}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [0.5, 1.5], y: [0, 1]}]}
peridynamics: {m: 2}
fracture: {critical_stretch: 0.01, load_steps: 2}
job: {type: static, constraints: [{segment: [[0, 0], [0, 1]], u: 0, v: 0}, {segment: [[2, 0], [2, 1]], u: 0.02}]}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test setup: '" + from + "' not in scene");
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(SceneLoader, MaterialZonesTouchingAndOffTheGrid) {
  SceneOptions o;
  o.overrides = {"material.zones=[{x: [0, 0.5], E: 1e6}, {x: [0.5, 0.73], E: 2}]"};
  const Scene s = testkit::scene_from(kGood, o);
  ASSERT_EQ(s.material.zones.size(), 2u);  // sharing an edge is not overlapping
  EXPECT_DOUBLE_EQ(s.material.zones[0].E, 1e6);
  EXPECT_DOUBLE_EQ(s.material.zones[1].box.xmax, 0.73);
  ASSERT_EQ(s.warnings.size(), 1u);  // 0.73 is not a multiple of dx = 0.02
  EXPECT_NE(s.warnings[0].find("material.zones[1]: an edge lies between grid lines"), std::string::npos)
      << s.warnings[0];
}

// Coarse elements tie the fine grid the geometric multigrid coarsens: MueLu by default.
TEST(SceneLoader, CoarseElementsDefaultToMueLu) {
  const std::string plate = replace(kFracture2d, "fracture: {critical_stretch: 0.01, load_steps: 2}\n", "");
  EXPECT_EQ(testkit::scene_from(plate).solver.preconditioner, "geometric");
  SceneOptions o;
  o.overrides = {"regions.fem_coarsening=4"};
  const Scene s = load_scene_from_string(plate, "coarse", o);
  EXPECT_EQ(s.fem_coarsening, 4);
  EXPECT_EQ(s.solver.preconditioner, "MueLu");
  EXPECT_EQ(testkit::scene_from(plate).fem_coarsening, 1);
}

// Re-solves between a step's rounds: 1e-7 by default for iterative solves (never
// tighter than the solver's own tolerance), none for direct solves and for
// `break: most_stretched`, which compares bonds with each other.
TEST(SceneLoader, RoundToleranceDefaults) {
  EXPECT_EQ(testkit::scene_from(kFracture).fracture->round_tolerance, 1e-7);
  SceneOptions loose_solver;
  loose_solver.overrides = {"solver.tolerance=1e-6"};
  EXPECT_EQ(testkit::scene_from(kFracture, loose_solver).fracture->round_tolerance, 1e-6);
  SceneOptions direct, most, given;
  direct.overrides = {"solver.type=direct"};
  EXPECT_EQ(testkit::scene_from(kFracture, direct).fracture->round_tolerance, 0.0);
  most.overrides = {"fracture.break=most_stretched"};
  EXPECT_EQ(testkit::scene_from(kFracture, most).fracture->round_tolerance, 0.0);
  given.overrides = {"fracture.round_tolerance=1e-10"};
  EXPECT_EQ(testkit::scene_from(kFracture, given).fracture->round_tolerance, 1e-10);
}

TEST(SceneLoader, ReadsAGoodScene) {
  const Scene s = testkit::scene_from(kGood);
  EXPECT_EQ(s.domain.dim, 1);
  EXPECT_EQ(s.domain.nx, 51);
  EXPECT_DOUBLE_EQ(s.domain.spacing, 0.02);
  ASSERT_TRUE(s.peridynamics);
  EXPECT_DOUBLE_EQ(s.peridynamics->m, 3.0);
  EXPECT_NEAR(s.peridynamics->delta, 0.06, 1e-15);
  EXPECT_EQ(s.peridynamics->rule, pd::PartialVolumeRule::HHB);
  EXPECT_DOUBLE_EQ(s.parameters.at("half"), 1.5);  // parameters may use earlier ones
  ASSERT_EQ(s.pd_regions.size(), 1u);
}

TEST(SceneLoader, SetOverridesValuesAndParameters) {
  SceneOptions o;
  o.overrides = {"parameters.gamma=4", "peridynamics.partial_volume=fa", "material.E=2*2"};
  const Scene s = testkit::scene_from(kGood, o);
  EXPECT_DOUBLE_EQ(s.parameters.at("gamma"), 4.0);
  EXPECT_DOUBLE_EQ(s.parameters.at("half"), 2.0);
  EXPECT_EQ(s.peridynamics->rule, pd::PartialVolumeRule::FullArea);
  EXPECT_DOUBLE_EQ(s.material.E, 4.0);  // numbers may be expressions
}

TEST(SceneLoader, VariantsApplyTheirOverridesAndSetWins) {
  const std::string yaml = replace(kGood, "parameters: {", "parameters: {grid: coarse, ") +
                           "variants: {grid: {coarse: {}, fine: {domain.nodes: 101, parameters.a0: 0.5}}}\n";
  SceneOptions o;
  o.overrides = {"parameters.grid=fine"};
  Scene s = testkit::scene_from(yaml, o);
  EXPECT_EQ(s.domain.nx, 101);
  EXPECT_DOUBLE_EQ(s.parameters.at("a0"), 0.5);
  EXPECT_EQ(s.variant_label(), "grid=fine");
  EXPECT_EQ(s.parameters.count("grid"), 0u);  // a selector is not a number
  // --set beats the variant's own value.
  o.overrides = {"parameters.grid=fine", "parameters.a0=0.25"};
  s = testkit::scene_from(yaml, o);
  EXPECT_DOUBLE_EQ(s.parameters.at("a0"), 0.25);
  EXPECT_EQ(testkit::scene_from(yaml).domain.nx, 51);
  // --case X is --set parameters.case=X.
  const std::string cased = replace(kGood, "parameters: {", "parameters: {case: a, ") +
                            "variants: {case: {a: {}, b: {material.E: 7}}}\n";
  SceneOptions c;
  c.case_name = "b";
  EXPECT_DOUBLE_EQ(testkit::scene_from(cased, c).material.E, 7.0);
}

TEST(SceneLoader, MessagesQuoteLongTextBriefly) {
  // A 1 MB expression must not put 1 MB on stderr.
  SceneOptions o;
  o.overrides = {"job.displacement.u=" + std::string(1000000, 'x') + "+"};
  try {
    testkit::scene_from(kGood, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_LT(std::string(e.what()).size(), 1000u) << std::string(e.what()).substr(0, 200);
  }
}

TEST(SceneLoader, CaseOnASceneWithoutCases) {
  SceneOptions o;
  o.case_name = "c";
  try {
    testkit::scene_from(kGood, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--case c: scene '<test>' has no case variants (it has no variants)"),
              std::string::npos) << e.what();
  }
  try {
    testkit::scene_from(kGood + "variants: {model: {fem: {}}}\n", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("its variants are chosen by: model"), std::string::npos) << e.what();
  }
}

TEST(SceneLoader, FileNameThatIsNotUtf8) {
  EXPECT_THROW(load_scene_from_string(kGood, "caf\xe9.yaml"), Error);
  EXPECT_THROW(read_scene_file("caf\xe9.yaml"), Error);
}

TEST(SceneLoader, WarnsWhereTheCoupledModelIsTwoMaterials) {
  auto warnings_of = [](const std::string& yaml, std::vector<std::string> sets) {
    SceneOptions o;
    o.overrides = sets;
    return testkit::scene_from(yaml, o).warnings;
  };
  auto has = [](const std::vector<std::string>& w, const std::string& text) {
    for (const auto& line : w)
      if (line.find(text) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warnings_of(kStatic, {}).empty());
  // A micromodulus other than the E-consistent 2 E / (A delta^2) = 50 (delta = 0.2).
  EXPECT_TRUE(has(warnings_of(kStatic, {"peridynamics.micromodulus=100"}), "is 2 times the value that matches material.E (50)"));
  EXPECT_TRUE(warnings_of(kStatic, {"peridynamics.micromodulus=50"}).empty());
  // A PD region narrower than two horizons.
  EXPECT_TRUE(has(warnings_of(kStatic, {"regions.pd=[{x: [0.4, 0.7]}]"}), "less than two horizons"));
  // The FEM Poisson ratio against bond-based PD's 1/3 (plane stress).
  const std::string plate = R"(
domain: {dimension: 2, x: [0, 4], y: [0, 4], spacing: 0.5}
material: {E: 1, nu: 0.3}
regions: {pd: [{x: [1, 3], y: [1, 3]}]}
peridynamics: {m: 2}
job: {type: imposed_displacement, displacement: {u: x}}
)";
  EXPECT_TRUE(has(warnings_of(plate, {}), "material.nu = 0.3, but bond-based PD in plane stress has nu = 1/3"));
  EXPECT_TRUE(warnings_of(plate, {"material.nu=0.3333333333333333"}).empty());
  // State-based PD takes material.nu: no Poisson-ratio warning; plane strain near 1/2 warns.
  EXPECT_TRUE(warnings_of(plate, {"peridynamics.model=lps"}).empty());
  EXPECT_TRUE(has(warnings_of(plate, {"peridynamics.model=lps", "material.plane=strain", "material.nu=0.49"}),
                  "the in-plane bulk modulus is 16.7"));  // 1 / (2 (1 + nu) (1 - 2 nu)) = 16.78
  EXPECT_TRUE(warnings_of(plate, {"peridynamics.model=lps", "material.plane=strain", "material.nu=0.45"}).empty());
  // In 3D, state-based PD takes any nu (bond-based PD's 1/4 is refused otherwise); near 1/2 it warns.
  EXPECT_FALSE(has(warnings_of(kCube, {"peridynamics.model=lps", "material.nu=0.3"}), "bulk modulus"));
  EXPECT_TRUE(has(warnings_of(kCube, {"peridynamics.model=lps", "material.nu=0.49"}),
                  "in 3D with peridynamics.model: lps: the bulk modulus is 16.6"));  // 1 / (3 (1 - 2 nu)) = 16.67
  // A tolerance no double-precision residual reaches.
  EXPECT_TRUE(has(warnings_of(kStatic, {"solver.tolerance=1e-300"}), "below what double-precision residuals reach"));
}

TEST(SceneLoader, ACrackInsideThePdRegionIsAccepted) {
  const Scene s = testkit::scene_from(kCracked);
  ASSERT_EQ(s.cracks.size(), 1u);
  EXPECT_EQ(s.cracks[0].x0, 2.5);
  EXPECT_EQ(s.cracks[0].y1, 3.25);
  const Model model = build_model(s, testkit::world());
  const Families f = build_families(model, testkit::world());
  // Two rows of nodes (y = 3 and 3.5) face the crack: columns x = 2.5 ... 3.5 and
  // the bonds from the neighbouring columns that meet it are broken, as pairs.
  ASSERT_EQ(f.bonds_cut.size(), 1u);
  EXPECT_GT(f.bonds_cut[0], 0);
  EXPECT_EQ(f.broken_bonds, f.bonds_cut[0]);
  EXPECT_EQ(f.bonds_cut[0] % 2, 0) << "each PD-PD bond is broken from both of its ends";
}

// The fracture energy gives the critical stretch of the scene's model: for LPS the
// factor of kokkos_kernels/lps_law.hpp (its value is tested against the lattice in
// tests/app/test_fracture.cpp), here written out for E = 1, nu = 0.2, plane stress:
// B = 8 mu = 10 / 3, A = 2 kappa - 4 mu = -5 / 12, G0 / (s0^2 delta) =
// 3 B / (4 pi) + 9 A J / (2 pi^2) = 0.728561; bond-based 9 / (4 pi) in plane stress.
TEST(SceneLoader, FractureEnergyGivesTheCriticalStretchOfTheModel) {
  const std::string yaml = replace(replace(kCracked, "{m: 2}", "{m: 2, model: lps}"), "nu: 0.3333333333333333", "nu: 0.2") +
                           "fracture: {fracture_energy: 0.002, load_steps: 2}\n";
  const std::string statics = replace(yaml, "job: {type: imposed_displacement, displacement: {u: x}}",
                                      "job: {type: static, constraints: [{point: [0, 0], u: 0, v: 0}]}");
  const Scene lps = testkit::scene_from(statics);
  ASSERT_TRUE(lps.fracture.has_value());
  EXPECT_NEAR(lps.fracture->critical_stretch, std::sqrt(0.002 / (0.728561 * 1.0)), 1e-6);  // delta = 2 x 0.5
  const Scene bond = testkit::scene_from(replace(statics, ", model: lps", ""));
  EXPECT_NEAR(bond.fracture->critical_stretch, std::sqrt(0.002 * 4 * M_PI / 9), 1e-12);
  EXPECT_EQ(bond.fracture->dissipation_ratio, 1.0);
  // fracture.dissipation_ratio R: growth dissipates R G0 with the classical s0, and
  // energies scale as s0^2, so s0 / sqrt(R) dissipates G0 (docs/fracture.md).
  SceneOptions calibrated;
  calibrated.overrides = {"fracture.dissipation_ratio=1.44"};
  const Scene R = testkit::scene_from(replace(statics, ", model: lps", ""), calibrated);
  EXPECT_EQ(R.fracture->dissipation_ratio, 1.44);
  EXPECT_NEAR(R.fracture->critical_stretch, std::sqrt(0.002 * 4 * M_PI / 9) / 1.2, 1e-12);
}

// fracture.softening: the peak stretch from the strength (f_t / E) or the ratio
// (s0 / sqrt(k) for the linear branch, s0 / sqrt(1 + (k - 1)(t + psi)) for the
// bilinear one), the law the kernels take (kokkos_kernels/softening_law.hpp), and the
// defaults: linear; Petersson's kink (2/9 of the branch, 1/3 of the peak force).
TEST(SceneLoader, SofteningTakesItsPeakStretchFromTheStrengthOrTheRatio) {
  SceneOptions o;
  o.overrides = {"material.E=2", "fracture.softening={strength: 0.005}"};
  const Scene a = testkit::scene_from(kFracture2d, o);
  ASSERT_TRUE(a.fracture && a.fracture->softening);
  EXPECT_DOUBLE_EQ(a.fracture->softening->law.s_peak, 0.0025);
  EXPECT_DOUBLE_EQ(a.fracture->softening->law.s_final, 0.01 * 0.01 / 0.0025);  // s0 = 0.01
  EXPECT_FALSE(a.fracture->softening->law.bilinear());
  EXPECT_EQ(a.fracture->softening->tolerance, 1e-6);
  EXPECT_EQ(a.fracture->softening->max_bisection, 16);
  EXPECT_EQ(a.fracture->round_tolerance, 0.0);  // no breaking rounds to loosen
  o.overrides = {"fracture.softening={ratio: 16, tolerance: 1e-7, max_bisection: 8}"};
  const Scene b = testkit::scene_from(kFracture2d, o);
  EXPECT_DOUBLE_EQ(b.fracture->softening->law.s_peak, 0.01 / 4);
  EXPECT_DOUBLE_EQ(b.fracture->softening->law.s_final, 0.04);
  EXPECT_EQ(b.fracture->softening->tolerance, 1e-7);
  EXPECT_EQ(b.fracture->softening->max_bisection, 8);
  EXPECT_FALSE(testkit::scene_from(kFracture2d).fracture->softening);
  // Bilinear with Petersson's kink, t + psi = 5/9, at ratio k = 10: s_peak = s0 / sqrt(6),
  // the kink 2/9 of the way to 10 s_peak with the force s_peak / 3.
  o.overrides = {"fracture.softening={ratio: 10, shape: bilinear}"};
  const pd::SofteningLaw c = testkit::scene_from(kFracture2d, o).fracture->softening->law;
  EXPECT_TRUE(c.bilinear());
  EXPECT_DOUBLE_EQ(c.s_peak, 0.01 / std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(c.s_final, 10 * c.s_peak);
  EXPECT_DOUBLE_EQ(c.s_kink, c.s_peak + 2.0 / 9.0 * 9 * c.s_peak);
  EXPECT_DOUBLE_EQ(c.f_kink, c.s_peak / 3);
  o.overrides = {"material.E=2", "fracture.softening={strength: 0.005, shape: BiLinear, kink_stretch: 0.5, kink_force: 0.25}"};
  const pd::SofteningLaw d = testkit::scene_from(kFracture2d, o).fracture->softening->law;
  // s_final - s_peak = (s0^2 - s_peak^2) / (s_peak (t + psi)) = (1e-4 - 6.25e-6) / (0.0025 x 0.75) = 0.05
  EXPECT_DOUBLE_EQ(d.s_final, 0.0025 + 0.05);
  EXPECT_DOUBLE_EQ(d.s_kink, 0.0025 + 0.025);
  EXPECT_DOUBLE_EQ(d.f_kink, 0.0025 / 4);
  // Load control unless fracture.softening.control says otherwise.
  EXPECT_FALSE(testkit::scene_from(kFracture2d, o).fracture->softening->control);
  o.overrides = {"fracture.softening={ratio: 4, control: {dissipation: 3e-6}}"};
  const auto control = testkit::scene_from(kFracture2d, o).fracture->softening->control;
  ASSERT_TRUE(control);
  EXPECT_EQ(control->dissipation, 3e-6);
  EXPECT_EQ(control->steps, 2000);
  o.overrides = {"fracture.softening={ratio: 4, control: {dissipation: 1, steps: 7}}"};
  EXPECT_EQ(testkit::scene_from(kFracture2d, o).fracture->softening->control->steps, 7);
}

// `fracture.dissipation_ratio: measured` takes the R of the scene's lattice from the
// table of src/scene/measured_dissipation.cpp, which the docs quote (docs/fracture.md,
// "Calibrating s0 for growth": 2.01, 1.45, 1.31, 1.25 at m = 2, 3, 4, 5 in 2D, 1.27 at
// m = 3 in 3D; state-based at nu = 0.2 and m = 3: 1.37; state-based at other nu, in
// plane strain and at m = 2, 4); the refusals are below
// (fracture_ratio_unmeasured_*).
TEST(SceneLoader, MeasuredDissipationRatioIsTheLatticesOwn) {
  const std::string statics =
      replace(kCracked, "job: {type: imposed_displacement, displacement: {u: x}}",
              "job: {type: static, constraints: [{point: [0, 0], u: 0, v: 0}]}") +
      "fracture: {fracture_energy: 0.002, load_steps: 2, dissipation_ratio: measured}\n";
  const auto s0_of = [&](const std::vector<std::string>& overrides, double* R, std::string* lattice) {
    SceneOptions o;
    o.overrides = overrides;
    const Scene s = testkit::scene_from(statics, o);
    *R = s.fracture->dissipation_ratio;
    *lattice = s.fracture->dissipation_lattice;
    return s.fracture->critical_stretch;
  };
  double R = 0;
  std::string lattice;
  // Bond-based, plane stress: G0 = 9 E s0^2 delta / (4 pi), delta = m dx.
  for (const auto& [m, ratio] : {std::pair{2, 2.01}, std::pair{3, 1.45}, std::pair{4, 1.31}, std::pair{5, 1.25}}) {
    const double delta = m * 0.5;
    const double s0 = s0_of({"peridynamics.m=" + std::to_string(m)}, &R, &lattice);
    EXPECT_EQ(R, ratio) << "m = " << m;
    EXPECT_NEAR(s0, std::sqrt(0.002 * 4 * M_PI / (9 * delta)) / std::sqrt(ratio), 1e-12) << "m = " << m;
    EXPECT_EQ(lattice, "bond-based 2D, m = " + std::to_string(m) + ", moment-matched weights");
  }
  // Plane strain: the same lattice with another micromodulus, so the same R.
  s0_of({"peridynamics.m=3", "material.plane=strain", "material.nu=0.25"}, &R, &lattice);
  EXPECT_EQ(R, 1.45);
  // State-based at nu = 0.2 (the scenes' `pd_model: lps`), m = 3.
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.2"}, &R, &lattice);
  EXPECT_EQ(R, 1.37);
  EXPECT_EQ(lattice, "state-based 2D, m = 3, nu = 0.2, moment-matched weights");
  // At the other measured nu, and linear in between: at 0.27, 0.4 of the way from
  // 0.25 (1.400) to 0.3 (1.428).
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.3"}, &R, &lattice);
  EXPECT_EQ(R, 1.428);
  EXPECT_EQ(lattice, "state-based 2D, m = 3, nu = 0.3, moment-matched weights");
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.27"}, &R, &lattice);
  EXPECT_NEAR(R, 1.400 + 0.4 * 0.028, 1e-12);
  EXPECT_EQ(lattice, "state-based 2D, m = 3, nu = 0.27 (linear between nu = 0.25 and 0.3), moment-matched weights");
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0"}, &R, &lattice);
  EXPECT_EQ(R, 1.238);
  // Plane strain at nu is the plane-stress lattice at nu / (1 - nu) (kokkos_kernels/
  // lps_law.hpp): at 0.25 the entry of 1/3, at 0.2 that of 0.25.
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.25", "material.plane=strain"}, &R, &lattice);
  EXPECT_EQ(R, 1.445);
  EXPECT_EQ(lattice, "state-based 2D, m = 3, in-plane nu = 0.3333333333 (plane strain, nu = 0.25), moment-matched weights");
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.2", "material.plane=strain"}, &R, &lattice);
  EXPECT_EQ(R, 1.400);
  // Past nu_2D = 0.45 the entries measured in plane strain: at nu = 0.375 that of 0.6.
  s0_of({"peridynamics.m=3", "peridynamics.model=lps", "material.nu=0.375", "material.plane=strain"}, &R, &lattice);
  EXPECT_EQ(R, 1.564);
  EXPECT_EQ(lattice, "state-based 2D, m = 3, in-plane nu = 0.6 (plane strain, nu = 0.375), moment-matched weights");
  // Other horizon ratios: m = 2 at nu = 0.25, halfway from 0.2 (1.840) to 0.3 (1.968);
  // m = 4 in plane strain at 0.45 (nu_2D = 0.818, the last entry) and at 0.4 (nu_2D = 2/3,
  // two thirds of the way from 0.6 (1.341) to 0.7 (1.281)).
  s0_of({"peridynamics.m=2", "peridynamics.model=lps", "material.nu=0.25"}, &R, &lattice);
  EXPECT_NEAR(R, 1.904, 1e-12);
  EXPECT_EQ(lattice, "state-based 2D, m = 2, nu = 0.25 (linear between nu = 0.2 and 0.3), moment-matched weights");
  s0_of({"peridynamics.m=4", "peridynamics.model=lps", "material.nu=0.45", "material.plane=strain"}, &R, &lattice);
  EXPECT_EQ(R, 1.170);
  s0_of({"peridynamics.m=4", "peridynamics.model=lps", "material.nu=0.4", "material.plane=strain"}, &R, &lattice);
  EXPECT_NEAR(R, 1.341 - 2.0 / 3.0 * 0.060, 1e-12);
  EXPECT_EQ(lattice, "state-based 2D, m = 4, in-plane nu = 0.6666666667 (plane strain, nu = 0.4) (linear between nu "
                     "= 0.6 and 0.7), moment-matched weights");
  // 3D bond-based at m = 3: G0 = 6 E s0^2 delta / 5.
  SceneOptions cube;
  cube.overrides = {"peridynamics.m=3"};
  const Scene slab = testkit::scene_from(
      kCubeStatic + "fracture: {fracture_energy: 0.002, load_steps: 2, dissipation_ratio: measured}\n", cube);
  EXPECT_EQ(slab.fracture->dissipation_ratio, 1.27);
  EXPECT_NEAR(slab.fracture->critical_stretch, std::sqrt(0.002 * 5 / (6 * 0.375)) / std::sqrt(1.27), 1e-12);
  EXPECT_EQ(slab.fracture->dissipation_lattice, "bond-based 3D, m = 3, moment-matched weights");
  // A number is taken as given, with no lattice named.
  s0_of({"fracture.dissipation_ratio=1.5"}, &R, &lattice);
  EXPECT_EQ(R, 1.5);
  EXPECT_TRUE(lattice.empty());
}

TEST(SceneLoader, HorizonAsDelta) {
  const Scene s = testkit::scene_from(replace(kGood, "{m: 3}", "{delta: 0.05}"));
  EXPECT_NEAR(s.peridynamics->m, 2.5, 1e-12);
}

struct BadScene {
  const char* name;
  std::string yaml;
  std::vector<std::string> overrides;
  const char* message;  // must appear in the error
};

class MalformedScene : public ::testing::TestWithParam<BadScene> {};

TEST_P(MalformedScene, FailsWithAClearMessage) {
  const BadScene& bad = GetParam();
  SceneOptions o;
  o.overrides = bad.overrides;
  try {
    const Scene s = testkit::scene_from(bad.yaml, o);
    // Some problems are found when the model or the constraints are built.
    // Some problems are found when the model, its families (cracks) or the
    // constraints are built.
    const Model model = build_model(s, testkit::world());
    build_families(model, testkit::world());
    if (s.job == JobType::Static) build_boundary_conditions(s, model);
    FAIL() << "no error for " << bad.name;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos)
        << bad.name << ": got \"" << e.what() << "\"";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedScene,
    ::testing::Values(
        BadScene{"empty", "", {}, "is empty"},
        // 3D: what it needs and what it does not do yet (issue #12).
        BadScene{"cube_without_z", replace(kCube, "z: [0, 1], ", ""), {}, "'domain.z' is missing"},
        BadScene{"cube_region_without_z", replace(kCube, ", z: [0.25, 0.75]", ""), {}, "'regions.pd[0].z' is missing"},
        BadScene{"cube_region_outside", kCube, {"regions.pd=[{x: [0.25, 0.75], y: [0.25, 0.75], z: [0.5, 1.5]}]"}, "'regions.pd[0]': the PD region x in [0.25, 0.75], y in [0.25, 0.75], z in [0.5, 1.5] lies outside the domain"},
        BadScene{"cube_nu", kCube, {"material.nu=0.3"}, "'material.nu': bond-based PD in 3D has nu = 1/4, got 0.3"},
        BadScene{"cube_traction_segment", kCubeStatic, {"job.tractions=[{segment: [[0, 0, 1], [1, 0, 1]], tx: 1}]"}, "segments select nodes in 2D; in 3D give a box"},
        BadScene{"cube_traction_not_flat", kCubeStatic, {"job.tractions=[{box: {x: [0, 1], y: [0, 1], z: [0.5, 1]}, tz: 1}]"}, "in 3D a traction acts on a face: give a 'box' flat in exactly one axis"},
        BadScene{"cube_traction_edge", kCubeStatic, {"job.tractions=[{box: {x: [0, 1], y: [1, 1], z: [1, 1]}, tz: 1}]"}, "flat in exactly one axis"},
        BadScene{"cube_traction_point", kCubeStatic, {"job.tractions=[{point: [1, 1, 1], tz: 1}]"}, "in 3D a traction acts on a face"},
        BadScene{"cube_traction_one_row", kCubeStatic, {"job.tractions=[{box: {x: [0, 1], y: [0.99, 1.0], z: [1, 1]}, tz: 1}]"}, "a traction needs a face covering at least one grid cell (9 node(s) selected)"},
        BadScene{"cube_traction_no_force", kCubeStatic, {"job.tractions=[{box: {x: [0, 1], y: [0, 1], z: [1, 1]}}]"}, "a traction needs one or more of 'tx', 'ty', 'tz'"},
        BadScene{"cube_segment", kCubeStatic, {"job.loads=[{segment: [[0, 0, 0], [1, 0, 0]], fx: 1}]"}, "segments select nodes in 2D; in 3D give a box"},
        BadScene{"cube_point_of_two", kCubeStatic, {"job.loads=[{point: [1, 1], fx: 1}]"}, "'job.loads[0].point': expected 3 coordinate(s), got 2"},
        BadScene{"cube_point_off_grid", kCubeStatic, {"job.loads=[{point: [1, 1, 0.3], fx: 1}]"}, "no node at (1, 1, 0.3)"},
        BadScene{"cube_geometric", kCubeStatic, {"solver.preconditioner=geometric"}, "'solver.preconditioner': the geometric hierarchy coarsens 2D grids"},
        BadScene{"cube_free_rotation", kCubeStatic, {"job.constraints=[{box: {x: [0, 0], y: [0, 1], z: [0, 0]}, u: 0, v: 0, w: 0}]"}, "the rigid-body rotation about y is free"},
        BadScene{"cube_load_without_force", kCubeStatic, {"job.loads=[{point: [1, 1, 1]}]"}, "a load needs one or more of 'fx', 'fy', 'fz'"},
        BadScene{"cube_lps_large_m", kCube, {"peridynamics.model=lps", "peridynamics.m=3.5"}, "model: lps in 3D supports horizon ratios m <= 3, got m = 3.5"},
        BadScene{"cube_zone_without_z", kCube, {"material.zones=[{x: [0, 0.5], y: [0, 1], E: 2}]"}, "'material.zones[0].z' is missing"},
        BadScene{"cube_zones_overlap", kCube, {"material.zones=[{x: [0, 0.5], y: [0, 1], z: [0, 0.5], E: 2}, {x: [0.25, 1], y: [0, 1], z: [0.25, 1], E: 3}]"}, "'material.zones[1]': overlaps material.zones[0]"},
        BadScene{"cube_cutout_without_z", kCube, {"domain.cutouts=[{x: [0, 0.5], y: [0, 0.5]}]"}, "'domain.cutouts[0].z' is missing"},
        BadScene{"cube_cutout_off_grid", kCube, {"domain.cutouts=[{x: [0, 0.5], y: [0, 0.5], z: [0, 0.3]}]"}, "'domain.cutouts[0]': a cut-out's faces must lie on grid planes (spacing 0.125 from x = 0, y = 0, z = 0)"},
        BadScene{"cube_cutout_outside", kCube, {"domain.cutouts=[{x: [0, 0.5], y: [0, 0.5], z: [0.5, 1.5]}]"}, "'domain.cutouts[0]': the cut-out x in [0, 0.5], y in [0, 0.5], z in [0.5, 1.5] lies outside the domain"},
        BadScene{"cube_cutout_everything", kCube, {"domain.cutouts=[{x: [0, 1], y: [0, 1], z: [0, 0.5]}, {x: [0, 1], y: [0, 1], z: [0.5, 1]}]"}, "'domain.cutouts': the cut-outs take out the whole domain"},
        BadScene{"cube_cutout_zone", kCube, {"domain.cutouts=[{x: [0, 0.25], y: [0, 1], z: [0, 0.25]}]", "material.zones=[{x: [0, 0.5], y: [0, 1], z: [0.125, 0.5], E: 2}]"}, "'material.zones[0]': overlaps domain.cutouts[0]"},
        // A 3D crack is a segment in x-y through the whole thickness: through the FEM
        // cells above and below the PD box here.
        BadScene{"cube_crack_of_three", kCube, {"cracks=[{segment: [[0.3, 0.5, 0.5], [0.6, 0.5, 0.5]]}]"}, "'cracks[0].segment[0]': in 3D a crack's segment is drawn in x-y"},
        BadScene{"cube_crack_through_fem", kCube, {"cracks=[{segment: [[0.4, 0.5625], [0.6, 0.5625]]}]"}, "the crack runs through the finite element with lower-left node (0.375, 0.5, 0)"},
        BadScene{"cube_thickness", kCube, {"material.thickness=2"}, "unknown scene key 'material.thickness'"},
        BadScene{"cube_nodes_of_two", replace(kCube, "spacing: 0.125", "nodes: [9, 9]"), {}, "'domain.nodes': expected [nx, ny, nz]"},
        BadScene{"cube_not_cubic", replace(kCube, "spacing: 0.125", "nodes: [9, 9, 5]"), {}, "the grid must be square (dx = dy = dz)"},
        BadScene{"parameter_z", kCube + "parameters: {z: 1}\n", {}, "x, y and z are reserved for coordinates"},
        // State-based PD (peridynamics.model: lps): what it does not do yet, and its limits.
        BadScene{"lps_unknown_model", kStatic, {"peridynamics.model=ordinary"}, "'peridynamics.model': unknown model 'ordinary' (expected bond or lps)"},
        BadScene{"lps_micromodulus", kStatic, {"peridynamics.model=lps", "peridynamics.micromodulus=5"}, "'peridynamics.micromodulus': only with model: bond"},
        BadScene{"lps_zones_1d", kStatic, {"peridynamics.model=lps", "material.zones=[{x: [0, 0.5], E: 2}]"}, "'material.zones': not available with peridynamics.model: lps in 1D"},
        BadScene{"lps_large_m", kStatic, {"peridynamics.model=lps", "peridynamics.m=7"}, "model: lps supports horizon ratios m <= 6, got m = 7"},
        BadScene{"lps_nu_half", kCracked, {"peridynamics.model=lps", "material.nu=0.5", "material.plane=strain"}, "'material.nu': must lie in (-1, 0.5), got 0.5"},
        BadScene{"fracture_imposed", kGood + "fracture: {critical_stretch: 0.01, load_steps: 2}\n", {}, "'fracture': bonds break under load: it needs job.type: static"},
        BadScene{"coarsening_zero", kFracture2d, {"regions.fem_coarsening=0"}, "'regions.fem_coarsening': the cells per coarse element side, a whole number from 1 (no coarsening) to 64, got 0"},
        BadScene{"coarsening_fraction", kFracture2d, {"regions.fem_coarsening=2.5"}, "a whole number from 1 (no coarsening) to 64, got 2.5"},
        BadScene{"coarsening_imposed", kCracked, {"regions.fem_coarsening=2"}, "'regions.fem_coarsening': only static jobs solve a system"},
        BadScene{"coarsening_geometric", kFracture2d, {"regions.fem_coarsening=2", "solver.preconditioner=geometric"}, "'solver.preconditioner': the geometric multigrid coarsens the fine grid"},
        BadScene{"coarsening_matrix", kFracture2d, {"regions.fem_coarsening=2", "output.matrix=true"}, "'output.matrix': not with regions.fem_coarsening"},
        BadScene{"fracture_no_pd", kFracture, {"regions.pd=[]"}, "'fracture': the scene has no PD region"},
        BadScene{"fracture_s0_and_g0", kFracture, {"fracture.fracture_energy=1"}, "give exactly one of 'critical_stretch' (s0) or 'fracture_energy' (G0)"},
        BadScene{"fracture_s0_negative", kFracture, {"fracture.critical_stretch=-1"}, "'fracture.critical_stretch': must be a positive number, got -1"},
        BadScene{"fracture_g0_zero", replace(kFracture, "critical_stretch: 0.01", "fracture_energy: 0"), {}, "'fracture.fracture_energy': must be a positive number, got 0"},
        BadScene{"fracture_ratio_with_s0", kFracture, {"fracture.dissipation_ratio=1.5"}, "'fracture.dissipation_ratio': it calibrates the s0 that follows from 'fracture_energy'"},
        BadScene{"fracture_ratio_zero", replace(kFracture, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=0"}, "'fracture.dissipation_ratio': the energy a growing crack dissipates per unit area over G0 must lie in (0, 10], got 0"},
        BadScene{"fracture_ratio_unmeasured_m", replace(kFracture2d, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=measured", "peridynamics.m=6"}, "'fracture.dissipation_ratio': no R was measured for this lattice; fempd has it for bond-based 2D, m = 2;"},
        BadScene{"fracture_ratio_unmeasured_weights", replace(kFracture2d, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=measured", "peridynamics.partial_volume=hhb"}, "no R was measured for this lattice"},
        BadScene{"fracture_ratio_unmeasured_nu", replace(kFracture2d, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=measured", "peridynamics.model=lps", "peridynamics.m=3", "material.nu=-0.2"}, "state-based 2D, m = 2, nu in [0, 0.6]; state-based 2D, m = 3, nu in [0, 0.65]; state-based 2D, m = 4, nu in [0, 0.8181818182] (moment-matched weights, no surface correction; a 2D state-based lattice's nu is its in-plane one: nu in plane stress, nu / (1 - nu) in plane strain). Measure it with benchmarks/growth_dissipation.py"},
        BadScene{"fracture_ratio_unmeasured_plane_strain", replace(kFracture2d, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=measured", "peridynamics.model=lps", "peridynamics.m=3", "material.nu=0.4", "material.plane=strain"}, "no R was measured for this lattice"},
        BadScene{"fracture_ratio_unmeasured_lps_m5", replace(kFracture2d, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=measured", "peridynamics.model=lps", "peridynamics.m=5", "material.nu=0.2"}, "no R was measured for this lattice"},
        BadScene{"softening_no_map", kFracture2d, {"fracture.softening=3"}, "'fracture.softening': must be a map"},
        BadScene{"softening_both", kFracture2d, {"fracture.softening={strength: 0.001, ratio: 4}"}, "'fracture.softening': give exactly one of 'strength'"},
        BadScene{"softening_neither", kFracture2d, {"fracture.softening={tolerance: 1e-6}"}, "'fracture.softening': give exactly one of 'strength'"},
        BadScene{"softening_strong", kFracture2d, {"fracture.softening={strength: 0.02}"}, "'fracture.softening.strength': 0.02 gives a peak stretch 0.02 (strength / E) at or above the brittle bond's s0 = 0.01"},
        BadScene{"softening_strength_negative", kFracture2d, {"fracture.softening={strength: -1}"}, "'fracture.softening.strength': must be a positive number, got -1"},
        BadScene{"softening_ratio_one", kFracture2d, {"fracture.softening={ratio: 1}"}, "'fracture.softening.ratio': the broken bond's stretch over its peak stretch must lie in (1, 1e6], got 1"},
        BadScene{"softening_tolerance", kFracture2d, {"fracture.softening={ratio: 4, tolerance: 0}"}, "'fracture.softening.tolerance': must lie in (0, 1), got 0"},
        BadScene{"softening_bisection", kFracture2d, {"fracture.softening={ratio: 4, max_bisection: 0.5}"}, "'fracture.softening.max_bisection'"},
        BadScene{"softening_lps", kFracture2d, {"fracture.softening={ratio: 4}", "peridynamics.model=lps"}, "'fracture.softening': bond-based PD only"},
        BadScene{"softening_most_stretched", kFracture2d, {"fracture.softening={ratio: 4}", "fracture.break=most_stretched"}, "fracture.break: most_stretched does not apply"},
        BadScene{"softening_shape", kFracture2d, {"fracture.softening={ratio: 4, shape: exponential}"}, "'fracture.softening.shape': must be 'linear' or 'bilinear', got 'exponential'"},
        BadScene{"softening_kink_linear", kFracture2d, {"fracture.softening={ratio: 4, kink_force: 0.5}"}, "'fracture.softening.kink_force': a kink belongs to a bilinear branch; add shape: bilinear"},
        BadScene{"softening_kink_stretch", kFracture2d, {"fracture.softening={ratio: 4, shape: bilinear, kink_stretch: 1}"}, "'fracture.softening.kink_stretch': where the kink lies on the softening branch, as a fraction of the way from the peak stretch to the stretch that breaks the bond; must lie in (0, 1), got 1"},
        BadScene{"softening_control_not_map", kFracture2d, {"fracture.softening={ratio: 4, control: dissipation}"}, "'fracture.softening.control': must be a map with 'dissipation'"},
        BadScene{"softening_control_no_dissipation", kFracture2d, {"fracture.softening={ratio: 4, control: {steps: 5}}"}, "'fracture.softening.control': must be a map with 'dissipation'"},
        BadScene{"softening_control_dissipation", kFracture2d, {"fracture.softening={ratio: 4, control: {dissipation: -1}}"}, "'fracture.softening.control.dissipation': the energy a step dissipates; must be a positive number, got -1"},
        BadScene{"softening_control_steps", kFracture2d, {"fracture.softening={ratio: 4, control: {dissipation: 1, steps: 0}}"}, "'fracture.softening.control.steps': the most dissipation-controlled steps; must be between 1 and 100000, got 0"},
        BadScene{"softening_control_unknown", kFracture2d, {"fracture.softening={ratio: 4, control: {dissipation: 1, step: 3}}"}, "unknown scene key 'fracture.softening.control.step' (did you mean 'steps'?)"},
        BadScene{"softening_control_grow_pd", kFracture2d, {"fracture.softening={ratio: 4, control: {dissipation: 1}}", "fracture.grow_pd={strain: 0.5}"}, "'fracture.softening.control': not with fracture.grow_pd yet"},
        BadScene{"softening_kink_force", kFracture2d, {"fracture.softening={ratio: 4, shape: bilinear, kink_force: 0}"}, "'fracture.softening.kink_force': the force at the kink over the peak force; must lie in (0, 1), got 0"},
        BadScene{"softening_round_tolerance", kFracture2d, {"fracture.softening={ratio: 4}", "fracture.round_tolerance=1e-6"}, "'fracture.round_tolerance': softening bonds take Newton solves"},
        BadScene{"fracture_ratio_large", replace(kFracture, "critical_stretch: 0.01", "fracture_energy: 1"), {"fracture.dissipation_ratio=11"}, "must lie in (0, 10], got 11"},
        BadScene{"fracture_no_steps", replace(kFracture, ", load_steps: 4", ""), {}, "give exactly one of 'load_steps' (a count) or 'load_factors' (a list)"},
        BadScene{"fracture_zero_steps", kFracture, {"fracture.load_steps=0"}, "'fracture.load_steps': must be between 1 and 100000, got 0"},
        BadScene{"fracture_empty_factors", replace(kFracture, "load_steps: 4", "load_factors: []"), {}, "'fracture.load_factors': the list is empty"},
        BadScene{"fracture_decreasing", replace(kFracture, "load_steps: 4", "load_factors: [0.5, 0.25]"), {}, "must be positive and increasing; entry 1 is 0.25"},
        BadScene{"fracture_break_rule", kFracture, {"fracture.break=sometimes"}, "'fracture.break': must be 'all' or 'most_stretched', got 'sometimes'"},
        BadScene{"fracture_zero_rounds", kFracture, {"fracture.max_rounds=0"}, "'fracture.max_rounds': must be between 1 and 1000000, got 0"},
        BadScene{"fracture_output_every", kFracture, {"fracture.output_every=0"}, "'fracture.output_every': must be between 1 and 100000, got 0"},
        BadScene{"fracture_fraction", kFracture, {"fracture.failure_fraction=1.5"}, "'fracture.failure_fraction': must lie in (0, 1), got 1.5"},
        BadScene{"grow_pd_1d", kFracture, {"fracture.grow_pd={}"}, "'fracture.grow_pd': only in 2D and 3D scenes"},
        BadScene{"grow_pd_not_map", kFracture2d, {"fracture.grow_pd=yes"}, "'fracture.grow_pd': must be a map, e.g. {strain: 0.5, margin: 2}"},
        BadScene{"grow_pd_strain_zero", kFracture2d, {"fracture.grow_pd={strain: 0}"}, "'fracture.grow_pd.strain': the share of the critical stretch (of the peak stretch with fracture.softening) at which a finite element turns PD must lie in (0, 1], got 0"},
        BadScene{"grow_pd_strain_above_one", kFracture2d, {"fracture.grow_pd={strain: 1.5}"}, "'fracture.grow_pd.strain': the share of the critical stretch (of the peak stretch with fracture.softening) at which a finite element turns PD must lie in (0, 1], got 1.5"},
        BadScene{"grow_pd_exclude_not_list", kFracture2d, {"fracture.grow_pd={exclude: {x: [0, 1], y: [0, 1]}}"}, "'fracture.grow_pd.exclude': expected a list of boxes where the PD region may not grow"},
        BadScene{"grow_pd_exclude_outside", kFracture2d, {"fracture.grow_pd={exclude: [{x: [0, 1], y: [0, 99]}]}"}, "'fracture.grow_pd.exclude[0]': the box kept FEM x in [0, 1], y in [0, 99] lies outside the domain"},
        BadScene{"grow_pd_margin", kFracture2d, {"fracture.grow_pd={margin: -1}"}, "'fracture.grow_pd.margin': the horizons around a strained element that turn PD with it must lie in (0, 100], got -1"},
        BadScene{"grow_pd_unknown_key", kFracture2d, {"fracture.grow_pd={strain: 0.5, margins: 2}"}, "fracture.grow_pd.margins"},
        BadScene{"round_tolerance_zero", kFracture, {"fracture.round_tolerance=0"}, "'fracture.round_tolerance': must lie in (0, 1), got 0"},
        BadScene{"round_tolerance_below_solver", kFracture, {"fracture.round_tolerance=1e-12"}, "'fracture.round_tolerance': 1e-12 is below solver.tolerance (1e-10)"},
        BadScene{"round_tolerance_direct", kFracture, {"fracture.round_tolerance=1e-6", "solver.type=direct"}, "'fracture.round_tolerance': it is the tolerance of iterative re-solves"},
        BadScene{"round_tolerance_most", kFracture, {"fracture.round_tolerance=1e-6", "fracture.break=most_stretched"}, "'fracture.round_tolerance': only with fracture.break: all"},
        BadScene{"fracture_step_warning", kFracture, {"fracture.step_warning_fraction=0"}, "'fracture.step_warning_fraction': must lie in (0, 1], got 0"},
        BadScene{"crack_in_fem", kCracked, {"cracks=[{segment: [[0.25, 0.25], [0.75, 0.3]]}]"},
                 "'cracks[0].segment': the crack runs through the finite element with lower-left node (0, 0)"},
        BadScene{"crack_near_fem", kCracked, {"cracks=[{segment: [[1, 3.25], [2, 3.25]]}]"},
                 "'cracks[0].segment': the crack cuts 2 bond(s) between a PD node and a FEM node; elements do not break"},
        BadScene{"crack_cuts_nothing", kCracked, {"cracks=[{segment: [[2.5, 3.25], [3.5, 3.25]]}, {segment: [[10, 10], [11, 10]]}]"},
                 "'cracks[1].segment': the crack cuts no bond"},
        BadScene{"crack_isolates_node", kCracked,
                 {"peridynamics.m=1", "peridynamics.partial_volume=fa",
                  "cracks=[{segment: [[2.75, 2.75], [3.25, 2.75]]}, {segment: [[3.25, 2.75], [3.25, 3.25]]}, "
                  "{segment: [[3.25, 3.25], [2.75, 3.25]]}, {segment: [[2.75, 3.25], [2.75, 2.75]]}]"},
                 "the cracks break every bond of the PD node at (3, 3)"},
        BadScene{"crack_1d", kGood + "cracks: [{segment: [[0.6], [0.7]]}]\n", {}, "'cracks': pre-cracks need a 2D domain"},
        BadScene{"crack_no_pd", kCracked, {"regions.pd=[]"}, "'cracks': the scene has no PD region"},
        BadScene{"crack_zero_length", kCracked, {"cracks=[{segment: [[2.5, 3.25], [2.5, 3.25]]}]"}, "the crack's two ends coincide"},
        BadScene{"crack_not_a_list", kCracked, {"cracks=5"}, "'cracks': expected a list of cracks"},
        BadScene{"crack_three_coordinates", kCracked, {"cracks=[{segment: [[2.5, 3.25, 0], [3.5, 3.25]]}]"},
                 "'cracks[0].segment[0]': expected 2 coordinate(s), got 3"},
        BadScene{"loadall_hang", ",#", {}, "is empty"},  // yaml-cpp's LoadAll loops forever on it (fuzzing)
        BadScene{"decimal_comma", kGood, {"material.E=2,5"}, "scene key 'material.E': '2,5' holds 2 comma-separated values"},
        BadScene{"decimal_comma_load", kStatic, {"job.loads.0.fx=0,5"}, "'job.loads[0].fx': '0,5' holds 2 comma-separated values"},
        BadScene{"decimal_comma_field", kGood, {"job.displacement.u=0,01*x"}, "'job.displacement.u': '0,01*x' holds 2"},
        BadScene{"duplicate_key", replace(kGood, "material: {E: 1, area: 1}", "material: {E: 1, area: 1, E: 5}"), {}, "key 'material.E' is given twice"},
        BadScene{"duplicate_section", kGood + "material: {E: 2}\n", {}, "key 'material' is given twice"},
        BadScene{"two_documents", kGood + "---\nmaterial: {E: 2}\n", {}, "holds 2 YAML documents"},
        BadScene{"alias_bomb_in_belos", kStatic + "solver:\n  belos:\n" + [] {
          std::string b, y = alias_bomb();
          for (size_t at = 0, nl; at < y.size(); at = nl + 1) nl = y.find('\n', at), b += "    " + y.substr(at, nl - at + 1);
          return b; }(), {}, "YAML nodes once aliases are expanded"},
        BadScene{"alias_bomb_top", kGood + alias_bomb(), {}, "YAML nodes once aliases are expanded"},
        BadScene{"deep_brackets", kGood + "deep: " + std::string(200, '[') + std::string(200, ']') + "\n", {}, "brackets nested deeper than 64 levels"},
        BadScene{"not_utf8_value", kGood, {"parameters.label=caf\xe9"}, "is not valid UTF-8 text"},
        BadScene{"not_utf8_key", kGood + "caf\xe9: 1\n", {}, "is not a plain UTF-8 name"},
        BadScene{"pd_box_without_node", replace(kGood, "[{x: [0.5, 1.0]}]", "[{x: [0.505, 0.515]}]"), {}, "'regions.pd[0]': the PD region contains no node of the grid"},
        BadScene{"far_from_origin", replace(kGood, "x: [0, 1], nodes: 51", "x: [1e15, 1.00000000000001e15], spacing: 0.25"), {"regions.pd=[]"}, "move the domain nearer the origin"},
        BadScene{"subnormal_E", kGood, {"material.E=1e-320"}, "below the smallest normal double"},
        BadScene{"subnormal_E_expression", kGood, {"material.E=1e-300 * 1e-20"}, "below the smallest normal double"},
        BadScene{"subnormal_zone", kGood, {"material.zones=[{x: [0.1, 0.2], E: 1e-310}]"}, "'material.zones[0].E'"},
        BadScene{"long_expression", kGood, {"job.displacement.u=" + std::string(100000, '(')}, "(100000 characters)"},

        BadScene{"broken_yaml", "domain: [1, 2\n", {}, "not valid YAML"},
        BadScene{"top_level_list", "- 1\n- 2\n", {}, "top level must be a map"},
        BadScene{"missing_domain", replace(kGood, "domain:", "domainx:"), {}, "'domain' is missing"},
        BadScene{"unknown_key", kGood + "solver: {tolerence: 1e-9}\n", {}, "unknown scene key 'solver.tolerence' (did you mean 'tolerance'?)"},
        BadScene{"misspelt_top", kGood + "ouptut: {csv: true}\n", {}, "unknown scene key 'ouptut' (did you mean 'output'?)"},
        BadScene{"unknown_set", kGood, {"material.Young=1"}, "unknown scene key 'material.Young'"},
        BadScene{"set_without_value", kGood, {"material.E"}, "expected key.path=value"},
        BadScene{"wrong_type_E", kGood, {"material.E=soft"}, "scene key 'material.E': expected a number or an expression"},
        BadScene{"list_for_number", kGood, {"material.E=[1, 2]"}, "scene key 'material.E': expected a number, got a list"},
        BadScene{"negative_E", kGood, {"material.E=-1"}, "'material.E': must be positive"},
        BadScene{"zero_area", kGood, {"material.area=0"}, "'material.area': must be positive"},
        BadScene{"huge_number", kGood, {"material.E=1e400"}, "out of the range"},
        BadScene{"nan", kGood, {"material.E=nan"}, "material.E"},
        BadScene{"bad_dimension", kGood, {"domain.dimension=4"}, "must be 1, 2 or 3"},
        BadScene{"fractional_dimension", kGood, {"domain.dimension=1.5"}, "expected a whole number"},
        BadScene{"reversed_range", kGood, {"domain.x=[1, 0]"}, "'domain.x': max 0 must exceed min 1"},
        BadScene{"range_of_three", kGood, {"domain.x=[0, 1, 2]"}, "expected [min, max]"},
        BadScene{"spacing_and_nodes", kGood, {"domain.spacing=0.02"}, "exactly one of 'spacing' or 'nodes'"},
        BadScene{"zero_spacing", replace(kGood, "nodes: 51", "spacing: 0"), {}, "'domain.spacing': must be positive"},
        BadScene{"negative_spacing", replace(kGood, "nodes: 51", "spacing: -0.1"), {}, "'domain.spacing': must be positive"},
        BadScene{"spacing_not_dividing", replace(kGood, "nodes: 51", "spacing: 0.03"), {}, "not a whole number of spacings"},
        BadScene{"too_many_nodes", replace(kGood, "nodes: 51", "spacing: 1e-12"), {}, "nodes"},
        BadScene{"one_node", kGood, {"domain.nodes=1"}, "'domain.nodes': must be between 2"},
        BadScene{"negative_nodes", kGood, {"domain.nodes=-5"}, "'domain.nodes': must be between 2"},
        BadScene{"horizon_below_spacing", kGood, {"peridynamics.m=0.5"}, "below the grid spacing"},
        BadScene{"delta_below_spacing", replace(kGood, "{m: 3}", "{delta: 0.01}"), {}, "below the grid spacing"},
        BadScene{"m_and_delta", replace(kGood, "{m: 3}", "{m: 3, delta: 0.06}"), {}, "exactly one of 'm'"},
        BadScene{"no_peridynamics", replace(kGood, "peridynamics: {m: 3}", ""), {}, "'peridynamics' is missing"},
        BadScene{"bad_rule", kGood, {"peridynamics.partial_volume=magic"}, "unknown partial-volume rule 'magic'"},
        BadScene{"negative_micromodulus", kGood, {"peridynamics.micromodulus=-3"}, "'peridynamics.micromodulus': must be positive"},
        BadScene{"pd_outside_bar", replace(kGood, "[0.5, 1.0]", "[0.5, 1.2]"), {}, "regions.pd[0]': the PD region x in [0.5, 1.2] lies outside the domain"},
        BadScene{"zone_outside", kGood, {"material.zones=[{x: [0.5, 1.5], E: 2}]"}, "'material.zones[0]': the material zone x in [0.5, 1.5] lies outside the domain"},
        BadScene{"zones_overlap", kGood, {"material.zones=[{x: [0.2, 0.6], E: 2}, {x: [0.5, 0.8], E: 3}]"}, "'material.zones[1]': overlaps material.zones[0]; zones must not overlap"},
        BadScene{"zone_negative_E", kGood, {"material.zones=[{x: [0.2, 0.6], E: -2}]"}, "'material.zones[0].E': must be positive"},
        BadScene{"zone_without_E", kGood, {"material.zones=[{x: [0.2, 0.6]}]"}, "material.zones[0].E"},
        BadScene{"zones_not_list", kGood, {"material.zones=3"}, "'material.zones': expected a list of boxes with E"},
        BadScene{"pd_reversed", replace(kGood, "[0.5, 1.0]", "[0.8, 0.6]"), {}, "regions.pd[0].x': max"},
        BadScene{"pd_not_list", replace(kGood, "[{x: [0.5, 1.0]}]", "everything"), {}, "expected a list of boxes or 'all'"},
        BadScene{"expression_does_not_parse", kGood, {"job.displacement.u=a0 * (x"}, "job.displacement.u': cannot parse expression"},
        BadScene{"expression_unknown_name", kGood, {"job.displacement.u=b0 * x"}, "job.displacement.u': cannot parse"},
        BadScene{"unknown_job", kGood, {"job.type=dynamic"}, "'job.type': must be 'imposed_displacement' or 'static'"},
        BadScene{"missing_displacement", replace(kGood, ", displacement: {u: \"a0 * x^gamma\"}", ""), {}, "'job.displacement' is missing"},
        BadScene{"reserved_parameter", kGood, {"parameters.x=1"}, "reserved for coordinates"},
        BadScene{"bad_parameter_name", kGood, {"parameters.2a=1"}, "not a valid parameter name"},
        BadScene{"unknown_variant", kGood + "variants: {gamma: {a: {material.E: 2}}}\n", {}, "scene key 'parameters.gamma': unknown variant '3' (the scene has: a)"},
        BadScene{"parameters_not_a_map_with_variants", replace(kGood, "parameters: {a0: 0.01, gamma: 3, half: gamma / 2}", "parameters: 5") + "variants: {model: {fem: {}}}\n", {}, "scene key 'parameters' must be a map"},
        BadScene{"huge_list_index", kStatic, {"job.loads.99999999999999999999.fx=1"}, "is not an index of the list"},
        BadScene{"variant_without_selector", kGood + "variants: {model: {fem: {}}}\n", {}, "scene key 'parameters.model' is missing: it selects one of the variants (fem)"},
        BadScene{"variant_bad_override", replace(kGood, "parameters: {", "parameters: {grid: g, ") + "variants: {grid: {g: {material.Ee: 2}}}\n", {}, "unknown scene key 'material.Ee'"},
        BadScene{"v_in_1d", kGood, {"job.displacement.v=0"}, "unknown scene key 'job.displacement.v'"},
        BadScene{"unconstrained_static", replace(kStatic, "constraints: [{point: [0], u: 0}]", "constraints: []"), {}, "not enough constraints: the rigid-body translation along x is free"},
        BadScene{"no_node_at_point", replace(kStatic, "point: [1], fx", "point: [0.95], fx"), {}, "'job.loads[0].point': no node at (0.95)"},
        BadScene{"point_outside", replace(kStatic, "point: [1], fx", "point: [3], fx"), {}, "lies outside the domain"},
        BadScene{"conflicting_constraints", replace(kStatic, "[{point: [0], u: 0}]", "[{point: [0], u: 0}, {point: [0], u: 1}]"), {}, "conflicting constraints on node 0"},
        BadScene{"constraint_without_value", replace(kStatic, "{point: [0], u: 0}", "{point: [0]}"), {}, "a constraint needs 'u'"},
        BadScene{"point_and_box", replace(kStatic, "{point: [0], u: 0}", "{point: [0], box: {x: [0, 1]}, u: 0}"), {}, "exactly one of 'point', 'segment' or 'box'"},
        BadScene{"point_wrong_arity", replace(kStatic, "{point: [0], u: 0}", "{point: [0, 1], u: 0}"), {}, "expected 1 coordinate(s), got 2"},
        BadScene{"bad_solver_type", kStatic, {"solver.type=magic"}, "'solver.type': must be 'iterative' or 'direct'"},
        BadScene{"bad_tolerance", kStatic, {"solver.tolerance=2"}, "'solver.tolerance': must lie in (0, 1)"},
        BadScene{"bad_max_iterations", kStatic, {"solver.max_iterations=0.5"}, "'solver.max_iterations'"},
        BadScene{"belos_not_map", kStatic, {"solver.belos=3"}, "must be maps"},
        BadScene{"zero_area_plate", R"(
domain: {dimension: 2, x: [0, 4], y: [0, 0], spacing: 1}
material: {E: 1}
job: {type: imposed_displacement, displacement: {u: x}}
)", {}, "'domain.y': max 0 must exceed min 0"},
        BadScene{"nu_out_of_range_2d", R"(
domain: {dimension: 2, x: [0, 4], y: [0, 2], spacing: 1}
material: {E: 1, nu: 0.5}
job: {type: imposed_displacement, displacement: {u: x}}
)", {}, "'material.nu': must lie in (-1, 0.5)"}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

// The default preconditioner follows the scene (src/scene/scene_loader.cpp, read_solver):
// ILU in 1D, the geometric multigrid on intact plates, MueLu where bonds are cut or break.
TEST(SceneLoader, TheDefaultPreconditionerFollowsTheScene) {
  const std::string plate = R"(
domain: {dimension: 2, x: [0, 6], y: [0, 6], spacing: 0.5}
material: {E: 1, nu: 0.3333333333333333, plane: stress}
regions: {pd: [{x: [1.5, 4.5], y: [1.5, 4.5]}]}
peridynamics: {m: 3}
job:
  type: static
  constraints: [{segment: [[0, 0], [6, 0]], u: 0, v: 0}]
  tractions: [{segment: [[0, 6], [6, 6]], ty: 1}]
)";
  EXPECT_EQ(testkit::scene_from(kStatic).solver.preconditioner, "RILUK");
  EXPECT_EQ(testkit::scene_from(plate).solver.preconditioner, "geometric");
  EXPECT_EQ(testkit::scene_from(plate + "cracks: [{segment: [[2.25, 3.25], [3.75, 3.25]]}]\n").solver.preconditioner,
            "MueLu");
  SceneOptions named;
  named.overrides = {"solver.preconditioner=RELAXATION"};
  EXPECT_EQ(testkit::scene_from(plate, named).solver.preconditioner, "RELAXATION");
}
