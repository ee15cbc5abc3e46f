// The row operations of each PD force model (pd_models.hpp): the public entry points
// of coupled_csr.hpp and matrix_free.hpp call the model's through
// pd::with_force_model, once per call. Element rows are the same in every model;
// each model's operations share them (coupled_rows_detail.hpp, RowWriter and the
// element-row walks).
//
// Bond-based: coupled_csr.cpp (graph and fill) and matrix_free.cpp (apply, crossing
// force), through the one traversal of coupled_rows_detail.hpp. State-based:
// lps_rows.cpp and lps_matrix_free.cpp, through LpsRowKernel (lps_rows_detail.hpp),
// whose rows reach two horizons.
#pragma once

#include "matrix_free.hpp"
#include "pd_models.hpp"

namespace fempd::detail {

template <class Model>
struct ModelRows;

// What every model supplies (a new model declares the same members):
//   mark_columns: the rows' columns in a new layout; with node_ptr, each row node's
//                 column count at node_ptr(n + 1);
//   fill:         columns and values into a graph of build_coupled_graph (values
//                 only: the same columns, new values);
//   assemble:     graph and fill in one go (a model may share its pre-pass between
//                 them);
//   matrix_free / apply / crossing: as make_matrix_free_rows, matrix_free_apply and
//                 matrix_free_crossing_force (matrix_free.hpp).
template <>
struct ModelRows<pd::BondBased> {
  static ColumnLayout mark_columns(const CoupledRowsInput& in, const DeviceView<size_t*>& node_ptr);
  static void fill(const CoupledRowsInput& in, CoupledRows& rows, bool values_only);
  static CoupledRows assemble(const CoupledRowsInput& in, const CoupledRows* recycle);
  static MatrixFreeRows matrix_free(const CoupledRowsInput& in);
  static void apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col, const DeviceView<double*>& f);
  static DoubleDouble crossing(const MatrixFreeRows& op, bool pd_rows, const DeviceView<const double*>& u_col,
                               double cut, double reach, int comp);
};

template <>
struct ModelRows<pd::StateBased> {
  static ColumnLayout mark_columns(const CoupledRowsInput& in, const DeviceView<size_t*>& node_ptr);
  static void fill(const CoupledRowsInput& in, CoupledRows& rows, bool values_only);
  static CoupledRows assemble(const CoupledRowsInput& in, const CoupledRows* recycle);
  static MatrixFreeRows matrix_free(const CoupledRowsInput& in);
  static void apply(const MatrixFreeRows& op, const DeviceView<const double*>& u_col, const DeviceView<double*>& f);
  static DoubleDouble crossing(const MatrixFreeRows& op, bool pd_rows, const DeviceView<const double*>& u_col,
                               double cut, double reach, int comp);
};

}  // namespace fempd::detail
