// The PD region's growth (src/model/region_growth.hpp): which FEM nodes a strain
// field marks, against the field's own strains; the nodes a growth turns PD, against
// the distances; and the bonds' state kept across the new families
// (build_families' `previous`, pd::carry_bond_factors), against the old families.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "linalg/linear_system.hpp"
#include "model/region_growth.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A 4 x 2 plate, dx = 0.25, with a PD box in its middle (x in [1.5, 2.5], y in [0.5, 1.5]).
const char* kPlate = R"(
domain: {dimension: 2, x: [0, 4], y: [0, 2], spacing: 0.25}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [1.5, 2.5], y: [0.5, 1.5]}]}
peridynamics: {m: 3}
job: {type: imposed_displacement, displacement: {u: x, v: 0}}
)";

bool in_box(double x, double y) { return x >= 1.5 - 1e-9 && x <= 2.5 + 1e-9 && y >= 0.5 - 1e-9 && y <= 1.5 + 1e-9; }

// A scene's coupled model, families and rows, and a displacement field on the rows'
// columns, for the growth tests in 2D (kPlate) and 3D (kBlock).
struct Coupled {
  Model model;
  Families families;
  CoupledRows rows;
  explicit Coupled(const char* yaml) {
    model = build_model(testkit::scene_from(yaml), testkit::world());
    families = build_families(model, testkit::world());
    rows = assemble_coupled_rows(rows_input(model, families));
  }
  // u = field(x, y, z) at the owned nodes (its first dim components), on the rows' columns.
  template <class Field>
  DeviceView<double*> columns_of(Field field) const {
    const int dim = model.dim();
    std::vector<double> u(size_t(model.owned_dofs()));
    for (GO n = 0; n < model.owned.count; ++n) {
      const GO g = model.owned.first + n;
      const std::array<double, 3> v = field(model.grid.x(g), model.grid.y(g), model.grid.z(g));
      for (int c = 0; c < dim; ++c) u[size_t(dim * n + c)] = v[size_t(c)];
    }
    const ColumnImporter importer(testkit::world(), dim, model.num_nodes(), rows.columns);
    return importer.to_columns(to_device("test::u", u));
  }
  long long owned_fem_nodes() const {
    const std::vector<std::uint8_t> pd = to_host_vector<std::uint8_t>(model.owned_is_pd);
    long long n = 0;
    for (std::uint8_t p : pd) n += p == 0;
    return n;
  }
};

long long global_count(const std::vector<long long>& v) { return sum_over_ranks((long long)v.size(), testkit::world()); }

}  // namespace

// A uniaxial strain eps0 along 30 degrees, u = eps0 (n . x) n: every cell's largest
// principal strain is eps0, so a limit just below it marks every FEM node (each is a
// corner of a cell) and one just above marks none. A rigid motion marks none.
TEST(RegionGrowth, MarksEveryFemNodeOfAUniformStrainAndNoneOfARigidMotion) {
  const Coupled p(kPlate);
  const double eps0 = 1e-3, c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const auto uniaxial = p.columns_of([&](double x, double y, double) {
    const double t = eps0 * (c * x + s * y);
    return std::array<double, 3>{t * c, t * s, 0};
  });
  const std::vector<long long> all = strained_fem_nodes(p.model, p.rows.columns, uniaxial, 0.999 * eps0);
  EXPECT_EQ((long long)all.size(), p.owned_fem_nodes());
  EXPECT_EQ(global_count(all), p.model.fem_nodes);
  EXPECT_EQ(global_count(strained_fem_nodes(p.model, p.rows.columns, uniaxial, 1.001 * eps0)), 0);

  const auto rigid = p.columns_of([](double x, double y, double) { return std::array<double, 3>{0.3 - 0.01 * y, -0.2 + 0.01 * x, 0}; });
  EXPECT_EQ(global_count(strained_fem_nodes(p.model, p.rows.columns, rigid, 1e-12)), 0);
}

