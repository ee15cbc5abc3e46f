#include "bc/node_selection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace fempd {

namespace {
std::string point_text(const GridDesc& g, double x, double y, double z = 0.0) {
  std::ostringstream os;
  os.precision(10);
  os << "(" << x;
  if (g.dim >= 2) os << ", " << y;
  if (g.dim == 3) os << ", " << z;
  os << ")";
  return os.str();
}
// Grid indices from coordinates, clamped to [0, n - 1] while still doubles: a
// selector reaching 1e20 must not overflow the integer conversion.
GO first_index(double coordinate, double origin, double dx, double tol, GO n) {
  return GO(std::clamp(std::ceil((coordinate - origin - tol) / dx), 0.0, double(n - 1)));
}
GO last_index(double coordinate, double origin, double dx, double tol, GO n) {
  return GO(std::clamp(std::floor((coordinate - origin + tol) / dx), 0.0, double(n - 1)));
}

}  // namespace

std::vector<GO> select_nodes(const GridDesc& grid, const NodeSelector& sel) {
  const double tol = kCoordinateResolution * grid.dx;
  const double x1 = grid.x0 + grid.dx * double(grid.nx - 1);
  const double y1 = grid.y0 + grid.dx * double(grid.ny - 1);
  const double z1 = grid.z0 + grid.dx * double(grid.nz - 1);
  const bool three = grid.dim == 3;
  std::vector<GO> nodes;
  if (sel.kind == NodeSelector::Kind::Point) {
    const double fi = (sel.x - grid.x0) / grid.dx;
    const double fj = grid.dim >= 2 ? (sel.y - grid.y0) / grid.dx : 0.0;
    const double fk = three ? (sel.z - grid.z0) / grid.dx : 0.0;
    const double ri = std::round(fi), rj = std::round(fj), rk = std::round(fk);
    if (sel.x < grid.x0 - tol || sel.x > x1 + tol ||
        (grid.dim >= 2 && (sel.y < grid.y0 - tol || sel.y > y1 + tol)) ||
        (three && (sel.z < grid.z0 - tol || sel.z > z1 + tol)))
      throw Error("scene key '" + sel.where + "': the point " + point_text(grid, sel.x, sel.y, sel.z) +
                  " lies outside the domain");
    const double dist = grid.dx * (three ? std::hypot(fi - ri, fj - rj, fk - rk) : std::hypot(fi - ri, fj - rj));
    if (dist > tol)
      throw Error("scene key '" + sel.where + "': no node at " + point_text(grid, sel.x, sel.y, sel.z) +
                  " (the nearest is " +
                  point_text(grid, grid.x0 + ri * grid.dx, grid.y0 + rj * grid.dx, grid.z0 + rk * grid.dx) + ", " +
                  std::to_string(dist) + " away; spacing " + std::to_string(grid.dx) + ")");
    nodes.push_back(grid.node(GO(ri), GO(rj), GO(rk)));
    return nodes;
  }
  if (sel.kind == NodeSelector::Kind::Segment) {
    // Nodes within tol of the segment, in order along it.
    const double ex = sel.x2 - sel.x, ey = sel.y2 - sel.y, len2 = ex * ex + ey * ey;
    const double xlo = std::min(sel.x, sel.x2), xhi = std::max(sel.x, sel.x2);
    const double ylo = std::min(sel.y, sel.y2), yhi = std::max(sel.y, sel.y2);
    const GO i0 = first_index(xlo, grid.x0, grid.dx, tol, grid.nx);
    const GO i1 = last_index(xhi, grid.x0, grid.dx, tol, grid.nx);
    const GO j0 = grid.dim == 2 ? first_index(ylo, grid.y0, grid.dx, tol, grid.ny) : 0;
    const GO j1 = grid.dim == 2 ? last_index(yhi, grid.y0, grid.dx, tol, grid.ny) : 0;
    std::vector<std::pair<double, GO>> along;
    for (GO j = j0; j <= j1; ++j)
      for (GO i = i0; i <= i1; ++i) {
        const GO g = grid.node(i, j);
        const double px = grid.x(g) - sel.x, py = grid.y(g) - sel.y;
        const double s = len2 > 0 ? std::clamp((px * ex + py * ey) / len2, 0.0, 1.0) : 0.0;
        if (std::hypot(px - s * ex, py - s * ey) <= tol) along.emplace_back(s, g);
      }
    std::sort(along.begin(), along.end());
    for (const auto& a : along) nodes.push_back(a.second);
    if (nodes.empty())
      throw Error("scene key '" + sel.where + "': no node lies on the segment from " +
                  point_text(grid, sel.x, sel.y) + " to " + point_text(grid, sel.x2, sel.y2));
    return nodes;
  }
  const Box& b = sel.box;
  if (b.xmax < grid.x0 - tol || b.xmin > x1 + tol ||
      (grid.dim >= 2 && (b.ymax < grid.y0 - tol || b.ymin > y1 + tol)) ||
      (three && (b.zmax < grid.z0 - tol || b.zmin > z1 + tol)))
    throw Error("scene key '" + sel.where + "': the box lies outside the domain");
  const GO i0 = first_index(b.xmin, grid.x0, grid.dx, tol, grid.nx);
  const GO i1 = last_index(b.xmax, grid.x0, grid.dx, tol, grid.nx);
  GO j0 = 0, j1 = 0, k0 = 0, k1 = 0;
  if (grid.dim >= 2) {
    j0 = first_index(b.ymin, grid.y0, grid.dx, tol, grid.ny);
    j1 = last_index(b.ymax, grid.y0, grid.dx, tol, grid.ny);
  }
  if (three) {
    k0 = first_index(b.zmin, grid.z0, grid.dx, tol, grid.nz);
    k1 = last_index(b.zmax, grid.z0, grid.dx, tol, grid.nz);
  }
  for (GO k = k0; k <= k1; ++k)
    for (GO j = j0; j <= j1; ++j)
      for (GO i = i0; i <= i1; ++i) nodes.push_back(grid.node(i, j, k));
  if (nodes.empty())
    throw Error("scene key '" + sel.where + "': the box contains no node of the grid");
  return nodes;
}

}  // namespace fempd
