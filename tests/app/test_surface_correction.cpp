// peridynamics.surface_correction: energy (kokkos_kernels/surface_correction.hpp) through
// whole runs, at 1-4 ranks: the energy of uniform strains against the continuum's
// (exact in 1D, closer in 2D and 3D), a cut-out's faces corrected as the domain's, the
// Table 1 plate in bending against the finite elements, an interior PD box untouched,
// and the scenes it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "beam3d_support.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

// u . K u / 2 from an imposed run's nodal forces (rank 0's table; 0 elsewhere).
double stored_energy(const RunResult& r) {
  const NodeTable& t = r.nodes_table;
  double e = 0;
  for (size_t k = 0; k < t.u.size(); ++k) e += 0.5 * t.u[k] * t.f[k];
  return e;
}

std::string with_correction(const std::string& yaml, bool on) {
  return yaml + "  surface_correction: " + (on ? "energy" : "none") + "\n";
}

// An all-PD body under an imposed field (peridynamics last, so that a key can follow).
std::string imposed(const std::string& domain, const std::string& material, const std::string& field,
                    const std::string& pd) {
  return "domain: " + domain + "\nmaterial: " + material + "\nregions: {pd: all}\n" +
         "job: {type: imposed_displacement, displacement: " + field + "}\n" +
         "output: {csv: false, vtu: false}\nperidynamics:\n" + pd;
}

// Plane stress at nu = 1/3 and 3D at nu = 1/4: the stiffnesses of a uniform strain.
double plane_c11() { return 1.0 / (1.0 - 1.0 / 9.0); }
double plane_shear() { return 1.0 / (2.0 * (1.0 + 1.0 / 3.0)); }
double solid_c11() { return 0.25 / (1.25 * 0.5) + 2.0 / 2.5; }
double solid_shear() { return 1.0 / 2.5; }

// The deflection of the line of nodes with the given y (and z) at x_mid, less the mean
// at x_left and x_right: component c of u (dim per node), from rank 0's table (NaN
// elsewhere). A bending measure that the point loads' and supports' indentation, a
// rigid shift of the line, leaves out.
double mid_less_ends(const RunResult& r, int dim, int c, double y, double z, double x_left, double x_mid,
                     double x_right) {
  std::map<double, double> u;
  const NodeTable& t = r.nodes_table;
  for (size_t n = 0; n < t.x.size(); ++n)
    if (t.y[n] == y && (dim < 3 || t.z[n] == z) && (t.x[n] == x_left || t.x[n] == x_mid || t.x[n] == x_right))
      u[t.x[n]] = t.u[size_t(dim) * n + size_t(c)];
  return u.size() == 3 ? u[x_mid] - 0.5 * (u[x_left] + u[x_right]) : std::nan("");
}

// The Table 1 plate's measure, benchmarks/sweep.py's: w = v(40, 20) - (v(20, 20) + v(60, 20)) / 2.
double table1_deflection(const RunResult& r) { return mid_less_ends(r, 2, 1, 20.0, 0.0, 20.0, 40.0, 60.0); }

// A corrected PD body against the finite elements on the same nodes: uncorrected off
// by more than `was`, corrected within `now` and below `ratio` times the uncorrected.
void expect_closer(double fem, double before, double after, double was, double now, double ratio) {
  const double e_before = std::fabs(before / fem - 1.0), e_after = std::fabs(after / fem - 1.0);
  EXPECT_GT(e_before, was);
  EXPECT_LT(e_after, now);
  EXPECT_LT(e_after, ratio * e_before);
}

RunResult table1(const std::string& model, bool corrected) {
  SceneOptions o;
  o.overrides = {"parameters.model=" + model, "peridynamics.partial_volume=moment",
                 std::string("peridynamics.surface_correction=") + (corrected ? "energy" : "none")};
  return testkit::run_file_quiet("inputs/plate2d_table1.yaml", o);
}

}  // namespace

// In 1D the corrected bonds store exactly the bulk's energy density times the domain's
// length under a uniform stretch (surface_correction.hpp derives it); with
// moment-matched weights the bulk's density is the continuum's, E eps^2 / 2.
TEST(SurfaceCorrection, AUniformlyStretchedBarStoresTheContinuumEnergy) {
  for (const double m : {3.0, 2.5}) {
    const std::string pd = "  m: " + std::to_string(m) + "\n  partial_volume: moment\n";
    const std::string bar = imposed("{dimension: 1, x: [0, 1], spacing: 0.01}", "{E: 2, area: 0.5}",
                                    "{u: \"0.01 * x\"}", pd);
    const double exact = 0.5 * 2.0 * 0.5 * 1e-4 * 1.0;
    const RunResult plain = testkit::run_quiet(with_correction(bar, false));
    const RunResult fixed = testkit::run_quiet(with_correction(bar, true));
    if (!root()) continue;
    EXPECT_NEAR(stored_energy(fixed) / exact, 1.0, 1e-12) << "m = " << m;
    // Uncorrected, the two ends' missing bonds take 1.1 % (m = 3) off.
    EXPECT_LT(stored_energy(plain) / exact, 0.995) << "m = " << m;
  }
}

