// Partial-volume factors beta for one-point quadrature of the PD integral.
//
// beta(xi) is the fraction of the cell of family node j that lies inside the
// horizon disk (interval, sphere) of the source node i. Definitions follow
// P. Seleson, CMAME 282 (2014) 184-217, Sec. 3; the 1D rule is PA-HHB (fempd's
// base rule, docs/theory.md "Partial volumes"), which reproduces the seed's Eq. (5)
// (b/4 entries for a node at r = delta = 2 dx). Everything here works in units of the grid
// spacing: offsets are integers and the horizon is the ratio m = delta / dx, so
// grid distances such as 3 * 0.02 vs 0.06 never meet floating-point ties.
#pragma once

#include "kokkos_types.hpp"

namespace fempd::pd {

enum class PartialVolumeRule : int {
  FullArea = 0,    // FA: beta = 1 when |xi| <= delta
  HHB = 1,         // PA-HHB: linear ramp over delta -/+ dx/2 (the base rule of `moment`)
  PDLAMMPS = 2,    // PA-PDLAMMPS: the HHB ramp, cut off at |xi| = delta
  AnalyticArea = 3 // PA-AC: exact area of the neighbour cell inside the disk (2D)
};

// Tolerance on distances in units of dx: absorbs delta/dx = 2.9999999999999996.
inline constexpr double kDistanceTol = 1e-10;

// Area of {0<=X<=a, 0<=Y<=b, X^2+Y^2<=R^2} for a, b >= 0 (closed form).
KOKKOS_INLINE_FUNCTION double quadrant_area(double a, double b, double R) {
  a = a < R ? a : R;
  b = b < R ? b : R;
  if (a <= 0.0 || b <= 0.0) return 0.0;
  const double R2 = R * R;
  if (a * a + b * b <= R2) return a * b;
  // The circle crosses Y = b at X = x0 < a: rectangle up to x0, circular segment after.
  const double x0 = Kokkos::Experimental::sqrt(R2 - b * b);
  auto primitive = [R, R2](double x) {  // int sqrt(R^2 - X^2) dX
    const double s = Kokkos::Experimental::sqrt(R2 - x * x > 0.0 ? R2 - x * x : 0.0);
    return 0.5 * (x * s + R2 * Kokkos::Experimental::asin(x / R));
  };
  return b * x0 + primitive(a) - primitive(x0);
}

// Signed version over the corner (0,0)-(x,y): extends quadrant_area to any signs.
KOKKOS_INLINE_FUNCTION double signed_corner_area(double x, double y, double R) {
  const double sx = x < 0.0 ? -1.0 : 1.0;
  const double sy = y < 0.0 ? -1.0 : 1.0;
  return sx * sy * quadrant_area(sx * x, sy * y, R);
}

// Area of the square [cx-1/2, cx+1/2] x [cy-1/2, cy+1/2] inside the disk of radius
// R centred at the origin (unit cell size). Inclusion-exclusion over corners.
KOKKOS_INLINE_FUNCTION double cell_disk_area(double cx, double cy, double R) {
  const double x1 = cx - 0.5, x2 = cx + 0.5, y1 = cy - 0.5, y2 = cy + 0.5;
  return signed_corner_area(x2, y2, R) - signed_corner_area(x1, y2, R) -
         signed_corner_area(x2, y1, R) + signed_corner_area(x1, y1, R);
}

// beta of the rules that depend on |xi| alone (FA, HHB, PDLAMMPS), s = |xi| / dx,
// in 2D and 3D alike: the ramp over delta -/+ dx/2 is the same function of s.
KOKKOS_INLINE_FUNCTION double radial_partial_volume(PartialVolumeRule rule, double s, double m) {
  switch (rule) {
    case PartialVolumeRule::FullArea:
      return s <= m + kDistanceTol ? 1.0 : 0.0;
    case PartialVolumeRule::HHB:
      if (s <= m - 0.5 + kDistanceTol) return 1.0;
      if (s < m + 0.5 - kDistanceTol) return m + 0.5 - s;
      return 0.0;
    case PartialVolumeRule::PDLAMMPS:
      if (s <= m - 0.5 + kDistanceTol) return 1.0;
      if (s <= m + kDistanceTol) return m + 0.5 - s;
      return 0.0;
    case PartialVolumeRule::AnalyticArea:
      break;  // not radial: partial_volume_at
  }
  return 0.0;
}

// Whether a rule exists in this dimension: the exact cell-in-disk area (AC) is a
// 2D rule (a line has HHB as its exact overlap; a cube-in-sphere volume is not
// implemented).
inline bool partial_volume_rule_available(PartialVolumeRule rule, int dim) {
  return !(dim == 3 && rule == PartialVolumeRule::AnalyticArea);
}

// beta for a bond with offset (sx, sy, sz) in units of dx (any real offset: grids
// and general point sets alike) and horizon ratio m = delta/dx. dim = 1 ignores sy
// and sz, dim = 2 sz. Returns 0 for the source node itself, and for AC in 3D
// (partial_volume_rule_available).
KOKKOS_INLINE_FUNCTION double partial_volume_at(PartialVolumeRule rule, int dim, double sx, double sy,
                                                double m, double sz = 0.0) {
  if (dim == 1) sy = 0.0;
  if (dim != 3) sz = 0.0;
  const double s = Kokkos::Experimental::sqrt(sx * sx + sy * sy + sz * sz);
  if (s < kDistanceTol) return 0.0;
  if (dim == 1) {
    // In 1D the HHB ramp is exact interval overlap, so FA/HHB/PDLAMMPS/AC coincide
    // except at the cut-off; AC and HHB are the same rule on a line.
    if (rule == PartialVolumeRule::FullArea) return s <= m + kDistanceTol ? 1.0 : 0.0;
    if (s <= m - 0.5 + kDistanceTol) return 1.0;
    if (rule == PartialVolumeRule::PDLAMMPS && s > m + kDistanceTol) return 0.0;
    if (s < m + 0.5 - kDistanceTol) return m + 0.5 - s;
    return 0.0;
  }
  if (rule != PartialVolumeRule::AnalyticArea) return radial_partial_volume(rule, s, m);
  if (dim == 3) return 0.0;
  const double a = cell_disk_area(sx, sy, m);
  return a > 1e-14 ? (a < 1.0 ? a : 1.0) : 0.0;
}

// beta for a bond with integer grid offset (di, dj, dk).
KOKKOS_INLINE_FUNCTION double partial_volume(PartialVolumeRule rule, int dim, int di, int dj,
                                             double m, int dk = 0) {
  return partial_volume_at(rule, dim, double(di), double(dj), m, double(dk));
}

// Largest integer offset (per axis) that can have beta > 0.
KOKKOS_INLINE_FUNCTION int stencil_radius(double m) {
  return int(Kokkos::Experimental::ceil(m + 0.5 + kDistanceTol));
}

}  // namespace fempd::pd
