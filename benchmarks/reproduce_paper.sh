#!/usr/bin/env bash
# Builds fempd, reruns every scene behind the seed paper's Tables 1-4 and Figs. 3-7,
# and writes docs/reproduction.md and docs/figures/ (see reproduce_paper.py).
source "$(dirname "$0")/common.sh"
$PY benchmarks/reproduce_paper.py "$@"
