// Runs a scene through the installed library and prints what a caller would use:
// the node count and the tip displacement of a uniform bar under an end load
// (u(1) = F L / (E A) = 0.01 exactly, FEM | PD | FEM, docs/theory.md).
#include <cstdio>

#include "app/run_scene.hpp"
#include "core/runtime.hpp"
#include "scene/scene.hpp"

int main(int argc, char** argv) {
  fempd::Runtime runtime(&argc, &argv);
  const char* yaml = R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.01}
material: {E: 100, area: 1}
regions: {pd: [{x: [0.4, 0.6]}]}
peridynamics: {m: 3}
job:
  type: static
  constraints: [{point: [0.0], u: 0}]
  loads: [{point: [1.0], fx: 1}]
solver: {type: direct}
)";
  fempd::RunOptions options;
  options.quiet = true;
  const fempd::RunResult r =
      fempd::run_scene(fempd::load_scene_from_string(yaml, "consumer"), runtime.comm(), options);
  std::printf("nodes %lld, u(1) = %.12f\n", r.nodes, r.nodes_table.u.back());
  return 0;
}
