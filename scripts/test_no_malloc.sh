#!/usr/bin/env bash
# The whole test suite once more, in a Debug build (assertions on, -O1 to keep it quick) with
# EIGEN_RUNTIME_NO_MALLOC: inside every allocation-guarded scope Eigen itself asserts on allocation.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" cmake make g++ libeigen3-dev googletest libgtest-dev
build="$root/build/debug-no-malloc"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
  -DICTL_EIGEN_NO_MALLOC=ON -DICTL_BUILD_BENCHMARKS=OFF -DICTL_WERROR=ON >/dev/null
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
