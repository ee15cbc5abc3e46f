#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/memory.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/memory.machine
$PY benchmarks/sweep.py memory "$@"
$PY benchmarks/report.py
