// 3D state-based (LPS) rows (kokkos_kernels/lps_rows.hpp, d = 3, A = 3 K - 5 mu,
// B = 15 mu: lps_law.hpp) against independent expectations:
// - a direct evaluation of the LPS force from its formulas (weighted volume,
//   dilatation, force state, force density) on a coupled grid with a non-integer
//   horizon ratio, and the six rigid-body modes annihilated by every row;
// - at nu = 1/4 (A = 0) the bond-based rows times m_continuum / m, m_continuum =
//   pi delta^4 (w = 1 / r);
// - on a quadratic field, with moment-matched weights, Navier's operator at nu = 0.3
//   in every row whose partners' horizons are whole, PD and FEM alike;
// - the matrix-free operator (lps_matrix_free.cpp) and its force across a plane
//   against the assembled rows, coupled and complement;
// - with a material zone, the direct evaluation with each node's state scaled by
//   its node's modulus.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "kokkos_kernels/equilibrium_kernels.hpp"
#include "kokkos_kernels/kernel_error.hpp"
#include "kokkos_kernels/lps_law.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "kokkos_kernels/ordered_apply.hpp"
#include "kokkos_kernels/rigid_body_modes.hpp"
#include "linalg/linear_system.hpp"
#include "model/model.hpp"
#include "rows_3d_support.hpp"
#include "test_support.hpp"

using namespace fempd;
using pd::PartialVolumeRule;
using test3d::make_problem;
using test3d::Problem3D;

namespace {

// A 3D problem with state-based rows of Poisson ratio nu (make_problem's E).
Problem3D lps_problem(GO nx, GO ny, GO nz, double m, bool moment, double nu, const test3d::RegionOf& is_pd,
                      CouplingRule rule = kCoupledRule, PartialVolumeRule pv = PartialVolumeRule::HHB) {
  Problem3D p = make_problem(nx, ny, nz, m, moment, is_pd, rule);
  if (pv != p.rule) {
    p.rule = pv;
    p.in.stencil = pd::make_stencil(3, m, pv, moment);
    p.in.families = pd::build_neighbor_list(p.grid, p.in.n0, p.in.n_owned, p.in.owned_is_pd, p.in.stencil);
  }
  p.nu = nu;
  p.in.hex8 = fem::hex8_table(fem::hex8_element(p.E, nu, p.grid.dx));
  p.in.force_model = pd::ForceModel::StateBased;
  p.in.lps = pd::lps_material_3d(p.E, nu);
  return p;
}

// The LPS force density on the whole grid (every node a material point), from the
// formulas of lps_law.hpp with w = 1 / r: m_i = sum beta V r (broken bonds
// included), theta_i = (3 / m_i) sum mu beta V e_ij, F_i = sum mu beta V (t_ij + t_ji)
// n_ij; mu(i, j) is 1 for an intact bond and 0 for a broken one; scale(g) node g's
// modulus scale (material zones: its force state is s_g times the base one's).
struct DirectLps3D {
  GridDesc grid;
  double V, A, B;
  std::vector<pd::StencilEntry> st;
  std::function<double(GO, GO)> mu;
  std::vector<double> m, theta;
  std::function<double(GO)> scale = [](GO) { return 1.0; };

