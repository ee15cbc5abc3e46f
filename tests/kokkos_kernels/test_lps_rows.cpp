// The state-based (LPS) rows (kokkos_kernels/lps_rows.hpp) against two independent
// expectations: the bond-based rows they must reduce to at nu = 1/3 (plane stress)
// and 1/4 (plane strain), and a direct evaluation of the LPS force of lps_law.hpp,
// written here from the formulas (dilatation, force state, force density) rather
// than from the stiffness, on a coupled grid with a non-integer horizon ratio; with
// material zones, the same evaluation with each node's force state scaled by its own
// node's modulus.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "kokkos_kernels/equilibrium_kernels.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "linalg/linear_system.hpp"
#include "kokkos_kernels/lps_rows.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "kokkos_kernels/ordered_apply.hpp"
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

// The LPS force density of lps_law.hpp on a whole grid (every node a material
// point), written from the formulas - dilatation, force state, force density -
// rather than from the stiffness: F_i = sum_j mu_ij beta V (t_ij + t_ji) n_ij with
// theta_i = (d / m_i) sum_j mu_ij w beta V r e_ij and the reference m_i (broken
// bonds included). mu(g, k): 1 for an intact bond, 0 for a broken one. scale(g):
// node g's modulus scale (material zones: its force state is s_g times the base
// material's, A and B alike); 1 when unset.
struct DirectLps {
  GO nx, ny;
  int dim;
  double dx, V, A, B;
  std::function<double(GO, GO)> mu;
  Kokkos::View<pd::StencilEntry*, Kokkos::HostSpace> st;
  std::vector<double> m, theta;
  std::function<double(GO)> scale = [](GO) { return 1.0; };

  bool inside(GO i, GO j) const { return i >= 0 && i < nx && j >= 0 && j < ny; }
  template <class F>
  void for_each_bond(GO g, const std::vector<double>& u, F&& f) const {
    const GO i = g % nx, j = g / nx;
    for (size_t s = 0; s < st.extent(0); ++s) {
      if (!inside(i + st(s).di, j + st(s).dj)) continue;
      const GO k = g + st(s).di + nx * st(s).dj;
      const double r = st(s).s * dx, n0 = st(s).di * dx / r, n1 = st(s).dj * dx / r;
      const double e = n0 * (u[k * dim] - u[g * dim]) + (dim == 2 ? n1 * (u[k * dim + 1] - u[g * dim + 1]) : 0.0);
      f(k, r, st(s).beta, n0, n1, e);
    }
  }
  void dilatations(const std::vector<double>& u) {
    m.assign(size_t(nx * ny), 0.0);
    theta.assign(size_t(nx * ny), 0.0);
    for (GO g = 0; g < nx * ny; ++g) {
      for_each_bond(g, u, [&](GO k, double r, double beta, double, double, double e) {
        m[g] += beta * V * r;  // w r^2, w = 1 / r
        theta[g] += mu(g, k) * beta * V * e;
      });
      theta[g] *= double(dim) / m[g];
    }
  }
  std::array<double, 2> force(GO g, const std::vector<double>& u) const {
    std::array<double, 2> F = {0, 0};
    for_each_bond(g, u, [&](GO k, double r, double beta, double n0, double n1, double e) {
      const double w = 1 / r;
      const double t_gk = scale(g) * (A / m[g] * w * r * theta[g] + B / m[g] * w * e);
      const double t_kg = scale(k) * (A / m[k] * w * r * theta[k] + B / m[k] * w * e);
      F[0] += mu(g, k) * beta * V * (t_gk + t_kg) * n0;
      F[1] += mu(g, k) * beta * V * (t_gk + t_kg) * n1;
    });
    return F;
  }
};

// A smooth non-polynomial field with a linear part, on a grid of spacing dx.
std::vector<double> wavy_field(GO nx, GO ny, int dim, double dx) {
  std::vector<double> u(size_t(nx * ny * dim));
  for (GO g = 0; g < nx * ny; ++g) {
    const double x = dx * double(g % nx), y = dx * double(g / nx);
    u[g * dim] = 0.01 * std::sin(0.7 * x + 0.3 * y) + 0.002 * x * y;
    if (dim == 2) u[g * dim + 1] = 0.01 * std::cos(0.4 * x - 0.9 * y) - 0.001 * x * x;
  }
  return u;
}

