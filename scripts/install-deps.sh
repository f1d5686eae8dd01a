#!/usr/bin/env bash
# Installs the Debian 12 packages ritstar builds with, only those that are missing (idempotent).
set -euo pipefail
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libtbb-dev libembree-dev libnanoflann-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev libhwy-dev
  liburdfdom-dev liborocos-kdl-dev
  libassimp-dev  # COLLADA meshes of URDF collision elements (geometry/mesh.cpp)
  libompl-dev ompl-demos
  python3 python3-matplotlib
  slurm-wlm munge  # scripts/ci/outputs.sh runs the Slurm job-array script on a one-node cluster
  clang-14 libclang-rt-14-dev  # scripts/ci/fuzz.sh: clang and its libFuzzer/ASan/UBSan runtimes
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: run as root (or install these packages yourself): ${missing[*]}" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