// u = (k x^2 / 2, 0): a cell's strain at its centre is k x_c exactly, so with the
// limit 3 k the cells right of x = 3 qualify, and their corners are the nodes at
// x >= 3 (all FEM: the box ends at x = 2.5).
TEST(RegionGrowth, MarksTheCornersOfTheCellsPastTheLimit) {
  const Coupled p(kPlate);
  const double k = 1e-3;
  const auto u = p.columns_of([&](double x, double, double) { return std::array<double, 3>{0.5 * k * x * x, 0, 0}; });
  const std::vector<long long> marked = strained_fem_nodes(p.model, p.rows.columns, u, 3.0 * k);
  long long expected = 0;
  for (GO n = 0; n < p.model.owned.count; ++n) expected += p.model.grid.x(p.model.owned.first + n) >= 3.0 - 1e-9;
  EXPECT_EQ((long long)marked.size(), expected);
  for (long long g : marked) EXPECT_GE(p.model.grid.x(g), 3.0 - 1e-9) << "node " << g;
  EXPECT_EQ(global_count(marked), 5 * 9);  // x = 3, 3.25, ..., 4 on 9 rows
}

// A seed at (3.5, 1) with radius 0.6: the nodes within 0.6 of it turn PD on every
// rank's window (flags of its neighbours' nodes included), and the counts follow.
TEST(RegionGrowth, TurnsTheNodesWithinTheRadiusPdOnEveryWindow) {
  Coupled p(kPlate);
  const GridDesc& grid = p.model.grid;
  const GO seed = grid.node(14, 4);  // (3.5, 1.0)
  std::vector<long long> seeds;
  if (mpi_rank(testkit::world()) == 0) seeds.push_back(seed);
  auto near_seed = [&](double x, double y) { return std::hypot(x - 3.5, y - 1.0) <= 0.6 + 1e-9; };
  long long expected_added = 0;
  for (GO g = 0; g < grid.num_nodes(); ++g) expected_added += near_seed(grid.x(g), grid.y(g)) && !in_box(grid.x(g), grid.y(g));
  ASSERT_GT(expected_added, 20);
  const long long pd_before = p.model.pd_nodes, elements_before = p.model.elements;

  const long long added = grow_pd_region(p.model, seeds, 0.6, {}, testkit::world());
  EXPECT_EQ(added, expected_added);
  EXPECT_EQ(p.model.pd_nodes, pd_before + expected_added);
  EXPECT_EQ(p.model.fem_nodes + p.model.pd_nodes, grid.num_nodes());
  EXPECT_LT(p.model.elements, elements_before);
  const std::vector<std::uint8_t> is_pd = to_host_vector<std::uint8_t>(p.model.owned_is_pd);
  for (GO n = 0; n < p.model.owned.count; ++n) {
    const GO g = p.model.owned.first + n;
    EXPECT_EQ(is_pd[size_t(n)] != 0, in_box(grid.x(g), grid.y(g)) || near_seed(grid.x(g), grid.y(g))) << "node " << g;
  }
  const std::vector<std::uint8_t> flags = to_host_vector<std::uint8_t>(p.model.regions.flags);
  for (size_t k = 0; k < flags.size(); ++k) {
    const GO g = p.model.regions.lo + GO(k);
    EXPECT_EQ(flags[k] != 0, in_box(grid.x(g), grid.y(g)) || near_seed(grid.x(g), grid.y(g))) << "window node " << g;
  }
  // No seed anywhere: nothing changes.
  EXPECT_EQ(grow_pd_region(p.model, {}, 0.6, {}, testkit::world()), 0);
}

// The same seed with the nodes x >= 3.5 kept FEM (fracture.grow_pd.exclude): only the
// nodes within the radius left of x = 3.5 turn PD, those on the box's edge staying FEM.
TEST(RegionGrowth, ExcludedNodesStayFem) {
  Coupled p(kPlate);
  const GridDesc& grid = p.model.grid;
  std::vector<long long> seeds;
  if (mpi_rank(testkit::world()) == 0) seeds.push_back(grid.node(14, 4));  // (3.5, 1.0)
  const std::vector<Box> exclude{{3.5, 4.0, 0.0, 2.0}};
  auto turns = [&](double x, double y) { return std::hypot(x - 3.5, y - 1.0) <= 0.6 + 1e-9 && x < 3.5 - 1e-9; };
  long long expected_added = 0;
  for (GO g = 0; g < grid.num_nodes(); ++g) expected_added += turns(grid.x(g), grid.y(g)) && !in_box(grid.x(g), grid.y(g));
  ASSERT_GT(expected_added, 5);
  EXPECT_EQ(grow_pd_region(p.model, seeds, 0.6, exclude, testkit::world()), expected_added);
  const std::vector<std::uint8_t> is_pd = to_host_vector<std::uint8_t>(p.model.owned_is_pd);
  for (GO n = 0; n < p.model.owned.count; ++n) {
    const GO g = p.model.owned.first + n;
    EXPECT_EQ(is_pd[size_t(n)] != 0, in_box(grid.x(g), grid.y(g)) || turns(grid.x(g), grid.y(g))) << "node " << g;
  }
}

