// Checks on a parsed scene tree before anything reads it (docs/stability.md,
// "Adversarial use"): YAML that is legal but would make fempd misread the scene
// or exhaust the machine is refused with a message naming the place.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace fempd {

inline constexpr size_t kMaxSceneBytes = 16u << 20;  // a scene is a few kB
inline constexpr long long kMaxSceneNodes = 100000;   // after expanding YAML aliases
inline constexpr int kMaxSceneDepth = 64;

// Walks the tree as a reader would see it (aliases expanded) and throws Error for:
// more than kMaxSceneNodes nodes (an alias "billion laughs" expands
// exponentially), nesting deeper than kMaxSceneDepth, a key given twice in one map
// (yaml-cpp keeps both and readers would take the first), text that is not UTF-8.
// `what` names the tree in messages ("scene 'a.yaml'", "--set '...'").
void check_scene_tree(const YAML::Node& root, const std::string& what);

// Deepest bracket nesting ('[' and '{' outside quotes) of YAML text: yaml-cpp
// itself fails with "bad file" far down, so fempd names the problem first.
int flow_nesting_depth(const std::string& text);

bool is_utf8(const std::string& text);

// Documents ('---'-separated) with content in YAML text, counted up to 3: enough to refuse
// more than one. Throws YAML::Exception where the
// text does not parse. (yaml-cpp's LoadAll hangs on some inputs, e.g. ",#".)
int count_yaml_documents(const std::string& text);

}  // namespace fempd
