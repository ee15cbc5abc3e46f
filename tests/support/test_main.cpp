// GoogleTest main for MPI tests: MPI and Kokkos start once; rank 0 prints the
// usual report, the other ranks print their failures only (with their rank).
// A failure on any rank makes that rank exit non-zero, so mpirun fails too.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"

namespace {
class FailuresOnly : public ::testing::EmptyTestEventListener {
 public:
  explicit FailuresOnly(int rank) : rank_(rank) {}
  // (The test's name is kept here: asking GoogleTest for it while it reports a
  // result would take a lock it already holds.)
  void OnTestStart(const ::testing::TestInfo& info) override {
    test_ = std::string(info.test_suite_name()) + "." + info.name();
  }
  void OnTestPartResult(const ::testing::TestPartResult& r) override {
    if (!r.failed()) return;
    std::fprintf(stderr, "[rank %d] %s: %s:%d: %s\n", rank_, test_.c_str(), r.file_name() ? r.file_name() : "?",
                 r.line_number(), r.summary());
  }

 private:
  int rank_;
  std::string test_;
};
}  // namespace

int main(int argc, char** argv) {
  fempd::Runtime runtime(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rank = fempd::mpi_rank(MPI_COMM_WORLD);
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailuresOnly(rank));
  }
  return RUN_ALL_TESTS();
}
