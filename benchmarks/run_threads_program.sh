#!/usr/bin/env bash
# The whole program on threads: the 1e6-dof coupled Table 1 plate (dx = 0.08, GMRES +
# MueLu) with fempd built against a Trilinos with OpenMP (scripts/trilinos_threads.sh,
# build-openmp/), 2 threads x 1 rank against 1 thread x 2 ranks, beside Debian's Serial
# build on 2 ranks; FEMPD_BENCH_ROUNDS (default 1) rounds, alternating.
# -> benchmarks/results/threads_program.csv, docs/benchmarks.md
source "$(dirname "$0")/common.sh"
[ -x build-openmp/bin/fempd ] || { echo "run scripts/trilinos_threads.sh first" >&2; exit 1; }
rounds=${FEMPD_BENCH_ROUNDS:-1}
out=benchmarks/results/threads_program.csv
bash benchmarks/machine.sh > benchmarks/results/threads_program.machine
sets=(--set parameters.model=coupled --set solver.type=iterative --set domain.spacing=0.08 --set output.exodus=false
      --set output.vtu=false)
export OMP_PROC_BIND=false
rm -f "$out"
echo "build,ranks,threads,dofs,iterations,relative_residual,imbalance_y,assembly_s,solve_s,total_s,wall_s,peak_rss_mb" > "$out"
row() {  # row <label> <ranks> <threads> <binary>
  local d=build/threads_program/$1-$2x$3
  rm -rf "$d"
  local t0=$(date +%s.%N)
  OMP_NUM_THREADS=$3 mpirun -np "$2" "$4" run inputs/plate2d_table1.yaml "${sets[@]}" --quiet --out "$d"
  local t1=$(date +%s.%N)
  $PY - "$d/summary.json" "$1" "$2" "$3" "$t0" "$t1" >> "$out" <<'PYEOF'
import json, sys
s = json.load(open(sys.argv[1]))
t, sv, eq = s["timing_s"], s["solver"], s["equilibrium"]
print(",".join(str(x) for x in [sys.argv[2], sys.argv[3], sys.argv[4], s["model"]["dofs"], sv["iterations"],
      "%.3e" % sv["relative_residual"], "%.10e" % eq["imbalance"][1], "%.3f" % t["assembly"], "%.3f" % t["solve"],
      "%.3f" % t["total"], "%.2f" % (float(sys.argv[6]) - float(sys.argv[5])), "%.0f" % max(s["memory"]["peak_rss_mb"])]))
PYEOF
}
mkdir -p build/threads_program
for r in $(seq "$rounds"); do
  row serial 2 1 build/bin/fempd
  row openmp 1 2 build-openmp/bin/fempd
  row openmp 2 1 build-openmp/bin/fempd
done
cat "$out"
$PY benchmarks/report.py
