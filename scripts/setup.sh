#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (only those missing), then configures and
# builds it in build/. Used by quickstart.sh and test.sh. Needs root or sudo for apt-get.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev nlohmann-json3-dev libgtest-dev
          libbenchmark-dev libvtk9-dev libosmesa6-dev ffmpeg qt6-base-dev libqt6opengl6-dev
          xvfb xauth libsuitesparse-dev libopenblas0-openmp libopenmpi-dev openmpi-bin libspectra-dev qt6-charts-dev
          clang-format universal-ctags pybind11-dev python3-dev python3-numpy python3-pytest
          jupyter-nbconvert python3-ipykernel python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >&2
fi

build_type="${ANCF_BUILD_TYPE:-Release}"
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" ${ANCF_CMAKE_ARGS:-} > build.log 2>&1 || { cat build.log >&2; exit 1; }
cmake --build build -j "$(nproc)" >> build.log 2>&1 || { tail -50 build.log >&2; exit 1; }
echo "setup: built in build/ (log: build.log)" >&2
