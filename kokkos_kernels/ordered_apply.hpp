// y = K x with every row summed in increasing global column order, so each y_i is
// bit-for-bit the same whatever the partition (Tpetra sums in local order, which
// puts owned columns before ghosts and so depends on the rank count). The
// equilibrium sums of round-off size are then rank-count independent. Rows are
// evaluated in difference form, sum_j K_ij (x_j - x_i): the coupled operator's rows
// sum to zero (rigid translations carry no force), and differences keep the round-off
// of each y_i relative to the strain, not to the displacement itself (an offset
// u + U would otherwise cost eps |K| |U| per node, 5e-7 in e_r on a 1e6-node bar).
#pragma once

#include "coupled_csr.hpp"

namespace fempd {

// x_col on the rows' column layout (owned then ghosts); y on owned dofs.
void ordered_apply(const CoupledRows& rows, int dim, const DeviceView<const double*>& x_col,
                   const DeviceView<double*>& y);

}  // namespace fempd
