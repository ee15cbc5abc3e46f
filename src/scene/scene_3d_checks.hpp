// What 3D scenes do not do yet (issue #12: state-based PD, the geometric
// preconditioner), refused by the key that asks for it, and 3D bond-based PD's fixed
// Poisson ratio. Called by the scene loader once the
// scene is read; a no-op below 3D.
#pragma once

#include "scene/scene.hpp"

namespace fempd {

// Throws Error naming the key.
void check_3d_scene(const Scene& scene);

}  // namespace fempd
