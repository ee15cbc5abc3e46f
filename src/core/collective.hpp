// Errors raised where only some ranks see them become the same Error on every
// rank (docs/stability.md, "Adversarial use"). fempd::Error is thrown collectively
// by contract (src/core/error.hpp); code that can fail on one rank alone - a user
// expression evaluated at the owned nodes, a file only rank 0 reads - runs inside
// `collectively`, which reduces a failure flag before any rank throws.
#pragma once

#include <mpi.h>

#include <exception>
#include <string>
#include <type_traits>
#include <utility>

#include "core/error.hpp"

namespace fempd {

// Every rank calls this with its own failure message ("" for none). If any rank
// failed, every rank throws Error with the message of the lowest failing rank.
void raise_if_any(MPI_Comm comm, const std::string& local_failure);

// Rank 0's `text` on every rank.
std::string broadcast_text(MPI_Comm comm, const std::string& text);

// Runs body() on every rank and then agrees: a fempd::Error thrown on any rank is
// rethrown on all of them. The body must not itself call collective operations on
// `comm` after a point where it can throw on one rank only.
template <class Body>
auto collectively(MPI_Comm comm, Body&& body) -> decltype(body()) {
  using R = decltype(body());
  std::string failure;
  if constexpr (std::is_void_v<R>) {
    try {
      body();
    } catch (const Error& e) {
      failure = e.what();
      if (failure.empty()) failure = "unknown error";
    }
    raise_if_any(comm, failure);
  } else {
    R out{};
    try {
      out = body();
    } catch (const Error& e) {
      failure = e.what();
      if (failure.empty()) failure = "unknown error";
    }
    raise_if_any(comm, failure);
    return out;
  }
}

// Rank 0 runs read() (which may throw Error); every rank returns its result or
// throws the same Error. For input only rank 0 should touch (a scene on a pipe).
template <class Read>
std::string share_from_root(MPI_Comm comm, Read&& read) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  collectively(comm, [&] {
    if (rank == 0) text = read();
  });
  return broadcast_text(comm, text);
}

// The last line of defence in main: an Error reached the top on this rank. Waits
// (up to `grace_seconds`) for every rank to arrive here too, on a communicator of
// its own so that it cannot match any collective of the program. Returns true if
// they all did (a collective error: rank 0 reports, everyone exits 2); false if
// some rank is still elsewhere (the caller prints its message and aborts the job
// with exit code 2 rather than leave the others waiting forever).
bool all_ranks_failed(MPI_Comm error_comm, double grace_seconds);

}  // namespace fempd
