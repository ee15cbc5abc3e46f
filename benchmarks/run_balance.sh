#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/balance.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/balance.machine
$PY benchmarks/sweep.py balance "$@"
$PY benchmarks/report.py
