#include "app/fracture_output.hpp"

#include <cstdio>

#include "kokkos_kernels/bond_state.hpp"
#include "core/mpi_utils.hpp"
#include "output/node_piece.hpp"

namespace fempd {

FractureOutput::FractureOutput(const Scene& scene, const Model& model, const Families& families,
                               const std::string& dir, MPI_Comm comm)
    : scene_(scene), model_(model), families_(families), dir_(dir), comm_(comm) {
  if (dir_.empty() || mpi_rank(comm_) != 0) return;
  history_ = std::fopen((dir_ + "/history.csv").c_str(), "w");
  if (history_) std::fprintf(history_, "%s\n", history_header(model_.dim()).c_str()), std::fflush(history_);
}

FractureOutput::~FractureOutput() {
  if (history_) std::fclose(history_);
}

void FractureOutput::record(const LoadStep& step, const StepState& state) {
  if (history_) std::fprintf(history_, "%s\n", history_row(step, model_.dim()).c_str()), std::fflush(history_);
  const int every = scene_.fracture->output_every;
  if (dir_.empty() || !scene_.output.exodus || (step.step % every != 0 && step.step != 1 && !state.last)) return;
  // The fields of the final output (run_scene.cpp), for this step's state; the
  // out-of-balance operator anew after the PD region grew.
  if (step.pd_nodes != pd_nodes_) out_of_balance_.reset(), pd_nodes_ = step.pd_nodes;
  if (!out_of_balance_) out_of_balance_ = std::make_unique<OutOfBalanceForce>(model_, families_, comm_);
  const DeviceView<double*> oob = (*out_of_balance_)(state.u);
  const DeviceView<double*> damage = pd::node_damage(families_.list, families_.stencil);
  const NodePiece piece = make_node_piece(model_, {state.u, state.f, state.loads, state.reactions, oob, damage, {}}, comm_);
  if (!exodus_) exodus_ = std::make_unique<ExodusSeries>(dir_, model_.grid, piece, comm_);
  exodus_->write_step(step.load_factor, piece);
}

std::vector<std::string> FractureOutput::finish() {
  std::vector<std::string> files;
  if (history_) std::fclose(history_), history_ = nullptr;
  if (!dir_.empty()) files.push_back("history.csv");
  if (exodus_) {
    exodus_->close();
    for (const std::string& name : ExodusSeries::file_names(mpi_size(comm_))) files.push_back(name);
  }
  return files;
}

}  // namespace fempd