// Broken bonds stay broken when the region grows: the old PD nodes' new families
// carry their factors bond for bond, the new PD nodes' bonds are intact.
TEST(RegionGrowth, NewFamiliesKeepTheOldBondsState) {
  Coupled p(kPlate);
  p.model.bonds_break = true;  // as a fracture scene: every bond keeps a factor
  const Families old = build_families(p.model, testkit::world());
  {
    auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), old.list.factor);
    for (size_t q = 0; q < f.extent(0); ++q) f(q) = q % 3 == 0 ? 0.0 : 1.0;
    Kokkos::deep_copy(old.list.factor, f);
  }
  std::vector<long long> seeds;
  if (mpi_rank(testkit::world()) == 0) seeds.push_back(p.model.grid.node(14, 4));
  ASSERT_GT(grow_pd_region(p.model, seeds, 0.6, {}, testkit::world()), 0);
  const Families grown = build_families(p.model, testkit::world(), &old);
  EXPECT_GT(grown.bonds, old.bonds);

  const auto off_a = to_host_vector<size_t>(old.list.offsets), off_b = to_host_vector<size_t>(grown.list.offsets);
  const auto nbr_a = to_host_vector<GO>(old.list.neighbor), nbr_b = to_host_vector<GO>(grown.list.neighbor);
  const auto fa = to_host_vector<double>(old.list.factor), fb = to_host_vector<double>(grown.list.factor);
  long long carried = 0, fresh = 0;
  for (size_t n = 0; n + 1 < off_b.size(); ++n) {
    const size_t len_a = off_a[n + 1] - off_a[n], len_b = off_b[n + 1] - off_b[n];
    if (len_a == 0) {  // FEM before: a new PD node's bonds, all intact
      for (size_t k = 0; k < len_b; ++k) EXPECT_EQ(fb[off_b[n] + k], 1.0) << "node " << n;
      fresh += len_b > 0;
      continue;
    }
    ASSERT_EQ(len_a, len_b) << "node " << n;
    for (size_t k = 0; k < len_a; ++k) {
      EXPECT_EQ(nbr_a[off_a[n] + k], nbr_b[off_b[n] + k]);
      EXPECT_EQ(fa[off_a[n] + k], fb[off_b[n] + k]) << "node " << n << ", bond " << k;
    }
    ++carried;
  }
  EXPECT_EQ(sum_over_ranks(carried, testkit::world()), 25);  // the box's 5 x 5 nodes
  EXPECT_GT(sum_over_ranks(fresh, testkit::world()), 20);
}

// With the surface correction (kokkos_kernels/surface_correction.hpp) the factors come
// from the geometry alone, so a grown region's bonds - carried for the old PD nodes,
// new for the others - are those of a model built with the grown region from the start,
// bit for bit; on this small plate almost every node is within a horizon of an edge.
TEST(RegionGrowth, CorrectedFactorsOfAGrownRegionAreThoseOfItsFinalShape) {
  Coupled p(kPlate);
  p.model.surface_correction = true;
  const Families old = build_families(p.model, testkit::world());
  std::vector<long long> seeds;
  if (mpi_rank(testkit::world()) == 0) seeds.push_back(p.model.grid.node(14, 4));
  ASSERT_GT(grow_pd_region(p.model, seeds, 0.6, {}, testkit::world()), 0);
  const Families grown = build_families(p.model, testkit::world(), &old);
  const Families fresh = build_families(p.model, testkit::world());
  const auto fg = to_host_vector<double>(grown.list.factor), ff = to_host_vector<double>(fresh.list.factor);
  ASSERT_EQ(fg.size(), ff.size());
  long long corrected = 0;
  for (size_t q = 0; q < fg.size(); ++q) {
    EXPECT_EQ(fg[q], ff[q]) << "bond " << q;
    corrected += ff[q] != 1.0;
  }
  EXPECT_GT(sum_over_ranks(corrected, testkit::world()), 100);
}

