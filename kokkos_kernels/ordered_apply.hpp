// y = K x with every row summed in increasing global column order, so each y_i is
// bit-for-bit the same whatever the partition (Tpetra sums in local order, which
// puts owned columns before ghosts and so depends on the rank count). The
// equilibrium sums of round-off size are then rank-count independent.
#pragma once

#include "coupled_csr.hpp"

namespace fempd {

// x_col on the rows' column layout (owned then ghosts); y on owned dofs.
void ordered_apply(const CoupledRows& rows, int dim, const DeviceView<const double*>& x_col,
                   const DeviceView<double*>& y);

}  // namespace fempd
