#!/usr/bin/env bash
# Loose re-solves between breaking rounds against every solve tight, on whole fracture
# runs (2D plate at two spacings, state-based, growing region, coarse elements, L-panel,
# 3D slab), 2 ranks (benchmarks/round_tolerance_study.py; about 6 minutes)
# -> benchmarks/results/round_tolerance.csv, then docs/benchmarks.md.
source "$(dirname "$0")/common.sh"
cmake --build build -j2 --target fempd >/dev/null
bash benchmarks/machine.sh > benchmarks/results/round_tolerance.machine
$PY benchmarks/round_tolerance_study.py "$@"
$PY benchmarks/report.py
