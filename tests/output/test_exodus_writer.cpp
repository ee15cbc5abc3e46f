// Exodus II series (src/output/exodus_writer.hpp), read back with the Exodus
// library's own reading API: a hand-made piece written over two steps, and a run's
// files, which together hold every node once with the imposed field's values.
// (tests/output/read_with_vtk.py opens the same kind of files with VTK's reader.)
#include <gtest/gtest.h>

#include <exodusII.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/mpi_utils.hpp"
#include "output/exodus_writer.hpp"
#include "test_support.hpp"

using namespace fempd;
namespace fs = std::filesystem;

namespace {

struct ExodusFile {
  explicit ExodusFile(const std::string& path) {
    int comp_ws = 8, io_ws = 8;
    float version = 0;
    id = ex_open(path.c_str(), EX_READ | EX_ALL_INT64_API, &comp_ws, &io_ws, &version);
  }
  ~ExodusFile() {
    if (id >= 0) ex_close(id);
  }
  int variable(const std::string& name) const {
    int n = 0;
    ex_get_variable_param(id, EX_NODAL, &n);
    for (int v = 1; v <= n; ++v) {
      char buf[MAX_STR_LENGTH + 1] = {};
      ex_get_variable_name(id, EX_NODAL, v, buf);
      if (name == buf) return v;
    }
    return -1;
  }
  std::vector<double> nodal(int step, const std::string& name, std::int64_t n) const {
    std::vector<double> v(n);
    EXPECT_EQ(ex_get_var(id, step, EX_NODAL, variable(name), 1, n, v.data()), 0) << name;
    return v;
  }
  std::int64_t block_size(int block) const {
    char type[MAX_STR_LENGTH + 1] = {};
    std::int64_t entries = 0, per = 0, edges = 0, faces = 0, attrs = 0;
    ex_get_block(id, EX_ELEM_BLOCK, block, type, &entries, &per, &edges, &faces, &attrs);
    return entries;
  }
  int id = -1;
};

std::string rank_folder(const std::string& name) {
  const std::string dir = "build/test_output/" + name + "-np" + std::to_string(mpi_size(testkit::world())) + "-r" +
                          std::to_string(mpi_rank(testkit::world()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(ExodusSeries, TwoStepsReadBack) {
  // A 3 x 2 grid (2 cells) on this rank alone, PD except the left column: the left
  // cell (nodes 0 1 4 3) is a finite element, the right one (1 2 5 4) all PD.
  GridDesc grid;
  grid.dim = 2, grid.nx = 3, grid.ny = 2, grid.dx = 0.5;
  NodePiece p;
  p.dim = 2, p.first = 0, p.owned_end = 4, p.last = 6;  // nodes 4, 5 repeated from a "next rank"
  for (GO g = 0; g < 6; ++g) p.x.push_back(grid.x(g)), p.y.push_back(grid.y(g));
  p.is_pd = {0, 1, 1, 0, 1, 1};
  p.damage = {0, 0.25, 0, 0, 0.5, 0.75};
  p.cells = {0, 1};
  for (auto* v : {&p.u, &p.f, &p.external, &p.reaction, &p.out_of_balance}) v->assign(12, 0.0);
  for (int d = 0; d < 12; ++d) p.u[d] = 0.25 * d, p.out_of_balance[d] = -1.0 * d;
  const std::string dir = rank_folder("exodus_steps");
  {
    ExodusSeries series(dir, grid, p, MPI_COMM_SELF);
    series.write_step(0.5, p);
    for (double& v : p.u) v *= 2;
    series.write_step(1.0, p);
    EXPECT_EQ(series.steps(), 2);
    series.close();
  }
  ExodusFile f(dir + "/fempd.e");
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(ex_inquire_int(f.id, EX_INQ_NODES), 6);
  EXPECT_EQ(ex_inquire_int(f.id, EX_INQ_ELEM), 2);
  EXPECT_EQ(f.block_size(1), 1);  // cell 0: FEM nodes
  EXPECT_EQ(f.block_size(2), 1);  // cell 1: nodes 1, 2, 5, 4, all PD
  ASSERT_EQ(ex_inquire_int(f.id, EX_INQ_TIME), 2);
  double t1 = 0, t2 = 0;
  ex_get_time(f.id, 1, &t1), ex_get_time(f.id, 2, &t2);
  EXPECT_EQ(t1, 0.5);
  EXPECT_EQ(t2, 1.0);
  const auto ux1 = f.nodal(1, "displacement_x", 6), uy2 = f.nodal(2, "displacement_y", 6);
  const auto oy = f.nodal(2, "out_of_balance_y", 6), dup = f.nodal(1, "duplicate", 6);
  const auto phi = f.nodal(2, "damage", 6);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(ux1[k], 0.25 * 2 * k) << k;
    EXPECT_EQ(uy2[k], 0.5 * (2 * k + 1)) << k;
    EXPECT_EQ(oy[k], -1.0 * (2 * k + 1)) << k;
    EXPECT_EQ(dup[k], k >= 4 ? 1.0 : 0.0) << k;
    EXPECT_EQ(phi[k], p.damage[k]) << k;
  }
  std::vector<std::int64_t> ids(6);
  ex_get_id_map(f.id, EX_NODE_MAP, ids.data());
  for (int k = 0; k < 6; ++k) EXPECT_EQ(ids[k], k + 1);
}

TEST(ExodusSeries, RunFilesHoldEveryNodeOnce) {
  // The linear patch field, imposed: u = a (x + y / 2), v = a (0.3 x - y).
  const std::string dir = "build/test_output/exodus_run-np" + std::to_string(mpi_size(testkit::world()));
  RunOptions run;
  run.quiet = true;
  run.out_dir = dir;
  const RunResult r = run_scene(load_scene("inputs/plate2d_patch.yaml"), testkit::world(), run);
  const int rank = mpi_rank(testkit::world()), size = mpi_size(testkit::world());
  ExodusFile f(dir + "/" + ExodusSeries::file_names(size)[rank]);
  ASSERT_GE(f.id, 0);
  const std::int64_t n = ex_inquire_int(f.id, EX_INQ_NODES);
  std::vector<double> x(n), y(n);
  ex_get_coord(f.id, x.data(), y.data(), nullptr);
  const auto u = f.nodal(1, "displacement_x", n), v = f.nodal(1, "displacement_y", n),
             dup = f.nodal(1, "duplicate", n);
  std::vector<std::int64_t> ids(n);
  ex_get_id_map(f.id, EX_NODE_MAP, ids.data());
  const BlockRange own = block_partition(r.nodes, rank, size);
  long long owned = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    EXPECT_NEAR(u[k], 1e-3 * (x[k] + 0.5 * y[k]), 1e-17) << k;
    EXPECT_NEAR(v[k], 1e-3 * (0.3 * x[k] - y[k]), 1e-17) << k;
    const bool mine = ids[k] - 1 >= own.first && ids[k] - 1 < own.first + own.count;
    EXPECT_EQ(dup[k], mine ? 0.0 : 1.0) << k;
    owned += mine;
  }
  long long total = 0, cells = ex_inquire_int(f.id, EX_INQ_ELEM), all_cells = 0;
  MPI_Allreduce(&owned, &total, 1, MPI_LONG_LONG, MPI_SUM, testkit::world());
  MPI_Allreduce(&cells, &all_cells, 1, MPI_LONG_LONG, MPI_SUM, testkit::world());
  EXPECT_EQ(total, r.nodes);
  EXPECT_EQ(all_cells, 40 * 20);
}
