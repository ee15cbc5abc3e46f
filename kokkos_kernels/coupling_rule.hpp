// The coupling rule: which terms each row of the operator holds (docs/theory.md, "The
// coupling rule"; coupled_csr.hpp). Every traversal of a row (coupled_rows_detail.hpp,
// lps_rows_detail.hpp, lps_matrix_free.cpp) asks the rule what the row holds rather
// than deciding it from the row's region, so another rule is a change here and in
// those answers' callers, not in every kernel.
//
// Coupled (fempd's, Zaccariotto et al. 2018): a PD row holds its bonds, to every
// node of its family; a FEM row the elements around it.
// Complement: the terms that rule drops - a FEM row holds the bonds from the PD
// nodes whose horizon holds it, a PD row its elements (cells with a FEM node). It is
// K_c of the out-of-balance forces o = -K_c u (src/diagnostics/out_of_balance_force.hpp).
#pragma once

#include <cstdint>

#include "kokkos_types.hpp"

namespace fempd {

struct CouplingRule {
  enum class Terms : std::uint8_t { Coupled, Complement };
  Terms terms = Terms::Coupled;

  KOKKOS_INLINE_FUNCTION bool complement() const { return terms == Terms::Complement; }
  // Whether a row holds bonds (else elements).
  KOKKOS_INLINE_FUNCTION bool bond_row(bool row_is_pd) const { return row_is_pd != complement(); }
  // A bond row's partners: its own family, or (complement) the PD nodes within a
  // horizon of it, found by walking the stencil.
  KOKKOS_INLINE_FUNCTION bool partners_are_family() const { return !complement(); }
  // A bond row's partners must be PD nodes (complement: the row's own family is empty).
  KOKKOS_INLINE_FUNCTION bool partners_must_be_pd() const { return complement(); }
  // An element row tests which cells around it are elements: a PD row's cells may
  // be all PD (complement); around a FEM node every cell is an element.
  KOKKOS_INLINE_FUNCTION bool element_cells_tested() const { return complement(); }
};

inline constexpr CouplingRule kCoupledRule{CouplingRule::Terms::Coupled};
inline constexpr CouplingRule kComplementRule{CouplingRule::Terms::Complement};

}  // namespace fempd
