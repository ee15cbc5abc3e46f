#!/usr/bin/env bash
# Calibrating s0 for growth (docs/fracture.md): the energy a growing crack dissipates per
# unit area over G0 (R) on the stable strip at three spacings, at m = 2 to 5 and in 3D,
# and the centre-cracked plate's peak against LEFM at four spacings with the classical s0
# and with s0 / sqrt(R) (about 45 minutes on 2 cores; `run_growth_calibration.sh strips`:
# the strips alone, about 30) -> benchmarks/results/growth_dissipation.csv,
# centre_crack_convergence.csv, then docs/benchmarks.md.
source "$(dirname "$0")/common.sh"
bash scripts/apt_install.sh benchmarks python3-vtk9
cmake --build build -j2 --target fempd >/dev/null
bash benchmarks/machine.sh > benchmarks/results/growth_calibration.machine
csv=benchmarks/results/growth_dissipation.csv
rm -f "$csv"
strip_run "$csv" 0.1 0.65 "bond m=3"
strip_run "$csv" 0.05 0.35 "bond m=3"
strip_run "$csv" 0.025 0.2 "bond m=3"
strip_run "$csv" 0.05 0.35 "bond m=3, s0 / sqrt(1.45)" --set fracture.dissipation_ratio=1.45
strip_run "$csv" 0.05 0.35 "lps nu=0.2 m=3" --set parameters.pd_model=lps
# Other horizon ratios: the band keeps two horizons and a spacing on each side of y = 0.
strip_run "$csv" 0.05 0.35 "bond m=2" --set peridynamics.m=2
strip_run "$csv" 0.05 0.55 "bond m=4" --set peridynamics.m=4
strip_run "$csv" 0.05 0.65 "bond m=5" --set peridynamics.m=5
# The strip as a slab, 1 thick (about 20 minutes).
strip_run "$csv" 0.1 0.65 "bond 3D m=3" --dim 3
[ "${1:-}" = strips ] && { $PY benchmarks/report.py; exit 0; }
# The classical s0 to dx = 0.05 only: at 0.025 its run is the calibrated one scaled
# (docs/fracture.md), 12 minutes more.
$PY benchmarks/centre_crack_convergence.py --ratio 1.45 --calibrations growth
$PY benchmarks/centre_crack_convergence.py --calibrations classical --spacings 0.2,0.1,0.05 --append
# State-based at nu = 0.2 with its own R (the strip's, above).
$PY benchmarks/centre_crack_convergence.py --pd-model lps --ratio 1.37 --spacings 0.1,0.05 --append
$PY benchmarks/report.py
