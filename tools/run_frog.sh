#!/usr/bin/env bash
# Sets up (packages + build) and runs the main job. Until the renderer lands
# this is the frog scene's static solve, written to out/frog_static.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
mkdir -p out
echo "myofem: rendering is not built yet; running the frog scene's static solve instead"
build/src/app/myofem info scenes/frog_static.toml
build/src/app/myofem static scenes/frog_static.toml --csv out/frog_static.csv
build/src/app/myofem modes scenes/frog_static.toml --count 8 --csv out/frog_modes.csv
echo "wrote out/frog_static.csv and out/frog_modes.csv"
