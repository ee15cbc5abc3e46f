#include "bc/boundary_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bc/node_selection.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/cutouts.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "kokkos_kernels/rigid_body_modes.hpp"
#include "scene/expression.hpp"

namespace fempd {

namespace {

const char* kComp[3] = {"u", "v", "w"};

// Rigid-body modes of the line (one translation), the plane (two translations, one
// rotation) or space (three translations, three rotations: rigid_body_modes.hpp)
// must all be stopped by the constrained dofs: the matrix of the modes restricted to
// those dofs must have full column rank.
void check_rigid_body_modes(const GridDesc& grid, const std::map<GO, double>& fixed_dofs) {
  const int dim = grid.dim;
  if (dim == 1) {
    if (fixed_dofs.empty())
      throw Error("not enough constraints: the rigid-body translation along x is free "
                  "(a static job needs at least one 'u' constraint)");
    return;
  }
  constexpr int kMax = 6;
  const int modes = rigid_body_mode_count(dim);
  double G[kMax][kMax] = {};
  for (const auto& [dof, value] : fixed_dofs) {
    (void)value;
    const GO n = dof / dim;
    const int c = int(dof % dim);
    double row[kMax];
    for (int a = 0; a < modes; ++a) row[a] = rigid_body_mode(grid, n, c, a);
    for (int a = 0; a < modes; ++a)
      for (int b = 0; b < modes; ++b) G[a][b] += row[a] * row[b];
  }
  // Cholesky of the Gram matrix with a relative pivot test.
  const char* names2[3] = {"translation along x", "translation along y", "rotation"};
  const char* names3[6] = {"translation along x", "translation along y", "translation along z",
                           "rotation about z",    "rotation about x",    "rotation about y"};
  const char* const* names = dim == 2 ? names2 : names3;
  double scale = 1.0;
  for (int a = 0; a < modes; ++a) scale = std::max(scale, G[a][a]);
  double Lm[kMax][kMax] = {};
  for (int j = 0; j < modes; ++j) {
    double d = G[j][j];
    for (int k = 0; k < j; ++k) d -= Lm[j][k] * Lm[j][k];
    if (d <= 1e-12 * scale)
      throw Error(std::string("not enough constraints: the rigid-body ") + names[j] +
                  " is free (constrain more dofs)");
    Lm[j][j] = std::sqrt(d);
    for (int i = j + 1; i < modes; ++i) {
      double s = G[i][j];
      for (int k = 0; k < j; ++k) s -= Lm[i][k] * Lm[j][k];
      Lm[i][j] = s / Lm[j][j];
    }
  }
}

// The nodes a selector picks, refused where one lies in a cut-out: a constraint or
// load there would act on no material (kokkos_kernels/cutouts.hpp).
std::vector<GO> select_body_nodes(const GridDesc& grid, const NodeSelector& at, const std::vector<Box>& cutouts) {
  std::vector<GO> nodes = select_nodes(grid, at);
  for (GO n : nodes)
    if (node_is_removed(cutouts.data(), cutouts.size(), grid, n)) {
      std::ostringstream os;
      os << "scene key '" << at.where << "': selects the node at (" << grid.x(n) << ", " << grid.y(n);
      if (grid.dim == 3) os << ", " << grid.z(n);
      os << "), inside domain.cutouts, where there is no material";
      throw Error(os.str());
    }
  return nodes;
}

// A 3D traction's consistent nodal forces are t times each node's share of the face:
// the nodes of a flat box, a rectangle of n1 x n2 nodes on a grid plane normal to
// `axis`; each of its (n1 - 1)(n2 - 1) cell faces gives each of its four corners
// dx^2 / 4 (the bilinear face of the hexahedron: exact for a uniform traction).
std::vector<double> face_shares(const GridDesc& grid, const std::vector<GO>& nodes, int axis,
                                const std::string& where) {
  auto index = [&](GO n, int a) { return a == 0 ? grid.ix(n) : a == 1 ? grid.iy(n) : grid.iz(n); };
  const int a1 = axis == 0 ? 1 : 0, a2 = axis == 2 ? 1 : 2;  // the face's two in-plane axes
  GO lo1 = 0, hi1 = -1, lo2 = 0, hi2 = -1;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const GO p = index(nodes[k], a1), q = index(nodes[k], a2);
    if (k == 0) lo1 = hi1 = p, lo2 = hi2 = q;
    lo1 = std::min(lo1, p), hi1 = std::max(hi1, p), lo2 = std::min(lo2, q), hi2 = std::max(hi2, q);
  }
  if (nodes.empty() || hi1 == lo1 || hi2 == lo2)
    throw Error("scene key '" + where + "': a traction needs a face covering at least one grid cell (" +
                std::to_string(nodes.size()) + " node(s) selected)");
  std::vector<double> share(nodes.size());
  const double quarter = 0.25 * grid.dx * grid.dx;
  for (size_t k = 0; k < nodes.size(); ++k) {
    const GO p = index(nodes[k], a1), q = index(nodes[k], a2);
    const int cells = (p > lo1 && p < hi1 ? 2 : 1) * (q > lo2 && q < hi2 ? 2 : 1);  // cell faces at the node
    share[k] = quarter * cells;
  }
  return share;
}

}  // namespace

