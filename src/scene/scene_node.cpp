#include "scene/scene_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "core/error.hpp"
#include "scene/yaml_checks.hpp"

namespace fempd {

namespace {

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + brief(n.Scalar()) + "'";
  if (n.IsSequence()) return "a list";
  return "a map";
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}
std::string leaf_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}
// Sequence indices do not change which keys are allowed: a[3].b ~ a[].b.
std::string strip_indices(const std::string& path) {
  std::string out;
  bool in_index = false;
  for (char c : path) {
    if (c == '[') { in_index = true; out += "[]"; continue; }
    if (c == ']') { in_index = false; continue; }
    if (!in_index) out += c;
  }
  return out;
}

}  // namespace

SceneNode::SceneNode(YAML::Node node, std::string path, std::shared_ptr<KeyTracker> tracker,
                     const ParameterTable* params)
    : node_(node), path_(std::move(path)), tracker_(std::move(tracker)), params_(params) {}

std::string SceneNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool SceneNode::has(const std::string& key) const {
  tracker_->known.insert(strip_indices(key_path(key)));
  if (!node_.IsMap()) return false;
  const YAML::Node n = node_[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node SceneNode::get(const std::string& key) const {
  const std::string p = key_path(key);
  tracker_->known.insert(strip_indices(p));
  if (!node_.IsMap())
    throw Error("scene key '" + (path_.empty() ? std::string("<top>") : path_) +
                "': expected a map, got " + describe(node_));
  const YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) throw Error("scene key '" + p + "' is missing");
  tracker_->used.insert(p);
  return n;
}

SceneNode SceneNode::child(const std::string& key) const {
  return SceneNode(get(key), key_path(key), tracker_, params_);
}

std::optional<SceneNode> SceneNode::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

double SceneNode::as_number() const {
  if (!node_.IsScalar())
    throw Error("scene key '" + path_ + "': expected a number, got " + describe(node_));
  const std::string& s = node_.Scalar();
  // A literal first; anything else is an expression of the parameters.
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) {
      if (!std::isfinite(v)) throw Error("scene key '" + path_ + "': '" + brief(s) + "' is not finite");
      return v;
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
    const double magnitude = std::fabs(std::strtod(s.c_str(), nullptr));
    if (magnitude < 1.0)
      throw Error("scene key '" + path_ + "': '" + brief(s) +
                  "' is below the smallest normal double (2.2e-308); rescale the units");
    throw Error("scene key '" + path_ + "': '" + brief(s) + "' is out of the range of a double");
  }
  static const ParameterTable none;
  return evaluate_constant(s, params_ ? *params_ : none, "scene key '" + path_ + "'");
}

std::string SceneNode::as_text() const {
  if (!node_.IsScalar())
    throw Error("scene key '" + path_ + "': expected a string, got " + describe(node_));
  return node_.Scalar();
}

double SceneNode::number(const std::string& key) const { return child(key).as_number(); }

double SceneNode::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

long long SceneNode::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw Error("scene key '" + key_path(key) + "': expected a whole number, got " +
                describe(node_[key]));
  return static_cast<long long>(v);
}

std::string SceneNode::text(const std::string& key) const { return child(key).as_text(); }

std::string SceneNode::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

bool SceneNode::flag_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = get(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    throw Error("scene key '" + key_path(key) + "': expected true or false, got " + describe(n));
  return v;
}

std::vector<double> SceneNode::numbers(const std::string& key) const {
  return child(key).as_numbers();
}

std::vector<double> SceneNode::as_numbers() const {
  if (!node_.IsSequence())
    throw Error("scene key '" + path_ + "': expected a list of numbers, got " + describe(node_));
  std::vector<double> out;
  for (size_t i = 0; i < size(); ++i) out.push_back(element(i).as_number());
  return out;
}

SceneNode SceneNode::element(size_t i) const {
  return SceneNode(node_[i], path_ + "[" + std::to_string(i) + "]", tracker_, params_);
}

std::vector<std::string> SceneNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) {
    out.push_back(kv.first.as<std::string>());
    tracker_->used.insert(key_path(out.back()));
    tracker_->known.insert(strip_indices(key_path(out.back())));
  }
  return out;
}

YAML::Node SceneNode::passthrough(const std::string& key) const {
  YAML::Node n = get(key);
  tracker_->subtrees.insert(key_path(key));
  return n;
}

std::string closest_name(const std::string& name, const std::vector<std::string>& candidates, size_t max_distance) {
  std::string best;
  size_t best_d = max_distance + 1;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(c, name);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

void check_unknown_keys(const YAML::Node& root, const KeyTracker& tracker) {
  std::function<void(const YAML::Node&, const std::string&)> walk =
      [&](const YAML::Node& n, const std::string& path) {
        if (tracker.subtrees.count(path)) return;
        if (n.IsMap()) {
          for (const auto& kv : n) {
            const std::string key = kv.first.Scalar();
            const std::string p = path.empty() ? key : path + "." + key;
            if (!tracker.used.count(p)) {
              if (kv.second.IsNull() && tracker.known.count(strip_indices(p))) continue;
              std::string msg = "unknown scene key '" + p + "'";
              // Closest known key under the same parent.
              const std::string parent = strip_indices(parent_of(p));
              std::vector<std::string> siblings;
              for (const auto& k : tracker.known)
                if (parent_of(k) == parent) siblings.push_back(leaf_of(k));
              const std::string best = closest_name(key, siblings, 2);
              if (!best.empty()) msg += " (did you mean '" + best + "'?)";
              throw Error(msg);
            }
            walk(kv.second, p);
          }
        } else if (n.IsSequence()) {
          for (size_t i = 0; i < n.size(); ++i)
            walk(n[i], path + "[" + std::to_string(i) + "]");
        }
      };
  walk(root, "");
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set '" + brief(assignment) + "': expected key.path=value");
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw Error("--set '" + brief(assignment) + "': value is not valid YAML: " + e.msg);
  }
  check_scene_tree(value, "--set '" + brief(assignment) + "'");
  set_path(root, assignment.substr(0, eq), value, "--set '" + brief(assignment) + "'");
}

void set_path(YAML::Node& root, const std::string& path, const YAML::Node& value,
              const std::string& context) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? dot : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node cur = root;
  for (size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (part.empty()) throw Error(context + ": empty key in '" + path + "'");
    const bool last = k + 1 == parts.size();
    YAML::Node next;
    if (cur.IsSequence()) {
      const bool digits = !part.empty() && part.size() < 10 && std::all_of(part.begin(), part.end(), ::isdigit);
      if (!digits || std::stoul(part) >= cur.size())
        throw Error(context + ": '" + part + "' is not an index of the list '" +
                    parts[k - 1] + "'");
      next = cur[std::stoul(part)];
    } else {
      if (cur.IsScalar())
        throw Error(context + ": '" + parts[k - 1] + "' holds a value, not a map");
      next = cur[part];
    }
    if (last) {
      next = value;  // next aliases the tree's node: this assigns in place
    } else {
      if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
      cur.reset(next);
    }
  }
}

}  // namespace fempd
