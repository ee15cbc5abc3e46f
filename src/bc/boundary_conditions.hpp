// Dirichlet constraints and point loads of a static job, as owned-dof arrays.
#pragma once

#include <mpi.h>

#include "model/model.hpp"

namespace fempd {

struct BoundaryConditions {
  DeviceView<std::uint8_t*> fixed;  // 1 where the dof is prescribed
  DeviceView<double*> value;        // prescribed value there
  DeviceView<double*> loads;        // applied nodal forces F
};

// Throws Error for conflicting constraints on one dof and for constraints that
// leave a rigid-body mode free ("not enough constraints").
BoundaryConditions build_boundary_conditions(const Scene& scene, const Model& model);

}  // namespace fempd
