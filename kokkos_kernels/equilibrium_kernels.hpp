// Reductions behind the out-of-balance diagnostics (seed Eqs. 6, 8; CONVENTIONS.md).
#pragma once

#include "coupled_csr.hpp"
#include "compensated_sum.hpp"

namespace fempd {

struct ComponentSums {
  DoubleDouble sum, sum_abs;
};

// Sum and sum of magnitudes of component comp of a dof vector (node-major dofs).
ComponentSums component_sums(const DeviceView<const double*>& v, int dim, int comp);

// Same, restricted to the dofs flagged in mask (e.g. constrained dofs).
ComponentSums masked_component_sums(const DeviceView<const double*>& v,
                                    const DeviceView<const std::uint8_t*>& mask, int dim, int comp);

// Force transmitted across the line x = cut (tension positive), component comp,
// summed over the owned rows of one region (PD rows: bond forces; FEM rows:
// element forces). Each row i contributes, for every column j on the other side
// of the cut, sign(x_i - cut) * (-K_ij) (u_i - u_j): the force j exerts on i.
// u_col holds displacements in the rows' column layout (owned then ghosts).
DoubleDouble crossing_force(const GridDesc& grid, const CoupledRows& rows,
                            const DeviceView<const std::uint8_t*>& owned_is_pd, bool pd_rows,
                            const DeviceView<const double*>& u_col, double cut, int comp);

}  // namespace fempd
