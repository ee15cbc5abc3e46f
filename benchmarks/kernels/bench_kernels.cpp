// Assembly kernels alone (Kokkos, no MPI or Tpetra): neighbour list, graph, values,
// values-only refill and the ordered product on a 2D all-PD grid, beside a STREAM
// write of the matrix's bytes in the same run. Built in the main build (Debian's
// Serial Kokkos) and against threaded Kokkos builds (kokkos_kernels/standalone/),
// so that threads can be set against MPI ranks (benchmarks/run_threads.sh; the
// ranks' figures come from fempd_bench_assembly on the same grid).
//
// Usage: fempd_bench_kernels [--kokkos-threads=N] [--nodes N] [--m M] [--repeats R] [--csv FILE]
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench_timing.hpp"
#include "kokkos_kernels/coupled_csr.hpp"
#include "kokkos_kernels/ordered_apply.hpp"

using namespace fempd;

namespace {

using bench::median;
using bench::timed_here;

int run(int argc, char** argv) {
  long long nodes = 1000000;
  double m = 3;
  int repeats = 5;
  std::string csv;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string k = argv[a], v = argv[a + 1];
    if (k == "--nodes") nodes = std::stoll(v);
    else if (k == "--m") m = std::stod(v);
    else if (k == "--repeats") repeats = std::max(2, std::stoi(v));
    else if (k == "--csv") csv = v;
    else {
      std::fprintf(stderr, "fempd_bench_kernels: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  GO nx = 1;
  while ((nx + 1) * (nx + 1) <= nodes) ++nx;
  // The grid of fempd_bench_assembly's 2D scene: spacing 1, all PD, moment weights.
  CoupledRowsInput in;
  in.grid.dim = 2;
  in.grid.nx = in.grid.ny = nx;
  in.grid.dx = 1.0;
  in.n0 = 0;
  in.n_owned = nx * nx;
  in.owned_is_pd = DeviceView<std::uint8_t*>("bench::is_pd", in.n_owned);
  Kokkos::deep_copy(in.owned_is_pd, std::uint8_t(1));
  in.stencil = pd::make_stencil(2, m, pd::PartialVolumeRule::HHB, true);
  in.micromodulus = pd::micromodulus_2d(1.0, 1.0, m, pd::PlaneModel::Stress);
  in.node_volume = 1.0;
  in.horizon_ratio = m;
  in.regions.flags = DeviceView<std::uint8_t*>("bench::region_flags", in.grid.num_nodes());  // one rank, all PD
  Kokkos::deep_copy(in.regions.flags, std::uint8_t(1));

  std::vector<double> t_nbr, t_graph, t_values, t_refill, t_apply, t_stream;
  pd::NeighborList families;
  CoupledRows rows;
  DeviceView<double*> stream, x, y;
  size_t matrix_bytes = 0, nnz = 0, bonds = 0;
  for (int r = 0; r <= repeats; ++r) {  // r = 0: first touch of every array, not counted
    const pd::NeighborList old_families = families;
    const double tn = timed_here([&] {
      families = pd::build_neighbor_list(in.grid, 0, in.n_owned, in.owned_is_pd, in.stencil, &old_families);
    });
    in.families = families;
    const CoupledRows old_rows = rows;
    const double tg = timed_here([&] { rows = build_coupled_graph(in, &old_rows); });
    const double tv = timed_here([&] { fill_coupled_rows(in, rows, false); });
    const double tr = timed_here([&] { fill_coupled_rows(in, rows, true); });
    nnz = rows.csr.nnz();
    bonds = families.num_bonds();
    matrix_bytes = rows.csr.row_ptr.extent(0) * sizeof(size_t) + nnz * (sizeof(LO) + sizeof(double));
    const size_t n_stream = matrix_bytes / sizeof(double) + 1;
    if (stream.extent(0) != n_stream) {
      stream = DeviceView<double*>(Kokkos::view_alloc("bench::stream", Kokkos::WithoutInitializing), n_stream);
      x = DeviceView<double*>("bench::x", in.n_owned * 2);
      y = DeviceView<double*>("bench::y", in.n_owned * 2);
      Kokkos::deep_copy(x, 1e-3);
    }
    auto s = stream;
    const double ts = timed_here([&] {
      Kokkos::parallel_for("bench::stream_write", RangePolicy(0, n_stream),
                           KOKKOS_LAMBDA(const size_t i) { s(i) = 1.0 + double(i); });
    });
    const double ta = timed_here([&] { ordered_apply(rows, 2, x, y); });
    if (r == 0) continue;
    t_nbr.push_back(tn);
    t_graph.push_back(tg);
    t_values.push_back(tv);
    t_refill.push_back(tr);
    t_apply.push_back(ta);
    t_stream.push_back(ts);
  }
  const int threads = int(ExecSpace().concurrency());
  const double assembly = median(t_graph) + median(t_values);
  std::printf("%s x %d: nodes %lld m %g bonds %zu nnz %zu | nbr %.4f graph %.4f values %.4f = %.4f s "
              "(%.2f x stream %.4f) refill %.4f apply %.4f\n",
              ExecSpace::name(), threads, (long long)in.n_owned, m, bonds, nnz, median(t_nbr), median(t_graph),
              median(t_values), assembly, assembly / median(t_stream), median(t_stream), median(t_refill),
              median(t_apply));
  if (!csv.empty()) {
    std::ofstream out(csv, std::ios::app);
    if (out.tellp() == 0)
      out << "backend,threads,ranks,nodes,m,bonds,nnz,matrix_bytes,neighbors_s,graph_s,values_s,refill_s,apply_s,"
             "stream_s\n";
    out << ExecSpace::name() << "," << threads << ",1," << in.n_owned << "," << m << "," << bonds << "," << nnz
        << "," << matrix_bytes << "," << median(t_nbr) << "," << median(t_graph) << "," << median(t_values) << ","
        << median(t_refill) << "," << median(t_apply) << "," << median(t_stream) << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);
  int status = 0;
  try {
    status = run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fempd_bench_kernels: %s\n", e.what());
    status = 1;
  }
  Kokkos::finalize();
  return status;
}
