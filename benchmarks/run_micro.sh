#!/usr/bin/env bash
# Kernel microbenchmarks (Google Benchmark) -> benchmarks/results/micro.json, then
# docs/benchmarks.md is regenerated.
source "$(dirname "$0")/common.sh"
bash benchmarks/machine.sh > benchmarks/results/micro.machine
build/bin/fempd_micro_kernels --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out=benchmarks/results/micro.json --benchmark_out_format=json "$@"
$PY benchmarks/report.py
