#!/usr/bin/env bash
# The 3D block with state-based PD (benchmarks/sweep.py lps3d, study_lps_3d) ->
# benchmarks/results/lps_3d.csv, then docs/benchmarks.md is regenerated. About 3
# minutes on 2 cores; the finer coupled runs take about 1 GB per rank.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/lps_3d.machine
$PY benchmarks/sweep.py lps3d "$@"
$PY benchmarks/report.py
