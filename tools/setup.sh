#!/usr/bin/env bash
# Installs the Debian packages myofem needs (skipping those already present),
# then configures and builds it in build/ (Release).
#   tools/setup.sh            install + build
#   tools/setup.sh --no-build install only
#   tools/setup.sh --fuzz     also what tools/fuzz.sh needs (clang and libFuzzer), not the frog movie
set -euo pipefail
cd "$(dirname "$0")/.."

build=1
fuzz=0
for arg in "$@"; do
  case "$arg" in
    --no-build) build=0 ;;
    --fuzz) fuzz=1 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libsundials-dev libsuitesparse-dev libopenblas-dev libspectra-dev
  libassimp-dev libosmesa6-dev libpng-dev
  libtomlplusplus-dev libcli11-dev libgtest-dev libbenchmark-dev
  calculix-ccx python3 python3-numpy python3-matplotlib
  python3-vtk9 blender   # the export tests read our .vtu with VTK and play our PC2/MDD in Blender
  slurm-wlm munge        # the farm test starts a throwaway one-node Slurm (tests/farm)
  ffmpeg                 # render --movie (optional for users; the movie test encodes one)
  time                   # GNU time: a fuzz finding's replay bounds its peak memory
)
# tools/fuzz.sh: clang with its libFuzzer and sanitizer runtimes
((fuzz)) && packages+=(clang libclang-rt-14-dev)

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

((build)) || exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
