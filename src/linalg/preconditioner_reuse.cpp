#include "linalg/preconditioner_reuse.hpp"

#include "core/error.hpp"

namespace fempd {

SolveReport solve_reusing(const LinearSystem& system, const SolverSpec& spec,
                          const DeviceView<const std::uint8_t*>& fixed, const DeviceView<const double*>& value,
                          const DeviceView<const double*>& loads, const DeviceView<double*>& u,
                          const DeviceView<const double*>& fallback, bool warm_start, PreconditionerReuse& reuse,
                          int& iterations, int& setups, bool rethrow) {
  SolveOptions options;
  options.warm_start = warm_start;
  options.reuse_preconditioner = reuse.fresh_iterations >= 0 && !reuse.rebuild;
  options.keep_preconditioner = true;
  SolveReport report;
  auto attempt = [&] {
    try {
      report = system.solve(spec, fixed, value, loads, u, options);
    } catch (const Error& e) {
      if (rethrow) throw;
      report = SolveReport{};
      report.converged = false;
      report.preconditioner_reused = options.reuse_preconditioner;
      report.solver_status = e.what();
    }
    iterations += report.iterations;
    if (!report.preconditioner_reused) ++setups;
  };
  attempt();
  if (!report.converged && report.preconditioner_reused) {
    Kokkos::deep_copy(u, fallback);
    options.reuse_preconditioner = false;
    attempt();
  }
  reuse.rebuild = false;
  if (!report.preconditioner_reused) reuse.fresh_iterations = report.iterations;
  else if (report.iterations > 2 * reuse.fresh_iterations + 10) reuse.rebuild = true;
  return report;
}

}  // namespace fempd
