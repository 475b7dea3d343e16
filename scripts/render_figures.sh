#!/usr/bin/env bash
# Renders every paper figure from the CSVs in RESULTS (default: results) into RESULTS/figures.
# Usage: scripts/render_figures.sh [RESULTS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
plots="$here/plots"
results="${1:-results}"
figures="$results/figures"
mkdir -p "$figures"

fig() {  # fig <png name> <script> <csv> <label> [extra args]
  local name="$1" script="$2" csv="$results/$3" label="$4"
  shift 4
  if [[ ! -f "$csv" ]]; then
    echo "render_figures: $csv missing, $name skipped" >&2
    return 1
  fi
  gnuplot -c "$plots/$script" "$csv" "$figures/$name" "$label" "$@"
}

t1=impedance_t1_lissajous.csv
t2=impedance_t2_ring_phased.csv
t2p=impedance_t2_ring.csv
ring=(0.24 0.5 -0.4)  # rho_e, x_o of (42)

fig impedance_fig01.png impedance_fig01.gp     $t1 "Test 1"
fig impedance_fig02.png xy_path.gp             $t1 "Test 1"
fig impedance_fig03.png kinematic_estimates.gp $t1 "Test 1"
fig impedance_fig04.png dynamic_estimates.gp   $t1 "Test 1"
# Figs. 5-9 show the ring run whose path starts beside x(0) (docs/reproduction.md); the same
# figures of (41) as printed carry the suffix _printed.
for v in "" _printed; do
  csv=$t2; label="Test 2"
  if [[ -n "$v" ]]; then csv=$t2p; label="Test 2, (41) as printed"; fi
  fig impedance_fig05$v.png impedance_fig05.gp     $csv "$label"
  fig impedance_fig06$v.png xy_path.gp             $csv "$label" "${ring[@]}"
  fig impedance_fig07$v.png kinematic_estimates.gp $csv "$label"
  fig impedance_fig08$v.png dynamic_estimates.gp   $csv "$label"
  fig impedance_fig09$v.png impedance_fig09.gp     $csv "$label"
done
# [SS]: Figs. 1-15.
fig stiffness_fig01.png stiffness_errors.gp  stiffness_t1_rotradi.csv "Test 1, ROTRADI"
fig stiffness_fig02.png stiffness_force.gp   stiffness_t1_rotradi.csv "Test 1, ROTRADI"
fig stiffness_fig03.png stiffness_torques.gp stiffness_t1_rotradi.csv "Test 1, ROTRADI"
fig stiffness_fig04.png stiffness_errors.gp  stiffness_t1_scara.csv   "Test 1, SCARA"
fig stiffness_fig05.png stiffness_force.gp   stiffness_t1_scara.csv   "Test 1, SCARA"
fig stiffness_fig06.png stiffness_torques.gp stiffness_t1_scara.csv   "Test 1, SCARA" N
fig stiffness_fig07.png stiffness_path.gp    stiffness_t2_rotradi.csv "Test 2, ROTRADI"
fig stiffness_fig08.png stiffness_path.gp    stiffness_t2_scara.csv   "Test 2, SCARA"
fig stiffness_fig09.png stiffness_errors.gp  stiffness_t2_rotradi.csv "Test 2, ROTRADI"
fig stiffness_fig10.png stiffness_torques.gp stiffness_t2_rotradi.csv "Test 2, ROTRADI"
fig stiffness_fig11.png stiffness_singularity.gp stiffness_t3a_rotradi.csv "Test 3a" \
    "$results/stiffness_t3a_rotradi_singularity.csv"
fig stiffness_fig12.png stiffness_errors.gp  stiffness_t3a_rotradi.csv "Test 3a, ROTRADI"
fig stiffness_fig13.png stiffness_torques.gp stiffness_t3a_rotradi.csv "Test 3a, ROTRADI"
fig stiffness_fig14.png stiffness_errors.gp  stiffness_t3b_rotradi.csv "Test 3b, ROTRADI"
fig stiffness_fig15.png stiffness_torques.gp stiffness_t3b_rotradi.csv "Test 3b, ROTRADI (T_2 = 125 N m)"

# The same figures of the runs on MuJoCo (ictl_reproduce_mujoco), where they exist.
if [[ -f "$results/impedance_t1_lissajous_mujoco.csv" ]]; then
  m=impedance_t1_lissajous_mujoco.csv
  fig impedance_fig01_mujoco.png impedance_fig01.gp     $m "Test 1 on MuJoCo"
  fig impedance_fig02_mujoco.png xy_path.gp             $m "Test 1 on MuJoCo"
  fig impedance_fig03_mujoco.png kinematic_estimates.gp $m "Test 1 on MuJoCo"
  fig impedance_fig04_mujoco.png dynamic_estimates.gp   $m "Test 1 on MuJoCo"
