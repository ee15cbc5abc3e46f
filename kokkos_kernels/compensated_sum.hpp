// Double-double ("compensated") accumulation: sums whose result does not depend
// on the order of the terms beyond the final rounding, so that equilibrium sums
// of round-off size agree across rank counts. Error-free TwoSum (Knuth).
#pragma once

#include "kokkos_types.hpp"

namespace fempd {

struct DoubleDouble {
  double hi = 0.0, lo = 0.0;

  KOKKOS_INLINE_FUNCTION void add(double x) {
    const double s = hi + x;
    const double bp = s - hi;
    const double err = (hi - (s - bp)) + (x - bp);
    hi = s;
    lo += err;
  }
  KOKKOS_INLINE_FUNCTION void add(const DoubleDouble& o) {
    add(o.hi);
    add(o.lo);
  }
  KOKKOS_INLINE_FUNCTION double value() const { return hi + lo; }
};

// Reduction functor building block: derive from it and implement operator().
struct DoubleDoubleReduceBase {
  using value_type = DoubleDouble;
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const { v = DoubleDouble{}; }
  KOKKOS_INLINE_FUNCTION void join(value_type& dst, const value_type& src) const { dst.add(src); }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dst, const volatile value_type& src) const {
    DoubleDouble d{dst.hi, dst.lo};
    d.add(DoubleDouble{src.hi, src.lo});
    dst.hi = d.hi;
    dst.lo = d.lo;
  }
};

}  // namespace fempd
