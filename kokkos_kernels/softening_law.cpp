#include "softening_law.hpp"

#include <cmath>
#include <string>

#include "kernel_error.hpp"

namespace fempd::pd {
namespace {

void check_shape(const SofteningShape& shape) {
  if (shape.linear()) return;
  if (!(shape.kink_stretch > 0 && shape.kink_stretch < 1) || !(shape.kink_force > 0 && shape.kink_force < 1))
    throw KernelError("a bilinear softening branch needs its kink's stretch and force fractions in (0, 1), got " +
                      std::to_string(shape.kink_stretch) + " and " + std::to_string(shape.kink_force));
}

}  // namespace

SofteningLaw softening_law(double s0, double s_peak, SofteningShape shape) {
  if (!(s0 > 0) || !std::isfinite(s0) || !(s_peak > 0) || !(s_peak < s0))
    throw KernelError("a softening bond needs 0 < s_peak < s0 (s0 the brittle bond's critical stretch), got s_peak = " +
                      std::to_string(s_peak) + ", s0 = " + std::to_string(s0));
  check_shape(shape);
  // The linear law as it was first written (s0^2 / s_peak), not through the general
  // formula, whose round-off differs.
  if (shape.linear()) return {s_peak, s0 * s0 / s_peak};
  const double span = (s0 * s0 - s_peak * s_peak) / (s_peak * (shape.kink_stretch + shape.kink_force));
  SofteningLaw law{s_peak, s_peak + span};
  law.s_kink = s_peak + shape.kink_stretch * span;
  law.f_kink = shape.kink_force * s_peak;
  return law;
}

double peak_stretch_for_ratio(double s0, double k, SofteningShape shape) {
  check_shape(shape);
  if (!(k > 1) || !std::isfinite(k))
    throw KernelError("a softening bond breaks at more than its peak stretch; got the ratio " + std::to_string(k));
  return shape.linear() ? s0 / std::sqrt(k) : s0 / std::sqrt(1.0 + (k - 1.0) * (shape.kink_stretch + shape.kink_force));
}

}  // namespace fempd::pd
