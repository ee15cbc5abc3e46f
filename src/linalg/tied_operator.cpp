#include "linalg/tied_operator.hpp"

#include <TpetraExt_TripleMatrixMultiply.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "kokkos_kernels/host_vector.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

// The payload of global column g in a row held as (column, payload) pairs sorted by
// column, or null when the row has no such column.
template <class T>
const T* find_column(const std::vector<std::pair<GO, T>>& row, GO g) {
  const auto it = std::lower_bound(row.begin(), row.end(), g, [](const auto& e, GO c) { return e.first < c; });
  return it != row.end() && it->first == g ? &it->second : nullptr;
}

}  // namespace

TiedOperator::TiedOperator(const NodeTies& ties, const RCP<const Matrix>& K, const LocalCsr& k_csr,
                           const RCP<const Map>& fine_map, int dim, GO first_node)
    : K_(K), fine_map_(fine_map), k_csr_(k_csr),
      comm_(*Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(fine_map->getComm())->getRawMpiComm()) {
  const GO n_owned = GO(ties.ptr.size()) - 1;
  auto is_master = [&](GO n) {
    return ties.ptr[n + 1] - ties.ptr[n] == 1 && ties.master[ties.ptr[n]] == first_node + n;
  };
  std::vector<GO> master_gids;
  std::vector<LO> master_dof;
  for (GO n = 0; n < n_owned; ++n)
    if (is_master(n))
      for (int c = 0; c < dim; ++c) {
        master_gids.push_back((first_node + n) * dim + c);
        master_dof.push_back(LO(n * dim + c));
      }
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  master_map_ = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(master_gids), 0, fine_map->getComm()));
  master_dof_ = to_device<LO>("fempd::tied::master_dof", master_dof);

  // T: one row per fine dof, the component's masters and weights.
  T_ = rcp(new Matrix(fine_map_, 8));  // a hexahedron's corners at most
  std::vector<GO> cols;
  std::vector<double> vals;
  for (GO n = 0; n < n_owned; ++n)
    for (int c = 0; c < dim; ++c) {
      cols.clear(), vals.clear();
      for (size_t q = ties.ptr[n]; q < ties.ptr[n + 1]; ++q) {
        cols.push_back(ties.master[q] * dim + c);
        vals.push_back(ties.weight[q]);
      }
      T_->insertGlobalValues((first_node + n) * dim + c, Teuchos::ArrayView<const GO>(cols),
                             Teuchos::ArrayView<const double>(vals));
    }
  T_->fillComplete(master_map_, fine_map_);

  // K_r = T^T K T (R given as T transposed, as precond_geometric.cpp does). Tpetra's
  // product drops entries that come out exactly zero (a broken bond's, or a Q4 entry
  // that vanishes at this nu), and an entry that is zero now may not stay zero as
  // bonds break; so the graph is the product's for K's graph with every value 1
  // (T's weights are positive: nothing cancels), and the values come from the
  // product of K, matched by global column (absent: zero).
  // (The ones share K's row pointers and columns: only a values array is new.)
  DeviceView<double*> ones_val("fempd::tied::ones_val", k_csr_.val.extent(0));
  Kokkos::deep_copy(ones_val, 1.0);
  auto ones = rcp(new Matrix(fine_map_, K_->getColMap(), k_csr_.row_ptr, k_csr_.col, ones_val));
  ones->expertStaticFillComplete(K_->getDomainMap(), K_->getRangeMap());
  auto graph = rcp(new Matrix(master_map_, 0));
  Tpetra::TripleMatrixMultiply::MultiplyRAP(*T_, true, *ones, false, *T_, false, *graph);
  ones = Teuchos::null;
  {
    const auto lg = graph->getLocalMatrixDevice();
    kr_csr_.row_ptr = DeviceView<size_t*>("fempd::tied::row_ptr", lg.graph.row_map.extent(0));
    kr_csr_.col = DeviceView<LO*>("fempd::tied::col", lg.graph.entries.extent(0));
    kr_csr_.val = DeviceView<double*>("fempd::tied::val", lg.graph.entries.extent(0));
    Kokkos::deep_copy(kr_csr_.row_ptr, lg.graph.row_map);
    Kokkos::deep_copy(kr_csr_.col, lg.graph.entries);
  }
  Kr_ = rcp(new Matrix(master_map_, graph->getColMap(), kr_csr_.row_ptr, kr_csr_.col, kr_csr_.val));
  Kr_->expertStaticFillComplete(master_map_, master_map_);
  graph = Teuchos::null;
  compute_values();

  // Which K_r rows are K's rows: a master row with no tie to it and no tied column.
  DeviceView<double*> tied_fine("fempd::tied::indicator", fine_map_->getNodeNumElements());
  {
    auto h = Kokkos::create_mirror_view(tied_fine);
    for (GO n = 0; n < n_owned; ++n)
      for (int c = 0; c < dim; ++c) h(n * dim + c) = is_master(n) ? 0.0 : 1.0;
    Kokkos::deep_copy(tied_fine, h);
  }
  const RCP<Vector> tied_vec = wrap_vector(fine_map_, tied_fine);
  DeviceView<double*> tied_col("fempd::tied::columns", K_->getColMap()->getNodeNumElements());
  import_vector(*tied_vec, K_->getColMap(), K_->getGraph()->getImporter(), tied_col);
  Vector ties_to(master_map_, true);
  T_->apply(*tied_vec, ties_to, Teuchos::TRANS);
  const auto h_tied_col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tied_col);
  const auto h_ties_to = ties_to.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto k_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_csr_.row_ptr);
  const auto k_col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_csr_.col);
  const auto r_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kr_csr_.row_ptr);
  const auto r_col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kr_csr_.col);
  const Map& k_cols = *K_->getColMap();
  const Map& r_cols = *Kr_->getColMap();
  std::vector<size_t> from, to;
  std::vector<std::pair<GO, size_t>> row;
  for (size_t r = 0; r < master_dof.size(); ++r) {
    if (h_ties_to(r, 0) != 0.0) continue;
    const LO d = master_dof[r];
    row.clear();
    bool plain = true;
    for (size_t q = k_ptr(d); q < k_ptr(d + 1) && plain; ++q) {
      plain = h_tied_col(k_col(q)) == 0.0;
      row.emplace_back(k_cols.getGlobalElement(k_col(q)), q);
    }
    if (!plain || row.size() != r_ptr(r + 1) - r_ptr(r)) continue;
    std::sort(row.begin(), row.end());
    const size_t first = from.size();
    for (size_t q = r_ptr(r); q < r_ptr(r + 1) && plain; ++q) {
      const size_t* in_k = find_column(row, r_cols.getGlobalElement(r_col(q)));
      plain = in_k != nullptr;
      if (plain) from.push_back(*in_k), to.push_back(q);
    }
    if (!plain) from.resize(first), to.resize(first);
  }
  refresh_from_ = to_device<size_t>("fempd::tied::refresh_from", from);
  refresh_to_ = to_device<size_t>("fempd::tied::refresh_to", to);
  // Every other entry of K is watched: should one change, K_r's values are recomputed.
  std::vector<std::uint8_t> copied(k_csr_.val.extent(0), 0);
  for (size_t q : from) copied[q] = 1;
  std::vector<size_t> watch;
  for (size_t q = 0; q < copied.size(); ++q)
    if (!copied[q]) watch.push_back(q);
  watch_ = to_device<size_t>("fempd::tied::watch", watch);
  watched_ = DeviceView<double*>("fempd::tied::watched", watch.size());
  save_watched();
}

