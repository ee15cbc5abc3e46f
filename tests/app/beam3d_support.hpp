// One run of inputs/beam3d_coupled.yaml with scene overrides, for the 3D block's tests
// (test_beam3d.cpp, test_beam3d_lps.cpp): no VTU or Exodus files; nodes.csv (and the
// node table on rank 0) only when asked.
#pragma once

#include <string>
#include <vector>

#include "test_support.hpp"

namespace fempd::testkit {

inline RunResult run_beam(const std::vector<std::string>& sets, bool with_nodes = false) {
  SceneOptions o;
  o.overrides = sets;
  o.overrides.push_back("output.exodus=false");
  o.overrides.push_back("output.vtu=false");
  if (with_nodes) o.overrides.push_back("output.csv=true");
  return run_file_quiet("inputs/beam3d_coupled.yaml", o);
}

}  // namespace fempd::testkit
