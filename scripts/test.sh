#!/usr/bin/env bash
# The README's second command (and CI's): install, build, and run the whole test
# suite - unit and MPI tests at 1, 2 and 3 ranks, every scene, the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
source scripts/mpi_env.sh
cd build
# The quick tier (everything but the stress tier, which tests/stress/run_stress.sh runs).
ctest --output-on-failure -j "$(nproc)" -LE stress "$@"
