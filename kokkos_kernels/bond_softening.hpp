// A softening bond (bond-based PD) in the kernels: each bond's largest stretch, and
// the factors its law (softening_law.hpp: a force rising to a peak, then falling
// along a linear or bilinear branch to zero, with the brittle bond's work of
// separation) gives it at a displacement.
//
// The state of a bond is its kappa, kept beside the families' factors
// (bond_state.hpp): the factor a row traversal multiplies a bond's block by is its
// base factor (material zones, pre-cracks, the surface correction) times the law's
// secant, 1 - damage, or its tangent for the Newton solve of a load step
// (src/app/softening_step.hpp). Only bonds between PD nodes soften, as only they
// break (bond_failure.hpp).
#pragma once

#include "bond_failure.hpp"
#include "softening_law.hpp"  // SofteningLaw, the law itself

namespace fempd::pd {

// kappa per bond of the families, and the factor each bond had before any softened
// (the families' factors when the run started, or 1 each where they were empty).
struct BondHistory {
  DeviceView<double*> kappa, base;
};
// Makes the families' factors a view of their own if they were empty (every bond 1).
BondHistory make_bond_history(NeighborList& families);

// The PD region grew (src/model/region_growth.hpp): a history of `to`'s bonds, the
// same owned nodes' new families, whose factors carry_bond_factors (bond_state.hpp)
// already carried. A bond in both keeps its kappa and base factor; a bond new to the
// families starts unstretched, its built factor its base.
BondHistory carry_bond_history(const NeighborList& from, const BondHistory& history, NeighborList& to);

// What set_softening_factors writes into each breakable bond's factor.
enum class SofteningFactor {
  Secant,   // base x secant(max(kappa, s)): the state u would leave (K_s: f = K_s u)
  Tangent,  // base x tangent(s, kappa): K_t, the derivative of K_s(u) u
  LoadingTangent,  // base x loading_tangent(s, kappa): K_t with bonds at kappa loading on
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

// Where the bonds stand against their loading surface, the stretch past which a bond
// dissipates: max(kappa, s_peak) (below it a bond is elastic or unloads along its
// secant). Over this rank's softening-capable bonds (those set_softening_factors
// sets) not yet broken, at the stretch in.u_col gives them:
struct LoadingReach {
  long long loading = 0;  // bonds at or past their surface and past s_peak (loading_tangent's branch)
  // With a direction v_col: the smallest t with s(u + t v) = (1 + overshoot) x the
  // surface over the bonds v stretches (stretch is linear in u); +infinity if none.
  double reach = 0;
};
LoadingReach loading_reach(const StretchInput& in, const DeviceView<const double*>& v_col, const SofteningLaw& law,
                           const BondHistory& history, double overshoot);

}  // namespace fempd::pd
