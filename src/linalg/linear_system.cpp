#include "linalg/linear_system.hpp"

#include <MatrixMarket_Tpetra.hpp>
#include <Teuchos_DefaultMpiComm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "kokkos_kernels/rigid_body_modes.hpp"
#include "linalg/tied_operator.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd {

namespace {

double global_max_abs(const DeviceView<double*>& v, MPI_Comm comm) {
  double mx = 0;
  Kokkos::parallel_reduce(
      "fempd::solve::max_abs", RangePolicy(0, GO(v.extent(0))),
      KOKKOS_LAMBDA(const GO k, double& m) {
        const double a = Kokkos::Experimental::fabs(v(k));
        if (a > m) m = a;
      },
      Kokkos::Max<double>(mx));
  double out = 0;
  MPI_Allreduce(&mx, &out, 1, MPI_DOUBLE, MPI_MAX, comm);
  return out;
}

// 2^-e with 2^(e-1) <= v < 2^e: multiplying by it is exact and brings v into [0.5, 1).
double power_of_two_near_inverse(double v) {
  int e = 0;
  std::frexp(v, &e);
  return std::ldexp(1.0, -std::clamp(e, -1000, 1000));  // the inverse stays finite
}

void scale_values(const DeviceView<double*>& v, double factor) {
  if (factor == 1.0) return;
  Kokkos::parallel_for(
      "fempd::solve::scale", RangePolicy(0, GO(v.extent(0))), KOKKOS_LAMBDA(const GO k) { v(k) *= factor; });
}

// Constrained rows of K become d_i e_i (d_i = K_ii, or 1 where the row has no
// diagonal stiffness) in place, with b_i = d_i u_i and the guess x_i = u_i there;
// only those rows' values are saved and put back when this goes out of scope, so
// one copy of the matrix values exists at any time and K stays whole for the
// reactions however the solve ends.
class DirichletRows {
 public:
  DeviceView<double*> rhs, guess;

  DirichletRows(const LocalCsr& csr, const DeviceView<const std::uint8_t*>& fixed,
                const DeviceView<const double*>& fixed_value, const DeviceView<const double*>& loads)
      : row_ptr_(csr.row_ptr), fixed_(fixed), vals_(csr.val), n_rows_(LO(csr.row_ptr.extent(0) - 1)) {
    const auto row_ptr = row_ptr_;
    const auto col = csr.col;
    const auto vals = vals_;
    const LO n_rows = n_rows_;
    saved_ptr_ = DeviceView<size_t*>("fempd::bc_saved_ptr", n_rows + 1);
    auto saved_ptr = saved_ptr_;
    Kokkos::parallel_scan(
        "fempd::bc::saved_offsets", RangePolicy(0, n_rows),
        KOKKOS_LAMBDA(const LO r, size_t& partial, const bool final) {
          partial += fixed(r) ? row_ptr(r + 1) - row_ptr(r) : 0;
          if (final) saved_ptr(r + 1) = partial;
        });
    size_t n_saved = 0;
    Kokkos::deep_copy(n_saved, Kokkos::subview(saved_ptr, n_rows));
    saved_ = DeviceView<double*>("fempd::bc_saved_rows", n_saved);
    rhs = DeviceView<double*>("fempd::bc_rhs", n_rows);
    guess = DeviceView<double*>("fempd::bc_guess", n_rows);
    auto saved = saved_;
    auto b = rhs;
    auto x0 = guess;
    Kokkos::parallel_for(
        "fempd::bc::constrain_rows", RangePolicy(0, n_rows), KOKKOS_LAMBDA(const LO r) {
          if (!fixed(r)) {
            b(r) = loads(r);
            return;
          }
          double d = 0.0;
          for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q) {
            saved(saved_ptr(r) + q - row_ptr(r)) = vals(q);
            if (col(q) == r) d = vals(q);
          }
          if (!(d > 0.0)) d = 1.0;
          for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q) vals(q) = col(q) == r ? d : 0.0;
          b(r) = d * fixed_value(r);
          x0(r) = fixed_value(r);
        });
  }
  ~DirichletRows() {
    auto rp = row_ptr_;
    auto sp = saved_ptr_;
    auto fx = fixed_;
    auto v = vals_;
    auto sv = saved_;
    Kokkos::parallel_for(
        "fempd::bc::restore_rows", RangePolicy(0, n_rows_), KOKKOS_LAMBDA(const LO r) {
          if (!fx(r)) return;
          for (size_t q = rp(r); q < rp(r + 1); ++q) v(q) = sv(sp(r) + q - rp(r));
        });
  }
  DirichletRows(const DirichletRows&) = delete;
  DirichletRows& operator=(const DirichletRows&) = delete;

 private:
  DeviceView<size_t*> row_ptr_, saved_ptr_;
  DeviceView<const std::uint8_t*> fixed_;
  DeviceView<double*> vals_, saved_;
  LO n_rows_;
};