// A 6 x 4 plate at dx = 0.2 (delta = 0.6): uniform stretches along x and y and a
// shear. Measured (docs/theory.md, "The surface correction"): errors against the
// continuum of -2.4, -4.7, -4.9 % uncorrected and +0.18, -0.65, -1.1 % corrected.
TEST(SurfaceCorrection, UniformStrainsOfAPlateStoreNearlyTheContinuumEnergy) {
  struct Field {
    const char* displacement;
    double density;  // continuum energy per unit area
    double bound;    // the corrected error's bound
  };
  const double e = 0.01;
  const Field fields[] = {{"{u: \"0.01 * x\", v: 0}", 0.5 * plane_c11() * e * e, 0.005},
                          {"{u: 0, v: \"0.01 * y\"}", 0.5 * plane_c11() * e * e, 0.01},
                          {"{u: \"0.01 * y\", v: \"0.01 * x\"}", 0.5 * plane_shear() * 4 * e * e, 0.015}};
  for (const Field& f : fields) {
    const std::string plate = imposed("{dimension: 2, x: [0, 6], y: [0, 4], spacing: 0.2}",
                                      "{E: 1, nu: 0.3333333333333333, thickness: 1, plane: stress}",
                                      f.displacement, "  m: 3\n");
    const RunResult plain = testkit::run_quiet(with_correction(plate, false));
    const RunResult fixed = testkit::run_quiet(with_correction(plate, true));
    if (!root()) continue;
    const double exact = f.density * 24.0;
    const double before = std::fabs(stored_energy(plain) / exact - 1.0);
    const double after = std::fabs(stored_energy(fixed) / exact - 1.0);
    EXPECT_GT(before, 0.02) << f.displacement;
    EXPECT_LT(after, f.bound) << f.displacement;
    EXPECT_LT(after, before / 4.0) << f.displacement;
  }
}

// A 3 x 2 x 1.2 block at dx = 0.2, delta = 0.6 = half its thickness: every node is
// within a horizon of a face. Uncorrected the z stretch misses 14 %; corrected the
// worst of the three fields misses 4.3 % (the x stretch, whose errors cancelled to
// 1e-4 uncorrected, is then 2.2 % stiff: docs/theory.md).
TEST(SurfaceCorrection, UniformStrainsOfAThinBlockStoreCloserToTheContinuumEnergy) {
  const double e = 0.01;
  const std::pair<const char*, double> fields[] = {
      {"{u: \"0.01 * x\", v: 0, w: 0}", 0.5 * solid_c11() * e * e},
      {"{u: 0, v: 0, w: \"0.01 * z\"}", 0.5 * solid_c11() * e * e},
      {"{u: \"0.01 * y\", v: \"0.01 * x\", w: 0}", 0.5 * solid_shear() * 4 * e * e}};
  double worst_before = 0, worst_after = 0;
  for (const auto& [field, density] : fields) {
    const std::string block = imposed("{dimension: 3, x: [0, 3], y: [0, 2], z: [0, 1.2], spacing: 0.2}",
                                      "{E: 1, nu: 0.25}", field, "  m: 3\n");
    const RunResult plain = testkit::run_quiet(with_correction(block, false));
    const RunResult fixed = testkit::run_quiet(with_correction(block, true));
    const double exact = density * 3.0 * 2.0 * 1.2;
    worst_before = std::max(worst_before, std::fabs(stored_energy(plain) / exact - 1.0));
    worst_after = std::max(worst_after, std::fabs(stored_energy(fixed) / exact - 1.0));
  }
  if (!root()) return;
  EXPECT_GT(worst_before, 0.12);
  EXPECT_LT(worst_after, 0.05);
  EXPECT_LT(worst_after, worst_before / 3.0);
}

