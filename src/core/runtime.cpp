#include "core/runtime.hpp"

#include <Tpetra_Core.hpp>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace fempd {

void use_huge_pages(char** argv) {
  const char* choice = std::getenv("FEMPD_MALLOC_TUNING");
  if (std::getenv("FEMPD_MALLOC_TUNED") || (choice && std::strcmp(choice, "0") == 0)) return;
  std::string tunables = "glibc.malloc.hugetlb=1";
  if (const char* old = std::getenv("GLIBC_TUNABLES")) tunables = std::string(old) + ":" + tunables;
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  setenv("FEMPD_MALLOC_TUNED", "1", 1);
  execv("/proc/self/exe", argv);  // returns only if it failed
}

struct Runtime::Impl {
  Tpetra::ScopeGuard guard;
  MPI_Comm error_comm = MPI_COMM_NULL;
  Impl(int* argc, char*** argv) : guard(argc, argv) { MPI_Comm_dup(MPI_COMM_WORLD, &error_comm); }
  ~Impl() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && error_comm != MPI_COMM_NULL) MPI_Comm_free(&error_comm);
  }
};

Runtime::Runtime(int* argc, char*** argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
Runtime::~Runtime() = default;
MPI_Comm Runtime::error_comm() const { return impl_->error_comm; }

}  // namespace fempd
