// Assembly benchmark: time per phase against the horizon ratio m, beside a STREAM
// write of the same bytes measured in the same run, and the naive Tpetra fill.
//
//   mpirun -np 2 build/bin/fempd_bench_assembly --dim 2 --nodes 1000000 --m 1,2,3 --repeats 5 (--dim 1, 2, 3)
//     --naive-m 3 --csv out.csv          (one command line)
//
// All-PD grids (the heaviest rows). Phases (each a median over repeats, max over
// ranks): neighbours (families, with the bonds' factors where zones need them, as
// build_families makes them), graph (column layout + row pointers + storage),
// values (fill), tpetra (maps + CrsMatrix from the arrays + expertStaticFillComplete),
// refill (values only, in place). The first repetition writes fresh memory ("cold",
// reported apart: on this VM first-touch runs at ~0.4 GB/s, faster with the huge
// pages fempd asks for); later ones recycle the arrays of the one before.
// --set key=value (repeatable) overrides the benchmark scene, e.g.
//   --set "material.zones=[{x: [200, 600], y: [100, 500], E: 1e3}]"
//   --set peridynamics.model=lps   (state-based rows: graph and values in one phase)
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kokkos_kernels/cell_list.hpp"
#include "core/mpi_utils.hpp"
#include "core/runtime.hpp"
#include "linalg/linear_system.hpp"
#include "kokkos_kernels/lps_rows.hpp"
#include "model/model.hpp"
#include "bench_ranks.hpp"
#include "naive_assembly.hpp"

using namespace fempd;

namespace {

struct Options {
  int dim = 2;
  long long nodes = 1000000;
  std::vector<double> m = {3};
  int repeats = 5;
  std::vector<double> naive_m;  // m values at which the naive fill is timed too
  std::string csv;
  std::vector<std::string> sets;  // --set key=value on the benchmark scene (e.g. material.zones)
};

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

using bench::median;
using bench::timed;

// A STREAM-like write of `bytes` with a Kokkos kernel into `buffer` (resized as needed).
double stream_write(MPI_Comm comm, DeviceView<double*>& buffer, size_t bytes, bool fresh) {
  const size_t n = bytes / sizeof(double) + 1;
  if (fresh || buffer.extent(0) != n)
    buffer = DeviceView<double*>(Kokkos::view_alloc("bench::stream", Kokkos::WithoutInitializing), n);
  auto b = buffer;
  return timed(comm, [&] {
    Kokkos::parallel_for("bench::stream_write", RangePolicy(0, n), KOKKOS_LAMBDA(const size_t i) { b(i) = 1.0 + double(i); });
  });
}

std::string scene_yaml(int dim, long long nodes) {
  std::ostringstream y;
  if (dim == 1) {
    y << "domain: {dimension: 1, x: [0, " << nodes - 1 << "], spacing: 1}\nmaterial: {E: 1}\n";
  } else if (dim == 3) {  // the largest cube of at most `nodes` nodes; nu = 1/4, 3D bond-based PD's
    long long nx = 1;
    while ((nx + 1) * (nx + 1) * (nx + 1) <= nodes) ++nx;
    y << "domain: {dimension: 3, x: [0, " << nx - 1 << "], y: [0, " << nx - 1 << "], z: [0, " << nx - 1
      << "], spacing: 1}\nmaterial: {E: 1, nu: 0.25}\n";
  } else {
    long long nx = 1;
    while ((nx + 1) * (nx + 1) <= nodes) ++nx;
    y << "domain: {dimension: 2, x: [0, " << nx - 1 << "], y: [0, " << nx - 1 << "], spacing: 1}\n"
      << "material: {E: 1}\n";
  }
  y << "regions: {pd: all}\nperidynamics: {m: 3}\njob: {type: imposed_displacement, displacement: {u: x}}\n";
  return y.str();
}

}  // namespace

