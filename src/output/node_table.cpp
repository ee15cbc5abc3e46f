#include "output/node_table.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/mpi_utils.hpp"
#include "kokkos_kernels/cutouts.hpp"
#include "kokkos_kernels/host_vector.hpp"

namespace fempd {

namespace {

template <class T>
std::vector<T> gather_to_root(const std::vector<T>& mine, MPI_Datatype type, MPI_Comm comm) {
  const int size = mpi_size(comm), rank = mpi_rank(comm);
  int count = int(mine.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<T> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      displs[r] = total;
      total += counts[r];
    }
    all.resize(total);
  }
  MPI_Gatherv(mine.data(), count, type, all.data(), counts.data(), displs.data(), type, 0, comm);
  return all;
}

}  // namespace

NodeTable gather_node_table(const Model& model, const NodeFields& in, MPI_Comm comm) {
  const auto &u = in.u, &f = in.f, &loads = in.loads, &reactions = in.reactions, &out_of_balance = in.out_of_balance,
             &damage = in.damage;
  const auto& fixed = in.fixed;
  std::vector<double> x, y, z;
  for (GO n = 0; n < model.owned.count; ++n) {
    x.push_back(model.grid.x(model.owned.first + n));
    y.push_back(model.grid.y(model.owned.first + n));
    if (model.dim() == 3) z.push_back(model.grid.z(model.owned.first + n));
  }
  const auto pd8 = to_host_vector<std::uint8_t>(model.owned_is_pd);
  const std::vector<int> pd(pd8.begin(), pd8.end());
  const auto cutouts = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), model.zones.cutouts.boxes);
  std::vector<int> removed(size_t(model.owned.count), 0);
  for (GO n = 0; n < model.owned.count; ++n)
    removed[size_t(n)] = node_is_removed(cutouts.data(), cutouts.extent(0), model.grid, model.owned.first + n);
  std::vector<int> fx(u.extent(0), 0);
  if (fixed.extent(0) > 0) {
    const auto f8 = to_host_vector<std::uint8_t>(fixed);
    fx.assign(f8.begin(), f8.end());
  }
  NodeTable t;
  t.x = gather_to_root(x, MPI_DOUBLE, comm);
  t.y = gather_to_root(y, MPI_DOUBLE, comm);
  if (model.dim() == 3) t.z = gather_to_root(z, MPI_DOUBLE, comm);
  t.is_pd = gather_to_root(pd, MPI_INT, comm);
  t.removed = gather_to_root(removed, MPI_INT, comm);
  t.u = gather_to_root(to_host_vector<double>(u), MPI_DOUBLE, comm);
  t.f = gather_to_root(to_host_vector<double>(f), MPI_DOUBLE, comm);
  t.reaction = gather_to_root(to_host_vector<double>(reactions), MPI_DOUBLE, comm);
  std::vector<double> ext(u.extent(0), 0.0);
  if (loads.extent(0) > 0) ext = to_host_vector<double>(loads);
  t.external = gather_to_root(ext, MPI_DOUBLE, comm);
  t.out_of_balance = gather_to_root(to_host_vector<double>(out_of_balance), MPI_DOUBLE, comm);
  t.fixed = gather_to_root(fx, MPI_INT, comm);
  t.damage = gather_to_root(to_host_vector<double>(damage), MPI_DOUBLE, comm);
  return t;
}

void ensure_output_dir(const std::string& dir, MPI_Comm comm) {
  int ok = 1;
  std::string why;
  if (mpi_rank(comm) == 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      ok = 0;
      why = ec.message();
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw Error("cannot create the output folder '" + dir + "'" + (why.empty() ? "" : ": " + why));
}

void write_on_root(MPI_Comm comm, const std::function<bool()>& write, const std::string& failure) {
  int ok = mpi_rank(comm) == 0 ? int(write()) : 1;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw Error(failure);
}

void write_node_csv(const RunResult& res, const std::string& dir, MPI_Comm comm) {
  ensure_output_dir(dir, comm);
  const std::string path = dir + "/nodes.csv";
  write_on_root(comm, [&] {
    const NodeTable& t = res.nodes_table;
    const int dim = res.dim;
    std::FILE* out = std::fopen(path.c_str(), "w");
    if (!out) return false;
    {
      const bool cracked = !res.bonds_cut.empty() || res.fracture.has_value();
      std::fprintf(out, dim == 1   ? "node,x,region,u,fx,rx,ox"
                        : dim == 2 ? "node,x,y,region,u,v,fx,fy,rx,ry,ox,oy"
                                   : "node,x,y,z,region,u,v,w,fx,fy,fz,rx,ry,rz,ox,oy,oz");
      std::fprintf(out, cracked ? ",damage\n" : "\n");
      for (size_t n = 0; n < t.x.size(); ++n) {
        std::fprintf(out, "%zu,%.17g", n, t.x[n]);
        if (dim >= 2) std::fprintf(out, ",%.17g", t.y[n]);
        if (dim == 3) std::fprintf(out, ",%.17g", t.z[n]);
        std::fprintf(out, ",%s", t.removed[n] ? "cutout" : t.is_pd[n] ? "pd" : "fem");
        for (int c = 0; c < dim; ++c) std::fprintf(out, ",%.17g", t.u[n * dim + c]);
        for (int c = 0; c < dim; ++c) std::fprintf(out, ",%.17g", t.f[n * dim + c]);
        for (int c = 0; c < dim; ++c) {
          if (t.fixed[n * dim + c]) std::fprintf(out, ",%.17g", t.reaction[n * dim + c]);
          else std::fprintf(out, ",");
        }
        for (int c = 0; c < dim; ++c) std::fprintf(out, ",%.17g", t.out_of_balance[n * dim + c]);
        if (cracked) std::fprintf(out, ",%.17g", t.damage[n]);
        std::fprintf(out, "\n");
      }
    }
    const bool ok = !std::ferror(out);
    return std::fclose(out) == 0 && ok;
  }, "cannot write '" + path + "'");
}

}  // namespace fempd
