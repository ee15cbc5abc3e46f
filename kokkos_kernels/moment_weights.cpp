#include "moment_weights.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "kernel_error.hpp"

namespace fempd::pd {

void apply_moment_weights(int dim, double m, std::vector<Offset>& offsets) {
  const double pi = 3.14159265358979323846;
  auto fail = [&](const std::string& why) {
    std::ostringstream os;
    os << "moment weights for m = " << m << ": " << why;
    throw KernelError(os.str());
  };
  if (dim == 1) {
    double sum = 0;
    for (const Offset& o : offsets) sum += o.beta * std::fabs(double(o.di));
    if (!(sum > 0)) fail("no bonds");
    const double a = m * m / sum;
    for (Offset& o : offsets) o.beta *= a;
    return;
  }
  // A [a, b]^T = r for the two conditions: the xxxx and xxyy sums of w = beta (a + b q).
  auto cubic_q = [dim](const Offset& o) {
    const double x2 = double(o.di) * o.di, y2 = double(o.dj) * o.dj, z2 = dim == 3 ? double(o.dk) * o.dk : 0.0;
    const double s2 = x2 + y2 + z2;
    return dim == 3 ? (x2 * y2 + y2 * z2 + z2 * x2) / (s2 * s2) : x2 * y2 / (s2 * s2);
  };
  double A[2][2] = {{0, 0}, {0, 0}};
  for (const Offset& o : offsets) {
    const double x2 = double(o.di) * o.di, y2 = double(o.dj) * o.dj, z2 = dim == 3 ? double(o.dk) * o.dk : 0.0;
    const double s2 = x2 + y2 + z2, s3 = s2 * std::sqrt(s2);
    const double q = cubic_q(o);
    A[0][0] += o.beta * x2 * x2 / s3;
    A[0][1] += o.beta * q * x2 * x2 / s3;
    A[1][0] += o.beta * x2 * y2 / s3;
    A[1][1] += o.beta * q * x2 * y2 / s3;
  }
  const double r0 = dim == 3 ? pi * m * m * m * m / 5 : pi * m * m * m / 4;
  const double r1 = dim == 3 ? pi * m * m * m * m / 15 : pi * m * m * m / 12;
  const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  if (!(std::fabs(det) > 1e-12 * std::fabs(A[0][0] * A[1][1]))) fail("the lattice sums are singular (m too small?)");
  const double a = (r0 * A[1][1] - A[0][1] * r1) / det;
  const double b = (A[0][0] * r1 - A[1][0] * r0) / det;
  for (Offset& o : offsets) {
    // 2D keeps its own order of operations: its weights stay bit for bit.
    const double x2 = double(o.di) * o.di, y2 = double(o.dj) * o.dj, s2 = x2 + y2;
    const double w = dim == 3 ? a + b * cubic_q(o) : a + b * x2 * y2 / (s2 * s2);
    if (!(w > 0)) {
      std::ostringstream os;
      os << "weight factor " << w << " at offset (" << o.di << ", " << o.dj;
      if (dim == 3) os << ", " << o.dk;
      os << ") is not positive (a = " << a << ", b = " << b << "); choose another m or base rule";
      fail(os.str());
    }
    o.beta *= w;
  }
}

}  // namespace fempd::pd
