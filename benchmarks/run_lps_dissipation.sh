#!/usr/bin/env bash
# The state-based lattice's R against nu (docs/fracture.md, "Calibrating s0 for growth"):
# the stable strip (inputs/strip2d_stable_crack.yaml, benchmarks/growth_dissipation.py)
# with state-based PD in plane stress at m = 3, dx = 0.05, at nine Poisson ratios, as
# run_growth_calibration.sh runs it at nu = 0.2; then the centre-cracked plate with that
# R (`fracture.dissipation_ratio: measured`) at two other nu (about 35 minutes on 2 cores)
# -> benchmarks/results/lps_dissipation.csv, lps_centre_crack.csv, then
# docs/benchmarks.md. The table of src/scene/measured_dissipation.cpp holds the mean of
# each strip's total and steady R.
source "$(dirname "$0")/common.sh"
bash scripts/apt_install.sh benchmarks python3-vtk9
cmake --build build -j2 --target fempd >/dev/null
bash benchmarks/machine.sh > benchmarks/results/lps_dissipation.machine
csv=benchmarks/results/lps_dissipation.csv
rm -f "$csv"
for nu in ${FEMPD_LPS_NU:-0 0.1 0.15 0.2 0.25 0.3 0.3333333333333333 0.4 0.45}; do
  strip_run "$csv" 0.05 0.35 "lps nu=$nu m=3" --set parameters.pd_model=lps --set "material.nu=$nu"
done
plate=benchmarks/results/lps_centre_crack.csv
rm -f "$plate"
for nu in 0 0.4; do
  $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu "$nu" --ratio measured --calibrations growth \
    --spacings 0.1,0.05 --append --out "$plate"
done
# The finest spacing (delta = a / 27) at nu = 0.4, about 25 minutes more.
$PY benchmarks/centre_crack_convergence.py --pd-model lps --nu 0.4 --ratio measured --calibrations growth \
  --spacings 0.025 --append --out "$plate"
$PY benchmarks/report.py
