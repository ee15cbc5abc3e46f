#include <cmath>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

void yaml_to_parameters(const YAML::Node& node, Teuchos::ParameterList& list,
                        const std::string& where) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap()) throw Error("scene key '" + where + "': expected a map of Trilinos parameters");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (v.IsMap()) {
      yaml_to_parameters(v, list.sublist(key), where + "." + key);
      continue;
    }
    if (!v.IsScalar())
      throw Error("scene key '" + where + "." + key + "': Trilinos parameters must be scalars or maps");
    const std::string s = v.Scalar();
    bool b = false;
    size_t used = 0;
    try {
      const long long i = std::stoll(s, &used);
      if (used == s.size() && std::abs(i) < (1LL << 31)) {
        list.set(key, int(i));
        continue;
      }
    } catch (const std::exception&) {
    }
    try {
      const double d = std::stod(s, &used);
      if (used == s.size()) {
        list.set(key, d);
        continue;
      }
    } catch (const std::exception&) {
    }
    if (YAML::convert<bool>::decode(v, b)) {
      list.set(key, b);
      continue;
    }
    list.set(key, s);
  }
}

}  // namespace fempd::tpetra
