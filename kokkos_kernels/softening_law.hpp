// The force-stretch law of a softening bond (bond-based PD): the force over c rises
// as the stretch s to a peak at s_peak, then falls along a softening branch to zero
// at s_final, where the bond is broken. The branch is linear, or bilinear with one
// kink (s_kink, f_kink): the force falls to c f_kink at s_kink, then to zero.
// A bond's damage follows the largest stretch it has had, kappa: below kappa it
// unloads along its secant, towards the origin.
//
// The branch is fixed by the work of separation: the area under the force is the
// brittle bond's, 1/2 c s0^2 per unit |xi|, so the same G0 holds (docs/theory.md,
// "Softening bonds"). With the branch's shape given as fractions of it, its kink at
// a fraction t of the way from s_peak to s_final and its force there a fraction psi of
// the peak's, the area is 1/2 s_peak^2 + s_peak (s_final - s_peak) (t + psi) / 2, so
//   s_final = s_peak + (s0^2 - s_peak^2) / (s_peak (t + psi)).
// The linear branch is t = 0, psi = 1 (the kink at the peak): s_final = s0^2 / s_peak.
// Petersson's bilinear law for concrete (psi = 1/3 at t = 2/9 of the crack opening
// at which the stress vanishes) is the usual bilinear choice (docs/fracture.md,
// "A softening bond law").
//
// Kept apart from the kernels that use it (bond_softening.hpp), and header-only, so
// that the scene (src/scene/scene.hpp) holds the law it read, every reader of it
// takes the same numbers, and the scene reader still builds alone (the fuzzer,
// tests/fuzz/run_fuzz.sh, compiles src/scene/ without the kernels' library).
#pragma once

#include <cmath>
#include <string>

#include "kernel_error.hpp"
#include "kokkos_types.hpp"

namespace fempd::pd {

struct SofteningLaw {
  double s_peak = 0, s_final = 0;  // 0 < s_peak < s_final
  // The kink; by default at the peak, where it is no kink: the linear branch, so
  // that SofteningLaw{s_peak, s_final} is the linear law. s_peak <= s_kink < s_final.
  double s_kink = s_peak, f_kink = s_peak;

  // The force over c on first loading, at a largest stretch kappa >= 0.
  KOKKOS_INLINE_FUNCTION double envelope(double kappa) const {
    if (kappa <= s_peak) return kappa;
    if (kappa >= s_final) return 0.0;
    return kappa < s_kink ? s_peak + (f_kink - s_peak) * (kappa - s_peak) / (s_kink - s_peak)
                          : f_kink * (s_final - kappa) / (s_final - s_kink);
  }
  // The secant factor at the largest stretch kappa: f / (c s) on the way back.
  KOKKOS_INLINE_FUNCTION double secant(double kappa) const {
    if (kappa <= s_peak) return 1.0;
    if (kappa >= s_final) return 0.0;
    // On the last segment written as the linear law always was (its factors then
    // bit for bit those of the law before the kink existed).
    return kappa < s_kink ? envelope(kappa) / kappa : f_kink * (s_final - kappa) / ((s_final - s_kink) * kappa);
  }
  // df / ds over c at stretch s with the largest earlier stretch kappa: on the
  // softening branch when s passes both kappa and s_peak, the secant of
  // max(kappa, s) otherwise (unloading, reloading, elastic).
  KOKKOS_INLINE_FUNCTION double tangent(double s, double kappa) const {
    return s > kappa && s > s_peak ? branch_slope(s) : secant(kappa > s ? kappa : s);
  }
  // The tangent of a bond that goes on loading from where it is: at s = kappa past
  // the peak (a state just committed) the branch's slope, where tangent() takes the
  // secant. The dissipation-controlled step (src/app/dissipation_step.hpp) predicts
  // from such a state; along the secant alone no bond would dissipate.
  KOKKOS_INLINE_FUNCTION double loading_tangent(double s, double kappa) const {
    return s >= kappa && s > s_peak ? branch_slope(s) : secant(kappa > s ? kappa : s);
  }
  // df / ds over c on the softening branch, at s > s_peak.
  KOKKOS_INLINE_FUNCTION double branch_slope(double s) const {
    if (s < s_kink) return (f_kink - s_peak) / (s_kink - s_peak);
    return s < s_final ? -f_kink / (s_final - s_kink) : 0.0;
  }
  // The force over c at stretch s after the largest stretch kappa (for tests: the
  // law itself, of which secant and tangent are the quotient and the derivative).
  KOKKOS_INLINE_FUNCTION double force(double s, double kappa) const {
    return secant(kappa > s ? kappa : s) * s;
  }
  bool bilinear() const { return s_kink > s_peak; }
};

// The branch's shape: its kink at the fraction kink_stretch of the way from s_peak to
// s_final, with the force there kink_force times the peak's. The defaults are the
// linear branch; a bilinear one has both in (0, 1).
struct SofteningShape {
  double kink_stretch = 0.0, kink_force = 1.0;
  bool linear() const { return kink_stretch == 0.0 && kink_force == 1.0; }
};

inline void check_softening_shape(const SofteningShape& shape) {
  if (shape.linear()) return;
  if (!(shape.kink_stretch > 0 && shape.kink_stretch < 1) || !(shape.kink_force > 0 && shape.kink_force < 1))
    throw KernelError("a bilinear softening branch needs its kink's stretch and force fractions in (0, 1), got " +
                      std::to_string(shape.kink_stretch) + " and " + std::to_string(shape.kink_force));
}

// The law for a brittle-equivalent s0 (same work of separation), a peak stretch
// below it and a shape; KernelError unless 0 < s_peak < s0 and the shape is linear
// or has both fractions in (0, 1).
inline SofteningLaw softening_law(double s0, double s_peak, SofteningShape shape = {}) {
  if (!(s0 > 0) || !std::isfinite(s0) || !(s_peak > 0) || !(s_peak < s0))
    throw KernelError("a softening bond needs 0 < s_peak < s0 (s0 the brittle bond's critical stretch), got s_peak = " +
                      std::to_string(s_peak) + ", s0 = " + std::to_string(s0));
  check_softening_shape(shape);
  // The linear law as it was first written (s0^2 / s_peak), not through the general
  // formula, whose round-off differs.
  if (shape.linear()) return {s_peak, s0 * s0 / s_peak};
  const double span = (s0 * s0 - s_peak * s_peak) / (s_peak * (shape.kink_stretch + shape.kink_force));
  SofteningLaw law{s_peak, s_peak + span};
  law.s_kink = s_peak + shape.kink_stretch * span;
  law.f_kink = shape.kink_force * s_peak;
  return law;
}

// The peak stretch whose law, of this shape, breaks a bond at k times it
// (s_final = k s_peak, k > 1): s0 / sqrt(1 + (k - 1) (t + psi)), s0 / sqrt(k) when linear.
inline double peak_stretch_for_ratio(double s0, double k, SofteningShape shape = {}) {
  check_softening_shape(shape);
  if (!(k > 1) || !std::isfinite(k))
    throw KernelError("a softening bond breaks at more than its peak stretch; got the ratio " + std::to_string(k));
  return shape.linear() ? s0 / std::sqrt(k) : s0 / std::sqrt(1.0 + (k - 1.0) * (shape.kink_stretch + shape.kink_force));
}

}  // namespace fempd::pd
