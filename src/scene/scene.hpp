// A validated scene: everything a run needs, read from YAML (docs/scenes.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kokkos_kernels/bond_law.hpp"
#include "kokkos_kernels/grid.hpp"
#include "kokkos_kernels/partial_volume.hpp"
#include "kokkos_kernels/softening_law.hpp"
#include "linalg/solver_spec.hpp"
#include "scene/expression.hpp"

namespace fempd {


struct DomainSpec {
  int dim = 1;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0, zmin = 0, zmax = 0;
  double spacing = 0;  // dx = dy = dz
  long long nx = 0, ny = 1, nz = 1;  // ny = 1 in 1D, nz = 1 below 3D
  long long num_nodes() const { return nx * ny * nz; }
  // Boxes taken out of the rectangle or block (2D or 3D, faces on grid planes): kokkos_kernels/cutouts.hpp.
  std::vector<Box> cutouts;
};

// A box of another Young's modulus inside the base material (same nu, area,
// thickness): docs/theory.md, "Material zones".
struct MaterialZone {
  Box box{};
  double E = 0;
};

struct MaterialSpec {
  double E = 0;
  double area = 1;       // 1D cross-section
  double thickness = 1;  // 2D
  double nu = 1.0 / 3.0;
  pd::PlaneModel plane = pd::PlaneModel::Stress;
  std::vector<MaterialZone> zones;  // non-overlapping
};

struct PeridynamicsSpec {
  // bond: bond-based PMB (nu fixed at 1/3 or 1/4); lps: linearised state-based PD,
  // any nu (kokkos_kernels/lps_law.hpp, docs/theory.md).
  enum class Model { Bond, Lps } model = Model::Bond;
  double m = 0;      // horizon ratio delta / dx
  double delta = 0;  // horizon
  std::optional<double> micromodulus;  // default: from E (docs/theory.md, "Peridynamics")
  pd::PartialVolumeRule rule = pd::PartialVolumeRule::HHB;  // the base rule with `moment`
  // Rescale beta to the continuum moments (docs/theory.md): the default where a scene
  // names no rule, because it balances the 2D coupling (docs/balance.md) at no cost,
  // and in 1D at integer m equals PA-HHB (README, "Balanced coupling in 2D").
  bool moment = true;
  // `surface_correction: energy`: bond-based PD near free faces corrected by the cells'
  // fractions inside the body and the energy method's factors
  // (kokkos_kernels/surface_correction.hpp).
  bool surface_correction = false;
};

// Nodes picked by coordinate: the node at a point (within kCoordinateResolution dx), the nodes on
// a line segment (within that of it), or all nodes inside a box.
struct NodeSelector {
  enum class Kind { Point, Segment, Box } kind = Kind::Point;
  double x = 0, y = 0;    // point, or the segment's first end
  double x2 = 0, y2 = 0;  // the segment's second end
  double z = 0;           // a point's z (3D; segments are 2D)
  Box box{};
  std::string where;  // scene key path, for messages
};

struct Constraint {
  NodeSelector at;
  std::optional<double> value[kMaxDim];  // prescribed u, v
  // Where the value is an expression of x, y (and z) (a grip that opens a wedge, a linear
  // profile): its text, evaluated at each selected node; empty for a number.
  std::string expression[kMaxDim];
  std::string where[kMaxDim];           // its scene key, for messages
};

struct PointLoad {
  NodeSelector at;
  double force[kMaxDim] = {0, 0};
};

// Edge traction (force per unit area) on a segment of the boundary, turned into
// consistent nodal forces: each grid edge of length dx gives t * thickness * dx / 2
// to both of its nodes (exact for bilinear elements, and the same lumping for PD).
struct Traction {
  NodeSelector at;  // a segment along a grid line
  double t[kMaxDim] = {0, 0};
};

// A pre-crack: a line segment; every PD bond crossing it is broken before the
// solve (kokkos_kernels/bond_state.hpp). 2D only, inside the PD regions.
struct CrackSpec {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string where;  // scene key path, for messages
};

// Quasi-static bond failure (docs/fracture.md): the static job's loads and
// prescribed displacements scaled by each load factor in turn; at each, solve, break
// the bonds stretched past s0, re-solve at the same load until none breaks.
struct FractureSpec {
  double critical_stretch = 0;            // s0, given or from fracture_energy
  std::optional<double> fracture_energy;  // G0, when s0 came from it
  double dissipation_ratio = 1;           // s0 from G0 divided by its square root
  std::string dissipation_lattice;        // with `dissipation_ratio: measured`: the lattice it is of
  std::vector<double> load_factors;       // increasing, > 0
  enum class Break { All, MostStretched } rule = Break::All;
  int max_rounds = 1000;                  // breaking rounds per load step
  double failure_fraction = 0.05;         // stop when the load falls below this share of its peak
  double step_warning_fraction = 0.01;    // warn of a load step that breaks more than this share of the bonds
  int output_every = 1;                   // an Exodus step every this many load steps
  // The tolerance of the re-solves after a breaking round (src/app/load_stepping.cpp):
  // decisions are taken from them only where no bond is near s0, and each step ends
  // on a solve at solver.tolerance. 0: every solve at solver.tolerance (direct
  // solves, `break: most_stretched`).
  double round_tolerance = 0;
  // The PD region grows where finite elements strain towards s0
  // (src/model/region_growth.hpp): cells whose largest principal strain reaches
  // `strain` s0 turn their nodes PD, with every node within `margin` horizons of them
  // (with softening bonds: `strain` times the peak stretch, where bonds begin to soften).
  struct Growth {
    double strain = 0.5;
    double margin = 2.0;
    // Nodes in these boxes stay FEM: supports, say, where PD nodes with half a family
    // at a clamped edge would fail first (docs/fracture.md, "A PD region that grows").
    std::vector<Box> exclude;
  };
  std::optional<Growth> grow_pd;
  // fracture.softening (kokkos_kernels/softening_law.hpp): a bond's force falls
  // from its peak stretch to zero along a linear or bilinear branch instead of
  // snapping at critical_stretch (the same work of separation); each load step is
  // then a Newton solve to `tolerance` (src/app/softening_step.hpp).
  struct Softening {
    pd::SofteningLaw law;      // from critical_stretch, the peak stretch and the branch's shape
    double tolerance = 1e-6;   // ||free residual|| / ||K u||
    // A step whose Newton solve stalls is bisected while its increment exceeds the
    // scene's smallest over this.
    double max_bisection = 16;
    // fracture.softening.control: dissipation control (src/app/dissipation_step.hpp).
    // Once a load step dissipates `dissipation` or more (or stalls with bonds
    // softening), every later step dissipates `dissipation`, halved where Newton
    // stalls (down to dissipation / max_bisection) and doubled back after quick steps;
    // the run ends past the last load factor, at complete failure, or after `steps`
    // such steps.
    struct Control {
      double dissipation = 0;
      int steps = 2000;
    };
    std::optional<Control> control;
  };
  std::optional<Softening> softening;
};

enum class JobType { ImposedDisplacement, Static };

// What a run writes (docs/output.md). Exodus always, unless turned off; the text
// formats (nodes.csv, and VTU pieces) by default only for small runs.
struct OutputSpec {
  static constexpr long long kSmallRunNodes = 100000;
  bool exodus = true;   // fempd.e[.N.r]: binary, per rank, time series
  bool csv = true;      // nodes.csv, gathered on rank 0
  bool vtu = true;      // fempd.pvtu + binary pieces
  bool matrix = false;  // MatrixMarket files of the solved system (static jobs)
};

struct Scene {
  std::string path;
  std::vector<std::pair<std::string, std::string>> variants;  // (parameter, chosen value)
  std::string variant_label() const;  // "model=coupled", "" if none
  ParameterTable parameters;
  DomainSpec domain;
  MaterialSpec material;
  std::vector<Box> pd_regions;
  // regions.fem_coarsening: blocks of k cells a side far from PD and from loads are
  // one element (src/model/fem_coarsening.hpp); 1 = every cell its own.
  int fem_coarsening = 1;
  std::optional<PeridynamicsSpec> peridynamics;  // present when any PD region
  std::vector<CrackSpec> cracks;
  std::optional<FractureSpec> fracture;  // static jobs with PD only
  JobType job = JobType::ImposedDisplacement;
  std::vector<std::string> displacement;  // imposed: one expression of x, y, z per component
  bool matrix_free = true;                // imposed: f = K u without storing K
  std::vector<Constraint> constraints;
  std::vector<PointLoad> loads;
  std::vector<Traction> tractions;
  SolverSpec solver;
  OutputSpec output;
  std::vector<std::string> warnings;  // legal but doubtful choices, printed by the CLI
};

struct SceneOptions {
  std::vector<std::string> overrides;  // --set key=value, applied in order
  std::string case_name;               // --case X: shorthand for --set parameters.case=X
};

// The grid a domain describes (x0, y0, z0, dx, nx, ny, nz).
inline GridDesc grid_of(const DomainSpec& d) {
  GridDesc g;
  g.dim = d.dim;
  g.nx = d.nx;
  g.ny = d.dim >= 2 ? d.ny : 1;
  g.nz = d.dim == 3 ? d.nz : 1;
  g.x0 = d.xmin;
  g.y0 = d.dim >= 2 ? d.ymin : 0.0;
  g.z0 = d.dim == 3 ? d.zmin : 0.0;
  g.dx = d.spacing;
  return g;
}

// The grid nodes inside a box, edges included (within kOnGridTolerance spacings), as
// an index range [first, last] per axis (empty when last < first); axes past the
// dimension are [0, 0]. The ranges are clamped as doubles before any integer conversion.
struct AxisNodes {
  long long first = 0, last = -1;
  long long count() const { return last >= first ? last - first + 1 : 0; }
};
std::array<AxisNodes, 3> box_node_ranges(const Box& b, const DomainSpec& dom);

// How many grid nodes a box holds: the product of its box_node_ranges.
long long nodes_in_box(const Box& b, const DomainSpec& dom);

// The text of a scene file (at most kMaxSceneBytes, scene/yaml_checks.hpp); throws
// Error naming the file. Under MPI only rank 0 calls it (app/main.cpp).
std::string read_scene_file(const std::string& path);

// Reads, overrides and validates a scene; throws Error naming the key at fault.
Scene load_scene(const std::string& path, const SceneOptions& options = {});
Scene load_scene_from_string(const std::string& yaml, const std::string& name,
                             const SceneOptions& options = {});

// Every key the reader asks for while reading this scene (present or not), with
// sequence indices written "[]": the scene reference is checked against it.
std::set<std::string> scene_keys_read(const std::string& yaml, const SceneOptions& options = {});

std::string to_string(pd::PartialVolumeRule rule);

}  // namespace fempd
