// Geometric multigrid on fempd's structured grid (`solver.preconditioner: geometric`,
// docs/scenes.md): a V-cycle whose coarse levels are the grid with half its intervals
// (src/linalg/grid_coarsening.hpp), the prolongation P linear interpolation, the
// restriction P^T and the coarse operators Galerkin products P^T A P (Tpetra's
// triple product). Every node of fempd's grid is a node of the one matrix, FEM, PD
// and transition rows alike, so the hierarchy follows the grid and not the matrix.
//
// Why beside MueLu: smoothed aggregation spends its setup finding aggregates and
// smoothing its tentative prolongator (a product with A, wide for PD rows), then
// needs 20-30 iterations; on the coupled plate this hierarchy is built with no
// search, and linear interpolation (which holds the rigid-body modes exactly) needs
// about 10 (docs/benchmarks.md, "Peer solvers"). Across a crack, interpolation ties
// the two faces together: the cycle still preconditions (GMRES stays exact, judged
// by the true residual in linalg/linear_system.cpp), but with more iterations than
// MueLu, whose aggregates follow the broken bonds.
//
// The coarsest level (at most `coarse: max size` dofs) is solved exactly by a dense
// LU replicated on every rank (Amesos2 is unreliable on several ranks in this
// Trilinos build: docs/theory.md).
#include <Ifpack2_Factory.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_LAPACK.hpp>
#include <TpetraExt_TripleMatrixMultiply.hpp>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "linalg/grid_coarsening.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

using Smoother = Ifpack2::Preconditioner<Scalar, LO, GO>;

// Defaults; `solver.multigrid` overrides them (its names and values are checked
// before any work: check_solver_parameters, src/linalg/parameter_check.cpp).
struct MultigridOptions {
  std::string smoother = "CHEBYSHEV";
  Teuchos::ParameterList smoother_params;
  bool pre = true, post = true;  // smoothing before and after the coarse correction
  GO max_coarse_dofs = 400;
};

MultigridOptions read_options(const YAML::Node& params) {
  MultigridOptions o;
  const bool own_smoother = params.IsMap() && params["smoother: type"].IsDefined();
  if (own_smoother) o.smoother = params["smoother: type"].as<std::string>();
  std::transform(o.smoother.begin(), o.smoother.end(), o.smoother.begin(), ::toupper);
  // Chebyshev of degree 2 between lambda_max / 7 and lambda_max of D^-1 A. On the
  // coupled plate at 4e5 and 1e6 dofs, measured before odd interval counts coarsened
  // to equal intervals (now 9 iterations at both): 9 and 12 iterations, 0.83x and 0.93x the
  // time of degree 3 on [lambda_max / 20, lambda_max] (9 and 11 iterations, each
  // dearer by two products with A per cycle); degree 2 on the wider interval took
  // 13-14 (docs/benchmarks.md, "Preconditioner choices"). The narrower interval
  // damps the upper modes harder, which is what a smoother is for: the coarse
  // levels take the rest.
  if (!own_smoother) {
    o.smoother_params.set("chebyshev: degree", 2);
    o.smoother_params.set("chebyshev: ratio eigenvalue", 7.0);
  }
  if (params.IsMap()) {
    if (params["smoother: params"].IsDefined()) {
      const Teuchos::ParameterList valid = ifpack2_valid_parameters();
      yaml_to_parameters(params["smoother: params"], o.smoother_params, "solver.multigrid.smoother: params", &valid);
    }
    if (params["coarse: max size"].IsDefined()) o.max_coarse_dofs = GO(params["coarse: max size"].as<double>());
    if (params["smoother: pre or post"].IsDefined()) {
      const std::string sides = params["smoother: pre or post"].as<std::string>();
      o.pre = sides != "post";
      o.post = sides != "pre";
    }
  }
  return o;
}

