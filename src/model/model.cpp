#include "model/model.hpp"

#include <chrono>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "kokkos_kernels/host_vector.hpp"
#include "kokkos_kernels/kernel_error.hpp"
#include "model/bond_window.hpp"
#include "model/crack_checks.hpp"

namespace fempd {

namespace {

// The scene's PD model as the kernels name it.
pd::ForceModel force_model_of(const Scene& scene) {
  const bool lps = scene.peridynamics && scene.peridynamics->model == PeridynamicsSpec::Model::Lps;
  return lps ? pd::ForceModel::StateBased : pd::ForceModel::BondBased;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

// Which owned nodes are PD, FEM or removed, and the global counts, from the region
// flags and the cut-outs.
void classify_nodes(Model& model, MPI_Comm comm) {
  const GridDesc grid = model.grid;
  const GO n0 = model.owned.first, n_owned = model.owned.count;
  const Cutouts cutouts = model.zones.cutouts;
  const bool has_cutouts = !cutouts.empty();
  const RegionMap regions = model.regions;
  model.owned_is_pd = DeviceView<std::uint8_t*>("fempd::owned_is_pd", n_owned);
  auto is_pd = model.owned_is_pd;
  long long local_pd = 0, local_removed = 0;
  Kokkos::parallel_reduce(
      "fempd::model::regions", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, long long& pd_count, long long& removed_count) {
        const bool removed = has_cutouts && cutouts.node_removed(grid, n0 + n);
        is_pd(n) = !removed && regions.is_pd(n0 + n) ? 1 : 0;
        pd_count += is_pd(n);
        removed_count += removed;
      },
      local_pd, local_removed);
  model.pd_nodes = sum_over_ranks(local_pd, comm);
  model.removed_nodes = sum_over_ranks(local_removed, comm);
  model.fem_nodes = grid.num_nodes() - model.pd_nodes - model.removed_nodes;

  // Elements: uncut cells with at least one FEM node, counted by their lower-left node.
  long long local_cells = 0;
  Kokkos::parallel_reduce(
      "fempd::model::count_elements", RangePolicy(0, n_owned),
      KOKKOS_LAMBDA(const GO n, long long& count) {
        const GO g = n0 + n, i = grid.ix(g), j = grid.iy(g), k = grid.iz(g);
        if (i + 1 >= grid.nx || (grid.dim >= 2 && j + 1 >= grid.ny) || (grid.dim == 3 && k + 1 >= grid.nz)) return;
        if (has_cutouts && cutouts.cell_cut(grid, i, j, k)) return;
        if (!regions.cell_all_pd(grid, i, j, k)) ++count;
      },
      local_cells);
  model.elements = sum_over_ranks(local_cells, comm);
}

Model build_model(const Scene& scene, MPI_Comm comm) {
  Model model;
  const DomainSpec& d = scene.domain;
  model.grid = grid_of(d);
  const GridDesc grid = model.grid;
  // Decided from global numbers, so every rank throws it alike.
  if (grid.num_nodes() < mpi_size(comm))
    throw Error("the grid has " + std::to_string(grid.num_nodes()) + " nodes, fewer than the " +
                std::to_string(mpi_size(comm)) + " MPI ranks: run on fewer ranks or refine the grid");
  model.owned = block_partition(grid.num_nodes(), mpi_rank(comm), mpi_size(comm));

  // Cut-outs first: a removed node is neither PD nor FEM (kokkos_kernels/cutouts.hpp).
  model.zones.cutouts.boxes = to_device("fempd::cutouts", d.cutouts);

  // Regions: flags over the nodes this rank's rows can reach (grid.hpp).
  const GO n0 = model.owned.first, n_owned = model.owned.count;
  model.pd_boxes = scene.pd_regions;
  {
    const GO reach = column_reach(grid, scene.peridynamics ? scene.peridynamics->m : 0.0, true, force_model_of(scene));
    GO lo = 0, hi = 0;
    region_window(grid, n0, n_owned, reach, lo, hi);
    model.regions = region_map_from_boxes(grid, to_device("fempd::pd_boxes", scene.pd_regions),
                                          region_tolerance(grid), lo, hi);
  }
  classify_nodes(model, comm);

  const MaterialSpec& mat = scene.material;
  {
    std::vector<Box> boxes;
    std::vector<double> scales;  // E_zone / E_base
    for (const MaterialZone& z : mat.zones) boxes.push_back(z.box), scales.push_back(z.E / mat.E);
    model.zones.boxes = to_device("fempd::zone_boxes", boxes);
    model.zones.scale = to_device("fempd::zone_scales", scales);
  }
  model.node_volume = d.dim == 1 ? mat.area * grid.dx
                      : d.dim == 2 ? mat.thickness * grid.dx * grid.dx
                                   : grid.dx * grid.dx * grid.dx;
  // Element rows: FEM nodes', and removed nodes' (empty: every cell around them is cut).
  const bool element_rows = model.fem_nodes + model.removed_nodes > 0;
  if (element_rows && d.dim == 3) model.hex8 = fem::hex8_table(fem::hex8_element(mat.E, mat.nu, grid.dx));
  else if (element_rows)
    model.element = d.dim == 1 ? fem::bar_element(mat.E, mat.area, grid.dx)
                               : fem::quad4_element(mat.E, mat.nu, mat.thickness, grid.dx, mat.plane);
  if (scene.peridynamics) {
    const PeridynamicsSpec& p = *scene.peridynamics;
    model.m = p.m;
    model.delta = p.delta;
    model.rule = p.rule;
    model.moment = p.moment;
    model.cracks = scene.cracks;
    model.bonds_break = scene.fracture.has_value();
    model.surface_correction = p.surface_correction;
    model.force_model = force_model_of(scene);
    if (model.state_based())
      model.lps = pd::lps_material(d.dim, mat.E, mat.nu, mat.plane);
    model.micromodulus = p.micromodulus ? *p.micromodulus
                         : d.dim == 1   ? pd::micromodulus_1d(mat.E, mat.area, p.delta)
                         : d.dim == 2   ? pd::micromodulus_2d(mat.E, mat.thickness, p.delta, mat.plane)
                                        : pd::micromodulus_3d(mat.E, p.delta);
  }
  return model;
}

pd::StretchInput stretch_input(const Model& model, const Families& families, const ColumnLayout& columns) {
  pd::StretchInput in;
  in.grid = model.grid;
  in.n0 = model.owned.first;
  in.families = families.list;
  in.stencil = families.stencil;
  in.regions = model.regions;
  in.columns = columns;
  return in;
}

CoupledRowsInput rows_input(const Model& model, const Families& families, CouplingRule rule) {
  CoupledRowsInput in;
  in.grid = model.grid;
  in.n0 = model.owned.first;
  in.n_owned = model.owned.count;
  in.owned_is_pd = model.owned_is_pd;
  if (rule.partners_are_family()) in.families = families.list;
  in.stencil = families.stencil;
  in.micromodulus = model.micromodulus;
  in.node_volume = model.node_volume;
  in.horizon_ratio = model.m;
  in.element = model.element;
  in.hex8 = model.hex8;
  in.zones = model.zones;
  in.rule = rule;
  in.regions = model.regions;
  in.force_model = model.force_model;
  in.lps = model.lps;
  in.bond_window = families.window;
  in.surface = families.surface;
  return in;
}

void refill_after_breaking(const Model& model, const Families& families, CoupledRows& rows, MPI_Comm comm) {
  if (!families.window.empty()) refresh_bond_window(model, families.list, families.window, comm);
  fill_coupled_rows(rows_input(model, families), rows, true);
}

DeviceView<double*> bond_factors_of(const Model& model, const pd::NeighborList& list) {
  std::vector<pd::CrackSegment> segments;
  for (const CrackSpec& c : model.cracks) segments.push_back(pd::make_crack(c.x0, c.y0, c.x1, c.y1, model.grid));
  // The farthest bond component, as the zones' row test takes it.
  const double reach = double(pd::stencil_radius(model.m)) * model.grid.dx;
  // A bond-based bond takes its zones' series mean into its factor; a state-based
  // node's state takes its own node's scale instead (lps_rows_detail.hpp), so
  // there a factor is 0 or 1 and the zones stay out of it.
  MaterialZones bond_zones = model.zones;
  if (model.state_based()) bond_zones.boxes = {}, bond_zones.scale = {};
  return pd::bond_factors(model.grid, model.owned.first, list, bond_zones, reach, to_device("fempd::cracks", segments),
                          model.bonds_break || model.surface_correction);
}

Families build_families(const Model& model, MPI_Comm comm, const Families* previous) {
  Families fam;
  const GO n_owned = model.owned.count;
  const auto t0 = std::chrono::steady_clock::now();
  if (model.pd_nodes > 0) {
    try {
      fam.stencil = pd::make_stencil(model.dim(), model.m, model.rule, model.moment);
    } catch (const KernelError& e) {
      throw Error(std::string("scene key 'peridynamics.partial_volume': ") + e.what());
    }
    fam.list = pd::build_neighbor_list(model.grid, model.owned.first, n_owned, model.owned_is_pd, fam.stencil,
                                       nullptr, model.zones.cutouts);
    fam.list.factor = bond_factors_of(model, fam.list);
    if (model.surface_correction) {
      // Every node a bond-based row's columns reach: its partners, and a FEM row's
      // complement partners (the same horizon).
      const GO n0 = model.owned.first, n1 = n0 + n_owned;
      const GO gid_reach = column_reach(model.grid, model.m, true, pd::ForceModel::BondBased);
      const GO lo = std::max<GO>(0, n0 - gid_reach), hi = std::min<GO>(model.grid.num_nodes(), n1 + gid_reach);
      fam.surface = pd::surface_factors(model.grid, fam.stencil, model.zones.cutouts, lo, hi);
      pd::apply_surface_factors(model.grid, n0, fam.list, fam.stencil, fam.surface);
    }
    fam.bonds_cut = check_cracks(model, fam.list, comm);
    if (!model.cracks.empty()) {  // the pre-cracks' broken bonds (the rest break under load)
      const auto factor = fam.list.factor;
      long long broken = 0;
      Kokkos::parallel_reduce(
          "fempd::model::broken_bonds", RangePolicy(0, factor.extent(0)),
          KOKKOS_LAMBDA(const GO q, long long& count) { count += factor(q) == 0.0; }, broken);
      fam.broken_bonds = sum_over_ranks(broken, comm);
      fam.precrack_measure = compensated_sum_over_ranks(pd::broken_bond_measure(fam.list, fam.stencil), comm);
    }
    if (previous) {
      const long long differ = sum_over_ranks(pd::carry_bond_factors(previous->list, fam.list), comm);
      if (differ > 0)
        throw Error("the PD region grew, but " + std::to_string(differ) +
                    " PD node(s) got a family unlike their old one (internal error)");
    }
    // Decided from the model, not from this rank's factors: a rank without PD nodes has
    // none, but its rows may read its neighbours', and the gather is collective.
    if (model.state_based() && (model.bonds_break || !model.cracks.empty() || !model.zones.cutouts.empty()))
      fam.window = gather_bond_window(model, fam.list, fam.stencil, comm);
  } else {
    fam.list.offsets = DeviceView<size_t*>("fempd::pd::neighbor_offsets", n_owned + 1);
  }
  fam.bonds = sum_over_ranks((long long)fam.list.num_bonds(), comm);
  fam.seconds = max_over_ranks(seconds_since(t0), comm);
  return fam;
}

AssembledRows assemble_rows(const Model& model, MPI_Comm comm) {
  AssembledRows out;
  const Families fam = build_families(model, comm);
  out.families = fam.list;
  out.bonds = fam.bonds;
  out.neighbors_s = fam.seconds;
  const auto t0 = std::chrono::steady_clock::now();
  out.rows = assemble_coupled_rows(rows_input(model, fam));
  out.rows_s = max_over_ranks(seconds_since(t0), comm);
  return out;
}

}  // namespace fempd
