// The readable summary a run prints on stdout (rank 0).
#pragma once

#include <string>

#include "results/run_result.hpp"
#include "scene/scene.hpp"

namespace fempd {

void print_report(const Scene& scene, const RunResult& res, const std::string& out_dir);

}  // namespace fempd
