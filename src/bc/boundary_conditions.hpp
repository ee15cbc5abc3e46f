// Dirichlet constraints and point loads of a static job, as owned-dof arrays.
#pragma once

#include <mpi.h>

#include <string>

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

// The constrained nodes outside the PD region with a PD node in their family, on the
// model's region flags as they are now (global). Collective.
long long constrained_nodes_near_pd(const Model& model, const BoundaryConditions& bc, MPI_Comm comm);

// What a user must hear about that count, or "" (rank 0 prints it): constrained
// finite-element nodes within a horizon of PD nodes. The coupling (kokkos_kernels/
// coupling_rule.hpp: PD rows bonds only, FEM rows elements only) ties such a PD node to
// the constraint by its bonds, while the constraint's reaction is its elements' force
// alone, and the body comes out too stiff: a strip gripped one row beyond its PD band is
// 5x too stiff at m = 5 (docs/fracture.md, "Plane strain, and other horizon ratios").
std::string constraint_warning(long long constrained_near_pd);

}  // namespace fempd
