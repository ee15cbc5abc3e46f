// fempd command line: run or validate a scene, under mpirun or alone.
//   fempd run SCENE.yaml [--set key.path=value]... [--case NAME] [--out DIR] [--quiet]
//   fempd validate SCENE.yaml [--set ...] [--case NAME]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "app/run_scene.hpp"
#include "bc/boundary_conditions.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"
#include "model/model.hpp"

namespace {

constexpr const char* kVersion = "0.1.0";

std::string default_out_dir(const fempd::Scene& scene) {
  std::string stem = std::filesystem::path(scene.path).stem().string();
  for (const auto& [param, value] : scene.variants) stem += "-" + value;
  return "out/" + stem;
}

int cli_main(int argc, char** argv, MPI_Comm comm) {
  const int rank = fempd::mpi_rank(comm);
  CLI::App app{"fempd: FEM-peridynamics coupled statics and their out-of-balance forces"};
  app.set_version_flag("--version", kVersion);
  app.require_subcommand(1);

  std::string scene_path, out_dir, case_name;
  std::vector<std::string> overrides;
  bool quiet = false;
  auto add_scene_options = [&](CLI::App* sub) {
    sub->add_option("scene", scene_path, "scene file (YAML)")->required();
    sub->add_option("--set", overrides, "override a scene value: key.path=value (repeatable)");
    sub->add_option("--case", case_name, "shorthand for --set parameters.case=NAME (scenes with case variants)");
  };
  CLI::App* run = app.add_subcommand("run", "run a scene and write summary.json and nodes.csv");
  add_scene_options(run);
  run->add_option("--out", out_dir, "output folder (default: out/<scene>[-<case>])");
  run->add_flag("--quiet", quiet, "print nothing on success");
  CLI::App* validate = app.add_subcommand("validate", "check a scene without running it");
  add_scene_options(validate);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank sees the same arguments; only rank 0 speaks.
    if (rank == 0) return app.exit(e);
    return e.get_exit_code();
  }

  fempd::SceneOptions options;
  options.overrides = overrides;
  options.case_name = case_name;
  const fempd::Scene scene = fempd::load_scene(scene_path, options);
  if (rank == 0)
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "fempd: warning: %s\n", w.c_str());

  if (validate->parsed()) {
    const fempd::Model model = fempd::build_model(scene, comm);
    if (scene.job == fempd::JobType::Static) fempd::build_boundary_conditions(scene, model);
    if (rank == 0)
      std::printf("scene OK: %s%s%s: %dD, %lld nodes (%lld FEM, %lld PD), %s job\n",
                  scene.path.c_str(), scene.variants.empty() ? "" : ", ",
                  scene.variant_label().c_str(), model.dim(), model.num_nodes(), model.fem_nodes,
                  model.pd_nodes,
                  scene.job == fempd::JobType::Static ? "static" : "imposed-displacement");
    return 0;
  }
  fempd::RunOptions run_options;
  run_options.out_dir = out_dir.empty() ? default_out_dir(scene) : out_dir;
  run_options.quiet = quiet;
  run_options.progress = !quiet;
  fempd::run_scene(scene, comm, run_options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fempd::use_huge_pages(argv);
  fempd::Runtime runtime(&argc, &argv);
  const MPI_Comm comm = runtime.comm();
  const int rank = fempd::mpi_rank(comm);
  try {
    return cli_main(argc, argv, comm);
  } catch (const fempd::Error& e) {
    // Collective error: every rank threw it; rank 0 reports it.
    if (rank == 0) std::fprintf(stderr, "fempd: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Unexpected, possibly on one rank only: stop every rank rather than hang.
    std::fprintf(stderr, "fempd: internal error on rank %d: %s\n", rank, e.what());
    std::fflush(stderr);
    MPI_Abort(comm, 3);
  }
  return 3;
}
