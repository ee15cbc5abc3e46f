#include "core/runtime.hpp"

#include <Tpetra_Core.hpp>

namespace fempd {

struct Runtime::Impl {
  Tpetra::ScopeGuard guard;
  Impl(int* argc, char*** argv) : guard(argc, argv) {}
};

Runtime::Runtime(int* argc, char*** argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
Runtime::~Runtime() = default;

}  // namespace fempd
