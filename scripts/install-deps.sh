#!/usr/bin/env bash
# Installs every Debian 12 package that Active SLAM Studio needs to build, test and run.
# Idempotent: when all packages are present it does nothing (no apt-get update, no sudo).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core libraries
  libeigen3-dev libbullet-dev libassimp-dev liburdfdom-dev liburdfdom-headers-dev
  nlohmann-json3-dev zlib1g-dev libpng-dev libopencv-dev
  # neural networks: libtorch with an optimised BLAS (the reference BLAS is 8-10x slower)
  libtorch-dev libopenblas0-openmp
  # GUI
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libgl-dev libxkbcommon-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
)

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

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: not root and no sudo; install these packages: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