// Judges x by its true residual r = b - A x, whatever the solver claimed (A: the
// constrained, equilibrated matrix whose values `csr` holds). The relative residual
// |r| / |b| decides; where round-off keeps it above spec.residual_check, a normwise
// backward error |r|_inf / (|A|_inf |x|_inf + |b|_inf) at round-off level does. A
// system whose round-off floor eps |A| |x| / |b| is beyond kRoundOffLimit is not
// solved whatever the residual.
void assess_solution(const tpetra::Matrix& A, const tpetra::MV& X, const tpetra::MV& B, const LocalCsr& csr,
                     const SolverSpec& spec, MPI_Comm comm, SolveReport& report) {
  tpetra::Vector R(A.getRowMap(), false);
  A.apply(X, R);
  R.update(1.0, B, -1.0);
  const double rnorm = R.norm2(), bnorm = B.getVector(0)->norm2();
  report.relative_residual = bnorm > 0 ? rnorm / bnorm : rnorm;
  const auto row_ptr = csr.row_ptr;
  const auto vals = csr.val;
  double a_norm = 0;  // max row sum of the constrained matrix
  Kokkos::parallel_reduce(
      "fempd::bc::norm_inf", RangePolicy(0, LO(row_ptr.extent(0) - 1)),
      KOKKOS_LAMBDA(const LO r, double& mx) {
        double s = 0;
        for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q) s += Kokkos::Experimental::fabs(vals(q));
        if (s > mx) mx = s;
      },
      Kokkos::Max<double>(a_norm));
  double a_norm_global = 0;
  MPI_Allreduce(&a_norm, &a_norm_global, 1, MPI_DOUBLE, MPI_MAX, comm);
  const double ax = a_norm_global * X.getVector(0)->normInf(), b_inf = B.getVector(0)->normInf();
  const double scale = ax + b_inf;
  report.round_off_floor = b_inf > 0 ? std::numeric_limits<double>::epsilon() * ax / b_inf : 0.0;
  report.backward_error = scale > 0 ? R.normInf() / scale : R.normInf();
  const bool finite = std::isfinite(report.relative_residual) && std::isfinite(report.backward_error);
  const bool by_residual = report.relative_residual <= spec.residual_check;
  report.converged = finite && report.round_off_floor <= kRoundOffLimit &&
                     (by_residual || report.backward_error <= kBackwardStable);
  report.at_round_off = report.converged && !by_residual;
}

}  // namespace

using namespace tpetra;
using Teuchos::RCP;
using Teuchos::rcp;

struct LinearSystem::Impl {
  MPI_Comm comm;
  int dim;
  CoupledRows rows;  // shares its Views with the matrix (no copy of the values)
  RCP<const Map> row_map, col_map;
  RCP<Matrix> K;
  mutable RCP<Operator> preconditioner;  // the last iterative solve's (SolveOptions)
  std::unique_ptr<TiedOperator> tied;     // tie_nodes: the system on the masters
  TieCounts tie_counts;                   // of the last tie_nodes

  // Owned-dof vector -> Tpetra vector on the row map.
  RCP<Vector> wrap(const DeviceView<const double*>& x) const { return wrap_vector(row_map, x); }
  // Rigid-body modes on the row map: translations (and the in-plane rotation about
  // the domain centre, scaled by the domain size) - MueLu's near-null space.
  RCP<MV> near_null_space() const {
    const GridDesc g = rows.grid;
    const int nmodes = rigid_body_mode_count(dim);
    auto modes = rcp(new MV(row_map, nmodes));
    auto view = modes->getLocalViewDevice(Tpetra::Access::OverwriteAll);
    const GO n0 = rows.columns.n0;
    const int d = dim;
    Kokkos::parallel_for(
        "fempd::rigid_body_modes", RangePolicy(0, rows.columns.n_owned), KOKKOS_LAMBDA(const GO n) {
          for (int c = 0; c < d; ++c)
            for (int k = 0; k < nmodes; ++k) view(n * d + c, k) = rigid_body_mode(g, n0 + n, c, k);
        });
    return modes;
  }
  // The same modes on the masters of tied nodes (T reproduces linear fields, so
  // these are the modes of K_r).
  RCP<MV> near_null_space_at_masters() const {
    const RCP<const Map> map = tied->master_map();
    const int nmodes = rigid_body_mode_count(dim);
    auto modes = rcp(new MV(map, nmodes));
    auto view = modes->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO r = 0; r < LO(map->getNodeNumElements()); ++r) {
      const GO gid = map->getGlobalElement(r);
      for (int k = 0; k < nmodes; ++k) view(r, k) = rigid_body_mode(rows.grid, gid / dim, int(gid % dim), k);
    }
    return modes;
  }
};

