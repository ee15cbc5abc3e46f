// Cut-outs in 3D (kokkos_kernels/cutouts.hpp): which cells, nodes and bonds a block
// with a corner taken out and a cavity inside keeps - by hand, by sampling every
// bond's segment, in the families, in the state-based rows' bond window and in the
// zones' scales.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/material_zones.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

// A 7^3 grid at dx = 0.5 off the origin, less three boxes (in node indices):
//   - the corner octant [3, 6]^3, whose re-entrant corner is node (3, 3, 3);
//   - a cavity [1, 2] x [1, 3] x [2, 4], one cell thin in x, which removes no node
//     (every node on it has cells outside) but cuts the bonds through it;
//   - a notch [4, 5] x [0, 2] x [0, 1] in the faces y = 0 and z = 0, one cell thin in
//     x: its mouth cuts the bonds along those faces across it.
struct Block {
  GridDesc grid{3, 7, 7, -1.5, 0.5, 0.5, 7, 2.0};
  std::vector<Box> boxes{box(3, 6, 3, 6, 3, 6), box(1, 2, 1, 3, 2, 4), box(4, 5, 0, 2, 0, 1)};

  Box box(int i0, int i1, int j0, int j1, int k0, int k1) const {
    const double d = grid.dx;
    return {grid.x0 + d * i0, grid.x0 + d * i1, grid.y0 + d * j0, grid.y0 + d * j1, grid.z0 + d * k0, grid.z0 + d * k1};
  }
  GO node(int i, int j, int k) const { return grid.node(i, j, k); }
  bool cell_cut(int i, int j, int k) const { return cell_is_cut(boxes.data(), boxes.size(), grid, i, j, k); }
  bool removed(GO g) const { return node_is_removed(boxes.data(), boxes.size(), grid, g); }
  bool removed(int i, int j, int k) const { return removed(node(i, j, k)); }
  bool cut(GO a, GO b) const { return bond_is_cut(boxes.data(), boxes.size(), grid, a, b); }
  bool cut(int i0, int j0, int k0, int i1, int j1, int k1) const { return cut(node(i0, j0, k0), node(i1, j1, k1)); }
  Cutouts cutouts() const {
    Cutouts c;
    c.boxes = to_device("test::cutouts", boxes);
    return c;
  }
};

// Whether some point of segment a -> b lies outside the closed body (the union of the
// uncut cells), by sampling 400 points, each tested against every cell whose closure
// holds it: the reference for bond_is_cut. A bond of at most 3 cells per axis crosses
// grid planes at multiples of 1/3 and 1/2 of its length, so its pieces are at least
// 1/6 of it long, and every piece holds dozens of samples.
bool sampled_outside(const Block& B, GO a, GO b) {
  const GridDesc& g = B.grid;
  const double h = 1e-7;  // in cells
  for (int s = 0; s <= 400; ++s) {
    const double t = s / 400.0, p[3] = {double(g.ix(a)) + t * double(g.ix(b) - g.ix(a)),
                                         double(g.iy(a)) + t * double(g.iy(b) - g.iy(a)),
                                         double(g.iz(a)) + t * double(g.iz(b) - g.iz(a))};
    bool in_body = false;
    for (GO k = GO(std::floor(p[2] - h)); k <= GO(std::floor(p[2] + h)); ++k)
      for (GO j = GO(std::floor(p[1] - h)); j <= GO(std::floor(p[1] + h)); ++j)
        for (GO i = GO(std::floor(p[0] - h)); i <= GO(std::floor(p[0] + h)); ++i)
          in_body = in_body || (i >= 0 && j >= 0 && k >= 0 && i + 1 < g.nx && j + 1 < g.ny && k + 1 < g.nz &&
                                !B.cell_cut(int(i), int(j), int(k)));
    if (!in_body) return true;
  }
  return false;
}

}  // namespace

