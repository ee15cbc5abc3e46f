// Bond state (kokkos_kernels/bond_state.hpp): which bonds a pre-crack breaks,
// against an independent segment intersection; zone scales folded into the
// factors; node damage by hand; and a values-only refill with new factors giving
// the matrix a fresh assembly gives.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "core/mpi_utils.hpp"
#include "model/model.hpp"
#include "hand_lists.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// Segments a -> b and p -> q meet at a + t (b - a) = p + s (q - p), t, s in [0, 1]
// (Cramer's rule); only for segments in general position (no shared points).
bool segments_meet(double ax, double ay, double bx, double by, const pd::CrackSegment& c) {
  const double rx = bx - ax, ry = by - ay, sx = c.x1 - c.x0, sy = c.y1 - c.y0;
  const double den = rx * sy - ry * sx;
  if (den == 0.0) return false;
  const double t = ((c.x0 - ax) * sy - (c.y0 - ay) * sx) / den;
  const double s = ((c.x0 - ax) * ry - (c.y0 - ay) * rx) / den;
  return t >= 0.0 && t <= 1.0 && s >= 0.0 && s <= 1.0;
}

DeviceView<pd::CrackSegment*> cracks_view(const std::vector<pd::CrackSegment>& cracks) {
  return to_device("test::cracks", cracks);
}

struct Lattice {
  GridDesc grid;
  BlockRange own;
  DeviceView<std::uint8_t*> is_pd;
  DeviceView<pd::StencilEntry*> stencil;
  pd::NeighborList list;
};

// An all-PD grid offset from the origin, split over the ranks.
Lattice lattice(GO nx, GO ny, double m, pd::PartialVolumeRule rule, double x0 = -1.3, double y0 = 0.7,
                double dx = 0.25, bool moment = false) {
  Lattice L;
  L.grid.dim = 2, L.grid.nx = nx, L.grid.ny = ny, L.grid.x0 = x0, L.grid.y0 = y0, L.grid.dx = dx;
  L.own = block_partition(L.grid.num_nodes(), mpi_rank(testkit::world()), mpi_size(testkit::world()));
  L.is_pd = DeviceView<std::uint8_t*>("test::is_pd", L.own.count);
  Kokkos::deep_copy(L.is_pd, 1);
  L.stencil = pd::make_stencil(2, m, rule, moment);
  L.list = pd::build_neighbor_list(L.grid, L.own.first, L.own.count, L.is_pd, L.stencil);
  return L;
}

// The factors of L's bonds with one straight crack from (xa, y) to (xb, y).
auto straight_crack_factors(const Lattice& L, double xa, double xb, double y) {
  return testkit::host_copy(pd::bond_factors(L.grid, L.own.first, L.list, MaterialZones{}, 0.0,
                                    cracks_view({pd::make_crack(xa, y, xb, y, L.grid)})));
}

}  // namespace

TEST(BondState, CracksBreakExactlyTheBondsThatCrossThem) {
  const Lattice L = lattice(23, 19, 3.3, pd::PartialVolumeRule::HHB);
  // End points off the lattice and its diagonals: a slanted crack, an edge crack
  // starting outside the grid, and a short one inside a single horizon.
  const std::vector<pd::CrackSegment> cracks = {
      {-0.61, 2.013, 2.37, 3.291}, {-2.0, 4.4031, 0.3317, 4.2}, {2.9013, 1.5, 3.0521, 1.77}};
  const auto factor = testkit::host_copy(pd::bond_factors(L.grid, L.own.first, L.list, MaterialZones{}, 0.0, cracks_view(cracks)));
  const auto off = testkit::host_copy(L.list.offsets);
  const auto nbr = testkit::host_copy(L.list.neighbor);
  ASSERT_EQ(factor.extent(0), nbr.extent(0));
  long long broken = 0, checked = 0;
  std::vector<long long> per_crack(cracks.size(), 0);
  for (GO n = 0; n < L.own.count; ++n)
    for (size_t q = off(n); q < off(n + 1); ++q) {
      const GO a = L.own.first + n, b = nbr(q);
      bool crossed = false;
      for (size_t k = 0; k < cracks.size(); ++k)
        if (segments_meet(L.grid.x(a), L.grid.y(a), L.grid.x(b), L.grid.y(b), cracks[k])) crossed = true, ++per_crack[k];
      EXPECT_EQ(factor(q), crossed ? 0.0 : 1.0) << "bond " << a << " - " << b;
      broken += crossed;
      ++checked;
    }
  // Every crack breaks some bonds (the test is not vacuous) on the whole grid.
  for (size_t k = 0; k < cracks.size(); ++k) EXPECT_GT(sum_over_ranks(per_crack[k], testkit::world()), 10) << k;
  EXPECT_GT(sum_over_ranks(broken, testkit::world()), 100);
  EXPECT_GT(sum_over_ranks(checked, testkit::world()), 10000);
}

