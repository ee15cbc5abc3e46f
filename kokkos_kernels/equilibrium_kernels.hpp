// Reductions behind the out-of-balance diagnostics (seed Eqs. 6, 8; docs/theory.md "Out-of-balance diagnostics").
#pragma once

#include <algorithm>
#include <cmath>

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
// Only rows within `reach` of the cut (the longest bond or element) can have
// columns across it, so only those are visited: the cost of all the transitions of
// a model is linear in its nodes however many there are.
DoubleDouble crossing_force(const GridDesc& grid, const CoupledRows& rows,
                            const DeviceView<const std::uint8_t*>& owned_is_pd, bool pd_rows,
                            const DeviceView<const double*>& u_col, double cut, double reach, int comp);

// The owned rows [first, second) that lie within reach of the line x = cut (1D;
// all owned rows in 2D). Clamped in double precision before any integer conversion.
struct RowWindow {
  GO first = 0, last = 0;
};
inline RowWindow rows_near_cut(const GridDesc& grid, GO n0, GO n_owned, double cut, double reach) {
  if (grid.dim != 1) return {0, n_owned};
  const double lo = std::ceil((cut - reach - grid.x0) / grid.dx) - double(n0);
  const double hi = std::floor((cut + reach - grid.x0) / grid.dx) + 1.0 - double(n0);
  RowWindow w;
  w.first = GO(std::clamp(lo, 0.0, double(n_owned)));
  w.last = GO(std::clamp(hi, 0.0, double(n_owned)));
  if (w.last < w.first) w.last = w.first;
  return w;
}

}  // namespace fempd