int main(int argc, char** argv) {
  use_huge_pages(argv);
  Runtime runtime(&argc, &argv);
  const MPI_Comm comm = runtime.comm();
  const int rank = mpi_rank(comm);

  Options opt;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--dim") {
      opt.dim = std::stoi(v);
      if (opt.dim < 1 || opt.dim > 3) {
        if (rank == 0) std::fprintf(stderr, "fempd_bench_assembly: --dim must be 1, 2 or 3, got %s\n", v.c_str());
        return 2;
      }
    }
    else if (k == "--nodes") opt.nodes = std::stoll(v);
    else if (k == "--m") opt.m = parse_list(v);
    else if (k == "--repeats") opt.repeats = std::max(2, std::stoi(v));
    else if (k == "--naive-m") opt.naive_m = parse_list(v);
    else if (k == "--csv") opt.csv = v;
    else if (k == "--set") opt.sets.push_back(v);
    else {
      if (rank == 0) std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::ofstream csv;
  if (rank == 0 && !opt.csv.empty()) {
    csv.open(opt.csv, std::ios::app);
    if (csv.tellp() == 0)
      csv << "dim,ranks,nodes,m,bonds,nnz,matrix_bytes,neighbor_bytes,neighbors_s,graph_s,values_s,"
             "tpetra_s,assembly_s,refill_s,naive_s,stream_matrix_s,stream_neighbors_s,"
             "cold_assembly_s,cold_stream_s,assembly_gbps,assembly_over_stream,"
             "neighbors_over_stream,refill_over_stream,naive_over_assembly,cell_list_s,cell_list_over_stencil\n";
  }

  for (double m : opt.m) {
    SceneOptions so;
    so.overrides = {"peridynamics.m=" + std::to_string(m)};
    so.overrides.insert(so.overrides.end(), opt.sets.begin(), opt.sets.end());
    const Scene scene = load_scene_from_string(scene_yaml(opt.dim, opt.nodes), "<bench>", so);
    const Model model = build_model(scene, comm);
    const auto stencil = pd::make_stencil(model.dim(), model.m, model.rule);
    std::vector<double> t_nbr, t_graph, t_values, t_tpetra, t_refill, t_stream, t_stream_nbr, t_cells;
    // The general point-set path (cell list) on the same points, for comparison.
    DeviceView<double* [2]> points("bench::points", model.num_nodes());
    {
      const GridDesc grid = model.grid;
      Kokkos::parallel_for("bench::points", RangePolicy(0, model.num_nodes()), KOKKOS_LAMBDA(const GO g) {
        points(g, 0) = grid.x(g);
        points(g, 1) = grid.y(g);
      });
    }
    double cold_assembly = 0, cold_stream = 0, naive = 0;
    long long nnz = 0, bonds = 0, matrix_bytes = 0, nbr_bytes = 0;
    DeviceView<double*> stream_buffer, stream_nbr_buffer;
    pd::NeighborList families;
    CoupledRows rows;
    std::unique_ptr<LinearSystem> system;
    for (int r = 0; r <= opt.repeats; ++r) {
      const bool cold = r == 0;
      system.reset();  // the matrix lets go of the arrays the next build recycles
      const pd::NeighborList old_families = families;
      const double tn = timed(comm, [&] {
        families = pd::build_neighbor_list(model.grid, model.owned.first, model.owned.count,
                                           model.owned_is_pd, stencil, &old_families);
        // The bonds' factors as a run has them (material zones; empty, and free, without).
        families.factor = bond_factors_of(model, families);
      });
      Families timed_families;  // the families just built, as a run has them
      timed_families.list = families;
      timed_families.stencil = stencil;
      const CoupledRowsInput in = rows_input(model, timed_families);
      const CoupledRows old_rows = rows;
      double tg = 0, tv = 0, tr = 0;
      if (model.state_based()) {
        // State-based rows are timed in one go, which builds their pre-pass once
        // (kokkos_kernels/pd_models.hpp; the graph and the fill apart would build it
        // twice): the whole of it is reported as the values phase.
        tv = timed(comm, [&] { rows = assemble_coupled_rows(in, &old_rows); });
      } else {
        tg = timed(comm, [&] { rows = build_coupled_graph(in, &old_rows); });
        tv = timed(comm, [&] { fill_coupled_rows(in, rows, false); });
      }
      const double tt = timed(comm, [&] {
        system = std::make_unique<LinearSystem>(comm, model.dim(), model.num_nodes(), rows);
      });
      tr = timed(comm, [&] { fill_coupled_rows(in, rows, true); });
      const size_t local_matrix = rows.csr.row_ptr.extent(0) * sizeof(size_t) +
                                  rows.csr.col.extent(0) * sizeof(LO) + rows.csr.val.extent(0) * sizeof(double);
      const size_t local_nbr = families.offsets.extent(0) * sizeof(size_t) +
                               families.neighbor.extent(0) * (sizeof(GO) + sizeof(int));
      const double ts = stream_write(comm, stream_buffer, local_matrix, cold);
      const double tsn = stream_write(comm, stream_nbr_buffer, local_nbr, cold);
      if (cold) {
        cold_assembly = tg + tv + tt;
        cold_stream = ts;
        nnz = system->global_nnz();
        bonds = sum_over_ranks((long long)families.num_bonds(), comm);
        matrix_bytes = sum_over_ranks((long long)local_matrix, comm);
        nbr_bytes = sum_over_ranks((long long)local_nbr, comm);
        if (std::find(opt.naive_m.begin(), opt.naive_m.end(), m) != opt.naive_m.end())
          naive = bench::naive_insert_assembly(comm, rows, model.dim(), model.num_nodes());
        continue;
      }
      // The point-set path takes 1D and 2D points (neighbor_list.hpp): 0 in 3D.
      if (model.dim() < 3)
        t_cells.push_back(timed(comm, [&] {
          pd::build_neighbor_list_cells(model.dim(), points, model.owned.first, model.owned.count,
                                        model.owned_is_pd, model.grid.dx, model.m, model.rule);
        }));
      t_nbr.push_back(tn);
      t_graph.push_back(tg);
      t_values.push_back(tv);
      t_tpetra.push_back(tt);
      t_refill.push_back(tr);
      t_stream.push_back(ts);
      t_stream_nbr.push_back(tsn);
    }
    const double asm_s = median(t_graph) + median(t_values) + median(t_tpetra);
    const double stream = median(t_stream), stream_nbr = median(t_stream_nbr);
    if (rank == 0) {
      std::printf("dim %d ranks %d nodes %lld m %.3g: bonds %lld nnz %lld | nbr %.4f graph %.4f values %.4f "
                  "tpetra %.4f = assembly %.4f s (%.2f x stream %.4f) refill %.4f | cold %.3f (stream %.3f) | naive %.3f | cell list %.4f\n",
                  opt.dim, mpi_size(comm), model.num_nodes(), m, bonds, nnz, median(t_nbr), median(t_graph),
                  median(t_values), median(t_tpetra), asm_s, asm_s / stream, stream, median(t_refill),
                  cold_assembly, cold_stream, naive, median(t_cells));
      if (csv.is_open())
        csv << opt.dim << "," << mpi_size(comm) << "," << model.num_nodes() << "," << m << "," << bonds << ","
            << nnz << "," << matrix_bytes << "," << nbr_bytes << "," << median(t_nbr) << "," << median(t_graph)
            << "," << median(t_values) << "," << median(t_tpetra) << "," << asm_s << "," << median(t_refill)
            << "," << naive << "," << stream << "," << stream_nbr << "," << cold_assembly << "," << cold_stream
            << "," << matrix_bytes / asm_s / 1e9 << "," << asm_s / stream << "," << median(t_nbr) / stream_nbr
            << "," << median(t_refill) / stream << "," << (naive > 0 ? naive / asm_s : 0.0) << ","
            << median(t_cells) << "," << median(t_cells) / median(t_nbr) << "\n";
    }
  }
  return 0;
}