// The contiguous map of `count` owned entries per rank, in rank order.
RCP<const Map> contiguous_map(GO count, const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return rcp(new Map(invalid, size_t(count), 0, comm));
}

// P from level `fine` to `coarse` on the rows of `fine_map` (this rank's dofs of the
// fine level, contiguous, node-major). A coarse node belongs to the rank that owns the
// fine node nearest to it (the node itself where the levels share it): nearest nodes
// are ordered as the coarse nodes are and both numberings run x fastest, so the coarse
// nodes a rank owns are a contiguous range in rank order, and the coarse map is the
// contiguous one.
RCP<Matrix> prolongation(const GridLevel& fine, const GridLevel& coarse, int dofs, const RCP<const Map>& fine_map) {
  const GO nx = fine.x.size(), ncx = coarse.x.size(), ncy = coarse.y.size();
  // Each fine node's weights along x and along y, once per grid line.
  std::vector<LineWeights> along_x, along_y;
  for (GO i = 0; i < nx; ++i) along_x.push_back(line_weights(fine.x, coarse.x, i));
  for (GO j = 0; j < fine.y.size(); ++j) along_y.push_back(line_weights(fine.y, coarse.y, j));
  auto interpolation = [&](GO g) { return std::make_pair(along_x[size_t(g % nx)], along_y[size_t(g / nx)]); };
  const LO n_local = LO(fine_map->getNodeNumElements());
  const GO node0 = n_local > 0 ? fine_map->getMinGlobalIndex() / dofs : 0;
  const GO n_nodes = n_local / dofs;
  std::vector<GO> nearest_x(size_t(ncx), 0);
  for (GO ci = 0; ci < ncx; ++ci) nearest_x[size_t(ci)] = nearest_node(fine.x, coarse.x.position[size_t(ci)]);
  GO owned_coarse = 0, first_coarse = -1;
  for (GO cj = 0; cj < ncy && n_nodes > 0; ++cj) {
    const GO row = nearest_node(fine.y, coarse.y.position[size_t(cj)]) * nx;
    if (row + nx <= node0 || row >= node0 + n_nodes) continue;
    for (GO ci = 0; ci < ncx; ++ci) {
      const GO g = row + nearest_x[size_t(ci)];
      if (g < node0 || g >= node0 + n_nodes) continue;
      if (first_coarse < 0) first_coarse = ci + ncx * cj;
      ++owned_coarse;
    }
  }
  const RCP<const Map> coarse_map = contiguous_map(owned_coarse * dofs, fine_map->getComm());
  // Decided together, so that every rank throws or none does.
  const int out_of_order = owned_coarse > 0 && coarse_map->getMinGlobalIndex() != first_coarse * dofs;
  int any_out_of_order = 0;
  Teuchos::reduceAll(*fine_map->getComm(), Teuchos::REDUCE_MAX, out_of_order, Teuchos::outArg(any_out_of_order));
  if (any_out_of_order)
    throw Error("geometric multigrid: the coarse nodes of a rank are not in rank order (internal error)");

  // The local CSR, built directly (row-by-row insertion took 0.15 s at 4e5 dofs):
  // columns are this rank's coarse nodes first, then the others P reaches.
  const GO coarse0 = coarse_map->getMinGlobalIndex() / dofs;
  std::vector<GO> others;
  for (GO g = node0; g < node0 + n_nodes; ++g) {
    const auto [wx, wy] = interpolation(g);
    for (int b = 0; b < wy.count; ++b)
      for (int a = 0; a < wx.count; ++a) {
        const GO cn = wx.coarse[size_t(a)] + ncx * wy.coarse[size_t(b)];
        if (cn < coarse0 || cn >= coarse0 + owned_coarse) others.push_back(cn);
      }
  }
  std::sort(others.begin(), others.end());
  others.erase(std::unique(others.begin(), others.end()), others.end());
  std::vector<GO> col_ids;
  col_ids.reserve(size_t((owned_coarse + GO(others.size())) * dofs));
  for (GO cn = coarse0; cn < coarse0 + owned_coarse; ++cn)
    for (int c = 0; c < dofs; ++c) col_ids.push_back(cn * dofs + c);
  for (GO cn : others)
    for (int c = 0; c < dofs; ++c) col_ids.push_back(cn * dofs + c);
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  const RCP<const Map> col_map = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(col_ids), 0, fine_map->getComm()));
  auto local_node = [&](GO cn) {
    if (cn >= coarse0 && cn < coarse0 + owned_coarse) return LO(cn - coarse0);
    return LO(owned_coarse + (std::lower_bound(others.begin(), others.end(), cn) - others.begin()));
  };

  auto row_ptr = Kokkos::create_mirror_view(DeviceView<size_t*>("fempd::gmg_P_rows", size_t(n_local) + 1));
  std::vector<LO> col;
  std::vector<double> val;
  col.reserve(size_t(n_local) * 4);
  val.reserve(size_t(n_local) * 4);
  row_ptr(0) = 0;
  for (GO g = node0; g < node0 + n_nodes; ++g) {
    const auto [wx, wy] = interpolation(g);
    for (int c = 0; c < dofs; ++c) {
      for (int b = 0; b < wy.count; ++b)
        for (int a = 0; a < wx.count; ++a) {
          col.push_back(local_node(wx.coarse[size_t(a)] + ncx * wy.coarse[size_t(b)]) * dofs + c);
          val.push_back(wx.weight[size_t(a)] * wy.weight[size_t(b)]);
        }
      const size_t row = size_t((g - node0) * dofs + c);
      row_ptr(row + 1) = col.size();
    }
  }
  DeviceView<size_t*> d_row_ptr("fempd::gmg_P_rows", size_t(n_local) + 1);
  DeviceView<LO*> d_col("fempd::gmg_P_cols", col.size());
  DeviceView<double*> d_val("fempd::gmg_P_vals", val.size());
  Kokkos::deep_copy(d_row_ptr, row_ptr);
  Kokkos::deep_copy(d_col, Kokkos::View<const LO*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(col.data(), col.size()));
  Kokkos::deep_copy(d_val,
                    Kokkos::View<const double*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(val.data(), val.size()));
  auto P = rcp(new Matrix(fine_map, col_map, d_row_ptr, d_col, d_val));
  P->expertStaticFillComplete(coarse_map, fine_map);
  return P;
}

