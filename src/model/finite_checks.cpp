#include "model/finite_checks.hpp"

#include <limits>

#include "core/error.hpp"

namespace fempd {

namespace {

constexpr long long kNone = std::numeric_limits<long long>::max();

std::string node_place(const Model& model, long long node) {
  std::string s = "node " + std::to_string(node) + " (x = " + std::to_string(model.grid.x(node));
  if (model.dim() == 2) s += ", y = " + std::to_string(model.grid.y(node));
  return s + ")";
}

// The smallest global dof flagged on any rank (kNone if none), with a payload.
struct FirstBad {
  long long dof = kNone;
  long long payload = -1;
};

FirstBad first_over_ranks(long long local_dof, long long payload, const Model& model, MPI_Comm comm) {
  const long long mine = local_dof == kNone ? kNone : model.owned.first * model.dim() + local_dof;
  long long smallest = 0;
  MPI_Allreduce(&mine, &smallest, 1, MPI_LONG_LONG, MPI_MIN, comm);
  long long mine_payload = mine == smallest && mine != kNone ? payload : -1, chosen = -1;
  MPI_Allreduce(&mine_payload, &chosen, 1, MPI_LONG_LONG, MPI_MAX, comm);
  return {smallest, chosen};
}

}  // namespace

void require_finite(const DeviceView<const double*>& v, const std::string& what, const Model& model,
                    MPI_Comm comm) {
  long long first = kNone;
  Kokkos::parallel_reduce(
      "fempd::check_finite", RangePolicy(0, GO(v.extent(0))),
      KOKKOS_LAMBDA(const GO d, long long& bad) {
        if (!Kokkos::Experimental::isfinite(v(d)) && d < bad) bad = d;
      },
      Kokkos::Min<long long>(first));
  const FirstBad bad = first_over_ranks(first, 0, model, comm);
  if (bad.dof == kNone) return;
  throw Error("the " + what + " is not finite (NaN or Inf) at " + node_place(model, bad.dof / model.dim()) +
              ", component " + std::to_string(bad.dof % model.dim()) +
              ": check the scene's magnitudes and constraints");
}

void require_finite_matrix(const LocalCsr& csr, const CoupledRows& rows, const Model& model, MPI_Comm comm) {
  const auto row_ptr = csr.row_ptr;
  const auto val = csr.val;
  const GO n_rows = GO(row_ptr.extent(0)) - 1;
  long long first = kNone;
  Kokkos::parallel_reduce(
      "fempd::check_finite_matrix", RangePolicy(0, n_rows),
      KOKKOS_LAMBDA(const GO r, long long& bad) {
        if (r >= bad) return;
        for (size_t q = row_ptr(r); q < row_ptr(r + 1); ++q)
          if (!Kokkos::Experimental::isfinite(val(q))) {
            bad = r;
            return;
          }
      },
      Kokkos::Min<long long>(first));
  // The global dof column of that row's first bad entry, for the message.
  long long column = -1;
  if (first != kNone) {
    auto h_ptr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), row_ptr);
    auto h_val = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), val);
    auto h_col = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), csr.col);
    auto h_ghosts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows.columns.ghosts);
    const int dim = model.dim();
    for (size_t q = h_ptr(first); q < h_ptr(first + 1); ++q)
      if (!std::isfinite(h_val(q))) {
        const LO lc = h_col(q) / dim, n_owned = LO(rows.columns.n_owned);
        const GO node = lc < n_owned ? rows.columns.n0 + lc : h_ghosts(lc - n_owned);
        column = node * dim + h_col(q) % dim;
        break;
      }
  }
  const FirstBad bad = first_over_ranks(first, column, model, comm);
  if (bad.dof == kNone) return;
  const int dim = model.dim();
  throw Error("the stiffness matrix is not finite (NaN or Inf) in the row of " +
              node_place(model, bad.dof / dim) + ", component " + std::to_string(bad.dof % dim) +
              ", at its column for " + node_place(model, bad.payload / dim) + ", component " +
              std::to_string(bad.payload % dim) +
              ": check the material's magnitudes (E, micromodulus, thickness, spacing)");
}

}  // namespace fempd
