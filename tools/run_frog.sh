#!/usr/bin/env bash
# Sets up (only the packages the movie needs, and the myofem binary) and
# renders the default frog clip (scenes/frog_sag.toml: the paper's Fig. 15)
# to out/frog_sag/frame_NNNN.png, and to out/frog_sag.mp4 when ffmpeg is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --movie
mkdir -p out
movie=()
if command -v ffmpeg >/dev/null 2>&1; then
  movie=(--movie out/frog_sag.mp4)
else
  echo "run_frog: ffmpeg is not installed: writing PNG frames only (apt-get install ffmpeg for the movie)"
fi
build/src/app/myofem render scenes/frog_sag.toml -o out/frog_sag "${movie[@]}"