  template <class F>
  void for_each_bond(GO g, const std::function<double(GO, int)>& u, F&& f) const {
    const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
    for (const pd::StencilEntry& e : st) {
      if (!grid.inside(i + e.di, j + e.dj, k + e.dk)) continue;
      const GO q = grid.node(i + e.di, j + e.dj, k + e.dk);
      const double r = e.s * grid.dx, n[3] = {e.di * grid.dx / r, e.dj * grid.dx / r, e.dk * grid.dx / r};
      double ext = 0;
      for (int a = 0; a < 3; ++a) ext += n[a] * (u(q, a) - u(g, a));
      f(q, r, e.beta, n, ext);
    }
  }
  void dilatations(const std::function<double(GO, int)>& u) {
    const GO N = grid.num_nodes();
    m.assign(size_t(N), 0.0);
    theta.assign(size_t(N), 0.0);
    for (GO g = 0; g < N; ++g) {
      for_each_bond(g, u, [&](GO q, double r, double beta, const double*, double ext) {
        m[size_t(g)] += beta * V * r;
        theta[size_t(g)] += mu(g, q) * beta * V * ext;
      });
      theta[size_t(g)] *= 3.0 / m[size_t(g)];
    }
  }
  std::array<double, 3> force(GO g, const std::function<double(GO, int)>& u) const {
    std::array<double, 3> F{};
    for_each_bond(g, u, [&](GO q, double r, double beta, const double* n, double ext) {
      const double w = 1 / r;
      const double t_gq = scale(g) * (A / m[size_t(g)] * w * r * theta[size_t(g)] + B / m[size_t(g)] * w * ext);
      const double t_qg = scale(q) * (A / m[size_t(q)] * w * r * theta[size_t(q)] + B / m[size_t(q)] * w * ext);
      for (int a = 0; a < 3; ++a) F[size_t(a)] += mu(g, q) * beta * V * (t_gq + t_qg) * n[a];
    });
    return F;
  }
};

double wavy(const GridDesc& g, GO node, int a) {
  const double x = g.x(node), y = g.y(node), z = g.z(node);
  if (a == 0) return 0.01 * std::sin(7 * x + 3 * y - 2 * z) + 0.02 * x * y;
  if (a == 1) return 0.01 * std::cos(4 * x - 9 * y + 5 * z) - 0.01 * x * z;
  return 0.01 * std::sin(2 * x + 5 * y + 8 * z) + 0.03 * y * y;
}

// The entries of the rows of `nodes` that this rank owns, (global row dof, global column dof) -> value.
std::map<std::pair<GO, GO>, double> rows_of(const Problem3D& p, const CoupledRows& rows, const std::set<GO>& nodes) {
  const auto row_ptr = to_host_vector(rows.csr.row_ptr);
  const auto col = to_host_vector(rows.csr.col);
  const auto val = to_host_vector(rows.csr.val);
  const auto ghosts = to_host_vector(rows.columns.ghosts);
  std::map<std::pair<GO, GO>, double> out;
  for (GO r = 0; r < p.own.count * 3; ++r) {
    if (!nodes.count(p.own.first + r / 3)) continue;
    for (size_t q = row_ptr[size_t(r)]; q < row_ptr[size_t(r) + 1]; ++q)
      out[{p.own.first * 3 + r, test3d::column_node(p, ghosts, col[q] / 3) * 3 + col[q] % 3}] += val[q];
  }
  return out;
}

}  // namespace

