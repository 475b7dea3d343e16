#!/usr/bin/env bash
# Checks the code against .clang-format and .clang-tidy and builds the API reference; fails on any
# finding or Doxygen warning.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh" cmake make g++ libeigen3-dev googletest libgtest-dev clang-format clang-tidy \
  doxygen libbenchmark-dev liborocos-kdl-dev libmujoco-dev libqhull-dev
cd "$root"
mapfile -t files < <(git ls-files '*.hpp' '*.cpp')
clang-format --dry-run -Werror "${files[@]}"
build="$root/build/lint"
cmake -S "$root" -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DICTL_BUILD_BENCHMARKS=ON >/dev/null
# Headers are checked through the sources that include them (HeaderFilterRegex).
# clang-tidy reports its suppressed (system header) warnings as a count on stderr: filtered out.
# tests/install/consumer is a separate project (built by the install test), not in this database.
git ls-files 'examples/*.cpp' 'tests/*.cpp' 'bench/*.cpp' ':!:tests/install/*' |
  xargs -P 2 -n 1 clang-tidy -p "$build" --quiet 2> >(grep -v "warnings generated" >&2)
# The API reference: Doxygen fails on any warning (docs/Doxyfile.in).
cmake --build "$build" --target docs
echo "lint: clean (format, clang-tidy, Doxygen)"
