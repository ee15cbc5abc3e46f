// The files of one run in its output folder, replaced as a set (docs/stability.md,
// "Adversarial use"): a folder never mixes two runs, and a folder whose summary.json
// is present holds the complete output of the run that wrote it.
//   - At the start of a run (before any work) the folder is created and checked
//     for writing, and a previous run's fempd files are removed, summary.json first:
//     a rerun that fails leaves no results that look like its own.
//   - Writers write into a hidden staging folder inside it.
//   - commit() moves the staged files in, summary.json last, and removes the
//     staging folder. A run killed before or during commit() leaves no summary.json.
// Every member is collective: rank 0 touches the file system, every rank throws
// the same Error.
#pragma once

#include <mpi.h>

#include <string>
#include <vector>

namespace fempd {

class OutputSet {
 public:
  OutputSet(const std::string& dir, MPI_Comm comm);
  ~OutputSet();  // removes the staging folder if commit() did not run
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::string& dir() const { return dir_; }
  // The folder the writers write into (staged, not yet visible as results).
  const std::string& staging() const { return staging_; }
  // Moves staging()/name into dir() for every name, "summary.json" last.
  void commit(const std::vector<std::string>& names);

  // Whether a file name belongs to fempd's output (removed when a new run starts):
  // summary.json, nodes.csv, fempd.pvtu, fempd_N.vtu, fempd.e[.N.r], the MatrixMarket files.
  static bool is_fempd_file(const std::string& name);

 private:
  std::string dir_, staging_;
  MPI_Comm comm_;
  bool committed_ = false;
};

}  // namespace fempd
