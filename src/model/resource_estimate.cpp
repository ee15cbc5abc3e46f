#include "model/resource_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

// Stencil offsets within reach of a node: |offset| <= m + 1/2 cells (partial
// volumes reach half a cell past the horizon).
double stencil_reach(double m) { return m + 0.5 + kOnGridTolerance; }

// Pairs (i, i + o) with node i in `from` and i + o on the grid, over the offsets o
// that `take` accepts among those with every component within R cells. Summed offset by
// offset as a product over the axes, so it costs (2R + 1)^dim whatever the grid.
template <class Take>
long long node_pairs(const std::array<AxisNodes, 3>& from, const DomainSpec& d, long long R, Take take) {
  const long long n[3] = {d.nx, d.ny, d.nz};
  // Nodes p of from[a] with p + o on the grid's axis a.
  auto on_axis = [&](int a, long long o) {
    const long long lo = std::max(from[a].first, -o), hi = std::min(from[a].last, n[a] - 1 - o);
    return hi >= lo ? hi - lo + 1 : 0LL;
  };
  const long long Ry = d.dim >= 2 ? R : 0, Rz = d.dim == 3 ? R : 0;
  long long pairs = 0;
  for (long long k = -Rz; k <= Rz; ++k)
    for (long long j = -Ry; j <= Ry; ++j)
      for (long long i = -R; i <= R; ++i)
        if (take(i, j, k)) pairs += on_axis(0, i) * on_axis(1, j) * on_axis(2, k);
  return pairs;
}

// Pairs within `reach` cells of each other (the node itself with `self`).
long long pairs_within(const std::array<AxisNodes, 3>& from, const DomainSpec& d, double reach, bool self) {
  const long long R = (long long)std::floor(reach);
  return node_pairs(from, d, R, [&](long long i, long long j, long long k) {
    return (self || i != 0 || j != 0 || k != 0) && double(i * i + j * j + k * k) <= reach * reach;
  });
}

// A node and the nodes it shares an element with: offsets in {-1, 0, 1}^dim.
long long element_pairs(const std::array<AxisNodes, 3>& from, const DomainSpec& d) {
  return node_pairs(from, d, 1, [](long long, long long, long long) { return true; });
}

// What a rank holds besides fempd's arrays: the peak of a run of the 101-node
// inputs/bar1d_static.yaml is 70.6 MB per rank on 2 ranks (Trilinos', Open MPI's and
// Kokkos' code and buffers); MueLu, the output libraries and Tpetra's communication
// buffers add up to 20 MB more (the 2D L-panel's first load steps, LPS: 94.5 MB against
// 81 MB of arrays and that baseline). docs/benchmarks.md, "Memory: the estimate against
// the peak".
constexpr double kProcessBytes = 90e6;

