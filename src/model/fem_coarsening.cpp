#include "model/fem_coarsening.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

// The blocks of k cells a side: block B spans nodes [B_a k, B_a k + k] along each axis
// a < dim. Blocks that would stick out of the grid are not in the lattice (never
// coarse); axes past the dimension have one block, index 0.
struct BlockLattice {
  int dim;
  GO k;
  GO count[3] = {1, 1, 1};
  std::vector<std::uint8_t> veto;  // per block: 1 if it must stay fine

  BlockLattice(const GridDesc& g, GO k_) : dim(g.dim), k(k_) {
    const GO nodes[3] = {g.nx, g.ny, g.nz};
    for (int a = 0; a < dim; ++a) count[a] = (nodes[a] - 1) / k;
    veto.assign(size_t(count[0] * count[1] * count[2]), 0);
  }
  bool in_lattice(const GO B[3]) const {
    for (int a = 0; a < 3; ++a)
      if (B[a] < 0 || B[a] >= count[a]) return false;
    return true;
  }
  size_t index(const GO B[3]) const { return size_t(B[0] + count[0] * (B[1] + count[1] * B[2])); }
  bool coarse(const GO B[3]) const { return in_lattice(B) && !veto[index(B)]; }
  // Vetoes every block whose closure meets the node window [lo_a, hi_a] (axes < dim).
  void veto_window(const GO lo[3], const GO hi[3]) {
    GO first[3] = {0, 0, 0}, last[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a) {
      first[a] = std::max<GO>(0, lo[a] <= k ? 0 : (lo[a] - 1) / k);  // the first block with B k + k >= lo
      last[a] = std::min(count[a] - 1, hi[a] / k);                      // the last with B k <= hi
      if (hi[a] < 0 || last[a] < first[a]) return;
    }
    GO B[3];
    for (B[2] = first[2]; B[2] <= last[2]; ++B[2])
      for (B[1] = first[1]; B[1] <= last[1]; ++B[1])
        for (B[0] = first[0]; B[0] <= last[0]; ++B[0]) veto[index(B)] = 1;
  }
};

}  // namespace

double coarsening_margin(const Model& model, const Scene& scene) {
  const bool grows = scene.fracture && scene.fracture->grow_pd;
  return model.row_reach() + (grows ? scene.fracture->grow_pd->margin * model.delta : 0.0);
}

NodeTies tie_coarse_cells(const Model& model, const Scene& scene, const DeviceView<const std::uint8_t*>& fixed,
                          const DeviceView<const double*>& loads, MPI_Comm comm) {
  const int k = scene.fem_coarsening;
  const GridDesc& g = model.grid;
  const int dim = g.dim;
  NodeTies ties;
  ties.counts.k = k;
  const GO n_owned = model.owned.count, n0 = model.owned.first;
  BlockLattice lattice(g, k);
  const auto is_pd = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.owned_is_pd);
  const auto fx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fixed);
  const auto ld = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), loads);
  const Cutouts& cut = model.zones.cutouts;
  const bool has_cutouts = cut.count() > 0;
  const GO nodes[3] = {g.nx, g.ny, g.nz};
  const GO reach = GO(std::ceil(coarsening_margin(model, scene) / g.dx - kOnGridTolerance));
  auto coords = [&](GO gid, GO c[3]) { c[0] = g.ix(gid), c[1] = g.iy(gid), c[2] = g.iz(gid); };

  for (GO n = 0; n < n_owned; ++n) {
    const GO gid = n0 + n;
    GO c[3];
    coords(gid, c);
    bool corner = true, constrained = false, cell_inside = true;
    for (int a = 0; a < dim; ++a) corner = corner && c[a] % k == 0, cell_inside = cell_inside && c[a] + 1 < nodes[a];
    for (int d = 0; d < dim; ++d) constrained = constrained || fx(n * dim + d) || ld(n * dim + d) != 0.0;
    GO lo[3] = {c[0], c[1], c[2]}, hi[3] = {c[0], c[1], c[2]};
    if (is_pd(n)) {
      for (int a = 0; a < dim; ++a) lo[a] -= reach, hi[a] += reach;
      lattice.veto_window(lo, hi);
    } else if ((has_cutouts && cut.node_removed(g, gid)) || (constrained && !corner)) {
      lattice.veto_window(lo, hi);
    }
    // The cell whose lowest corner this node is: a cut one keeps its block fine.
    if (has_cutouts && cell_inside && cut.cell_cut(g, c[0], c[1], c[2])) {
      const GO B[3] = {c[0] / k, dim >= 2 ? c[1] / k : 0, dim == 3 ? c[2] / k : 0};
      if (lattice.in_lattice(B)) lattice.veto[lattice.index(B)] = 1;
    }
  }
  if (!lattice.veto.empty())
    MPI_Allreduce(MPI_IN_PLACE, lattice.veto.data(), int(lattice.veto.size()), MPI_UNSIGNED_CHAR, MPI_MAX, comm);
  ties.counts.coarse_cells = (long long)std::count(lattice.veto.begin(), lattice.veto.end(), std::uint8_t(0));

  // A node off the lattice's corners lies inside a block along the axes where its
  // index is not a multiple of k (`between`) and on block faces along the others. It
  // is tied when one of the blocks whose closure holds it is coarse: to the 2^|between|
  // corners of that block's face through it, with the product of the linear weights.
  ties.ptr.assign(size_t(n_owned) + 1, 0);
  long long tied = 0;
  const double inv_k = 1.0 / double(k);
  for (GO n = 0; n < n_owned; ++n) {
    const GO gid = n0 + n;
    GO c[3];
    coords(gid, c);
    int between[3], nb = 0;
    for (int a = 0; a < dim; ++a)
      if (c[a] % k != 0) between[nb++] = a;
    bool any_coarse = false;
    if (nb > 0) {
      // Along an axis where the node is on a block face, the blocks on both sides.
      GO base[3] = {c[0] / k, c[1] / k, c[2] / k}, B[3];
      int on_face[3], nf = 0;
      for (int a = 0; a < dim; ++a)
        if (c[a] % k == 0) on_face[nf++] = a;
      for (int side = 0; side < (1 << nf) && !any_coarse; ++side) {
        for (int a = 0; a < 3; ++a) B[a] = base[a];
        for (int f = 0; f < nf; ++f) B[on_face[f]] -= (side >> f) & 1;
        any_coarse = lattice.coarse(B);
      }
    }
    if (!any_coarse) {
      ties.master.push_back(gid);
      ties.weight.push_back(1.0);
    } else {
      ++tied;
      for (int corner = 0; corner < (1 << nb); ++corner) {
        GO m[3] = {c[0], c[1], c[2]};
        double w = 1.0;
        for (int b = 0; b < nb; ++b) {
          const int a = between[b];
          const double t = double(c[a] % k) * inv_k;
          const bool upper = (corner >> b) & 1;
          m[a] = (c[a] / k) * k + (upper ? k : 0);
          w *= upper ? t : 1.0 - t;
        }
        ties.master.push_back(dim == 3 ? g.node(m[0], m[1], m[2]) : g.node(m[0], m[1]));
        ties.weight.push_back(w);
      }
    }
    ties.ptr[size_t(n) + 1] = ties.master.size();
  }
  ties.counts.tied_nodes = sum_over_ranks(tied, comm);
  return ties;
}

}  // namespace fempd
