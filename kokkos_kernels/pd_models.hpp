// The PD force models as types (issue #12, item 2). A model says how far its rows
// reach and what it computes before the rows; the row operations of each model
// (graph, fill and refill, matrix-free apply, crossing force) are the
// specialisations of detail::ModelRows (model_rows.hpp), picked once per call by
// with_force_model. A new model is a new tag here, its ModelRows, and a line in
// with_force_model; no row loop tests which model it is in.
//
// - BondBased: PMB (bond_law.hpp). A row holds its family: one horizon. Pre-pass:
//   the block k e (x) e of each stencil offset, a table of at most a few hundred
//   entries (bond_block_table, coupled_rows_detail.hpp).
// - StateBased: linearised LPS (lps_law.hpp). A row holds its family's families,
//   through the partners' dilatations: two horizons. Pre-pass: the weighted volumes
//   of the nodes within one horizon (and the bulk rows' template; lps_rows_detail.hpp);
//   the matrix-free apply computes the dilatations of its columns first.
#pragma once

#include <type_traits>

namespace fempd::pd {

enum class ForceModel : int { BondBased = 0, StateBased = 1 };

struct BondBased {
  static constexpr ForceModel kModel = ForceModel::BondBased;
  static constexpr int kReachHorizons = 1;
};

struct StateBased {
  static constexpr ForceModel kModel = ForceModel::StateBased;
  static constexpr int kReachHorizons = 2;
};

// f(Model{}) for the model's tag; f's result for every tag must be of one type.
template <class F>
decltype(auto) with_force_model(ForceModel model, F&& f) {
  static_assert(std::is_same_v<decltype(f(BondBased{})), decltype(f(StateBased{}))>,
                "with_force_model: f must return one type for every model");
  if (model == ForceModel::StateBased) return f(StateBased{});
  return f(BondBased{});
}

// How many horizons a model's rows reach (column_reach, coupled_csr.hpp).
inline int reach_horizons(ForceModel model) {
  return with_force_model(model, [](auto tag) { return decltype(tag)::kReachHorizons; });
}

}  // namespace fempd::pd
