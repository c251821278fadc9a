#!/usr/bin/env bash
# Install dependencies, build, and run every test (ctest: GoogleTest suites, scripts, the Python
# module's pytest suites python_* when it is built).
#   tools/test.sh              Release build in build/, full suite (MPI build included)
#   tools/test.sh --sanitize   ASan + UBSan build in build-sanitize/, full suite, halt on the first
#                              error (a test labelled sanitize_skip would be left out; none is today;
#                              this build has no Python module, so the python_* tests are not registered)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"

mode="release"
for a in "$@"; do
  case "$a" in
    --sanitize) mode="sanitize" ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option $a" >&2; exit 2 ;;
  esac
done

if [ "$mode" = "sanitize" ]; then
  export DRFT_BUILD_DIR="${DRFT_BUILD_DIR:-$root/build-sanitize}"
  DRFT_BUILD_TYPE=RelWithDebInfo "$root/tools/build.sh" -DDRFT_SANITIZE=address,undefined -DDRFT_WITH_MPI=OFF \
    -DDRFT_BUILD_BENCH=OFF
else
  export DRFT_BUILD_DIR="${DRFT_BUILD_DIR:-$root/build}"
  "$root/tools/build.sh" -DDRFT_WITH_MPI=ON
fi
cd "$DRFT_BUILD_DIR"
if [ "$mode" = "sanitize" ]; then
  # Any report fails the test: ASan aborts, UBSan halts (-fno-sanitize-recover), LSan checks leaks.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp:print_suppressions=0}"
  ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE sanitize_skip
else
  ctest --output-on-failure -j "$(nproc)" --timeout 600
fi
