#!/usr/bin/env bash
# Regenerates the golden frames under tests/golden/ from the current build, for
# every scene and frame listed in tests/golden/goldens.txt (or only SCENE's).
# Run it on purpose, after a change that is meant to change the pictures, and
# look at every new frame before committing it. Tests never call this.
#   tools/update_goldens.sh [build-dir] [scene]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
only="${2:-}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
while read -r scene frames; do
  [[ -z "$scene" || "$scene" == \#* ]] && continue
  [[ -n "$only" && "$scene" != "$only" ]] && continue
  for frame in $frames; do
    "$build/src/app/myofem" render "scenes/$scene.toml" --size 320x180 --frames "$frame:$((frame + 1))" -o "$tmp" >/dev/null 2>&1
    printf -v name "frame_%04d.png" "$frame"
    cp "$tmp/$name" "tests/golden/${scene}_${name#frame_}"
    echo "updated tests/golden/${scene}_${name#frame_}"
  done
done < tests/golden/goldens.txt