// Checks K u = -V F on every PD row of K against `direct`, and that every row
// annihilates rigid motions (translations and, in 2D, the rotation); returns the
// rows checked and, in bulk_rows, those whose partners' horizons are whole.
int expect_pd_rows_match(const Matrix& K, const Model& model, const DirectLps& direct, const std::vector<double>& u,
                         int* bulk_rows = nullptr) {
  const int dim = direct.dim;
  const GO nx = direct.nx, ny = direct.ny, R2 = 2 * pd::stencil_radius(model.m);
  const double dx = direct.dx;
  int pd_rows = 0;
  // Every node of the grid, so the scene's boxes (a rank's region flags cover only
  // the nodes its rows reach).
  auto is_pd = [&](GO g) {
    for (const Box& b : model.pd_boxes)
      if (box_contains(b, dim, model.grid.x(g), model.grid.y(g), region_tolerance(model.grid))) return true;
    return false;
  };
  for (GO g = 0; g < nx * ny; ++g) {
    const GO i = g % nx, j = g / nx;
    if (!is_pd(g)) continue;
    if (bulk_rows) *bulk_rows += i >= R2 && i + R2 < nx && (dim == 1 || (j >= R2 && j + R2 < ny));
    const std::array<double, 2> F = direct.force(g, u);
    for (int a = 0; a < dim; ++a) {
      double Ku = 0, scale = 0, rigid_t[2] = {0, 0}, rigid_r = 0, max_entry = 0;
      for (const auto& [key, value] : K) {
        if (key.first != g * dim + a) continue;
        const GO c = key.second / dim;
        const int b = int(key.second % dim);
        Ku += value * u[key.second];
        scale += std::fabs(value) * std::fabs(u[key.second]);
        max_entry = std::max(max_entry, std::fabs(value));
        rigid_t[b] += value;  // u = 1 along axis b
        if (dim == 2) rigid_r += value * (b == 0 ? -dx * double(c / nx) : dx * double(c % nx));
      }
      EXPECT_NEAR(Ku, -direct.V * F[size_t(a)], 1e-12 * scale) << "node " << g << " component " << a;
      for (int b = 0; b < dim; ++b) EXPECT_NEAR(rigid_t[b], 0.0, 1e-12 * max_entry);
      EXPECT_NEAR(rigid_r, 0.0, 1e-12 * max_entry * nx * dx);
    }
    ++pd_rows;
  }
  return pd_rows;
}

// A 2D coupled grid (dx = 0.5) with a PD region at its top-left edge and, when
// `cracked`, a pre-crack along y = 6.25 (between two node rows) from x = 1.23 to
// 5.31 inside it: a horizon of PD nodes all around the crack.
const char* kCrackSegment = "cracks: [{segment: [[1.23, 6.25], [5.31, 6.25]]}]\n";
std::string coupled_plate_2d(const std::string& plane, double m, const std::string& rule, bool cracked, bool stored) {
  return "domain: {dimension: 2, x: [0, 11.5], y: [0, 10.5], spacing: 0.5}\n"
         "material: {E: 3, nu: 0.2, thickness: 0.4, plane: " + plane + "}\n"
         "regions: {pd: [{x: [0, 8], y: [3, 10.5]}]}\n"
         "peridynamics: {m: " + std::to_string(m) + ", model: lps, partial_volume: " + rule + "}\n" +
         (cracked ? kCrackSegment : "") +
         "job: {type: imposed_displacement, matrix_free: " + (stored ? "false" : "true") +
         ", displacement: {u: \"0\", v: \"0\"}}\n";
}

// The direct evaluation for coupled_plate_2d's material and lattice (24 x 22 nodes,
// dx = 0.5, E = 3, nu = 0.2 in plane stress, thickness 0.4, m = 3, moment-matched
// PA-HHB): mu 0 on the bonds `broken` names; each node's modulus scale from `scale`.
DirectLps plate_direct(bool (*broken)(GO, GO), std::function<double(GO)> scale = [](GO) { return 1.0; }) {
  const double E = 3, nu = 0.2, dx = 0.5, mu = E / (2 * (1 + nu)), kappa = E / (2 * (1 - nu));
  return DirectLps{24, 22, 2, dx, 0.4 * dx * dx, 2 * kappa - 4 * mu, 8 * mu,
                   [broken](GO a, GO b) { return broken && broken(a, b) ? 0.0 : 1.0; },
                   Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                       pd::make_stencil(2, 3, pd::PartialVolumeRule::HHB, true)),
                   {}, {}, std::move(scale)};
}

