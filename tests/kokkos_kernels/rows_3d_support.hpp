// A 3D grid's coupled-rows input, its rows read back by global dof, K u through
// them, and the rows from their definitions (dense_rows), for the 3D row tests (test_rows_3d.cpp, test_element_rows_3d.cpp).
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/coupled_csr.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd::test3d {

// Whether node (i, j, k) is PD.
using RegionOf = std::function<bool(GO, GO, GO)>;

inline bool all_pd(GO, GO, GO) { return true; }

struct Problem3D {
  GridDesc grid;
  double m = 2.0, E = 5.0, nu = 0.25;
  pd::PartialVolumeRule rule = pd::PartialVolumeRule::HHB;
  bool moment = false;
  BlockRange own;
  std::vector<std::uint8_t> region;  // every node's flag
  CoupledRowsInput in;
};

// An nx x ny x nz grid of spacing dx centred on the origin (fields stay of order one),
// block-partitioned over the ranks, with the hexahedron set and the rows' rule.
inline Problem3D make_problem(GO nx, GO ny, GO nz, double m, bool moment, const RegionOf& is_pd = all_pd,
                              CouplingRule rule = kCoupledRule, double dx = 0.1) {
  Problem3D p;
  p.grid.dim = 3;
  p.grid.nx = nx;
  p.grid.ny = ny;
  p.grid.nz = nz;
  p.grid.dx = dx;
  p.grid.x0 = -0.5 * dx * double(nx - 1);
  p.grid.y0 = -0.5 * dx * double(ny - 1);
  p.grid.z0 = -0.5 * dx * double(nz - 1);
  p.m = m;
  p.moment = moment;
  p.own = block_partition(p.grid.num_nodes(), mpi_rank(MPI_COMM_WORLD), mpi_size(MPI_COMM_WORLD));
  const GridDesc& g = p.grid;
  p.region.resize(size_t(g.num_nodes()));
  for (GO n = 0; n < g.num_nodes(); ++n) p.region[size_t(n)] = is_pd(g.ix(n), g.iy(n), g.iz(n)) ? 1 : 0;
  const std::vector<std::uint8_t> owned(p.region.begin() + p.own.first, p.region.begin() + p.own.first + p.own.count);
  CoupledRowsInput& in = p.in;
  in.grid = g;
  in.n0 = p.own.first;
  in.n_owned = p.own.count;
  in.owned_is_pd = to_device("is_pd", owned);
  in.stencil = pd::make_stencil(3, m, p.rule, moment);
  in.families = pd::build_neighbor_list(g, in.n0, in.n_owned, in.owned_is_pd, in.stencil);
  in.micromodulus = pd::micromodulus_3d(p.E, m * dx);
  in.node_volume = dx * dx * dx;
  in.horizon_ratio = m;
  in.hex8 = fem::hex8_table(fem::hex8_element(p.E, p.nu, dx));
  in.rule = rule;
  in.regions.lo = 0;
  in.regions.flags = to_device("regions", p.region);
  return p;
}

inline GO column_node(const Problem3D& p, const std::vector<GO>& ghosts, LO node) {
  return node < LO(p.own.count) ? p.own.first + node : ghosts[size_t(node - LO(p.own.count))];
}

// The rank's rows as (global row dof, global column dof) -> value.
inline std::map<std::pair<GO, GO>, double> rows_by_global_dof(const Problem3D& p, const CoupledRows& rows) {
  const auto row_ptr = to_host_vector(rows.csr.row_ptr);
  const auto col = to_host_vector(rows.csr.col);
  const auto val = to_host_vector(rows.csr.val);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  std::map<std::pair<GO, GO>, double> out;
  for (GO r = 0; r < p.own.count * 3; ++r)
    for (size_t q = row_ptr[size_t(r)]; q < row_ptr[size_t(r) + 1]; ++q) {
      const LO lc = col[q];
      out[{p.own.first * 3 + r, column_node(p, ghosts, lc / 3) * 3 + lc % 3}] += val[q];
    }
  return out;
}

// (K u) of the rank's owned dofs for u given per (node, component); also the
// largest |K_ij u_j| term of each row (the scale its round-off is relative to).
inline std::vector<double> apply_rows(const Problem3D& p, const CoupledRows& rows,
                                      const std::function<double(GO, int)>& u, std::vector<double>* term_scale = nullptr) {
  const auto row_ptr = to_host_vector(rows.csr.row_ptr);
  const auto col = to_host_vector(rows.csr.col);
  const auto val = to_host_vector(rows.csr.val);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  std::vector<double> f(size_t(p.own.count * 3), 0.0);
  if (term_scale) term_scale->assign(f.size(), 0.0);
  for (size_t r = 0; r < f.size(); ++r)
    for (size_t q = row_ptr[r]; q < row_ptr[r + 1]; ++q) {
      const double t = val[q] * u(column_node(p, ghosts, col[q] / 3), col[q] % 3);
      f[r] += t;
      if (term_scale) (*term_scale)[r] = std::max((*term_scale)[r], std::fabs(t));
    }
  return f;
}

// The rows of the rank's nodes from the definitions (scale: their largest entry): a bond row (PD under the
// coupled rule, FEM under the complement) holds k e (x) e to every partner within
// the horizon (the complement's partners are PD nodes only); an element row holds
// the hexahedron rows of every cell it is a corner of (the complement's PD rows:
// cells with a FEM node only).
inline std::map<std::pair<GO, GO>, double> dense_rows(const Problem3D& p, double& scale) {
  const GridDesc& g = p.grid;
  const fem::Hex8Matrix Ke = fem::hex8_element(p.E, p.nu, g.dx);
  std::map<std::tuple<int, int, int>, double> beta;  // moment: the weights as built (tested apart)
  for (const pd::StencilEntry& e : to_host_vector(p.in.stencil)) beta[{e.di, e.dj, e.dk}] = e.beta;
  const bool complement = p.in.rule.complement();
  const double c = p.in.micromodulus, V = p.in.node_volume;
  std::map<std::pair<GO, GO>, double> want;
  scale = 0;
  for (GO i = p.own.first; i < p.own.first + p.own.count; ++i) {
    const bool bond_row = p.in.rule.bond_row(p.region[size_t(i)] != 0);
    if (bond_row) {
      for (GO j = 0; j < g.num_nodes(); ++j) {
        const int di = int(g.ix(j) - g.ix(i)), dj = int(g.iy(j) - g.iy(i)), dk = int(g.iz(j) - g.iz(i));
        const double b = p.moment ? (beta.count({di, dj, dk}) ? beta[{di, dj, dk}] : 0.0)
                                  : pd::partial_volume(p.rule, 3, di, dj, p.m, dk);
        if (j == i || b <= 0 || (complement && !p.region[size_t(j)])) continue;
        const double xi[3] = {di * g.dx, dj * g.dx, dk * g.dx};
        const double r = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
        const double k = c * b * V * V / r;
        for (int a = 0; a < 3; ++a)
          for (int d = 0; d < 3; ++d) {
            const double blk = k * xi[a] * xi[d] / (r * r);
            want[{i * 3 + a, i * 3 + d}] += blk;
            want[{i * 3 + a, j * 3 + d}] -= blk;
            scale = std::max(scale, std::fabs(blk));
          }
      }
      continue;
    }
    for (GO ck = g.iz(i) - 1; ck <= g.iz(i); ++ck)
      for (GO cj = g.iy(i) - 1; cj <= g.iy(i); ++cj)
        for (GO ci = g.ix(i) - 1; ci <= g.ix(i); ++ci) {
          if (ci < 0 || cj < 0 || ck < 0 || ci + 1 >= g.nx || cj + 1 >= g.ny || ck + 1 >= g.nz) continue;
          GO corner[8];
          bool all_pd = true;
          for (int b = 0; b < 8; ++b) {
            corner[b] = g.node(ci + b % 2, cj + (b / 2) % 2, ck + b / 4);
            all_pd = all_pd && p.region[size_t(corner[b])];
          }
          if (complement && all_pd) continue;
          const int a = int(g.ix(i) - ci) + 2 * int(g.iy(i) - cj) + 4 * int(g.iz(i) - ck);
          for (int b = 0; b < 8; ++b)
            for (int r = 0; r < 3; ++r)
              for (int d = 0; d < 3; ++d) {
                want[{i * 3 + r, corner[b] * 3 + d}] += Ke.k[3 * a + r][3 * b + d];
                scale = std::max(scale, std::fabs(Ke.k[3 * a + r][3 * b + d]));
              }
        }
  }
  return want;
}

// The quadratic field u_a = H_abc x_b x_c / 2 of the 3D patch tests, with a full,
// symmetric H, and Navier's operator on it, mu lap u + (lambda + mu) grad div u.
struct QuadraticField {
  double H[3][3][3];
  QuadraticField() {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int d = b; d < 3; ++d) H[a][b][d] = H[a][d][b] = 0.5 - 0.3 * a + 0.9 * b * d - 0.4 * d;
  }
  double operator()(const GridDesc& g, GO node, int a) const {
    const double x[3] = {g.x(node), g.y(node), g.z(node)};
    double s = 0;
    for (int b = 0; b < 3; ++b)
      for (int d = 0; d < 3; ++d) s += 0.5 * H[a][b][d] * x[b] * x[d];
    return s;
  }
  std::array<double, 3> navier(double mu, double lambda) const {
    std::array<double, 3> out{};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out[size_t(a)] += mu * H[a][b][b] + (lambda + mu) * H[b][b][a];
    return out;
  }
};

inline double largest_difference(const std::map<std::pair<GO, GO>, double>& got,
                          const std::map<std::pair<GO, GO>, double>& want) {
  double worst = 0;
  for (const auto& [key, v] : want) {
    const auto it = got.find(key);
    worst = std::max(worst, std::fabs((it == got.end() ? 0.0 : it->second) - v));
  }
  for (const auto& [key, v] : got)
    if (!want.count(key)) worst = std::max(worst, std::fabs(v));
  return worst;
}

}  // namespace fempd::test3d
