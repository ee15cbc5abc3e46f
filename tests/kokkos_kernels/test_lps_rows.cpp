// The state-based (LPS) rows (kokkos_kernels/lps_rows.hpp) against two independent
// expectations: the bond-based rows they must reduce to at nu = 1/3 (plane stress)
// and 1/4 (plane strain), and a direct evaluation of the LPS force of lps_law.hpp,
// written here from the formulas (dilatation, force state, force density) rather
// than from the stiffness, on a coupled grid with a non-integer horizon ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "equilibrium_kernels.hpp"
#include "linalg/linear_system.hpp"
#include "lps_rows.hpp"
#include "matrix_free.hpp"
#include "ordered_apply.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

using Matrix = std::map<std::pair<GO, GO>, double>;

std::string plate(int n, const std::string& plane, double nu, const std::string& model, const std::string& extra) {
  char nu_text[32];
  std::snprintf(nu_text, sizeof nu_text, "%.17g", nu);  // 1/3 exactly enough for A = 0 to round-off
  return "domain: {dimension: 2, x: [0, " + std::to_string(n - 1) + "], y: [0, " + std::to_string(n - 1) +
         "], spacing: 1}\n"
         "material: {E: 2.5, nu: " + std::string(nu_text) + ", thickness: 0.7, plane: " + plane + "}\n"
         "regions: {pd: all}\n"
         "peridynamics: {m: 3, model: " + model + ", partial_volume: hhb}\n" + extra +
         "job: {type: imposed_displacement, matrix_free: false, displacement: {u: \"0\", v: \"0\"}}\n";
}

Matrix matrix_of(const std::string& yaml) {
  const Model model = build_model(testkit::scene_from(yaml), testkit::world());
  return testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, model.dim(), testkit::world());
}

double entry(const Matrix& K, GO r, GO c) {
  const auto it = K.find({r, c});
  return it == K.end() ? 0.0 : it->second;
}

}  // namespace

// With A = 2 kappa - 4 mu = 0 the LPS row is its pair term, (16 mu / m) beta V^2 / r per
// bond, and the bond-based row's is c beta V^2 / r with c = 24 mu / (pi t delta^3)
// (bond_law.hpp): their ratio is m_continuum / m_i, m_continuum = 2 pi t delta^3 / 3
// (w = 1 / r). Rows whose partners' horizons are whole have m_i = m of the bulk.
TEST(LpsRows, AtTheBondBasedPoissonRatioInteriorRowsAreTheBondRowsTimesTheMomentRatio) {
  const int n = 21;  // stencil radius 4: nodes 8..12 have whole two-horizon neighbourhoods
  for (const auto& [plane, nu] : {std::pair<std::string, double>{"stress", 1.0 / 3.0}, {"strain", 0.25}}) {
    SCOPED_TRACE(plane);
    const Matrix lps = matrix_of(plate(n, plane, nu, "lps", ""));
    const Matrix bond = matrix_of(plate(n, plane, nu, "bond", ""));
    // m of the bulk from the stencil: sum beta V r (w r^2 with w = 1 / r), V = t dx^2.
    const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                        pd::make_stencil(2, 3.0, pd::PartialVolumeRule::HHB));
    double m_bulk = 0;
    for (size_t s = 0; s < st.extent(0); ++s) m_bulk += st(s).beta * 0.7 * st(s).s;
    const double ratio = 2.0 * M_PI * 0.7 * 27.0 / 3.0 / m_bulk;
    EXPECT_GT(std::fabs(ratio - 1.0), 1e-3) << "the check must tell the two normalisations apart";
    int rows_checked = 0;
    for (GO j = 8; j <= 12; ++j)
      for (GO i = 8; i <= 12; ++i) {
        const GO g = i + n * j;
        for (int a = 0; a < 2; ++a) {
          const GO r = 2 * g + a;
          double scale = 0;
          for (const auto& [key, value] : bond)
            if (key.first == r) scale = std::max(scale, std::fabs(value));
          for (const auto& [key, value] : lps)
            if (key.first == r) {
              EXPECT_NEAR(value, ratio * entry(bond, r, key.second), 1e-13 * scale);
            }
          for (const auto& [key, value] : bond)
            if (key.first == r) {
              EXPECT_TRUE(lps.count(key)) << "bond entry missing from the LPS row";
            }
          ++rows_checked;
        }
      }
    EXPECT_EQ(rows_checked, 50);
  }
}

