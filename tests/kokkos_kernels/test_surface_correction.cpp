// The surface correction's bond factors (kokkos_kernels/surface_correction.hpp): a
// four-node bar by hand, and an L-shaped plate against a brute-force sum over the
// families, with the cell fractions from the cut-out's geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/surface_correction.hpp"
#include "model/model.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

struct Corrected {
  pd::NeighborList list;
  DeviceView<pd::StencilEntry*> stencil;
};

// Families of the owned nodes [n0, n0 + count), all PD, with their factors corrected
// over the window [lo, hi).
Corrected corrected(const GridDesc& grid, GO n0, GO count, GO lo, GO hi, double m, pd::PartialVolumeRule rule,
                    bool moment, const Cutouts& cutouts) {
  Corrected c;
  DeviceView<std::uint8_t*> is_pd("test::is_pd", size_t(count));
  Kokkos::deep_copy(is_pd, 1);
  c.stencil = pd::make_stencil(grid.dim, m, rule, moment);
  c.list = pd::build_neighbor_list(grid, n0, count, is_pd, c.stencil, nullptr, cutouts);
  MaterialZones zones;
  zones.cutouts = cutouts;
  c.list.factor = pd::bond_factors(grid, n0, c.list, zones, double(pd::stencil_radius(m)) * grid.dx, {}, true);
  const pd::SurfaceFactors s = pd::surface_factors(grid, c.stencil, cutouts, lo, hi);
  pd::apply_surface_factors(grid, n0, c.list, c.stencil, s);
  return c;
}

}  // namespace

// m = 1 with PA-HHB: each node bonds to its two neighbours with beta = 1/2, so
// D_bulk = 2 (1/2) = 1. On nodes 0..3 the cell fractions are 1/2, 1, 1, 1/2:
// D_0 = w_1 / 2 = 1/2 (g_0 = 2), D_1 = (w_0 + w_2) / 2 = 3/4 (g_1 = 4/3). Bond (0, 1):
// w_0 w_1 (g_0 + g_1) / 2 = (1/2) (5/3) = 5/6; bond (1, 2): (4/3 + 4/3) / 2 = 4/3. The
// energy of a uniform stretch is then (5/6 + 4/3 + 5/6) / 2 = 3/2 = (w_0 + ... + w_3)
// D_bulk / 2: the domain's length, 3, times the bulk's.
TEST(SurfaceCorrection, AFourNodeBarByHand) {
  GridDesc grid;
  grid.dim = 1, grid.nx = 4, grid.dx = 1.0;
  const Corrected c = corrected(grid, 0, 4, 0, 4, 1.0, pd::PartialVolumeRule::HHB, false, {});
  const auto off = to_host_vector(c.list.offsets);
  const auto nbr = to_host_vector(c.list.neighbor);
  const auto factor = to_host_vector(c.list.factor);
  const std::map<std::pair<GO, GO>, double> expected = {{{0, 1}, 5.0 / 6.0}, {{1, 0}, 5.0 / 6.0},
                                                        {{1, 2}, 4.0 / 3.0}, {{2, 1}, 4.0 / 3.0},
                                                        {{2, 3}, 5.0 / 6.0}, {{3, 2}, 5.0 / 6.0}};
  ASSERT_EQ(off[size_t(4)], expected.size());
  for (GO n = 0; n < 4; ++n)
    for (size_t q = off[size_t(n)]; q < off[size_t(n + 1)]; ++q) {
      const auto it = expected.find({n, nbr[q]});
      ASSERT_NE(it, expected.end()) << n << " -> " << nbr[q];
      EXPECT_NEAR(factor[q], it->second, 1e-15) << n << " -> " << nbr[q];
    }
}

