#!/usr/bin/env bash
# Re-solve against fresh solve after one breaking round (issue #13), on
# inputs/plate2d_fracture.yaml at three spacings, 2 ranks (benchmarks/bench_resolve.cpp);
# arguments go to fempd_bench_resolve (e.g. --set solver.preconditioner=geometric).
# -> benchmarks/results/resolve.csv, docs/benchmarks.md
source "$(dirname "$0")/common.sh"
cmake --build build -j2 --target fempd_bench_resolve >/dev/null
repeats=${FEMPD_BENCH_REPEATS:-5}
out=benchmarks/results/resolve.csv
bash benchmarks/machine.sh > benchmarks/results/resolve.machine
rm -f "$out"
for dx in 0.1 0.05 0.025; do
  h=$($PY -c "print(5 + $dx / 2)")  # node rows half a spacing off the crack line
  mpirun -np 2 build/bin/fempd_bench_resolve inputs/plate2d_fracture.yaml --repeats "$repeats" --csv "$out" "$@" \
    --set domain.spacing=$dx --set "domain.y=[-$h, $h]" \
    --set "job.constraints=[{segment: [[-5, $h], [5, $h]], v: 0.3}, {segment: [[-5, -$h], [5, -$h]], v: 0}, {point: [0, -$h], u: 0}]"
done
$PY benchmarks/report.py