// K u = -V F(u) for the PD rows of a coupled grid, F evaluated from the LPS formulas
// on the whole grid (every node a material point), at nu = 0.2, plane strain,
// m = 2.5; and K annihilates rigid motions (translation and, in 2D, rotation) in
// every row. The PD region reaches the grid's edges, where horizons are cut and the
// theta_i term (zero for a whole horizon) is not, and holds rows whose partners'
// horizons are all whole (the kernel's bulk rows, summed without edge tests).
TEST(LpsRows, PdRowsEqualADirectEvaluationOfTheStateBasedForce) {
  for (int dim : {1, 2}) {
    SCOPED_TRACE("dim " + std::to_string(dim));
    const GO nx = dim == 1 ? 30 : 24, ny = dim == 1 ? 1 : 22;
    const double dx = 0.5, E = 3.0, nu = 0.2, t = 0.4, A = 0.6;
    const std::string yaml =
        dim == 1 ? "domain: {dimension: 1, x: [0, 14.5], spacing: 0.5}\n"
                   "material: {E: 3, area: 0.6}\n"
                   "regions: {pd: [{x: [0, 6]}]}\n"
                   "peridynamics: {m: 2.5, model: lps, partial_volume: fa}\n"
                   "job: {type: imposed_displacement, matrix_free: false, displacement: {u: \"0\"}}\n"
                 : "domain: {dimension: 2, x: [0, 11.5], y: [0, 10.5], spacing: 0.5}\n"
                   "material: {E: 3, nu: 0.2, thickness: 0.4, plane: strain}\n"
                   "regions: {pd: [{x: [0, 8], y: [3, 10.5]}]}\n"
                   "peridynamics: {m: 2.5, model: lps, partial_volume: fa}\n"
                   "job: {type: imposed_displacement, matrix_free: false, displacement: {u: \"0\", v: \"0\"}}\n";
    const Scene scene = testkit::scene_from(yaml);
    const Model model = build_model(scene, testkit::world());
    ASSERT_EQ(model.grid.nx, nx);
    const Matrix K = testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, dim, testkit::world());

    // The material constants of lps_law.hpp, from E and nu here.
    const double mu = E / (2 * (1 + nu)), lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
    const double Ac = dim == 1 ? E : 2 * (lambda + mu) - 4 * mu, Bc = dim == 1 ? 0.0 : 8 * mu;
    const double d = dim, V = dim == 1 ? A * dx : t * dx * dx;
    const auto st = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                        pd::make_stencil(dim, 2.5, pd::PartialVolumeRule::FullArea));
    const GO N = nx * ny;
    std::vector<double> u(N * dim);
    for (GO g = 0; g < N; ++g) {
      const double x = dx * double(g % nx), y = dx * double(g / nx);
      u[g * dim] = 0.01 * std::sin(0.7 * x + 0.3 * y) + 0.002 * x * y;
      if (dim == 2) u[g * dim + 1] = 0.01 * std::cos(0.4 * x - 0.9 * y) - 0.001 * x * x;
    }
    auto inside = [&](GO i, GO j) { return i >= 0 && i < nx && j >= 0 && j < ny; };
    std::vector<double> m(N, 0.0), theta(N, 0.0);
    for (GO g = 0; g < N; ++g) {
      const GO i = g % nx, j = g / nx;
      for (size_t s = 0; s < st.extent(0); ++s) {
        if (!inside(i + st(s).di, j + st(s).dj)) continue;
        const GO k = g + st(s).di + nx * st(s).dj;
        const double r = st(s).s * dx, w = 1 / r, n0 = st(s).di * dx / r, n1 = st(s).dj * dx / r;
        const double e = n0 * (u[k * dim] - u[g * dim]) + (dim == 2 ? n1 * (u[k * dim + 1] - u[g * dim + 1]) : 0.0);
        m[g] += w * st(s).beta * V * r * r;
        theta[g] += w * st(s).beta * V * r * e;
      }
      theta[g] *= d / m[g];
    }
    int pd_rows = 0, bulk_rows = 0;
    const GO R2 = 2 * pd::stencil_radius(2.5);
    for (GO g = 0; g < N; ++g) {
      const GO i = g % nx, j = g / nx;
      if (!model.regions.is_pd(g)) continue;
      bulk_rows += i >= R2 && i + R2 < nx && (dim == 1 || (j >= R2 && j + R2 < ny));
      double F[2] = {0, 0};
      for (size_t s = 0; s < st.extent(0); ++s) {
        if (!inside(i + st(s).di, j + st(s).dj)) continue;
        const GO k = g + st(s).di + nx * st(s).dj;
        const double r = st(s).s * dx, w = 1 / r, n0 = st(s).di * dx / r, n1 = st(s).dj * dx / r;
        const double e = n0 * (u[k * dim] - u[g * dim]) + (dim == 2 ? n1 * (u[k * dim + 1] - u[g * dim + 1]) : 0.0);
        const double t_gk = Ac / m[g] * w * r * theta[g] + Bc / m[g] * w * e;
        const double t_kg = Ac / m[k] * w * r * theta[k] + Bc / m[k] * w * e;
        F[0] += st(s).beta * V * (t_gk + t_kg) * n0;
        F[1] += st(s).beta * V * (t_gk + t_kg) * n1;
      }
      for (int a = 0; a < dim; ++a) {
        double Ku = 0, scale = 0, rigid_t[2] = {0, 0}, rigid_r = 0;
        for (const auto& [key, value] : K) {
          if (key.first != g * dim + a) continue;
          const GO c = key.second / dim;
          const int b = int(key.second % dim);
          Ku += value * u[key.second];
          scale += std::fabs(value) * std::fabs(u[key.second]);
          rigid_t[b] += value;  // u = 1 along axis b
          if (dim == 2) rigid_r += value * (b == 0 ? -dx * double(c / nx) : dx * double(c % nx));
        }
        EXPECT_NEAR(Ku, -V * F[a], 1e-12 * scale) << "node " << g << " component " << a;
        double max_entry = 0;
        for (const auto& [key, value] : K)
          if (key.first == g * dim + a) max_entry = std::max(max_entry, std::fabs(value));
        for (int b = 0; b < dim; ++b) EXPECT_NEAR(rigid_t[b], 0.0, 1e-12 * max_entry);
        EXPECT_NEAR(rigid_r, 0.0, 1e-12 * max_entry * nx * dx);
      }
      ++pd_rows;
    }
    EXPECT_GT(pd_rows, dim == 1 ? 10 : 30);
    EXPECT_GT(bulk_rows, dim == 1 ? 3 : 20);
    // A PD row reaches its partners' partners: twice the stencil's reach to each side.
    int stencil_reach = 0;
    for (size_t s = 0; s < st.extent(0); ++s) stencil_reach = std::max(stencil_reach, std::abs(st(s).di));
    const GO mid = dim == 1 ? 6 : 6 + nx * 8;
    GO reach = 0;
    for (const auto& [key, value] : K)
      if (key.first == mid * dim) reach = std::max<GO>(reach, std::abs(GO(key.second / dim % nx) - GO(mid % nx)));
    EXPECT_EQ(stencil_reach, 2);
    EXPECT_EQ(reach, 2 * stencil_reach);
  }
}

