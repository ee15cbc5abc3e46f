#!/usr/bin/env bash
# Threads against ranks for the assembly kernels: the 2D all-PD grid of 1e6 nodes,
# m = 3, moment-matched weights. Kokkos OpenMP and Threads builds (scripts/kokkos_threads.sh)
# at 1 and 2 threads, the main build's Serial Kokkos, and fempd_bench_assembly on 1
# and 2 MPI ranks (the same kernels on the same grid; its graph, values and refill
# phases are the ones timed here). FEMPD_BENCH_ROUNDS rounds (default 3) alternate
# the configurations so that drift of the machine hits them alike; each run is the
# median of FEMPD_BENCH_REPEATS (default 5). -> benchmarks/results/threads.csv,
# docs/benchmarks.md
source "$(dirname "$0")/common.sh"
bash scripts/kokkos_threads.sh build
rounds=${FEMPD_BENCH_ROUNDS:-3}
repeats=${FEMPD_BENCH_REPEATS:-5}
nodes=${FEMPD_BENCH_NODES:-1000000}
out=benchmarks/results/threads.csv
ranks_csv=build/threads/bench_ranks.csv
kernels_csv=build/threads/bench_kernels.csv
rm -f "$out" "$ranks_csv" "$kernels_csv"
bash benchmarks/machine.sh > benchmarks/results/threads.machine
export GLIBC_TUNABLES=glibc.malloc.hugetlb=1  # as fempd runs (src/core/runtime.cpp)
export OMP_PROC_BIND=false
kb=(--nodes "$nodes" --m 3 --repeats "$repeats" --csv "$kernels_csv")
for r in $(seq "$rounds"); do
  echo "round $r of $rounds"
  build/bin/fempd_bench_kernels "${kb[@]}"
  for t in 1 2; do
    OMP_NUM_THREADS=$t build/threads/kernels-openmp/bin/fempd_bench_kernels --kokkos-threads=$t "${kb[@]}"
    build/threads/kernels-threads/bin/fempd_bench_kernels --kokkos-threads=$t "${kb[@]}"
  done
  for np in 1 2; do
    mpirun -np $np build/bin/fempd_bench_assembly --dim 2 --nodes "$nodes" --m 3 --repeats "$repeats" \
      --csv "$ranks_csv" | sed 's/^/  mpi: /'
  done
done
$PY benchmarks/threads_table.py "$kernels_csv" "$ranks_csv" > "$out"
$PY benchmarks/report.py
