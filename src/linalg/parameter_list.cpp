#include <Ifpack2_Parameters.hpp>

#include <cmath>

#include "core/error.hpp"
#include "linalg/tpetra_types.hpp"

namespace fempd::tpetra {

namespace {

// Whether `key` is a real number in `list` or, failing that, in `valid`.
bool wants_double(const Teuchos::ParameterList& list, const Teuchos::ParameterList* valid, const std::string& key) {
  if (list.isParameter(key)) return list.isType<double>(key);
  return valid && valid->isParameter(key) && valid->isType<double>(key);
}

}  // namespace

Teuchos::ParameterList ifpack2_valid_parameters() {
  Teuchos::ParameterList valid;
  Ifpack2::getValidParameters(valid);
  return valid;
}

void yaml_to_parameters(const YAML::Node& node, Teuchos::ParameterList& list,
                        const std::string& where, const Teuchos::ParameterList* valid) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsMap()) throw Error("scene key '" + where + "': expected a map of Trilinos parameters");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (v.IsMap()) {
      const bool nested = valid && valid->isSublist(key);
      yaml_to_parameters(v, list.sublist(key), where + "." + key, nested ? &valid->sublist(key) : nullptr);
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
        // Trilinos reads a parameter with the type it expects and throws on any other:
        // `7` where it wants 7.0 would fail inside the solver's setup.
        if (wants_double(list, valid, key)) list.set(key, double(i));
        else list.set(key, int(i));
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
