#!/usr/bin/env bash
# Builds the benchmarks in Release and runs them with repetitions; the table of docs/performance.md
# comes from this output. Installs what is missing (Google Benchmark; KDL and MuJoCo for the peers).
# Usage: scripts/bench.sh [extra Google Benchmark flags, e.g. --benchmark_filter=Rk4]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" cmake make g++ libeigen3-dev googletest libgtest-dev libbenchmark-dev \
  liborocos-kdl-dev libmujoco-dev libqhull-dev liburdfdom-dev libkdl-parser-dev
source "$root/scripts/build_env.sh"
build="$root/build/bench"
cmake -S "$root" -B "$build" "${ictl_cmake_args[@]}" -DCMAKE_BUILD_TYPE=Release -DICTL_BUILD_TESTS=ON -DICTL_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" -j2 --target ictl_bench
"$build/bench/ictl_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.3 "$@"
