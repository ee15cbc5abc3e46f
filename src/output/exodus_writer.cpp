#include "output/exodus_writer.hpp"

#include <exodusII.h>

#include <cstdint>
#include <cstdio>

#include "core/collective.hpp"
#include "core/error.hpp"
#include "core/mpi_utils.hpp"

namespace fempd {

namespace {

std::string last_exodus_error() {
  const char *msg = nullptr, *func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  return msg && *msg ? std::string(": ") + msg : std::string();
}

// Throws (on this rank only: callers run it inside `collectively`).
void check(int status, const std::string& path, const char* what) {
  if (status < 0) throw Error("cannot write the Exodus file '" + brief(path) + "' (" + what + ")" + last_exodus_error());
}

std::vector<std::string> variable_names(int dim) {
  std::vector<std::string> names;
  const char* axes[] = {"_x", "_y", "_z"};
  for (const char* v : NodePiece::kFieldNames)
    for (int c = 0; c < dim; ++c) names.push_back(std::string(v) + axes[c]);
  names.push_back("region");
  names.push_back("damage");
  names.push_back("duplicate");
  return names;
}

}  // namespace

std::vector<std::string> ExodusSeries::file_names(int ranks) {
  if (ranks == 1) return {"fempd.e"};
  // Nemesis spread files: the rank padded to the width of the rank count.
  const int width = int(std::to_string(ranks).size());
  std::vector<std::string> names;
  for (int r = 0; r < ranks; ++r) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "fempd.e.%d.%0*d", ranks, width, r);
    names.push_back(buf);
  }
  return names;
}

ExodusSeries::ExodusSeries(const std::string& dir, const GridDesc& grid, const NodePiece& piece, MPI_Comm comm)
    : comm_(comm), dim_(piece.dim) {
  path_ = dir + "/" + file_names(mpi_size(comm))[mpi_rank(comm)];
  collectively(comm, [&] {
    ex_opts(0);  // errors come back as status codes, reported by fempd
    int comp_ws = 8, io_ws = 8;
    exoid_ = ex_create(path_.c_str(), EX_CLOBBER | EX_LARGE_MODEL | EX_ALL_INT64_API, &comp_ws, &io_ws);
    if (exoid_ < 0) check(exoid_, path_, "create");
    const GO n = piece.num_nodes();
    for (std::size_t c = 0; c < piece.cells.size(); ++c)
      (piece.fem_element(grid, c) ? fem_cells_ : pd_cells_).push_back(GO(c));
    check(ex_put_init(exoid_, "fempd: FEM-PD coupled model", dim_, n, GO(piece.cells.size()), 2, 0, 0), path_, "init");
    check(ex_put_coord(exoid_, piece.x.data(), dim_ >= 2 ? piece.y.data() : nullptr,
                       dim_ == 3 ? piece.z.data() : nullptr),
          path_, "coordinates");
    char x_name[] = "x", y_name[] = "y", z_name[] = "z";
    char* coord_names[] = {x_name, y_name, z_name};
    check(ex_put_coord_names(exoid_, coord_names), path_, "coordinate names");
    std::vector<std::int64_t> ids(n);
    for (GO k = 0; k < n; ++k) ids[k] = piece.first + k + 1;  // Exodus ids are 1-based
    check(ex_put_id_map(exoid_, EX_NODE_MAP, ids.data()), path_, "node ids");

    const int per_cell = piece.cell_node_count();
    const char* type = dim_ == 1 ? "BAR2" : dim_ == 2 ? "QUAD4" : "HEX8";
    const std::vector<GO>* blocks[2] = {&fem_cells_, &pd_cells_};
    const char* block_names[2] = {"fem_elements", "pd_cells"};
    std::vector<std::int64_t> elem_ids;
    for (int b = 0; b < 2; ++b) {
      const std::vector<GO>& cells = *blocks[b];
      check(ex_put_block(exoid_, EX_ELEM_BLOCK, b + 1, type, GO(cells.size()), per_cell, 0, 0, 0), path_, "block");
      check(ex_put_name(exoid_, EX_ELEM_BLOCK, b + 1, block_names[b]), path_, "block name");
      std::vector<std::int64_t> conn;
      conn.reserve(cells.size() * per_cell);
      for (GO c : cells) {
        GO nodes[NodePiece::kMaxCellNodes];
        piece.cell_nodes(grid, std::size_t(c), nodes);
        for (int k = 0; k < per_cell; ++k) conn.push_back(nodes[k] + 1);
        elem_ids.push_back(piece.cells[c] + 1);  // global: the cell's lower-left node
      }
      if (!cells.empty()) check(ex_put_conn(exoid_, EX_ELEM_BLOCK, b + 1, conn.data(), nullptr, nullptr), path_, "connectivity");
    }
    check(ex_put_id_map(exoid_, EX_ELEM_MAP, elem_ids.data()), path_, "element ids");

    const std::vector<std::string> names = variable_names(dim_);
    std::vector<char*> pointers;
    for (const std::string& s : names) pointers.push_back(const_cast<char*>(s.c_str()));
    check(ex_put_variable_param(exoid_, EX_NODAL, int(names.size())), path_, "variables");
    check(ex_put_variable_names(exoid_, EX_NODAL, int(names.size()), pointers.data()), path_, "variable names");
  });
}

void ExodusSeries::write_step(double time, const NodePiece& piece) {
  collectively(comm_, [&] {
    if (exoid_ < 0) throw Error("the Exodus file '" + brief(path_) + "' is closed");
    const int step = steps_ + 1;
    check(ex_put_time(exoid_, step, &time), path_, "time");
    const GO n = piece.num_nodes();
    std::vector<double> values(n);
    int index = 1;
    for (const auto* field : piece.fields())
      for (int c = 0; c < dim_; ++c) {
        for (GO k = 0; k < n; ++k) values[k] = (*field)[k * dim_ + c];
        check(ex_put_var(exoid_, step, EX_NODAL, index++, 1, n, values.data()), path_, "nodal variable");
      }
    for (GO k = 0; k < n; ++k) values[k] = piece.is_pd[k];
    check(ex_put_var(exoid_, step, EX_NODAL, index++, 1, n, values.data()), path_, "region");
    check(ex_put_var(exoid_, step, EX_NODAL, index++, 1, n, piece.damage.data()), path_, "damage");
    for (GO k = 0; k < n; ++k) values[k] = piece.duplicate(k) ? 1.0 : 0.0;
    check(ex_put_var(exoid_, step, EX_NODAL, index++, 1, n, values.data()), path_, "duplicate");
    // On disk after every step: a long history that stops early keeps its steps.
    check(ex_update(exoid_), path_, "flush");
  });
  ++steps_;
}

void ExodusSeries::close() {
  collectively(comm_, [&] {
    if (exoid_ < 0) return;
    const int status = ex_close(exoid_);
    exoid_ = -1;
    check(status, path_, "close");
  });
}

ExodusSeries::~ExodusSeries() {
  if (exoid_ >= 0) ex_close(exoid_);
}

}  // namespace fempd
