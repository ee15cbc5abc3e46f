// docs/scenes.md must list exactly the keys the scene reader understands: every key
// read while loading the shipped scenes (and a few scenes that touch the rest) is
// documented, and every documented key is read by one of them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "scene/scene.hpp"

using namespace fempd;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Keys of the reference table: the backticked names in its first column; "`a.u`,
// `.v`" documents a.u and a.v.
std::set<std::string> documented_keys() {
  std::set<std::string> keys;
  std::istringstream doc(slurp("docs/scenes.md"));
  std::string line;
  const std::regex name("`([^`]+)`");
  while (std::getline(doc, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    std::string base;
    for (auto it = std::sregex_iterator(first.begin(), first.end(), name); it != std::sregex_iterator(); ++it) {
      std::string key = (*it)[1];
      if (key[0] == '.') key = base + key;
      else base = key.substr(0, key.rfind('.'));
      keys.insert(key);
    }
  }
  return keys;
}

// A read key as the table writes it: selector leaves are generic, parameter names too.
std::string table_form(const std::string& key) {
  const std::string leaf = key.substr(key.rfind('.') + 1);
  if (leaf == "point" || leaf == "segment" || leaf == "box") return leaf;
  if (key.rfind("box.", 0) == 0 || key.find(".box.") != std::string::npos) return "box";
  if (key.rfind("parameters.", 0) == 0) return "parameters.NAME";
  return key;
}

}  // namespace

TEST(SceneDocs, ReferenceTableMatchesTheReader) {
  std::vector<std::string> scenes;
  for (const auto& entry : std::filesystem::directory_iterator("inputs"))
    if (entry.path().extension() == ".yaml") scenes.push_back(slurp(entry.path().string()));
  // Scenes that reach the keys no shipped scene uses.
  scenes.push_back(R"(
parameters: {p: 1}
domain: {dimension: 2, x: [0, 4], y: [0, 2], nodes: [5, 3]}
material: {E: 1, nu: 0.3, thickness: 1, plane: strain, zones: [{x: [0, 1], y: [0, 2], E: 2}]}
regions: {pd: [{x: [1, 3], y: [0, 2]}]}
peridynamics: {delta: 2, micromodulus: 3, partial_volume: moment, moment_base: ac}
job:
  type: static
  constraints: [{point: [0, 0], u: 0, v: 0}, {segment: [[4, 0], [4, 2]], u: 0}, {box: {x: [0, 0], y: [0, 2]}, u: 0}]
  loads: [{point: [2, 2], fx: 1, fy: 1}]
  tractions: [{segment: [[0, 2], [4, 2]], tx: 1, ty: 1}]
solver: {type: direct, method: GMRES, preconditioner: none, tolerance: 1e-9, max_iterations: 10,
         restart: 5, direct: KLU2, residual_check: 1e-8, belos: {}, ifpack2: {}, amesos2: {}, muelu: {}}
output: {csv: false, vtu: false, matrix: true}
)");
  scenes.push_back(R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.1}
material: {E: 1}
regions: {pd: all}
peridynamics: {m: 2}
fracture: {critical_stretch: 0.01, load_factors: [0.5, 1], break: most_stretched, max_rounds: 5, failure_fraction: 0.1, output_every: 2, step_warning_fraction: 0.5}
job: {type: static, constraints: [{point: [0], u: 0}, {point: [1], u: 0.02}]}
)");
  scenes.push_back(R"(
domain: {dimension: 2, x: [0, 2], y: [0, 1], spacing: 0.25}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [0.5, 1.5], y: [0, 1]}]}
peridynamics: {m: 2}
fracture: {critical_stretch: 0.01, load_steps: 2, grow_pd: {strain: 0.6, margin: 1.5}}
job: {type: static, constraints: [{segment: [[0, 0], [0, 1]], u: 0, v: 0}, {segment: [[2, 0], [2, 1]], u: 0.02}]}
)");
  scenes.push_back(R"(
domain: {dimension: 2, x: [0, 2], y: [0, 1], spacing: 0.25}
material: {E: 1, nu: 0.3333333333333333}
regions: {pd: [{x: [0.5, 1.5], y: [0, 1]}]}
peridynamics: {m: 2}
fracture: {critical_stretch: 0.01, load_steps: 2, softening: {ratio: 4, tolerance: 1e-7, max_bisection: 8,
            shape: bilinear, kink_stretch: 0.3, kink_force: 0.4, control: {dissipation: 1e-6, steps: 50}}}
job: {type: static, constraints: [{segment: [[0, 0], [0, 1]], u: 0, v: 0}, {segment: [[2, 0], [2, 1]], u: 0.02}]}
)");
  scenes.push_back(R"(
domain: {dimension: 3, x: [0, 1], y: [0, 1], z: [0, 1], spacing: 0.5}
material: {E: 1, nu: 0.25, zones: [{x: [0, 1], y: [0, 1], z: [0, 0.5], E: 2}]}
job:
  type: static
  constraints: [{box: {x: [0, 1], y: [0, 1], z: [0, 0]}, u: 0, v: 0, w: 0}]
  tractions: [{box: {x: [0, 1], y: [0, 1], z: [1, 1]}, tx: 1, ty: 1, tz: 1}]
)");
  scenes.push_back(R"(
domain: {dimension: 1, x: [0, 1], spacing: 0.5}
material: {E: 1, area: 2}
job: {type: imposed_displacement, displacement: {u: x}}
)");
  std::set<std::string> read;
  for (const std::string& yaml : scenes)
    for (const std::string& key : scene_keys_read(yaml)) read.insert(table_form(key));
  const std::set<std::string> documented = documented_keys();
  ASSERT_GT(documented.size(), 30u);
  auto is_section = [&](const std::string& key) {  // a map whose keys are documented
    for (const std::string& d : documented)
      if (d.rfind(key + ".", 0) == 0) return true;
    return false;
  };
  for (const std::string& key : read)
    EXPECT_TRUE(documented.count(key) || is_section(key))
        << "the reader knows '" << key << "' but docs/scenes.md does not";
  for (const std::string& key : documented)
    EXPECT_TRUE(read.count(key) || key == "variants" || key == "parameters")
        << "docs/scenes.md documents '" << key << "' but no scene reads it";
}