// coupled_plate_2d with two material zones (base E = 3): one of E = 6 whose edges lie
// on grid lines (x = 3 and y = 2, below the PD region, so that elements are scaled
// too), one of E = 1.5 with edges between them (x = 5.2, y = 6.3); `model` bond or lps.
const char* kZones = "zones: [{x: [0, 3], y: [2, 10.5], E: 6}, {x: [5.2, 8], y: [6.3, 9], E: 1.5}]";
std::string zoned_plate_2d(const std::string& model, bool stored, bool cracked = false) {
  std::string yaml = coupled_plate_2d("stress", 3, "moment", cracked, stored);
  yaml.replace(yaml.find("plane: stress}"), 14, std::string("plane: stress, ") + kZones + "}");
  if (model != "lps") yaml.replace(yaml.find("model: lps"), 10, "model: " + model);
  return yaml;
}

// The modulus scale of node (i, j) of that plate, from its definition: the mean of
// the scales at the centres of the cells around it that lie in the grid.
double zoned_plate_node_scale(GO g) {
  const GO i = g % 24, j = g / 24;
  double sum = 0;
  int cells = 0;
  for (GO cj = j - 1; cj <= j; ++cj)
    for (GO ci = i - 1; ci <= i; ++ci) {
      if (ci < 0 || ci > 22 || cj < 0 || cj > 20) continue;
      const double x = 0.5 * (double(ci) + 0.5), y = 0.5 * (double(cj) + 0.5);
      sum += x < 3 && y > 2 ? 2.0 : x > 5.2 && x < 8 && y > 6.3 && y < 9 ? 0.5 : 1.0;
      ++cells;
    }
  return sum / cells;
}

// Whether the bond between nodes a and b (grid of spacing 0.5, 24 nodes a row)
// crosses kCrackSegment: its ends on two sides of y = 6.25, and its crossing
// point within x in [1.23, 5.31].
bool crosses_test_crack(GO a, GO b) {
  const double xa = 0.5 * double(a % 24), ya = 0.5 * double(a / 24), xb = 0.5 * double(b % 24), yb = 0.5 * double(b / 24);
  if ((ya < 6.25) == (yb < 6.25)) return false;
  const double x = xa + (xb - xa) * (6.25 - ya) / (yb - ya);
  return x >= 1.23 && x <= 5.31;
}

}  // namespace

// With A = 2 kappa - 4 mu = 0 the LPS row is its pair term, (16 mu / m) beta V^2 / r per
// bond, and the bond-based row's is c beta V^2 / r with c = 24 mu / (pi t delta^3)
// (bond_law.hpp): their ratio is m_continuum / m_i, m_continuum = 2 pi t delta^3 / 3
// (w = 1 / r). Rows whose partners' horizons are whole have m_i = m of the bulk.
// A 2D material in plane strain at (E, nu) is plane stress at (E / (1 - nu^2),
// in_plane_poisson_ratio): the state-based constants and the Q4 element both, so a
// coupled 2D model, and the R of src/scene/measured_dissipation.cpp, depend on the
// in-plane ratio alone. Expected from the textbook identity, not from the code's own map.
TEST(LpsLaw, PlaneStrainIsPlaneStressAtTheInPlanePoissonRatio) {
  const double E = 2.5;
  for (double nu : {0.0, 0.2, 0.25, 0.4, 0.45}) {
    const double nu2 = pd::in_plane_poisson_ratio(nu, pd::PlaneModel::Strain), E2 = E / (1 - nu * nu);
    EXPECT_NEAR(nu2, nu / (1 - nu), 1e-15);
    EXPECT_EQ(pd::in_plane_poisson_ratio(nu, pd::PlaneModel::Stress), nu);
    const pd::LpsMaterial strain = pd::lps_material_2d(E, nu, pd::PlaneModel::Strain);
    const pd::LpsMaterial stress = pd::lps_material_2d(E2, nu2, pd::PlaneModel::Stress);
    // A = 2 kappa - 4 mu with kappa = lambda + mu = E / (2 (1 + nu) (1 - 2 nu)) and
    // mu = E / (2 (1 + nu)) in plane strain.
    const double mu = E / (2 * (1 + nu)), kappa = E / (2 * (1 + nu) * (1 - 2 * nu));
    EXPECT_NEAR(strain.A, 2 * kappa - 4 * mu, 1e-13 * E) << "nu " << nu;
    EXPECT_NEAR(stress.A, strain.A, 1e-13 * E) << "nu " << nu;
    EXPECT_NEAR(stress.B, strain.B, 1e-13 * E) << "nu " << nu;
    const fem::ElementMatrix a = fem::quad4_element(E, nu, 1.0, 0.1, pd::PlaneModel::Strain);
    const fem::ElementMatrix b = fem::quad4_element(E2, nu2, 1.0, 0.1, pd::PlaneModel::Stress);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) EXPECT_NEAR(a.k[i][j], b.k[i][j], 1e-13 * E) << "nu " << nu << " k" << i << j;
  }
  // A 2D ratio past 1/2 is a plane-strain material's (nu = 0.45: 0.818).
  EXPECT_NEAR(pd::in_plane_poisson_ratio(0.45, pd::PlaneModel::Strain), 0.8181818181818182, 1e-15);
}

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
                 : coupled_plate_2d("strain", 2.5, "fa", false, true);
    const Scene scene = testkit::scene_from(yaml);
    const Model model = build_model(scene, testkit::world());
    ASSERT_EQ(model.grid.nx, nx);
    const Matrix K = testkit::gather_matrix(assemble_rows(model, testkit::world()).rows, dim, testkit::world());

    // The material constants of lps_law.hpp, from E and nu here.
    const double mu = E / (2 * (1 + nu)), lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
    DirectLps direct{nx, ny, dim, dx, dim == 1 ? A * dx : t * dx * dx,
                     dim == 1 ? E : 2 * (lambda + mu) - 4 * mu, dim == 1 ? 0.0 : 8 * mu,
                     [](GO, GO) { return 1.0; },
                     Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                                         pd::make_stencil(dim, 2.5, pd::PartialVolumeRule::FullArea)),
                     {}, {}};
    const std::vector<double> u = wavy_field(nx, ny, dim, dx);
    direct.dilatations(u);
    int bulk_rows = 0;
    const int pd_rows = expect_pd_rows_match(K, model, direct, u, &bulk_rows);
    const auto& st = direct.st;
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

