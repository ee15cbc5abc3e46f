// A solve that leans on the ones before it (load steps, breaking rounds, Newton
// iterations: src/app/load_stepping.cpp, src/app/softening_step.cpp): warm-started,
// applying the preconditioner of an earlier solve while it serves. The true-residual
// check judges every result either way (linear_system.hpp).
#pragma once

#include "linalg/linear_system.hpp"

namespace fempd {

// When a solve may apply the preconditioner of an earlier one (load steps and their
// rounds, Newton iterations): kept while it serves, rebuilt when a reused one fails
// or needs more than twice the iterations of the last fresh one (plus 10).
struct PreconditionerReuse {
  int fresh_iterations = -1;  // of the last solve with a new preconditioner; -1: none yet
  bool rebuild = false;       // the next solve builds a new one
};

// Solves with `reuse`'s policy: a reused preconditioner that fails is rebuilt and the
// solve redone from `fallback`. Counts iterations and setups into the two counters. A
// solver that throws (a breakdown, NaN, on a body that has come apart) is a failed
// solve in the report, unless `rethrow` (before there is a state to fall back on).
SolveReport solve_reusing(const LinearSystem& system, const SolverSpec& spec,
                          const DeviceView<const std::uint8_t*>& fixed, const DeviceView<const double*>& value,
                          const DeviceView<const double*>& loads, const DeviceView<double*>& u,
                          const DeviceView<const double*>& fallback, bool warm_start, PreconditionerReuse& reuse,
                          int& iterations, int& setups, bool rethrow = false);

}  // namespace fempd
