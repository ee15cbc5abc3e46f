#include "output/node_piece.hpp"

#include <algorithm>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd {

namespace {

// The nodes a piece holds past its owned band: the next row and one node (the
// upper corners of the cells on its last owned row); one node in 1D; in 3D the next
// plane, a row and a node.
GO piece_end(const GridDesc& grid, const BlockRange& own) {
  if (own.count == 0) return own.first;
  const GO reach = grid.dim == 1 ? 1 : grid.dim == 2 ? grid.nx + 1 : grid.nx * grid.ny + grid.nx + 1;
  return std::min(grid.num_nodes(), own.first + own.count + reach);
}

BlockRange overlap(GO a0, GO a1, const BlockRange& b) {
  const GO lo = std::max(a0, b.first), hi = std::min(a1, b.first + b.count);
  return hi > lo ? BlockRange{lo, hi - lo} : BlockRange{lo, 0};
}

}  // namespace

int NodePiece::cell_nodes(const GridDesc& grid, std::size_t cell, GO out[kMaxCellNodes]) const {
  const GO a = cells[cell] - first;
  out[0] = a;
  out[1] = a + 1;
  if (dim == 1) return 2;
  out[2] = a + 1 + grid.nx;
  out[3] = a + grid.nx;
  if (dim == 2) return 4;
  const GO plane = grid.nx * grid.ny;
  for (int k = 0; k < 4; ++k) out[4 + k] = out[k] + plane;
  return 8;
}

int NodePiece::fem_element(const GridDesc& grid, std::size_t cell) const {
  GO n[kMaxCellNodes];
  const int k = cell_nodes(grid, cell, n);
  for (int i = 0; i < k; ++i)
    if (!is_pd[n[i]]) return 1;
  return 0;
}

NodePiece make_node_piece(const Model& model, const NodeFields& in, MPI_Comm comm) {
  const auto &u = in.u, &f = in.f, &loads = in.loads, &reactions = in.reactions, &out_of_balance = in.out_of_balance,
             &damage = in.damage;
  const GridDesc& grid = model.grid;
  const int dim = grid.dim, size = mpi_size(comm), rank = mpi_rank(comm);
  const GO n_nodes = grid.num_nodes();
  // One record per node: x, y, z, region, damage, then the NodePiece fields (dim each).
  const int head = 5, stride = head + NodePiece::kFields * dim;
  const std::vector<double> hu = to_host_vector<double>(u), hf = to_host_vector<double>(f),
                            hr = to_host_vector<double>(reactions), ho = to_host_vector<double>(out_of_balance);
  const std::vector<double> hl = loads.extent(0) > 0 ? to_host_vector<double>(loads) : std::vector<double>(hu.size(), 0.0);
  const std::vector<double>* fields[NodePiece::kFields] = {&hu, &hf, &hl, &hr, &ho};  // NodePiece::fields() order
  const std::vector<std::uint8_t> pd = to_host_vector<std::uint8_t>(model.owned_is_pd);
  const std::vector<double> phi = to_host_vector<double>(damage);
  const BlockRange own = model.owned;
  auto record = [&](GO n, double* r) {  // n: owned index
    const GO g = own.first + n;
    r[0] = grid.x(g), r[1] = grid.y(g), r[2] = grid.z(g), r[3] = pd[n], r[4] = phi[n];
    for (int a = 0; a < NodePiece::kFields; ++a)
      for (int c = 0; c < dim; ++c) r[head + a * dim + c] = (*fields[a])[n * dim + c];
  };

  // Every rank sends each other rank the part of its band that rank's piece
  // reaches into; block_partition tells both sides the counts.
  std::vector<int> send_counts(size), send_displs(size), recv_counts(size), recv_displs(size);
  std::vector<double> send;
  for (int q = 0; q < size; ++q) {
    const BlockRange oq = block_partition(n_nodes, q, size);
    const BlockRange part = q == rank ? BlockRange{} : overlap(oq.first + oq.count, piece_end(grid, oq), own);
    send_displs[q] = int(send.size());
    send.resize(send.size() + part.count * stride);
    for (GO g = part.first; g < part.first + part.count; ++g)
      record(g - own.first, send.data() + send_displs[q] + (g - part.first) * stride);
    send_counts[q] = int(part.count * stride);
  }
  NodePiece p;
  p.dim = dim;
  p.first = own.first;
  p.owned_end = own.first + own.count;
  p.last = piece_end(grid, own);
  int total = 0;
  for (int q = 0; q < size; ++q) {
    const BlockRange part = q == rank ? BlockRange{}
                                      : overlap(p.owned_end, p.last, block_partition(n_nodes, q, size));
    recv_displs[q] = total;
    recv_counts[q] = int(part.count * stride);
    total += recv_counts[q];
  }
  std::vector<double> recv(std::max(total, 1));
  MPI_Alltoallv(send.data(), send_counts.data(), send_displs.data(), MPI_DOUBLE, recv.data(),
                recv_counts.data(), recv_displs.data(), MPI_DOUBLE, comm);

  const GO n = p.num_nodes();
  p.x.resize(n), p.y.resize(n), p.z.resize(n), p.is_pd.resize(n), p.damage.resize(n);
  const auto out = p.fields();
  for (auto* v : out) v->resize(n * dim);
  for (GO k = 0; k < own.count; ++k) {
    const GO g = own.first + k;
    p.x[k] = grid.x(g), p.y[k] = grid.y(g), p.z[k] = grid.z(g), p.is_pd[k] = pd[k], p.damage[k] = phi[k];
    for (int a = 0; a < NodePiece::kFields; ++a)
      std::copy_n(fields[a]->data() + k * dim, dim, out[a]->data() + k * dim);
  }
  // The rest arrives in rank order, which is global node order.
  for (GO k = own.count; k < n; ++k) {
    const double* src = recv.data() + (k - own.count) * stride;
    p.x[k] = src[0], p.y[k] = src[1], p.z[k] = src[2], p.is_pd[k] = int(src[3]), p.damage[k] = src[4];
    for (int a = 0; a < NodePiece::kFields; ++a)
      for (int c = 0; c < dim; ++c) (*out[a])[k * dim + c] = src[head + a * dim + c];
  }
  // Cells of the body only: a cut-out's cells are no part of it (kokkos_kernels/cutouts.hpp).
  const auto cutouts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.zones.cutouts.boxes);
  for (GO g = p.first; g < p.owned_end; ++g) {
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    if (i + 1 < grid.nx && (dim == 1 || j + 1 < grid.ny) && (dim < 3 || k + 1 < grid.nz) &&
        !cell_is_cut(cutouts.data(), cutouts.extent(0), grid, i, j, k))
      p.cells.push_back(g);
  }
  return p;
}

}  // namespace fempd
