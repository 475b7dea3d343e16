#!/usr/bin/env bash
# Builds everything with warnings as errors (the library's programs, tests, benchmarks and the
# Python module) and runs the whole test suite with ctest (the Python tests with pytest among
# them). Installs what is missing first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" cmake make g++ libeigen3-dev googletest libgtest-dev libbenchmark-dev \
  liborocos-kdl-dev libmujoco-dev libqhull-dev doxygen liburdfdom-dev libkdl-parser-dev \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-dask \
  python3-distributed
build="$root/build/test"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DICTL_WERROR=ON >/dev/null
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
