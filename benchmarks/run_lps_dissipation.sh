#!/usr/bin/env bash
# The state-based lattice's R (docs/fracture.md, "Calibrating s0 for growth"): the stable
# strip (inputs/strip2d_stable_crack.yaml, benchmarks/growth_dissipation.py) with
# state-based PD, as run_growth_calibration.sh runs it at nu = 0.2, then the
# centre-cracked plate with that R (`fracture.dissipation_ratio: measured`). The table of
# src/scene/measured_dissipation.cpp holds the mean of each strip's total and steady R.
#   run_lps_dissipation.sh [strips|lattices|plates|all]   (default all, about 75 minutes;
#   lattices is lattice-strips then lattice-plates)
#   strips    plane stress at m = 3, dx = 0.05, nine nu (5 minutes)
#             -> benchmarks/results/lps_dissipation.csv
#   lattices  the other lattices (about 35 minutes) -> lps_lattices.csv, lps_lattice_plates.csv:
#             a 2D LPS lattice is set by its in-plane nu alone (nu in plane stress,
#             nu / (1 - nu) in plane strain), so plane strain at nu_2D <= 0.45 is the
#             plane-stress table, and plane strain measures it beyond, to nu = 0.45
#             (nu_2D = 0.818); two checks of that at m = 3; m = 2 and 4 at ten nu_2D;
#             then the plate in plane strain and at m = 4
#   plates    the plate in plane stress at m = 3 at two other nu (35 minutes)
#             -> lps_centre_crack.csv
# then docs/benchmarks.md.
source "$(dirname "$0")/common.sh"
bash scripts/apt_install.sh benchmarks python3-vtk9
cmake --build build -j2 --target fempd >/dev/null
mode=${1:-all}
case $mode in
  strips | lattices | lattice-strips | lattice-plates | plates | all) ;;
  *) echo "usage: $0 [strips|lattices|lattice-strips|lattice-plates|plates|all]" >&2; exit 2 ;;
esac
runs() { [[ $mode == all || $mode == "$1" || ($mode == lattices && $1 == lattice-*) ]]; }

# lps_strip CSV M LABEL NU PLANE [further arguments]: one state-based strip, its band two
# horizons and more on each side of the crack line (as run_growth_calibration.sh's).
lps_strip() {
  local csv=$1 m=$2 label=$3 nu=$4 plane=$5 band; shift 5
  case $m in 2 | 3) band=0.35 ;; 4) band=0.55 ;; 5) band=0.65 ;; esac
  strip_run "$csv" 0.05 "$band" "$label" --set parameters.pd_model=lps --set "peridynamics.m=$m" \
    --set "material.nu=$nu" --set "material.plane=$plane" "$@"
}

if runs strips; then
  bash benchmarks/machine.sh > benchmarks/results/lps_dissipation.machine
  csv=benchmarks/results/lps_dissipation.csv
  rm -f "$csv"
  for nu in ${FEMPD_LPS_NU:-0 0.1 0.15 0.2 0.25 0.3 0.3333333333333333 0.4 0.45}; do
    lps_strip "$csv" 3 "lps nu=$nu m=3" "$nu" stress
  done
fi

if runs lattice-strips; then
  bash benchmarks/machine.sh > benchmarks/results/lps_lattices.machine
  csv=benchmarks/results/lps_lattices.csv
  rm -f "$csv"
  # Plane strain at nu_2D = 0.5 .. 0.818 (nu = nu_2D / (1 + nu_2D)); at m = 3 also the
  # midpoints, to test the line between them.
  strain_m3="0.3333333333333333 0.3548387096774194 0.375 0.3939393939393939 0.4117647058823529 0.42857142857142855 0.45"
  strain_other="0.3333333333333333 0.375 0.4117647058823529 0.45"
  for nu in $strain_m3; do lps_strip "$csv" 3 "lps m=3 plane strain nu=$nu" "$nu" strain; done
  # Checks: plane strain at nu = 0.25 with E = 1 - nu^2 is the plane-stress lattice at
  # nu = 1/3 to round-off; at nu = 0.3 (nu_2D = 0.4286) the plane-stress line.
  lps_strip "$csv" 3 "check: lps m=3 plane strain nu=0.25 E=0.9375" 0.25 strain --set material.E=0.9375
  lps_strip "$csv" 3 "check: lps m=3 plane strain nu=0.3" 0.3 strain
  # m = 5 (FEMPD_LPS_OTHER_M="2 4 5", 4 minutes a strip) spreads its damage beside the line
  # at every nu (docs/fracture.md): its three rows in the CSV are from such a run, stopped.
  for m in ${FEMPD_LPS_OTHER_M:-2 4}; do
    for nu in 0 0.1 0.2 0.3 0.4 0.45; do lps_strip "$csv" "$m" "lps m=$m nu=$nu" "$nu" stress; done
    for nu in $strain_other; do lps_strip "$csv" "$m" "lps m=$m plane strain nu=$nu" "$nu" strain; done
  done
fi

if runs lattice-plates; then
  plate=benchmarks/results/lps_lattice_plates.csv
  rm -f "$plate"
  # Plane strain at nu = 0.38 (nu_2D = 0.613, between two entries); m = 4 at dx = 0.05 only
  # (the plate's PD band at dx = 0.1, 0.55, is too narrow for a horizon of 0.4), in plane
  # stress at nu = 0.2 and in plane strain at nu = 0.4 (nu_2D = 0.667).
  $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu 0.38 --plane strain --ratio measured \
    --calibrations growth --spacings 0.1,0.05 --append --out "$plate"
  $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu 0.2 --m 4 --ratio measured \
    --calibrations growth --spacings 0.05 --append --out "$plate"
  $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu 0.4 --plane strain --m 4 --ratio measured \
    --calibrations growth --spacings 0.05 --append --out "$plate"
fi

if runs plates; then
  plate=benchmarks/results/lps_centre_crack.csv
  rm -f "$plate"
  for nu in 0 0.4; do
    $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu "$nu" --ratio measured --calibrations growth \
      --spacings 0.1,0.05 --append --out "$plate"
  done
  # The finest spacing (delta = a / 27) at nu = 0.4, about 25 minutes more.
  $PY benchmarks/centre_crack_convergence.py --pd-model lps --nu 0.4 --ratio measured --calibrations growth \
    --spacings 0.025 --append --out "$plate"
fi
$PY benchmarks/report.py
