// One run of a scene, the way the method reads (cf. deal.II step-8):
//   build_model -> assemble_rows -> operator -> (impose u | solve) -> diagnostics -> output.
#pragma once

#include <mpi.h>

#include <optional>
#include <string>
#include <vector>

#include "results/run_result.hpp"
#include "scene/scene.hpp"

namespace fempd {

struct RunOptions {
  std::string out_dir;   // empty: write nothing
  bool quiet = false;    // no report on stdout
  bool progress = false; // phase lines with elapsed time, solver iterations (rank 0)
  // Gather every node's results to rank 0 (RunResult::nodes_table) even when no
  // file needs them (tests read them; the command line turns this off).
  bool gather_nodes = true;
};

// Runs the scene; throws Error (on every rank) for a solve that fails its
// true-residual check.
RunResult run_scene(const Scene& scene, MPI_Comm comm, const RunOptions& options = {});

}  // namespace fempd
