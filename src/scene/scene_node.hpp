// Reading a YAML scene with full key paths in every message and a check that
// every key in the file was understood (misspelt keys are errors, not ignored).
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/expression.hpp"

namespace fempd {

// Keys the reader asked for (known, present or not) and keys it consumed (used).
struct KeyTracker {
  std::set<std::string> known, used, subtrees;
};

class SceneNode {
 public:
  SceneNode(YAML::Node node, std::string path, std::shared_ptr<KeyTracker> tracker,
            const ParameterTable* params);

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;

  bool has(const std::string& key) const;  // present and not null; registers key as known
  SceneNode child(const std::string& key) const;  // required map/sequence
  std::optional<SceneNode> optional_child(const std::string& key) const;

  // Numbers accept a literal or a muparser expression of the scene parameters.
  double number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  long long integer(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  bool flag_or(const std::string& key, bool fallback) const;
  std::vector<double> numbers(const std::string& key) const;  // a sequence of numbers

  // This node itself.
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  size_t size() const { return node_.size(); }
  SceneNode element(size_t i) const;
  double as_number() const;
  std::vector<double> as_numbers() const;  // this node as a list of numbers
  std::string as_text() const;
  std::vector<std::string> keys() const;  // of a map, all marked used
  // A subtree handed on untouched (e.g. Trilinos parameters): marked used whole.
  YAML::Node passthrough(const std::string& key) const;

 private:
  YAML::Node get(const std::string& key) const;  // marks the key used
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<KeyTracker> tracker_;
  const ParameterTable* params_;
};

// Throws Error for the first key in `root` that no reader used, suggesting the
// closest known key ("did you mean ...").
void check_unknown_keys(const YAML::Node& root, const KeyTracker& tracker);

// The first candidate nearest to a misspelt name, if within max_distance edits;
// else "".
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates, size_t max_distance);

// Applies "a.b.c=value" to a scene tree (value parsed as YAML). Sequence
// elements are addressed by index: "job.loads.0.fx=2".
void apply_override(YAML::Node& root, const std::string& assignment);
// Same with the value already parsed; `context` names the origin in messages.
void set_path(YAML::Node& root, const std::string& path, const YAML::Node& value,
              const std::string& context);

}  // namespace fempd
