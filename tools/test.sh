#!/usr/bin/env bash
# Install dependencies, build, and run every test (ctest).
#   tools/test.sh              Release build in build/, full suite (MPI build included)
#   tools/test.sh --sanitize   ASan + UBSan build in build-sanitize/, full suite
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tools/install-deps.sh"

mode="release"
for a in "$@"; do
  case "$a" in
    --sanitize) mode="sanitize" ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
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
ctest --output-on-failure -j "$(nproc)" --timeout 600
