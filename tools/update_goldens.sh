#!/usr/bin/env bash
# Regenerates the golden frames under tests/golden/ from the current build, for
# every scene and frame listed in tests/golden/goldens.txt (or only SCENE's),
# and the README's contact sheet of the frog clip (with frog_sag's).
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
if [[ -z "$only" || "$only" == frog_sag ]]; then
  "$build/src/app/myofem" render scenes/frog_sag.toml --size 320x180 --contact-sheet "$tmp/sheet.png" --every 15 >/dev/null 2>&1
  cp "$tmp/sheet.png" assets/doc/frog_sag_contact_sheet.png
  echo "updated assets/doc/frog_sag_contact_sheet.png"
fi
