// Kernel-level microbenchmarks (Google Benchmark), one process, one rank:
//   build/bin/fempd_micro_kernels [--benchmark_filter=...]
// Whole runs are timed as processes by the other scripts; these isolate kernels.
#include <benchmark/benchmark.h>

#include <memory>

#include "kokkos_kernels/cell_list.hpp"
#include "core/runtime.hpp"
#include "linalg/linear_system.hpp"
#include "kokkos_kernels/matrix_free.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"
#include "kokkos_kernels/ordered_apply.hpp"

using namespace fempd;

namespace {

// An all-PD plate of about n nodes with horizon ratio 3, and its rows.
struct Plate {
  Model model;
  Families families;
  CoupledRowsInput input;
  explicit Plate(long long n) {
    long long side = 2;
    while ((side + 1) * (side + 1) <= n) ++side;
    const std::string yaml = "domain: {dimension: 2, x: [0, " + std::to_string(side - 1) + "], y: [0, " +
                             std::to_string(side - 1) + "], spacing: 1}\nmaterial: {E: 1}\n" +
                             "regions: {pd: all}\nperidynamics: {m: 3}\n" +
                             "job: {type: imposed_displacement, displacement: {u: x}}\n";
    model = build_model(load_scene_from_string(yaml, "<micro>"), MPI_COMM_SELF);
    families = build_families(model, MPI_COMM_SELF);
    input = rows_input(model, families);
  }
};

void BM_PartialVolumeAC(benchmark::State& state) {
  for (auto _ : state) {
    double sum = 0;
    for (int dj = -4; dj <= 4; ++dj)
      for (int di = -4; di <= 4; ++di) sum += pd::partial_volume(pd::PartialVolumeRule::AnalyticArea, 2, di, dj, 3.0);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_PartialVolumeAC);

void BM_NeighborsStencil(benchmark::State& state) {
  Plate p(state.range(0));
  for (auto _ : state) {
    auto list = pd::build_neighbor_list(p.model.grid, 0, p.model.owned.count, p.model.owned_is_pd, p.families.stencil,
                                        &p.families.list);
    Kokkos::fence();
    benchmark::DoNotOptimize(list.neighbor.data());
  }
  state.counters["bonds"] = double(p.families.bonds);
}
BENCHMARK(BM_NeighborsStencil)->Arg(10000)->Arg(250000)->Unit(benchmark::kMillisecond);

void BM_NeighborsCellList(benchmark::State& state) {
  Plate p(state.range(0));
  DeviceView<double* [2]> points("points", p.model.num_nodes());
  const GridDesc grid = p.model.grid;
  Kokkos::parallel_for("points", RangePolicy(0, p.model.num_nodes()), KOKKOS_LAMBDA(const GO g) {
    points(g, 0) = grid.x(g);
    points(g, 1) = grid.y(g);
  });
  for (auto _ : state) {
    auto fam = pd::build_neighbor_list_cells(2, points, 0, p.model.owned.count, p.model.owned_is_pd, 1.0, 3.0,
                                             pd::PartialVolumeRule::HHB);
    Kokkos::fence();
    benchmark::DoNotOptimize(fam.neighbor.data());
  }
}
BENCHMARK(BM_NeighborsCellList)->Arg(10000)->Arg(250000)->Unit(benchmark::kMillisecond);

void BM_RefillValues(benchmark::State& state) {
  Plate p(state.range(0));
  CoupledRows rows = assemble_coupled_rows(p.input);
  for (auto _ : state) {
    fill_coupled_rows(p.input, rows, true);
    Kokkos::fence();
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(rows.csr.nnz() * sizeof(double)));
}
BENCHMARK(BM_RefillValues)->Arg(10000)->Arg(250000)->Unit(benchmark::kMillisecond);

// f = K u: stored matrix (summed in global column order) against matrix-free.
void BM_ApplyAssembled(benchmark::State& state) {
  Plate p(state.range(0));
  CoupledRows rows = assemble_coupled_rows(p.input);
  const LinearSystem system(MPI_COMM_SELF, 2, p.model.num_nodes(), rows);
  DeviceView<double*> u("u", p.model.owned_dofs()), f("f", p.model.owned_dofs());
  Kokkos::deep_copy(u, 1e-3);
  const auto u_col = system.to_columns(u);
  for (auto _ : state) {
    ordered_apply(rows, 2, u_col, f);
    Kokkos::fence();
  }
  state.counters["nnz"] = double(rows.csr.nnz());
}
BENCHMARK(BM_ApplyAssembled)->Arg(10000)->Arg(250000)->Unit(benchmark::kMillisecond);

// f = K u matrix-free on a model's rows, u = 1e-3 everywhere.
void time_matrix_free(benchmark::State& state, const Model& model, const CoupledRowsInput& input) {
  const MatrixFreeRows op = make_matrix_free_rows(input);
  const ColumnImporter importer(MPI_COMM_SELF, 2, model.num_nodes(), op.columns);
  DeviceView<double*> u("u", model.owned_dofs()), f("f", model.owned_dofs());
  Kokkos::deep_copy(u, 1e-3);
  const auto u_col = importer.to_columns(u);
  for (auto _ : state) {
    matrix_free_apply(op, u_col, f);
    Kokkos::fence();
  }
}

void BM_ApplyMatrixFree(benchmark::State& state) {
  Plate p(state.range(0));
  time_matrix_free(state, p.model, p.input);
}
BENCHMARK(BM_ApplyMatrixFree)->Arg(10000)->Arg(250000)->Unit(benchmark::kMillisecond);

// The coupled plate of the peer study (inputs/plate2d_table1.yaml, model coupled,
// spacing 0.08: 1e6 dofs, half the nonzeros in PD rows): Tpetra's product with the
// stored matrix (what Belos and the multigrid cycle call) against the matrix-free one.
struct CoupledPlate {
  Model model;
  Families families;
  CoupledRowsInput input;
  CoupledRows rows;
  CoupledPlate() {
    SceneOptions o;
    o.overrides = {"parameters.model=coupled", "domain.spacing=0.08"};
    model = build_model(load_scene("inputs/plate2d_table1.yaml", o), MPI_COMM_SELF);
    families = build_families(model, MPI_COMM_SELF);
    input = rows_input(model, families);
    rows = assemble_coupled_rows(input);
  }
};
CoupledPlate& coupled_plate() {
  // Never destroyed: its Views must not outlive Kokkos (finalised before statics).
  static CoupledPlate* plate = new CoupledPlate;
  return *plate;
}

void BM_CoupledApplyTpetra(benchmark::State& state) {
  CoupledPlate& p = coupled_plate();
  const LinearSystem system(MPI_COMM_SELF, 2, p.model.num_nodes(), p.rows);
  DeviceView<double*> u("u", p.model.owned_dofs()), f("f", p.model.owned_dofs());
  Kokkos::deep_copy(u, 1e-3);
  for (auto _ : state) {
    system.apply(u, f);
    Kokkos::fence();
  }
  state.counters["nnz"] = double(p.rows.csr.nnz());
}
BENCHMARK(BM_CoupledApplyTpetra)->Unit(benchmark::kMillisecond);

void BM_CoupledApplyMatrixFree(benchmark::State& state) {
  const CoupledPlate& p = coupled_plate();
  time_matrix_free(state, p.model, p.input);
}
BENCHMARK(BM_CoupledApplyMatrixFree)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  use_huge_pages(argv);
  Runtime runtime(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
