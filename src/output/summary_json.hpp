// summary.json: the output contract listed in docs/scenes.md, "Outputs" (scripts read it).
#pragma once

#include <mpi.h>

#include <nlohmann/json.hpp>
#include <string>

#include "results/run_result.hpp"
#include "scene/scene.hpp"

namespace fempd {

nlohmann::ordered_json summary_json(const Scene& scene, const RunResult& res);
void write_summary_json(const Scene& scene, const RunResult& res, const std::string& dir,
                        MPI_Comm comm);

}  // namespace fempd
