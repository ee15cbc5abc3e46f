// Material zones in 3D (kokkos_kernels/material_zones.hpp: element_scale_3d,
// bond_scale_3d, row_scale_3d): a block layered across x = 1 (E = 1 | E = 10) under
// the uniaxial strain whose stress is the same in both layers leaves no force on any
// node away from the surface, in hexahedra, in PD rows (bonds across the interface in
// series) and coupled; a zoned PD block with an inclusion off the grid lines keeps K
// symmetric and its forces summing to zero; one material given as a zone changes
// nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// [0, 2] x [0, 1.5] x [0, 1.5], dx = 0.125, m = 2; the zone x in [1, 2], E = 10.
// u = f(x), f' = e in the soft layer and e / 10 in the stiff one: sigma_xx =
// (lambda + 2 mu) f' and sigma_yy = sigma_zz = lambda f' are the same in both layers
// (same nu), so nothing but the surface carries force.
std::string layered_block(const std::string& pd_regions, const std::string& zone_E = "10") {
  return R"(
domain: {dimension: 3, x: [0, 2], y: [0, 1.5], z: [0, 1.5], spacing: 0.125}
material: {E: 1, nu: 0.25, zones: [{x: [1, 2], y: [0, 1.5], z: [0, 1.5], E: )" + zone_E + R"(}]}
regions: {pd: )" + pd_regions + R"yaml(}
peridynamics: {m: 2}
output: {csv: true}
job: {type: imposed_displacement, displacement: {u: "x <= 1 ? 1e-3 * x : 1e-3 + 1e-4 * (x - 1)", v: 0, w: 0}}
)yaml";
}

// Nodes farther from every face than a family's reach (m + 1/2 spacings) and a cell.
bool interior(const NodeTable& t, size_t n) {
  const double edge = std::min({t.x[n], 2 - t.x[n], t.y[n], 1.5 - t.y[n], t.z[n], 1.5 - t.z[n]});
  return edge > 3.5 * 0.125 + 1e-9;
}

}  // namespace

class LayeredBlock : public ::testing::TestWithParam<const char*> {};

TEST_P(LayeredBlock, UniaxialStrainLeavesNoForceInside) {
  const std::string model = GetParam();
  const std::string pd = model == "fem" ? "[]" : model == "pd" ? "all"
                                                : "[{x: [0.5, 1.5], y: [0.5, 1.0], z: [0.5, 1.0]}]";
  const RunResult r = testkit::run_quiet(layered_block(pd));
  EXPECT_EQ(r.pd_nodes > 0, model != "fem");
  double worst = 0, scale = 0;
  int inside = 0, inside_pd = 0, across = 0;
  if (mpi_rank(testkit::world()) == 0) {
    const NodeTable& t = r.nodes_table;
    for (size_t n = 0; n < t.x.size(); ++n)
      for (int c = 0; c < 3; ++c) scale = std::max(scale, std::fabs(t.f[3 * n + c]));
    for (size_t n = 0; n < t.x.size(); ++n) {
      if (!interior(t, n)) continue;
      ++inside;
      inside_pd += t.is_pd[n];
      across += std::fabs(t.x[n] - 1) < 0.3;  // rows whose bonds or cells span the interface
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(t.f[3 * n + c]));
    }
  }
  MPI_Bcast(&worst, 1, MPI_DOUBLE, 0, testkit::world());
  MPI_Bcast(&scale, 1, MPI_DOUBLE, 0, testkit::world());
  MPI_Bcast(&inside, 1, MPI_INT, 0, testkit::world());
  MPI_Bcast(&inside_pd, 1, MPI_INT, 0, testkit::world());
  MPI_Bcast(&across, 1, MPI_INT, 0, testkit::world());
  EXPECT_GT(inside, 100);
  EXPECT_GT(across, 20);
  if (model != "fem") {
    EXPECT_GT(inside_pd, 20);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-12 * scale) << "interior force against the largest surface force " << scale;
  for (double e : r.equilibrium.e_r)
    if (std::isfinite(e)) {
      EXPECT_LT(std::fabs(e), 1e-12);
    }
}
INSTANTIATE_TEST_SUITE_P(MaterialZones3D, LayeredBlock, ::testing::Values("fem", "pd", "coupled"),
                         [](const auto& info) { return std::string(info.param); });

