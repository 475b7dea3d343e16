#!/usr/bin/env bash
# Regenerates every paper result: installs what is missing, builds in Release, runs all scenarios,
# writes results/<scenario>.csv and results/figures/*.png at the repository root, prints a summary.
# Extra arguments go to ictl_reproduce (e.g. --clip, --step 1e-5, a scenario name). With MuJoCo
# installed (it is, from Debian, unless the install fails), the runs on MuJoCo are added; with
# urdfdom, the Franka Panda scenarios (ictl_reproduce_panda) and the PUMA 560 from its URDF
# (ictl_urdf_arm), and the comparison of controllers (ictl_arena). With --sweeps (they take longer),
# also the two example sweeps of the Python module (python/examples/sweep_*.py): tables
# results/sweep_*.csv and maps results/figures/sweep_*.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sweeps=0
args=()
for a in "$@"; do
  if [[ "$a" == "--sweeps" ]]; then sweeps=1; else args+=("$a"); fi
done
set -- "${args[@]+"${args[@]}"}"
"$root/scripts/install_deps.sh" cmake make g++ libeigen3-dev gnuplot-nox libmujoco-dev libqhull-dev \
  liburdfdom-dev
source "$root/scripts/build_env.sh"
build="$root/build/release"
cmake -S "$root" -B "$build" "${ictl_cmake_args[@]}" -DCMAKE_BUILD_TYPE=Release -DICTL_BUILD_TESTS=OFF \
  -DICTL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j2 --target ictl_reproduce
echo
"$build/examples/ictl_reproduce" --out "$root/results" "$@"
# The same controllers on MuJoCo, when MuJoCo is there (the target exists only then).
if cmake --build "$build" -j2 --target ictl_reproduce_mujoco >/dev/null 2>&1; then
  echo
  "$build/examples/ictl_reproduce_mujoco" --out "$root/results"
fi
# The Franka Panda scenarios (ictl::urdf from Debian's liburdfdom-dev; the target exists only then).
if cmake --build "$build" -j2 --target ictl_reproduce_panda >/dev/null 2>&1; then
  echo
  "$build/examples/ictl_reproduce_panda" --out "$root/results"
fi
# A user's 6-joint arm from its URDF (the PUMA 560): both laws on the position and on the pose, on
# the library's plant and on MuJoCo (urdf_arm_*.csv, puma560_*_pose.csv; needs urdfdom and MuJoCo).
if cmake --build "$build" -j2 --target ictl_urdf_arm >/dev/null 2>&1; then
  echo
  "$build/examples/ictl_urdf_arm" "$root/models/urdf" "$root/results"
fi
# The comparison of controllers: both laws and the baselines on the Panda's scenes behind the
# Franka interface (arena.csv, arena_trace_*.csv; needs urdfdom, MuJoCo when it is there).
if cmake --build "$build" -j2 --target ictl_arena >/dev/null 2>&1; then
  echo
  "$build/examples/ictl_arena" --out "$root/results"
fi
echo
"$root/scripts/render_figures.sh" "$root/results"
if [[ $sweeps -eq 1 ]]; then
  "$root/scripts/install_deps.sh" pybind11-dev python3-dev python3-numpy python3-matplotlib \
    python3-dask python3-distributed
  cmake -S "$root" -B "$build" -DICTL_BUILD_PYTHON=ON >/dev/null
  cmake --build "$build" -j2 --target ictl_python
  echo
  for s in sweep_loop_rate sweep_panda_stiffness arena_stress; do
    PYTHONPATH="$build/python" /usr/bin/python3 "$root/python/examples/$s.py" "$root/results"
  done
fi
echo "CSV files in $root/results"