// The matrix-free state-based operator (lps_matrix_free.cpp) against the assembled
// rows applied in global column order (ordered_apply), coupled and complement, 1D and
// 2D, with the PD region at the grid's edge and in its bulk; and the force across a
// 1D transition from both.
TEST(LpsRows, MatrixFreeApplyEqualsTheAssembledRows) {
  for (int dim : {1, 2}) {
    SCOPED_TRACE("dim " + std::to_string(dim));
    const std::string yaml =
        dim == 1 ? "domain: {dimension: 1, x: [0, 29.5], spacing: 0.5}\n"
                   "material: {E: 3, area: 0.6}\n"
                   "regions: {pd: [{x: [0, 6]}, {x: [12, 20]}]}\n"
                   "peridynamics: {m: 2.5, model: lps, partial_volume: moment}\n"
                   "job: {type: imposed_displacement, displacement: {u: \"0\"}}\n"
                 : "domain: {dimension: 2, x: [0, 11.5], y: [0, 10.5], spacing: 0.5}\n"
                   "material: {E: 3, nu: 0.2, thickness: 0.4, plane: stress}\n"
                   "regions: {pd: [{x: [0, 8], y: [3, 10.5]}]}\n"
                   "peridynamics: {m: 3, model: lps, partial_volume: moment}\n"
                   "job: {type: imposed_displacement, displacement: {u: \"0\", v: \"0\"}}\n";
    const Model model = build_model(testkit::scene_from(yaml), testkit::world());
    const Families families = build_families(model, testkit::world());
    const GO n_dofs = model.owned_dofs();
    for (bool complement : {false, true}) {
      SCOPED_TRACE(complement ? "complement" : "coupled");
      const CoupledRowsInput in = rows_input(model, families, complement);
      const CoupledRows rows = assemble_coupled_rows(in);
      const MatrixFreeRows op = make_matrix_free_rows(in);
      DeviceView<double*> u("u", n_dofs);
      auto hu = Kokkos::create_mirror_view(u);
      for (GO n = 0; n < model.owned.count; ++n) {
        const GO g = model.owned.first + n;
        const double x = model.grid.x(g), y = model.grid.y(g);
        hu(n * dim) = 0.01 * std::sin(0.7 * x + 0.3 * y) + 0.002 * x * y;
        if (dim == 2) hu(n * dim + 1) = 0.01 * std::cos(0.4 * x - 0.9 * y) - 0.001 * x * x;
      }
      Kokkos::deep_copy(u, hu);
      const ColumnImporter assembled_cols(testkit::world(), dim, model.num_nodes(), rows.columns);
      const ColumnImporter free_cols(testkit::world(), dim, model.num_nodes(), op.columns);
      const auto u_rows = assembled_cols.to_columns(u), u_free = free_cols.to_columns(u);
      DeviceView<double*> f_rows("f_rows", n_dofs), f_free("f_free", n_dofs);
      ordered_apply(rows, dim, u_rows, f_rows);
      matrix_free_apply(op, u_free, f_free);
      const auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f_rows);
      const auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), f_free);
      double scale = 0;
      for (GO d = 0; d < n_dofs; ++d) scale = std::max(scale, std::fabs(a(d)));
      EXPECT_GT(plain_sum_over_ranks(scale, testkit::world()), 0.0);
      for (GO d = 0; d < n_dofs; ++d) EXPECT_NEAR(b(d), a(d), 1e-13 * scale) << "dof " << d;
      if (dim == 1 && !complement) {
        const double reach = model.row_reach();
        for (double cut : {6.25, 11.75, 20.25})
          for (bool pd_rows : {false, true}) {
            const DoubleDouble from_rows =
                crossing_force(model.grid, rows, model.owned_is_pd, pd_rows, u_rows, cut, reach, 0);
            const DoubleDouble free = matrix_free_crossing_force(op, pd_rows, u_free, cut, reach, 0);
            EXPECT_NEAR(free.hi + free.lo, from_rows.hi + from_rows.lo, 1e-13 * scale) << "cut " << cut;
          }
      }
    }
  }
}