// The coarsest operator, gathered to every rank and factored there.
class DenseCoarseSolve {
 public:
  explicit DenseCoarseSolve(const Matrix& A) : comm_(A.getRowMap()->getComm()) {
    const auto& mpi = dynamic_cast<const Teuchos::MpiComm<int>&>(*comm_);
    raw_ = *mpi.getRawMpiComm();
    n_ = int(A.getGlobalNumRows());
    const int local = int(A.getNodeNumRows());
    counts_.assign(size_t(comm_->getSize()), 0);
    MPI_Allgather(&local, 1, MPI_INT, counts_.data(), 1, MPI_INT, raw_);
    offsets_.assign(counts_.size() + 1, 0);
    for (size_t r = 0; r < counts_.size(); ++r) offsets_[r + 1] = offsets_[r] + counts_[r];
    // Dense rows of this rank, gathered row-major; LAPACK reads them as the transpose.
    std::vector<double> mine(size_t(local) * size_t(n_), 0.0);
    Teuchos::Array<GO> cols(A.getGlobalMaxNumRowEntries());
    Teuchos::Array<double> vals(cols.size());
    for (int lr = 0; lr < local; ++lr) {
      size_t count = 0;
      A.getGlobalRowCopy(A.getRowMap()->getGlobalElement(lr), cols(), vals(), count);
      for (size_t q = 0; q < count; ++q) mine[size_t(lr) * size_t(n_) + size_t(cols[q])] += vals[q];
    }
    std::vector<int> counts_n(counts_.size()), offsets_n(counts_.size());
    for (size_t r = 0; r < counts_.size(); ++r) {
      counts_n[r] = counts_[r] * n_;
      offsets_n[r] = offsets_[r] * n_;
    }
    lu_.assign(size_t(n_) * size_t(n_), 0.0);
    MPI_Allgatherv(mine.data(), local * n_, MPI_DOUBLE, lu_.data(), counts_n.data(), offsets_n.data(), MPI_DOUBLE,
                   raw_);
    pivots_.assign(size_t(n_), 0);
    int info = 0;
    Teuchos::LAPACK<int, double>().GETRF(n_, n_, lu_.data(), n_, pivots_.data(), &info);
    if (info != 0)
      throw Error("geometric multigrid: the coarsest level (" + std::to_string(n_) +
                  " dofs) is singular; try solver.preconditioner: MueLu");
  }
  // x = A^-1 b on this rank's rows (row-major factors of A = LAPACK's of A^T: solve with 'T').
  void solve(const MV& b, MV& x) const {
    const size_t nv = b.getNumVectors();
    std::vector<double> full(static_cast<size_t>(n_));
    const int rank = comm_->getRank();
    for (size_t v = 0; v < nv; ++v) {
      auto bv = b.getVector(v)->getLocalViewHost(Tpetra::Access::ReadOnly);
      std::vector<double> mine(static_cast<size_t>(counts_[size_t(rank)]));
      for (size_t i = 0; i < mine.size(); ++i) mine[i] = bv(i, 0);
      MPI_Allgatherv(mine.data(), int(mine.size()), MPI_DOUBLE, full.data(), counts_.data(), offsets_.data(),
                     MPI_DOUBLE, raw_);
      int info = 0;
      Teuchos::LAPACK<int, double>().GETRS('T', n_, 1, lu_.data(), n_, pivots_.data(), full.data(), n_, &info);
      auto xv = x.getVectorNonConst(v)->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < mine.size(); ++i) xv(i, 0) = full[size_t(offsets_[size_t(rank)]) + i];
    }
  }

 private:
  RCP<const Teuchos::Comm<int>> comm_;
  MPI_Comm raw_ = MPI_COMM_NULL;
  int n_ = 0;
  std::vector<int> counts_, offsets_, pivots_;
  std::vector<double> lu_;  // row-major A, factored as A^T
};

