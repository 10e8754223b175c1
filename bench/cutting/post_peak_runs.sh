#!/bin/bash
# Every run behind docs/cutting.md, "The resolved cut works against the broken rock's strength": the biaxial tests
# run on past their peak, the resolved scratches (d = 8 R_min on the default table's recipe) on the same rocks, and
# the table and plot of bench/cutting/post_peak.py. A run whose summary says done is kept (re-running resumes).
#   bash bench/cutting/post_peak_runs.sh [OUT] [--biaxial-only]
# OUT defaults to runs/post_peak. Cost on the 2-core dev box: the biaxial tests ~4 min, the 14 scratches ~1 h on
# one thread each (two at a time).
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-runs/post_peak}
ONLY_BIAXIAL=${2:-}
BIN=${DRILLSIM:-./build/drillsim}
mkdir -p "$OUT"

declare -A ROCK=(
  [bare]=""
  [faces]="--set material.bond.after_break=interface"
  [faces1]="--set material.bond.after_break=interface --set material.bond.interface_opening_limit=1.0"
  [friction08]="--set material.contact.friction=0.8"
  [rolling03]="--set material.contact.rolling_friction=0.3"
)

done_or_run() {  # name, then the drillsim arguments
  local dir=$OUT/$1
  shift
  if grep -q '"status": "done"' "$dir/summary.json" 2>/dev/null; then return; fi
  "$BIN" run "$@" --threads 1 --no-plots --quiet --out "$dir" > "$dir.log" 2>&1
}

biaxial() {  # rock, σ3 in MPa
  # shellcheck disable=SC2086
  done_or_run "biaxial_$1_p$2" configs/scenes/ucs_carthage.yaml --set specimen.radius_min=0.5mm \
    --set specimen.width=25mm --set specimen.height=50mm --set loading.post_peak_fraction=0.01 \
    --set loading.max_axial_strain=0.1 --set loading.confining_stress="$2 MPa" ${ROCK[$1]}
}

scratch() {  # rock, BHP in MPa, seed
  # shellcheck disable=SC2086
  done_or_run "scratch_$1_p$2_s$3" configs/scenes/scratch_carthage_3mm.yaml --set specimen.length=100mm \
    --set specimen.depth=28mm --set specimen.radius_min=0.5mm --set numerics.damping=relative \
    --set loading.depth=4mm --set loading.speed=1m/s --set loading.pressure="$2 MPa" --set loading.debris=side_flow \
    --set stop.duration=0s --set stop.cut_length=40mm --set 'output.snapshot_times=[]' \
    --set material.seed="$3" ${ROCK[$1]}
}

pairs=("bare 5" "bare 15" "bare 30" "faces 5" "faces 15" "faces 30" "faces1 30" "friction08 30" "rolling03 30")
for p in "${pairs[@]}"; do set -- $p; biaxial "$1" "$2" & done
wait
[ "$ONLY_BIAXIAL" = "--biaxial-only" ] && exit 0

jobs_=("bare 5 1" "bare 15 1" "bare 30 1" "bare 30 2" "faces 5 1" "faces 15 1" "faces 30 1" "faces 30 2"
       "faces1 30 1" "friction08 30 1" "friction08 30 2" "rolling03 30 1" "rolling03 30 2")
for ((i = 0; i < ${#jobs_[@]}; i += 2)); do
  set -- ${jobs_[i]}; scratch "$1" "$2" "$3" &
  if ((i + 1 < ${#jobs_[@]})); then set -- ${jobs_[i + 1]}; scratch "$1" "$2" "$3" & fi
  wait
done

o=$OUT
/usr/bin/python3 bench/cutting/post_peak.py \
  --pair "bare, 15 MPa=$o/biaxial_bare_p15:$o/scratch_bare_p15_s1" \
  --pair "bare, 30 MPa=$o/biaxial_bare_p30:$o/scratch_bare_p30_s1,$o/scratch_bare_p30_s2" \
  --pair "faces, 15 MPa=$o/biaxial_faces_p15:$o/scratch_faces_p15_s1" \
  --pair "faces, 30 MPa=$o/biaxial_faces_p30:$o/scratch_faces_p30_s1,$o/scratch_faces_p30_s2" \
  --pair "faces 1 R̄, 30 MPa=$o/biaxial_faces1_p30:$o/scratch_faces1_p30_s1" \
  --pair "bare, 5 MPa=$o/biaxial_bare_p5:$o/scratch_bare_p5_s1" \
  --pair "faces, 5 MPa=$o/biaxial_faces_p5:$o/scratch_faces_p5_s1" \
  --predict "grain friction 0.8, 30 MPa=$o/biaxial_friction08_p30:$o/scratch_friction08_p30_s1,$o/scratch_friction08_p30_s2" \
  --predict "rolling μ_r 0.3, 30 MPa=$o/biaxial_rolling03_p30:$o/scratch_rolling03_p30_s1,$o/scratch_rolling03_p30_s2" \
  --fit-min-bhp 10 --markdown --plot "$o/scratch_post_peak_resolved.png"
