// fempd command line: run or validate a scene, under mpirun or alone.
//   fempd run SCENE.yaml [--set key.path=value]... [--case NAME] [--out DIR] [--quiet]
//   fempd validate SCENE.yaml [--set ...] [--case NAME]
#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "app/run_scene.hpp"
#include "bc/boundary_conditions.hpp"
#include "linalg/linear_system.hpp"
#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"
#include "model/model.hpp"
#include "model/resource_estimate.hpp"

namespace {

constexpr const char* kVersion = "0.1.0";

// A folder name from a scene or variant name: anything but letters, digits, '.',
// '_' and '-' becomes '_', and no part is "." or "..", so the default folder stays
// inside out/ whatever the names hold.
std::string safe_name(const std::string& text) {
  std::string out;
  for (unsigned char c : text) out += (std::isalnum(c) || c == '.' || c == '_' || c == '-') ? char(c) : '_';
  if (out.empty() || out.find_first_not_of('.') == std::string::npos) out = "_" + out;
  return out;
}

std::string default_out_dir(const fempd::Scene& scene) {
  std::string stem = safe_name(std::filesystem::path(scene.path).stem().string());
  for (const auto& [param, value] : scene.variants) stem += "-" + safe_name(value);
  return "out/" + stem;
}

int cli_main(int argc, char** argv, MPI_Comm comm) {
  const int rank = fempd::mpi_rank(comm);
  CLI::App app{"fempd: FEM-peridynamics coupled statics and their out-of-balance forces"};
  app.set_version_flag("--version", fempd::build_description(kVersion));
  app.footer("Kokkos options (--kokkos-threads=N, ...) pass through; --kokkos-help lists them.");
  app.require_subcommand(1);

  std::string scene_path, case_name, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  auto add_scene_options = [&](CLI::App* sub) {
    sub->add_option("scene", scene_path, "scene file (YAML)")->required();
    sub->add_option("--set", overrides, "override a scene value: key.path=value (repeatable)");
    sub->add_option("--case", case_name, "shorthand for --set parameters.case=NAME (scenes with case variants)");
  };
  CLI::App* run = app.add_subcommand("run", "run a scene and write summary.json and its result files (docs/output.md)");
  add_scene_options(run);
  CLI::Option* out_option = run->add_option("--out", out_dir, "output folder (default: out/<scene>[-<case>])");
  run->add_flag("--quiet", quiet, "print nothing on success");
  CLI::App* validate = app.add_subcommand("validate", "check a scene without running it");
  add_scene_options(validate);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank sees the same arguments; only rank 0 speaks. Help and version
    // exit 0; every usage error exits 2, like every other error of fempd.
    const int code = rank == 0 ? app.exit(e) : e.get_exit_code();
    return code == 0 ? 0 : 2;
  }
  if (out_option->count() > 0 && out_dir.empty()) throw fempd::Error("--out: the output folder name is empty");

  fempd::SceneOptions options;
  options.overrides = overrides;
  options.case_name = case_name;
  // Rank 0 reads the file (a pipe such as /dev/stdin can be read once) and shares it.
  const std::string text = fempd::share_from_root(comm, [&] { return fempd::read_scene_file(scene_path); });
  const fempd::Scene scene = fempd::load_scene_from_string(text, scene_path, options);
  if (rank == 0)
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "fempd: warning: %s\n", w.c_str());

  if (validate->parsed()) {
    fempd::check_solver_parameters(scene.solver);
    const fempd::ResourceEstimate estimate =
        fempd::estimate_resources(scene, comm, scene.output.csv || scene.output.vtu);
    if (rank == 0) std::printf("estimate: %s\n", estimate.summary().c_str());
    fempd::require_resources(estimate, comm);
    const fempd::Model model = fempd::build_model(scene, comm);
    if (scene.job == fempd::JobType::Static) {
      const fempd::BoundaryConditions bc = fempd::build_boundary_conditions(scene, model);
      const std::string w = fempd::constraint_warning(fempd::constrained_nodes_near_pd(model, bc, comm));
      if (!w.empty() && rank == 0) std::fprintf(stderr, "fempd: warning: %s\n", w.c_str());
    }
    // Whether the cracks fit the regions is decided on the families (model/crack_checks.hpp).
    if (!scene.cracks.empty()) fempd::build_families(model, comm);
    if (rank == 0)
      std::printf("scene OK: %s%s%s: %dD, %lld nodes (%lld FEM, %lld PD), %s job\n",
                  scene.path.c_str(), scene.variants.empty() ? "" : ", ",
                  scene.variant_label().c_str(), model.dim(), model.num_nodes(), model.fem_nodes,
                  model.pd_nodes,
                  scene.job == fempd::JobType::Static ? "static" : "imposed-displacement");
    return 0;
  }
  fempd::RunOptions run_options;
  run_options.out_dir = out_option->count() > 0 ? out_dir : default_out_dir(scene);
  run_options.quiet = quiet;
  run_options.gather_nodes = false;
  run_options.progress = !quiet;
  fempd::run_scene(scene, comm, run_options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fempd::use_huge_pages(argv);
  // Kokkos sees no --help (it would print its own options first); fempd sees no
  // --kokkos-* option (Kokkos takes those).
  std::vector<char*> kokkos_args = fempd::arguments_for_kokkos(argc, argv);
  int kokkos_argc = int(kokkos_args.size()) - 1;
  char** kokkos_argv = kokkos_args.data();
  fempd::Runtime runtime(&kokkos_argc, &kokkos_argv);
  const MPI_Comm comm = runtime.comm();
  const int rank = fempd::mpi_rank(comm);
  std::vector<char*> args;
  bool kokkos_help = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--kokkos-help") kokkos_help = true;
    if (i == 0 || a.rfind("--kokkos-", 0) != 0) args.push_back(argv[i]);
  }
  if (kokkos_help) return 0;  // Kokkos has printed its options
  try {
    return cli_main(int(args.size()), args.data(), comm);
  } catch (const fempd::Error& e) {
    // Errors are collective by contract (core/collective.hpp): every rank threw
    // the same one and rank 0 reports it. Should one slip through on some ranks
    // only, the others wait in a collective that will never complete: this rank
    // then says what happened and ends the job, exit code 2, instead of hanging.
    if (fempd::all_ranks_failed(runtime.error_comm(), 10.0)) {
      if (rank == 0) std::fprintf(stderr, "fempd: error: %s\n", e.what());
      return 2;
    }
    std::fprintf(stderr, "fempd: error (rank %d; the other ranks did not fail with it): %s\n", rank, e.what());
    std::fflush(stderr);
    MPI_Abort(comm, 2);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fempd: out of memory on rank %d (the run needs more than this machine has)\n", rank);
    std::fflush(stderr);
    MPI_Abort(comm, 3);
  } catch (const std::exception& e) {
    // Unexpected, possibly on one rank only: stop every rank rather than hang.
    // Kokkos reports a failed allocation as a runtime_error of its own.
    const std::string what = e.what();
    if (what.find("failed to allocate") != std::string::npos || what.find("Allocation") != std::string::npos)
      std::fprintf(stderr, "fempd: out of memory on rank %d (the run needs more than this machine has): %s\n", rank,
                   fempd::brief(what, 200).c_str());
    else
      std::fprintf(stderr, "fempd: internal error on rank %d: %s\n", rank, fempd::brief(what, 400).c_str());
    std::fflush(stderr);
    MPI_Abort(comm, 3);
  }
  return 3;
}
