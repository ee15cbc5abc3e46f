#include "model/bond_window.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/lps_rows.hpp"

namespace fempd {

namespace {

// The part of [lo, hi) that [a, b) covers, as (first, count) in nodes.
struct Span {
  GO first = 0, count = 0;
};
Span overlap(GO lo, GO hi, GO a, GO b) {
  const GO f = std::max(lo, a), l = std::min(hi, b);
  return l > f ? Span{f, l - f} : Span{};
}

}  // namespace

pd::BondWindow gather_bond_window(const Model& model, const pd::NeighborList& list,
                                  const DeviceView<pd::StencilEntry*>& stencil, MPI_Comm comm) {
  const NodeRange r = lps_partner_range(model.grid, model.m, model.owned.first, model.owned.count);
  const pd::BondWindow window = pd::make_bond_window(r.lo, r.hi, int(stencil.extent(0)));
  // Before the exchange: each owner's part then carries its cut bonds to the others.
  pd::cut_bonds_in_window(window, model.grid, stencil, double(pd::stencil_radius(model.m)) * model.grid.dx,
                          model.zones.cutouts);
  refresh_bond_window(model, list, window, comm);
  return window;
}

void refresh_bond_window(const Model& model, const pd::NeighborList& list, const pd::BondWindow& window,
                         MPI_Comm comm) {
  const GO n0 = model.owned.first, n1 = n0 + model.owned.count;
  pd::copy_owned_bonds(list, n0, window);
  // Every rank's window follows from the block partition, so each rank knows what
  // to send where: its owned nodes inside each other rank's window.
  const int size = mpi_size(comm), me = mpi_rank(comm), w = window.width;
  // MPI counts and displacements are ints: every window must fit one (2^31 factors,
  // 16 GB, far past what the resource estimate lets a rank allocate). Decided on the
  // largest window, so that every rank throws alike.
  const double largest = max_over_ranks(double(window.factor.extent(0)), comm);
  if (largest > double(std::numeric_limits<int>::max()))
    throw Error("a bond-state window of " + std::to_string((long long)largest) +
                " factors exceeds what one MPI message counts: run on more ranks");
  std::vector<int> send_count(size_t(size), 0), send_disp(size_t(size), 0), recv_count(size_t(size), 0),
      recv_disp(size_t(size), 0);
  for (int q = 0; q < size; ++q) {
    if (q == me) continue;
    const BlockRange theirs = block_partition(model.num_nodes(), q, size);
    const NodeRange their_window = lps_partner_range(model.grid, model.m, theirs.first, theirs.count);
    const Span out = overlap(their_window.lo, their_window.hi, n0, n1);
    const Span in = overlap(window.lo, window.hi, theirs.first, theirs.first + theirs.count);
    send_count[size_t(q)] = int(out.count * w), send_disp[size_t(q)] = int((out.first - n0) * w);
    recv_count[size_t(q)] = int(in.count * w), recv_disp[size_t(q)] = int((in.first - window.lo) * w);
  }
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), window.factor);
  // The owned part apart: MPI takes no send buffer that overlaps the receive one.
  const size_t own_first = size_t(n0 - window.lo) * size_t(w), own_size = size_t(n1 - n0) * size_t(w);
  std::vector<double> owned(host.data() + own_first, host.data() + own_first + own_size);
  MPI_Alltoallv(owned.data(), send_count.data(), send_disp.data(), MPI_DOUBLE, host.data(), recv_count.data(),
                recv_disp.data(), MPI_DOUBLE, comm);
  Kokkos::deep_copy(window.factor, host);
}

}  // namespace fempd
