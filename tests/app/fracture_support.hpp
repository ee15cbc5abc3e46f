// What the crack-growth tests (test_fracture.cpp, test_fracture_3d.cpp) both read
// off a run: fracture mechanics' grip force for their centre crack, and where the
// first bond broke.
#pragma once

#include <cmath>
#include <vector>

#include "results/fracture_result.hpp"

namespace fempd::testkit {

// The grip force sigma_c W t of a centre crack 2a in a plate (or slab) of width W and
// thickness t pulled by its ends: sigma_c = sqrt(E G0 / (pi a sec(pi a / W)))
// (plane stress, Feddersen's finite-width factor; independent of nu). The scenes'
// a = 2, W = 10, t = 1, E = 1, G0 = 1e-3 give 0.11347.
inline double centre_crack_grip_force(double a = 2, double W = 10, double t = 1, double E = 1, double G0 = 1e-3) {
  const double pi = 3.14159265358979323846;
  return std::sqrt(E * G0 / (pi * a / std::cos(pi * a / W))) * W * t;
}

// The index of the first load step that broke a bond; history.size() if none did.
inline size_t first_breaking_step(const std::vector<LoadStep>& history) {
  size_t k = 0;
  while (k < history.size() && history[k].broken_step == 0) ++k;
  return k;
}

}  // namespace fempd::testkit
