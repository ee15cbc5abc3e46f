// Dense singular values of the free-dof block of an assembled matrix (LAPACK
// dgesvd through Teuchos): the 2-norm condition number of small operators.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "kokkos_kernels/kokkos_types.hpp"

namespace fempd::testkit {

// Singular values (descending) of K restricted to the dofs not flagged in `fixed`.
std::vector<double> free_block_singular_values(const std::map<std::pair<GO, GO>, double>& K,
                                               const std::vector<int>& fixed);

}  // namespace fempd::testkit
