#include "scene/yaml_checks.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "core/error.hpp"

namespace fempd {

namespace {

std::string where_of(const std::string& path) { return path.empty() ? "<top>" : path; }

// Each node of the source is checked once: an alias ('*name') refers to the node of
// its anchor, which carries the anchor's position (Mark), so the expanded size of a
// subtree is memoised by that position and an alias bomb costs its source size, not
// its expansion. Nodes made by --set or variants carry no position and are walked.
struct TreeWalk {
  const std::string& what;
  std::map<int, long long> expanded;  // source position -> nodes below, aliases expanded

  long long visit(const YAML::Node& n, const std::string& path, int depth) {
    if (depth > kMaxSceneDepth)
      throw Error(what + ": nested deeper than " + std::to_string(kMaxSceneDepth) + " levels at '" +
                  brief(where_of(path)) + "'");
    const int pos = n.Mark().pos;
    if (pos >= 0) {
      const auto it = expanded.find(pos);
      if (it != expanded.end()) return it->second;
    }
    long long count = 1;
    if (n.IsScalar()) {
      if (!is_utf8(n.Scalar()))
        throw Error(what + ": the value at '" + where_of(path) + "' is not valid UTF-8 text");
    } else if (n.IsSequence()) {
      for (size_t i = 0; i < n.size(); ++i) count += limited(visit(n[i], path + "[" + std::to_string(i) + "]", depth + 1), path);
    } else if (n.IsMap()) {
      std::set<std::string> seen;
      for (const auto& kv : n) {
        if (!kv.first.IsScalar() || !is_utf8(kv.first.Scalar()))
          throw Error(what + ": a key under '" + where_of(path) + "' is not a plain UTF-8 name");
        const std::string key = kv.first.Scalar();
        const std::string p = path.empty() ? key : path + "." + key;
        if (!seen.insert(key).second)
          throw Error(what + ": key '" + brief(p) + "' is given twice (line " + std::to_string(kv.first.Mark().line + 1) +
                      "); YAML readers would silently keep one of them");
        count += limited(visit(kv.second, p, depth + 1), path);
      }
    }
    count = limited(count, path);
    if (pos >= 0) expanded[pos] = count;
    return count;
  }

  long long limited(long long count, const std::string& path) const {
    if (count > kMaxSceneNodes)
      throw Error(what + ": more than " + std::to_string(kMaxSceneNodes) +
                  " YAML nodes once aliases are expanded (at '" + brief(where_of(path)) +
                  "'); a scene needs a few hundred - is an alias ('*name') repeated inside itself?");
    return count;
  }
};

// Counts the events of one document: the parser's own walk, no tree built.
struct EventCounter : YAML::EventHandler {
  long long events = 0;
  int start = -1;  // where the document began
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark.pos; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { ++events; }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { ++events; }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events;
  }
  void OnMapEnd() override {}
};

}  // namespace

int count_yaml_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventCounter counter;
  int documents = 0, last_start = -1;
  // At most three parser calls: enough to tell one document from several. A
  // "document" that starts where the previous one did is the parser making no
  // progress (yaml-cpp's LoadAll loops forever so on the text ",#"): the end.
  for (int call = 0; call < 3 && parser.HandleNextDocument(counter); ++call) {
    if (call > 0 && counter.start <= last_start) break;
    last_start = counter.start;
    if (counter.events > 0) ++documents;
    counter.events = 0;
  }
  return documents;
}

void check_scene_tree(const YAML::Node& root, const std::string& what) {
  TreeWalk walk{what, {}};
  walk.visit(root, "", 0);
}

int flow_nesting_depth(const std::string& text) {
  int depth = 0, deepest = 0;
  char quote = 0;
  bool comment = false;
  for (char c : text) {
    if (comment) {
      if (c == '\n') comment = false;
      continue;
    }
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '#') comment = true;
    else if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    else if ((c == ']' || c == '}') && depth > 0) --depth;
  }
  return deepest;
}

bool is_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    int extra = 0;
    unsigned int cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) extra = 1, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) extra = 2, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) extra = 3, cp = c & 0x07;
    else return false;
    if (i + size_t(extra) >= n) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
    if ((extra == 1 && cp < 0x80) || (extra == 2 && cp < 0x800) || (extra == 3 && cp < 0x10000) ||
        cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += size_t(extra) + 1;
  }
  return true;
}

}  // namespace fempd
