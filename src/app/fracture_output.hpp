// What a crack-growth run writes as it goes (docs/fracture.md): a row of history.csv
// per load step (flushed, rank 0), and a step of the Exodus series (each rank its
// file, time = the load factor, with the damage so far) at the first load step, every
// `fracture.output_every`-th and the last.
#pragma once

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

#include "app/load_stepping.hpp"
#include "diagnostics/out_of_balance_force.hpp"
#include "output/exodus_writer.hpp"

namespace fempd {

class FractureOutput {
 public:
  // dir: the output set's staging folder ("" writes nothing).
  FractureOutput(const Scene& scene, const Model& model, const Families& families, const std::string& dir,
                 MPI_Comm comm);
  ~FractureOutput();
  FractureOutput(const FractureOutput&) = delete;
  FractureOutput& operator=(const FractureOutput&) = delete;

  // Collective: one finished load step and its state.
  void record(const LoadStep& step, const StepState& state);
  // Collective: closes the files; their names, for the output set.
  std::vector<std::string> finish();
  // The Exodus series was written here (the run's final Exodus step is its last).
  bool wrote_exodus() const { return exodus_ != nullptr; }

 private:
  const Scene& scene_;
  const Model& model_;
  const Families& families_;
  std::string dir_;
  MPI_Comm comm_;
  std::FILE* history_ = nullptr;
  std::unique_ptr<ExodusSeries> exodus_;
  std::unique_ptr<OutOfBalanceForce> out_of_balance_;  // built at the first step written
  long long pd_nodes_ = -1;                              // of the model it was built on
};

}  // namespace fempd