TEST(BondState, ACrackThroughARowOfNodesLeavesNoBondAcrossIt) {
  // The crack runs along grid row j = 8 (y = y0 + 8 dx) from column 4 to 15. The
  // row's nodes count as lying on the crack's left (upper) side: every bond from a
  // node below the row to one on or above it, crossing the line inside the crack's
  // span, is broken; no other bond is.
  const Lattice L = lattice(20, 17, 2.0, pd::PartialVolumeRule::FullArea);
  const GridDesc& g = L.grid;
  const auto factor = straight_crack_factors(L, g.x0 + 4 * g.dx, g.x0 + 15 * g.dx, g.y0 + 8 * g.dx);
  const auto off = testkit::host_copy(L.list.offsets);
  const auto nbr = testkit::host_copy(L.list.neighbor);
  for (GO n = 0; n < L.own.count; ++n)
    for (size_t q = off(n); q < off(n + 1); ++q) {
      const GO a = L.own.first + n, b = nbr(q);
      const GO ja = g.iy(a), jb = g.iy(b);
      bool across = (ja < 8) != (jb < 8);
      if (across) {
        // Where the bond meets the row's line, in grid units along x (exact: the
        // stencil's offsets are small integers).
        const GO lo = ja < 8 ? a : b, hi = ja < 8 ? b : a;
        const double t = double(8 - g.iy(lo)) / double(g.iy(hi) - g.iy(lo));
        const double xi = double(g.ix(lo)) + t * double(g.ix(hi) - g.ix(lo));
        across = xi >= 4.0 && xi <= 15.0;
      }
      EXPECT_EQ(factor(q), across ? 0.0 : 1.0) << "bond " << a << " - " << b;
    }
}

// A crack midway between two node rows, ending on grid columns, on a grid whose
// coordinates carry round-off (origin off zero, x0 + i dx): many bonds pass exactly
// through its end points, and each is cut (the end points are part of the crack),
// whichever side the round-off of its ends' coordinates puts it on. The expectation
// is integer geometry in half spacings, exact, so the cut bonds are mirror images of
// each other about the crack's line, as the scene is (a round-off tie-break made them
// not: the m = 5 strip's crack then left its line, docs/fracture.md).
TEST(BondState, BondsThroughACracksEndPointsAreCutOnBothSides) {
  for (double m : {3.0, 5.0}) {
    SCOPED_TRACE("m " + std::to_string(m));
    const Lattice L = lattice(31, 24, m, pd::PartialVolumeRule::HHB, -1.03, -0.575, 0.05, true);
    const GridDesc& g = L.grid;
    // The crack y = y0 + 11.5 dx (between rows 11 and 12), x from column 7 to column 22.
    const auto factor = straight_crack_factors(L, g.x0 + 7 * g.dx, g.x0 + 22 * g.dx, g.y0 + 11.5 * g.dx);
    const auto off = testkit::host_copy(L.list.offsets);
    const auto nbr = testkit::host_copy(L.list.neighbor);
    long long cut = 0, through_ends = 0;
    for (GO n = 0; n < L.own.count; ++n)
      for (size_t q = off(n); q < off(n + 1); ++q) {
        const GO a = L.own.first + n, b = nbr(q);
        // Rows in half spacings from the crack's line (odd integers), columns in spacings.
        const long long ya = 2 * g.iy(a) - 23, yb = 2 * g.iy(b) - 23, ia = g.ix(a), ib = g.ix(b);
        bool crosses = false;
        if ((ya < 0) != (yb < 0)) {
          // The crossing's x times (ya - yb) > 0 (a below: flip): ia (ya - yb) + (ib - ia) ya.
          const long long den = ya > yb ? ya - yb : yb - ya, num = ya > yb ? ia * (ya - yb) + (ib - ia) * ya
                                                                            : ib * (yb - ya) + (ia - ib) * yb;
          crosses = num >= 7 * den && num <= 22 * den;
          through_ends += num == 7 * den || num == 22 * den;
        }
        EXPECT_EQ(factor(q), crosses ? 0.0 : 1.0) << "bond " << a << " - " << b;
        cut += factor(q) == 0.0;
      }
    EXPECT_GT(sum_over_ranks(through_ends, testkit::world()), 8) << "bonds through the end points must be tested";
    EXPECT_GT(sum_over_ranks(cut, testkit::world()), 100);
  }
}

