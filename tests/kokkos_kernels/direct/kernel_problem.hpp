// A small coupled plate (or bar) built straight from the kernels, no model/ or
// scene: what the direct kernel tests feed the kernels, and the brute-force
// references they compare with (plain host loops over all node pairs and cells,
// written from the definitions in kokkos_kernels/coupled_csr.hpp, not from the
// kernels' own traversals).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kokkos_kernels/bond_state.hpp"
#include "kokkos_kernels/coupled_csr.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd::direct {

struct PlateSpec {
  int dim = 2;
  GO nx = 23, ny = 19;
  double dx = 0.1, m = 3.0;
  pd::PartialVolumeRule rule = pd::PartialVolumeRule::HHB;
  bool moment = false;
  Box pd{0.6, 1.6, 0.5, 1.3};  // the PD region; every other node is FEM
  double E = 1.0, nu = 1.0 / 3.0, thickness = 1.0;  // thickness: the bar's area in 1D
  std::vector<pd::CrackSegment> cracks;
  bool stateful = false;  // factors stored even without cracks (bonds that may break)
  bool state_based = false;  // LPS rows (lps_rows.hpp) instead of bond-based ones
  pd::ForceModel force_model() const { return state_based ? pd::ForceModel::StateBased : pd::ForceModel::BondBased; }

  GridDesc grid() const;
  bool is_pd(GO g) const;  // host-side region test
  double micromodulus() const;
  pd::LpsMaterial lps() const;  // plane stress
  double node_volume() const;
  fem::ElementMatrix element() const;
};

// What one rank of a partition holds: its owned nodes and all the kernels read.
struct RankPart {
  PlateSpec spec;
  GridDesc grid;
  GO n0 = 0, n_owned = 0;
  RegionMap regions;
  DeviceView<std::uint8_t*> owned_is_pd;
  DeviceView<pd::StencilEntry*> stencil;
  pd::NeighborList families;  // factors when spec has cracks or is stateful
  // State-based rows with bond state: the factors of the nodes within a horizon of
  // the owned ones, ghosts' included, filled from a partition-free build here (what
  // src/model/bond_window.cpp gathers from other ranks).
  pd::BondWindow bond_window;

  CoupledRowsInput input(bool complement) const;
};

RankPart make_part(const PlateSpec& spec, GO n0, GO n_owned);
// Contiguous owned ranges of uneven size (the first parts one node longer).
std::vector<RankPart> make_partition(const PlateSpec& spec, int parts);

// Global node of local column node lc of a layout (owned, then ghosts).
GO column_node(const ColumnLayout& cols, const std::vector<GO>& ghosts, LO lc);

// Dense global matrix, row-major, dofs node-major.
struct DenseMatrix {
  GO n = 0;
  std::vector<double> a;
  double& at(GO r, GO c) { return a[size_t(r * n + c)]; }
  double at(GO r, GO c) const { return a[size_t(r * n + c)]; }
};

// The coupled rows (complement = false) or the complement rows, from their
// definition: PD rows hold every bond of the node (to all nodes with beta > 0,
// factor(i, j) times c beta V^2 / r e (x) e), FEM rows every element with a FEM
// node around it; the complement swaps which rows get what, bonds of FEM rows
// coming from the PD nodes whose horizon holds them.
DenseMatrix dense_rows(const PlateSpec& spec, bool complement,
                       const std::function<double(GO, GO)>& bond_factor);

// The state-based rows (spec.state_based), from the LPS formulas of lps_law.hpp
// evaluated directly: column c of a PD row is -V F_i(u = e_c), with theta and F summed
// over all nodes of the grid (each a material point) and bond_factor(i, j) taking a
// broken bond out of the pair force and both dilatations. FEM rows as dense_rows.
DenseMatrix dense_lps_rows(const PlateSpec& spec, const std::function<double(GO, GO)>& bond_factor);

// A smooth field that is no polynomial (so no row of K u vanishes by accident).
std::vector<double> test_field(const GridDesc& grid);
// Its values on a part's column layout.
DeviceView<double*> on_columns(const ColumnLayout& cols, int dim, const std::vector<double>& global);

}  // namespace fempd::direct
