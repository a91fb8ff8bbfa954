#!/bin/bash
# Redraws the README's frames with the current build: each picture is one frame of a short run of a
# case in cases/ (the frame named below), copied into docs/. Run from the repository root after a
# release build; about 6 minutes on 2 cores. OUT (default /tmp/fluidbed_pictures) keeps the runs.
set -euo pipefail
B=${FLUIDBED:-./build/release/app/fluidbed}
OUT=${OUT:-/tmp/fluidbed_pictures}
mkdir -p "$OUT"

# run_case <name> <case> [--set ...]: run the case into $OUT/<name>, without a movie.
run_case() {
  local name=$1 case=$2
  shift 2
  rm -rf "${OUT:?}/$name"
  "$B" run "$case" --out "$OUT/$name" --no-progress --set output.movie=false "$@" >"$OUT/$name.log" 2>&1
}

# picture <docs name> <frame index> <case> [--set ...]: run the case into $OUT/<name>, copy the frame.
picture() {
  local name=$1 frame=$2 case=$3
  shift 3
  run_case "$name" "$case" --set output.vtk_every=0 "$@"
  cp "$OUT/$name/frames/$(printf 'frame_%06d.png' "$frame")" "docs/$name.png"
  echo "docs/$name.png: frame $frame of $case $*"
}

# The default bed at 30 degrees, 0.3 s after gas-on (frames every 0.005 s).
picture default_frame_30deg 60 cases/default/case.toml --set time.end=0.31
# The default bed in the column frame (frames every 0.1 s): 4 m/s at 30 and 0 degrees, 1 m/s at 30.
picture cfd_u4_30deg 6 cases/default/case.toml --set output.view=\"column\" --set output.frame_every=0.1 --set time.end=0.61
# (upright the plug rises to 1.08 m by 0.6 s: drawn up to 1.4 m)
picture cfd_u4_0deg 6 cases/default/case.toml --set output.view=\"column\" --set output.frame_every=0.1 --set time.end=0.61 --set column.angle_deg=0 --set output.view_height=1.4
picture cfd_u1_30deg 3 cases/default/case.toml --set output.view=\"column\" --set output.frame_every=0.1 --set time.end=0.31 --set inlet.velocity=1
# One injected bubble 0.14 s after the orifice opened (frames every 0.01 s: t = 0.44 s).
picture bubble_injection_frame 44 cases/bubble_injection/case.toml --set time.end=0.45
# The bubbling bed upright and at 30 degrees, 1.2 s after gas-on (frames every 0.02 s).
picture bubbling_bed_frame 60 cases/bubbling_bed/case.toml --set time.end=1.21
picture bubbling_bed_30_frame 60 cases/bubbling_bed_30/case.toml --set time.end=1.21

# three_d <docs name> <frame index> <case> [--set ...]: run the case with ParaView files, draw them
# in the 3-D view (`fluidbed render DIR --three-d`), copy the frame.
three_d() {
  local name=$1 frame=$2 case=$3
  shift 3
  run_case "$name" "$case" --set output.frame_every=0 "$@"
  "$B" render "$OUT/$name" --three-d --no-movie --no-progress --out "$OUT/$name/rerender" >>"$OUT/$name.log" 2>&1
  cp "$OUT/$name/rerender/frames/$(printf 'frame_%06d.png' "$frame")" "docs/$name.png"
  echo "docs/$name.png: frame $frame of $case $* in the 3-D view"
}

# The square bubbling bed on the 3-D gas, 1.2 s after gas-on (ParaView files every 0.02 s).
three_d bubbling_bed_3d_view 60 cases/bubbling_bed_3d/case.toml --set output.vtk_every=0.02 --set time.end=1.21
