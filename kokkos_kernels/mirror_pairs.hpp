// The summation order of the equilibrium rows: entries 0 .. count - 1 of a row in
// global column order, taken as mirror pairs (k, count - 1 - k) from the ends
// inwards, then the middle one alone when count is odd. A bulk row's columns are
// symmetric about its node with equal coefficients, so on a linear field each pair
// cancels exactly; added one by one in order, the terms left the same rounding in
// every bulk row - an equilibrium floor growing as N (docs/stability.md).
#pragma once

#include "kokkos_types.hpp"

namespace fempd {

template <class Pair, class Single>
KOKKOS_INLINE_FUNCTION void for_mirror_pairs(size_t count, Pair&& pair, Single&& single) {
  for (size_t k = 0; k < count / 2; ++k) pair(k, count - 1 - k);
  if (count % 2) single(count / 2);
}

}  // namespace fempd
