#!/usr/bin/env bash
# State-based PD (peridynamics.model: lps) beside bond-based: assembly of an all-PD
# 1e6-node grid at m = 3 against a STREAM write of its bytes (bond and lps in the same
# run -> benchmarks/results/lps_assembly.csv), then the Table 1 plate at nu = 0.3
# (benchmarks/sweep.py lps -> benchmarks/results/lps.csv); docs/benchmarks.md regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/lps.machine
rm -f benchmarks/results/lps_assembly.csv
for model in bond lps; do
  mpirun -np 2 build/bin/fempd_bench_assembly --dim 2 --nodes 1000000 --m 3 --repeats 5 \
    --set peridynamics.model=$model --csv benchmarks/results/lps_assembly.csv
done
sed -i '1s/^/model,/; 2s/^/bond,/; 3s/^/lps,/' benchmarks/results/lps_assembly.csv
$PY benchmarks/sweep.py lps "$@"
$PY benchmarks/report.py
