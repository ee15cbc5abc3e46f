#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/solver.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/solver.machine
$PY benchmarks/sweep.py solver "$@"
$PY benchmarks/report.py