// The soft layer's modulus given as a zone (E = 1) is one material: the same forces
// to the last bit as without the zone.
TEST(MaterialZones3D, AZoneOfTheBaseModulusChangesNothing) {
  const std::string pd = "[{x: [0.5, 1.5], y: [0.5, 1.0], z: [0.5, 1.0]}]";
  const RunResult zoned = testkit::run_quiet(layered_block(pd, "1"));
  std::string plain_yaml = layered_block(pd);
  const std::string zones = ", zones: [{x: [1, 2], y: [0, 1.5], z: [0, 1.5], E: 10}]";
  plain_yaml.erase(plain_yaml.find(zones), zones.size());
  const RunResult plain = testkit::run_quiet(plain_yaml);
  if (mpi_rank(testkit::world()) == 0) {
    ASSERT_FALSE(plain.nodes_table.f.empty());
    EXPECT_EQ(plain.nodes_table.f, zoned.nodes_table.f);
  }
}

// All PD with a stiff inclusion whose faces lie between grid planes: bonds clip it
// anywhere along their length, and the series mean does not depend on the bond's
// direction, so K is symmetric and the internal forces of any field sum to zero.
TEST(MaterialZones3D, ZonedPdBlockKeepsNewtonsThirdLaw) {
  const std::string yaml = R"(
domain: {dimension: 3, x: [0, 1.5], y: [0, 1.25], z: [0, 1], spacing: 0.125}
material: {E: 1, nu: 0.25, zones: [{x: [0.4, 0.95], y: [0.3, 0.8], z: [0.35, 0.7], E: 1e3}]}
regions: {pd: all}
peridynamics: {m: 2}
job: {type: imposed_displacement, matrix_free: false, displacement: {u: "1e-3 * x * y", v: "1e-3 * z^2", w: "1e-3 * x * z"}}
output: {csv: false, vtu: false}
)";
  const Scene scene = testkit::scene_from(yaml);
  const Model model = build_model(scene, testkit::world());
  const auto K = testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, 3, testkit::world());
  double kmax = 0, kmin = 1e300, asym = 0;
  for (const auto& [ij, v] : K) {
    kmax = std::max(kmax, std::fabs(v));
    if (v != 0.0) kmin = std::min(kmin, std::fabs(v));
    const auto t = K.find({ij.second, ij.first});
    asym = std::max(asym, std::fabs(v - (t == K.end() ? 0.0 : t->second)));
  }
  EXPECT_LT(asym, 1e-13 * kmax);
  // The inclusion is felt: entries reach 1e3 times the soft ones' scale.
  EXPECT_GT(kmax / kmin, 1e3);
  const RunResult r = testkit::run_quiet(yaml);
  for (int c = 0; c < 3; ++c) EXPECT_LT(std::fabs(r.equilibrium.e_r[size_t(c)]), 1e-12) << c;
}

// Zones overlap only if they do in all three axes: two stacked in z over the same x-y
// square are two zones (the reader refuses a real overlap: tests/scene).
TEST(MaterialZones3D, ZonesStackedInZDoNotOverlap) {
  const std::string yaml = R"(
domain: {dimension: 3, x: [0, 1], y: [0, 1], z: [0, 1], spacing: 0.25}
material: {E: 1, nu: 0.25, zones: [{x: [0, 1], y: [0, 1], z: [0, 0.5], E: 2}, {x: [0, 1], y: [0, 1], z: [0.5, 1], E: 3}]}
job: {type: imposed_displacement, displacement: {u: 0, v: 0, w: z}}
)";
  const Scene scene = testkit::scene_from(yaml);
  ASSERT_EQ(scene.material.zones.size(), 2u);
  EXPECT_EQ(scene.material.zones[1].E, 3.0);
}
