#!/usr/bin/env bash
# The peer study (benchmarks/peer_petsc.py: PETSc 3.18 on fempd's own matrix, and
# fempd's MueLu choices) -> benchmarks/results/peer.csv and muelu.csv, then
# docs/benchmarks.md. Installs python3-petsc4py (Debian) for this study only.
source "$(dirname "$0")/common.sh"
bash scripts/apt_install.sh run_peer python3-petsc4py python3-scipy
bash benchmarks/machine.sh > benchmarks/results/peer.machine
$PY benchmarks/peer_petsc.py "$@"
$PY benchmarks/report.py