TEST(BondState, ZoneScalesAreFoldedIntoTheFactors) {
  // The factor of every bond is the zones' series mean along it (material_zones.hpp)
  // whether the row's shared scale or the per-bond clipping decides it.
  const Lattice L = lattice(24, 18, 3.0, pd::PartialVolumeRule::HHB);
  MaterialZones zones;
  zones.boxes = DeviceView<Box*>("test::boxes", 2);
  zones.scale = DeviceView<double*>("test::scales", 2);
  {
    auto b = Kokkos::create_mirror_view(zones.boxes);
    auto s = Kokkos::create_mirror_view(zones.scale);
    b(0) = {-1.3, 1.2, 0.7, 2.2}, s(0) = 10.0;
    b(1) = {2.0, 4.5, 2.5, 5.0}, s(1) = 0.01;
    Kokkos::deep_copy(zones.boxes, b);
    Kokkos::deep_copy(zones.scale, s);
  }
  const double reach = 3.0 * L.grid.dx;
  const auto factor = testkit::host_copy(pd::bond_factors(L.grid, L.own.first, L.list, zones, reach, {}));
  const auto off = L.list.offsets;
  const auto nbr = L.list.neighbor;
  const GridDesc grid = L.grid;
  const GO n0 = L.own.first;
  DeviceView<double*> direct("test::direct", nbr.extent(0));
  Kokkos::parallel_for(
      "test::direct_scales", RangePolicy(0, L.own.count), KOKKOS_LAMBDA(const GO n) {
        for (size_t q = off(n); q < off(n + 1); ++q) direct(q) = zones.bond_scale(grid, n0 + n, nbr(q));
      });
  const auto expect = testkit::host_copy(direct);
  int in_zone = 0;
  for (size_t q = 0; q < expect.extent(0); ++q) {
    EXPECT_EQ(factor(q), expect(q)) << q;
    in_zone += expect(q) != 1.0;
  }
  EXPECT_GT(sum_over_ranks((long long)in_zone, testkit::world()), 1000);
  // No zones and no cracks: no factors stored (the kernels read none).
  EXPECT_EQ(pd::bond_factors(L.grid, n0, L.list, MaterialZones{}, reach, {}).extent(0), 0u);
  // Bonds that may break under load keep a state from the start: all intact.
  const auto ones = testkit::host_copy(pd::bond_factors(L.grid, n0, L.list, MaterialZones{}, reach, {}, true));
  ASSERT_EQ(ones.extent(0), nbr.extent(0));
  for (size_t q = 0; q < ones.extent(0); ++q) EXPECT_EQ(ones(q), 1.0) << q;
}