// A cut-out's faces are corrected as the domain's: a strip cut off a plate leaves the
// smaller plate, corrected, to the round-off of the direct solve.
TEST(SurfaceCorrection, AStripCutOffIsTheSmallerCorrectedPlate) {
  auto plate = [](const std::string& x, const std::string& cut) {
    return "domain: {dimension: 2, x: " + x + ", y: [0, 4], spacing: 0.5" + cut + "}\n" +
           "material: {E: 1, nu: 0.3333333333333333}\nregions: {pd: all}\n"
           "peridynamics: {m: 3, surface_correction: energy}\n"
           "job:\n  type: static\n  constraints:\n    - {segment: [[0, 0], [0, 4]], u: 0, v: 0}\n"
           "  loads:\n    - {point: [6, 4], fx: 0.3, fy: -1}\n"
           "solver: {type: direct}\noutput: {csv: false, vtu: false}\n";
  };
  const RunResult small = testkit::run_quiet(plate("[0, 6]", ""));
  const RunResult cut = testkit::run_quiet(plate("[0, 10]", ", cutouts: [{x: [6, 10], y: [0, 4]}]"));
  ASSERT_TRUE(small.solve && small.solve->converged);
  ASSERT_TRUE(cut.solve && cut.solve->converged);
  EXPECT_EQ(cut.bonds, small.bonds);
  if (!root()) return;
  std::map<std::pair<double, double>, std::pair<double, double>> a;
  for (size_t n = 0; n < small.nodes_table.x.size(); ++n)
    a[{small.nodes_table.x[n], small.nodes_table.y[n]}] = {small.nodes_table.u[2 * n], small.nodes_table.u[2 * n + 1]};
  double scale = 0, diff = 0;
  const NodeTable& t = cut.nodes_table;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const auto it = a.find({t.x[n], t.y[n]});
    if (it == a.end()) continue;
    scale = std::max(scale, std::hypot(it->second.first, it->second.second));
    diff = std::max(diff, std::hypot(t.u[2 * n] - it->second.first, t.u[2 * n + 1] - it->second.second));
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(diff, 1e-11 * scale);
}

// The Table 1 plate (80 x 40, dx = 1, m = 3, moment weights) with PD everywhere, in
// bending: its deflection measure against the finite elements' on the same nodes
// (0.04 % from converged there: docs/benchmarks.md, "Accuracy"). Measured: -1.96 %
// uncorrected, -1.03 % corrected. Its surface nodes' full cells and their cut
// families err in opposite directions; the energy factors alone, without the cell
// fractions, would make it -5.5 % (docs/theory.md).
TEST(SurfaceCorrection, APdPlateInBendingComesCloserToTheFiniteElements) {
  const double fem = table1_deflection(table1("fem", false));
  const double before = table1_deflection(table1("pd", false));
  const double after = table1_deflection(table1("pd", true));
  if (!root()) return;
  ASSERT_LT(fem, -0.5);
  expect_closer(fem, before, after, 0.015, 0.012, 0.6);
}

// The same in 3D: inputs/beam3d_coupled.yaml's block (40 x 14 x 14, dx = 1, m = 3, so
// a horizon is 3 of its 14) with PD everywhere, in four-point bending. The measure is
// the axis' deflection at mid-span less the mean at x = 12 and 28, between the loads:
// the curvature, which the indentation under the point loads and supports leaves out.
// Measured against the hexahedra on the same nodes: -8.0 % uncorrected, -1.0 %
// corrected (the nodal w at the bottom of mid-span, indentation included, moves from
// +19 % to +31 %: docs/theory.md).
TEST(SurfaceCorrection, APdBlockInBendingComesCloserToTheFiniteElements) {
  auto curvature = [](const RunResult& r) { return mid_less_ends(r, 3, 2, 7.0, 7.0, 12.0, 20.0, 28.0); };
  const double fem = curvature(testkit::run_beam({"parameters.model=fem"}));
  const double before = curvature(testkit::run_beam({"parameters.model=pd", "peridynamics.surface_correction=none"}));
  const double after = curvature(testkit::run_beam({"parameters.model=pd", "peridynamics.surface_correction=energy"}));
  if (!root()) return;
  ASSERT_LT(fem, -0.02);
  expect_closer(fem, before, after, 0.06, 0.02, 0.25);
}

// A PD box inside the body has no face within its reach: the correction changes
// nothing there, bit for bit.
TEST(SurfaceCorrection, LeavesAnInteriorPdBoxAsItWas) {
  const RunResult before = table1("coupled", false);
  const RunResult after = table1("coupled", true);
  ASSERT_TRUE(before.solve && after.solve);
  EXPECT_EQ(before.equilibrium.e_r[1], after.equilibrium.e_r[1]);
  if (!root()) return;
  ASSERT_EQ(before.nodes_table.u.size(), after.nodes_table.u.size());
  for (size_t k = 0; k < before.nodes_table.u.size(); ++k) EXPECT_EQ(before.nodes_table.u[k], after.nodes_table.u[k]);
}

TEST(SurfaceCorrection, RefusesTheStateBasedModelAndUnknownMethods) {
  const std::string base = imposed("{dimension: 2, x: [0, 2], y: [0, 2], spacing: 0.5}",
                                   "{E: 1, nu: 0.3333333333333333}",
                                   "{u: 0, v: 0}", "  m: 3\n");
  const std::string lps = testkit::error_of([&] { testkit::run_quiet(base + "  model: lps\n  surface_correction: energy\n"); });
  EXPECT_NE(lps.find("peridynamics.surface_correction"), std::string::npos) << lps;
  EXPECT_NE(lps.find("model: bond"), std::string::npos) << lps;
  const std::string unknown = testkit::error_of([&] { testkit::run_quiet(base + "  surface_correction: volume\n"); });
  EXPECT_NE(unknown.find("unknown method 'volume'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("energy or none"), std::string::npos) << unknown;
}
