// Stress tier: conditioning. Dense 2-norm condition numbers (LAPACK SVD of the
// free-dof block) of the FEM, PD and coupled operators versus N and m; a modulus
// contrast up to 1e12 between two regions (condition number, what the solvers
// reach, the round-off floor, the error against the exact solution); and GMRES
// iterations versus N for each preconditioner. Tables go to build/stress/conditioning.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "dense_spectrum.hpp"
#include "test_support.hpp"

using namespace fempd;

namespace {

bool root() { return mpi_rank(MPI_COMM_WORLD) == 0; }

std::ofstream& table() {
  static std::ofstream out("build/stress/conditioning.md");
  return out;
}

void row(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void row(const char* fmt, ...) {
  if (!root()) return;
  char line[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(line, sizeof line, fmt, args);
  va_end(args);
  table() << line;
  table().flush();
}

struct Conditioning {
  long long free_dofs = 0;
  double kappa = 0, smax = 0, smin = 0;
  RunResult run;
};

// Condition number of the free-dof block of the scene's coupled matrix (the same
// on every rank), and the run itself.
Conditioning condition_of(const std::string& path, std::vector<std::string> sets) {
  sets.push_back("output.csv=false");
  sets.push_back("output.vtu=false");
  SceneOptions o;
  o.overrides = sets;
  const Scene scene = load_scene(path, o);
  Conditioning c;
  RunOptions quiet;
  quiet.quiet = true;
  c.run = run_scene(scene, MPI_COMM_WORLD, quiet);
  const Model model = build_model(scene, MPI_COMM_WORLD);
  const auto K = testkit::gather_matrix(assemble_rows(model, MPI_COMM_WORLD).rows, model.dim(), MPI_COMM_WORLD);
  double out[3] = {0, 0, 0};
  if (root()) {
    const auto s = testkit::free_block_singular_values(K, c.run.nodes_table.fixed);
    out[0] = double(s.size());
    out[1] = s.front();
    out[2] = s.back();
  }
  MPI_Bcast(out, 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  c.free_dofs = (long long)out[0];
  c.smax = out[1];
  c.smin = out[2];
  c.kappa = out[1] / out[2];
  return c;
}

const char* kBar = "inputs/bar1d_static.yaml";
const char* kPlate = "inputs/plate2d_table1.yaml";
const char* kLayered = "inputs/bar1d_layered.yaml";

}  // namespace

TEST(StressConditioning, VersusNAtFixedHorizonRatio) {
  row("| model | nodes | free dofs | sigma_max | sigma_min | kappa_2 | ratio to previous |\n"
      "|---|---|---|---|---|---|---|\n");
  // 1D bar fixed at x = 0, m = 3. FEM: K_ff = (EA/h) T, T tridiagonal (-1, 2, -1)
  // with last diagonal 1, eigenvalues 4 sin^2((2k - 1) pi / (2 (2n + 1))).
  for (const char* model : {"fem", "pd", "coupled"}) {
    double prev = 0;
    for (int nodes : {51, 101, 201, 401, 801}) {
      std::vector<std::string> sets = {"domain.spacing=" + std::to_string(1.0 / (nodes - 1))};
      if (std::string(model) == "fem") sets.push_back("regions.pd=[]");
      if (std::string(model) == "pd") sets.push_back("regions.pd=all");
      const Conditioning c = condition_of(kBar, sets);
      if (std::string(model) == "fem") {
        const int n = nodes - 1;
        const double t = M_PI / (2.0 * (2 * n + 1));
        const double exact = std::pow(std::sin((2 * n - 1) * t) / std::sin(t), 2);
        EXPECT_NEAR(c.kappa / exact, 1.0, 1e-9) << nodes;
      }
      // kappa ~ N^2 at fixed m: 4 per doubling (the finest pairs).
      if (prev > 0 && nodes >= 401) {
        EXPECT_NEAR(c.kappa / prev, 4.0, 0.1) << model << " " << nodes;
      }
      row("| 1D %s | %d | %lld | %.4e | %.4e | %.4e | %s |\n", model, nodes, c.free_dofs, c.smax, c.smin, c.kappa,
          prev > 0 ? std::to_string(c.kappa / prev).c_str() : "");
      prev = c.kappa;
    }
  }
  // 2D Table 1 plate (three point supports), m = 3: dx = 10, 5, 2.5.
  double fem_kappa = 0, pd_kappa = 0;
  for (const char* model : {"fem", "pd", "coupled"}) {
    double prev = 0;
    for (double dx : {10.0, 5.0, 2.5}) {
      const Conditioning c =
          condition_of(kPlate, {std::string("parameters.model=") + model, "domain.spacing=" + std::to_string(dx)});
      if (prev > 0 && dx == 2.5) {
        EXPECT_NEAR(c.kappa / prev, 4.0, 0.6) << model;  // kappa ~ 1 / h^2
      }
      if (dx == 2.5 && std::string(model) == "fem") fem_kappa = c.kappa;
      if (dx == 2.5 && std::string(model) == "pd") pd_kappa = c.kappa;
      // The coupling costs nothing in conditioning: within 2x of the worse of FEM and PD.
      if (dx == 2.5 && std::string(model) == "coupled") {
        EXPECT_LT(c.kappa, 2 * std::max(fem_kappa, pd_kappa));
      }
      row("| 2D plate %s | %lld | %lld | %.4e | %.4e | %.4e | %s |\n", model, c.run.nodes, c.free_dofs, c.smax,
          c.smin, c.kappa, prev > 0 ? std::to_string(c.kappa / prev).c_str() : "");
      prev = c.kappa;
    }
  }
  row("\n");
}

TEST(StressConditioning, VersusHorizonRatio) {
  row("| model | m | free dofs | bonds | kappa_2 | kappa_2 / kappa_2(FEM) |\n|---|---|---|---|---|---|\n");
  const double fem1 = condition_of(kBar, {"domain.spacing=0.005", "regions.pd=[]"}).kappa;
  const double fem2 = condition_of(kPlate, {"parameters.model=fem", "domain.spacing=2.5"}).kappa;
  for (const char* model : {"pd", "coupled"})
    for (const char* m : {"1", "1.5", "2", "3", "4", "6", "8", "10"}) {
      std::vector<std::string> sets = {"domain.spacing=0.005", std::string("peridynamics.m=") + m};
      if (std::string(model) == "pd") sets.push_back("regions.pd=all");
      const Conditioning c = condition_of(kBar, sets);
      EXPECT_TRUE(std::isfinite(c.kappa) && c.kappa > 0);
      row("| 1D %s, 201 nodes | %s | %lld | %lld | %.4e | %.3f |\n", model, m, c.free_dofs, c.run.bonds, c.kappa,
          c.kappa / fem1);
    }
  for (const char* model : {"pd", "coupled"})
    for (const char* m : {"1.5", "2", "3", "4", "5"}) {
      const Conditioning c = condition_of(kPlate, {std::string("parameters.model=") + model, "domain.spacing=2.5",
                                                   std::string("peridynamics.m=") + m});
      row("| 2D plate %s, 561 nodes | %s | %lld | %lld | %.4e | %.3f |\n", model, m, c.free_dofs, c.run.bonds,
          c.kappa, c.kappa / fem2);
    }
  row("\n");
}

// Runs f(); returns false (and expects the message) when fempd refuses the system
// as numerically singular.
template <class F>
bool unless_singular(F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("numerically singular"), std::string::npos) << e.what();
    return false;
  }
}

TEST(StressConditioning, ModulusContrastBetweenTwoRegions) {
  // The layered bar (E = 1 | E = s across x = 0.5, inside the PD region): exact
  // series solution u(x) = x, then 0.5 + (x - 0.5) / s.
  row("| contrast s | kappa_2 | solver | true rel. residual | backward error | round-off floor | e_r | "
      "max abs(u - exact) / u(1) |\n|---|---|---|---|---|---|---|---|\n");
  for (double s : {1.0, 1e2, 1e4, 1e6, 1e8, 1e10, 1e12}) {
    const std::string cs = "parameters.contrast=" + std::to_string(s);
    double kappa = 0;
    // The dense kappa needs the run's fixed dofs: from a direct run that may be refused.
    for (const char* solver : {"direct", "iterative"}) {
      Conditioning c;
      const bool solved = unless_singular([&] {
        c = condition_of(kLayered, {cs, std::string("solver.type=") + solver, "solver.preconditioner=RILUK",
                                    "solver.tolerance=1e-12"});
      });
      if (!solved) {
        EXPECT_GE(s, 1e12) << solver;  // refused only past double precision
        row("| %.0e | | %s | refused: numerically singular (round-off floor > 1e-3) | | | | |\n", s, solver);
        continue;
      }
      kappa = c.kappa;
      const SolveReport& r = *c.run.solve;
      double err = 0;
      const double u1 = 0.5 + 0.5 / s;
      if (root())
        for (size_t n = 0; n < c.run.nodes_table.x.size(); ++n) {
          const double x = c.run.nodes_table.x[n];
          err = std::max(err, std::fabs(c.run.nodes_table.u[n] - (x <= 0.5 ? x : 0.5 + (x - 0.5) / s)) / u1);
        }
      // The error stays within a small multiple of the floor the run reports.
      if (root()) {
        EXPECT_LT(err, 4 * r.round_off_floor + 1e-14) << s << " " << solver;
      }
      EXPECT_LT(std::fabs(c.run.equilibrium.e_r[0]), 4 * r.round_off_floor + 1e-14) << s << " " << solver;
      row("| %.0e | %.3e | %s | %.2e | %.1e | %.1e | %.2e | %.2e |\n", s, kappa, r.method.c_str(),
          r.relative_residual, r.backward_error, r.round_off_floor, c.run.equilibrium.e_r[0], err);
    }
  }
  row("\n");
  // 2D: the Table 1 plate (coupled, dx = 1) with a zone of modulus s straddling
  // the PD box's lower-left corner; GMRES + MueLu against the direct solve.
  row("| contrast s | GMRES + MueLu iterations | true rel. residual | backward error | round-off floor | e_r (GMRES) | "
      "e_r (KLU2) | max abs(u_GMRES - u_KLU2) / max abs(u) |\n|---|---|---|---|---|---|---|---|\n");
  for (double s : {1e-4, 1.0, 1e2, 1e4, 1e6, 1e8, 1e10, 1e12}) {
    const std::string zone = "material.zones=[{x: [20, 40], y: [0, 20], E: " + std::to_string(s) + "}]";
    SceneOptions o;
    o.overrides = {zone, "output.csv=false", "output.vtu=false"};
    RunResult direct, gmres;
    bool solved = unless_singular([&] { direct = testkit::run_file_quiet(kPlate, o); });
    o.overrides.insert(o.overrides.end(), {"solver.type=iterative", "solver.preconditioner=MueLu",
                                           "solver.tolerance=1e-10", "solver.max_iterations=2000"});
    solved = unless_singular([&] { gmres = testkit::run_file_quiet(kPlate, o); }) && solved;
    if (!solved) {
      EXPECT_GE(s, 1e10);
      row("| %.0e | refused: numerically singular (round-off floor > 1e-3) | | | | | | |\n", s);
      continue;
    }
    double diff = 0, umax = 0;
    if (root())
      for (size_t d = 0; d < direct.nodes_table.u.size(); ++d) {
        diff = std::max(diff, std::fabs(gmres.nodes_table.u[d] - direct.nodes_table.u[d]));
        umax = std::max(umax, std::fabs(direct.nodes_table.u[d]));
      }
    const SolveReport& r = *gmres.solve;
    // The two solvers agree to what GMRES's residual allows (a soft zone amplifies
    // it: kappa x residual) or to the floor the run reports.
    if (root()) {
      EXPECT_LT(diff / umax, 1e3 * r.relative_residual + 100 * r.round_off_floor) << s;
    }
    row("| %.0e | %d | %.2e | %.1e | %.1e | %.4e | %.4e | %.2e |\n", s, r.iterations, r.relative_residual,
        r.backward_error, r.round_off_floor, gmres.equilibrium.e_r[1], direct.equilibrium.e_r[1], diff / umax);
  }
  row("\n");
}

TEST(StressConditioning, GmresIterationsVersusNPerPreconditioner) {
  // Ifpack2's defaults make RELAXATION (one Jacobi sweep) and CHEBYSHEV (degree 1)
  // both a scaled diagonal, so GMRES builds the same Krylov space: SGS and degree
  // 3 are what a user would pick instead.
  struct Preconditioner {
    const char* label;
    const char* name;
    const char* ifpack2;
  };
  const Preconditioner precs[] = {{"MueLu (SA, rigid-body modes)", "MueLu", "{}"},
                                  {"RILUK (level 0)", "RILUK", "{}"},
                                  {"RELAXATION (Jacobi, default)", "RELAXATION", "{}"},
                                  {"RELAXATION (symmetric Gauss-Seidel)", "RELAXATION",
                                   "{\"relaxation: type\": \"Symmetric Gauss-Seidel\"}"},
                                  {"CHEBYSHEV (degree 3)", "CHEBYSHEV", "{\"chebyshev: degree\": 3}"},
                                  {"none", "none", "{}"}};
  row("| preconditioner | dofs | GMRES iterations | true rel. residual | converged to 1e-8 |\n|---|---|---|---|---|\n");
  for (const Preconditioner& p : precs)
    for (double dx : {2.0, 1.0, 0.5}) {
      SceneOptions o;
      o.overrides = {"parameters.model=coupled", "solver.type=iterative", std::string("solver.preconditioner=") + p.name,
                     std::string("solver.ifpack2=") + p.ifpack2, "solver.tolerance=1e-8", "solver.max_iterations=3000",
                     "solver.residual_check=1", "domain.spacing=" + std::to_string(dx), "output.csv=false",
                     "output.vtu=false"};
      const RunResult r = testkit::run_file_quiet(kPlate, o);
      const bool converged = r.solve->relative_residual <= 2e-8;
      if (std::string(p.name) == "MueLu") {
        EXPECT_TRUE(converged) << dx;
      }
      row("| %s | %lld | %d | %.2e | %s |\n", p.label, r.dofs, r.solve->iterations, r.solve->relative_residual,
          converged ? "yes" : "no (3000 iterations)");
    }
  row("\n");
}
