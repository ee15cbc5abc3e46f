// Material zones: element scales by centre, bond scales as series means along the
// bond, checked entry by entry on the 10-node bar of test_coupled_csr.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/material_zones.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// The bar of test_coupled_csr.cpp (a = 1 per element, b = 0.5 per unit bond,
// q = b / 4 per bond of length 2) with E = 3 on [0, 2] and E = 2 on [6, 9].
const char* kZonedBar = R"(
domain: {dimension: 1, x: [0, 9], spacing: 1}
material: {E: 1, area: 1, zones: [{x: [0, 2], E: 3}, {x: [6, 9], E: 2}]}
regions: {pd: [{x: [4, 9]}]}
peridynamics: {m: 2}
job: {type: imposed_displacement, displacement: {u: "0"}}
)";

// Evaluates zones.bond_scale(a, b) for each pair inside a kernel.
std::vector<double> bond_scales(const MaterialZones& zones, const GridDesc& grid,
                                const std::vector<std::pair<GO, GO>>& pairs) {
  DeviceView<GO* [2]> p("pairs", pairs.size());
  DeviceView<double*> out("scales", pairs.size());
  auto hp = Kokkos::create_mirror_view(p);
  for (size_t k = 0; k < pairs.size(); ++k) hp(k, 0) = pairs[k].first, hp(k, 1) = pairs[k].second;
  Kokkos::deep_copy(p, hp);
  Kokkos::parallel_for(
      "test::bond_scales", RangePolicy(0, GO(pairs.size())),
      KOKKOS_LAMBDA(const GO k) { out(k) = zones.bond_scale(grid, p(k, 0), p(k, 1)); });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}

}  // namespace

TEST(MaterialZones, ZonedBarEntriesByHand) {
  const Model model = build_model(testkit::scene_from(kZonedBar), testkit::world());
  const auto K = testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, 1, testkit::world());
  const double b = 0.5, q = b / 4;
  auto k = [&](int i, int j) {
    const auto it = K.find({i, j});
    return it == K.end() ? 0.0 : it->second;
  };
  // FEM rows: elements [0, 1] and [1, 2] have their centres in the E = 3 zone.
  EXPECT_DOUBLE_EQ(k(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(k(1, 1), 6.0);
  EXPECT_DOUBLE_EQ(k(2, 1), -3.0);
  EXPECT_DOUBLE_EQ(k(2, 2), 4.0);
  EXPECT_DOUBLE_EQ(k(2, 3), -1.0);
  // PD row 5: the bond 5-6 ends on the zone's edge (all outside: scale 1); the
  // bond 5-7 is half in E = 2: 1 / (0.5 / 1 + 0.5 / 2) = 4 / 3.
  EXPECT_DOUBLE_EQ(k(5, 6), -b);
  EXPECT_DOUBLE_EQ(k(5, 7), -q * 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(k(5, 5), q + b + b + q * 4.0 / 3.0);
  // PD row 7: inside the zone except the bond to 5.
  EXPECT_DOUBLE_EQ(k(7, 5), -q * 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(k(7, 6), -2 * b);
  EXPECT_DOUBLE_EQ(k(7, 9), -2 * q);
  EXPECT_DOUBLE_EQ(k(7, 7), q * 4.0 / 3.0 + 2 * b + 2 * b + 2 * q);
}

TEST(MaterialZones, BondScalesInTwoDimensions) {
  // 5 x 5 grid, dx = 1; one zone [1, 3] x [1, 3] with scale 4.
  GridDesc grid;
  grid.dim = 2, grid.nx = 5, grid.ny = 5;
  MaterialZones zones;
  zones.boxes = DeviceView<Box*>("boxes", 1);
  zones.scale = DeviceView<double*>("scale", 1);
  Kokkos::deep_copy(zones.scale, 4.0);
  auto hb = Kokkos::create_mirror_view(zones.boxes);
  hb(0) = Box{1, 3, 1, 3};
  Kokkos::deep_copy(zones.boxes, hb);
  auto id = [&](int i, int j) { return grid.node(i, j); };
  const auto s = bond_scales(zones, grid,
                             {{id(0, 2), id(2, 2)},    // half inside, across the edge x = 1
                              {id(1, 2), id(3, 2)},    // inside, between two edges
                              {id(0, 1), id(2, 1)},    // half along the edge y = 1, half outside
                              {id(1, 1), id(3, 1)},    // along the edge y = 1
                              {id(0, 0), id(2, 2)},    // diagonal, half inside
                              {id(4, 4), id(0, 0)},    // diagonal through the zone
                              {id(0, 4), id(4, 4)},    // outside
                              {id(1, 2), id(2, 3)},    // diagonal from the edge x = 1 inwards
                              {id(1, 2), id(0, 3)}});  // diagonal from the edge x = 1 outwards
  EXPECT_NEAR(s[0], 1.0 / (0.5 + 0.5 / 4), 1e-12);
  EXPECT_NEAR(s[1], 4.0, 1e-12);
  // Along an edge the two sides act side by side: the mean of the two series means.
  EXPECT_NEAR(s[2], 0.5 * (1.0 / (0.5 + 0.5 / 4) + 1.0), 1e-6);
  EXPECT_NEAR(s[3], 0.5 * (4.0 + 1.0), 1e-6);
  EXPECT_NEAR(s[4], 1.0 / (0.5 + 0.5 / 4), 1e-6);
  EXPECT_NEAR(s[5], 1.0 / (0.5 + 0.5 / 4), 1e-6);
  EXPECT_DOUBLE_EQ(s[6], 1.0);
  // A bond that only touches an edge is wholly on one side: no sliver of the other
  // material (a 1e-6 sliver of a 1e8-times softer base would cut it a hundredfold).
  EXPECT_NEAR(s[7], 4.0, 1e-12);
  EXPECT_NEAR(s[8], 1.0, 1e-12);
}
