// `fracture.dissipation_ratio: measured`: the R fempd measured for the scene's bond
// lattice. A crack growing through brittle bonds dissipates R G0 per unit area with the
// classical s0 (docs/fracture.md, "Calibrating s0 for growth"); R belongs to the lattice
// (model, dimension, m, partial volumes) and falls as a family holds more bonds, from
// 2.0 at m = 2 to 1.27 at m = 4 in 2D. The table holds the lattices the stable strips
// measured (benchmarks/run_growth_calibration.sh, docs/benchmarks.md); a scene on any
// other lattice is refused with the command that measures its R.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace fempd {

struct MeasuredDissipation {
  double ratio = 1;
  std::string lattice;  // what was measured, for the console ("bond-based 2D, m = 3, ...")
};

// The measured R of the scene's lattice, or nullopt where none was measured. Reads
// scene.peridynamics, scene.domain.dim and scene.material.nu and .plane (state-based
// only: a 2D state-based lattice is its in-plane nu's, kokkos_kernels/lps_law.hpp).
std::optional<MeasuredDissipation> measured_dissipation(const Scene& scene);

// The lattices the table holds, for the refusal's message.
std::string measured_lattices();

}  // namespace fempd
