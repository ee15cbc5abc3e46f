// The coupled FEM-PD stiffness rows of one rank, built as a local CSR by
// count -> scan -> fill kernels (the layout Tpetra's CrsMatrix takes without copies).
//
// Coupling rule (seed Sec. 2.2): the row of a FEM node holds element terms only,
// summed over every element around it (all columns of those elements); the row of
// a PD node holds bond terms only, to every node inside its horizon, FEM or PD.
// The matrix is therefore nonsymmetric across the coupling zone.
// Rows are dofs n * dim + c of owned nodes n; columns follow ColumnLayout, sorted.
//
// The complement rows are the terms the coupling rule drops: bond terms in the rows
// of FEM nodes (to the PD nodes whose horizon holds them) and element terms in the
// rows of PD nodes. K + K_c is the balanced operator (every bond and element acting
// on all its nodes), so 1^T K u = -1^T K_c u: o = -K_c u is the out-of-balance
// force of each node, zero away from the coupling zone, summing to sum_f.
#pragma once

#include "column_layout.hpp"
#include "coupling_rule.hpp"
#include "fem_elements.hpp"
#include "grid.hpp"
#include "bond_state.hpp"
#include "lps_law.hpp"
#include "material_zones.hpp"
#include "neighbor_list.hpp"
#include "pd_models.hpp"
#include "surface_correction.hpp"

namespace fempd {

struct LocalCsr {
  DeviceView<size_t*> row_ptr;
  DeviceView<LO*> col;
  DeviceView<double*> val;
  size_t nnz() const { return val.extent(0); }
};

struct CoupledRowsInput {
  GridDesc grid;
  GO n0 = 0, n_owned = 0;                    // owned node range
  DeviceView<std::uint8_t*> owned_is_pd;     // region flag of each owned node
  // Peridynamics (used by PD rows only).
  pd::NeighborList families;
  DeviceView<pd::StencilEntry*> stencil;
  double micromodulus = 0.0;
  double node_volume = 0.0;                  // V_i = A dx (1D) or t dx^2 (2D)
  double horizon_ratio = 0.0;                // m = delta / dx (sets the window reach)
  // The PD force model (pd_models.hpp). State-based rows (lps_rows.hpp): every node
  // is a material point of the PD kinematics, the rows reach two horizons. Material
  // zones scale each node's force state (zones, MaterialZones::node_scale: 2D and 3D;
  // the scene loader refuses them in 1D). Bonds with a state (families.factor,
  // 0 or 1: cracks, fracture) come in bond_window, over the nodes lps_partner_range
  // names, ghosts included.
  pd::ForceModel force_model = pd::ForceModel::BondBased;
  pd::LpsMaterial lps;
  pd::BondWindow bond_window;
  // The bond-based surface correction (surface_correction.hpp; empty: none). The
  // families' factors hold it already; the complement rows read it here.
  pd::SurfaceFactors surface;
  // Finite elements (used by element rows only): the bar or Q4 (1D, 2D), or the
  // hexahedron (3D: fem::hex8_table; needed when a 3D row holds elements).
  fem::ElementMatrix element;
  fem::Hex8Table hex8;
  // Zones of another modulus (empty: one material). Scale elements and bonds.
  MaterialZones zones;
  // Which terms the rows hold (coupling_rule.hpp); the complement reads the regions.
  CouplingRule rule = kCoupledRule;
  RegionMap regions;
};

struct CoupledRows {
  GridDesc grid;
  ColumnLayout columns;          // node-level columns; dof column = node column * dim + c
  DeviceView<size_t*> node_ptr;  // node-level row offsets (entries per node row / dim^2)
  LocalCsr csr;
};

// Graph and values in one go, by the rows' force model (model_rows.hpp). recycle:
// storage of an earlier assembly of the same problem to write into (its matrix must
// be gone); arrays of another length are allocated afresh.
CoupledRows assemble_coupled_rows(const CoupledRowsInput& in, const CoupledRows* recycle = nullptr);

// The two phases apart (timed apart by the benchmarks): the graph - column layout,
// row pointers, storage - and the fill of columns and values. values_only refills
// the values of an existing graph in place (same pattern: bonds broken, a new
// material). A state-based graph costs its pre-pass again in the fill, which
// assemble_coupled_rows shares.
CoupledRows build_coupled_graph(const CoupledRowsInput& in, const CoupledRows* recycle = nullptr);
void fill_coupled_rows(const CoupledRowsInput& in, CoupledRows& rows, bool values_only);

// Farthest global-id distance between a row node and any of its columns: the
// model's reach (pd::reach_horizons: one stencil radius bond-based, two
// state-based).
GO column_reach(const GridDesc& grid, double horizon_ratio, bool any_pd,
                pd::ForceModel model = pd::ForceModel::BondBased);

}  // namespace fempd
