#include "scene/measured_dissipation.hpp"

#include <cmath>
#include <iterator>

#include "kokkos_kernels/lps_law.hpp"
#include "scene/scene_text.hpp"

namespace fempd {

namespace {

// Each R: the mean of the total and steady R by the tip's advance on the stable strip
// (benchmarks/growth_dissipation.py) at dx = 0.05 in 2D and at dx = 0.1 in 3D (the
// slab, inputs/strip3d_stable_crack.yaml), coupled, moment-matched weights, no surface
// correction; docs/benchmarks.md, "Crack growth: calibrating s0 for growth". At m = 3
// in 2D, 1.45: fempd's scenes' value, within the 1.44-1.51 of dx = 0.05 and 0.025. The
// 2D entries were measured after pre-cracks' end points were made exact (2026-12-24,
// kokkos_kernels/bond_state.hpp: before, the m = 5 strip's crack left its line), the 3D
// one too (2026-12-25: 1.287 and 1.251, from 1.295 and 1.255 before).
// State-based PD in plane stress at m = 3: R at nine Poisson ratios
// (benchmarks/run_lps_dissipation.sh, docs/benchmarks.md "Crack growth: the state-based
// lattice's R against nu"), linear in between: with each inner nu left out, the line
// through its neighbours gives its R within 0.3 %. A 2D state-based lattice is its
// in-plane nu's (kokkos_kernels/lps_law.hpp), so plane strain takes these entries at
// nu / (1 - nu), and the entries past 0.45 were measured in plane strain, at m = 2, 3, 4
// (`run_lps_dissipation.sh lattices`, docs/benchmarks.md "Crack growth: the state-based R
// in plane strain and at m = 2, 4, 5"). Left out: where the crack's broken bonds per unit
// of advance exceed the bond-based lattice's at the same m by more than 3 % (damage
// spreading beside the line: m = 2 past 0.6, m = 3 past 0.65, m = 5 at every nu).
struct Entry {
  PeridynamicsSpec::Model model;
  int dim;
  int m;
  double nu;  // state-based only (bond-based PD has its own); in 2D the in-plane nu
  double ratio;
};

constexpr Entry kTable[] = {
    {PeridynamicsSpec::Model::Bond, 2, 2, 0.0, 2.01},
    {PeridynamicsSpec::Model::Bond, 2, 3, 0.0, 1.45},
    {PeridynamicsSpec::Model::Bond, 2, 4, 0.0, 1.31},
    {PeridynamicsSpec::Model::Bond, 2, 5, 0.0, 1.25},
    {PeridynamicsSpec::Model::Bond, 3, 3, 0.0, 1.27},
    // State-based entries of one lattice come in increasing nu (interpolated between);
    // past nu_2D = 0.45 they were measured in plane strain (nu = nu_2D / (1 + nu_2D)).
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.0, 1.591},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.1, 1.713},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.2, 1.840},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.3, 1.968},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.4, 2.101},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.45, 2.162},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.5, 2.227},
    {PeridynamicsSpec::Model::Lps, 2, 2, 0.6, 2.355},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.0, 1.238},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.1, 1.307},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.15, 1.337},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.2, 1.370},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.25, 1.400},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.3, 1.428},
    {PeridynamicsSpec::Model::Lps, 2, 3, 1.0 / 3.0, 1.445},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.4, 1.484},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.45, 1.509},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.5, 1.537},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.55, 1.548},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.6, 1.564},
    {PeridynamicsSpec::Model::Lps, 2, 3, 0.65, 1.577},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.0, 1.170},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.1, 1.220},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.2, 1.261},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.3, 1.313},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.4, 1.332},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.45, 1.330},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.5, 1.340},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.6, 1.341},
    {PeridynamicsSpec::Model::Lps, 2, 4, 0.7, 1.281},
    {PeridynamicsSpec::Model::Lps, 2, 4, pd::in_plane_poisson_ratio(0.45, pd::PlaneModel::Strain), 1.170},
};

constexpr bool same_lattice(const Entry& a, const Entry& b) {
  return a.model == b.model && a.dim == b.dim && a.m == b.m;
}

