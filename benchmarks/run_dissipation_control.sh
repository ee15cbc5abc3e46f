#!/usr/bin/env bash
# Dissipation control against load control with softening bonds (docs/fracture.md,
# "Dissipation control"), each run whole on 2 ranks, one after the other, timed by the
# wall clock:
# - the snap-back chain (inputs/bar1d_snapback.yaml, control = dissipation | load);
# - the coarse centre-cracked plate (dx = 0.2, its PD band y in [-0.8, 0.8], k = 3) under
#   load control and under dissipation control at tau = 2e-4 and 2e-5;
# - the centre-cracked plate at dx = 0.1 (k = 3) under load control and at tau = 1e-4;
# - the stable strip (inputs/strip2d_stable_crack.yaml, dx = 0.1, k = 3) under load
#   control and at tau = 2e-5.
# -> benchmarks/results/dissipation_control.csv (+ .machine). About 8 minutes.
source "$(dirname "$0")/common.sh"
cmake --build build -j2 --target fempd >/dev/null
csv=benchmarks/results/dissipation_control.csv
rm -f "$csv"
bash benchmarks/machine.sh > benchmarks/results/dissipation_control.machine
run() {  # run LABEL GRIP SCENE [fempd arguments]
  local label=$1 grip=$2 scene=$3 out t0 t1; shift 3
  out=$(mktemp -d)
  t0=$(date +%s.%N)
  mpirun -np 2 build/bin/fempd run "$scene" --quiet --out "$out" --set output.csv=false \
    --set output.vtu=false --set output.exodus=false "$@" 2>/dev/null
  t1=$(date +%s.%N)
  $PY benchmarks/softening_row.py "$out" "$csv" "$label" "$(awk "BEGIN { print $t1 - $t0 }")" "$grip"
  rm -rf "$out"
}
for control in dissipation load; do
  run "bar1d snapback $control" 0.01 inputs/bar1d_snapback.yaml --set "parameters.control=$control"
done
plate() {  # plate LABEL DX BAND SOFTENING
  local label=$1 dx=$2 w=$3 soft=$4 h
  h=$(awk "BEGIN { print 5 + $dx / 2 }")
  run "$label" 0.3 inputs/plate2d_fracture.yaml --set "domain.spacing=$dx" \
    --set "domain.y=[-$h, $h]" --set "regions.pd=[{x: [-5, 5], y: [-$w, $w]}]" \
    --set "job.constraints=[{segment: [[-5, $h], [5, $h]], v: 0.3}, {segment: [[-5, -$h], [5, -$h]], v: 0}, {point: [0, -$h], u: 0}]" \
    --set "fracture.softening=$soft"
}
plate "plate dx=0.2 load" 0.2 0.8 "{ratio: 3}"
plate "plate dx=0.2 dissipation 2e-4" 0.2 0.8 "{ratio: 3, control: {dissipation: 2e-4}}"
plate "plate dx=0.2 dissipation 2e-5" 0.2 0.8 "{ratio: 3, control: {dissipation: 2e-5}}"
plate "plate dx=0.1 load" 0.1 0.55 "{ratio: 3}"
plate "plate dx=0.1 dissipation 1e-4" 0.1 0.55 "{ratio: 3, control: {dissipation: 1e-4}}"
run "strip dx=0.1 load" 0.1 inputs/strip2d_stable_crack.yaml --set "fracture.softening={ratio: 3}"
run "strip dx=0.1 dissipation 2e-5" 0.1 inputs/strip2d_stable_crack.yaml \
  --set "fracture.softening={ratio: 3, control: {dissipation: 2e-5}}"
