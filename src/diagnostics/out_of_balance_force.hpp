// The out-of-balance force of every node, o = -K_c u (docs/theory.md): the terms the
// coupling rule drops, applied matrix-free (kokkos_kernels/matrix_free.hpp, the
// complement rows; state-based ones in kokkos_kernels/lps_matrix_free.cpp). Zero unless the model has both FEM and PD nodes. Built once,
// applied to as many displacements as a run has (its end, or each load step).
#pragma once

#include <mpi.h>

#include <memory>
#include <optional>

#include "linalg/linear_system.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "model/model.hpp"

namespace fempd {

class OutOfBalanceForce {
 public:
  OutOfBalanceForce(const Model& model, const Families& families, MPI_Comm comm);
  // o for the owned dofs of u (collective).
  DeviceView<double*> operator()(const DeviceView<const double*>& u) const;

 private:
  GO n_dofs_ = 0;
  std::optional<MatrixFreeRows> complement_;
  std::unique_ptr<ColumnImporter> importer_;
};

}  // namespace fempd
