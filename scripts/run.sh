#!/usr/bin/env bash
# The README's first command: install, build, and run the default scene (a static
# FEM | PD | FEM bar) on two MPI ranks. Any other scene: scripts/run.sh SCENE [fempd options]
set -euo pipefail
cd "$(dirname "$0")/.."
FEMPD_TARGETS=fempd bash scripts/bootstrap.sh   # the program only; tests: scripts/test.sh
source scripts/mpi_env.sh
scene="${1:-inputs/bar1d_static.yaml}"
[ $# -gt 0 ] && shift
mpirun -np "${FEMPD_RANKS:-2}" build/bin/fempd run "$scene" "$@"
