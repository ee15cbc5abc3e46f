// Collective errors (src/core/collective.hpp): an Error raised on some ranks only
// reaches every rank, with the message of the lowest failing rank, and no rank is
// left waiting in a collective.
#include <gtest/gtest.h>

#include <string>

#include "core/collective.hpp"
#include "core/mpi_utils.hpp"
#include "test_support.hpp"

using namespace fempd;


TEST(Collective, FailureOnTheLastRankReachesEveryRank) {
  const MPI_Comm comm = testkit::world();
  const int rank = mpi_rank(comm), last = mpi_size(comm) - 1;
  const std::string seen = testkit::error_of([&] {
    collectively(comm, [&] {
      if (rank == last) throw Error("only the last rank saw this");
    });
  });
  EXPECT_EQ(seen, "only the last rank saw this");
  // The communicator is still usable by everyone (nobody is stuck).
  EXPECT_EQ(sum_over_ranks(1LL, comm), mpi_size(comm));
}

TEST(Collective, LowestFailingRankWins) {
  const MPI_Comm comm = testkit::world();
  const int rank = mpi_rank(comm);
  const std::string seen = testkit::error_of([&] { raise_if_any(comm, "rank " + std::to_string(rank) + " failed"); });
  EXPECT_EQ(seen, "rank 0 failed");
}

TEST(Collective, NoFailureReturnsTheValue) {
  const MPI_Comm comm = testkit::world();
  const int rank = mpi_rank(comm);
  EXPECT_EQ(collectively(comm, [&] { return rank * 2; }), rank * 2);
  EXPECT_EQ(testkit::error_of([&] { raise_if_any(comm, ""); }), "(no error)");
}

TEST(Collective, RootTextReachesEveryRank) {
  const MPI_Comm comm = testkit::world();
  std::string big(3'000'000, 'a');
  big[1234567] = 'z';
  const std::string got = share_from_root(comm, [&] { return big; });
  EXPECT_EQ(got, big);
  // A failure of the root's read is everyone's failure.
  EXPECT_EQ(testkit::error_of([&] { share_from_root(comm, []() -> std::string { throw Error("cannot read"); }); }),
            "cannot read");
}

TEST(Collective, ErrorsAtTheTopAgreeWhenAllRanksFail) {
  // Every rank arrives: the agreement completes at once (no abort).
  MPI_Comm dup;
  MPI_Comm_dup(testkit::world(), &dup);
  EXPECT_TRUE(all_ranks_failed(dup, 30.0));
  MPI_Comm_free(&dup);
}

TEST(Collective, ErrorsAtTheTopTimeOutWhenOthersAreElsewhere) {
  // Only rank 0 reports an error: it waits out its grace period and learns that the
  // others did not come (main then aborts the job instead of hanging).
  const MPI_Comm comm = testkit::world();
  if (mpi_size(comm) == 1) GTEST_SKIP() << "needs a second rank";
  MPI_Comm dup;
  MPI_Comm_dup(comm, &dup);
  if (mpi_rank(comm) == 0) {
    EXPECT_FALSE(all_ranks_failed(dup, 0.2));
  }
  MPI_Barrier(comm);  // the others were "elsewhere" here
  // Complete the pending barrier so the communicator can be freed cleanly.
  if (mpi_rank(comm) != 0) {
    MPI_Request r;
    MPI_Ibarrier(dup, &r);
    MPI_Wait(&r, MPI_STATUS_IGNORE);
  }
  MPI_Barrier(comm);
  MPI_Comm_free(&dup);
}
