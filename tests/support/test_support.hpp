// Helpers shared by the tests: run a scene held in a string, gather a matrix.
#pragma once

#include <mpi.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/run_scene.hpp"
#include "core/error.hpp"
#include "model/model.hpp"

namespace fempd::testkit {

inline MPI_Comm world() { return MPI_COMM_WORLD; }

// A host copy of a View (whatever its memory space).
template <class View>
auto host_copy(const View& v) {
  auto h = Kokkos::create_mirror(Kokkos::HostSpace(), v);
  Kokkos::deep_copy(h, v);
  return h;
}

// The 3D static patch test's linear field, u = 1e-3 (x + 0.5 y - 0.2 z, 0.3 x - y +
// 0.4 z, 0.1 x + 0.2 y + 0.7 z): its components as scene expressions, and the largest
// deviation of a run's nodal displacements from it (rank 0's node table).
extern const char* const kPatchField3D[3];
double patch_field_3d_error(const NodeTable& t);

Scene scene_from(const std::string& yaml, const SceneOptions& options = {});
RunResult run_quiet(const std::string& yaml, const SceneOptions& options = {});
RunResult run_file_quiet(const std::string& path, const SceneOptions& options = {});

// The assembled global matrix as (row, col) -> value, complete on every rank.
std::map<std::pair<GO, GO>, double> gather_matrix(const CoupledRows& rows, int dim, MPI_Comm comm);

// Runs f, which must throw fempd::Error (on every rank); returns the message, or
// "(no error)" if nothing was thrown.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Significant-digit comparison: |a - b| <= half a unit in the last printed place.
bool same_printed_digits(double value, double printed, int significant_digits);

// The `regions` and `peridynamics` lines of a test scene for a model named "fem" (none),
// "pd..." (PD everywhere) or "coupled..." (PD in coupled_region, a YAML list); "lps"
// in the name makes the PD state-based.
std::string pd_blocks(const std::string& model, double m, const std::string& coupled_region);

// The largest |f| of a's nodal forces, and the largest |f_a - f_b| (rank 0's tables).
struct ForceDifference {
  double scale = 0, diff = 0;
};
ForceDifference force_difference(const NodeTable& a, const NodeTable& b);

}  // namespace fempd::testkit