void TiedOperator::save_watched() {
  const auto watch = watch_;
  const auto saved = watched_;
  const auto k_val = k_csr_.val;
  Kokkos::parallel_for(
      "fempd::tied::save_watched", RangePolicy(0, GO(watch.extent(0))), KOKKOS_LAMBDA(const GO q) { saved(q) = k_val(watch(q)); });
}

// K_r's values from Tpetra's product T^T K T, put on K_r's graph by global column.
void TiedOperator::compute_values() {
  auto product = rcp(new Matrix(master_map_, 0));
  Tpetra::TripleMatrixMultiply::MultiplyRAP(*T_, true, *K_, false, *T_, false, *product);
  const auto lp = product->getLocalMatrixHost();
  const Map& p_cols = *product->getColMap();
  const Map& r_cols = *Kr_->getColMap();
  const auto r_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kr_csr_.row_ptr);
  const auto r_col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kr_csr_.col);
  auto h_val = Kokkos::create_mirror_view(kr_csr_.val);
  std::vector<std::pair<GO, double>> row;
  for (size_t r = 0; r + 1 < r_ptr.extent(0); ++r) {
    row.clear();
    for (size_t q = lp.graph.row_map(r); q < lp.graph.row_map(r + 1); ++q)
      row.emplace_back(p_cols.getGlobalElement(lp.graph.entries(q)), lp.values(q));
    std::sort(row.begin(), row.end());
    for (size_t q = r_ptr(r); q < r_ptr(r + 1); ++q) {
      const double* value = find_column(row, r_cols.getGlobalElement(r_col(q)));
      h_val(q) = value ? *value : 0.0;
    }
  }
  Kokkos::deep_copy(kr_csr_.val, h_val);
}

void TiedOperator::refresh() {
  const auto from = refresh_from_, to = refresh_to_;
  const auto kv = k_csr_.val, rv = kr_csr_.val;
  Kokkos::parallel_for(
      "fempd::tied::refresh", RangePolicy(0, GO(from.extent(0))), KOKKOS_LAMBDA(const GO q) { rv(to(q)) = kv(from(q)); });
  const auto watch = watch_;
  const auto saved = watched_;
  int changed = 0;
  Kokkos::parallel_reduce(
      "fempd::tied::watch", RangePolicy(0, GO(watch.extent(0))),
      KOKKOS_LAMBDA(const GO q, int& c) { c = c || !(kv(watch(q)) == saved(q)); }, Kokkos::LOr<int>(changed));
  MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_MAX, comm_);
  if (!changed) return;
  compute_values();  // collective, on every rank alike
  save_watched();
}

void TiedOperator::expand(const MV& x, const DeviceView<double*>& fine) const {
  Vector y(fine_map_, false);
  T_->apply(x, y);
  unwrap_vector(y, fine);
}

void TiedOperator::gather(const DeviceView<double*>& f) const {
  Vector y(master_map_, false);
  T_->apply(*wrap_vector(fine_map_, f), y, Teuchos::TRANS);
  DeviceView<double*> at("fempd::tied::gathered", master_dof_.extent(0));
  unwrap_vector(y, at);
  Kokkos::deep_copy(f, 0.0);
  const auto dof = master_dof_;
  Kokkos::parallel_for(
      "fempd::tied::scatter", RangePolicy(0, LO(dof.extent(0))), KOKKOS_LAMBDA(const LO r) { f(dof(r)) = at(r); });
}

}  // namespace fempd::tpetra