namespace {

// A 3D block 2 x 1 x 1, dx = 0.25, hexahedra with a PD box in its middle (x in [0.75,
// 1.25], y and z in [0.25, 0.75]), for the 3D growth (element_strain.hpp's
// cell_principal_strain_3d and the sphere of grow_pd_region).
const char* kBlock = R"(
domain: {dimension: 3, x: [0, 2], y: [0, 1], z: [0, 1], spacing: 0.25}
material: {E: 1, nu: 0.25}
regions: {pd: [{x: [0.75, 1.25], y: [0.25, 0.75], z: [0.25, 0.75]}]}
peridynamics: {m: 1.5}
job: {type: imposed_displacement, displacement: {u: x, v: 0, w: 0}}
)";

bool in_block_box(double x, double y, double z) {
  const double t = 1e-9;
  return x >= 0.75 - t && x <= 1.25 + t && y >= 0.25 - t && y <= 0.75 + t && z >= 0.25 - t && z <= 0.75 + t;
}

// u = (R diag(lambda) R^T + W) x with W antisymmetric (a rotation, no strain) and R a
// rotation about (1, 2, 2) / 3 by 0.7: every hexahedron's strain is R diag(lambda) R^T,
// whose largest principal value is max(lambda).
std::array<std::array<double, 3>, 3> strained_gradient(const std::array<double, 3>& lambda, double spin) {
  const double n[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, t = 0.7, c = std::cos(t), s = std::sin(t);
  double R[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double cross = a == b ? 0.0 : (((b - a + 3) % 3 == 1) ? -1.0 : 1.0) * n[3 - a - b];
      R[a][b] = c * (a == b) + (1 - c) * n[a] * n[b] + s * cross;
    }
  std::array<std::array<double, 3>, 3> A{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      for (int k = 0; k < 3; ++k) A[size_t(a)][size_t(b)] += R[a][k] * lambda[size_t(k)] * R[b][k];
      A[size_t(a)][size_t(b)] += spin * (a == b ? 0.0 : (a < b ? 1.0 : -1.0) * (a + b == 1 ? 1.0 : a + b == 2 ? 0.5 : -0.3));
    }
  return A;
}

}  // namespace

TEST(RegionGrowth3D, MarksEveryFemNodeOfAUniformStrainAndNoneOfARigidMotion) {
  const Coupled b(kBlock);
  for (const std::array<double, 3>& lambda : {std::array<double, 3>{1e-3, -2e-3, 4e-4},
                                              std::array<double, 3>{-5e-4, 7e-4, 7e-4}}) {
    const double top = std::max({lambda[0], lambda[1], lambda[2]});
    const auto A = strained_gradient(lambda, 3e-3);
    const auto u = b.columns_of([&](double x, double y, double z) {
      std::array<double, 3> v{};
      for (int a = 0; a < 3; ++a) v[size_t(a)] = A[size_t(a)][0] * x + A[size_t(a)][1] * y + A[size_t(a)][2] * z;
      return v;
    });
    const std::vector<long long> all = strained_fem_nodes(b.model, b.rows.columns, u, (1 - 1e-6) * top);
    EXPECT_EQ((long long)all.size(), b.owned_fem_nodes());
    EXPECT_EQ(global_count(all), b.model.fem_nodes);
    EXPECT_EQ(global_count(strained_fem_nodes(b.model, b.rows.columns, u, (1 + 1e-6) * top)), 0);
  }
  const auto W = strained_gradient({0, 0, 0}, 1e-2);
  const auto rigid = b.columns_of([&](double x, double y, double z) {
    std::array<double, 3> v{0.3, -0.2, 0.1};
    for (int a = 0; a < 3; ++a) v[size_t(a)] += W[size_t(a)][0] * x + W[size_t(a)][1] * y + W[size_t(a)][2] * z;
    return v;
  });
  EXPECT_EQ(global_count(strained_fem_nodes(b.model, b.rows.columns, rigid, 1e-12)), 0);
}