long long stencil_size(int dim, double reach) {
  DomainSpec lone;  // one node on a grid large enough for every offset
  lone.dim = dim;
  const long long R = (long long)std::floor(reach);
  lone.nx = 2 * R + 1, lone.ny = dim >= 2 ? 2 * R + 1 : 1, lone.nz = dim == 3 ? 2 * R + 1 : 1;
  const std::array<AxisNodes, 3> centre{AxisNodes{R, R}, AxisNodes{dim >= 2 ? R : 0, dim >= 2 ? R : 0},
                                        AxisNodes{dim == 3 ? R : 0, dim == 3 ? R : 0}};
  return pairs_within(centre, lone, reach, false);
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
  // Counted box by box against the grid's edges: exact for a PD region of boxes that do
  // not overlap on a body without cut-outs (whose bonds and element rows it only loses).
  const std::array<AxisNodes, 3> everything{AxisNodes{0, d.nx - 1}, AxisNodes{0, d.ny - 1}, AxisNodes{0, d.nz - 1}};
  std::vector<std::array<AxisNodes, 3>> pd_boxes;
  // A PD region that grows (fracture.grow_pd) may end as the whole body: the run must
  // fit then too, or it would be killed half-way instead of refused here.
  if (scene.fracture && scene.fracture->grow_pd)
    pd_boxes.push_back(everything);
  else
    for (const Box& b : scene.pd_regions) pd_boxes.push_back(box_node_ranges(b, d));
  // Summed over the boxes, and capped at what the whole grid has where boxes overlap.
  auto over_pd_boxes = [&](auto count) {
    long long sum = 0;
    for (const auto& box : pd_boxes) sum += count(box);
    return std::min(sum, count(everything));
  };
  e.pd_nodes = over_pd_boxes([](const std::array<AxisNodes, 3>& b) { return b[0].count() * b[1].count() * b[2].count(); });
  const double family_reach = scene.peridynamics ? stencil_reach(scene.peridynamics->m) : 0.0;
  const long long stencil = scene.peridynamics ? stencil_size(dim, family_reach) : 0;
  e.bonds = scene.peridynamics ? over_pd_boxes([&](const auto& b) { return pairs_within(b, d, family_reach, false); }) : 0;
  // A state-based PD row reaches a partner's partners: offsets within 2 (m + 1/2).
  const bool lps = scene.peridynamics && scene.peridynamics->model == PeridynamicsSpec::Model::Lps;
  const double row_reach = lps ? 2.0 * family_reach : family_reach;
  const long long pd_entries =
      scene.peridynamics ? over_pd_boxes([&](const auto& b) { return pairs_within(b, d, row_reach, true); }) : 0;
  const long long fem_entries =
      std::max(0LL, element_pairs(everything, d) - over_pd_boxes([&](const auto& b) { return element_pairs(b, d); }));
  e.nnz = (pd_entries + fem_entries) * dim * dim;

  // Per rank (the block partition: at most ceil(N / ranks) nodes).
  const double share = 1.0 / ranks;
  const double nodes_r = std::ceil(double(e.nodes) * share), dofs_r = nodes_r * dim;
  const double bonds_r = double(e.bonds) * share, nnz_r = double(e.nnz) * share;
  const bool stored = !(scene.job == JobType::ImposedDisplacement && scene.matrix_free);
  const double csr = stored ? 8.0 * dofs_r + 12.0 * nnz_r : 0.0;
  // A factor per bond where zones, cracks, fracture or the surface correction give bonds a
  // state (bond_state.hpp).
  const bool corrected = scene.peridynamics && scene.peridynamics->surface_correction;
  const double bond_state =
      scene.material.zones.empty() && scene.cracks.empty() && !scene.fracture && !corrected ? 0.0 : 8.0;
  // State-based rows with bond state read a dense table of factors, one per stencil
  // offset, over the owned nodes and a horizon of ghosts on each side (model/bond_window.hpp).
  const double ghost_row = dim == 1 ? 1.0 : dim == 2 ? double(d.nx) : double(d.nx * d.ny);
  const double window_nodes = scene.peridynamics ? nodes_r + 2.0 * ghost_row * (scene.peridynamics->m + 1) : 0.0;
  const double window = lps && bond_state > 0 ? 8.0 * double(stencil) * window_nodes : 0.0;
  // The surface correction's cell fraction and three energy factors per node, over the
  // same nodes and ghosts (kokkos_kernels/surface_correction.hpp).
  const double surface = corrected ? 32.0 * window_nodes : 0.0;
  double bytes = kProcessBytes                 // libraries, MPI and Kokkos before any array
                 + nodes_r                       // region flags
                 + 8.0 * nodes_r + (12.0 + bond_state) * bonds_r + window + surface  // families
                 + csr + 8.0 * dofs_r           // matrix and its column map
                 + 160.0 * dofs_r;              // ~20 vectors of dofs (u, f, loads, ghosts, Tpetra copies)
  double rank0_extra = 0;
  // Coarse elements (src/linalg/tied_operator.cpp): K_r, at most the matrix's size, is
  // kept beside K; while it is formed a values array and a product of its size live too.
  if (scene.job == JobType::Static && scene.fem_coarsening > 1) bytes += 2.0 * csr + 8.0 * nnz_r;
  if (scene.job == JobType::Static) {
    const SolverSpec& s = scene.solver;
    if (s.kind == SolverSpec::Kind::Iterative) {
      bytes += 8.0 * (std::min(s.restart, s.max_iterations) + 2) * dofs_r;  // Krylov basis
      // The preconditioner: ILU factors within the matrix's size; a multigrid hierarchy
      // (MueLu's prolongator, its transpose and the product A P it forms) grows with the
      // dofs as much as with the nonzeros, its aggregates being a node's graph neighbours.
      // Measured as a static run's peak less the same assembled operator's and the Krylov
      // vectors it touched: 0.42 kB per dof in 2D (the Table 1 plate, 4e5 dofs) and 4.4-11.6
      // kB in 3D, 0.7-4.4 times the matrix (benchmarks/notes.md, "The multigrid hierarchy's
      // memory"). The matrix's size again and 0.2 kB (2D) or 9 kB (3D) per dof bound them all.
      const bool multigrid = s.preconditioner == "MueLu" || s.preconditioner == "geometric";
      bytes += csr + (multigrid ? (dim == 3 ? 9e3 : dim == 2 ? 0.2e3 : 0.0) * dofs_r : 0.0);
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