// K u = -V F(u) on every PD row of a coupled grid (PD for i <= 5, so the region
// meets the grid's faces, where horizons are cut and theta_i's own term is not zero,
// and holds rows whose partners' horizons are whole), FA weights, m = 1.4, nu = 0.3;
// and every row, PD or FEM, annihilates the six rigid-body modes.
TEST(LpsRows3D, PdRowsEqualADirectEvaluationOfTheStateBasedForce) {
  const Problem3D p = lps_problem(11, 10, 9, 1.4, false, 0.3, [](GO i, GO, GO) { return i <= 5; }, kCoupledRule,
                                  PartialVolumeRule::FullArea);
  const CoupledRows rows = assemble_coupled_rows(p.in);
  const double E = p.E, nu = 0.3, mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  DirectLps3D direct{p.grid, p.in.node_volume, 3 * K - 5 * mu, 15 * mu, to_host_vector(p.in.stencil),
                     [](GO, GO) { return 1.0; }, {}, {}};
  const auto u = [&](GO n, int a) { return wavy(p.grid, n, a); };
  direct.dilatations(u);
  std::vector<double> term;
  const std::vector<double> Ku = test3d::apply_rows(p, rows, u, &term);
  int pd_rows = 0, whole_rows = 0;
  const int R2 = 2 * pd::stencil_radius(p.m);
  for (GO n = 0; n < p.own.count; ++n) {
    const GO g = p.own.first + n;
    if (!p.region[size_t(g)]) continue;
    const std::array<double, 3> F = direct.force(g, u);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(Ku[size_t(3 * n + a)], -p.in.node_volume * F[size_t(a)], 1e-11 * term[size_t(3 * n + a)])
          << "node " << g << " component " << a;
    ++pd_rows;
    const GridDesc& gr = p.grid;
    whole_rows += gr.ix(g) >= R2 && gr.iy(g) >= R2 && gr.iy(g) + R2 < gr.ny && gr.iz(g) >= R2 && gr.iz(g) + R2 < gr.nz;
  }
  EXPECT_GT(plain_sum_over_ranks(double(pd_rows), MPI_COMM_WORLD), 500.0);
  EXPECT_GT(plain_sum_over_ranks(double(whole_rows), MPI_COMM_WORLD), 1.0);
  for (int k = 0; k < 6; ++k) {
    std::vector<double> scale;
    const std::vector<double> Kv =
        test3d::apply_rows(p, rows, [&](GO n, int a) { return rigid_body_mode(p.grid, n, a, k); }, &scale);
    for (size_t r = 0; r < Kv.size(); ++r) EXPECT_LE(std::fabs(Kv[r]), 1e-11 * scale[r]) << "mode " << k << " row " << r;
  }
}

// Material zones in 3D: a zone of three times the modulus whose x face lies between
// grid planes and whose z face lies between others, across the PD region. Each node's
// state takes the mean scale of the eight cells around it (at their centres):
// K u = -V F with the direct evaluation's t_gq times s_g.
TEST(LpsRows3D, ZonedRowsGiveEachNodesStateItsOwnModulus) {
  Problem3D p = lps_problem(11, 10, 9, 1.4, false, 0.3, [](GO i, GO, GO) { return i <= 6; }, kCoupledRule,
                            PartialVolumeRule::FullArea);
  const GridDesc& gr = p.grid;
  const double x_face = gr.x0 + 3.3 * gr.dx, z_face = gr.z0 + 4.2 * gr.dx;
  p.in.zones.boxes = to_device("zone", std::vector<Box>{{-1.0, x_face, -1.0, 1.0, z_face, 1.0}});
  p.in.zones.scale = to_device("zone_scale", std::vector<double>{3.0});
  const CoupledRows rows = assemble_coupled_rows(p.in);
  auto node_scale = [&](GO g) {
    double sum = 0;
    int cells = 0;
    for (GO ck = gr.iz(g) - 1; ck <= gr.iz(g); ++ck)
      for (GO cj = gr.iy(g) - 1; cj <= gr.iy(g); ++cj)
        for (GO ci = gr.ix(g) - 1; ci <= gr.ix(g); ++ci) {
          if (ci < 0 || cj < 0 || ck < 0 || ci >= gr.nx - 1 || cj >= gr.ny - 1 || ck >= gr.nz - 1) continue;
          const double x = gr.x0 + gr.dx * (double(ci) + 0.5), z = gr.z0 + gr.dx * (double(ck) + 0.5);
          sum += x < x_face && z > z_face ? 3.0 : 1.0;
          ++cells;
        }
    return sum / cells;
  };
  const double E = p.E, nu = 0.3, mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  DirectLps3D direct{p.grid, p.in.node_volume, 3 * K - 5 * mu, 15 * mu, to_host_vector(p.in.stencil),
                     [](GO, GO) { return 1.0; }, {}, {}, node_scale};
  const auto u = [&](GO n, int a) { return wavy(p.grid, n, a); };
  direct.dilatations(u);
  DirectLps3D one = direct;
  one.scale = [](GO) { return 1.0; };
  std::vector<double> term;
  const std::vector<double> Ku = test3d::apply_rows(p, rows, u, &term);
  int pd_rows = 0, zoned_rows = 0;
  for (GO n = 0; n < p.own.count; ++n) {
    const GO g = p.own.first + n;
    if (!p.region[size_t(g)]) continue;
    const std::array<double, 3> F = direct.force(g, u), F1 = one.force(g, u);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(Ku[size_t(3 * n + a)], -p.in.node_volume * F[size_t(a)], 1e-11 * term[size_t(3 * n + a)])
          << "node " << g << " component " << a;
    ++pd_rows;
    zoned_rows += std::fabs(F1[0] - F[0]) > 1e-3 * std::fabs(F1[0]);  // rows the zone changes
  }
  EXPECT_GT(plain_sum_over_ranks(double(pd_rows), MPI_COMM_WORLD), 600.0);
  EXPECT_GT(plain_sum_over_ranks(double(zoned_rows), MPI_COMM_WORLD), 100.0);
  EXPECT_DOUBLE_EQ(node_scale(gr.node(3, 4, 4)), 1.5);  // two of its eight cells in the zone
}