// Interpolation needs a lattice's entries together and in increasing nu.
constexpr bool entries_in_order() {
  for (size_t i = 1; i < std::size(kTable); ++i)
    if (same_lattice(kTable[i - 1], kTable[i]) && !(kTable[i - 1].nu < kTable[i].nu)) return false;
  for (size_t i = 0; i < std::size(kTable); ++i)
    for (size_t j = i + 2; j < std::size(kTable); ++j)
      if (same_lattice(kTable[i], kTable[j]) && !same_lattice(kTable[i], kTable[j - 1])) return false;
  return true;
}
static_assert(entries_in_order(), "measured_dissipation: a lattice's entries must come together, in increasing nu");

std::string lattice_name(const Entry& e) {
  std::string s = e.model == PeridynamicsSpec::Model::Bond ? "bond-based " : "state-based ";
  return s + std::to_string(e.dim) + "D, m = " + std::to_string(e.m);
}

// Past the last entry of the lattice whose first entry is `first` (entries_in_order).
const Entry* lattice_end(const Entry* first) {
  const Entry* last = first;
  while (last != std::end(kTable) && same_lattice(*last, *first)) ++last;
  return last;
}

}  // namespace

std::optional<MeasuredDissipation> measured_dissipation(const Scene& scene) {
  if (!scene.peridynamics) return std::nullopt;
  const PeridynamicsSpec& pd = *scene.peridynamics;
  // The strips ran with moment-matched weights and without the surface correction;
  // both change the bonds' weights and so the lattice.
  if (!pd.moment || pd.surface_correction) return std::nullopt;
  constexpr double same = 1e-9;  // an integer m, a nu typed to ten digits
  const std::string weights = ", moment-matched weights";
  for (const Entry& e : kTable) {
    if (e.model != pd.model || e.dim != scene.domain.dim || std::fabs(pd.m - e.m) > same) continue;
    // Bond-based PD in plane strain is the plane-stress lattice with another
    // micromodulus c; s0 from G0 scales as 1 / sqrt(c), so every energy of a history in
    // units of G0, and R with them, is the same.
    if (e.model == PeridynamicsSpec::Model::Bond) return MeasuredDissipation{e.ratio, lattice_name(e) + weights};
    // A 2D state-based lattice is its in-plane nu's (kokkos_kernels/lps_law.hpp,
    // in_plane_poisson_ratio): plane strain at nu is plane stress at nu / (1 - nu).
    const bool strain = scene.domain.dim == 2 && scene.material.plane == pd::PlaneModel::Strain;
    const double nu = scene.domain.dim == 2 ? pd::in_plane_poisson_ratio(scene.material.nu, scene.material.plane)
                                            : scene.material.nu;
    const std::string of_strain = strain ? " (plane strain, nu = " + format_number(scene.material.nu) + ")" : "";
    const std::string nu_name = strain ? ", in-plane nu = " : ", nu = ";
    const Entry *first = &e, *last = lattice_end(first);  // e is its lattice's first entry
    for (const Entry* p = first; p != last; ++p)
      if (std::fabs(nu - p->nu) <= same)
        return MeasuredDissipation{p->ratio, lattice_name(e) + nu_name + format_number(p->nu) + of_strain + weights};
    for (const Entry* p = first; p + 1 != last; ++p)
      if (nu > p->nu && nu < (p + 1)->nu) {
        const double t = (nu - p->nu) / ((p + 1)->nu - p->nu);
        return MeasuredDissipation{p->ratio + t * ((p + 1)->ratio - p->ratio),
                                   lattice_name(e) + nu_name + format_number(nu) + of_strain + " (linear between nu = " +
                                       format_number(p->nu) + " and " + format_number((p + 1)->nu) + ")" + weights};
      }
    return std::nullopt;
  }
  return std::nullopt;
}

std::string measured_lattices() {
  std::string s;
  for (const Entry* e = std::begin(kTable); e != std::end(kTable);) {
    s += s.empty() ? "" : "; ";
    if (e->model == PeridynamicsSpec::Model::Bond) {
      s += lattice_name(*e++);
      continue;
    }
    const Entry* last = lattice_end(e);
    s += lattice_name(*e) + ", nu in [" + format_number(e->nu) + ", " + format_number((last - 1)->nu) + "]";
    e = last;
  }
  return s + " (moment-matched weights, no surface correction; a 2D state-based lattice's nu is its in-plane one: "
             "nu in plane stress, nu / (1 - nu) in plane strain)";
}

}  // namespace fempd
