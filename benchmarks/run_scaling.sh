#!/usr/bin/env bash
# One study of benchmarks/sweep.py (see its docstring) -> benchmarks/results/scaling.csv,
# then docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/scaling.machine
$PY benchmarks/sweep.py scaling --repeats 5 "$@"
$PY benchmarks/report.py
