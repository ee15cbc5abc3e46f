#include "output/output_set.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace fs = std::filesystem;

namespace {
const char* kStagingPrefix = ".fempd-staging";
}

bool OutputSet::is_fempd_file(const std::string& name) {
  static const std::regex piece("fempd_[0-9]+\\.vtu|fempd\\.e|fempd\\.e\\.[0-9]+\\.[0-9]+");
  return name == "summary.json" || name == "nodes.csv" || name == "fempd.pvtu" || name == "matrix.mtx" ||
         name == "rhs.mtx" || name == "solution.mtx" || name == "near_null_space.mtx" ||
         std::regex_match(name, piece) || name.rfind(kStagingPrefix, 0) == 0;
}

OutputSet::OutputSet(const std::string& dir, MPI_Comm comm) : dir_(dir), comm_(comm) {
  if (dir.empty()) throw Error("the output folder name is empty");
  staging_ = dir + "/" + kStagingPrefix;
  collectively(comm, [&] {
    if (mpi_rank(comm) != 0) return;
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw Error("the output folder '" + brief(dir) + "' exists and is not a folder");
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw Error("cannot create the output folder '" + brief(dir) + "'" + (ec ? ": " + ec.message() : ""));
    // summary.json first: from here on the folder holds no complete-looking set.
    fs::remove(fs::path(dir) / "summary.json", ec);
    if (ec) throw Error("cannot remove the previous '" + brief(dir) + "/summary.json': " + ec.message());
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (is_fempd_file(entry.path().filename().string())) fs::remove_all(entry.path(), ec);
    fs::create_directories(staging_, ec);
    // Write access is tested now, not after the solve.
    const std::string probe = staging_ + "/.write-test";
    { std::ofstream(probe) << "fempd\n"; }
    if (!fs::exists(probe, ec))
      throw Error("cannot write into the output folder '" + brief(dir) + "'");
    fs::remove(probe, ec);
  });
}

OutputSet::~OutputSet() {
  if (committed_ || mpi_rank(comm_) != 0) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputSet::commit(const std::vector<std::string>& names) {
  std::vector<std::string> order = names;
  // summary.json, the record that the run finished, goes in last.
  std::stable_partition(order.begin(), order.end(), [](const std::string& n) { return n != "summary.json"; });
  collectively(comm_, [&] {
    if (mpi_rank(comm_) != 0) return;
    for (const std::string& name : order) {
      std::error_code ec;
      fs::rename(fs::path(staging_) / name, fs::path(dir_) / name, ec);
      if (ec) throw Error("cannot move '" + name + "' into the output folder '" + brief(dir_) + "': " + ec.message());
    }
    std::error_code ec;
    fs::remove_all(staging_, ec);
  });
  committed_ = true;
}

}  // namespace fempd
