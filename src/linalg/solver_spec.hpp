// How a static scene's system is solved (the scene's `solver` section, docs/scenes.md),
// apart from the scene so that the solvers (src/linalg/) depend on this alone.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>

namespace fempd {

// Relative residuals below this are not reached in double precision in general.
inline constexpr double kRoundOffTolerance = 1e-15;

// The true relative residual a direct solve must reach unless the scene sets
// solver.residual_check (iterative solves: 10 times their tolerance).
inline constexpr double kDirectResidualCheck = 1e-9;

struct SolverSpec {
  enum class Kind { Iterative, Direct } kind = Kind::Iterative;
  std::string method = "GMRES";        // Belos solver name
  std::string preconditioner;            // Ifpack2 name, "MueLu" or "none" (default by dimension)
  std::string direct = "KLU2";         // Amesos2 solver name
  double tolerance = 1e-10;
  int max_iterations = 5000;
  int restart = 200;
  double residual_check = 0;           // accepted true relative residual
  // Called on every rank with a progress line during long solves (rank 0 prints).
  std::function<void(const std::string&)> progress;
  YAML::Node belos, ifpack2, amesos2, muelu;  // passed through to Trilinos
  YAML::Node multigrid;  // fempd's geometric multigrid (src/linalg/precond_geometric.cpp)
};

}  // namespace fempd