// With A = 3 K - 5 mu = 0 (nu = 1/4) an LPS row is its pair term, (30 mu / m) beta V^2
// / r per bond, and the bond-based row's is c beta V^2 / r with c = 12 E / (pi
// delta^4) = 30 mu / (pi delta^4): their ratio is pi delta^4 / m_i. The rows whose
// partners' horizons are whole have m_i = m of the bulk, which PA-HHB makes differ
// from the continuum's.
TEST(LpsRows3D, AtTheBondBasedPoissonRatioBulkRowsAreTheBondRowsTimesTheMomentRatio) {
  const auto all = test3d::all_pd;
  const Problem3D lps = lps_problem(10, 10, 10, 1.4, false, 0.25, all);
  const Problem3D bond = make_problem(10, 10, 10, 1.4, false, all);
  const GridDesc& g = lps.grid;
  const int R2 = 2 * pd::stencil_radius(lps.m);
  std::set<GO> bulk;
  for (GO n = 0; n < g.num_nodes(); ++n)
    if (g.ix(n) >= R2 && g.ix(n) + R2 < g.nx && g.iy(n) >= R2 && g.iy(n) + R2 < g.ny && g.iz(n) >= R2 &&
        g.iz(n) + R2 < g.nz)
      bulk.insert(n);
  ASSERT_EQ(bulk.size(), 8u);
  double m_bulk = 0;
  for (const pd::StencilEntry& e : to_host_vector(lps.in.stencil)) m_bulk += e.beta * lps.in.node_volume * e.s * g.dx;
  const double delta = lps.m * g.dx, ratio = M_PI * std::pow(delta, 4) / m_bulk;
  EXPECT_GT(std::fabs(ratio - 1.0), 1e-3) << "the check must tell the two normalisations apart";
  const auto K_lps = rows_of(lps, assemble_coupled_rows(lps.in), bulk);
  const auto K_bond = rows_of(bond, assemble_coupled_rows(bond.in), bulk);
  double scale = 0;
  for (const auto& [key, v] : K_bond) scale = std::max(scale, std::fabs(v));
  for (const auto& [key, v] : K_lps) {
    const auto it = K_bond.find(key);
    EXPECT_NEAR(v, ratio * (it == K_bond.end() ? 0.0 : it->second), 1e-13 * scale);
  }
  for (const auto& [key, v] : K_bond) EXPECT_TRUE(K_lps.count(key)) << "bond entry missing from the LPS row";
  int owned_bulk = 0;
  for (GO n : bulk) owned_bulk += n >= lps.own.first && n < lps.own.first + lps.own.count;
  EXPECT_EQ(plain_sum_over_ranks(double(owned_bulk), MPI_COMM_WORLD), 8.0);
  EXPECT_EQ(K_lps.size() > 0, owned_bulk > 0);
}

