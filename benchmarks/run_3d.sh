#!/usr/bin/env bash
# The 3D study of benchmarks/sweep.py (study_three_d) -> benchmarks/results/three_d.csv,
# then docs/benchmarks.md is regenerated. About 3 minutes on 2 cores; the finest runs
# take 1.6e6 dofs and about 3 GB per rank.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/three_d.machine
$PY benchmarks/sweep.py 3d --repeats 1 "$@"
$PY benchmarks/report.py
