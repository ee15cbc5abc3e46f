# Sourced by the benchmark scripts: build fempd, make sure python3 + matplotlib are
# there for the report, set up MPI.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh >/dev/null
bash scripts/apt_install.sh benchmarks python3 python3-matplotlib
source scripts/mpi_env.sh
mkdir -p benchmarks/results docs/figures
PY=/usr/bin/python3  # Debian's, with python3-matplotlib
