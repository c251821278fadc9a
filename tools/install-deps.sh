#!/usr/bin/env bash
# Install every Debian package drft needs to build, test and benchmark, and the npm packages of
# the browser tests (puppeteer-core in tests/browser, driving Debian's chromium; no browser download).
# Idempotent: does nothing (no apt-get update, no npm) when everything is present.
#   tools/install-deps.sh          build + test dependencies
#   DRFT_EXTRA_PACKAGES="pkg ..." tools/install-deps.sh   also optional extras
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libsundials-dev libeigen3-dev libgsl-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libcairo2-dev libopenmpi-dev openmpi-bin
  python3
  python3-dev pybind11-dev python3-pytest python3-numpy python3-matplotlib  # the Python module drft (docs/python.md)
  lammps   # provides lmp: the LAMMPS bridge tests (docs/dem.md, "LAMMPS bridge"); they skip without it
  chromium nodejs
)
# shellcheck disable=SC2206
extra=(${DRFT_EXTRA_PACKAGES:-})
packages+=("${extra[@]}")

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
browser_tests="$root/tests/browser"

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Browser tests: puppeteer-core at the locked version (npm ci), only when not installed yet.
if [ ! -d "$browser_tests/node_modules/puppeteer-core" ]; then
  if ! command -v npm >/dev/null 2>&1; then
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends npm || true
  fi
  if command -v npm >/dev/null 2>&1; then
    echo "install-deps: npm ci in tests/browser (puppeteer-core)"
    (cd "$browser_tests" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --silent) ||
      echo "install-deps: npm ci failed; the browser tests will be skipped" >&2
  else
    echo "install-deps: no npm; the browser tests will be skipped" >&2
  fi
fi