long long constrained_nodes_near_pd(const Model& model, const BoundaryConditions& bc, MPI_Comm comm) {
  if (model.pd_nodes == 0 || model.fem_nodes == 0) return 0;
  // PD and removed as classify_nodes (src/model/model.cpp) decides them, on the flags
  // of the nodes the owned rows reach (a family lies within that window).
  const GridDesc grid = model.grid;
  const int dim = grid.dim;
  const GO n0 = model.owned.first;
  const RegionMap regions = model.regions;
  const Cutouts cutouts = model.zones.cutouts;
  const auto fixed = bc.fixed;
  const auto stencil = pd::make_stencil(dim, model.m, model.rule);
  const GO n_stencil = GO(stencil.extent(0));
  long long local = 0;
  Kokkos::parallel_reduce(
      "fempd::bc::constrained_near_pd", RangePolicy(0, model.owned.count),
      KOKKOS_LAMBDA(const GO n, long long& count) {
        bool constrained = false;
        for (int c = 0; c < dim; ++c) constrained = constrained || fixed(n * dim + c) != 0;
        const GO g = n0 + n;
        auto pd = [&](GO h) { return !cutouts.node_removed(grid, h) && regions.is_pd(h); };
        if (!constrained || cutouts.node_removed(grid, g) || pd(g)) return;
        const GO i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        for (GO s = 0; s < n_stencil; ++s) {
          const GO a = i + stencil(s).di, b = j + stencil(s).dj, e = k + stencil(s).dk;
          if (grid.inside(a, b, e) && pd(grid.node(a, b, e))) {
            ++count;
            return;
          }
        }
      },
      local);
  return sum_over_ranks(local, comm);
}

std::string constraint_warning(long long constrained_near_pd) {
  if (constrained_near_pd == 0) return "";
  return std::to_string(constrained_near_pd) +
         " constrained node(s) outside the PD region lie within a horizon of PD nodes: the coupling ties "
         "those PD nodes to the constraint by bonds while its reaction is its elements' force alone, and the "
         "body comes out too stiff (docs/fracture.md, \"Plane strain, and other horizon ratios\"); keep a "
         "horizon of free finite elements between regions.pd and the constraints, or take the constrained "
         "edge into regions.pd";
}

