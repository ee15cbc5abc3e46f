// What the crack-growth tests (test_fracture.cpp, test_fracture_growth.cpp,
// test_fracture_3d.cpp, the L-panels' test_lpanel.cpp and test_lpanel_3d.cpp) read off
// a run: the coarse centre-cracked plate, fracture mechanics' grip force for its
// crack, where the first bond broke, the stiffness before it
// (also against the finite elements alone), a reaction, and whether two partitions grew
// the same crack.
#pragma once

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <string>
#include <vector>

#include "results/run_result.hpp"
#include "scene/scene.hpp"

namespace fempd::testkit {

// The grip force sigma_c W t of a centre crack 2a in a plate (or slab) of width W and
// thickness t pulled by its ends: sigma_c = sqrt(E G0 / (pi a sec(pi a / W)))
// (plane stress, Feddersen's finite-width factor; independent of nu). The scenes'
// a = 2, W = 10, t = 1, E = 1, G0 = 1e-3 give 0.11347.
inline double centre_crack_grip_force(double a = 2, double W = 10, double t = 1, double E = 1, double G0 = 1e-3) {
  const double pi = 3.14159265358979323846;
  return std::sqrt(E * G0 / (pi * a / std::cos(pi * a / W))) * W * t;
}

// inputs/plate2d_fracture.yaml at dx = 0.2: node rows at y = +-0.1, ..., the PD band
// y in [-0.8, 0.8] (a horizon and a spacing around the crack line: with one horizon
// only, bonds with a FEM end reach s0 as the plate comes apart).
inline SceneOptions coarse_centre_crack() {
  SceneOptions o;
  o.overrides = {"domain.spacing=0.2", "domain.y=[-5.1, 5.1]", "regions.pd=[{x: [-5, 5], y: [-0.8, 0.8]}]",
                 "job.constraints=[{segment: [[-5, 5.1], [5, 5.1]], v: 0.3}, {segment: [[-5, -5.1], [5, -5.1]], v: 0},"
                 " {point: [0, -5.1], u: 0}]"};
  return o;
}

// Scene options that apply load steps 1 .. last of a scene's `steps` equal steps
// (its load factors k / steps), as a list: a run through part of the load.
inline SceneOptions first_load_steps(int last, int steps) {
  SceneOptions o;
  std::string list = "fracture.load_factors=[";
  for (int k = 1; k <= last; ++k) list += (k > 1 ? ", " : "") + std::to_string(double(k) / double(steps));
  o.overrides = {"fracture.load_steps=null", list + "]"};
  return o;
}

// The index of the first load step that broke a bond; history.size() if none did.
inline size_t first_breaking_step(const std::vector<LoadStep>& history) {
  size_t k = 0;
  while (k < history.size() && history[k].broken_step == 0) ++k;
  return k;
}

// The load per load factor of a run's steps before its first bond broke, which must
// all give the same (the model is linear there); 0 if the first step broke bonds.
inline double stiffness_before_breaking(const FractureResult& fr) {
  if (fr.history.empty() || fr.history.front().broken_total > 0) {
    ADD_FAILURE() << "bonds broke in the first load step";
    return 0.0;
  }
  const LoadStep& first = fr.history.front();
  const double stiffness = first.load_measure / first.load_factor;
  for (const LoadStep& s : fr.history) {
    if (s.broken_total > 0) break;
    EXPECT_NEAR(s.load_measure / s.load_factor, stiffness, 1e-8 * stiffness) << "step " << s.step;
  }
  return stiffness;
}

// Component c of the reactions summed over the nodes at (x, y) (every z in 3D), on
// every rank (the node table is rank 0's).
inline double reaction_at(const RunResult& r, double x, double y, int c) {
  const NodeTable& t = r.nodes_table;
  double sum = 0;
  for (size_t n = 0; n < t.x.size(); ++n)
    if (t.x[n] == x && t.y[n] == y) sum += t.reaction[size_t(r.dim) * n + size_t(c)];
  MPI_Bcast(&sum, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return sum;
}

// The stiffness before the first bond broke (stiffness_before_breaking) over the finite
// elements' alone: `fem` is the same scene run with no PD region and no fracture, its
// reaction along y at the pushed node (x, y) (every z in 3D) the load of its load factor
// 1. NaN, with a failure added, if that run did not solve or pushes the wrong way.
inline double stiffness_over_fem(const FractureResult& fr, const RunResult& fem, double x, double y) {
  if (!fem.solve || !fem.solve->converged) {
    ADD_FAILURE() << "the finite elements alone did not solve";
    return NAN;
  }
  const double fem_force = reaction_at(fem, x, y, 1);
  if (!(fem_force > 0)) {
    ADD_FAILURE() << "the finite elements' reaction at (" << x << ", " << y << ") is " << fem_force;
    return NAN;
  }
  return stiffness_before_breaking(fr) / fem_force;
}

// The same crack on two partitions (the run on every rank and on each rank alone): the
// same bonds broken in the same rounds of the same steps, the same PD region, and the
// loads to the solvers' accuracy (each solve stops at a relative residual of 1e-10).
inline void expect_same_crack_path(const RunResult& all, const RunResult& one, long long at_least_broken) {
  ASSERT_TRUE(all.fracture && one.fracture);
  const FractureResult &a = *all.fracture, &b = *one.fracture;
  ASSERT_EQ(a.history.size(), b.history.size());
  EXPECT_GT(a.broken, at_least_broken);
  EXPECT_EQ(a.broken, b.broken);
  EXPECT_EQ(a.growths, b.growths);
  EXPECT_EQ(a.peak_step, b.peak_step);
  EXPECT_NEAR(a.peak_load, b.peak_load, 1e-8 * a.peak_load);
  EXPECT_NEAR(a.dissipated, b.dissipated, 1e-6 * std::fabs(a.dissipated));
  for (size_t k = 0; k < a.history.size(); ++k) {
    const LoadStep &x = a.history[k], &y = b.history[k];
    EXPECT_EQ(x.rounds, y.rounds) << "step " << x.step;
    EXPECT_EQ(x.broken_step, y.broken_step) << "step " << x.step;
    EXPECT_EQ(x.pd_nodes, y.pd_nodes) << "step " << x.step;
    EXPECT_NEAR(x.load_measure, y.load_measure, 1e-8 * a.peak_load) << "step " << x.step;
  }
  EXPECT_EQ(all.broken_bonds, one.broken_bonds);
  EXPECT_EQ(all.max_damage, one.max_damage);
}

}  // namespace fempd::testkit
