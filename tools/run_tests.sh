#!/usr/bin/env bash
# Sets up (packages + build) and runs the whole test suite through CTest.
#   tools/run_tests.sh             the Release build in build/
#   tools/run_tests.sh --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer (Debug, -O1,
#                                  -fno-omit-frame-pointer) in its own build-sanitize/, the whole
#                                  suite; fails on any sanitizer report, also from a myofem that a
#                                  test runs (reports: build-sanitize/sanitizer-reports/)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" != "--sanitize" ]; then
  tools/setup.sh
  ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
  exit 0
fi

tools/setup.sh --no-build
build=build-sanitize
# Debug keeps every assertion (Eigen's index checks included); -O1 as ASan's
# documentation advises: -O0 Eigen is too slow for the suite's dynamics
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DMYOFEM_SANITIZE=ON \
  -DMYOFEM_TEST_TIMEOUT=3000
cmake --build "$build" -j"$(nproc)"

reports="$PWD/$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
# every report goes to a file (a test may not show a child's stderr) and ends
# the process with 99, which no test takes for myofem's own exit codes
export ASAN_OPTIONS="log_path=$reports/asan:exitcode=99:detect_leaks=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1:exitcode=99"
# (print_suppressions=0: a run whose only leaks are suppressed writes nothing)
export LSAN_OPTIONS="suppressions=$PWD/tests/render/lsan_suppressions.txt:print_suppressions=0"
# the tests' own limits on a child's run (tests/app/run_command.hpp) stretch with it
export MYOFEM_TEST_TIME_SCALE=10
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 3000 || status=$?
if compgen -G "$reports/*" >/dev/null; then
  echo "run_tests: sanitizer reports:"
  for f in "$reports"/*; do
    echo "== $f"
    cat "$f"
  done
  exit 1
fi
exit "$status"