fi
if [[ -f "$results/stiffness_t1_rotradi_mujoco.csv" ]]; then
  m=stiffness_t1_rotradi_mujoco.csv
  fig stiffness_fig01_mujoco.png stiffness_errors.gp  $m "Test 1, ROTRADI on MuJoCo"
  fig stiffness_fig02_mujoco.png stiffness_force.gp   $m "Test 1, ROTRADI on MuJoCo"
  fig stiffness_fig03_mujoco.png stiffness_torques.gp $m "Test 1, ROTRADI on MuJoCo"
fi
if [[ -f "$results/stiffness_t1_scara_mujoco.csv" ]]; then
  m=stiffness_t1_scara_mujoco.csv
  fig stiffness_fig04_mujoco.png stiffness_errors.gp  $m "Test 1, SCARA on MuJoCo"
  fig stiffness_fig05_mujoco.png stiffness_force.gp   $m "Test 1, SCARA on MuJoCo"
  fig stiffness_fig06_mujoco.png stiffness_torques.gp $m "Test 1, SCARA on MuJoCo" N
fi

# The Franka Panda (ictl_reproduce_panda): each run in the continuous law, at 1 kHz and on MuJoCo.
for v in "" _1khz _mujoco; do
  where=""
  case "$v" in _1khz) where=", 1 kHz loop";; _mujoco) where=", 1 kHz loop on MuJoCo";; esac
  if [[ -f "$results/panda_stiffness_press$v.csv" ]]; then
    fig panda_stiffness_press$v.png panda_stiffness.gp panda_stiffness_press$v.csv \
        "Panda, [SS] law: settle on the table and press$where" 0.05
  fi
  if [[ -f "$results/panda_stiffness_slide$v.csv" ]]; then
    fig panda_stiffness_slide$v.png panda_stiffness.gp panda_stiffness_slide$v.csv \
        "Panda, [SS] law: slide 20 cm on the table and back$where" 0.05
  fi
  for scene in press slide; do
    # the pose law beside the position law on the same scene (its continuous run)
    if [[ -f "$results/panda_stiffness_${scene}_pose$v.csv" && -f "$results/panda_stiffness_${scene}_pose_position_law.csv" ]]; then
      fig panda_stiffness_${scene}_pose$v.png panda_pose.gp panda_stiffness_${scene}_pose$v.csv \
          "Panda, [SS] law on the pose ($scene, friction at the tip) beside the position law$where" \
          "$results/panda_stiffness_${scene}_pose_position_law.csv"
    fi
  done
  if [[ -f "$results/panda_impedance_tool_pose$v.csv" ]]; then
    fig panda_impedance_tool_pose$v.png panda_impedance.gp panda_impedance_tool_pose$v.csv \
        "Panda, [AI] law on the pose (orientation held), tool and payload unknown$where" \
        0.107 0.1 2.035522
    if [[ -f "$results/panda_impedance_tool$v.csv" ]]; then
      fig panda_impedance_tool_pose_tilt$v.png panda_tilt.gp panda_impedance_tool_pose$v.csv \
          "Panda, [AI] law: the tool's tilt on the circle, pose law and position law$where" \
          "$results/panda_impedance_tool$v.csv"
    fi
  fi
  if [[ -f "$results/panda_impedance_tool$v.csv" ]]; then
    # link 7 to flange 0.107 m; the tool 0.1 m; link 7 with tool and payload 2.0355 kg
    fig panda_impedance_tool$v.png panda_impedance.gp panda_impedance_tool$v.csv \
        "Panda, [AI] law, tool and payload unknown: a circle, then against a wall$where" \
        0.107 0.1 2.035522
  fi
done

# The comparison of controllers (ictl_arena, docs/comparison.md).
if [[ -f "$results/arena_chart.csv" ]]; then
  fig arena_chart.png arena_chart.gp arena_chart.csv \
      "Panda, 1 kHz behind the Franka interface: the library's laws and the baselines"
fi
if [[ -f "$results/arena_trace_step.csv" ]]; then
  fig arena_step.png arena_trace.gp arena_trace_step.csv \
      "Panda: a step of x_d by 0.4 m and of the orientation by 90 deg at 0.5 s" step
fi
for v in 025 050; do
  if [[ -f "$results/arena_trace_impact_$v.csv" ]]; then
    fig arena_impact_$v.png arena_trace.gp arena_trace_impact_$v.csv \
        "Panda: the tool hits a 10^4 N/m table at 0.${v#0} m/s" impact
  fi
done

echo "figures in $figures"
