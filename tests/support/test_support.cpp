#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/mpi_utils.hpp"

namespace fempd::testkit {

Scene scene_from(const std::string& yaml, const SceneOptions& options) {
  return load_scene_from_string(yaml, "<test>", options);
}

RunResult run_quiet(const std::string& yaml, const SceneOptions& options) {
  RunOptions run;
  run.quiet = true;
  return run_scene(scene_from(yaml, options), world(), run);
}

RunResult run_file_quiet(const std::string& path, const SceneOptions& options) {
  RunOptions run;
  run.quiet = true;
  return run_scene(load_scene(path, options), world(), run);
}

std::map<std::pair<GO, GO>, double> gather_matrix(const CoupledRows& rows, int dim, MPI_Comm comm) {
  const auto row_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.row_ptr);
  const auto col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.col);
  const auto val = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.val);
  const auto ghosts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.columns.ghosts);
  const ColumnLayout& cl = rows.columns;
  std::vector<double> mine;  // triplets (row, col, value)
  for (size_t r = 0; r + 1 < row_ptr.extent(0); ++r)
    for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q) {
      const LO lnode = col(q) / dim;
      const GO gnode = lnode < cl.n_owned ? cl.n0 + lnode : ghosts(lnode - cl.n_owned);
      mine.push_back(double(cl.n0 * dim + GO(r)));
      mine.push_back(double(gnode * dim + col(q) % dim));
      mine.push_back(val(q));
    }
  const int size = mpi_size(comm);
  int count = int(mine.size());
  std::vector<int> counts(size), displs(size);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) displs[r] = total, total += counts[r];
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, comm);
  std::map<std::pair<GO, GO>, double> K;
  for (size_t k = 0; k + 2 < all.size(); k += 3) K[{GO(all[k]), GO(all[k + 1])}] += all[k + 2];
  return K;
}

bool same_printed_digits(double value, double printed, int significant_digits) {
  if (printed == 0.0) return value == 0.0;
  const double exponent = std::floor(std::log10(std::fabs(printed)));
  const double half_unit = 0.5 * std::pow(10.0, exponent - (significant_digits - 1));
  return std::fabs(value - printed) <= half_unit * (1 + 1e-9);
}

std::string pd_blocks(const std::string& model, double m, const std::string& coupled_region) {
  const std::string law = model.find("lps") != std::string::npos ? ", model: lps" : "";
  std::ostringstream pd;
  pd << "peridynamics: {m: " << m << law << "}\n";
  if (model.rfind("pd", 0) == 0) return "regions: {pd: all}\n" + pd.str();
  if (model.rfind("coupled", 0) == 0) return "regions: {pd: " + coupled_region + "}\n" + pd.str();
  return "";
}

ForceDifference force_difference(const NodeTable& a, const NodeTable& b) {
  ForceDifference d;
  for (size_t k = 0; k < a.f.size() && k < b.f.size(); ++k) {
    d.scale = std::max(d.scale, std::fabs(a.f[k]));
    d.diff = std::max(d.diff, std::fabs(a.f[k] - b.f[k]));
  }
  if (a.f.size() != b.f.size()) d.diff = std::numeric_limits<double>::infinity();
  return d;
}

const char* const kPatchField3D[3] = {"1e-3 * (x + 0.5 * y - 0.2 * z)", "1e-3 * (0.3 * x - y + 0.4 * z)",
                                      "1e-3 * (0.1 * x + 0.2 * y + 0.7 * z)"};

double patch_field_3d_error(const NodeTable& t) {
  double worst = 0;
  for (size_t n = 0; n < t.x.size(); ++n) {
    const double x = t.x[n], y = t.y[n], z = t.z[n];
    const double want[3] = {1e-3 * (x + 0.5 * y - 0.2 * z), 1e-3 * (0.3 * x - y + 0.4 * z),
                            1e-3 * (0.1 * x + 0.2 * y + 0.7 * z)};
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(t.u[3 * n + c] - want[c]));
  }
  return worst;
}

}  // namespace fempd::testkit
