# Sourced by the benchmark scripts: build fempd, make sure python3 + matplotlib are
# there for the report, set up MPI.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh >/dev/null
bash scripts/apt_install.sh benchmarks python3 python3-matplotlib
source scripts/mpi_env.sh
mkdir -p benchmarks/results docs/figures
PY=/usr/bin/python3  # Debian's, with python3-matplotlib

# One stable strip (benchmarks/growth_dissipation.py, 2 ranks, a scratch folder) as a row
# of a CSV: strip_run CSV DX BAND LABEL [further arguments of growth_dissipation.py],
# BAND the PD band's half-width about y = 0 (through the thickness with --dim 3).
strip_run() {
  local csv=$1 dx=$2 w=$3 label=$4 out z=""; shift 4
  [[ " $* " == *" --dim 3 "* ]] && z=", z: [0, 1]"
  out=$(mktemp -d)
  $PY benchmarks/growth_dissipation.py --dx "$dx" --ranks 2 --csv "$csv" --label "$label" \
    --out "$out" --set "regions.pd=[{x: [0, 10], y: [-$w, $w]$z}]" "$@"
  rm -rf "$out"
}
