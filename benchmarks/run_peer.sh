#!/usr/bin/env bash
# The peer study (benchmarks/peer_petsc.py: PETSc 3.18 on fempd's own matrix, and
# fempd's MueLu choices) -> benchmarks/results/peer.csv and muelu.csv, then
# docs/benchmarks.md. Installs python3-petsc4py (Debian) for this study only.
source "$(dirname "$0")/common.sh"
if ! dpkg-query -W -f='${Status}' python3-petsc4py 2>/dev/null | grep -q "install ok installed"; then
  if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
  $sudo apt-get install -y -qq python3-petsc4py python3-scipy >/dev/null
fi
bash benchmarks/machine.sh > benchmarks/results/peer.machine
$PY benchmarks/peer_petsc.py "$@"
$PY benchmarks/report.py