// u = (0, 0, k z^2 / 2): a hexahedron's strain at its centre is k z_c exactly, so with
// the limit 0.6 k the cells above z = 0.6 (centres 0.625, 0.875) qualify, and their FEM
// corners are the FEM nodes at z >= 0.5.
TEST(RegionGrowth3D, MarksTheCornersOfTheCellsPastTheLimit) {
  const Coupled b(kBlock);
  const double k = 1e-3;
  const auto u = b.columns_of([&](double, double, double z) { return std::array<double, 3>{0, 0, 0.5 * k * z * z}; });
  const std::vector<long long> marked = strained_fem_nodes(b.model, b.rows.columns, u, 0.6 * k);
  const GridDesc& g = b.model.grid;
  long long expected = 0;
  for (GO g0 = 0; g0 < g.num_nodes(); ++g0)
    expected += g.z(g0) >= 0.5 - 1e-9 && !in_block_box(g.x(g0), g.y(g0), g.z(g0));
  EXPECT_EQ(global_count(marked), expected);
  EXPECT_EQ(expected, 9 * 5 * 3 - 3 * 3 * 2);  // three planes of 9 x 5, less the box's nodes at z = 0.5, 0.75
  for (long long n : marked) EXPECT_GE(g.z(n), 0.5 - 1e-9) << "node " << n;
}

// The same field on the block less a cut-out over x in [1.5, 2], z in [0.5, 1]: its
// cells strain past the limit too (the field is imposed on every node), but they are
// no part of the body, so only the corners of the uncut cells above z = 0.6 are
// marked - none at x > 1.5, where the nodes at z = 0.5 have no qualifying uncut cell.
TEST(RegionGrowth3D, CellsOfACutOutMarkNothing) {
  const Coupled b(R"(
domain: {dimension: 3, x: [0, 2], y: [0, 1], z: [0, 1], spacing: 0.25, cutouts: [{x: [1.5, 2], y: [0, 1], z: [0.5, 1]}]}
material: {E: 1, nu: 0.25}
regions: {pd: [{x: [0.75, 1.25], y: [0.25, 0.75], z: [0.25, 0.75]}]}
peridynamics: {m: 1.5}
job: {type: imposed_displacement, displacement: {u: x, v: 0, w: 0}}
)");
  const double k = 1e-3;
  const auto u = b.columns_of([&](double, double, double z) { return std::array<double, 3>{0, 0, 0.5 * k * z * z}; });
  const std::vector<long long> marked = strained_fem_nodes(b.model, b.rows.columns, u, 0.6 * k);
  const GridDesc& g = b.model.grid;
  EXPECT_EQ(global_count(marked), 7 * 5 * 3 - 3 * 3 * 2);  // x in 0..1.5, three planes, less the box's nodes
  for (long long n : marked) {
    EXPECT_GE(g.z(n), 0.5 - 1e-9) << "node " << n;
    EXPECT_LE(g.x(n), 1.5 + 1e-9) << "node " << n;
  }
}

// A seed at (1.75, 0.5, 0.5) with radius 0.4: the nodes within 0.4 of it, a sphere,
// turn PD on every rank's window, and the counts follow.
TEST(RegionGrowth3D, TurnsTheNodesWithinTheSphereOfTheRadiusPd) {
  Coupled b(kBlock);
  const GridDesc& g = b.model.grid;
  std::vector<long long> seeds;
  if (mpi_rank(testkit::world()) == 0) seeds.push_back(g.node(7, 2, 2));
  auto near_seed = [&](GO n) { return std::hypot(g.x(n) - 1.75, g.y(n) - 0.5, g.z(n) - 0.5) <= 0.4 + 1e-9; };
  long long expected_added = 0;
  for (GO n = 0; n < g.num_nodes(); ++n) expected_added += near_seed(n) && !in_block_box(g.x(n), g.y(n), g.z(n));
  EXPECT_EQ(expected_added, 19);  // offsets with |d| <= 1.6 cells: 1 + 6 + 12, all FEM
  const long long pd_before = b.model.pd_nodes;
  EXPECT_EQ(grow_pd_region(b.model, seeds, 0.4, {}, testkit::world()), expected_added);
  EXPECT_EQ(b.model.pd_nodes, pd_before + expected_added);
  const std::vector<std::uint8_t> flags = to_host_vector<std::uint8_t>(b.model.regions.flags);
  for (size_t q = 0; q < flags.size(); ++q) {
    const GO n = b.model.regions.lo + GO(q);
    EXPECT_EQ(flags[q] != 0, in_block_box(g.x(n), g.y(n), g.z(n)) || near_seed(n)) << "window node " << n;
  }
}
