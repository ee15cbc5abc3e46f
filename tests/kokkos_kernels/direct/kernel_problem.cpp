#include "kernel_problem.hpp"

#include <algorithm>
#include <cmath>

#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "kokkos_kernels/lps_rows.hpp"

namespace fempd::direct {

GridDesc PlateSpec::grid() const {
  GridDesc g;
  g.dim = dim;
  g.nx = nx;
  g.ny = dim == 1 ? 1 : ny;
  g.dx = dx;
  return g;
}

bool PlateSpec::is_pd(GO g) const {
  const GridDesc gr = grid();
  return box_contains(pd, dim, gr.x(g), gr.y(g), region_tolerance(gr));
}

double PlateSpec::micromodulus() const {
  const double delta = m * dx;
  return dim == 1 ? pd::micromodulus_1d(E, thickness, delta)
                  : pd::micromodulus_2d(E, thickness, delta, pd::PlaneModel::Stress);
}

pd::LpsMaterial PlateSpec::lps() const {
  return pd::lps_material(dim, E, nu, pd::PlaneModel::Stress);
}

double PlateSpec::node_volume() const { return dim == 1 ? thickness * dx : thickness * dx * dx; }

fem::ElementMatrix PlateSpec::element() const {
  return dim == 1 ? fem::bar_element(E, thickness, dx) : fem::quad4_element(E, nu, thickness, dx, pd::PlaneModel::Stress);
}

RankPart make_part(const PlateSpec& spec, GO n0, GO n_owned) {
  RankPart p;
  p.spec = spec;
  p.grid = spec.grid();
  p.n0 = n0;
  p.n_owned = n_owned;
  {
    GO lo = 0, hi = 0;
    region_window(p.grid, n0, n_owned, column_reach(p.grid, spec.m, true, spec.force_model()), lo, hi);
    p.regions = region_map_from_boxes(p.grid, to_device("direct::pd_box", std::vector<Box>{spec.pd}),
                                      region_tolerance(p.grid), lo, hi);
  }
  std::vector<std::uint8_t> flags(static_cast<size_t>(n_owned));
  for (GO n = 0; n < n_owned; ++n) flags[size_t(n)] = spec.is_pd(n0 + n) ? 1 : 0;
  p.owned_is_pd = to_device("direct::owned_is_pd", flags);
  p.stencil = pd::make_stencil(spec.dim, spec.m, spec.rule, spec.moment);
  p.families = pd::build_neighbor_list(p.grid, n0, n_owned, p.owned_is_pd, p.stencil);
  const double reach = double(pd::stencil_radius(spec.m)) * spec.dx;
  p.families.factor = pd::bond_factors(p.grid, n0, p.families, MaterialZones{}, reach,
                                       to_device("direct::cracks", spec.cracks), spec.stateful);
  if (spec.state_based && (spec.stateful || !spec.cracks.empty())) {
    const NodeRange r = lps_partner_range(p.grid, spec.m, n0, n_owned);
    p.bond_window = pd::make_bond_window(r.lo, r.hi, int(p.stencil.extent(0)));
    PlateSpec whole = spec;
    whole.state_based = false;  // its families only
    pd::copy_owned_bonds(make_part(whole, 0, p.grid.num_nodes()).families, 0, p.bond_window);
  }
  return p;
}

std::vector<RankPart> make_partition(const PlateSpec& spec, int parts) {
  const GO n = spec.grid().num_nodes();
  std::vector<RankPart> out;
  GO n0 = 0;
  for (int k = 0; k < parts; ++k) {
    const GO len = n / parts + (k < n % parts ? 1 : 0);
    out.push_back(make_part(spec, n0, len));
    n0 += len;
  }
  return out;
}

CoupledRowsInput RankPart::input(bool complement) const {
  CoupledRowsInput in;
  in.grid = grid;
  in.n0 = n0;
  in.n_owned = n_owned;
  in.owned_is_pd = owned_is_pd;
  if (!complement) in.families = families;
  in.stencil = stencil;
  in.micromodulus = spec.micromodulus();
  in.node_volume = spec.node_volume();
  in.horizon_ratio = spec.m;
  in.element = spec.element();
  in.rule = complement ? kComplementRule : kCoupledRule;
  in.regions = regions;
  in.force_model = spec.force_model();
  if (spec.state_based) in.lps = spec.lps();
  in.bond_window = bond_window;
  return in;
}

GO column_node(const ColumnLayout& cols, const std::vector<GO>& ghosts, LO lc) {
  return lc < LO(cols.n_owned) ? cols.n0 + lc : ghosts[size_t(lc - LO(cols.n_owned))];
}

namespace {

// beta of the offset (di, dj): the rule's own value, or the moment-matched one
// read from the stencil (moment_weights.hpp is tested on its own).
double offset_beta(const PlateSpec& spec, const std::vector<pd::StencilEntry>& stencil, GO di, GO dj) {
  if (!spec.moment) return pd::partial_volume(spec.rule, spec.dim, int(di), int(dj), spec.m);
  for (const pd::StencilEntry& e : stencil)
    if (e.di == di && e.dj == dj) return e.beta;
  return 0.0;
}

}  // namespace

DenseMatrix dense_rows(const PlateSpec& spec, bool complement, const std::function<double(GO, GO)>& bond_factor) {
  const GridDesc grid = spec.grid();
  const int dim = spec.dim;
  const GO N = grid.num_nodes();
  DenseMatrix K;
  K.n = N * dim;
  K.a.assign(size_t(K.n * K.n), 0.0);
  const double c = spec.micromodulus(), V = spec.node_volume(), dx = spec.dx;
  const auto stencil = to_host_vector(pd::make_stencil(dim, spec.m, spec.rule, spec.moment));
  // Bond i -> j acting on node `row` (= i): + block on the diagonal, - block on j.
  auto add_bond = [&](GO row, GO other) {
    const GO di = grid.ix(other) - grid.ix(row), dj = grid.iy(other) - grid.iy(row);
    if (di == 0 && dj == 0) return;
    const double beta = offset_beta(spec, stencil, di, dj);
    if (beta <= 0.0) return;
    const double r = std::sqrt(double(di * di + dj * dj)) * dx;
    const double ex = double(di) * dx / r, ey = double(dj) * dx / r;
    auto e = [&](int a) { return a == 0 ? ex : ey; };
    const double k = c * beta * V * V / r * bond_factor(row, other);
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) {
        K.at(row * dim + a, row * dim + b) += k * e(a) * e(b);
        K.at(row * dim + a, other * dim + b) -= k * e(a) * e(b);
      }
  };
  for (GO i = 0; i < N; ++i)
    for (GO j = 0; j < N; ++j) {
      if (!complement && spec.is_pd(i)) add_bond(i, j);
      // A FEM row's complement bonds: PD nodes j whose horizon holds i.
      if (complement && !spec.is_pd(i) && spec.is_pd(j)) add_bond(i, j);
    }
  // Elements: every cell with a FEM node, its terms in the rows of its FEM nodes
  // (coupled) or of its PD nodes (complement).
  const fem::ElementMatrix Ke = spec.element();
  const GO ncy = dim == 1 ? 1 : grid.ny - 1;
  for (GO cj = 0; cj < ncy; ++cj)
    for (GO ci = 0; ci + 1 < grid.nx; ++ci) {
      std::vector<GO> nodes;
      for (int by = 0; by < (dim == 1 ? 1 : 2); ++by)
        for (int bx = 0; bx < 2; ++bx) nodes.push_back(grid.node(ci + bx, cj + by));
      bool any_fem = false;
      for (GO g : nodes) any_fem = any_fem || !spec.is_pd(g);
      if (!any_fem) continue;
      for (size_t a = 0; a < nodes.size(); ++a) {
        if (spec.is_pd(nodes[a]) != complement) continue;
        for (size_t b = 0; b < nodes.size(); ++b)
          for (int r = 0; r < dim; ++r)
            for (int s = 0; s < dim; ++s)
              K.at(nodes[a] * dim + r, nodes[b] * dim + s) += Ke.k[dim * a + r][dim * b + s];
      }
    }
  return K;
}

