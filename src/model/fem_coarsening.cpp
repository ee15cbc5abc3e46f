#include "model/fem_coarsening.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

// The k x k blocks of cells: block (I, J) spans nodes [I k, I k + k] x [J k, J k + k].
// Blocks that would stick out of the grid are not in the lattice (never coarse).
struct BlockLattice {
  GO k = 1, ni = 0, nj = 0;
  std::vector<std::uint8_t> veto;  // per block: 1 if it must stay fine

  BlockLattice(const GridDesc& g, GO k_) : k(k_), ni((g.nx - 1) / k_), nj((g.ny - 1) / k_), veto(size_t(ni * nj), 0) {}
  bool coarse(GO I, GO J) const { return I >= 0 && I < ni && J >= 0 && J < nj && !veto[size_t(I + ni * J)]; }
  // Vetoes every block whose closure meets the node window [i0, i1] x [j0, j1].
  void veto_window(GO i0, GO i1, GO j0, GO j1) {
    auto first = [&](GO lo) { return std::max<GO>(0, lo <= k ? 0 : (lo - 1) / k); };
    const GO I0 = first(i0), I1 = std::min(ni - 1, i1 / k), J0 = first(j0), J1 = std::min(nj - 1, j1 / k);
    for (GO J = J0; J <= J1; ++J)
      for (GO I = I0; I <= I1; ++I)
        if (I * k <= i1 && I * k + k >= i0 && J * k <= j1 && J * k + k >= j0) veto[size_t(I + ni * J)] = 1;
  }
};

}  // namespace

NodeTies tie_coarse_cells(const Model& model, const DeviceView<const std::uint8_t*>& fixed,
                          const DeviceView<const double*>& loads, int k, MPI_Comm comm) {
  const GridDesc& g = model.grid;
  if (g.dim != 2) throw Error("scene key 'regions.fem_coarsening': coarse finite elements are 2D only so far");
  NodeTies ties;
  ties.k = k;
  const GO n_owned = model.owned.count, n0 = model.owned.first;
  const int dim = g.dim;
  BlockLattice lattice(g, k);
  const auto is_pd = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.owned_is_pd);
  const auto fx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fixed);
  const auto ld = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), loads);
  const Cutouts& cut = model.zones.cutouts;
  const bool has_cutouts = cut.count() > 0;
  const GO reach = GO(std::ceil(coarsening_margin(model) / g.dx - kOnGridTolerance));
  for (GO n = 0; n < n_owned; ++n) {
    const GO gid = n0 + n, i = g.ix(gid), j = g.iy(gid);
    const bool corner = i % k == 0 && j % k == 0;
    bool constrained = false;
    for (int c = 0; c < dim; ++c) constrained = constrained || fx(n * dim + c) || ld(n * dim + c) != 0.0;
    if (is_pd(n)) lattice.veto_window(i - reach, i + reach, j - reach, j + reach);
    else if ((has_cutouts && cut.node_removed(g, gid)) || (constrained && !corner)) lattice.veto_window(i, i, j, j);
    if (has_cutouts && i + 1 < g.nx && j + 1 < g.ny && cut.cell_cut(g, i, j) && i / k < lattice.ni && j / k < lattice.nj)
      lattice.veto[size_t(i / k + lattice.ni * (j / k))] = 1;
  }
  if (!lattice.veto.empty())
    MPI_Allreduce(MPI_IN_PLACE, lattice.veto.data(), int(lattice.veto.size()), MPI_UNSIGNED_CHAR, MPI_MAX, comm);
  ties.coarse_cells = (long long)std::count(lattice.veto.begin(), lattice.veto.end(), std::uint8_t(0));

  ties.ptr.assign(size_t(n_owned) + 1, 0);
  long long tied = 0;
  const double inv_k = 1.0 / double(k);
  for (GO n = 0; n < n_owned; ++n) {
    const GO gid = n0 + n, i = g.ix(gid), j = g.iy(gid), ri = i % k, rj = j % k, I = i / k, J = j / k;
    const GO i0 = I * k, j0 = J * k;
    const double a = double(ri) * inv_k, b = double(rj) * inv_k;
    auto add = [&](GO ii, GO jj, double w) {
      ties.master.push_back(g.node(ii, jj));
      ties.weight.push_back(w);
    };
    if (ri != 0 && rj != 0 && lattice.coarse(I, J)) {
      add(i0, j0, (1 - a) * (1 - b)), add(i0 + k, j0, a * (1 - b));
      add(i0, j0 + k, (1 - a) * b), add(i0 + k, j0 + k, a * b);
      ++tied;
    } else if (ri == 0 && rj != 0 && (lattice.coarse(I - 1, J) || lattice.coarse(I, J))) {
      add(i, j0, 1 - b), add(i, j0 + k, b);  // on a vertical block edge
      ++tied;
    } else if (rj == 0 && ri != 0 && (lattice.coarse(I, J - 1) || lattice.coarse(I, J))) {
      add(i0, j, 1 - a), add(i0 + k, j, a);  // on a horizontal block edge
      ++tied;
    } else {
      add(i, j, 1.0);
    }
    ties.ptr[size_t(n) + 1] = ties.master.size();
  }
  ties.tied_nodes = sum_over_ranks(tied, comm);
  return ties;
}

}  // namespace fempd