TEST(Cutouts3D, CellsAndNodesOfABlockByHand) {
  const Block B;
  EXPECT_TRUE(B.cell_cut(3, 3, 3));   // the octant's first cell
  EXPECT_TRUE(B.cell_cut(5, 5, 5));
  EXPECT_FALSE(B.cell_cut(2, 3, 3));  // beside it in x
  EXPECT_FALSE(B.cell_cut(3, 3, 2));  // below it in z
  EXPECT_TRUE(B.cell_cut(1, 1, 2));   // the cavity
  EXPECT_TRUE(B.cell_cut(1, 2, 3));
  EXPECT_FALSE(B.cell_cut(0, 1, 2));
  EXPECT_FALSE(B.cell_cut(1, 1, 4));
  // Nodes on the octant's faces, edges and re-entrant corner stay; those all of whose
  // cells are cut go, the block's own faces and corner included.
  EXPECT_FALSE(B.removed(3, 3, 3));
  EXPECT_FALSE(B.removed(3, 5, 5));
  EXPECT_FALSE(B.removed(4, 3, 6));
  EXPECT_TRUE(B.removed(4, 4, 4));
  EXPECT_TRUE(B.removed(6, 6, 6));
  EXPECT_TRUE(B.removed(6, 4, 5));
  EXPECT_FALSE(B.removed(1, 2, 3));  // a cavity's node has cells outside it
  int removed = 0;
  for (GO g = 0; g < B.grid.num_nodes(); ++g) removed += B.removed(g);
  EXPECT_EQ(removed, 27);  // i, j, k in 4..6
}

TEST(Cutouts3D, BondsOfABlockByHand) {
  const Block B;
  EXPECT_TRUE(B.cut(0, 2, 3, 3, 2, 3));   // through the cavity
  EXPECT_FALSE(B.cut(1, 1, 3, 1, 3, 3));  // in the cavity's face x = 1
  EXPECT_FALSE(B.cut(0, 1, 2, 3, 1, 2));  // along the cavity's edge
  EXPECT_TRUE(B.cut(2, 4, 4, 4, 4, 4));   // to a removed node
  EXPECT_FALSE(B.cut(3, 4, 4, 3, 5, 5));  // in the octant's face x = 3
  EXPECT_FALSE(B.cut(2, 4, 4, 4, 4, 2));  // over the octant's edge x = z = 3, material on both sides
  EXPECT_TRUE(B.cut(2, 4, 4, 4, 4, 3));   // under it: through the octant, to a node on its face
  EXPECT_TRUE(B.cut(2, 2, 2, 4, 4, 4));   // through the re-entrant corner into a removed node
  EXPECT_FALSE(B.cut(2, 2, 2, 3, 3, 3));  // to the re-entrant corner
  EXPECT_FALSE(B.cut(4, 4, 2, 5, 5, 3));  // below the octant, to its face z = 3
  EXPECT_TRUE(B.cut(3, 1, 0, 6, 1, 0));   // along the face z = 0 across the notch's mouth
  EXPECT_TRUE(B.cut(3, 0, 0, 6, 0, 0));   // along the block's edge across it
  EXPECT_FALSE(B.cut(3, 1, 1, 6, 1, 1));  // along the notch's top face, material above
  EXPECT_FALSE(B.cut(3, 3, 0, 6, 3, 0));  // along the face z = 0 past the notch's end
}

// Every bond within 3 spacings against the sampled reference: cut
// exactly when some point of it lies outside the body.
TEST(Cutouts3D, EveryBondAgreesWithSamplingItsSegment) {
  const Block B;
  const GridDesc& g = B.grid;
  int checked = 0, cut = 0, through = 0;
  for (GO a = 0; a < g.num_nodes(); ++a)
    for (int dk = -3; dk <= 3; ++dk)
      for (int dj = -3; dj <= 3; ++dj)
        for (int di = -3; di <= 3; ++di) {
          const GO i = g.ix(a) + di, j = g.iy(a) + dj, k = g.iz(a) + dk;
          if ((di == 0 && dj == 0 && dk == 0) || !g.inside(i, j, k) || di * di + dj * dj + dk * dk > 9) continue;
          const GO b = g.node(i, j, k);
          const bool outside = sampled_outside(B, a, b), ends = B.removed(a) || B.removed(b);
          EXPECT_EQ(B.cut(a, b), outside) << a << " -> " << b;
          if (ends) {
            EXPECT_TRUE(outside) << a << " -> " << b;  // a removed node lies outside
          }
          ++checked;
          cut += outside;
          through += outside && !ends;
        }
  EXPECT_GT(checked, 20000);
  EXPECT_GT(cut, 3000);
  EXPECT_GT(through, 500);  // the cavity, the notch and the octant's corner cut bonds between kept nodes
}