// Material zones with the state-based model: each node's force state takes its own
// node's modulus scale (material_zones.hpp, node_scale), so that K u = -V F with F the
// direct evaluation's, each t_gk times s_g. The zones' edges lie on grid lines and
// between them, inside the PD region (where bulk rows of one zone are copied times
// its scale) and across its edge; element rows take the cell-centre scale, as the
// bond-based model's do.
TEST(LpsRows, ZonedRowsGiveEachNodesStateItsOwnModulus) {
  const Model model = build_model(testkit::scene_from(zoned_plate_2d("lps", true)), testkit::world());
  const Matrix K = matrix_of(zoned_plate_2d("lps", true));
  DirectLps direct = plate_direct(nullptr, zoned_plate_node_scale);
  const std::vector<double> u = wavy_field(24, 22, 2, 0.5);
  direct.dilatations(u);
  int bulk_rows = 0;
  EXPECT_EQ(expect_pd_rows_match(K, model, direct, u, &bulk_rows), 17 * 16);
  EXPECT_GT(bulk_rows, 20);
  // The zones matter: a node in the stiff zone's bulk, one on its edge x = 3 (half
  // of each material) and one in the soft zone differ from one material by far more
  // than the tolerance.
  DirectLps one = direct;
  one.scale = [](GO) { return 1.0; };
  for (GO g : {3 + 24 * 14, 6 + 24 * 14, 13 + 24 * 15}) {
    EXPECT_GT(std::fabs(one.force(g, u)[0] - direct.force(g, u)[0]), 1e-2 * std::fabs(one.force(g, u)[0])) << g;
  }
  EXPECT_DOUBLE_EQ(zoned_plate_node_scale(6 + 24 * 14), 1.5);
  // Every FEM node's row (its elements, some of them in the stiff zone) is the
  // bond-based model's.
  const Matrix K_bond = matrix_of(zoned_plate_2d("bond", true));
  int fem_rows = 0;
  for (GO g = 0; g < 24 * 22; ++g) {
    if (model.grid.y(g) >= 3 - 1e-9 && model.grid.x(g) <= 8 + 1e-9) continue;  // a PD node
    for (int a = 0; a < 2; ++a)
      for (const auto& [key, value] : K_bond)
        if (key.first == 2 * g + a) {
          EXPECT_NEAR(entry(K, key.first, key.second), value, 1e-15) << g;  // entries O(1)
        }
    fem_rows += model.grid.x(g) < 3 && model.grid.y(g) > 2 && model.grid.y(g) < 3;  // in the stiff zone
  }
  EXPECT_EQ(fem_rows, 6);
}

