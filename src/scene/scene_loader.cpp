// Scene reading and validation. Order: file -> --set -> variants -> --set again
// -> parameters -> sections -> unknown-key check. Every message names the key.
#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "kokkos_kernels/cutouts.hpp"
#include "kokkos_kernels/lps_law.hpp"
#include "scene/measured_dissipation.hpp"
#include "scene/scene.hpp"
#include "scene/scene_3d_checks.hpp"
#include "scene/scene_text.hpp"
#include "scene/scene_node.hpp"
#include "scene/yaml_checks.hpp"

namespace fempd {

namespace {

// Whether text names the coordinate x or y as a variable (not inside another name).
bool mentions_coordinates(const std::string& text) {
  for (size_t k = 0; k < text.size(); ++k) {
    if (text[k] != 'x' && text[k] != 'y' && text[k] != 'z') continue;
    const auto part_of_name = [&](size_t q) { return std::isalnum((unsigned char)text[q]) || text[q] == '_'; };
    if ((k == 0 || !part_of_name(k - 1)) && (k + 1 == text.size() || !part_of_name(k + 1))) return true;
  }
  return false;
}

// A modulus or stiffness: positive and a normal double (a subnormal one has lost
// its digits, and every stiffness built from it underflows).
double positive_modulus(const SceneNode& node, const std::string& key) {
  const double v = node.number(key);
  if (!(v > 0)) throw Error("scene key '" + node.key_path(key) + "': must be positive, got " + format_number(v));
  if (v < DBL_MIN)
    throw Error("scene key '" + node.key_path(key) + "': " + format_number(v) +
                " is below the smallest normal double (" + format_number(DBL_MIN) + "); rescale the units");
  return v;
}

// Whether (b - a) / dx is a whole number, within rel_tol of it.
bool whole_spacings(double a, double b, double dx, double rel_tol) {
  const double n = (b - a) / dx, r = std::round(n);
  return std::fabs(n - r) <= rel_tol * std::max(1.0, std::fabs(r));
}

// A whole-number count of spacings in [a, b], tolerant of round-off.
long long spacing_count(double a, double b, double dx, const std::string& where) {
  const double n = (b - a) / dx;
  const double r = std::round(n);
  if (!whole_spacings(a, b, dx, kCoordinateResolution))
    throw Error(where + ": the length " + format_number(b - a) + " is not a whole number of spacings " +
                format_number(dx) + " (" + format_number(n) + ")");
  return static_cast<long long>(r);
}

std::pair<double, double> read_range(const SceneNode& node, const std::string& key,
                                     bool allow_empty_width = false) {
  const std::vector<double> v = node.numbers(key);
  if (v.size() != 2)
    throw Error("scene key '" + node.key_path(key) + "': expected [min, max], got " +
                std::to_string(v.size()) + " numbers");
  if (!(v[1] > v[0]) && !(allow_empty_width && v[1] == v[0]))
    throw Error("scene key '" + node.key_path(key) + "': max " + format_number(v[1]) +
                (allow_empty_width ? " must not be below min " : " must exceed min ") + format_number(v[0]));
  return {v[0], v[1]};
}

// Variants: `variants: {P: {V: {key.path: value, ...}}}` applies the overrides of
// entry V when the string parameter P has the value V (e.g. model: fem|pd|coupled).
void apply_variants(YAML::Node& root, Scene& scene) {
  const YAML::Node variants = root["variants"];
  if (!variants.IsDefined() || variants.IsNull()) return;
  if (!variants.IsMap())
    throw Error("scene key 'variants': expected a map of parameter: {value: {key.path: value}}");
  for (const auto& kv : variants) {
    const std::string param = kv.first.as<std::string>();
    const YAML::Node choices = kv.second;
    if (!choices.IsMap())
      throw Error("scene key 'variants." + param + "': expected a map of value: {key.path: value}");
    std::string names;
    for (const auto& c : choices) names += (names.empty() ? "" : ", ") + c.first.as<std::string>();
    const YAML::Node params = root["parameters"];
    if (!params.IsDefined() || !params.IsMap())
      throw Error("scene key 'parameters' must be a map: it holds the selector '" + param + "' of the variants (" +
                  names + ")");
    const YAML::Node chosen_value = params[param];
    if (!chosen_value.IsDefined() || !chosen_value.IsScalar())
      throw Error("scene key 'parameters." + param + "' is missing: it selects one of the variants (" +
                  names + ")");
    const std::string value = chosen_value.Scalar();
    const YAML::Node chosen = choices[value];
    if (!chosen.IsDefined())
      throw Error("scene key 'parameters." + param + "': unknown variant '" + value + "' (the scene has: " +
                  names + ")");
    if (!chosen.IsMap() && !chosen.IsNull())
      throw Error("scene key 'variants." + param + "." + value + "': expected a map of key.path: value");
    if (chosen.IsMap())
      for (const auto& o : chosen)
        set_path(root, o.first.as<std::string>(), YAML::Clone(o.second),
                 "scene key 'variants." + param + "." + value + "." + o.first.as<std::string>() + "'");
    scene.variants.emplace_back(param, value);
  }
}

bool is_variant_selector(const Scene& scene, const std::string& name) {
  for (const auto& [param, value] : scene.variants)
    if (param == name) return true;
  return false;
}

void read_parameters(const SceneNode& root, Scene& scene) {
  ParameterTable& params = scene.parameters;
  const auto node = root.optional_child("parameters");
  if (!node) return;
  if (!node->is_map()) throw Error("scene key 'parameters': expected a map of name: number");
  for (const std::string& name : node->keys()) {
    if (is_variant_selector(scene, name)) continue;  // a string, consumed by the variants
    const bool ident = !name.empty() && (std::isalpha((unsigned char)name[0]) || name[0] == '_') &&
                       std::all_of(name.begin(), name.end(), [](unsigned char c) {
                         return std::isalnum(c) || c == '_';
                       });
    if (!ident) throw Error("scene key 'parameters." + name + "': not a valid parameter name");
    if (name == "x" || name == "y" || name == "z")
      throw Error("scene key 'parameters." + name + "': x, y and z are reserved for coordinates");
    // Earlier parameters may be used by later ones (node reads with `params`).
    params[name] = node->number(name);
  }
}

DomainSpec read_domain(const SceneNode& root) {
  const SceneNode d = root.child("domain");
  DomainSpec dom;
  const long long dim = d.integer("dimension");
  if (dim < 1 || dim > 3)
    throw Error("scene key 'domain.dimension': must be 1, 2 or 3, got " + std::to_string(dim));
  dom.dim = int(dim);
  std::tie(dom.xmin, dom.xmax) = read_range(d, "x");
  if (dom.dim >= 2) std::tie(dom.ymin, dom.ymax) = read_range(d, "y");
  if (dom.dim == 3) std::tie(dom.zmin, dom.zmax) = read_range(d, "z");
  const bool has_spacing = d.has("spacing"), has_nodes = d.has("nodes");
  if (has_spacing == has_nodes)
    throw Error("scene key 'domain': give exactly one of 'spacing' or 'nodes'");
  constexpr long long kMaxNodes = 500'000'000;  // local indices are 32-bit
  if (has_spacing) {
    dom.spacing = d.number("spacing");
    if (!(dom.spacing > 0))
      throw Error("scene key 'domain.spacing': must be positive, got " + format_number(dom.spacing));
    // Node counts as doubles first: a tiny spacing must not overflow an integer.
    double nodes = (dom.xmax - dom.xmin) / dom.spacing + 1;
    if (dom.dim >= 2) nodes *= (dom.ymax - dom.ymin) / dom.spacing + 1;
    if (dom.dim == 3) nodes *= (dom.zmax - dom.zmin) / dom.spacing + 1;
    if (nodes > kMaxNodes)
      throw Error("scene key 'domain.spacing': " + format_number(dom.spacing) +
                  " gives more than " + std::to_string(kMaxNodes) + " nodes");
    dom.nx = spacing_count(dom.xmin, dom.xmax, dom.spacing, "scene key 'domain.spacing' (x)") + 1;
    if (dom.dim >= 2)
      dom.ny = spacing_count(dom.ymin, dom.ymax, dom.spacing, "scene key 'domain.spacing' (y)") + 1;
    if (dom.dim == 3)
      dom.nz = spacing_count(dom.zmin, dom.zmax, dom.spacing, "scene key 'domain.spacing' (z)") + 1;
  } else if (dom.dim == 1) {
    dom.nx = d.integer("nodes");
    if (dom.nx < 2 || dom.nx > kMaxNodes)
      throw Error("scene key 'domain.nodes': must be between 2 and " + std::to_string(kMaxNodes) +
                  ", got " + std::to_string(dom.nx));
    dom.spacing = (dom.xmax - dom.xmin) / double(dom.nx - 1);
  } else {
    const std::vector<double> n = d.numbers("nodes");
    const size_t want = size_t(dom.dim);
    bool ok = n.size() == want;
    double total = 1;
    for (size_t a = 0; ok && a < want; ++a) {
      ok = n[a] == std::floor(n[a]) && n[a] >= 2;
      total *= n[a];
    }
    if (!ok || total > kMaxNodes)
      throw Error("scene key 'domain.nodes': expected " + std::string(dom.dim == 2 ? "[nx, ny]" : "[nx, ny, nz]") +
                  ", whole numbers >= 2 (at most " + std::to_string(kMaxNodes) + " nodes)");
    dom.nx = (long long)n[0];
    dom.ny = (long long)n[1];
    if (dom.dim == 3) dom.nz = (long long)n[2];
    dom.spacing = (dom.xmax - dom.xmin) / double(dom.nx - 1);
    const double dy = (dom.ymax - dom.ymin) / double(dom.ny - 1);
    const double dz = dom.dim == 3 ? (dom.zmax - dom.zmin) / double(dom.nz - 1) : dom.spacing;
    if (std::fabs(dy - dom.spacing) > kOnGridTolerance * dom.spacing ||
        std::fabs(dz - dom.spacing) > kOnGridTolerance * dom.spacing)
      throw Error("scene key 'domain.nodes': the grid must be square (dx = dy" + std::string(dom.dim == 3 ? " = dz" : "") +
                  "); got dx = " + format_number(dom.spacing) + ", dy = " + format_number(dy) +
                  (dom.dim == 3 ? ", dz = " + format_number(dz) : std::string()));
  }
  // Regions and selectors are matched to nodes within kOnGridTolerance dx (regions) and
  // kCoordinateResolution dx (points; kokkos_kernels/grid.hpp): coordinates must resolve a small fraction of the spacing. Far from the
  // origin they do not (x near 1e15 is resolved to 0.125), and nodes would be
  // assigned to the wrong region without a sign.
  const double resolution = coordinate_resolution(grid_of(dom));
  if (resolution > kCoordinateResolution * dom.spacing)
    throw Error("scene key 'domain.x': coordinates reach " + format_number(resolution / DBL_EPSILON) +
                ", where double precision resolves only " + format_number(resolution) + ", " +
                format_number(resolution / dom.spacing) + " of the spacing " + format_number(dom.spacing) +
                " (at most " + format_number(kCoordinateResolution) +
                " is needed to place nodes in regions); move the domain nearer the origin");
  return dom;
}

// A box read from `node` (x, and y in 2D), checked to lie inside the domain.
Box read_box_inside(const SceneNode& node, const DomainSpec& dom, const std::string& what) {
  const double big = kUnbounded, tol = kOnGridTolerance * dom.spacing;
  Box box{};
  std::tie(box.xmin, box.xmax) = read_range(node, "x");
  if (dom.dim >= 2) std::tie(box.ymin, box.ymax) = read_range(node, "y");
  else box.ymin = -big, box.ymax = big;
  if (dom.dim == 3) std::tie(box.zmin, box.zmax) = read_range(node, "z");
  const bool inside = box.xmin >= dom.xmin - tol && box.xmax <= dom.xmax + tol &&
                      (dom.dim == 1 || (box.ymin >= dom.ymin - tol && box.ymax <= dom.ymax + tol)) &&
                      (dom.dim < 3 || (box.zmin >= dom.zmin - tol && box.zmax <= dom.zmax + tol));
  auto range = [](const char* axis, double lo, double hi) {
    return std::string(", ") + axis + " in [" + format_number(lo) + ", " + format_number(hi) + "]";
  };
  if (!inside)
    throw Error("scene key '" + node.path() + "': the " + what + " x in [" + format_number(box.xmin) + ", " +
                format_number(box.xmax) + "]" + (dom.dim >= 2 ? range("y", box.ymin, box.ymax) : "") +
                (dom.dim == 3 ? range("z", box.zmin, box.zmax) : "") + " lies outside the domain");
  return box;
}

bool boxes_overlap(const Box& a, const Box& b, int dim, double tol) {
  const bool x = a.xmin < b.xmax - tol && b.xmin < a.xmax - tol;
  return x && (dim == 1 || (a.ymin < b.ymax - tol && b.ymin < a.ymax - tol)) &&
         (dim < 3 || (a.zmin < b.zmax - tol && b.zmin < a.zmax - tol));
}

// domain.cutouts: boxes taken out of the rectangle or block (kokkos_kernels/cutouts.hpp).
// Faces on grid planes, so that every cell is in the body or out of it whole.
std::vector<Box> read_cutouts(const SceneNode& root, const DomainSpec& dom) {
  std::vector<Box> boxes;
  const SceneNode d = root.child("domain");
  const auto list = d.optional_child("cutouts");
  if (!list) return boxes;
  if (dom.dim == 1)
    throw Error("scene key 'domain.cutouts': cut-outs need a 2D or 3D domain (domain.y); in 1D one would split the bar");
  const bool three = dom.dim == 3;
  if (!list->is_sequence())
    throw Error(std::string("scene key 'domain.cutouts': expected a list of boxes {x: [a, b], y: [c, d]") +
                (three ? ", z: [e, f]}" : "}"));
  for (size_t i = 0; i < list->size(); ++i) {
    const SceneNode c = list->element(i);
    const Box box = read_box_inside(c, dom, "cut-out");
    auto on_grid = [&](double v, double origin) { return whole_spacings(origin, v, dom.spacing, kOnGridTolerance); };
    const bool z_on_grid = !three || (on_grid(box.zmin, dom.zmin) && on_grid(box.zmax, dom.zmin));
    if (!on_grid(box.xmin, dom.xmin) || !on_grid(box.xmax, dom.xmin) || !on_grid(box.ymin, dom.ymin) ||
        !on_grid(box.ymax, dom.ymin) || !z_on_grid)
      throw Error("scene key '" + c.path() + "': a cut-out's " + (three ? "faces must lie on grid planes" : "edges must lie on grid lines") +
                  " (spacing " + format_number(dom.spacing) + " from x = " + format_number(dom.xmin) + ", y = " +
                  format_number(dom.ymin) + (three ? ", z = " + format_number(dom.zmin) : "") +
                  "), so that every element is in the body or out of it");
    boxes.push_back(box);
  }
  // Something must be left: a cell whose centre no cut-out holds.
  const GridDesc grid = grid_of(dom);
  bool any_cell = false;
  for (GO ck = 0; ck + 1 < (three ? grid.nz : 2) && !any_cell; ++ck)
    for (GO cj = 0; cj + 1 < grid.ny && !any_cell; ++cj)
      for (GO ci = 0; ci + 1 < grid.nx && !any_cell; ++ci)
        any_cell = !cell_is_cut(boxes.data(), boxes.size(), grid, ci, cj, ck);
  if (!any_cell) throw Error("scene key 'domain.cutouts': the cut-outs take out the whole domain");
  return boxes;
}

// material.zones: boxes of another modulus. An edge off the grid lines is legal
// (elements take the modulus at their centre, bonds the fraction they cross) but
// warned about: the FEM interface then moves to the nearest cell boundary.
std::vector<MaterialZone> read_material_zones(const SceneNode& m, const DomainSpec& dom,
                                              std::vector<std::string>& warnings) {
  std::vector<MaterialZone> zones;
  const auto list = m.optional_child("zones");
  if (!list) return zones;
  if (!list->is_sequence()) throw Error("scene key 'material.zones': expected a list of boxes with E");
  const double tol = kOnGridTolerance * dom.spacing;
  for (size_t i = 0; i < list->size(); ++i) {
    const SceneNode z = list->element(i);
    MaterialZone zone;
    zone.box = read_box_inside(z, dom, "material zone");
    zone.E = positive_modulus(z, "E");
    for (size_t k = 0; k < zones.size(); ++k)
      if (boxes_overlap(zone.box, zones[k].box, dom.dim, tol))
        throw Error("scene key '" + z.path() + "': overlaps material.zones[" + std::to_string(k) +
                    "]; zones must not overlap");
    auto off_grid = [&](double v, double origin) { return !whole_spacings(origin, v, dom.spacing, kOnGridTolerance); };
    bool off = off_grid(zone.box.xmin, dom.xmin) || off_grid(zone.box.xmax, dom.xmin);
    if (dom.dim >= 2) off = off || off_grid(zone.box.ymin, dom.ymin) || off_grid(zone.box.ymax, dom.ymin);
    if (dom.dim == 3) off = off || off_grid(zone.box.zmin, dom.zmin) || off_grid(zone.box.zmax, dom.zmin);
    if (off)
      warnings.push_back(z.path() + ": an edge lies between grid lines; elements take the modulus at their centre");
    zones.push_back(zone);
  }
  return zones;
}

MaterialSpec read_material(const SceneNode& root, const DomainSpec& dom, std::vector<std::string>& warnings) {
  const int dim = dom.dim;
  const SceneNode m = root.child("material");
  MaterialSpec mat;
  mat.E = positive_modulus(m, "E");
  if (dim == 1) {
    mat.area = m.number_or("area", 1.0);
    if (!(mat.area > 0))
      throw Error("scene key 'material.area': must be positive, got " + format_number(mat.area));
  } else if (dim == 3) {
    // A solid: no thickness or plane model. nu defaults to bond-based PD's 1/4.
    mat.nu = m.number_or("nu", 0.25);
    if (!(mat.nu > -1.0 && mat.nu < 0.5))
      throw Error("scene key 'material.nu': must lie in (-1, 0.5), got " + format_number(mat.nu));
  } else {
    mat.thickness = m.number_or("thickness", 1.0);
    if (!(mat.thickness > 0))
      throw Error("scene key 'material.thickness': must be positive, got " +
                  format_number(mat.thickness));
    mat.nu = m.number_or("nu", 1.0 / 3.0);
    if (!(mat.nu > -1.0 && mat.nu < 0.5))
      throw Error("scene key 'material.nu': must lie in (-1, 0.5), got " + format_number(mat.nu));
    const std::string plane = lower(m.text_or("plane", "stress"));
    if (plane == "stress") mat.plane = pd::PlaneModel::Stress;
    else if (plane == "strain") mat.plane = pd::PlaneModel::Strain;
    else throw Error("scene key 'material.plane': must be 'stress' or 'strain', got '" + plane + "'");
  }
  mat.zones = read_material_zones(m, dom, warnings);
  return mat;
}

std::vector<Box> read_regions(const SceneNode& root, const DomainSpec& dom) {
  std::vector<Box> boxes;
  const auto regions = root.optional_child("regions");
  if (!regions) return boxes;
  const auto pd = regions->optional_child("pd");
  if (!pd) return boxes;
  const double big = kUnbounded;
  if (pd->is_scalar()) {
    if (lower(pd->as_text()) != "all")
      throw Error("scene key 'regions.pd': expected a list of boxes or 'all', got '" +
                  pd->as_text() + "'");
    Box all{dom.xmin, dom.xmax, dom.dim >= 2 ? dom.ymin : -big, dom.dim >= 2 ? dom.ymax : big};
    if (dom.dim == 3) all.zmin = dom.zmin, all.zmax = dom.zmax;
    boxes.push_back(all);
    return boxes;
  }
  if (!pd->is_sequence()) throw Error("scene key 'regions.pd': expected a list of boxes or 'all'");
  for (size_t i = 0; i < pd->size(); ++i) {
    const SceneNode item = pd->element(i);
    boxes.push_back(read_box_inside(item, dom, "PD region"));
    if (nodes_in_box(boxes.back(), dom) == 0)
      throw Error("scene key '" + item.path() + "': the PD region contains no node of the grid (spacing " +
                  format_number(dom.spacing) + "); widen it to hold at least one grid line");
  }
  return boxes;
}

pd::PartialVolumeRule parse_rule(const std::string& text, const std::string& where) {
  const std::string t = lower(text);
  if (t == "hhb" || t == "pa-hhb") return pd::PartialVolumeRule::HHB;
  if (t == "fa" || t == "full") return pd::PartialVolumeRule::FullArea;
  if (t == "pdlammps" || t == "pa-pdlammps") return pd::PartialVolumeRule::PDLAMMPS;
  if (t == "ac" || t == "pa-ac") return pd::PartialVolumeRule::AnalyticArea;
  throw Error("scene key '" + where + "': unknown partial-volume rule '" + text +
              "' (expected hhb, fa, pdlammps, ac or moment)");
}

PeridynamicsSpec read_peridynamics(const SceneNode& root, const DomainSpec& dom) {
  const SceneNode p = root.child("peridynamics");
  PeridynamicsSpec spec;
  const bool has_m = p.has("m"), has_delta = p.has("delta");
  if (has_m == has_delta)
    throw Error("scene key 'peridynamics': give exactly one of 'm' (delta / spacing) or 'delta'");
  if (has_m) {
    spec.m = p.number("m");
    spec.delta = spec.m * dom.spacing;
  } else {
    spec.delta = p.number("delta");
    spec.m = spec.delta / dom.spacing;
  }
  if (!(spec.m >= 1.0 - 1e-12))
    throw Error("scene key 'peridynamics." + std::string(has_m ? "m" : "delta") +
                "': the horizon " + format_number(spec.delta) + " is below the grid spacing " +
                format_number(dom.spacing) + " (m = " + format_number(spec.m) + " < 1)");
  if (spec.m > 50)
    throw Error("scene key 'peridynamics': horizon ratio m = " + format_number(spec.m) +
                " exceeds the supported maximum of 50");
  const std::string model = lower(p.text_or("model", "bond"));
  if (model == "lps") spec.model = PeridynamicsSpec::Model::Lps;
  else if (model != "bond")
    throw Error("scene key 'peridynamics.model': unknown model '" + brief(model) + "' (expected bond or lps)");
  if (p.has("micromodulus")) {
    if (spec.model == PeridynamicsSpec::Model::Lps)
      throw Error("scene key 'peridynamics.micromodulus': only with model: bond (lps takes material.E and nu)");
    spec.micromodulus = positive_modulus(p, "micromodulus");
  }
  // The state-based rows sum each row in a box on the stack (kokkos_kernels/lps_rows.cpp).
  if (spec.model == PeridynamicsSpec::Model::Lps && spec.m > 6.0 + 1e-12)
    throw Error("scene key 'peridynamics': model: lps supports horizon ratios m <= 6, got m = " +
                format_number(spec.m));
  // In 3D the box is 17^3 blocks at m = 3 (354 KB), and a row reaches its partners'
  // partners, 6 nodes each way along an axis: 1173 node columns, 6.6 times a
  // bond-based row's 179.
  if (spec.model == PeridynamicsSpec::Model::Lps && dom.dim == 3 && spec.m > 3.0 + 1e-12)
    throw Error("scene key 'peridynamics': model: lps in 3D supports horizon ratios m <= 3, got m = " +
                format_number(spec.m));
  if (p.has("partial_volume")) {
    const std::string rule = lower(p.text("partial_volume"));
    spec.moment = rule == "moment";
    if (!spec.moment) spec.rule = parse_rule(rule, "peridynamics.partial_volume");
  }
  if (spec.moment) spec.rule = parse_rule(p.text_or("moment_base", "hhb"), "peridynamics.moment_base");
  if (!spec.moment && p.has("moment_base"))
    throw Error("scene key 'peridynamics.moment_base': only with partial_volume: moment");
  if (p.has("surface_correction")) {
    const std::string method = lower(p.text("surface_correction"));
    if (method != "energy" && method != "none")
      throw Error("scene key 'peridynamics.surface_correction': unknown method '" + brief(method) +
                  "' (expected energy or none)");
    spec.surface_correction = method == "energy";
    // The state-based rows normalise by each node's weighted volume over the family
    // it has; scaling their bonds as well is a correction of another model.
    if (spec.surface_correction && spec.model == PeridynamicsSpec::Model::Lps)
      throw Error("scene key 'peridynamics.surface_correction': the energy method corrects bond-based PD "
                  "(model: bond); model: lps takes none");
  }
  return spec;
}

std::pair<double, double> read_point(const SceneNode& node, const DomainSpec& dom);

// cracks: a list of `segment: [[x1, y1], [x2, y2]]`; in 3D the segment is drawn in
// x-y and the crack runs through the whole thickness (the plane over the segment, all
// z). Where a crack meets the FEM region and whether it cuts any bond depend on the
// grid: model/crack_checks.hpp.
std::vector<CrackSpec> read_cracks(const SceneNode& root, const Scene& scene) {
  std::vector<CrackSpec> cracks;
  const auto list = root.optional_child("cracks");
  if (!list) return cracks;
  if (!list->is_sequence())
    throw Error("scene key 'cracks': expected a list of cracks, each '- segment: [[x1, y1], [x2, y2]]'");
  const bool through = scene.domain.dim == 3;  // a segment in x-y, through the whole thickness
  if (scene.domain.dim == 1)
    throw Error("scene key 'cracks': pre-cracks need a 2D domain (domain.y); in 1D a crack would split the bar");
  if (scene.pd_regions.empty())
    throw Error("scene key 'cracks': the scene has no PD region (regions.pd); a crack breaks PD bonds, "
                "so it must lie inside one");
  for (size_t i = 0; i < list->size(); ++i) {
    const SceneNode item = list->element(i);
    if (!item.is_map() || !item.has("segment"))
      throw Error("scene key '" + item.path() + "': expected 'segment: [[x1, y1], [x2, y2]]'");
    const SceneNode seg = item.child("segment");
    if (!seg.is_sequence() || seg.size() != 2)
      throw Error("scene key '" + seg.path() + "': expected two end points [[x1, y1], [x2, y2]]");
    auto end_point = [&](const SceneNode& p) -> std::pair<double, double> {
      if (!through) return read_point(p, scene.domain);
      const std::vector<double> xy = p.as_numbers();
      if (xy.size() != 2)
        throw Error("scene key '" + p.path() + "': in 3D a crack's segment is drawn in x-y ([x, y]; the crack runs "
                    "through the whole thickness), got " + std::to_string(xy.size()) + " coordinate(s)");
      return {xy[0], xy[1]};
    };
    CrackSpec c;
    std::tie(c.x0, c.y0) = end_point(seg.element(0));
    std::tie(c.x1, c.y1) = end_point(seg.element(1));
    c.where = seg.path();
    const double len = std::hypot(c.x1 - c.x0, c.y1 - c.y0);
    if (!(len > kCoordinateResolution * scene.domain.spacing))
      throw Error("scene key '" + seg.path() + "': the crack's two ends coincide; give a segment of some length");
    cracks.push_back(c);
  }
  return cracks;
}

// fracture.softening: {strength: f_t} (the peak stretch f_t / E, the stretch of a
// bond along a uniaxial stress f_t) or {ratio: k} (s_final / s_peak = k); the
// branch's shape: linear, or bilinear with its kink at kink_stretch of the branch and
// kink_force of the peak force (Petersson's 2/9 and 1/3 unless given); tolerance of
// the Newton solves; control: {dissipation: tau, steps: n}, dissipation control
// (src/app/dissipation_step.hpp). Bond-based only: a state-based bond's force depends on its
// neighbours' through the dilatation, and its tangent is not a factor per bond
// (kokkos_kernels/bond_softening.hpp).
FractureSpec::Softening read_softening(const SceneNode& node, const Scene& scene, const FractureSpec& spec) {
  if (!node.is_map())
    throw Error("scene key 'fracture.softening': must be a map, e.g. {strength: 2.7} or {ratio: 10}");
  if (scene.peridynamics->model == PeridynamicsSpec::Model::Lps)
    throw Error("scene key 'fracture.softening': bond-based PD only (peridynamics.model: bond); a state-based "
                "bond's tangent couples it to its neighbours' dilatations");
  if (spec.rule != FractureSpec::Break::All)
    throw Error("scene key 'fracture.softening': bonds soften rather than break one at a time; "
                "fracture.break: most_stretched does not apply");
  const bool by_strength = node.has("strength"), by_ratio = node.has("ratio");
  if (by_strength == by_ratio)
    throw Error("scene key 'fracture.softening': give exactly one of 'strength' (the tensile strength, a stress) "
                "or 'ratio' (the stretch at which a bond is broken over its peak stretch, > 1)");
  FractureSpec::Softening soft;
  const std::string shape_name = lower(node.text_or("shape", "linear"));
  pd::SofteningShape shape;  // linear unless fracture.softening.shape says otherwise
  if (shape_name == "bilinear") {
    shape = {2.0 / 9.0, 1.0 / 3.0};
    shape.kink_stretch = node.number_or("kink_stretch", shape.kink_stretch);
    if (!(shape.kink_stretch > 0 && shape.kink_stretch < 1))
      throw Error("scene key 'fracture.softening.kink_stretch': where the kink lies on the softening branch, as a "
                  "fraction of the way from the peak stretch to the stretch that breaks the bond; must lie in "
                  "(0, 1), got " + format_number(shape.kink_stretch));
    shape.kink_force = node.number_or("kink_force", shape.kink_force);
    if (!(shape.kink_force > 0 && shape.kink_force < 1))
      throw Error("scene key 'fracture.softening.kink_force': the force at the kink over the peak force; must lie "
                  "in (0, 1), got " + format_number(shape.kink_force));
  } else if (shape_name == "linear") {
    for (const char* key : {"kink_stretch", "kink_force"})
      if (node.has(key))
        throw Error(std::string("scene key 'fracture.softening.") + key +
                    "': a kink belongs to a bilinear branch; add shape: bilinear");
  } else {
    throw Error("scene key 'fracture.softening.shape': must be 'linear' or 'bilinear', got '" + brief(shape_name) + "'");
  }
  const double s0 = spec.critical_stretch;
  double peak = 0;
  if (by_strength) {
    const double ft = node.number("strength");
    if (!(ft > 0) || !std::isfinite(ft))
      throw Error("scene key 'fracture.softening.strength': must be a positive number, got " + format_number(ft));
    peak = ft / scene.material.E;
    if (!(peak < s0))
      throw Error("scene key 'fracture.softening.strength': " + format_number(ft) + " gives a peak stretch " +
                  format_number(peak) + " (strength / E) at or above the brittle bond's s0 = " +
                  format_number(s0) + " at this horizon, so no softening branch has the work of separation G0; "
                  "lower the strength or the horizon (s0 grows as 1 / sqrt(delta))");
  } else {
    const double k = node.number("ratio");
    if (!(k > 1 && k <= 1e6))
      throw Error("scene key 'fracture.softening.ratio': the broken bond's stretch over its peak stretch must "
                  "lie in (1, 1e6], got " + format_number(k));
    peak = pd::peak_stretch_for_ratio(s0, k, shape);
  }
  soft.law = pd::softening_law(s0, peak, shape);
  soft.max_bisection = node.number_or("max_bisection", soft.max_bisection);
  if (!(soft.max_bisection >= 1 && soft.max_bisection <= 1e9))
    throw Error("scene key 'fracture.softening.max_bisection': how many times finer than the smallest load step "
                "a stalled step may be bisected; must lie in [1, 1e9], got " + format_number(soft.max_bisection));
  soft.tolerance = node.number_or("tolerance", soft.tolerance);
  if (!(soft.tolerance > 0 && soft.tolerance < 1))
    throw Error("scene key 'fracture.softening.tolerance': must lie in (0, 1), got " +
                format_number(soft.tolerance));
  if (const auto control = node.optional_child("control")) {
    if (!control->is_map() || !control->has("dissipation"))
      throw Error("scene key 'fracture.softening.control': must be a map with 'dissipation' (the energy each "
                  "load step dissipates once the crack grows), e.g. {dissipation: 1e-5}");
    FractureSpec::Softening::Control c;
    c.dissipation = control->number("dissipation");
    if (!(c.dissipation > 0) || !std::isfinite(c.dissipation))
      throw Error("scene key 'fracture.softening.control.dissipation': the energy a step dissipates; must be a "
                  "positive number, got " + format_number(c.dissipation));
    if (control->has("steps")) {
      const long long steps = control->integer("steps");
      if (steps < 1 || steps > 100000)
        throw Error("scene key 'fracture.softening.control.steps': the most dissipation-controlled steps; must be "
                    "between 1 and 100000, got " + std::to_string(steps));
      c.steps = int(steps);
    }
    soft.control = c;
  }
  return soft;
}

// fracture: the critical stretch (or the fracture energy it follows from, for the
// scene's dimension and plane model: docs/theory.md, "Critical stretch") and the
// load steps.
std::optional<FractureSpec> read_fracture(const SceneNode& root, const Scene& scene) {
  const auto f = root.optional_child("fracture");
  if (!f) return std::nullopt;
  if (scene.job != JobType::Static)
    throw Error("scene key 'fracture': bonds break under load: it needs job.type: static");
  if (scene.pd_regions.empty() || !scene.peridynamics)
    throw Error("scene key 'fracture': the scene has no PD region (regions.pd); only PD bonds break");
  FractureSpec spec;
  const bool has_s0 = f->has("critical_stretch"), has_g0 = f->has("fracture_energy");
  if (has_s0 == has_g0)
    throw Error("scene key 'fracture': give exactly one of 'critical_stretch' (s0) or 'fracture_energy' (G0)");
  const double delta = scene.peridynamics->delta, E = scene.material.E;
  if (has_s0) {
    spec.critical_stretch = f->number("critical_stretch");
    if (!(spec.critical_stretch > 0) || !std::isfinite(spec.critical_stretch))
      throw Error("scene key 'fracture.critical_stretch': must be a positive number, got " +
                  format_number(spec.critical_stretch));
    if (f->has("dissipation_ratio"))
      throw Error("scene key 'fracture.dissipation_ratio': it calibrates the s0 that follows from "
                  "'fracture_energy'; with 'critical_stretch' given, give the s0 wanted");
  } else {
    const double G0 = f->number("fracture_energy");
    if (!(G0 > 0) || !std::isfinite(G0))
      throw Error("scene key 'fracture.fracture_energy': must be a positive number, got " + format_number(G0));
    spec.fracture_energy = G0;
    const double pi = 3.14159265358979323846;
    // Bond-based: G0 = E s0^2 delta / 3 (1D), 9 E s0^2 delta / (4 pi) (plane
    // stress), 12 E s0^2 delta / (5 pi) (plane strain), 6 E s0^2 delta / 5 (3D),
    // with fempd's micromoduli. State-based: lps_fracture_energy_factor
    // (kokkos_kernels/lps_law.hpp).
    const MaterialSpec& mat = scene.material;
    const int dim = scene.domain.dim;
    double k = dim == 1   ? E / 3.0
               : dim == 3 ? 6.0 * E / 5.0
               : mat.plane == pd::PlaneModel::Stress ? 9.0 * E / (4.0 * pi) : 12.0 * E / (5.0 * pi);
    if (scene.peridynamics->model == PeridynamicsSpec::Model::Lps)
      k = pd::lps_fracture_energy_factor(pd::lps_material(dim, E, mat.nu, mat.plane), dim);
    spec.critical_stretch = std::sqrt(G0 / (k * delta));
    // The formula assumes a crack's bonds all break at s0 and nothing else is lost.
    // A growing crack of brittle bonds loses more: each bond that snaps also releases
    // what its neighbours stored (docs/fracture.md, "Calibrating s0 for growth"), R
    // times G0 per unit area, R measured there. Energies scale as s0^2, so s0 / sqrt(R)
    // makes growth dissipate G0.
    if (f->has("dissipation_ratio")) {
      double R = 0;
      if (lower(f->text("dissipation_ratio")) == "measured") {
        // The R measured for this lattice (src/scene/measured_dissipation.hpp).
        const auto measured = measured_dissipation(scene);
        if (!measured)
          throw Error("scene key 'fracture.dissipation_ratio': no R was measured for this lattice; fempd has "
                      "it for " + measured_lattices() + ". Measure it with benchmarks/growth_dissipation.py "
                      "(docs/fracture.md, \"Calibrating s0 for growth\") and give the number");
        R = measured->ratio;
        spec.dissipation_lattice = measured->lattice;
      } else {
        R = f->number("dissipation_ratio");
      }
      if (!(R > 0 && R <= 10))
        throw Error("scene key 'fracture.dissipation_ratio': the energy a growing crack dissipates per unit "
                    "area over G0 must lie in (0, 10], got " + format_number(R));
      spec.dissipation_ratio = R;
      spec.critical_stretch /= std::sqrt(R);
    }
  }
  const bool has_steps = f->has("load_steps"), has_factors = f->has("load_factors");
  if (has_steps == has_factors)
    throw Error("scene key 'fracture': give exactly one of 'load_steps' (a count) or 'load_factors' (a list)");
  if (has_steps) {
    const long long n = f->integer("load_steps");
    if (n < 1 || n > 100000)
      throw Error("scene key 'fracture.load_steps': must be between 1 and 100000, got " + std::to_string(n));
    for (long long k = 1; k <= n; ++k) spec.load_factors.push_back(double(k) / double(n));
  } else {
    spec.load_factors = f->numbers("load_factors");
    if (spec.load_factors.empty()) throw Error("scene key 'fracture.load_factors': the list is empty");
    for (size_t k = 0; k < spec.load_factors.size(); ++k) {
      const double v = spec.load_factors[k];
      if (!(v > 0) || !std::isfinite(v) || (k > 0 && !(v > spec.load_factors[k - 1])))
        throw Error("scene key 'fracture.load_factors': must be positive and increasing; entry " +
                    std::to_string(k) + " is " + format_number(v));
    }
  }
  const std::string rule = lower(f->text_or("break", "all"));
  if (rule == "all") spec.rule = FractureSpec::Break::All;
  else if (rule == "most_stretched") spec.rule = FractureSpec::Break::MostStretched;
  else throw Error("scene key 'fracture.break': must be 'all' or 'most_stretched', got '" + brief(rule) + "'");
  if (f->has("max_rounds")) {
    const long long r = f->integer("max_rounds");
    if (r < 1 || r > 1000000)
      throw Error("scene key 'fracture.max_rounds': must be between 1 and 1000000, got " + std::to_string(r));
    spec.max_rounds = int(r);
  }
  if (f->has("output_every")) {
    const long long n = f->integer("output_every");
    if (n < 1 || n > 100000)
      throw Error("scene key 'fracture.output_every': must be between 1 and 100000, got " + std::to_string(n));
    spec.output_every = int(n);
  }
  if (const auto g = f->optional_child("grow_pd")) {
    if (!g->is_map()) throw Error("scene key 'fracture.grow_pd': must be a map, e.g. {strain: 0.5, margin: 2}");
    // 1D: a bar's crack has no path to follow, and its transition forces are taken at
    // the scene's box edges (diagnostics/equilibrium.cpp), which a growing region leaves.
    if (scene.domain.dim == 1) throw Error("scene key 'fracture.grow_pd': only in 2D and 3D scenes");
    FractureSpec::Growth grow;
    grow.strain = g->number_or("strain", grow.strain);
    if (!(grow.strain > 0 && grow.strain <= 1))
      throw Error("scene key 'fracture.grow_pd.strain': the share of the critical stretch (of the peak "
                  "stretch with fracture.softening) at which a finite element turns PD must lie in (0, 1], got " + format_number(grow.strain));
    grow.margin = g->number_or("margin", grow.margin);
    if (!(grow.margin > 0 && grow.margin <= 100))
      throw Error("scene key 'fracture.grow_pd.margin': the horizons around a strained element that turn PD "
                  "with it must lie in (0, 100], got " + format_number(grow.margin));
    if (const auto ex = g->optional_child("exclude")) {
      if (!ex->is_sequence())
        throw Error("scene key 'fracture.grow_pd.exclude': expected a list of boxes where the PD region may not "
                    "grow, e.g. [{x: [0, 250], y: [0, 50]}]");
      for (size_t i = 0; i < ex->size(); ++i)
        grow.exclude.push_back(read_box_inside(ex->element(i), scene.domain, "box kept FEM"));
    }
    spec.grow_pd = grow;
  }
  if (const auto soft = f->optional_child("softening")) spec.softening = read_softening(*soft, scene, spec);
  // Not yet: a region grown at the elastic limit can hold bonds already past their
  // peak, and the first step of dissipation from it jumped far (the L-panel:
  // docs/fracture.md, "Dissipation control").
  if (spec.softening && spec.softening->control && spec.grow_pd)
    throw Error("scene key 'fracture.softening.control': not with fracture.grow_pd yet (the first step of "
                "dissipation after the region grows is not controlled); give the PD region as boxes, or use "
                "load steps");
  spec.failure_fraction = f->number_or("failure_fraction", spec.failure_fraction);
  if (!(spec.failure_fraction > 0 && spec.failure_fraction < 1))
    throw Error("scene key 'fracture.failure_fraction': must lie in (0, 1), got " +
                format_number(spec.failure_fraction));
  spec.step_warning_fraction = f->number_or("step_warning_fraction", spec.step_warning_fraction);
  if (!(spec.step_warning_fraction > 0 && spec.step_warning_fraction <= 1))
    throw Error("scene key 'fracture.step_warning_fraction': must lie in (0, 1], got " +
                format_number(spec.step_warning_fraction));
  return spec;
}

std::pair<double, double> read_point(const SceneNode& node, const DomainSpec& dom) {
  const std::vector<double> p = node.as_numbers();
  if (int(p.size()) != dom.dim)
    throw Error("scene key '" + node.path() + "': expected " + std::to_string(dom.dim) +
                " coordinate(s), got " + std::to_string(p.size()));
  return {p[0], dom.dim == 2 ? p[1] : 0.0};
}

NodeSelector read_selector(const SceneNode& item, const DomainSpec& dom) {
  NodeSelector sel;
  const int given = int(item.has("point")) + int(item.has("segment")) + int(item.has("box"));
  if (given != 1)
    throw Error("scene key '" + item.path() + "': give exactly one of 'point', 'segment' or 'box'");
  if (item.has("segment") && dom.dim == 3)
    throw Error("scene key '" + item.key_path("segment") + "': segments select nodes in 2D; in 3D give a box "
                "(flat for a face or an edge: min = max)");
  if (item.has("segment")) {
    const SceneNode seg = item.child("segment");
    if (!seg.is_sequence() || seg.size() != 2)
      throw Error("scene key '" + seg.path() + "': expected two end points [[x1, y1], [x2, y2]]");
    sel.kind = NodeSelector::Kind::Segment;
    std::tie(sel.x, sel.y) = read_point(seg.element(0), dom);
    std::tie(sel.x2, sel.y2) = read_point(seg.element(1), dom);
    sel.where = seg.path();
    return sel;
  }
  if (item.has("point")) {
    sel.kind = NodeSelector::Kind::Point;
    const SceneNode point = item.child("point");
    if (dom.dim == 3) {
      const std::vector<double> p = point.as_numbers();
      if (p.size() != 3)
        throw Error("scene key '" + point.path() + "': expected 3 coordinate(s), got " + std::to_string(p.size()));
      sel.x = p[0], sel.y = p[1], sel.z = p[2];
    } else {
      std::tie(sel.x, sel.y) = read_point(point, dom);
    }
    sel.where = item.key_path("point");
  } else {
    const SceneNode b = item.child("box");
    sel.kind = NodeSelector::Kind::Box;
    // A selector box may be flat (a line of nodes, a face): min = max is allowed.
    std::tie(sel.box.xmin, sel.box.xmax) = read_range(b, "x", true);
    if (dom.dim >= 2) std::tie(sel.box.ymin, sel.box.ymax) = read_range(b, "y", true);
    else sel.box.ymin = -kUnbounded, sel.box.ymax = kUnbounded;
    if (dom.dim == 3) std::tie(sel.box.zmin, sel.box.zmax) = read_range(b, "z", true);
    sel.where = b.path();
  }
  return sel;
}

void read_job(const SceneNode& root, Scene& scene) {
  const SceneNode job = root.child("job");
  const std::string type = lower(job.text("type"));
  const int dim = scene.domain.dim;
  const char* comp_names[3] = {"u", "v", "w"};
  const char* force_names[3] = {"fx", "fy", "fz"};
  if (type == "imposed_displacement" || type == "imposed") {
    scene.job = JobType::ImposedDisplacement;
    scene.matrix_free = job.flag_or("matrix_free", true);
    const SceneNode disp = job.child("displacement");
    for (int c = 0; c < dim; ++c) {
      const std::string text = disp.has(comp_names[c]) ? disp.text(comp_names[c]) : "0";
      Expression(text, scene.parameters, "scene key '" + disp.key_path(comp_names[c]) + "'");
      scene.displacement.push_back(text);
    }
  } else if (type == "static") {
    scene.job = JobType::Static;
    if (const auto cons = job.optional_child("constraints")) {
      if (!cons->is_sequence()) throw Error("scene key 'job.constraints': expected a list");
      for (size_t i = 0; i < cons->size(); ++i) {
        const SceneNode item = cons->element(i);
        Constraint con;
        con.at = read_selector(item, scene.domain);
        bool any = false;
        for (int c = 0; c < dim; ++c)
          if (item.has(comp_names[c])) {
            con.where[c] = item.key_path(comp_names[c]);
            // A number (of the parameters), or an expression that names x or y.
            const SceneNode value = item.child(comp_names[c]);
            if (value.is_scalar() && mentions_coordinates(value.as_text())) {
              Expression(value.as_text(), scene.parameters, "scene key '" + con.where[c] + "'");
              con.value[c] = 0.0;
              con.expression[c] = value.as_text();
            } else {
              con.value[c] = value.as_number();
            }
            any = true;
          }
        if (!any)
          throw Error("scene key '" + item.path() + "': a constraint needs " +
                      (dim == 1   ? std::string("'u'")
                       : dim == 2 ? std::string("'u' and/or 'v'")
                                  : std::string("one or more of 'u', 'v', 'w'")));
        scene.constraints.push_back(con);
      }
    }
    if (const auto loads = job.optional_child("loads")) {
      if (!loads->is_sequence()) throw Error("scene key 'job.loads': expected a list");
      for (size_t i = 0; i < loads->size(); ++i) {
        const SceneNode item = loads->element(i);
        PointLoad load;
        load.at = read_selector(item, scene.domain);
        bool any = false;
        for (int c = 0; c < dim; ++c)
          if (item.has(force_names[c])) {
            load.force[c] = item.number(force_names[c]);
            any = true;
          }
        if (!any)
          throw Error("scene key '" + item.path() + "': a load needs " +
                      (dim == 1   ? std::string("'fx'")
                       : dim == 2 ? std::string("'fx' and/or 'fy'")
                                  : std::string("one or more of 'fx', 'fy', 'fz'")));
        scene.loads.push_back(load);
      }
    }
    if (const auto tr = job.optional_child("tractions")) {
      if (dim == 1) throw Error("scene key 'job.tractions': tractions need a 2D domain (use loads in 1D)");
      if (!tr->is_sequence()) throw Error("scene key 'job.tractions': expected a list");
      const char* traction_names[3] = {"tx", "ty", "tz"};
      for (size_t i = 0; i < tr->size(); ++i) {
        const SceneNode item = tr->element(i);
        Traction t;
        t.at = read_selector(item, scene.domain);
        // 2D: along an edge segment; 3D: over a face, a box flat in one axis
        // (src/bc/boundary_conditions.cpp turns either into consistent nodal forces).
        if (dim == 2 && t.at.kind != NodeSelector::Kind::Segment)
          throw Error("scene key '" + item.path() + "': a traction acts on a 'segment' of the boundary");
        if (dim == 3 && (t.at.kind != NodeSelector::Kind::Box || flat_axis(t.at.box) < 0))
          throw Error("scene key '" + item.path() + "': in 3D a traction acts on a face: give a 'box' flat in "
                      "exactly one axis (min = max), e.g. box: {x: [0, 1], y: [0, 1], z: [1, 1]}");
        bool any = false;
        for (int c = 0; c < dim; ++c)
          if (item.has(traction_names[c])) {
            t.t[c] = item.number(traction_names[c]);
            any = true;
          }
        if (!any)
          throw Error("scene key '" + item.path() + "': a traction needs " +
                      (dim == 2 ? std::string("'tx' and/or 'ty'") : std::string("one or more of 'tx', 'ty', 'tz'")));
        scene.tractions.push_back(t);
      }
    }
  } else {
    throw Error("scene key 'job.type': must be 'imposed_displacement' or 'static', got '" + type + "'");
  }
}

// regions.fem_coarsening (after the job and fracture are read).
int read_fem_coarsening(const SceneNode& root, const Scene& scene) {
  const auto regions = root.optional_child("regions");
  if (!regions || !regions->has("fem_coarsening")) return 1;
  const double k = regions->number("fem_coarsening");
  const std::string key = "scene key 'regions.fem_coarsening'";
  if (!(k >= 1 && k <= 64 && k == std::floor(k)))
    throw Error(key + ": the cells per coarse element side, a whole number from 1 (no coarsening) to 64, got " +
                format_number(k));
  if (k == 1) return 1;
  if (scene.job != JobType::Static)
    throw Error(key + ": only static jobs solve a system (an imposed displacement needs no coarsening)");
  return int(k);
}

// fracture.round_tolerance, which needs the solver: a re-solve after a breaking round
// needs only the accuracy that keeps its bond decisions those of an exact solve, and
// the load stepping checks that they are (src/app/load_stepping.cpp). 1e-7 by default
// for iterative solves: on inputs/plate2d_fracture.yaml at dx = 0.1 and 0.05 every
// step broke the same bonds as at 1e-10, in 0.64x and 0.46x the time, and a bond's
// s / s0 moved by at most 1.7e-4 when a re-solve was continued to 1e-10; at 1e-6 it
// moved by up to 2.6e-3 as the plate came apart (docs/fracture.md, "Re-solves").
double read_round_tolerance(const SceneNode& root, const Scene& scene) {
  constexpr double kDefaultRoundTolerance = 1e-7;
  const FractureSpec& spec = *scene.fracture;
  const SolverSpec& solver = scene.solver;
  const bool applies = solver.kind == SolverSpec::Kind::Iterative && spec.rule == FractureSpec::Break::All &&
                       !spec.softening;
  const auto f = root.optional_child("fracture");
  if (spec.softening && f->has("round_tolerance"))
    throw Error("scene key 'fracture.round_tolerance': softening bonds take Newton solves "
                "(fracture.softening.tolerance), not breaking rounds");
  if (!f->has("round_tolerance")) return applies ? std::max(kDefaultRoundTolerance, solver.tolerance) : 0.0;
  const double t = f->number("round_tolerance");
  if (!(t > 0 && t < 1))
    throw Error("scene key 'fracture.round_tolerance': must lie in (0, 1), got " + format_number(t));
  if (solver.kind != SolverSpec::Kind::Iterative)
    throw Error("scene key 'fracture.round_tolerance': it is the tolerance of iterative re-solves; "
                "solver.type: direct solves every round exactly");
  if (spec.rule != FractureSpec::Break::All)
    throw Error("scene key 'fracture.round_tolerance': only with fracture.break: all (most_stretched "
                "compares the stretches of bonds with each other, which an inexact solve cannot decide)");
  if (t < solver.tolerance)
    throw Error("scene key 'fracture.round_tolerance': " + format_number(t) +
                " is below solver.tolerance (" + format_number(solver.tolerance) +
                "); the re-solves may be looser than the solves, not tighter");
  return t;
}

SolverSpec read_solver(const SceneNode& root, int dim, bool bonds_break, bool tied_nodes) {
  SolverSpec s;
  // ILU is nearly exact on a banded 1D operator; plates need multigrid to scale. On
  // fempd's grid the geometric hierarchy solves an intact plate in 0.3-0.5x the time
  // of MueLu's smoothed aggregation (docs/benchmarks.md, "Peer solvers"). Across a
  // crack its interpolation ties the faces together: on the cracked plate its
  // fresh solves took 15, 19, 24 iterations as the grid was refined (MueLu 21-24)
  // and at 3.2e5 dofs its re-solves after a breaking round took 1.2x MueLu's
  // (docs/fracture.md), so scenes with cracks or bond failure keep MueLu, whose
  // aggregates follow the broken bonds.
  // In 3D: MueLu with the six rigid-body modes (the geometric hierarchy coarsens
  // planes: linalg/precond_geometric.cpp).
  // With coarse elements (regions.fem_coarsening) the fine grid the geometric
  // hierarchy coarsens is not the system solved: MueLu.
  s.preconditioner = dim == 1 ? "RILUK" : bonds_break || tied_nodes || dim == 3 ? "MueLu" : "geometric";
  const auto node = root.optional_child("solver");
  if (!node) {
    s.residual_check = 10.0 * s.tolerance;
    return s;
  }
  const std::string type = lower(node->text_or("type", "iterative"));
  if (type == "iterative") s.kind = SolverSpec::Kind::Iterative;
  else if (type == "direct") s.kind = SolverSpec::Kind::Direct;
  else throw Error("scene key 'solver.type': must be 'iterative' or 'direct', got '" + type + "'");
  s.method = node->text_or("method", s.method);
  s.preconditioner = node->text_or("preconditioner", s.preconditioner);
  s.direct = node->text_or("direct", s.direct);
  s.tolerance = node->number_or("tolerance", s.tolerance);
  if (!(s.tolerance > 0 && s.tolerance < 1))
    throw Error("scene key 'solver.tolerance': must lie in (0, 1), got " + format_number(s.tolerance));
  const double max_it = node->number_or("max_iterations", s.max_iterations);
  if (!(max_it >= 1 && max_it <= 1e8 && max_it == std::floor(max_it)))
    throw Error("scene key 'solver.max_iterations': must be a whole number >= 1");
  s.max_iterations = int(max_it);
  const double restart = node->number_or("restart", s.restart);
  if (!(restart >= 1 && restart <= 1e5 && restart == std::floor(restart)))
    throw Error("scene key 'solver.restart': must be a whole number >= 1");
  s.restart = int(restart);
  const double fallback_check = s.kind == SolverSpec::Kind::Direct ? kDirectResidualCheck : 10.0 * s.tolerance;
  s.residual_check = node->number_or("residual_check", fallback_check);
  if (!(s.residual_check > 0))
    throw Error("scene key 'solver.residual_check': must be positive");
  if (node->has("belos")) s.belos = node->passthrough("belos");
  if (node->has("ifpack2")) s.ifpack2 = node->passthrough("ifpack2");
  if (node->has("amesos2")) s.amesos2 = node->passthrough("amesos2");
  if (node->has("muelu")) s.muelu = node->passthrough("muelu");
  if (node->has("multigrid")) s.multigrid = node->passthrough("multigrid");
  for (const auto* sub : {&s.belos, &s.ifpack2, &s.amesos2, &s.muelu, &s.multigrid})
    if (sub->IsDefined() && !sub->IsNull() && !sub->IsMap())
      throw Error("scene key 'solver': the belos, ifpack2, amesos2, muelu and multigrid entries must be maps");
  return s;
}

// What the state-based model does not do yet, refused by the key that asks for it.
void state_based_checks(Scene& scene) {
  if (!scene.peridynamics || scene.peridynamics->model != PeridynamicsSpec::Model::Lps) return;
  // In 1D the state-based force is its dilatation term alone, whose near-zero-energy
  // modes (period m along the bar) a modulus jump excites: a layered all-PD bar at a
  // contrast of 10 came out 70-90 % long, striped with strains of +-1e4, at three
  // spacings (docs/theory.md, "Material zones").
  if (scene.domain.dim == 1 && !scene.material.zones.empty())
    throw Error("scene key 'material.zones': not available with peridynamics.model: lps in 1D, where the "
                "state-based force is its dilatation alone and a modulus jump excites its zero-energy modes; "
                "the bond-based model (its series-mean bonds are exact for a layered bar) takes zones in 1D");
  // Plane strain stiffens without bound as nu -> 1/2 (kappa = lambda + mu): the PD
  // rows' dilatation term dominates and the system's condition number grows with it.
  const MaterialSpec& mat = scene.material;
  if (scene.domain.dim == 2 && mat.plane == pd::PlaneModel::Strain && mat.nu > 0.45)
    scene.warnings.push_back("material.nu = " + format_number(mat.nu) +
                             " in plane strain with peridynamics.model: lps: the in-plane bulk modulus is " +
                             format_number(1 / (2 * (1 + mat.nu) * (1 - 2 * mat.nu))) +
                             " times E, and the system is ill-conditioned as nu nears 1/2");
  if (scene.domain.dim == 3 && mat.nu > 0.45)
    scene.warnings.push_back("material.nu = " + format_number(mat.nu) +
                             " in 3D with peridynamics.model: lps: the bulk modulus is " +
                             format_number(1 / (3 * (1 - 2 * mat.nu))) +
                             " times E, and the system is ill-conditioned as nu nears 1/2");
}

// Legal choices under which the coupled model is not one material, or the PD
// region cannot do its job; the equilibrium sums alone would not show them.
void coupling_warnings(const Scene& scene, std::vector<std::string>& warnings) {
  if (scene.pd_regions.empty() || !scene.peridynamics) return;
  const DomainSpec& dom = scene.domain;
  const PeridynamicsSpec& pd = *scene.peridynamics;
  const MaterialSpec& mat = scene.material;
  long long pd_nodes = 0;
  for (const Box& b : scene.pd_regions) pd_nodes += nodes_in_box(b, dom);
  const bool coupled = pd_nodes < dom.num_nodes();
  if (pd.micromodulus && coupled) {
    const double from_E = dom.dim == 1   ? pd::micromodulus_1d(mat.E, mat.area, pd.delta)
                          : dom.dim == 2 ? pd::micromodulus_2d(mat.E, mat.thickness, pd.delta, mat.plane)
                                         : pd::micromodulus_3d(mat.E, pd.delta);
    constexpr double same_modulus = 1e-6;  // relative: a micromodulus typed with 7 digits matches
    if (std::fabs(*pd.micromodulus / from_E - 1.0) > same_modulus)
      warnings.push_back("peridynamics.micromodulus = " + format_number(*pd.micromodulus) + " is " +
                         format_number(*pd.micromodulus / from_E) + " times the value that matches material.E (" +
                         format_number(from_E) + "): the PD region is a different material from the FEM region, "
                         "which the sums of forces do not show; compare the transitions' FEM force and PD flux");
  }
  if (dom.dim == 2 && pd.model == PeridynamicsSpec::Model::Bond) {
    const double nu_pd = mat.plane == pd::PlaneModel::Stress ? 1.0 / 3.0 : 0.25;
    constexpr double same_nu = 1e-9;  // 0.3333333333 (ten digits) is bond-based PD's 1/3
    if (std::fabs(mat.nu - nu_pd) > same_nu)
      warnings.push_back("material.nu = " + format_number(mat.nu) + ", but bond-based PD in plane " +
                         (mat.plane == pd::PlaneModel::Stress ? "stress has nu = 1/3" : "strain has nu = 1/4") +
                         (coupled ? ": the FEM and PD regions are different materials and the coupled model is "
                                    "out of balance by the difference"
                                  : ": the PD model ignores material.nu"));
  }
  if (!coupled) return;
  for (size_t i = 0; i < scene.pd_regions.size(); ++i) {
    const Box& b = scene.pd_regions[i];
    const double wx = b.xmax - b.xmin, wy = dom.dim >= 2 ? b.ymax - b.ymin : wx, wz = dom.dim == 3 ? b.zmax - b.zmin : wx;
    const bool full_x = b.xmin <= dom.xmin && b.xmax >= dom.xmax;
    const bool full_y = dom.dim == 1 || (b.ymin <= dom.ymin && b.ymax >= dom.ymax);
    const bool full_z = dom.dim < 3 || (b.zmin <= dom.zmin && b.zmax >= dom.zmax);
    const double narrow =
        std::min({full_x ? kUnbounded : wx, full_y ? kUnbounded : wy, full_z ? kUnbounded : wz});
    if (narrow < 2.0 * pd.delta * (1 - kOnGridTolerance))
      warnings.push_back("regions.pd[" + std::to_string(i) + "] is " + format_number(narrow) +
                         " wide, less than two horizons (2 delta = " + format_number(2 * pd.delta) +
                         "): no PD node in it has a family clear of the FEM region, and the FEM force and the PD "
                         "flux at its transitions differ");
  }
}

Scene read_scene(YAML::Node root, const std::string& name, const SceneOptions& options,
                 KeyTracker* keys_out = nullptr) {
  if (!root.IsDefined() || root.IsNull())
    throw Error("scene '" + name + "' is empty");
  if (!root.IsMap()) throw Error("scene '" + name + "': the top level must be a map of sections");

  Scene scene;
  scene.path = name;
  std::vector<std::string> overrides = options.overrides;
  if (!options.case_name.empty()) {
    const YAML::Node variants = root["variants"];
    const bool has_cases = variants.IsMap() && variants["case"].IsDefined();
    if (!has_cases) {
      std::string names;
      if (variants.IsMap())
        for (const auto& kv : variants) names += (names.empty() ? "" : ", ") + kv.first.Scalar();
      throw Error("--case " + brief(options.case_name) + ": scene '" + brief(name) + "' has no case variants" +
                  (names.empty() ? std::string(" (it has no variants)")
                                 : " (its variants are chosen by: " + names + "; use --set parameters.NAME=VALUE)"));
    }
    overrides.insert(overrides.begin(), "parameters.case=" + options.case_name);
  }
  // --set first, so that it can choose variants; variant overrides next; --set
  // again, so that the user's values win over the variant's.
  for (const std::string& assignment : overrides) apply_override(root, assignment);
  apply_variants(root, scene);
  for (const std::string& assignment : overrides) apply_override(root, assignment);

  auto tracker = std::make_shared<KeyTracker>();
  const SceneNode top(root, "", tracker, &scene.parameters);
  if (top.has("variants")) top.passthrough("variants");
  read_parameters(top, scene);
  scene.domain = read_domain(top);
  scene.domain.cutouts = read_cutouts(top, scene.domain);
  scene.material = read_material(top, scene.domain, scene.warnings);
  for (size_t z = 0; z < scene.material.zones.size(); ++z)
    for (size_t c = 0; c < scene.domain.cutouts.size(); ++c)
      if (boxes_overlap(scene.material.zones[z].box, scene.domain.cutouts[c], scene.domain.dim,
                        kOnGridTolerance * scene.domain.spacing))
        throw Error("scene key 'material.zones[" + std::to_string(z) + "]': overlaps domain.cutouts[" +
                    std::to_string(c) + "], where there is no material");
  scene.pd_regions = read_regions(top, scene.domain);
  if (!scene.pd_regions.empty()) {
    scene.peridynamics = read_peridynamics(top, scene.domain);
    if (scene.peridynamics->m < 2.0 - 1e-12)
      scene.warnings.push_back("peridynamics: horizon ratio m = " + format_number(scene.peridynamics->m) +
                               " is below 2; legal, but families this small represent the PD operator poorly");
  } else if (top.has("peridynamics")) {
    // No PD region: the block is read (so its keys are checked) but unused.
    scene.peridynamics = read_peridynamics(top, scene.domain);
  }
  scene.cracks = read_cracks(top, scene);
  read_job(top, scene);
  scene.fracture = read_fracture(top, scene);
  state_based_checks(scene);
  scene.fem_coarsening = read_fem_coarsening(top, scene);
  scene.solver = read_solver(top, scene.domain.dim, !scene.cracks.empty() || scene.fracture.has_value(),
                             scene.fem_coarsening > 1);
  if (scene.fracture) scene.fracture->round_tolerance = read_round_tolerance(top, scene);
  if (scene.fem_coarsening > 1 && scene.solver.kind == SolverSpec::Kind::Iterative &&
      lower(scene.solver.preconditioner) == "geometric")
    throw Error("scene key 'solver.preconditioner': the geometric multigrid coarsens the fine grid, which "
                "regions.fem_coarsening ties to coarse elements; use MueLu (the default there)");
  coupling_warnings(scene, scene.warnings);
  if (scene.job == JobType::Static && scene.solver.kind == SolverSpec::Kind::Iterative &&
      scene.solver.tolerance < kRoundOffTolerance)
    scene.warnings.push_back("solver.tolerance = " + format_number(scene.solver.tolerance) +
                             " is below what double-precision residuals reach; the solve stops where the "
                             "residual stops falling (docs/stability.md)");
  // Per-node text output only for small runs unless the scene asks for it.
  const bool small = scene.domain.num_nodes() <= OutputSpec::kSmallRunNodes;
  scene.output.csv = scene.output.vtu = small;
  if (const auto out = top.optional_child("output")) {
    scene.output.exodus = out->flag_or("exodus", true);
    scene.output.csv = out->flag_or("csv", small);
    scene.output.vtu = out->flag_or("vtu", small);
    scene.output.matrix = out->flag_or("matrix", false);
    if (scene.output.matrix && scene.fem_coarsening > 1)
      throw Error("scene key 'output.matrix': not with regions.fem_coarsening (the solved system is on the "
                  "coarse elements' corners; writing it is not supported yet)");
    if (scene.output.matrix && scene.job != JobType::Static)
      throw Error("scene key 'output.matrix': only static jobs solve a system (an imposed-displacement job "
                  "computes f = K u, with job.matrix_free: false if K is to be stored)");
  }
  check_3d_scene(scene);
  check_unknown_keys(root, *tracker);
  if (keys_out) *keys_out = *tracker;
  return scene;
}

}  // namespace

std::array<AxisNodes, 3> box_node_ranges(const Box& b, const DomainSpec& dom) {
  const double tol = kOnGridTolerance;
  auto range = [&](double lo, double hi, double origin, long long n) {
    const double first = std::max(0.0, std::ceil((lo - origin) / dom.spacing - tol));
    const double last = std::min(double(n - 1), std::floor((hi - origin) / dom.spacing + tol));
    return last >= first ? AxisNodes{(long long)first, (long long)last} : AxisNodes{};
  };
  std::array<AxisNodes, 3> r{range(b.xmin, b.xmax, dom.xmin, dom.nx), AxisNodes{0, 0}, AxisNodes{0, 0}};
  if (dom.dim >= 2) r[1] = range(b.ymin, b.ymax, dom.ymin, dom.ny);
  if (dom.dim == 3) r[2] = range(b.zmin, b.zmax, dom.zmin, dom.nz);
  return r;
}

long long nodes_in_box(const Box& b, const DomainSpec& dom) {
  const std::array<AxisNodes, 3> r = box_node_ranges(b, dom);
  return r[0].count() * r[1].count() * r[2].count();
}

namespace {

// One YAML document, checked (scene/yaml_checks.hpp) before any reader walks it.
YAML::Node parse_scene_yaml(const std::string& yaml, const std::string& name) {
  if (yaml.size() > kMaxSceneBytes)
    throw Error("scene '" + brief(name) + "' is " + std::to_string(yaml.size()) + " bytes, more than the " +
                std::to_string(kMaxSceneBytes) + " a scene may have");
  if (flow_nesting_depth(yaml) > kMaxSceneDepth)
    throw Error("scene '" + brief(name) + "': brackets nested deeper than " + std::to_string(kMaxSceneDepth) +
                " levels");
  YAML::Node root;
  int documents = 0;
  try {
    documents = count_yaml_documents(yaml);
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    std::string why = e.what();
    if (e.msg == "bad file") why += " (yaml-cpp's word for input nested deeper than it can read, among others)";
    throw Error("scene '" + brief(name) + "' is not valid YAML: " + why);
  }
  if (documents > 1)
    throw Error("scene '" + brief(name) + "' holds " + (documents > 2 ? "3 or more" : std::string("2")) +
                " YAML documents (separated by '---'); a scene is one document");
  check_scene_tree(root, "scene '" + brief(name) + "'");
  return root;
}

}  // namespace

Scene load_scene_from_string(const std::string& yaml, const std::string& name,
                             const SceneOptions& options) {
  if (!is_utf8(name)) throw Error("the scene file name is not valid UTF-8 text");
  const YAML::Node root = parse_scene_yaml(yaml, name);
  try {
    return read_scene(root, name, options);
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp objects to that the reader did not name already.
    throw Error("scene '" + brief(name) + "': " + e.what());
  }
}

std::set<std::string> scene_keys_read(const std::string& yaml, const SceneOptions& options) {
  KeyTracker keys;
  read_scene(parse_scene_yaml(yaml, "<keys>"), "<keys>", options, &keys);
  return keys.known;
}

std::string read_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open scene file '" + brief(path) + "'");
  // In pieces, up to one byte past the limit: a scene on a pipe has no size to ask.
  std::string text;
  char piece[1 << 16];
  while (text.size() <= kMaxSceneBytes && in.read(piece, sizeof piece).gcount() > 0)
    text.append(piece, size_t(in.gcount()));
  if (in.bad()) throw Error("cannot read scene file '" + brief(path) + "'");
  if (text.size() > kMaxSceneBytes)
    throw Error("scene file '" + brief(path) + "' is larger than the " + std::to_string(kMaxSceneBytes) +
                " bytes a scene may have");
  return text;
}

Scene load_scene(const std::string& path, const SceneOptions& options) {
  return load_scene_from_string(read_scene_file(path), path, options);
}

std::string Scene::variant_label() const {
  std::string out;
  for (const auto& [param, value] : variants) out += (out.empty() ? "" : ",") + param + "=" + value;
  return out;
}

std::string to_string(pd::PartialVolumeRule rule) {
  switch (rule) {
    case pd::PartialVolumeRule::FullArea: return "fa";
    case pd::PartialVolumeRule::HHB: return "hhb";
    case pd::PartialVolumeRule::PDLAMMPS: return "pdlammps";
    case pd::PartialVolumeRule::AnalyticArea: return "ac";
  }
  return "?";
}

}  // namespace fempd
