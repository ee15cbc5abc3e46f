#include "core/collective.hpp"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace fempd {

void raise_if_any(MPI_Comm comm, const std::string& local_failure) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  int mine = local_failure.empty() ? size : rank, first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  int length = rank == first ? int(local_failure.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  std::vector<char> text(local_failure.begin(), local_failure.end());
  text.resize(size_t(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, first, comm);
  throw Error(std::string(text.begin(), text.end()));
}

std::string broadcast_text(MPI_Comm comm, const std::string& text) {
  long long length = (long long)text.size();
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, comm);
  std::string out = text;
  out.resize(size_t(length));
  // MPI counts are int: large texts go in pieces.
  constexpr long long kPiece = 1 << 30;
  for (long long at = 0; at < length; at += kPiece)
    MPI_Bcast(out.data() + at, int(std::min(kPiece, length - at)), MPI_CHAR, 0, comm);
  return out;
}

bool all_ranks_failed(MPI_Comm error_comm, double grace_seconds) {
  MPI_Request request;
  MPI_Ibarrier(error_comm, &request);
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0;
  while (true) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return true;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > grace_seconds)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace fempd