class GeometricMultigrid : public Operator {
 public:
  GeometricMultigrid(const RCP<const Matrix>& A, const GridDesc& grid, const MultigridOptions& o)
      : pre_(o.pre), post_(o.post) {
    const int dofs = grid.dim;
    const std::vector<GridLevel> grids = grid_hierarchy(grid.nx, grid.ny, std::max<GO>(1, o.max_coarse_dofs / dofs));
    if (GO(grids.back().num_nodes()) * dofs > kMaxMultigridCoarseDofs)
      throw Error("geometric multigrid: the grid does not coarsen below " +
                  std::to_string(grids.back().num_nodes() * dofs) + " dofs; use solver.preconditioner: MueLu");
    levels_.resize(grids.size());
    levels_[0].A = A;
    for (size_t l = 0; l + 1 < grids.size(); ++l) {
      Level& L = levels_[l];
      L.P = prolongation(grids[l], grids[l + 1], dofs, L.A->getRowMap());
      // P^T A P with R given as P transposed (the product from an explicit R
      // crashed inside Tpetra 13.2 on more than one rank); the restriction is then
      // applied as P^T, so no R is stored.
      auto Ac = rcp(new Matrix(L.P->getDomainMap(), 0));
      Tpetra::TripleMatrixMultiply::MultiplyRAP(*L.P, true, *L.A, false, *L.P, false, *Ac);
      levels_[l + 1].A = Ac;
      try {
        L.smoother = Ifpack2::Factory::create<RowMatrix>(o.smoother, L.A);
      } catch (const std::exception&) {
        throw Error("scene key 'solver.multigrid.smoother: type': Ifpack2 has no preconditioner '" +
                    brief(o.smoother) + "'");
      }
      L.smoother->setParameters(o.smoother_params);
      L.smoother->initialize();
      L.smoother->compute();
    }
    coarse_ = std::make_unique<DenseCoarseSolve>(*levels_.back().A);
  }

