# Sourced by the benchmark scripts: build fempd, make sure python3 + matplotlib are
# there for the report, set up MPI.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/bootstrap.sh >/dev/null
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
  $sudo apt-get install -y -qq python3 python3-matplotlib >/dev/null
fi
source scripts/mpi_env.sh
mkdir -p benchmarks/results docs/figures
PY=/usr/bin/python3  # Debian's, with python3-matplotlib
