#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/models.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/models.machine
$PY benchmarks/sweep.py models "$@"
$PY benchmarks/report.py
