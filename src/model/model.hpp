// The discrete model of a scene on this rank: grid, regions, owned nodes, the
// PD family stencil and the element matrix; and its assembly into local rows.
#pragma once

#include <mpi.h>

#include <algorithm>

#include "kokkos_kernels/coupled_csr.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/bond_failure.hpp"
#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/fem_elements.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "kokkos_kernels/pd_models.hpp"
#include "scene/scene.hpp"

namespace fempd {

struct Model {
  GridDesc grid;
  BlockRange owned;                         // owned node range of this rank
  RegionMap regions;                        // PD flags of the nodes this rank's rows reach
  std::vector<Box> pd_boxes;                // the scene's PD boxes (host), for checks off the nodes
  DeviceView<std::uint8_t*> owned_is_pd;    // per owned node
  long long pd_nodes = 0, fem_nodes = 0;    // global counts of the body's nodes
  long long removed_nodes = 0;              // global: inside cut-outs (neither PD nor FEM)
  long long elements = 0;                   // global: uncut cells with at least one FEM node
  double node_volume = 0;                   // A dx (1D), t dx^2 (2D), dx^3 (3D)
  // Peridynamics (meaningful when pd_nodes > 0).
  double m = 0, delta = 0, micromodulus = 0;
  pd::PartialVolumeRule rule = pd::PartialVolumeRule::HHB;
  bool moment = false;  // moment-matched weights on top of `rule`
  pd::ForceModel force_model = pd::ForceModel::BondBased;  // the PD rows' law (kokkos_kernels/pd_models.hpp)
  pd::LpsMaterial lps;
  fem::ElementMatrix element;               // of the base material (bar, Q4)
  fem::Hex8Table hex8;                      // 3D: the hexahedron of the base material
  MaterialZones zones;                      // other moduli, and cut-outs, as scales of elements and bonds
  std::vector<CrackSpec> cracks;            // pre-cracks (host), checked by build_families
  bool bonds_break = false;                 // fracture: bonds need a state even when all are intact
  bool surface_correction = false;          // bond-based: kokkos_kernels/surface_correction.hpp

  int dim() const { return grid.dim; }
  // How far a row's columns reach, in grid spacings: the longest bond (half a cell
  // past the horizon) or element, twice for state-based rows (a partner's partners).
  double row_reach() const { return pd::reach_horizons(force_model) * (std::max(m, 1.0) + 1.0) * grid.dx; }
  bool state_based() const { return force_model == pd::ForceModel::StateBased; }
  long long num_nodes() const { return grid.num_nodes(); }
  long long num_dofs() const { return grid.num_nodes() * grid.dim; }
  long long owned_dofs() const { return owned.count * grid.dim; }
};

Model build_model(const Scene& scene, MPI_Comm comm);

// owned_is_pd and the node and element counts from model.regions and the cut-outs
// (after the region flags changed: src/model/region_growth.hpp). Collective.
void classify_nodes(Model& model, MPI_Comm comm);

// PD families of the owned nodes (empty, and no search, without PD nodes), with
// the bonds' state: zone scales and pre-cracks (bond_state.hpp), checked against
// the model (model/crack_checks.hpp).
struct Families {
  pd::NeighborList list;
  DeviceView<pd::StencilEntry*> stencil;
  long long bonds = 0;         // global number of (PD node, family member) pairs
  long long broken_bonds = 0;  // of those, broken (global)
  std::vector<long long> bonds_cut;  // per crack (global pairs)
  // The pre-cracks' broken bonds as pd::broken_bond_measure counts them (global): what
  // a crack grown under load adds is the measure beyond this.
  double precrack_measure = 0;
  // State-based rows with bond state: the factors their rows read, ghosts' included
  // (model/bond_window.hpp); refreshed by refill_after_breaking.
  pd::BondWindow window;
  // The surface correction's node factors over the nodes the owned rows reach
  // (empty: none); folded into list.factor, read by the complement rows.
  pd::SurfaceFactors surface;
  double seconds = 0;
};
// previous: the families of the same owned nodes before the PD region grew; their
// bonds keep their state (pd::carry_bond_factors).
Families build_families(const Model& model, MPI_Comm comm, const Families* previous = nullptr);

// The factors of the owned nodes' bonds in `list` as build_families gives them (the
// zones' series mean for bond-based PD, 0 across the pre-cracks; empty when every
// factor is 1 and none can change), before the surface correction. Local.
DeviceView<double*> bond_factors_of(const Model& model, const pd::NeighborList& list);

// After bonds broke (families.list.factor): new values on the graph of `rows` (the
// model's coupled rows), the ghost nodes' bond state that state-based rows read
// brought up to date first. Collective. The one way to refill after breaking: a
// refill without the refresh would leave state-based rows on their old ghosts.
void refill_after_breaking(const Model& model, const Families& families, CoupledRows& rows, MPI_Comm comm);

// The kernel input for the model's coupled rows, or its complement rows.
CoupledRowsInput rows_input(const Model& model, const Families& families, CouplingRule rule = kCoupledRule);

// The bond-failure kernels' input (kokkos_kernels/bond_failure.hpp) for the model's
// families on the rows' column layout; u_col is left for the caller to set.
pd::StretchInput stretch_input(const Model& model, const Families& families, const ColumnLayout& columns);

struct AssembledRows {
  pd::NeighborList families;
  CoupledRows rows;
  long long bonds = 0;  // global number of (PD node, family member) pairs
  double neighbors_s = 0, rows_s = 0;
};

// Families (only when the model has PD nodes) and the coupled local CSR.
AssembledRows assemble_rows(const Model& model, MPI_Comm comm);



}  // namespace fempd
