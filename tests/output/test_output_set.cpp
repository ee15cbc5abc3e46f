// Output folders hold one run's files or none (src/output/output_set.hpp): stale
// files of an earlier run are gone before the new one works, nothing is visible
// until commit, and summary.json arrives last. (Ghost marks: tests/output/read_with_vtk.py.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "output/output_set.hpp"
#include "test_support.hpp"

using namespace fempd;
namespace fs = std::filesystem;

namespace {

// A fresh folder per test and rank count (the same path on every rank).
std::string folder(const std::string& name) {
  const std::string dir = "build/test_output/" + name + "-np" + std::to_string(mpi_size(testkit::world()));
  if (mpi_rank(testkit::world()) == 0) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  MPI_Barrier(testkit::world());
  return dir;
}

void touch(const std::string& path, const std::string& text = "old\n") {
  if (mpi_rank(testkit::world()) == 0) std::ofstream(path) << text;
  MPI_Barrier(testkit::world());
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult run_into(const std::string& scene, const std::string& dir, std::vector<std::string> sets = {}) {
  SceneOptions o;
  o.overrides = sets;
  RunOptions run;
  run.quiet = true;
  run.out_dir = dir;
  return run_scene(load_scene(scene, o), testkit::world(), run);
}

}  // namespace

TEST(OutputSet, StartRemovesAnEarlierRunsFilesOnly) {
  const std::string dir = folder("stale");
  for (const char* name : {"summary.json", "nodes.csv", "fempd.pvtu", "fempd_0.vtu", "fempd_7.vtu", "fempd.e",
                           "fempd.e.16.03", "fempd.exo", "notes.txt"})
    touch(dir + "/" + name);
  {
    OutputSet set(dir, testkit::world());
    MPI_Barrier(testkit::world());
    EXPECT_FALSE(fs::exists(dir + "/summary.json"));
    EXPECT_FALSE(fs::exists(dir + "/fempd_7.vtu"));
    EXPECT_FALSE(fs::exists(dir + "/nodes.csv"));
    EXPECT_FALSE(fs::exists(dir + "/fempd.e"));
    EXPECT_FALSE(fs::exists(dir + "/fempd.e.16.03"));
    EXPECT_TRUE(fs::exists(dir + "/notes.txt"));  // not fempd's
    EXPECT_TRUE(fs::exists(dir + "/fempd.exo"));  // nor this: fempd writes no such name
    EXPECT_TRUE(fs::is_directory(set.staging()));
    MPI_Barrier(testkit::world());  // before rank 0's destructor removes it
  }
  MPI_Barrier(testkit::world());
  // Destroyed without commit (a failed run): nothing staged is left behind.
  EXPECT_FALSE(fs::exists(dir + "/.fempd-staging"));
}

TEST(OutputSet, CommitMovesTheSetInWithSummaryLast) {
  const std::string dir = folder("commit");
  OutputSet set(dir, testkit::world());
  touch(set.staging() + "/summary.json", "{}\n");
  touch(set.staging() + "/nodes.csv", "node\n");
  EXPECT_FALSE(fs::exists(dir + "/nodes.csv"));  // staged, not yet a result
  MPI_Barrier(testkit::world());
  set.commit({"summary.json", "nodes.csv"});
  MPI_Barrier(testkit::world());
  EXPECT_EQ(read(dir + "/summary.json"), "{}\n");
  EXPECT_EQ(read(dir + "/nodes.csv"), "node\n");
  EXPECT_FALSE(fs::exists(set.staging()));
}

TEST(OutputSet, BadFoldersAreRefusedBeforeAnyWork) {
  const std::string dir = folder("bad");
  touch(dir + "/a_file");
  EXPECT_THROW(OutputSet(dir + "/a_file", testkit::world()), Error);
  EXPECT_THROW(OutputSet("", testkit::world()), Error);
  try {
    OutputSet(dir + "/a_file/below", testkit::world());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the output folder"), std::string::npos) << e.what();
  }
}

TEST(OutputSet, FailedRerunLeavesNoResults) {
  const std::string dir = folder("rerun");
  run_into("inputs/bar1d_static.yaml", dir);
  EXPECT_TRUE(fs::exists(dir + "/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/nodes.csv"));
  // The same folder, a run that fails in its solve: the old results are gone.
  EXPECT_THROW(run_into("inputs/bar1d_static.yaml", dir,
                        {"solver.max_iterations=1", "solver.restart=1", "solver.preconditioner=none"}),
               Error);
  MPI_Barrier(testkit::world());
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/nodes.csv"));
  EXPECT_FALSE(fs::exists(dir + "/.fempd-staging"));
}
