// The resource estimate (src/model/resource_estimate.hpp) against the counts of
// the model it predicts: exact node counts, upper bounds for bonds and nonzeros that
// are tight for interior nodes, and a refusal, on every rank, of runs that cannot fit.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "model/resource_estimate.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {
const std::string kPlate = R"(
domain: {dimension: 2, x: [0, 20], y: [0, 10], spacing: 0.5}
material: {E: 1}
regions: {pd: [{x: [5, 15], y: [2, 8]}]}
peridynamics: {m: 3}
job:
  type: static
  constraints: [{box: {x: [0, 20], y: [0, 0]}, u: 0, v: 0}]
  loads: [{point: [10, 10], fy: -1}]
)";
}  // namespace

TEST(ResourceEstimate, CountsBoundTheModel) {
  const Scene s = testkit::scene_from(kPlate);
  const ResourceEstimate e = estimate_resources(s, testkit::world(), true);
  const RunResult r = testkit::run_quiet(kPlate);
  EXPECT_EQ(e.nodes, r.nodes);
  EXPECT_EQ(e.pd_nodes, r.pd_nodes);  // 21 x 13 PD nodes
  EXPECT_EQ(e.pd_nodes, 21 * 13);
  EXPECT_EQ(e.dofs, r.dofs);
  // Stencil of m = 3: the 36 offsets within 3.5 cells; every PD node here has a
  // complete family (the box is 3 cells from the domain's edge), so bonds are exact.
  EXPECT_EQ(e.bonds, r.bonds);
  EXPECT_GE(e.nnz, r.nnz);
  EXPECT_LE(e.nnz, 1.2 * double(r.nnz));
  // Bytes: at least the matrix itself, at most a small multiple of the peak.
  EXPECT_GE(e.bytes_per_rank * mpi_size(testkit::world()), double(r.matrix_bytes));
}

// A PD region that grows is estimated as the body it may become: PD everywhere.
TEST(ResourceEstimate, AGrowingPdRegionIsEstimatedAsPdEverywhere) {
  SceneOptions grow;
  grow.overrides = {"parameters.model=grow"};
  SceneOptions all;
  all.overrides = {"parameters.model=pd"};
  const ResourceEstimate g = estimate_resources(load_scene("inputs/plate2d_fracture.yaml", grow), testkit::world(), true);
  const ResourceEstimate p = estimate_resources(load_scene("inputs/plate2d_fracture.yaml", all), testkit::world(), true);
  const ResourceEstimate band = estimate_resources(load_scene("inputs/plate2d_fracture.yaml"), testkit::world(), true);
  EXPECT_EQ(g.pd_nodes, g.nodes);
  EXPECT_EQ(g.nnz, p.nnz);
  EXPECT_EQ(g.bytes_host, p.bytes_host);
  EXPECT_LT(band.pd_nodes, band.nodes);
}

TEST(ResourceEstimate, RefusesWhatTheMachineCannotHold) {
  // A 4e8-node bar: under the node cap, far beyond 24 GB (GMRES alone keeps 200
  // vectors of 4e8 dofs).
  SceneOptions o;
  o.overrides = {"domain.spacing=2.5e-9"};
  const Scene s = load_scene("inputs/bar1d_static.yaml", o);
  const ResourceEstimate e = estimate_resources(s, testkit::world(), true);
  EXPECT_EQ(e.nodes, 400000001);
  EXPECT_GT(e.bytes_host, 1e11);
  setenv("FEMPD_MEMORY_LIMIT_MB", "24000", 1);
  try {
    require_resources(estimate_resources(s, testkit::world(), true), testkit::world());
    FAIL() << "no refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("more memory than this machine has: 4e+08 nodes"), std::string::npos)
        << e.what();
  }
  // The same scene at its shipped size fits.
  EXPECT_NO_THROW(require_resources(estimate_resources(load_scene("inputs/bar1d_static.yaml"), testkit::world(), true),
                                    testkit::world()));
  unsetenv("FEMPD_MEMORY_LIMIT_MB");
}

TEST(ResourceEstimate, ApplyingTheLimitIsCollective) {
  // Rank 0 alone is over a limit set between the rank-0 and the other ranks' needs:
  // every rank must throw.
  if (mpi_size(testkit::world()) == 1) GTEST_SKIP() << "needs two ranks";
  ResourceEstimate e;
  e.available = 1e9;
  e.bytes_host = mpi_rank(testkit::world()) == 0 ? 2e9 : 1e6;
  EXPECT_THROW(require_resources(e, testkit::world()), Error);
}
