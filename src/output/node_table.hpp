// Per-node results gathered on rank 0 and written as CSV.
#pragma once

#include <mpi.h>

#include <functional>
#include <string>

#include "results/run_result.hpp"
#include "scene/scene.hpp"
#include "model/model.hpp"
#include "output/node_fields.hpp"

namespace fempd {

// Collective: every node's results on rank 0.
NodeTable gather_node_table(const Model& model, const NodeFields& fields, MPI_Comm comm);

// nodes.csv: node, x[, y], region, u[, v], fx[, fy], rx[, ry] (reaction blank
// where the dof is free), ox[, oy] (out-of-balance force, docs/theory.md), and
// damage where the scene has cracks.
void write_node_csv(const RunResult& res, const std::string& dir, MPI_Comm comm);

// Creates dir (and parents) on rank 0; throws Error on failure, on every rank.
void ensure_output_dir(const std::string& dir, MPI_Comm comm);

// Runs write() on rank 0 only and shares whether it succeeded: on failure every
// rank throws Error(failure), so no rank carries on alone.
void write_on_root(MPI_Comm comm, const std::function<bool()>& write, const std::string& failure);

}  // namespace fempd
