// fempd's error type. Errors are raised collectively: every rank reads the same
// scene and reduces the same global numbers, so every rank throws the same Error
// and the program exits non-zero everywhere without a hang.
#pragma once

#include <stdexcept>
#include <string>

namespace fempd {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Always-checked condition (not compiled out in release builds).
inline void require(bool ok, const std::string& message) {
  if (!ok) throw Error(message);
}

}  // namespace fempd