DenseMatrix dense_lps_rows(const PlateSpec& spec, const std::function<double(GO, GO)>& bond_factor) {
  const GridDesc grid = spec.grid();
  const int dim = spec.dim;
  const GO N = grid.num_nodes();
  DenseMatrix K = dense_rows(spec, false, bond_factor);  // FEM rows; PD rows replaced below
  const double V = spec.node_volume(), dx = spec.dx;
  const pd::LpsMaterial mat = spec.lps();
  const auto stencil = to_host_vector(pd::make_stencil(dim, spec.m, spec.rule, spec.moment));
  // Each partner j of node i inside the grid: f(j, r, beta, unit vector).
  auto for_each_partner = [&](GO i, auto&& f) {
    for (const pd::StencilEntry& e : stencil) {
      const GO a = grid.ix(i) + e.di, b = grid.iy(i) + e.dj;
      if (a < 0 || a >= grid.nx || b < 0 || b >= grid.ny) continue;
      const double r = std::sqrt(double(e.di * e.di + e.dj * e.dj)) * dx;
      const double n[2] = {double(e.di) * dx / r, double(e.dj) * dx / r};
      f(grid.node(a, b), r, offset_beta(spec, stencil, e.di, e.dj), n);
    }
  };
  std::vector<double> m(size_t(N), 0.0), theta(size_t(N), 0.0), u(size_t(N * dim), 0.0);
  for (GO i = 0; i < N; ++i)
    for_each_partner(i, [&](GO, double r, double beta, const double*) { m[size_t(i)] += beta * V * r; });  // w r^2
  auto extension = [&](GO i, GO j, const double* n) {
    double e = 0;
    for (int a = 0; a < dim; ++a) e += n[a] * (u[size_t(j * dim + a)] - u[size_t(i * dim + a)]);
    return e;
  };
  for (GO c = 0; c < N * dim; ++c) {
    std::fill(u.begin(), u.end(), 0.0);
    u[size_t(c)] = 1.0;
    for (GO i = 0; i < N; ++i) {
      double sum = 0;
      for_each_partner(i, [&](GO j, double, double beta, const double* n) {
        sum += bond_factor(i, j) * beta * V * extension(i, j, n);  // w r e, w = 1 / r
      });
      theta[size_t(i)] = double(mat.theta_factor) * sum / m[size_t(i)];
    }
    for (GO i = 0; i < N; ++i) {
      if (!spec.is_pd(i)) continue;
      double F[2] = {0, 0};
      for_each_partner(i, [&](GO j, double r, double beta, const double* n) {
        const double w = 1 / r, e = extension(i, j, n);
        const double t_ij = mat.A / m[size_t(i)] * w * r * theta[size_t(i)] + mat.B / m[size_t(i)] * w * e;
        const double t_ji = mat.A / m[size_t(j)] * w * r * theta[size_t(j)] + mat.B / m[size_t(j)] * w * e;
        for (int a = 0; a < dim; ++a) F[a] += bond_factor(i, j) * beta * V * (t_ij + t_ji) * n[a];
      });
      for (int a = 0; a < dim; ++a) K.at(i * dim + a, c) = -V * F[a];
    }
  }
  return K;
}

std::vector<double> test_field(const GridDesc& grid) {
  std::vector<double> u(size_t(grid.num_nodes() * grid.dim));
  for (GO g = 0; g < grid.num_nodes(); ++g) {
    const double x = grid.x(g), y = grid.y(g);
    u[size_t(g * grid.dim)] = 1e-3 * (std::sin(1.3 * x + 0.4) + 0.3 * std::cos(2.1 * y)) + 0.01;
    if (grid.dim == 2) u[size_t(g * 2 + 1)] = 1e-3 * std::cos(0.7 * x - 1.9 * y) * std::exp(0.2 * x);
  }
  return u;
}

DeviceView<double*> on_columns(const ColumnLayout& cols, int dim, const std::vector<double>& global) {
  const std::vector<GO> ghosts = to_host_vector(cols.ghosts);
  std::vector<double> local(size_t(cols.num_columns() * dim));
  for (LO lc = 0; lc < cols.num_columns(); ++lc)
    for (int c = 0; c < dim; ++c) local[size_t(lc * dim + c)] = global[size_t(column_node(cols, ghosts, lc) * dim + c)];
  return to_device("direct::u_col", local);
}

}  // namespace fempd::direct
