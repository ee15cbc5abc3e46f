// Rigid-body modes (kokkos_kernels/rigid_body_modes.hpp) by hand on a small grid,
// and as the null space of a plane-stress element: translations are unit fields,
// the rotation turns every node about the domain's centre, scaled by its size.
#include <gtest/gtest.h>

#include <cmath>

#include "kokkos_kernels/fem_elements.hpp"
#include "kokkos_kernels/rigid_body_modes.hpp"

using namespace fempd;

TEST(RigidBodyModes, TranslationsAndTheRotationByHand) {
  // 4 x 3 nodes at dx = 2 from (1, -1): centre (4, 1), size L = 2 * 4 = 8.
  const GridDesc grid{2, 4, 3, 1.0, -1.0, 2.0};
  EXPECT_EQ(rigid_body_mode_count(2), 3);
  EXPECT_EQ(rigid_body_mode_count(1), 1);
  for (GO g = 0; g < grid.num_nodes(); ++g)
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(rigid_body_mode(grid, g, c, 0), c == 0 ? 1.0 : 0.0);
      EXPECT_EQ(rigid_body_mode(grid, g, c, 1), c == 1 ? 1.0 : 0.0);
    }
  // Node (0, 0) at (1, -1): (-(y - yc), x - xc) / L = (2, -3) / 8.
  EXPECT_DOUBLE_EQ(rigid_body_mode(grid, grid.node(0, 0), 0, 2), 0.25);
  EXPECT_DOUBLE_EQ(rigid_body_mode(grid, grid.node(0, 0), 1, 2), -0.375);
  // Node (3, 2) at (7, 3): (-2, 3) / 8.
  EXPECT_DOUBLE_EQ(rigid_body_mode(grid, grid.node(3, 2), 0, 2), -0.25);
  EXPECT_DOUBLE_EQ(rigid_body_mode(grid, grid.node(3, 2), 1, 2), 0.375);
  // A rotation: perpendicular to the radius from the centre, of length r / L.
  for (GO g = 0; g < grid.num_nodes(); ++g) {
    const double rx = grid.x(g) - 4.0, ry = grid.y(g) - 1.0;
    const double ux = rigid_body_mode(grid, g, 0, 2), uy = rigid_body_mode(grid, g, 1, 2);
    EXPECT_NEAR(ux * rx + uy * ry, 0.0, 1e-15);
    EXPECT_NEAR(std::hypot(ux, uy), std::hypot(rx, ry) / 8.0, 1e-15);
  }
  // 1D: the one translation.
  const GridDesc line{1, 5, 1, 0.0, 0.0, 1.0};
  EXPECT_EQ(rigid_body_mode(line, 3, 0, 0), 1.0);
}

TEST(RigidBodyModes, AreTheNullSpaceOfAQuadElement) {
  const GridDesc grid{2, 2, 2, 0.0, 0.0, 0.5};
  const fem::ElementMatrix Ke = fem::quad4_element(1.0, 0.3, 1.0, 0.5, pd::PlaneModel::Stress);
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 8; ++r) {
      double f = 0;
      for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 2; ++c) f += Ke.k[r][2 * b + c] * rigid_body_mode(grid, grid.node(b % 2, b / 2), c, k);
      EXPECT_NEAR(f, 0.0, 1e-14) << "mode " << k << " row " << r;
    }
}