LinearSystem::LinearSystem(MPI_Comm comm, int dim, long long num_nodes, const CoupledRows& rows)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.comm = comm;
  I.dim = dim;
  I.rows = rows;
  const DofMaps maps = make_dof_maps(comm, dim, num_nodes, rows.columns);
  I.row_map = maps.rows;
  I.col_map = maps.columns;

  I.K = rcp(new Matrix(I.row_map, I.col_map, rows.csr.row_ptr, rows.csr.col, rows.csr.val));
  I.K->expertStaticFillComplete(I.row_map, I.row_map);
}

LinearSystem::~LinearSystem() = default;

long long LinearSystem::global_nnz() const { return (long long)impl_->K->getGlobalNumEntries(); }

void LinearSystem::apply(const DeviceView<const double*>& x, const DeviceView<double*>& y) const {
  auto X = impl_->wrap(x);
  Vector Y(impl_->row_map, false);
  impl_->K->apply(*X, Y);
  unwrap_vector(Y, y);
}

DeviceView<double*> LinearSystem::to_columns(const DeviceView<const double*>& x) const {
  const Impl& I = *impl_;
  DeviceView<double*> out("fempd::columns_vector", I.col_map->getNodeNumElements());
  import_vector(*I.wrap(x), I.col_map, I.K->getGraph()->getImporter(), out);
  return out;
}

namespace tpetra {

RCP<Vector> wrap_vector(const RCP<const Map>& map, const DeviceView<const double*>& x) {
  auto v = rcp(new Vector(map, false));
  auto view = v->getLocalViewDevice(Tpetra::Access::OverwriteAll);
  Kokkos::deep_copy(Kokkos::subview(view, Kokkos::ALL(), 0), x);
  return v;
}

void unwrap_vector(const MV& v, const DeviceView<double*>& x) {
  auto view = v.getLocalViewDevice(Tpetra::Access::ReadOnly);
  Kokkos::deep_copy(x, Kokkos::subview(view, Kokkos::ALL(), 0));
}

DofMaps make_dof_maps(MPI_Comm comm, int dim, long long num_nodes, const ColumnLayout& cols) {
  auto tcomm = rcp(new Teuchos::MpiComm<int>(comm));
  DofMaps maps;
  maps.rows = rcp(new Map(GO(num_nodes) * dim, size_t(cols.n_owned * dim), 0, tcomm));
  auto ghosts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cols.ghosts);
  std::vector<GO> ids;
  ids.reserve(size_t(cols.num_columns()) * dim);
  for (GO n = 0; n < cols.n_owned; ++n)
    for (int c = 0; c < dim; ++c) ids.push_back((cols.n0 + n) * dim + c);
  for (size_t k = 0; k < ghosts.extent(0); ++k)
    for (int c = 0; c < dim; ++c) ids.push_back(ghosts(k) * dim + c);
  const Tpetra::global_size_t invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  maps.columns = rcp(new Map(invalid, Teuchos::ArrayView<const GO>(ids), 0, tcomm));
  return maps;
}

void import_vector(const Vector& x, const RCP<const Map>& target,
                   const RCP<const Tpetra::Import<LO, GO>>& importer, const DeviceView<double*>& out) {
  Vector xc(target, false);
  if (importer.is_null()) xc.doImport(x, Tpetra::Import<LO, GO>(x.getMap(), target), Tpetra::INSERT);
  else xc.doImport(x, *importer, Tpetra::INSERT);
  auto view = xc.getLocalViewDevice(Tpetra::Access::ReadOnly);
  Kokkos::deep_copy(out, Kokkos::subview(view, Kokkos::ALL(), 0));
}

}  // namespace tpetra

