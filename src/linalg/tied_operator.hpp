// The system on the masters of tied nodes (linalg/node_ties.hpp), for src/linalg only:
// T (fine owned dofs x master dofs), K_r = T^T K T, and the maps between fine
// vectors and master vectors. The masters' map holds each rank's owned untied dofs
// under their fine global ids, so a master vector's entries sit at known fine rows.
#pragma once

#include "kokkos_kernels/coupled_csr.hpp"
#include "linalg/node_ties.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

class TiedOperator {
 public:
  // K: the fine operator on `fine_map` (its values may change later: refresh()).
  TiedOperator(const NodeTies& ties, const Teuchos::RCP<const Matrix>& K, const LocalCsr& k_csr,
               const Teuchos::RCP<const Map>& fine_map, int dim, GO first_node);

  const Teuchos::RCP<Matrix>& reduced() const { return Kr_; }
  const LocalCsr& reduced_csr() const { return kr_csr_; }
  const Teuchos::RCP<const Map>& master_map() const { return master_map_; }
  long long global_nnz() const { return (long long)Kr_->getGlobalNumEntries(); }

  // K_r = T^T K T for K's current values (K's graph must not change). The rows
  // of K_r that are K's rows (no tie in the row or its columns: every PD row, the
  // only rows a broken bond changes) take K's values; should any other entry of K
  // have changed, every value of K_r is recomputed. Collective.
  void refresh();
  // The values of a fine owned-dof vector at the masters.
  template <class T>
  DeviceView<T*> at_masters(const DeviceView<const T*>& fine) const {
    DeviceView<T*> out("fempd::tied::at_masters", master_dof_.extent(0));
    const auto dof = master_dof_;
    Kokkos::parallel_for(
        "fempd::tied::at_masters", RangePolicy(0, LO(dof.extent(0))), KOKKOS_LAMBDA(const LO r) { out(r) = fine(dof(r)); });
    return out;
  }
  // fine = T x (every owned fine dof).
  void expand(const MV& x, const DeviceView<double*>& fine) const;
  // f <- T^T f at the masters' dofs, 0 at tied dofs: the nodal forces of the model
  // that holds only the masters.
  void gather(const DeviceView<double*>& f) const;

 private:
  void compute_values();
  void save_watched();

  Teuchos::RCP<const Matrix> K_;
  Teuchos::RCP<const Map> fine_map_, master_map_;
  Teuchos::RCP<Matrix> T_, Kr_;
  LocalCsr k_csr_, kr_csr_;
  DeviceView<LO*> master_dof_;                  // master row -> fine owned dof
  DeviceView<size_t*> refresh_from_, refresh_to_;  // K entry -> K_r entry, plain rows
  DeviceView<size_t*> watch_;                      // every other K entry
  DeviceView<double*> watched_;                    // its value when K_r was computed
  MPI_Comm comm_;
};

}  // namespace fempd::tpetra
