#include "scene/measured_dissipation.hpp"

#include <cmath>

#include "scene/scene_text.hpp"

namespace fempd {

namespace {

// Each R: the mean of the total and steady R by the tip's advance on the stable strip
// (benchmarks/growth_dissipation.py) at dx = 0.05 in 2D and at dx = 0.1 in 3D (the
// slab, inputs/strip3d_stable_crack.yaml), coupled, moment-matched weights, no surface
// correction; docs/benchmarks.md, "Crack growth: calibrating s0 for growth". At m = 3
// in 2D, 1.45: fempd's scenes' value, within the 1.44-1.51 of dx = 0.05 and 0.025. The
// 2D entries were measured after pre-cracks' end points were made exact (2026-12-24,
// kokkos_kernels/bond_state.hpp: before, the m = 5 strip's crack left its line); the 3D
// one before, when the same change moved the 2D coarsest strip's R by 0.3 %.
struct Entry {
  PeridynamicsSpec::Model model;
  int dim;
  int m;
  double nu;  // state-based only (bond-based PD has its own)
  double ratio;
};

constexpr Entry kTable[] = {
    {PeridynamicsSpec::Model::Bond, 2, 2, 0.0, 2.01},
    {PeridynamicsSpec::Model::Bond, 2, 3, 0.0, 1.45},
    {PeridynamicsSpec::Model::Bond, 2, 4, 0.0, 1.31},
    {PeridynamicsSpec::Model::Bond, 2, 5, 0.0, 1.25},
    {PeridynamicsSpec::Model::Bond, 3, 3, 0.0, 1.27},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.2, 1.37},
};

std::string describe(const Entry& e) {
  std::string s = e.model == PeridynamicsSpec::Model::Bond ? "bond-based " : "state-based ";
  s += std::to_string(e.dim) + "D, m = " + std::to_string(e.m);
  if (e.model == PeridynamicsSpec::Model::Lps) s += ", nu = " + format_number(e.nu);
  return s;
}

}  // namespace

std::optional<MeasuredDissipation> measured_dissipation(const Scene& scene) {
  if (!scene.peridynamics) return std::nullopt;
  const PeridynamicsSpec& pd = *scene.peridynamics;
  // The strips ran with moment-matched weights and without the surface correction;
  // both change the bonds' weights and so the lattice.
  if (!pd.moment || pd.surface_correction) return std::nullopt;
  constexpr double same = 1e-9;  // an integer m, a nu typed to ten digits
  for (const Entry& e : kTable) {
    if (e.model != pd.model || e.dim != scene.domain.dim || std::fabs(pd.m - e.m) > same) continue;
    // Bond-based PD in plane strain is the plane-stress lattice with another
    // micromodulus c; s0 from G0 scales as 1 / sqrt(c), so every energy of a history in
    // units of G0, and R with them, is the same.
    if (e.model == PeridynamicsSpec::Model::Lps &&
        (std::fabs(scene.material.nu - e.nu) > same || scene.material.plane != pd::PlaneModel::Stress))
      continue;
    return MeasuredDissipation{e.ratio, describe(e) + ", moment-matched weights"};
  }
  return std::nullopt;
}

std::string measured_lattices() {
  std::string s;
  for (const Entry& e : kTable) s += (s.empty() ? "" : "; ") + describe(e);
  return s + " (moment-matched weights, no surface correction; state-based in plane stress)";
}

}  // namespace fempd
