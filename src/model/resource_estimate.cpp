#include "model/resource_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

// Stencil offsets within reach of a node: |offset| <= m + 1/2 cells (partial
// volumes reach half a cell past the horizon).
long long stencil_size(int dim, double m) {
  const double reach = m + 0.5 + kOnGridTolerance;
  const long long R = (long long)std::floor(reach);
  if (dim == 1) return 2 * R;
  const long long Rz = dim == 3 ? R : 0;
  long long count = 0;
  for (long long k = -Rz; k <= Rz; ++k)
    for (long long i = -R; i <= R; ++i)
      for (long long j = -R; j <= R; ++j)
        if ((i != 0 || j != 0 || k != 0) && double(i * i + j * j + k * k) <= reach * reach) ++count;
  return count;
}

double cgroup_limit_bytes() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string text;
  if (!(in >> text) || text == "max") return INFINITY;
  return std::strtod(text.c_str(), nullptr);
}

std::string gigabytes(double bytes) {
  char out[32];
  std::snprintf(out, sizeof out, bytes < 1e9 ? "%.0f MB" : "%.1f GB", bytes < 1e9 ? bytes / 1e6 : bytes / 1e9);
  return out;
}

std::string count(long long n) {
  char out[32];
  std::snprintf(out, sizeof out, n < 100000 ? "%.0f" : "%.2g", double(n));
  return out;
}

}  // namespace

double available_memory_bytes() {
  if (const char* limit = std::getenv("FEMPD_MEMORY_LIMIT_MB")) return std::strtod(limit, nullptr) * 1e6;
  double available = INFINITY;
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") available = kb * 1024.0;
  if (!std::isfinite(available)) available = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
  return std::min(available, cgroup_limit_bytes());
}

ResourceEstimate estimate_resources(const Scene& scene, MPI_Comm comm, bool writes_nodes) {
  const DomainSpec& d = scene.domain;
  const int dim = d.dim, ranks = mpi_size(comm);
  ResourceEstimate e;
  e.nodes = d.num_nodes();
  e.dofs = e.nodes * dim;
  for (const Box& b : scene.pd_regions) e.pd_nodes += nodes_in_box(b, d);
  // A PD region that grows (fracture.grow_pd) may end as the whole body: the run must
  // fit then too, or it would be killed half-way instead of refused here.
  if (scene.fracture && scene.fracture->grow_pd) e.pd_nodes = e.nodes;
  e.pd_nodes = std::min(e.pd_nodes, e.nodes);
  const long long stencil = scene.peridynamics ? stencil_size(dim, scene.peridynamics->m) : 0;
  const long long family = std::min(stencil, e.nodes - 1);  // no family outgrows the grid
  e.bonds = e.pd_nodes * family;
  const long long fem_blocks = dim == 1 ? 3 : dim == 2 ? 9 : 27;  // a node and its element neighbours
  const long long fem_nodes = e.nodes - e.pd_nodes;
  // A state-based PD row reaches a partner's partners: offsets within 2 (m + 1/2).
  const bool lps = scene.peridynamics && scene.peridynamics->model == PeridynamicsSpec::Model::Lps;
  const long long pd_row = lps ? std::min(stencil_size(dim, 2.0 * scene.peridynamics->m + 0.5), e.nodes - 1) : family;
  e.nnz = (e.pd_nodes * (pd_row + 1) + fem_nodes * std::min(fem_blocks, e.nodes)) * dim * dim;

  // Per rank (the block partition: at most ceil(N / ranks) nodes).
  const double share = 1.0 / ranks;
  const double nodes_r = std::ceil(double(e.nodes) * share), dofs_r = nodes_r * dim;
  const double bonds_r = double(e.bonds) * share, nnz_r = double(e.nnz) * share;
  const bool stored = !(scene.job == JobType::ImposedDisplacement && scene.matrix_free);
  const double csr = stored ? 8.0 * dofs_r + 12.0 * nnz_r : 0.0;
  // A factor per bond where zones, cracks or fracture give bonds a state (bond_state.hpp).
  const double bond_state = scene.material.zones.empty() && scene.cracks.empty() && !scene.fracture ? 0.0 : 8.0;
  // State-based rows with bond state read a dense table of factors, one per stencil
  // offset, over the owned nodes and a horizon of ghosts on each side (model/bond_window.hpp).
  const double ghost_row = dim == 1 ? 1.0 : dim == 2 ? double(d.nx) : double(d.nx * d.ny);
  const double window =
      lps && bond_state > 0 ? 8.0 * double(stencil) * (nodes_r + 2.0 * ghost_row * (scene.peridynamics->m + 1)) : 0.0;
  double bytes = nodes_r                       // region flags
                 + 8.0 * nodes_r + (12.0 + bond_state) * bonds_r + window  // families
                 + csr + 8.0 * dofs_r           // matrix and its column map
                 + 160.0 * dofs_r;              // ~20 vectors of dofs (u, f, loads, ghosts, Tpetra copies)
  double rank0_extra = 0;
  if (scene.job == JobType::Static) {
    const SolverSpec& s = scene.solver;
    if (s.kind == SolverSpec::Kind::Iterative) {
      bytes += 8.0 * (std::min(s.restart, s.max_iterations) + 2) * dofs_r;  // Krylov basis
      bytes += csr;  // preconditioner: MueLu's transfer and coarse operators, or ILU factors
    } else {
      // Gathered to rank 0 and factored there (linalg/solve_direct.cpp): the matrix
      // again, and factors of ~nnz in 1D (banded), ~nnz log2(n) in 2D, at most dense.
      const double n = double(e.dofs), fill = dim == 1 ? 2.0 * double(e.nnz) : double(e.nnz) * std::log2(n + 1);
      rank0_extra += 12.0 * double(e.nnz) + 8.0 * std::min(fill, n * n) + 64.0 * n;
    }
  }
  if (writes_nodes) rank0_extra += double(e.nodes) * (28.0 + 44.0 * dim);  // the gathered node table
  e.bytes_per_rank = bytes;
  e.bytes_rank0 = bytes + rank0_extra;

  // The ranks on this machine share its memory.
  MPI_Comm host;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &host);
  const double mine = mpi_rank(comm) == 0 ? e.bytes_rank0 : e.bytes_per_rank;
  MPI_Allreduce(&mine, &e.bytes_host, 1, MPI_DOUBLE, MPI_SUM, host);
  MPI_Comm_free(&host);
  e.available = available_memory_bytes();
  return e;
}

std::string ResourceEstimate::summary() const {
  std::ostringstream os;
  os << count(nodes) << " nodes (" << count(pd_nodes) << " PD), " << count(dofs) << " dofs, up to " << count(bonds)
     << " bonds and " << count(nnz) << " nonzeros; memory about " << gigabytes(bytes_per_rank) << " per rank";
  if (bytes_rank0 > 1.05 * bytes_per_rank) os << " (rank 0: " << gigabytes(bytes_rank0) << ")";
  os << ", " << gigabytes(bytes_host) << " on this machine of " << gigabytes(available) << " available";
  return os.str();
}

void require_resources(const ResourceEstimate& e, MPI_Comm comm) {
  std::string failure;
  if (e.bytes_host > kMemoryFraction * e.available)
    failure = "the run would need more memory than this machine has: " + e.summary() +
              ". Use a coarser grid, a smaller horizon or PD region, or more machines "
              "(FEMPD_MEMORY_LIMIT_MB sets the limit if the estimate is wrong)";
  raise_if_any(comm, failure);
}

}  // namespace fempd
