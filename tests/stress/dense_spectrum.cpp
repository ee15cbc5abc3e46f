#include "dense_spectrum.hpp"

#include <Teuchos_LAPACK.hpp>

#include <stdexcept>

namespace fempd::testkit {

std::vector<double> free_block_singular_values(const std::map<std::pair<GO, GO>, double>& K,
                                               const std::vector<int>& fixed) {
  std::vector<int> slot(fixed.size(), -1);
  int n = 0;
  for (size_t d = 0; d < fixed.size(); ++d)
    if (!fixed[d]) slot[d] = n++;
  std::vector<double> A(size_t(n) * n, 0.0);  // column major
  for (const auto& [ij, v] : K) {
    const int r = slot[ij.first], c = slot[ij.second];
    if (r >= 0 && c >= 0) A[size_t(c) * n + r] = v;
  }
  Teuchos::LAPACK<int, double> lapack;
  std::vector<double> s(n);
  double query = 0, dummy = 0;
  int info = 0;
  lapack.GESVD('N', 'N', n, n, A.data(), n, s.data(), &dummy, 1, &dummy, 1, &query, -1, nullptr, &info);
  std::vector<double> work(size_t(query) + 1);
  lapack.GESVD('N', 'N', n, n, A.data(), n, s.data(), &dummy, 1, &dummy, 1, work.data(), int(work.size()),
               nullptr, &info);
  if (info != 0) throw std::runtime_error("dgesvd failed, info = " + std::to_string(info));
  return s;
}

}  // namespace fempd::testkit
