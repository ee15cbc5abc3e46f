#include "core/runtime.hpp"

#include <Kokkos_Core.hpp>
#include <Tpetra_Core.hpp>
#include <Trilinos_version.h>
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

std::string build_description(const std::string& fempd_version) {
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING] = {};
  int length = 0;
  MPI_Get_library_version(mpi, &length);
  std::string mpi_text(mpi, size_t(length));
  mpi_text = mpi_text.substr(0, mpi_text.find_first_of(",\n"));
  const int k = KOKKOS_VERSION;
  return "fempd " + fempd_version + " (Trilinos " + TRILINOS_VERSION_STRING + ", Kokkos " + std::to_string(k / 10000) +
         "." + std::to_string(k / 100 % 100) + "." + std::to_string(k % 100) + " " +
         Kokkos::DefaultExecutionSpace::name() + ", " + mpi_text + ")";
}

std::vector<char*> arguments_for_kokkos(int argc, char** argv) {
  std::vector<char*> out;
  for (int i = 0; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") != 0 && std::strcmp(argv[i], "-h") != 0) out.push_back(argv[i]);
  out.push_back(nullptr);
  return out;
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
