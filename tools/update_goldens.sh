#!/usr/bin/env bash
# Regenerates the golden frames under tests/golden/ from the current build.
# Run it on purpose, after a change that is meant to change the pictures, and
# look at every new frame before committing it. Tests never call this.
#   tools/update_goldens.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for frame in 0 30 75; do
  "$build/src/app/myofem" render scenes/frog_sag.toml --size 320x180 --frames "$frame:$((frame + 1))" -o "$tmp" >/dev/null 2>&1
  printf -v name "frame_%04d.png" "$frame"
  cp "$tmp/$name" "tests/golden/frog_sag_${name#frame_}"
  echo "updated tests/golden/frog_sag_${name#frame_}"
done
