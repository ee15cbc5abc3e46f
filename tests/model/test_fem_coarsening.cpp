// Coarse finite elements (src/model/fem_coarsening.hpp): which nodes are tied, and to
// what. Checked against the geometry itself: a tie must reproduce the block's shape
// functions' fields at the node - 1, x, y, x y in 2D; 1, x, y, z, x y, y z, z x, x y z
// in 3D; 1, x in 1D - so the fine elements under a block hold the block's field, and
// (2D) a block is coarse exactly when a brute-force look at its nodes finds no PD node
// within a row's reach, no cut cell and no load or constraint off its corners.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "bc/boundary_conditions.hpp"
#include "core/mpi_utils.hpp"
#include "model/fem_coarsening.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// 6 x 3.2 plate, dx = 0.2 (31 x 17 nodes: at k = 3 and 4 the last cells lie outside
// the block lattice), a PD box, a cut-out, a constrained edge and two loads, one on a
// block corner at k = 2 and one off every corner.
const char* kPlate = R"(
domain:
  dimension: 2
  x: [0, 6]
  y: [0, 3.2]
  spacing: 0.2
  cutouts: [{x: [4.4, 5.2], y: [2.4, 3.2]}]
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [2.0, 2.8], y: [1.2, 2.0]}], fem_coarsening: 2}
peridynamics: {m: 2}
job:
  type: static
  constraints: [{segment: [[0, 0], [6, 0]], u: 0, v: 0}]
  loads: [{point: [6, 1.6], fx: 1}, {point: [0.2, 3.2], fy: 1}]
)";

struct Tied {
  Scene scene;
  Model model;
  BoundaryConditions bc;
  NodeTies ties;
  Tied(const char* yaml, int k) {
    SceneOptions o;
    o.overrides = {"regions.fem_coarsening=" + std::to_string(k)};
    scene = testkit::scene_from(yaml, o);
    model = build_model(scene, testkit::world());
    bc = build_boundary_conditions(scene, model);
    ties = tie_coarse_cells(model, scene, bc.fixed, bc.loads, testkit::world());
  }
};

}  // namespace

TEST(FemCoarsening, EveryTieReproducesTheBilinearFields) {
  for (int k : {2, 3, 4}) {
    const Tied t(kPlate, k);
    const GridDesc& g = t.model.grid;
    ASSERT_EQ(t.ties.ptr.size(), size_t(t.model.owned.count) + 1);
    long long tied = 0;
    for (GO n = 0; n < t.model.owned.count; ++n) {
      const GO gid = t.model.owned.first + n;
      const bool is_tied = t.ties.ptr[n + 1] - t.ties.ptr[n] > 1;
      if (!is_tied) {
        EXPECT_EQ(t.ties.master[t.ties.ptr[n]], gid);
      }
      double w = 0, x = 0, y = 0, xy = 0;
      for (size_t q = t.ties.ptr[n]; q < t.ties.ptr[n + 1]; ++q) {
        const GO m = t.ties.master[q];
        const double wq = t.ties.weight[q];
        EXPECT_GT(wq, 0.0);
        // A tied node's masters are corners of the block lattice, never tied themselves.
        if (is_tied) {
          EXPECT_TRUE(g.ix(m) % k == 0 && g.iy(m) % k == 0) << "k " << k << " node " << gid;
        }
        w += wq, x += wq * g.x(m), y += wq * g.y(m), xy += wq * g.x(m) * g.y(m);
      }
      tied += is_tied;
      EXPECT_NEAR(w, 1.0, 1e-14);
      EXPECT_NEAR(x, g.x(gid), 1e-13) << "k " << k << " node " << gid;
      EXPECT_NEAR(y, g.y(gid), 1e-13) << "k " << k << " node " << gid;
      EXPECT_NEAR(xy, g.x(gid) * g.y(gid), 1e-12) << "k " << k << " node " << gid;
    }
    EXPECT_EQ(sum_over_ranks(tied, testkit::world()), t.ties.counts.tied_nodes);
    EXPECT_GT(t.ties.counts.tied_nodes, 0);
  }
}

// A 3D block with a PD box and a clamped face; a 1D bar with a PD middle.
const char* kBlock = R"(
domain: {dimension: 3, x: [0, 4.0], y: [0, 2.4], z: [0, 2.4], spacing: 0.2}
material: {E: 1, nu: 0.25}
regions: {pd: [{x: [1.2, 2.0], y: [0.8, 1.6], z: [0.8, 1.6]}], fem_coarsening: 2}
peridynamics: {m: 2}
job:
  type: static
  constraints: [{box: {x: [0, 0], y: [0, 2.4], z: [0, 2.4]}, u: 0, v: 0, w: 0}]
  loads: [{point: [4.0, 2.4, 2.4], fz: 1}]
)";
const char* kBar = R"(
domain: {dimension: 1, x: [0, 6], spacing: 0.1}
material: {E: 1}
regions: {pd: [{x: [2.5, 3.5]}], fem_coarsening: 2}
peridynamics: {m: 3}
job: {type: static, constraints: [{point: [0], u: 0}], loads: [{point: [6], fx: 1}]}
)";

