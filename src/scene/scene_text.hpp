// Text helpers of the scene readers' messages and keys: lower-case names and numbers
// printed as a user typed them (10 significant digits). Shared by the loader
// (scene_loader.cpp) and its checks (scene_3d_checks.cpp).
#pragma once

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>

namespace fempd {

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

inline std::string format_number(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace fempd
