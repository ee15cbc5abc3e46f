// ParaView output: fempd.pvtu with one VTU piece per rank (written by rank 0 from
// the gathered node table). Point data: region, displacement, internal force K u,
// external force, reaction, out-of-balance force; cell data: fem_element.
#pragma once

#include <mpi.h>

#include <string>

#include "app/run_scene.hpp"
#include "model/model.hpp"

namespace fempd {

void write_vtu(const Model& model, const RunResult& res, const std::string& dir, MPI_Comm comm);

}  // namespace fempd