struct ColumnImporter::Impl {
  DofMaps maps;
  RCP<const Tpetra::Import<LO, GO>> importer;
};

ColumnImporter::ColumnImporter(MPI_Comm comm, int dim, long long num_nodes, const ColumnLayout& layout)
    : impl_(std::make_unique<Impl>()) {
  impl_->maps = make_dof_maps(comm, dim, num_nodes, layout);
  impl_->importer = rcp(new Tpetra::Import<LO, GO>(impl_->maps.rows, impl_->maps.columns));
}

ColumnImporter::~ColumnImporter() = default;

DeviceView<double*> ColumnImporter::to_columns(const DeviceView<const double*>& x) const {
  Vector X(impl_->maps.rows, false);
  {
    auto view = X.getLocalViewDevice(Tpetra::Access::OverwriteAll);
    Kokkos::deep_copy(Kokkos::subview(view, Kokkos::ALL(), 0), x);
  }
  DeviceView<double*> out("fempd::columns_vector", impl_->maps.columns->getNodeNumElements());
  import_vector(X, impl_->maps.columns, impl_->importer, out);
  return out;
}

void LinearSystem::write_system(const std::string& dir, const DeviceView<const std::uint8_t*>& fixed,
                                const DeviceView<const double*>& fixed_value,
                                const DeviceView<const double*>& loads,
                                const DeviceView<const double*>& u) const {
  const Impl& I = *impl_;
  if (I.tied)
    throw Error("scene key 'output.matrix': the system of a scene with regions.fem_coarsening is solved on the "
                "coarse elements' corners; writing it is not supported yet");
  DirichletRows constrained(I.rows.csr, fixed, fixed_value, loads);
  using Writer = Tpetra::MatrixMarket::Writer<Matrix>;
  const std::string what = "the system fempd solves: K with Dirichlet rows replaced by K_ii e_i (docs/scenes.md)";
  try {
    Writer::writeSparseFile(dir + "/matrix.mtx", I.K, "fempd", what, false);
    Writer::writeDenseFile(dir + "/rhs.mtx", *I.wrap(constrained.rhs), "fempd", "right-hand side: loads, K_ii u_i at constrained dofs");
    Writer::writeDenseFile(dir + "/solution.mtx", *I.wrap(u), "fempd", "fempd's solution u");
    Writer::writeDenseFile(dir + "/near_null_space.mtx", *I.near_null_space(), "fempd",
                           "rigid-body modes (translations, in-plane rotation), as given to MueLu");
  } catch (const std::exception& e) {
    throw Error("cannot write the MatrixMarket files in '" + brief(dir) + "': " + brief(e.what(), 200));
  }
}

namespace {

// K u = f on the rows of A (K, or K_r of tied nodes), every vector on A's row map:
// Dirichlet rows, equilibration, the solve and its true-residual assessment.
struct SolveInputs {
  RCP<const Matrix> A;
  LocalCsr csr;  // A's values, modified in place during the solve and restored
  DeviceView<const std::uint8_t*> fixed;
  DeviceView<const double*> fixed_value, loads;
  std::function<RCP<MV>()> near_null_space;
  GridDesc grid;
};

SolveReport solve_rows(const SolveInputs& in, const SolverSpec& spec, const DeviceView<double*>& u,
                       const SolveOptions& options, RCP<Operator>& preconditioner, MPI_Comm comm) {
  const LocalCsr& csr = in.csr;
  const LO n_rows = LO(csr.row_ptr.extent(0) - 1);
  const auto fixed = in.fixed;
  DirichletRows constrained(csr, in.fixed, in.fixed_value, in.loads);
  const auto vals = csr.val;
  DeviceView<double*> b = constrained.rhs, x0 = constrained.guess;
  if (options.warm_start) {
    const auto uu = u;
    Kokkos::parallel_for(
        "fempd::solve::warm_start", RangePolicy(0, n_rows), KOKKOS_LAMBDA(const LO r) {
          if (!fixed(r)) x0(r) = uu(r);
        });
  }

  // Equilibration by powers of two: K by 2^-k and the right-hand side by 2^-l, so
  // that both are of order one. Exact in binary floating point (every result is the
  // unscaled one times a power of two), so the solution is bitwise the same; but
  // norms no longer underflow or overflow (loads of 1e-162 had given u = 0 after
  // "0 iterations"; loads of 1e154 gave NaN inside Belos).
  const double k_max = global_max_abs(vals, comm), b_max = global_max_abs(b, comm);
  SolveReport report;
  if (b_max == 0.0) {
    // No load and no prescribed displacement: u = 0 exactly, nothing to iterate.
    Kokkos::deep_copy(u, 0.0);
    report.method = spec.kind == SolverSpec::Kind::Direct ? "Amesos2 " + spec.direct : spec.method;
    report.converged = true;
    report.solver_status = "zero right-hand side: u = 0";
    return report;
  }
  const double k_scale = power_of_two_near_inverse(k_max), b_scale = power_of_two_near_inverse(b_max);
  scale_values(vals, k_scale);
  scale_values(b, b_scale);
  scale_values(x0, b_scale / k_scale);
  struct UnscaleMatrix {  // runs before the rows are restored (declared after `constrained`)
    DeviceView<double*> vals;
    double factor;
    ~UnscaleMatrix() { scale_values(vals, factor); }
  } unscale{vals, 1.0 / k_scale};

  RCP<MV> X = wrap_vector(in.A->getRowMap(), x0);
  RCP<const MV> B = wrap_vector(in.A->getRowMap(), b);
  if (spec.kind == SolverSpec::Kind::Direct) solve_direct(in.A, X, B, spec, report);
  else {
    if (!options.reuse_preconditioner) preconditioner = Teuchos::null;
    solve_iterative(in.A, X, B, in.near_null_space, in.grid, spec, report, &preconditioner);
    if (!options.keep_preconditioner) preconditioner = Teuchos::null;
  }

  assess_solution(*in.A, *X, *B, csr, spec, comm, report);
  unwrap_vector(*X, u);
  scale_values(u, k_scale / b_scale);
  return report;
}

}  // namespace

