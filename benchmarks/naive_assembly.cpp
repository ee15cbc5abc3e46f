#include "naive_assembly.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include <chrono>
#include <vector>

namespace fempd::bench {

double naive_insert_assembly(MPI_Comm comm, const CoupledRows& rows, int dim, long long num_nodes) {
  using Map = Tpetra::Map<LO, GO>;
  using Matrix = Tpetra::CrsMatrix<double, LO, GO>;
  auto row_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.row_ptr);
  auto col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.col);
  auto val = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.csr.val);
  auto ghosts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.columns.ghosts);
  const GO n0 = rows.columns.n0, n_owned = rows.columns.n_owned;
  const size_t n_rows = row_ptr.extent(0) - 1;
  size_t max_row = 0;
  for (size_t r = 0; r < n_rows; ++r) max_row = std::max(max_row, row_ptr(r + 1) - row_ptr(r));
  std::vector<GO> gcols(max_row);

  MPI_Barrier(comm);
  const auto t0 = std::chrono::steady_clock::now();
  auto tcomm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  auto map = Teuchos::rcp(new Map(GO(num_nodes) * dim, n_rows, 0, tcomm));
  Matrix A(map, max_row);
  for (size_t r = 0; r < n_rows; ++r) {
    const size_t b = row_ptr(r), len = row_ptr(r + 1) - b;
    for (size_t q = 0; q < len; ++q) {
      const LO lc = col(b + q), node = lc / dim;
      const GO gnode = node < n_owned ? n0 + node : ghosts(node - n_owned);
      gcols[q] = gnode * dim + lc % dim;
    }
    A.insertGlobalValues(GO(n0 * dim + r), Teuchos::ArrayView<const GO>(gcols.data(), len),
                         Teuchos::ArrayView<const double>(val.data() + b, len));
  }
  A.fillComplete();
  MPI_Barrier(comm);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace fempd::bench
