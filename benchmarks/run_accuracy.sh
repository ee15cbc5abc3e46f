#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/accuracy.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/accuracy.machine
$PY benchmarks/sweep.py accuracy "$@"
$PY benchmarks/report.py
