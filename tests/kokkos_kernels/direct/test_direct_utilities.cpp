// The kernels' building blocks that whole runs reach only indirectly: the moment
// weights (moment_weights.hpp), the mirror-pair order (mirror_pairs.hpp), the
// double-double sums (compensated_sum.hpp), the count -> offsets scan (offsets.hpp)
// and the recycling allocation (streaming_alloc.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "kokkos_kernels/compensated_sum.hpp"
#include "digest.hpp"
#include "kokkos_kernels/equilibrium_kernels.hpp"
#include "kernel_problem.hpp"
#include "kokkos_kernels/mirror_pairs.hpp"
#include "kokkos_kernels/offsets.hpp"
#include "kokkos_kernels/streaming_alloc.hpp"

namespace fempd::direct {
namespace {

const double kPi = 3.14159265358979323846;

// The lattice sums the weights are built to match (moment_weights.hpp), in units of dx.
TEST(DirectMoments, StencilMomentsEqualTheContinuumIntegrals) {
  for (double m : {2.0, 3.0, 4.5}) {
    const auto st = to_host_vector(pd::make_stencil(2, m, pd::PartialVolumeRule::HHB, true));
    double sxxxx = 0, sxxyy = 0;
    for (const pd::StencilEntry& e : st) {
      const double x2 = double(e.di) * e.di, y2 = double(e.dj) * e.dj, s3 = e.s * e.s * e.s;
      sxxxx += e.beta * x2 * x2 / s3;
      sxxyy += e.beta * x2 * y2 / s3;
    }
    EXPECT_NEAR(sxxxx, kPi * m * m * m / 4, 1e-12 * m * m * m) << "m = " << m;
    EXPECT_NEAR(sxxyy, kPi * m * m * m / 12, 1e-12 * m * m * m) << "m = " << m;
    const auto bar = to_host_vector(pd::make_stencil(1, m, pd::PartialVolumeRule::HHB, true));
    double s1 = 0;
    for (const pd::StencilEntry& e : bar) s1 += e.beta * e.s;
    EXPECT_NEAR(s1, m * m, 1e-12 * m * m) << "m = " << m;
  }
}

// What the matched moments buy: the PD rows of an interior node are exact on a
// quadratic field. Plane stress, nu = 1/3: for u = (x^2, 0) the elastic force on a
// node is -V div(sigma) = -V E / (1 - nu^2) 2 = -9/4 E V in x; for u = (0, x^2) it is
// -V 2 G = -3/4 E V in y (G = E / (2 (1 + nu))). With the plain HHB weights it is not.
TEST(DirectMoments, PdRowsAreExactOnAQuadraticFieldWithMomentWeights) {
  for (bool moment : {true, false}) {
    PlateSpec spec;
    spec.nx = spec.ny = 15;
    spec.pd = Box{-1, 10, -1, 10};  // all PD
    spec.moment = moment;
    spec.E = 2.0;
    const DenseMatrix K = dense_rows(spec, false, [](GO, GO) { return 1.0; });
    const GridDesc grid = spec.grid();
    const GO centre = grid.node(7, 7);
    const double V = spec.node_volume();
    for (int comp = 0; comp < 2; ++comp) {
      std::vector<double> u(size_t(grid.num_nodes() * 2), 0.0);
      for (GO g = 0; g < grid.num_nodes(); ++g) u[size_t(2 * g + comp)] = grid.x(g) * grid.x(g);
      double f = 0;
      for (GO c = 0; c < K.n; ++c) f += K.at(2 * centre + comp, c) * u[size_t(c)];
      const double expect = -(comp == 0 ? 9.0 / 4.0 : 3.0 / 4.0) * spec.E * V;
      if (moment) {
        EXPECT_NEAR(f, expect, 1e-10 * std::fabs(expect)) << "component " << comp;
      } else {
        EXPECT_GT(std::fabs(f - expect), 1e-4 * std::fabs(expect)) << "component " << comp;
      }
    }
  }
}

TEST(DirectMirrorPairs, EveryEntryOnceInMirrorPairsThenTheMiddle) {
  for (size_t count = 0; count < 9; ++count) {
    std::vector<int> seen(count, 0);
    std::vector<size_t> order;
    for_mirror_pairs(
        count,
        [&](size_t k, size_t m) {
          EXPECT_EQ(k + m, count - 1);
          ++seen[k], ++seen[m];
          order.push_back(k);
        },
        [&](size_t k) {
          EXPECT_EQ(2 * k + 1, count);
          ++seen[k];
          order.push_back(k);
        });
    for (size_t k = 0; k < count; ++k) EXPECT_EQ(seen[k], 1) << "count " << count << " entry " << k;
    for (size_t k = 0; k < order.size(); ++k) EXPECT_EQ(order[k], k);  // from the ends inwards
  }
}

// Terms 1e16, 1, -1e16, 1, ... (n a multiple of 4): the exact sum is n / 2. A plain
// double sum loses every 1 added to 1e16 (the spacing of doubles there is 2); the
// double-double sum keeps them, however the schedule splits the range.
TEST(DirectCompensatedSum, DoubleDoubleSumsKeepWhatDoubleLoses) {
  DoubleDouble dd;
  double plain = 0;
  for (double x : {1e16, 1.0, -1e16, 1.0}) dd.add(x), plain += x;
  EXPECT_EQ(dd.value(), 2.0);
  EXPECT_NE(plain, 2.0);
  const GO n = 20000;
  std::vector<double> v(static_cast<size_t>(n));
  const double pattern[4] = {1e16, 1.0, -1e16, 1.0};
  for (GO k = 0; k < n; ++k) v[size_t(k)] = pattern[k % 4];
  const ComponentSums s = component_sums(to_device("direct::cancel", v), 1, 0);
  EXPECT_EQ(s.sum.value(), double(n / 2));
  record_close("compensated.sum", s.sum.value(), s.sum_abs.value(), 1e-15,
               "parallel_reduce joins partial double-double sums in the schedule's order");
}

// The scan of count -> scan -> fill, by hand: counts 3, 0, 2, 5 start at 0, 3, 3, 5.
TEST(DirectUtilities, CountsBecomeOffsets) {
  DeviceView<size_t*> offsets("offsets", 5);
  auto h = Kokkos::create_mirror_view(offsets);
  const size_t counts[5] = {0, 3, 0, 2, 5};  // offsets(k + 1) = count of item k
  for (int k = 0; k < 5; ++k) h(k) = counts[k];
  Kokkos::deep_copy(offsets, h);
  EXPECT_EQ(counts_to_offsets(offsets, "test"), 10u);
  Kokkos::deep_copy(h, offsets);
  const size_t expected[5] = {0, 3, 3, 5, 10};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(h(k), expected[k]) << k;
}

// An array of the same length is reused as it is; any other length is a new one.
TEST(DirectUtilities, StreamingAllocRecyclesOnlyTheSameLength) {
  const DeviceView<double*> first = streaming_alloc<double>("a", 1 << 20);
  ASSERT_EQ(first.extent(0), size_t(1) << 20);
  EXPECT_EQ(streaming_alloc<double>("b", 1 << 20, first).data(), first.data());
  const DeviceView<double*> other = streaming_alloc<double>("c", 1000, first);
  EXPECT_EQ(other.extent(0), 1000u);
  EXPECT_NE(other.data(), first.data());
  EXPECT_EQ(streaming_alloc<double>("d", 0, DeviceView<double*>()).extent(0), 0u);
}

}  // namespace
}  // namespace fempd::direct
