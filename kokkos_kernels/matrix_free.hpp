// The coupled operator without a stored matrix: f = K u evaluated bond by bond and
// element by element from u on the column layout. For imposed-displacement runs
// (seed Sec. 4), which need f = K u once and never solve, this skips the CSR
// values and column indices altogether.
#pragma once

#include "compensated_sum.hpp"
#include "coupled_csr.hpp"

namespace fempd {

struct MatrixFreeRows {
  CoupledRowsInput input;            // the rows' rules (coupled or complement)
  ColumnLayout columns;              // where u_col comes from
  DeviceView<double* [6]> bond_blocks;  // per stencil offset (bond-based; state-based rows: lps_rows.hpp)
};

MatrixFreeRows make_matrix_free_rows(const CoupledRowsInput& in);

// f = K u on owned dofs; each row summed in a fixed order (bond partners in global
// order, then the diagonal; element box nodes in global order), so f does not
// depend on the partition.
void matrix_free_apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col,
                       const DeviceView<double*>& f);

// As crossing_force in equilibrium_kernels.hpp, from the bonds and elements directly.
DoubleDouble matrix_free_crossing_force(const MatrixFreeRows& op, bool pd_rows,
                                        const DeviceView<const double*>& u_col, double cut, double reach,
                                        int comp);

}  // namespace fempd
