#include "scene/scene_3d_checks.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "scene/scene_text.hpp"

namespace fempd {

void check_3d_scene(const Scene& scene) {
  if (scene.domain.dim != 3) return;
  auto refuse = [](const std::string& key, const std::string& why) {
    throw Error("scene key '" + key + "': " + why + " (issue #12)");
  };
  if (scene.job == JobType::Static && scene.solver.kind == SolverSpec::Kind::Iterative &&
      lower(scene.solver.preconditioner) == "geometric")
    refuse("solver.preconditioner", "the geometric hierarchy coarsens 2D grids; use MueLu (the 3D default)");
  // Bond-based PD in 3D has nu = 1/4 whatever the scene says (docs/theory.md,
  // "Peridynamics"): with another nu the FEM and PD regions would be two materials.
  // State-based PD (peridynamics.model: lps) takes any nu.
  const bool has_pd = !scene.pd_regions.empty() && scene.peridynamics &&
                      scene.peridynamics->model == PeridynamicsSpec::Model::Bond;
  constexpr double same_nu = 1e-9;  // 0.25 typed in full
  if (has_pd && std::fabs(scene.material.nu - 0.25) > same_nu)
    throw Error("scene key 'material.nu': bond-based PD in 3D has nu = 1/4, got " + format_number(scene.material.nu) +
                "; set material.nu: 0.25 (the finite elements take it too), or peridynamics.model: lps for any nu");
}

}  // namespace fempd