// An L-shaped plate (a cut-out takes its lower right corner), moment-matched weights
// at m = 3, split over the ranks: every bond's factor against the formula summed over
// the whole plate's families, with the cells' fractions from the cut-out's box.
TEST(SurfaceCorrection, AnLShapedPlateAgainstBruteForce) {
  GridDesc grid;
  grid.dim = 2, grid.nx = 15, grid.ny = 12, grid.dx = 0.5, grid.x0 = 0.0, grid.y0 = 0.0;
  const Box cut{4.0, 7.0, 0.0, 2.0};  // x in [4, 7] (the right edge), y in [0, 2]
  Cutouts cutouts;
  cutouts.boxes = to_device("test::cutouts", std::vector<Box>{cut});
  const double m = 3.0;
  const GO N = grid.num_nodes();
  const Corrected all = corrected(grid, 0, N, 0, N, m, pd::PartialVolumeRule::HHB, true, cutouts);
  const auto st = to_host_vector(all.stencil);
  const auto off = to_host_vector(all.list.offsets);
  const auto nbr = to_host_vector(all.list.neighbor);
  const auto which = to_host_vector(all.list.stencil);

  // w: the cells around a node whose centres lie outside the cut-out, of 4.
  auto cell_in = [&](GO ci, GO cj) {
    if (ci < 0 || cj < 0 || ci + 1 >= grid.nx || cj + 1 >= grid.ny) return false;
    const double xc = (double(ci) + 0.5) * grid.dx, yc = (double(cj) + 0.5) * grid.dx;
    return !(xc > cut.xmin && xc < cut.xmax && yc > cut.ymin && yc < cut.ymax);
  };
  std::vector<double> w(static_cast<size_t>(N));
  for (GO g = 0; g < N; ++g) {
    const GO i = g % grid.nx, j = g / grid.nx;
    w[size_t(g)] = (cell_in(i - 1, j - 1) + cell_in(i, j - 1) + cell_in(i - 1, j) + cell_in(i, j)) / 4.0;
  }
  double bulk[2] = {0, 0};
  for (size_t s = 0; s < st.size(); ++s) {
    const double n[2] = {st[size_t(s)].di / st[size_t(s)].s, st[size_t(s)].dj / st[size_t(s)].s};
    for (int a = 0; a < 2; ++a) bulk[a] += st[size_t(s)].beta * std::pow(n[a], 4) * st[size_t(s)].s;
  }
  std::vector<double> g_factor(size_t(2 * N), 1.0);
  for (GO g = 0; g < N; ++g) {
    double D[2] = {0, 0};
    for (size_t q = off[size_t(g)]; q < off[size_t(g + 1)]; ++q) {
      const pd::StencilEntry e = st[size_t(which[q])];
      const double n[2] = {e.di / e.s, e.dj / e.s};
      for (int a = 0; a < 2; ++a) D[a] += w[size_t(nbr[q])] * e.beta * std::pow(n[a], 4) * e.s;
    }
    for (int a = 0; a < 2; ++a)
      if (D[a] > 0) g_factor[size_t(2 * g + a)] = bulk[a] / D[a];
  }
  auto expected = [&](GO a, GO b, const pd::StencilEntry& e) {
    double sum = 0;
    const double n[2] = {e.di / e.s, e.dj / e.s};
    for (int x = 0; x < 2; ++x) {
      if (n[x] == 0) continue;
      const double G = 0.5 * (g_factor[size_t(2 * a + x)] + g_factor[size_t(2 * b + x)]);
      sum += n[x] * n[x] / (G * G);
    }
    return w[size_t(a)] * w[size_t(b)] / std::sqrt(sum);
  };

  // This rank's owned nodes, its window the owned range and a horizon of ghosts.
  const BlockRange own = block_partition(N, mpi_rank(testkit::world()), mpi_size(testkit::world()));
  const GO reach = column_reach(grid, m, true, pd::ForceModel::BondBased);
  const GO lo = std::max<GO>(0, own.first - reach), hi = std::min<GO>(N, own.first + own.count + reach);
  const Corrected mine = corrected(grid, own.first, own.count, lo, hi, m, pd::PartialVolumeRule::HHB, true, cutouts);
  const auto moff = to_host_vector(mine.list.offsets);
  const auto mnbr = to_host_vector(mine.list.neighbor);
  const auto mwhich = to_host_vector(mine.list.stencil);
  const auto mfactor = to_host_vector(mine.list.factor);
  int bulk_bonds = 0, corrected_bonds = 0;
  for (GO n = 0; n < own.count; ++n) {
    const GO a = own.first + n;
    for (size_t q = moff[size_t(n)]; q < moff[size_t(n + 1)]; ++q) {
      const double want = expected(a, mnbr[q], st[size_t(mwhich[q])]);
      EXPECT_NEAR(mfactor[q], want, 1e-14 * want) << a << " -> " << mnbr[q];
      if (mfactor[q] == 1.0) ++bulk_bonds;
      else ++corrected_bonds;
    }
  }
  // The plate is 15 x 12 nodes with a horizon of 3.5 spacings' reach: most bonds are
  // corrected, and some are exactly 1, but only on ranks holding the middle rows.
  EXPECT_GT(corrected_bonds + bulk_bonds, 0);
  EXPECT_GT(sum_over_ranks((long long)bulk_bonds, testkit::world()), 0);

  // Symmetric: the factor of a -> b is that of b -> a, exactly (K stays symmetric).
  const auto afactor = to_host_vector(all.list.factor);
  std::map<std::pair<GO, GO>, double> by_pair;
  for (GO g = 0; g < N; ++g)
    for (size_t q = off[size_t(g)]; q < off[size_t(g + 1)]; ++q) by_pair[{g, nbr[q]}] = afactor[q];
  for (const auto& [ab, f] : by_pair) EXPECT_EQ(f, by_pair.at({ab.second, ab.first}));
}
