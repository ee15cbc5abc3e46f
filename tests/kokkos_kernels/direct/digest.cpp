#include "digest.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace fempd::direct {

namespace {

std::vector<std::string>& records() {
  static std::vector<std::string> r;
  return r;
}

// FNV-1a, 64 bit: any changed byte changes the hash.
std::uint64_t fnv1a(const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = 1469598103934665603ull;
  for (size_t k = 0; k < bytes; ++k) {
    h ^= p[k];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

void record_exact_bytes(const std::string& name, const void* data, size_t bytes) {
  char line[256];
  std::snprintf(line, sizeof line, "exact %s %016llx %zu", name.c_str(),
                static_cast<unsigned long long>(fnv1a(data, bytes)), bytes);
  records().push_back(line);
}

void record_close(const std::string& name, double value, double scale, double tol, const std::string& why) {
  char line[512];
  std::snprintf(line, sizeof line, "close %s %.17g %.17g %.3g %s", name.c_str(), value, scale, tol, why.c_str());
  records().push_back(line);
}

void write_digest() {
  const char* path = std::getenv("FEMPD_KERNEL_DIGEST");
  if (!path || !*path) return;
  FILE* f = std::fopen(path, "w");
  if (!f) throw std::runtime_error(std::string("cannot write the kernel digest ") + path);
  for (const std::string& r : records()) std::fprintf(f, "%s\n", r.c_str());
  std::fclose(f);
}

}  // namespace fempd::direct