// On u_a = H_abc x_b x_c / 2 every row whose partners' horizons are whole gives
// (K u)_i = -V (mu lap u + (lambda + mu) grad div u)_a at nu = 0.3, with
// moment-matched weights: theta is div u exactly there, and the pair term's fourth
// moments are the continuum's (as for bond-based rows: test_rows_3d.cpp). FEM rows
// (hexahedra, exact on quadratics away from the region) and PD rows alike. PA-HHB
// misses it visibly.
TEST(LpsRows3D, RowsWithWholeNeighbourhoodsAreNaviersOnQuadraticFields) {
  const test3d::QuadraticField field;
  for (const bool moment : {true, false}) {
    SCOPED_TRACE(moment ? "moment" : "hhb");
    const double nu = 0.3;
    const Problem3D p = lps_problem(13, 13, 13, 1.4, moment, nu, [](GO i, GO, GO) { return i <= 6; });
    const GridDesc& g = p.grid;
    const double mu = p.E / (2 * (1 + nu)), lambda = p.E * nu / ((1 + nu) * (1 - 2 * nu)), V = p.in.node_volume;
    const std::array<double, 3> navier = field.navier(mu, lambda);
    const double scale = V * std::sqrt(navier[0] * navier[0] + navier[1] * navier[1] + navier[2] * navier[2]);
    const auto u = [&](GO node, int a) { return field(g, node, a); };
    const std::vector<double> Ku = test3d::apply_rows(p, assemble_coupled_rows(p.in), u);
    const int R2 = 2 * pd::stencil_radius(p.m);
    double worst_pd = 0, worst_fem = 0;
    int pd_rows = 0, fem_rows = 0;
    for (GO n = 0; n < p.own.count; ++n) {
      const GO c = p.own.first + n;
      const bool whole = g.ix(c) >= R2 && g.ix(c) + R2 < g.nx && g.iy(c) >= R2 && g.iy(c) + R2 < g.ny &&
                         g.iz(c) >= R2 && g.iz(c) + R2 < g.nz;
      if (!whole) continue;
      double err = 0;
      for (int a = 0; a < 3; ++a) err = std::max(err, std::fabs(Ku[size_t(3 * n + a)] + V * navier[size_t(a)]) / scale);
      if (p.region[size_t(c)]) worst_pd = std::max(worst_pd, err), ++pd_rows;
      else worst_fem = std::max(worst_fem, err), ++fem_rows;
    }
    EXPECT_EQ(plain_sum_over_ranks(double(pd_rows + fem_rows), MPI_COMM_WORLD), 125.0);
    const double pd_max = max_over_ranks(worst_pd, MPI_COMM_WORLD), fem_max = max_over_ranks(worst_fem, MPI_COMM_WORLD);
    EXPECT_LT(fem_max, 1e-12);
    if (moment) {
      EXPECT_LT(pd_max, 1e-12);
    } else {
      EXPECT_GT(pd_max, 1e-3) << "PA-HHB should miss the continuum";
    }
  }
}