TEST(BondState, DamageByHand) {
  // Full-area families at m = 1: the four nearest neighbours, beta = 1 each. A crack
  // between rows 2 and 3 from column 1.5 to 3.5 breaks the vertical bonds of
  // columns 2 and 3: their nodes in rows 2 and 3 lose one bond of four (phi = 1/4).
  const Lattice L = lattice(6, 6, 1.0, pd::PartialVolumeRule::FullArea);
  const GridDesc& g = L.grid;
  const double y = g.y0 + 2.5 * g.dx;
  pd::NeighborList list = L.list;
  list.factor = pd::bond_factors(g, L.own.first, list, MaterialZones{}, 0.0,
                                 cracks_view({{g.x0 + 1.5 * g.dx, y, g.x0 + 3.5 * g.dx, y}}));
  const auto phi = testkit::host_copy(pd::node_damage(list, L.stencil));
  for (GO n = 0; n < L.own.count; ++n) {
    const GO gid = L.own.first + n, i = g.ix(gid), j = g.iy(gid);
    const bool cut = (i == 2 || i == 3) && (j == 2 || j == 3);
    EXPECT_EQ(phi(n), cut ? 0.25 : 0.0) << "node " << i << ", " << j;
  }
  // Without factors every node is intact.
  const auto none = testkit::host_copy(pd::node_damage(L.list, L.stencil));
  for (GO n = 0; n < L.own.count; ++n) EXPECT_EQ(none(n), 0.0);
}

// The crack measure (pd::broken_bond_measure over pd::cut_bond_measure) of a straight
// crack between two rows, more than a horizon from the grid's edges, is its length.
// Bonds of offset (di, dj), dj > 0, from the dj rows below the line cross it at x =
// i + di (9.5 - j) / dj (grid units), points 1 apart in i whose fractions are
// multiples of 1 / (2 dj), dj <= 3: a span of 20 whose ends (x = 10.1, 30.1) avoid
// them all holds exactly 20 of each, so the crack of 20 dx breaks 20 dj bonds of
// each offset, what the cut measure counts per 20 dx. Exact to round-off.
TEST(BondState, TheBrokenBondMeasureOfAStraightCrackIsItsLength) {
  // Full-area families at m = 1 first, by hand: the four nearest neighbours, beta = 1,
  // |xi| = dx; one offset crosses, (0, 1), so the cut counts 2 bonds of |xi| / dx beta
  // = 1 per dx, and the crack's 20 columns break 40 (node, member) pairs.
  for (const auto& [m, rule] : {std::pair{1.0, pd::PartialVolumeRule::FullArea}, std::pair{1.0, pd::PartialVolumeRule::HHB},
                                std::pair{2.0, pd::PartialVolumeRule::HHB}, std::pair{3.0, pd::PartialVolumeRule::HHB}}) {
    const Lattice L = lattice(41, 20, m, rule);
    const GridDesc& g = L.grid;
    const double y = g.y0 + 9.5 * g.dx;
    pd::NeighborList list = L.list;
    list.factor = pd::bond_factors(g, L.own.first, list, MaterialZones{}, 0.0,
                                   cracks_view({{g.x0 + 10.1 * g.dx, y, g.x0 + 30.1 * g.dx, y}}));
    const double broken = compensated_sum_over_ranks(pd::broken_bond_measure(list, L.stencil), testkit::world());
    const double cut = pd::cut_bond_measure(L.stencil, 2, g.dx);
    EXPECT_NEAR(broken / cut, 20 * g.dx, 1e-12) << "m = " << m;
    if (rule == pd::PartialVolumeRule::FullArea) {
      EXPECT_DOUBLE_EQ(cut, 2.0 / g.dx);
      EXPECT_DOUBLE_EQ(broken, 40.0);
    }
  }
  // Without factors nothing is broken.
  const Lattice L = lattice(8, 8, 2.0, pd::PartialVolumeRule::HHB);
  EXPECT_EQ(pd::broken_bond_measure(L.list, L.stencil).value(), 0.0);
}

