#!/usr/bin/env bash
# Coverage-guided fuzzing of myofem's readers with clang's libFuzzer:
#
#   tools/fuzz.sh TARGET SECONDS [libFuzzer option...]
#
#   TARGET   inp_reader | scene | trajectory_cache | surface | cage   (tests/fuzz/fuzz_<TARGET>.cpp)
#   SECONDS  how long to fuzz
#
# Builds the targets in build-fuzz/ (clang, ASan + UBSan, Debug at -O1: every
# assertion on), seeds build-fuzz/corpus/TARGET with the shipped scenes, decks
# and surfaces and tests/fuzz/seeds/, and runs TARGET with a one-second limit
# per input (-timeout=1) and 2 GB of memory (-rss_limit_mb=2048). Inputs that
# crash, hang, run out of memory or break a harness check land in
# build-fuzz/findings/TARGET/ (crash-*, timeout-*, oom-*); keep each one in
# tests/data/fuzz/TARGET/ (ctest replays them through myofem) and fix it.
# The last line is libFuzzer's summary: executions, coverage (cov: edges,
# ft: features), corpus size.
#
# The packages it needs (clang, libFuzzer's runtime) are in tools/setup.sh --fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."

if (($# < 2)); then
  sed -n '2,20p' "$0" >&2
  exit 2
fi
target="${1#fuzz_}"
seconds="$2"
shift 2
case "$target" in
  inp_reader | scene | trajectory_cache | surface | cage) ;;
  *)
    echo "fuzz.sh: unknown target '$target' (inp_reader, scene, trajectory_cache, surface, cage)" >&2
    exit 2
    ;;
esac

tools/setup.sh --fuzz --no-build
build=build-fuzz
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  -DMYOFEM_FUZZ=ON -DMYOFEM_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target "fuzz_$target" -j"$(nproc)"

corpus="$build/corpus/$target"
findings="$build/findings/$target"
mkdir -p "$corpus" "$findings"
seed() { for f in "$@"; do [ -f "$f" ] && cp -n "$f" "$corpus/" || true; done; }
case "$target" in
  inp_reader) seed assets/*.inp tests/data/ccx/*_mesh.inp tests/data/ccx_hyperelastic/*_mesh.inp ;;
  scene) seed scenes/*.toml tests/data/ccx/*.toml tests/fuzz/seeds/trajectory_cache/*.toml ;;
  trajectory_cache) seed tests/fuzz/seeds/trajectory_cache/*.cache ;;
  surface | cage)
    # the harness takes the first byte as the format: 0 obj, 1 stl, 2 ply, 3 off
    seeds=(assets/*.obj tests/fuzz/seeds/surface/*)
    [ "$target" = cage ] && seeds=(tests/fuzz/seeds/cage/* tests/fuzz/seeds/surface/*)
    # the findings kept (without their format byte), so that a fixed one stays fixed
    seeds+=(tests/data/fuzz/"$target"/*)
    for f in "${seeds[@]}"; do
      case "$f" in
        *.obj) format='\000' ;; *.stl) format='\001' ;; *.ply) format='\002' ;; *.off) format='\003' ;; *) continue ;;
      esac
      out="$corpus/seed_$(basename "$f")"
      [ -f "$out" ] || { printf "$format"; cat "$f"; } >"$out"
    done
    ;;
esac
# every finding kept so far, so that a fixed one stays fixed
case "$target" in surface | cage) ;; *) seed tests/data/fuzz/"$target"/* ;; esac

# a second an input for every target: caging the 144-triangle spindle seed
# takes ~0.7 s of CPU in this build, once Eigen's templates are left without
# coverage tracing (tests/fuzz/coverage_ignorelist.txt; 5 s with it)
timeout=1
# assimp under ASan takes ~0.3 s for a 50 KB OBJ: shorter surfaces, more runs
max_len=65536
[ "$target" = surface ] || [ "$target" = cage ] && max_len=8192
# the harnesses write their inputs under TMPDIR
scratch="$(mktemp -d "${TMPDIR:-/tmp}/myofem_fuzz.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
TMPDIR="$scratch" ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=1" \
  LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan_suppressions.txt" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  "$build/tests/fuzz/fuzz_$target" "$corpus" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
  -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$findings/" "$@" 2>&1 |
  tee "$build/fuzz_$target.log" | grep -E '^#[0-9]+[[:space:]]+(INITED|DONE|pulse)|^==|ERROR|SUMMARY|Test unit|stat::' ||
  true
echo "fuzz.sh: $target: $(grep -E '^#[0-9]+[[:space:]]+DONE' "$build/fuzz_$target.log" | tail -1)"
echo "fuzz.sh: findings in $findings: $(ls "$findings" | wc -l)"