// The families of an all-PD block (split over the ranks) hold exactly the bonds that
// are not cut; the bond window of the state-based rows zeroes exactly the cut ones.
TEST(Cutouts3D, FamiliesAndTheBondWindowLeaveOutExactlyTheCutBonds) {
  const Block B;
  const GridDesc& g = B.grid;
  const Cutouts cutouts = B.cutouts();
  const BlockRange own = block_partition(g.num_nodes(), mpi_rank(testkit::world()), mpi_size(testkit::world()));
  DeviceView<std::uint8_t*> all_pd("test::is_pd", own.count);
  Kokkos::deep_copy(all_pd, 1);
  const auto stencil = pd::make_stencil(3, 2.5, pd::PartialVolumeRule::HHB);
  const pd::NeighborList cut_list = pd::build_neighbor_list(g, own.first, own.count, all_pd, stencil, nullptr, cutouts);
  const pd::NeighborList full = pd::build_neighbor_list(g, own.first, own.count, all_pd, stencil);
  const std::vector<size_t> off_c = to_host_vector(cut_list.offsets), off_f = to_host_vector(full.offsets);
  const std::vector<GO> nbr_c = to_host_vector(cut_list.neighbor), nbr_f = to_host_vector(full.neighbor);
  size_t kept_total = 0;
  for (GO n = 0; n < own.count; ++n) {
    std::vector<GO> kept;
    for (size_t q = off_f[n]; q < off_f[n + 1]; ++q)
      if (!B.cut(own.first + n, nbr_f[q])) kept.push_back(nbr_f[q]);
    const std::vector<GO> got(nbr_c.begin() + off_c[n], nbr_c.begin() + off_c[n + 1]);
    EXPECT_EQ(got, kept) << "node " << own.first + n;
    kept_total += kept.size();
  }
  EXPECT_EQ(kept_total, off_c[own.count]);
  EXPECT_GT(sum_over_ranks((long long)(off_f[own.count] - kept_total), testkit::world()), 1000);

  // The window over every node, as lps_partner_range would make it for one rank.
  const pd::BondWindow w = pd::make_bond_window(0, g.num_nodes(), int(stencil.extent(0)));
  pd::cut_bonds_in_window(w, g, stencil, double(pd::stencil_radius(2.5)) * g.dx, cutouts);
  const std::vector<double> factor = to_host_vector(w.factor);
  const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), stencil);
  long long zeros = 0;
  for (GO a = 0; a < g.num_nodes(); ++a)
    for (int s = 0; s < w.width; ++s) {
      const GO i = g.ix(a) + st(s).di, j = g.iy(a) + st(s).dj, k = g.iz(a) + st(s).dk;
      const double f = factor[size_t(a * w.width + s)];
      if (!g.inside(i, j, k)) {
        EXPECT_EQ(f, 1.0);  // off the grid: no bond, left as made
        continue;
      }
      EXPECT_EQ(f, B.cut(a, g.node(i, j, k)) ? 0.0 : 1.0) << a << " offset " << s;
      zeros += f == 0.0;
    }
  EXPECT_GT(zeros, 1000);
}

// In one material, a cut cell's element scale and a cut bond's scale are 0 (the
// complement rows and the element rows read them), every other one 1.
TEST(Cutouts3D, ZonesScaleCutCellsAndBondsToZero) {
  const Block B;
  const GridDesc& g = B.grid;
  MaterialZones zones;
  zones.cutouts = B.cutouts();
  for (GO k = 0; k + 1 < g.nz; ++k)
    for (GO j = 0; j + 1 < g.ny; ++j)
      for (GO i = 0; i + 1 < g.nx; ++i)
        EXPECT_EQ(zones.element_scale_3d(g, i, j, k), B.cell_cut(int(i), int(j), int(k)) ? 0.0 : 1.0);
  int zeros = 0;
  for (GO a = 0; a < g.num_nodes(); ++a)
    for (GO b = 0; b < g.num_nodes(); b += 5) {
      if (a == b) continue;
      const double s = zones.bond_scale(g, a, b);
      EXPECT_EQ(s, B.cut(a, b) ? 0.0 : 1.0) << a << " -> " << b;
      zeros += s == 0.0;
    }
  EXPECT_GT(zeros, 5000);
}