// The zoned plate with the pre-crack: bond factors 0 or 1 (the zones kept out of
// them, src/model/model.cpp) and each node's own scale, together.
TEST(LpsRows, ZonedCrackedRowsGiveEachNodesStateItsOwnModulus) {
  const Matrix K = matrix_of(zoned_plate_2d("lps", true, true));
  const Model model = build_model(testkit::scene_from(zoned_plate_2d("lps", true, true)), testkit::world());
  DirectLps direct = plate_direct(crosses_test_crack, zoned_plate_node_scale);
  const std::vector<double> u = wavy_field(24, 22, 2, 0.5);
  direct.dilatations(u);
  EXPECT_EQ(expect_pd_rows_match(K, model, direct, u), 17 * 16);
}

// One zone over the whole plate: every row is the base material's times its scale,
// bulk rows (copied times the scale) and edge rows (computed) alike.
TEST(LpsRows, AZoneOverTheWholeGridScalesEveryRow) {
  const std::string base = coupled_plate_2d("stress", 3, "moment", false, true);
  std::string zoned = base;
  zoned.replace(zoned.find("plane: stress}"), 14, "plane: stress, zones: [{x: [0, 11.5], y: [0, 10.5], E: 7.5}]}");
  const Matrix K = matrix_of(base), K_zoned = matrix_of(zoned);
  ASSERT_EQ(K.size(), K_zoned.size());
  std::map<GO, double> row_max;
  for (const auto& [key, value] : K) row_max[key.first] = std::max(row_max[key.first], std::fabs(value));
  for (const auto& [key, value] : K)
    EXPECT_NEAR(entry(K_zoned, key.first, key.second), 2.5 * value, 1e-14 * row_max[key.first]);
}

// All PD with zones, the rows are the Hessian of an energy (each node's LPS strain
// energy times its own scale), so K is symmetric; and every bond's force acts on its
// two ends oppositely, so each column sums to zero (Newton's third law).
TEST(LpsRows, ZonedAllPdRowsAreSymmetricAndBalanced) {
  std::string yaml = plate(21, "stress", 0.2, "lps", "");
  yaml.replace(yaml.find("plane: stress}"), 14,
               "plane: stress, zones: [{x: [0, 8.5], y: [0, 20], E: 10}, {x: [12, 16], y: [5.3, 9.7], E: 0.5}]}");
  const Matrix K = matrix_of(yaml);
  double scale = 0;
  for (const auto& [key, value] : K) scale = std::max(scale, std::fabs(value));
  std::map<GO, double> column_sum;
  int asymmetric = 0;
  for (const auto& [key, value] : K) {
    asymmetric += std::fabs(value - entry(K, key.second, key.first)) > 1e-13 * scale;
    column_sum[key.second] += value;
  }
  EXPECT_EQ(asymmetric, 0);
  for (const auto& [col, sum] : column_sum) EXPECT_NEAR(sum, 0.0, 1e-12 * scale) << "column " << col;
  // The zones matter: the rows differ from one material's.
  const Matrix K_one = matrix_of(plate(21, "stress", 0.2, "lps", ""));
  int differing = 0;
  for (const auto& [key, value] : K) differing += std::fabs(value - entry(K_one, key.first, key.second)) > 1e-3 * scale;
  EXPECT_GT(differing, 1000);
}

