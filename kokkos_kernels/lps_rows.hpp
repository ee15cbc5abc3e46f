// State-based (LPS) coupled rows: the row of a PD node holds the linearised LPS
// force of lps_law.hpp, every FEM row its elements, as the bond-based coupling rule
// (coupled_csr.hpp) has it. Every node, FEM or PD, is a material point of the PD
// kinematics: a PD node's dilatation, and its partners', sum over all the nodes in
// their horizons. So a PD row reaches two horizons: its partners j and theirs.
//
// Complement rows (in.rule, coupling_rule.hpp): the LPS force of every bond (n, j) with j a PD
// node in the row of FEM node n, and the elements of PD nodes' rows - the terms the
// rule drops, so that K + K_c is balanced (coupled_csr.hpp).
//
// The stencil's partial volumes (hhb, fa, ..., moment) apply to every sum. Weighted
// volumes are the reference ones, over each horizon's nodes inside the grid, broken
// bonds included (as Peridigm keeps them: docs/theory.md); a broken bond (factor 0 in
// in.bond_window) drops out of the pair force and of both ends' dilatations. A row
// keeps the columns of its intact neighbourhood, so that a refill after bonds break
// writes into the same graph.
//
// The operations on these rows are ModelRows<pd::StateBased> (model_rows.hpp:
// lps_rows.cpp, lps_matrix_free.cpp), which coupled_csr.hpp and matrix_free.hpp call
// for in.force_model = StateBased.
#pragma once

#include "compensated_sum.hpp"
#include "coupled_csr.hpp"

namespace fempd {

// The nodes whose bonds a rank's rows read: those within one horizon, in global id,
// of the owned nodes [n0, n0 + n_owned) (a row's partners), clipped to the grid.
struct NodeRange {
  GO lo = 0, hi = 0;
};
NodeRange lps_partner_range(const GridDesc& grid, double horizon_ratio, GO n0, GO n_owned);

// Weighted volume m of nodes [lo, hi) (lps_law.hpp), as the rows take it (lps_rows_detail.hpp).
DeviceView<double*> lps_weighted_volumes(const CoupledRowsInput& in, GO lo, GO hi);

}  // namespace fempd