  RCP<const Map> getDomainMap() const override { return levels_[0].A->getDomainMap(); }
  RCP<const Map> getRangeMap() const override { return levels_[0].A->getRangeMap(); }

  // Y = alpha M X + beta Y, M one V-cycle from a zero guess.
  void apply(const MV& X, MV& Y, Teuchos::ETransp mode = Teuchos::NO_TRANS, Scalar alpha = 1.0,
             Scalar beta = 0.0) const override {
    if (mode != Teuchos::NO_TRANS) throw Error("geometric multigrid: only the non-transposed cycle is available");
    const size_t nv = X.getNumVectors();
    allocate(nv);
    if (alpha == 1.0 && beta == 0.0) {
      cycle(0, X, Y);
      return;
    }
    MV Z(Y.getMap(), nv, false);
    cycle(0, X, Z);
    Y.update(alpha, Z, beta);
  }

 private:
  struct Level {
    RCP<const Matrix> A;
    RCP<Matrix> P;  // from the next coarser level (P^T restricts to it)
    RCP<Smoother> smoother;
    mutable RCP<MV> b, x, r, e;  // right-hand side and solution (levels > 0), residual, correction
  };
  std::vector<Level> levels_;
  std::unique_ptr<DenseCoarseSolve> coarse_;
  bool pre_ = true, post_ = true;
  mutable size_t num_vectors_ = 0;

  void allocate(size_t nv) const {
    if (nv == num_vectors_) return;
    for (size_t l = 0; l < levels_.size(); ++l) {
      const Level& L = levels_[l];
      const auto map = L.A->getRowMap();
      L.r = rcp(new MV(map, nv));
      L.e = rcp(new MV(map, nv));
      if (l > 0) {
        L.b = rcp(new MV(map, nv));
        L.x = rcp(new MV(map, nv));
      }
    }
    num_vectors_ = nv;
  }

  // x = one V-cycle for A_l x = b from x = 0: smooth, correct from the coarser
  // level, smooth the residual again (either smoothing can be left out: `smoother:
  // pre or post`, measured slower on the coupled plate, docs/benchmarks.md).
  void cycle(size_t l, const MV& b, MV& x) const {
    if (l + 1 == levels_.size()) {
      coarse_->solve(b, x);
      return;
    }
    const Level& L = levels_[l];
    const Level& C = levels_[l + 1];
    if (pre_) {
      L.smoother->apply(b, x);
      L.A->apply(x, *L.r);
      L.r->update(1.0, b, -1.0);
      L.P->apply(*L.r, *C.b, Teuchos::TRANS);
    } else {
      L.P->apply(b, *C.b, Teuchos::TRANS);  // x = 0: the residual is b
    }
    cycle(l + 1, *C.b, *C.x);
    L.P->apply(*C.x, x, Teuchos::NO_TRANS, 1.0, pre_ ? 1.0 : 0.0);
    if (!post_) return;
    L.A->apply(x, *L.r);
    L.r->update(1.0, b, -1.0);
    L.smoother->apply(*L.r, *L.e);
    x.update(1.0, *L.e, 1.0);
  }
};

}  // namespace

RCP<Operator> make_geometric_multigrid(const RCP<const Matrix>& A, const GridDesc& grid, const YAML::Node& params) {
  return rcp(new GeometricMultigrid(A, grid, read_options(params)));
}

}  // namespace fempd::tpetra