// The matrix-free state-based operator (lps_matrix_free.cpp) against the assembled
// rows applied in global column order (ordered_apply), coupled and complement, 1D and
// 2D (intact and cracked), with the PD region at the grid's edge and in its bulk;
// and the force across a 1D transition from both.
TEST(LpsRows, MatrixFreeApplyEqualsTheAssembledRows) {
  for (int variant : {1, 2, 3, 4}) {  // 1D, 2D, 2D with a pre-crack, 2D with material zones
    const int dim = variant == 1 ? 1 : 2;
    const bool cracked = variant == 3;
    SCOPED_TRACE("dim " + std::to_string(dim) + (cracked ? " cracked" : "") + (variant == 4 ? " zoned" : ""));
    const std::string yaml =
        dim == 1 ? "domain: {dimension: 1, x: [0, 29.5], spacing: 0.5}\n"
                   "material: {E: 3, area: 0.6}\n"
                   "regions: {pd: [{x: [0, 6]}, {x: [12, 20]}]}\n"
                   "peridynamics: {m: 2.5, model: lps, partial_volume: moment}\n"
                   "job: {type: imposed_displacement, displacement: {u: \"0\"}}\n"
                 : variant == 4 ? zoned_plate_2d("lps", false)
                                : coupled_plate_2d("stress", 3, "moment", cracked, false);
    const Model model = build_model(testkit::scene_from(yaml), testkit::world());
    const Families families = build_families(model, testkit::world());
    const GO n_dofs = model.owned_dofs();
    for (bool complement : {false, true}) {
      SCOPED_TRACE(complement ? "complement" : "coupled");
      const CoupledRowsInput in = rows_input(model, families, complement ? kComplementRule : kCoupledRule);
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

// A pre-crack in the PD region of a coupled grid, across rank boundaries at 2 and 3
// ranks: the broken bonds leave the pair force and the dilatations of both their
// ends (the direct evaluation's mu), ghost nodes' dilatations included. The graph
// is the intact one, so that a refill after bonds break fits it.
TEST(LpsRows, BrokenBondsLeaveThePairForceAndBothEndsDilatations) {
  const Model model = build_model(testkit::scene_from(coupled_plate_2d("stress", 3, "moment", true, true)), testkit::world());
  const Families families = build_families(model, testkit::world());
  ASSERT_FALSE(families.window.empty());
  EXPECT_GT(families.broken_bonds, 100);
  const Matrix K = testkit::gather_matrix(assemble_coupled_rows(rows_input(model, families)), 2, testkit::world());
  DirectLps direct = plate_direct(crosses_test_crack);
  const std::vector<double> u = wavy_field(24, 22, 2, 0.5);
  direct.dilatations(u);
  EXPECT_GT(expect_pd_rows_match(K, model, direct, u), 250);
  // The crack matters: the intact force differs at its faces by far more than the tolerance.
  DirectLps intact = direct;
  intact.mu = [](GO, GO) { return 1.0; };
  intact.dilatations(u);
  const GO face = 6 + 24 * 12;  // (3, 6): below the crack
  EXPECT_GT(std::fabs(intact.force(face, u)[1] - direct.force(face, u)[1]), 1e-3 * std::fabs(intact.force(face, u)[1]));
  const Matrix K_intact = matrix_of(coupled_plate_2d("stress", 3, "moment", false, true));
  EXPECT_EQ(K.size(), K_intact.size());
  for (const auto& [key, value] : K_intact) EXPECT_TRUE(K.count(key)) << "entry missing from the cracked graph";
}

// The values-only refill (refill_after_breaking: the window refreshed from the
// owners, then fill_coupled_rows, refill_lps_rows) after the factors change: mending every
// bond gives the intact grid's matrix, breaking them again the cracked one, on the
// same storage.
TEST(LpsRows, RefillAfterTheBondsChangeEqualsAFreshAssembly) {
  const std::string cracked = coupled_plate_2d("stress", 3, "moment", true, true);
  const Model model = build_model(testkit::scene_from(cracked), testkit::world());
  const Families families = build_families(model, testkit::world());
  const CoupledRowsInput in = rows_input(model, families);
  CoupledRows rows = assemble_coupled_rows(in);
  const Matrix K_cracked = testkit::gather_matrix(rows, 2, testkit::world());
  const Matrix K_intact = matrix_of(coupled_plate_2d("stress", 3, "moment", false, true));
  auto expect_same = [](const Matrix& a, const Matrix& b) {
    double scale = 0;
    for (const auto& [key, value] : b) scale = std::max(scale, std::fabs(value));
    size_t differing = 0;
    for (const auto& [key, value] : b) {
      EXPECT_NEAR(entry(a, key.first, key.second), value, 1e-14 * scale);
      differing += std::fabs(entry(a, key.first, key.second) - value) > 1e-14 * scale;
    }
    for (const auto& [key, value] : a) EXPECT_NEAR(value, entry(b, key.first, key.second), 1e-14 * scale);
    return differing;
  };
  const DeviceView<double*> saved("saved", families.list.factor.extent(0));
  Kokkos::deep_copy(saved, families.list.factor);
  Kokkos::deep_copy(families.list.factor, 1.0);
  refill_after_breaking(model, families, rows, testkit::world());
  expect_same(testkit::gather_matrix(rows, 2, testkit::world()), K_intact);
  Kokkos::deep_copy(families.list.factor, saved);
  refill_after_breaking(model, families, rows, testkit::world());
  expect_same(testkit::gather_matrix(rows, 2, testkit::world()), K_cracked);
  size_t changed = 0;
  for (const auto& [key, value] : K_intact) changed += std::fabs(entry(K_cracked, key.first, key.second) - value) > 1e-10;
  EXPECT_GT(changed, 1000u) << "the crack must change the matrix for the refill to be tested";
}