BoundaryConditions build_boundary_conditions(const Scene& scene, const Model& model) {
  const GridDesc& grid = model.grid;
  const int dim = grid.dim;
  const std::vector<Box>& cutouts = scene.domain.cutouts;
  // Global view first (identical on every rank), so checks fail everywhere alike.
  std::map<GO, double> fixed;            // dof -> value
  std::map<GO, std::string> fixed_from;  // dof -> scene key
  for (const Constraint& con : scene.constraints) {
    std::optional<Expression> expr[kMaxDim];  // a value that varies with x, y, z (scene.hpp)
    for (int c = 0; c < dim; ++c)
      if (!con.expression[c].empty())
        expr[c].emplace(con.expression[c], scene.parameters, "scene key '" + con.where[c] + "'");
    for (GO n : select_body_nodes(grid, con.at, cutouts))
      for (int c = 0; c < dim; ++c) {
        if (!con.value[c]) continue;
        // (Expression throws, naming the key, where the value is not finite.)
        const double value = expr[c] ? (*expr[c])(grid.x(n), grid.y(n), grid.z(n)) : *con.value[c];
        const GO dof = n * dim + c;
        const auto it = fixed.find(dof);
        if (it != fixed.end() && it->second != value) {
          std::ostringstream os;
          os << "conflicting constraints on node " << n << " (" << kComp[c] << "): "
             << it->second << " from '" << fixed_from[dof] << "' and " << value
             << " from '" << con.at.where << "'";
          throw Error(os.str());
        }
        fixed[dof] = value;
        fixed_from[dof] = con.at.where;
      }
  }
  check_rigid_body_modes(grid, fixed);

  BoundaryConditions bc;
  const GO n_dofs = model.owned.count * dim, d0 = model.owned.first * dim;
  bc.fixed = DeviceView<std::uint8_t*>("fempd::bc_fixed", n_dofs);
  bc.value = DeviceView<double*>("fempd::bc_value", n_dofs);
  bc.loads = DeviceView<double*>("fempd::bc_loads", n_dofs);
  auto h_fixed = Kokkos::create_mirror_view(bc.fixed);
  auto h_value = Kokkos::create_mirror_view(bc.value);
  auto h_loads = Kokkos::create_mirror_view(bc.loads);
  Kokkos::deep_copy(h_fixed, 0);
  Kokkos::deep_copy(h_value, 0.0);
  Kokkos::deep_copy(h_loads, 0.0);
  for (const auto& [dof, value] : fixed)
    if (dof >= d0 && dof < d0 + n_dofs) {
      h_fixed(dof - d0) = 1;
      h_value(dof - d0) = value;
    }
  // Removed nodes have empty rows: fixed at zero, after the rigid-body check, which
  // they must not satisfy (they hold nothing).
  if (!cutouts.empty())
    for (GO n = model.owned.first; n < model.owned.first + model.owned.count; ++n)
      if (node_is_removed(cutouts.data(), cutouts.size(), grid, n))
        for (int c = 0; c < dim; ++c) h_fixed(n * dim + c - d0) = 1;
  for (const PointLoad& load : scene.loads) {
    const std::vector<GO> nodes = select_body_nodes(grid, load.at, cutouts);
    for (GO n : nodes)
      for (int c = 0; c < dim; ++c) {
        const GO dof = n * dim + c;
        if (dof >= d0 && dof < d0 + n_dofs) h_loads(dof - d0) += load.force[c];
      }
  }
  // Tractions: consistent nodal forces, t times each node's share of the loaded edge
  // (2D: t * thickness * dx / 2 per edge end) or face (3D: face_shares).
  auto add_force = [&](GO n, auto&& force_of_component) {
    for (int c = 0; c < dim; ++c) {
      const GO dof = n * dim + c;
      if (dof >= d0 && dof < d0 + n_dofs) h_loads(dof - d0) += force_of_component(c);
    }
  };
  for (const Traction& tr : scene.tractions) {
    const std::vector<GO> nodes = select_body_nodes(grid, tr.at, cutouts);
    if (dim == 3) {
      const std::vector<double> share = face_shares(grid, nodes, flat_axis(tr.at.box), tr.at.where);
      for (size_t k = 0; k < nodes.size(); ++k) add_force(nodes[k], [&](int c) { return tr.t[c] * share[k]; });
      continue;
    }
    if (nodes.size() < 2)
      throw Error("scene key '" + tr.at.where + "': a traction needs a segment covering at least one grid edge");
    const double thickness = scene.material.thickness;
    for (size_t k = 0; k + 1 < nodes.size(); ++k) {
      const double len = std::hypot(grid.x(nodes[k + 1]) - grid.x(nodes[k]), grid.y(nodes[k + 1]) - grid.y(nodes[k]));
      if (std::fabs(len - grid.dx) > kCoordinateResolution * grid.dx)
        throw Error("scene key '" + tr.at.where + "': a traction segment must run along a grid line");
      for (GO n : {nodes[k], nodes[k + 1]}) add_force(n, [&](int c) { return 0.5 * tr.t[c] * thickness * grid.dx; });
    }
  }
  Kokkos::deep_copy(bc.fixed, h_fixed);
  Kokkos::deep_copy(bc.value, h_value);
  Kokkos::deep_copy(bc.loads, h_loads);
  return bc;
}

}  // namespace fempd
