// libFuzzer harness over scene parsing and validation (tests/fuzz/run_fuzz.sh).
// Any input must end in a scene or in fempd::Error; every other exception, crash,
// hang or sanitizer report is a bug (the CLI would exit 3, "internal error").
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fempd::load_scene_from_string(text, "<fuzz>");
  } catch (const fempd::Error&) {
  }
  return 0;
}