TEST(FemCoarsening, TiesReproduceTheTrilinearFieldsIn3DAndTheLinearOnesIn1D) {
  for (const char* yaml : {kBlock, kBar})
    for (int k : {2, 3}) {
      const Tied t(yaml, k);
      const GridDesc& g = t.model.grid;
      for (GO n = 0; n < t.model.owned.count; ++n) {
        const GO gid = t.model.owned.first + n;
        const double p[3] = {g.x(gid), g.y(gid), g.z(gid)};
        double f[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // 1, x, y, z, xy, yz, zx, xyz
        for (size_t q = t.ties.ptr[n]; q < t.ties.ptr[n + 1]; ++q) {
          const GO m = t.ties.master[q];
          const double w = t.ties.weight[q], x = g.x(m), y = g.y(m), z = g.z(m);
          const double terms[8] = {1, x, y, z, x * y, y * z, z * x, x * y * z};
          for (int e = 0; e < 8; ++e) f[e] += w * terms[e];
          if (t.ties.ptr[n + 1] - t.ties.ptr[n] > 1) {
            EXPECT_EQ(g.ix(m) % k, 0);
            EXPECT_EQ(g.dim >= 2 ? g.iy(m) % k : 0, 0);
            EXPECT_EQ(g.dim == 3 ? g.iz(m) % k : 0, 0);
          }
        }
        const double exact[8] = {1, p[0], p[1], p[2], p[0] * p[1], p[1] * p[2], p[2] * p[0], p[0] * p[1] * p[2]};
        for (int e = 0; e < 8; ++e) EXPECT_NEAR(f[e], exact[e], 1e-12) << "dim " << g.dim << " k " << k << " node " << gid << " term " << e;
      }
      EXPECT_GT(t.ties.counts.tied_nodes, 0) << "dim " << t.model.dim() << " k " << k;
    }
}

TEST(FemCoarsening, ABlockIsCoarseExactlyWhenNothingInItNeedsTheFineGrid) {
  for (int k : {2, 3, 4}) {
    const Tied t(kPlate, k);
    const GridDesc& g = t.model.grid;
    const double reach = (2 + 1) * 0.2;  // a bond-based row's reach, (m + 1) dx
    ASSERT_NEAR(coarsening_margin(t.model, t.scene), reach, 1e-12);
    const double tol = 1e-9;
    // The scene's geometry, by hand: PD box, cut-out, prescribed edge y = 0, loads.
    auto near_pd = [&](double x, double y) {  // Chebyshev distance to the box's nodes
      const double dx = std::max({2.0 - x, x - 2.8, 0.0}), dy = std::max({1.2 - y, y - 2.0, 0.0});
      return std::max(dx, dy) <= reach + tol;
    };
    auto cut_cell = [&](double xc, double yc) { return xc > 4.4 && xc < 5.2 && yc > 2.4 && yc < 3.2; };
    auto loaded_or_fixed = [&](double x, double y) {
      return std::fabs(y) < tol || (std::fabs(x - 6) < tol && std::fabs(y - 1.6) < tol) ||
             (std::fabs(x - 0.2) < tol && std::fabs(y - 3.2) < tol);
    };
    long long expected = 0;
    std::set<GO> tied_by_hand;
    for (GO J = 0; J < (g.ny - 1) / k; ++J)
      for (GO I = 0; I < (g.nx - 1) / k; ++I) {
        bool coarse = true;
        for (GO j = J * k; j <= J * k + k; ++j)
          for (GO i = I * k; i <= I * k + k; ++i) {
            const double x = g.x0 + g.dx * double(i), y = g.y0 + g.dx * double(j);
            const bool corner = (i - I * k) % k == 0 && (j - J * k) % k == 0;
            if (near_pd(x, y) || (!corner && loaded_or_fixed(x, y))) coarse = false;
            if (i < I * k + k && j < J * k + k && cut_cell(x + 0.5 * g.dx, y + 0.5 * g.dx)) coarse = false;
          }
        if (!coarse) continue;
        ++expected;
        for (GO j = J * k; j <= J * k + k; ++j)
          for (GO i = I * k; i <= I * k + k; ++i)
            if ((i - I * k) % k != 0 || (j - J * k) % k != 0) tied_by_hand.insert(g.node(i, j));
      }
    EXPECT_EQ(t.ties.counts.coarse_cells, expected) << "k " << k;
    EXPECT_EQ(t.ties.counts.tied_nodes, (long long)tied_by_hand.size()) << "k " << k;
    for (GO n = 0; n < t.model.owned.count; ++n) {
      const GO gid = t.model.owned.first + n;
      const bool is_tied = t.ties.ptr[n + 1] - t.ties.ptr[n] > 1;
      EXPECT_EQ(is_tied, tied_by_hand.count(gid) == 1) << "k " << k << " node " << gid;
    }
    EXPECT_GT(expected, 0) << "k " << k;
  }
}

// A PD region that grows keeps fine elements where it will grow next: the margin adds
// the growth margin's horizons (fracture.grow_pd.margin).
TEST(FemCoarsening, AGrowingRegionWidensTheMarginByItsGrowthMargin) {
  const std::string yaml = std::string(kPlate) +
                           "fracture: {critical_stretch: 0.01, load_steps: 2, grow_pd: {strain: 0.5, margin: 1.5}}\n";
  const Tied t(yaml.c_str(), 2);
  EXPECT_NEAR(coarsening_margin(t.model, t.scene), (2 + 1) * 0.2 + 1.5 * (2 * 0.2), 1e-12);
  const Tied fixed_region(kPlate, 2);
  EXPECT_LT(t.ties.counts.tied_nodes, fixed_region.ties.counts.tied_nodes);
  EXPECT_GT(t.ties.counts.tied_nodes, 0);
}