// The matrix-free state-based operator against the assembled rows applied in global
// column order (ordered_apply), coupled and complement, and the force across planes
// x = cut from both.
TEST(LpsRows3D, MatrixFreeApplyEqualsTheAssembledRows) {
  for (const CouplingRule rule : {kCoupledRule, kComplementRule}) {
    SCOPED_TRACE(rule.complement() ? "complement" : "coupled");
    const Problem3D p = lps_problem(12, 9, 8, 1.4, true, 0.3, [](GO i, GO j, GO) { return i >= 3 && i <= 7 && j >= 2; },
                                    rule);
    const CoupledRows rows = assemble_coupled_rows(p.in);
    const MatrixFreeRows op = make_matrix_free_rows(p.in);
    const GO n_dofs = 3 * p.own.count;
    DeviceView<double*> u("u", size_t(n_dofs));
    auto hu = Kokkos::create_mirror_view(u);
    for (GO n = 0; n < p.own.count; ++n)
      for (int a = 0; a < 3; ++a) hu(3 * n + a) = wavy(p.grid, p.own.first + n, a);
    Kokkos::deep_copy(u, hu);
    const ColumnImporter assembled_cols(MPI_COMM_WORLD, 3, p.grid.num_nodes(), rows.columns);
    const ColumnImporter free_cols(MPI_COMM_WORLD, 3, p.grid.num_nodes(), op.columns);
    const auto u_rows = assembled_cols.to_columns(u), u_free = free_cols.to_columns(u);
    DeviceView<double*> f_rows("f_rows", size_t(n_dofs)), f_free("f_free", size_t(n_dofs));
    ordered_apply(rows, 3, u_rows, f_rows);
    matrix_free_apply(op, u_free, f_free);
    const auto a = to_host_vector(f_rows), b = to_host_vector(f_free);
    double scale = 0;
    for (double v : a) scale = std::max(scale, std::fabs(v));
    scale = max_over_ranks(scale, MPI_COMM_WORLD);
    EXPECT_GT(scale, 0.0);
    for (size_t d = 0; d < a.size(); ++d) EXPECT_NEAR(b[d], a[d], 1e-13 * scale) << "dof " << d;
    const double reach = 2.0 * (p.m + 1.0) * p.grid.dx;
    for (const double cut : {p.grid.x(3) - 0.05, p.grid.x(5) + 0.05, p.grid.x(7) + 0.05})
      for (const bool pd_rows : {false, true})
        for (int comp = 0; comp < 3; ++comp) {
          const DoubleDouble from_rows = crossing_force(p.grid, rows, p.in.owned_is_pd, pd_rows, u_rows, cut, reach, comp);
          const DoubleDouble free = matrix_free_crossing_force(op, pd_rows, u_free, cut, reach, comp);
          EXPECT_NEAR(free.hi + free.lo, from_rows.hi + from_rows.lo, 1e-13 * scale) << "cut " << cut << " comp " << comp;
        }
  }
}

