#!/usr/bin/env bash
# Softening bonds against brittle ones (docs/fracture.md, "A softening bond law"), each
# run whole on 2 ranks, one after the other, timed by the wall clock:
# - the L-shaped panel (inputs/lpanel2d_winkler.yaml, bonds = brittle | softening |
#   bilinear, the concrete's f_t = 2.7 MPa) at dx = 10 and 5 mm (FEMPD_SOFTENING_FINE=1 adds 2.5 mm,
#   about 20 minutes more): the peak and the load at 0.55 mm beside the experiment's;
# - the stable strip (inputs/strip2d_stable_crack.yaml, dx = 0.1) with softening ratio
#   k = 3 and 5 (and a bilinear branch, k = 5) against brittle bonds: the dissipated
#   energy per unit of new crack;
# - the centre-cracked plate (inputs/plate2d_fracture.yaml) with k = 3 at dx = 0.1 and
#   0.05 and k = 5 at 0.1, in benchmarks/fracture_cost_study.py's geometry (node rows
#   half a spacing off the crack line): the peak against LEFM's 0.11347.
# -> benchmarks/results/softening.csv (+ .machine). About 10 minutes.
source "$(dirname "$0")/common.sh"
cmake --build build -j2 --target fempd >/dev/null
csv=benchmarks/results/softening.csv
rm -f "$csv"
bash benchmarks/machine.sh > benchmarks/results/softening.machine
run() {  # run LABEL GRIP AT SCENE [fempd arguments]
  local label=$1 grip=$2 at=$3 scene=$4 out t0 t1; shift 4
  out=$(mktemp -d)
  t0=$(date +%s.%N)
  mpirun -np 2 build/bin/fempd run "$scene" --quiet --out "$out" --set output.csv=false \
    --set output.vtu=false --set output.exodus=false "$@"
  t1=$(date +%s.%N)
  $PY benchmarks/softening_row.py "$out" "$csv" "$label" "$(awk "BEGIN { print $t1 - $t0 }")" "$grip" $at
  rm -rf "$out"
}
spacings="10 5"
[[ ${FEMPD_SOFTENING_FINE:-0} == 1 ]] && spacings="10 5 2.5"
for dx in $spacings; do
  for bonds in brittle softening bilinear; do
    run "lpanel dx=$dx $bonds" 0.8 0.55 inputs/lpanel2d_winkler.yaml --set "domain.spacing=$dx" \
      --set "parameters.bonds=$bonds"
  done
done
run "strip dx=0.1 brittle" 0.1 "" inputs/strip2d_stable_crack.yaml
for k in 3 5; do
  run "strip dx=0.1 softening k=$k" 0.1 "" inputs/strip2d_stable_crack.yaml --set "fracture.softening={ratio: $k}"
done
run "strip dx=0.1 bilinear k=5" 0.1 "" inputs/strip2d_stable_crack.yaml \
  --set "fracture.softening={ratio: 5, shape: bilinear}"
plate() {  # plate DX BAND K
  local dx=$1 w=$2 k=$3 h
  h=$(awk "BEGIN { print 5 + $dx / 2 }")
  run "plate dx=$dx softening k=$k" 0.3 "" inputs/plate2d_fracture.yaml --set "domain.spacing=$dx" \
    --set "domain.y=[-$h, $h]" --set "regions.pd=[{x: [-5, 5], y: [-$w, $w]}]" \
    --set "job.constraints=[{segment: [[-5, $h], [5, $h]], v: 0.3}, {segment: [[-5, -$h], [5, -$h]], v: 0}, {point: [0, -$h], u: 0}]" \
    --set "fracture.softening={ratio: $k}"
}
plate 0.1 0.55 3
plate 0.1 0.55 5
plate 0.05 0.525 3
