#!/usr/bin/env bash
# Regenerates the golden frames under tests/golden/ from the current build.
# Run it on purpose, after a change that is meant to change the pictures, and
# look at every new frame before committing it. Tests never call this.
#   tools/update_goldens.sh [build-dir]
# Each entry is scene:frames (the frames tests/app/test_golden_frames.cpp checks).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
goldens=(
  "frog_sag:0 30 75"
  "biceps_flexion:0 30 60"
  "biceps_flexion_dynamic:0 30 60"
)
for entry in "${goldens[@]}"; do
  scene="${entry%%:*}"
  for frame in ${entry#*:}; do
    "$build/src/app/myofem" render "scenes/$scene.toml" --size 320x180 --frames "$frame:$((frame + 1))" -o "$tmp" >/dev/null 2>&1
    printf -v name "frame_%04d.png" "$frame"
    cp "$tmp/$name" "tests/golden/${scene}_${name#frame_}"
    echo "updated tests/golden/${scene}_${name#frame_}"
  done
done
