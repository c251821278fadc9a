#!/usr/bin/env bash
# Install every Debian package drft needs to build, test and benchmark.
# Idempotent: does nothing (no apt-get update) when all packages are present.
#   tools/install-deps.sh          build + test dependencies
#   DRFT_EXTRA_PACKAGES="pkg ..." tools/install-deps.sh   also optional extras
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libsundials-dev libeigen3-dev libgsl-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libcairo2-dev libopenmpi-dev openmpi-bin
  python3
  lammps   # provides lmp: the LAMMPS bridge tests (docs/dem.md, "LAMMPS bridge"); they skip without it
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

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
