#!/usr/bin/env bash
# Assembly time per phase against the horizon ratio m = 1..6, 1D and 2D all-PD
# grids of FEMPD_BENCH_NODES nodes (default 1e6), on 1 and 2 ranks, medians of
# FEMPD_BENCH_REPEATS (default 5) beside a STREAM write of the same bytes and, at
# m = 3, the naive insertGlobalValues fill. -> benchmarks/results/assembly.csv,
# docs/figures/assembly_*.png, docs/benchmarks.md
source "$(dirname "$0")/common.sh"
nodes=${FEMPD_BENCH_NODES:-1000000}
repeats=${FEMPD_BENCH_REPEATS:-5}
out=benchmarks/results/assembly.csv
rm -f "$out"
bash benchmarks/machine.sh > benchmarks/results/assembly.machine
for np in 1 2; do
  for dim in 1 2; do
    mpirun -np $np build/bin/fempd_bench_assembly --dim $dim --nodes "$nodes" --m 1,2,3,4,5,6 \
      --repeats "$repeats" --naive-m 3 --csv "$out"
  done
done
$PY benchmarks/report.py
