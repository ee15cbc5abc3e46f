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

// User text as quoted in a message: whole when short, else its start and its
// length, so that a 100 MB expression does not put 100 MB on stderr.
inline std::string brief(const std::string& text, size_t keep = 80) {
  if (text.size() <= keep) return text;
  return text.substr(0, keep) + "... (" + std::to_string(text.size()) + " characters)";
}

// Always-checked condition (not compiled out in release builds).
inline void require(bool ok, const std::string& message) {
  if (!ok) throw Error(message);
}

}  // namespace fempd
