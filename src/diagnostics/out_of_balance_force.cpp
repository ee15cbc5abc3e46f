#include "diagnostics/out_of_balance_force.hpp"

namespace fempd {

OutOfBalanceForce::OutOfBalanceForce(const Model& model, const Families& families, MPI_Comm comm)
    : n_dofs_(model.owned_dofs()) {
  if (model.pd_nodes == 0 || model.fem_nodes == 0) return;
  complement_ = make_matrix_free_rows(rows_input(model, families, kComplementRule));
  importer_ = std::make_unique<ColumnImporter>(comm, model.dim(), model.num_nodes(), complement_->columns);
}

DeviceView<double*> OutOfBalanceForce::operator()(const DeviceView<const double*>& u) const {
  DeviceView<double*> o("fempd::out_of_balance", n_dofs_);
  if (!complement_) return o;
  matrix_free_apply(*complement_, importer_->to_columns(u), o);
  Kokkos::parallel_for("fempd::negate", RangePolicy(0, n_dofs_), KOKKOS_LAMBDA(const GO d) { o(d) = -o(d); });
  return o;
}

}  // namespace fempd
