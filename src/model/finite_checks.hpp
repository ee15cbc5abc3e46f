// NaN or Inf in a vector or in the assembled matrix is an error that says where
// it appeared (node, coordinates, component), thrown on every rank alike.
#pragma once

#include <mpi.h>

#include <string>

#include "kokkos_kernels/coupled_csr.hpp"
#include "model/model.hpp"

namespace fempd {

// v: owned dofs in node-major order. `what` names the quantity ("displacement").
void require_finite(const DeviceView<const double*>& v, const std::string& what, const Model& model,
                    MPI_Comm comm);

// The first row (in global dof order) holding a non-finite entry is reported,
// with the column node it couples to.
void require_finite_matrix(const LocalCsr& csr, const CoupledRows& rows, const Model& model, MPI_Comm comm);

}  // namespace fempd
