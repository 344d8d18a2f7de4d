#!/usr/bin/env bash
# Builds and runs the C++ tests against another supported MuJoCo (README, "MuJoCo versions"):
#   bash scripts/test-mujoco-version.sh 3.12.0
# It has a venv and a build folder of its own (.venv-mujoco-X, build-mujoco-X), so the default
# build stays as it is. run-tests.sh calls it for every version besides the default.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
version="${1:?usage: test-mujoco-version.sh VERSION}"
GLIDER_CMAKE_ARGS="-DGLIDER_BUILD_BENCH=OFF" GLIDER_MUJOCO_VERSION="$version" GLIDER_VENV=".venv-mujoco-$version" \
  GLIDER_BUILD_DIR="build-mujoco-$version" bash scripts/setup.sh
ctest --test-dir "build-mujoco-$version" --output-on-failure -j"$(nproc)"
