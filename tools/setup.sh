#!/usr/bin/env bash
# Installs the Debian packages myofem needs (skipping those already present),
# then configures and builds it in build/ (Release).
#   tools/setup.sh                 everything the test suite needs, then build with the tests
#   tools/setup.sh --movie         only what building myofem and rendering a movie need, then build without tests
#   tools/setup.sh [--movie] --no-build   install only
set -euo pipefail
cd "$(dirname "$0")/.."

movie=0
build=1
for argument in "$@"; do
  case "$argument" in
    --movie) movie=1 ;;
    --no-build) build=0 ;;
    *) echo "setup: unknown option $argument (known: --movie, --no-build)" >&2; exit 2 ;;
  esac
done

# building myofem and rendering a clip to PNG frames and a movie
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libsundials-dev libsuitesparse-dev libopenblas-dev libspectra-dev
  libassimp-dev libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core
  libtomlplusplus-dev libcli11-dev
  ffmpeg                 # render --movie (optional for users: without it render writes the frames only)
)
if ((movie == 0)); then
  packages+=(
    libgtest-dev libbenchmark-dev
    calculix-ccx python3 python3-numpy python3-matplotlib   # references, experiment plots
    python3-vtk9 blender   # the export tests read our .vtu with VTK and play our PC2/MDD in Blender
    slurm-wlm munge        # the farm test starts a throwaway one-node Slurm (tests/farm)
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

((build == 1)) || exit 0
tests=ON
((movie == 1)) && tests=OFF
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMYOFEM_BUILD_TESTS=$tests
if ((movie == 1)); then
  cmake --build build -j"$(nproc)" --target myofem
else
  cmake --build build -j"$(nproc)"
fi