// A pre-crack through the thickness of a coupled slab (scene key cracks, through
// build_families and the bond window across ranks): its bonds leave the pair force
// and both ends' dilatations, on every PD row, against the direct evaluation with
// mu = 0 on the bonds whose x-y projection crosses the segment; the stored rows and
// the matrix-free operator agree.
TEST(LpsRows3D, APreCrackLeavesThePairForceAndBothEndsDilatations) {
  const std::string yaml = R"(
domain: {dimension: 3, x: [0, 3], y: [0, 3], z: [0, 1.25], spacing: 0.25}
material: {E: 2, nu: 0.3}
regions: {pd: [{x: [0.5, 3], y: [0.5, 2.5], z: [0, 1.25]}]}
peridynamics: {m: 1.5, model: lps, partial_volume: fa}
cracks: [{segment: [[0.9, 1.625], [2.2, 1.625]]}]
job: {type: imposed_displacement, matrix_free: false, displacement: {u: "0", v: "0", w: "0"}}
)";
  const Model model = build_model(testkit::scene_from(yaml), testkit::world());
  const Families families = build_families(model, testkit::world());
  ASSERT_FALSE(families.window.empty());
  const GridDesc& g = model.grid;
  auto crosses = [&](GO a, GO b) {
    const double ya = g.y(a), yb = g.y(b);
    if ((ya < 1.625) == (yb < 1.625)) return false;
    const double x = g.x(a) + (g.x(b) - g.x(a)) * (1.625 - ya) / (yb - ya);
    return x >= 0.9 && x <= 2.2;
  };
  const auto stencil = to_host_vector(pd::make_stencil(3, 1.5, PartialVolumeRule::FullArea));
  long long crossing_pairs = 0;  // (PD node, family member) pairs, as families.broken_bonds counts
  for (GO n = 0; n < g.num_nodes(); ++n) {
    if (g.x(n) < 0.5 - 1e-9 || g.y(n) < 0.5 - 1e-9 || g.y(n) > 2.5 + 1e-9) continue;
    for (const pd::StencilEntry& e : stencil)
      if (g.inside(g.ix(n) + e.di, g.iy(n) + e.dj, g.iz(n) + e.dk))
        crossing_pairs += crosses(n, g.node(g.ix(n) + e.di, g.iy(n) + e.dj, g.iz(n) + e.dk));
  }
  EXPECT_GT(crossing_pairs, 200);  // 280: 30 straight, 60 x-y diagonal and 50 y-z diagonal bonds, from both ends
  EXPECT_EQ(families.broken_bonds, crossing_pairs);
  const double E = 2, nu = 0.3, mu = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  DirectLps3D direct{g, std::pow(0.25, 3), 3 * K - 5 * mu, 15 * mu,
                     stencil,
                     [&](GO a, GO b) { return crosses(a, b) ? 0.0 : 1.0; }, {}, {}};
  const auto u = [&](GO n, int a) { return wavy(g, n, a); };
  direct.dilatations(u);
  const CoupledRowsInput in = rows_input(model, families);
  const CoupledRows rows = assemble_coupled_rows(in);
  const MatrixFreeRows op = make_matrix_free_rows(in);
  const GO n_dofs = model.owned_dofs();
  DeviceView<double*> uv("u", size_t(n_dofs));
  auto hu = Kokkos::create_mirror_view(uv);
  for (GO n = 0; n < model.owned.count; ++n)
    for (int a = 0; a < 3; ++a) hu(3 * n + a) = u(model.owned.first + n, a);
  Kokkos::deep_copy(uv, hu);
  const ColumnImporter rows_cols(testkit::world(), 3, model.num_nodes(), rows.columns);
  const ColumnImporter free_cols(testkit::world(), 3, model.num_nodes(), op.columns);
  DeviceView<double*> f_rows("f_rows", size_t(n_dofs)), f_free("f_free", size_t(n_dofs));
  ordered_apply(rows, 3, rows_cols.to_columns(uv), f_rows);
  matrix_free_apply(op, free_cols.to_columns(uv), f_free);
  const auto a = to_host_vector(f_rows), b = to_host_vector(f_free);
  const auto is_pd = to_host_vector(model.owned_is_pd);
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::fabs(v));
  scale = max_over_ranks(scale, testkit::world());
  int pd_rows = 0;
  for (GO n = 0; n < model.owned.count; ++n) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[size_t(3 * n + c)], a[size_t(3 * n + c)], 1e-13 * scale);
    if (!is_pd[size_t(n)]) continue;
    ++pd_rows;
    const std::array<double, 3> F = direct.force(model.owned.first + n, u);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a[size_t(3 * n + c)], -direct.V * F[size_t(c)], 1e-12 * scale) << "node " << model.owned.first + n;
  }
  EXPECT_GT(plain_sum_over_ranks(double(pd_rows), testkit::world()), 500.0);
  // The crack matters: a face node's force with the bonds intact differs by far more.
  DirectLps3D intact = direct;
  intact.mu = [](GO, GO) { return 1.0; };
  intact.dilatations(u);
  const GO face = g.node(6, 6, 2);  // (1.5, 1.5, 0.5): just below the crack
  EXPECT_GT(std::fabs(intact.force(face, u)[1] - direct.force(face, u)[1]), 1e-2 * std::fabs(direct.force(face, u)[1]));
}

// In 3D a state-based row's box holds 17^3 blocks (stencil radius 4, m <= 3): a
// larger horizon is refused with the kernels' error, on every rank.
TEST(LpsRows3D, HorizonsBeyondTheRowBoxAreRefused) {
  const Problem3D p = lps_problem(5, 5, 5, 3.6, false, 0.3, test3d::all_pd);
  EXPECT_THROW(assemble_coupled_rows(p.in), KernelError);
}