SolveReport LinearSystem::solve(const SolverSpec& spec, const DeviceView<const std::uint8_t*>& fixed,
                                const DeviceView<const double*>& fixed_value,
                                const DeviceView<const double*>& loads,
                                const DeviceView<double*>& u, const SolveOptions& options) const {
  const Impl& I = *impl_;
  // The rigid-body modes only for a new MueLu (not for a reused preconditioner or
  // another kind): a 1e6-dof plate's three modes are 24 MB of fresh memory.
  if (!I.tied) {
    const SolveInputs in{I.K, I.rows.csr, fixed, fixed_value, loads, [&I] { return I.near_null_space(); }, I.rows.grid};
    return solve_rows(in, spec, u, options, I.preconditioner, I.comm);
  }
  // Tied nodes: solve for the masters on K_r, then u = T u_r.
  if (spec.kind == SolverSpec::Kind::Iterative && spec.preconditioner == "geometric")
    throw Error("scene key 'solver.preconditioner': the geometric multigrid coarsens the fine grid, which "
                "regions.fem_coarsening has tied; use MueLu");
  TiedOperator& tied = *I.tied;
  tied.refresh();  // K's values may have changed since the last solve (a refill)
  const DeviceView<double*> u_r = tied.at_masters<double>(u);
  const SolveInputs in{tied.reduced(), tied.reduced_csr(), tied.at_masters<std::uint8_t>(fixed),
                       tied.at_masters<double>(fixed_value), tied.at_masters<double>(loads),
                       [&I] { return I.near_null_space_at_masters(); }, I.rows.grid};
  SolveReport report = solve_rows(in, spec, u_r, options, I.preconditioner, I.comm);
  tied.expand(*wrap_vector(tied.master_map(), u_r), u);
  return report;
}

void LinearSystem::tie_nodes(const NodeTies& ties) {
  Impl& I = *impl_;
  I.preconditioner = Teuchos::null;
  I.tied.reset();
  I.tie_counts = ties.counts;
  if (ties.empty()) return;
  I.tied = std::make_unique<TiedOperator>(ties, I.K, I.rows.csr, I.row_map, I.dim, I.rows.columns.n0);
}

TieCounts LinearSystem::tie_counts() const { return impl_->tie_counts; }

long long LinearSystem::solved_dofs() const {
  return impl_->tied ? (long long)impl_->tied->master_map()->getGlobalNumElements()
                     : (long long)impl_->row_map->getGlobalNumElements();
}

long long LinearSystem::solved_nnz() const { return impl_->tied ? impl_->tied->global_nnz() : global_nnz(); }

void LinearSystem::gather_tied_forces(const DeviceView<double*>& f) const {
  if (impl_->tied) impl_->tied->gather(f);
}

}  // namespace fempd