TEST(BondState, NewFactorsAndAValuesOnlyRefillGiveTheNewMatrix) {
  // Assembled intact, then refilled in place with the crack's factors: the values
  // equal a fresh assembly with the crack bit for bit, on the same graph, and the
  // broken bonds' blocks are exactly zero.
  const std::string yaml = R"(
domain: {dimension: 2, x: [0, 3.9], y: [0, 3.9], spacing: 0.3}
material: {E: 1, nu: 0.3333333333333333, thickness: 1, plane: stress}
regions: {pd: [{x: [0.6, 3.3], y: [0.6, 3.3]}]}
peridynamics: {m: 3}
cracks: [{segment: [[1.5, 2.1], [2.4, 1.8]]}]
job: {type: imposed_displacement, displacement: {u: x}}
)";
  const Model model = build_model(testkit::scene_from(yaml), testkit::world());
  const Families cracked = build_families(model, testkit::world());
  Families intact = cracked;
  intact.list.factor = {};
  EXPECT_GT(cracked.broken_bonds, 0);
  CoupledRows rows = assemble_coupled_rows(rows_input(model, intact));
  const auto cols_before = testkit::host_copy(rows.csr.col);
  fill_coupled_rows(rows_input(model, cracked), rows, true);
  const CoupledRows fresh = assemble_coupled_rows(rows_input(model, cracked));
  const auto refilled = testkit::host_copy(rows.csr.val), expect = testkit::host_copy(fresh.csr.val);
  const auto cols_fresh = testkit::host_copy(fresh.csr.col);
  ASSERT_EQ(refilled.extent(0), expect.extent(0));
  for (size_t q = 0; q < expect.extent(0); ++q) {
    EXPECT_EQ(refilled(q), expect(q)) << q;
    EXPECT_EQ(cols_before(q), cols_fresh(q)) << q;
  }
  // Zero 2 x 2 blocks: one per broken bond of the owned nodes.
  const auto row_ptr = testkit::host_copy(rows.csr.row_ptr);
  long long zero_blocks = 0;
  for (GO n = 0; n < model.owned.count; ++n) {
    const size_t r0 = row_ptr(2 * n), r1 = row_ptr(2 * n + 1), width = r1 - r0;
    for (size_t k = 0; k < width; k += 2) {
      const bool zero = refilled(r0 + k) == 0.0 && refilled(r0 + k + 1) == 0.0 && refilled(r1 + k) == 0.0 &&
                        refilled(r1 + k + 1) == 0.0;
      zero_blocks += zero;
    }
  }
  EXPECT_EQ(sum_over_ranks(zero_blocks, testkit::world()), cracked.broken_bonds);
}

// pd::carry_bond_factors by hand: node 0's family is the same in both lists and its
// factors are copied; node 1's grew (a caller's error) and is counted and left as
// built; node 2 was FEM and keeps its new factors.
TEST(BondState, CarriedFactorsCopyEqualFamiliesAndCountTheOthers) {
  const auto list = testkit::hand_list;
  const pd::NeighborList from = list({0, 2, 3, 3}, {5, 6, 7}, {0.0, 0.5, 0.0});
  const pd::NeighborList to = list({0, 2, 4, 6}, {5, 6, 7, 8, 1, 3}, {1, 1, 1, 1, 1, 1});
  EXPECT_EQ(pd::carry_bond_factors(from, to), 1);
  EXPECT_EQ(to_host_vector<double>(to.factor), (std::vector<double>{0.0, 0.5, 1, 1, 1, 1}));
  // A node whose members differ (same count) is counted too.
  const pd::NeighborList moved = list({0, 2, 2, 2}, {5, 9}, {0.0, 0.0});
  const pd::NeighborList target = list({0, 2, 2, 2}, {5, 6}, {1, 1});
  EXPECT_EQ(pd::carry_bond_factors(moved, target), 1);
  EXPECT_EQ(to_host_vector<double>(target.factor), (std::vector<double>{1, 1}));
  // No factors: every bond intact, nothing to carry.
  pd::NeighborList intact = from;
  intact.factor = DeviceView<double*>();
  EXPECT_EQ(pd::carry_bond_factors(intact, to), 0);
}
