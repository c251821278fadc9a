#!/usr/bin/env bash
# Configure and build drft (Release) into build/ (or $DRFT_BUILD_DIR).
# Extra arguments are passed to cmake at configure time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DRFT_BUILD_DIR:-$root/build}"
jobs="${DRFT_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${DRFT_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build" -j "$jobs"
