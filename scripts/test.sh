#!/usr/bin/env bash
# Builds with warnings as errors what the tests run (the library's programs, the tests and the
# Python module) and runs the whole test suite with ctest (the Python tests with pytest among
# them). Installs what is missing first; ends with how long it took. The benchmarks are built by
# scripts/bench.sh, and in CI by scripts/lint.sh --ci. Optimised at -O1, not Release's -O3: GCC
# keeps the floating-point semantics at every level (the paper runs' CSVs are identical byte for
# byte), the build takes a third less time and the suite runs as fast (docs/performance.md, "Build
# time"); speed is measured by scripts/bench.sh and the paper runs made by scripts/reproduce.sh,
# both at -O3.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" cmake make g++ ccache libeigen3-dev googletest libgtest-dev \
  liborocos-kdl-dev libmujoco-dev libqhull-dev doxygen liburdfdom-dev \
  libkdl-parser-dev pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib \
  python3-dask python3-distributed
source "$root/scripts/build_env.sh"
build="$root/build/test"
cmake -S "$root" -B "$build" "${ictl_cmake_args[@]}" -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" -DICTL_WERROR=ON \
  -DICTL_BUILD_PYTHON=ON -DICTL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2
ctest --test-dir "$build" --output-on-failure -j2
echo "test: build and every test in $(ictl_elapsed)"
