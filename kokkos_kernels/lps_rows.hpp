// State-based (LPS) coupled rows: the row of a PD node holds the linearised LPS
// force of lps_law.hpp, every FEM row its elements, as the bond-based coupling rule
// (coupled_csr.hpp) has it. Every node, FEM or PD, is a material point of the PD
// kinematics: a PD node's dilatation, and its partners', sum over all the nodes in
// their horizons. So a PD row reaches two horizons: its partners j and theirs.
//
// Complement rows (in.complement): the LPS force of every bond (n, j) with j a PD
// node in the row of FEM node n, and the elements of PD nodes' rows - the terms the
// rule drops, so that K + K_c is balanced (coupled_csr.hpp).
//
// Intact bonds only; the stencil's partial volumes (hhb, fa, ..., moment) apply
// to every sum. Weighted volumes are taken over each horizon's nodes inside the grid.
#pragma once

#include "compensated_sum.hpp"
#include "coupled_csr.hpp"

namespace fempd {

// Graph and values (in.state_based must be set). Columns in global order per row.
// recycle: storage of an earlier assembly to write into, as build_coupled_graph.
CoupledRows assemble_lps_rows(const CoupledRowsInput& in, const CoupledRows* recycle = nullptr);

// Without a stored matrix (lps_matrix_free.cpp; matrix_free.hpp dispatches here): the
// rows' column layout, f = K u on owned dofs from u on it, and the force across x = cut
// (as crossing_force in equilibrium_kernels.hpp).
ColumnLayout lps_column_layout(const CoupledRowsInput& in);
void lps_matrix_free_apply(const CoupledRowsInput& in, const ColumnLayout& cols, const DeviceView<const double*>& u_col,
                           const DeviceView<double*>& f);
DoubleDouble lps_crossing_force(const CoupledRowsInput& in, const ColumnLayout& cols, bool pd_rows,
                                const DeviceView<const double*>& u_col, double cut, double reach, int comp);

// Weighted volume m of nodes [lo, hi) (lps_law.hpp), as the rows take it (lps_rows_detail.hpp).
DeviceView<double*> lps_weighted_volumes(const CoupledRowsInput& in, GO lo, GO hi);

}  // namespace fempd
