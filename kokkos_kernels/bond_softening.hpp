// A softening bond (bond-based PD): the force of a bond rises linearly with its
// stretch to s_peak, then falls linearly to zero at s_final, where the bond is
// broken. Its damage follows the largest stretch it has had, kappa: a bond that
// stretches less than kappa unloads along its secant, towards the origin. The work
// of separating one bond is 1/2 c s_peak s_final |xi| (the triangle under the
// force), the brittle bond's 1/2 c s0^2 |xi| when s_peak s_final = s0^2, so the
// same G0 holds: s0 from G0 (docs/theory.md, "Critical stretch") and a peak
// stretch below it give s_final = s0^2 / s_peak (docs/fracture.md, "A softening
// bond law").
//
// The state of a bond is its kappa, kept beside the families' factors
// (bond_state.hpp): the factor a row traversal multiplies a bond's block by is its
// base factor (material zones, pre-cracks, the surface correction) times the law's
// secant, 1 - damage, or its tangent for the Newton solve of a load step
// (src/app/softening_step.hpp). Only bonds between PD nodes soften, as only they
// break (bond_failure.hpp).
#pragma once

#include "bond_failure.hpp"

namespace fempd::pd {

struct SofteningLaw {
  double s_peak = 0, s_final = 0;  // 0 < s_peak < s_final

  // The secant factor at the largest stretch kappa: f / (c s) on the way back.
  KOKKOS_INLINE_FUNCTION double secant(double kappa) const {
    if (kappa <= s_peak) return 1.0;
    if (kappa >= s_final) return 0.0;
    return s_peak * (s_final - kappa) / ((s_final - s_peak) * kappa);
  }
  // df / ds over c at stretch s with the largest earlier stretch kappa: on the
  // softening branch when s passes both kappa and s_peak, the secant of
  // max(kappa, s) otherwise (unloading, reloading, elastic).
  KOKKOS_INLINE_FUNCTION double tangent(double s, double kappa) const {
    if (s > kappa && s > s_peak) return s < s_final ? -s_peak / (s_final - s_peak) : 0.0;
    return secant(kappa > s ? kappa : s);
  }
  // The force over c at stretch s after the largest stretch kappa (for tests: the
  // law itself, of which secant and tangent are the quotient and the derivative).
  KOKKOS_INLINE_FUNCTION double force(double s, double kappa) const {
    return secant(kappa > s ? kappa : s) * s;
  }
};

// The law for a brittle-equivalent s0 (same work of separation) and a peak stretch
// below it; KernelError unless 0 < s_peak < s0.
SofteningLaw softening_law(double s0, double s_peak);

// kappa per bond of the families, and the factor each bond had before any softened
// (the families' factors when the run started, or 1 each where they were empty).
struct BondHistory {
  DeviceView<double*> kappa, base;
};
// Makes the families' factors a view of their own if they were empty (every bond 1).
BondHistory make_bond_history(NeighborList& families);

// What set_softening_factors writes into each breakable bond's factor.
enum class SofteningFactor {
  Secant,   // base x secant(max(kappa, s)): the state u would leave (K_s: f = K_s u)
  Tangent,  // base x tangent(s, kappa): K_t, the derivative of K_s(u) u
  Commit,   // kappa <- max(kappa, s), then the secant: the step is over
  History,  // base x secant(kappa): the damage committed so far, whatever u is
};
struct SofteningCounts {
  long long softening = 0;  // bonds past s_peak and not yet broken, after the call
  long long broken = 0;     // bonds at or past s_final (Commit: those that reached it in this call)
};
// Over this rank's bonds between PD nodes whose base factor is not 0, at the
// stretch in.u_col gives them (in.families.factor is written). Bonds with a FEM end
// keep their base factor.
SofteningCounts set_softening_factors(const StretchInput& in, const SofteningLaw& law, const BondHistory& history,
                                      SofteningFactor what);

}  // namespace fempd::pd
