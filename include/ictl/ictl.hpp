// Everything of the library in one include (the optional MuJoCo adapter, ictl/mujoco/plant.hpp
// and ictl/mujoco/arm_run.hpp, is included on its own: it needs MuJoCo).
#pragma once

#include "ictl/version.hpp"

#include "ictl/core/pose.hpp"
#include "ictl/core/rotation.hpp"
#include "ictl/core/types.hpp"

#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/panda.hpp"
#include "ictl/models/chain/paper_robots.hpp"
#include "ictl/models/friction.hpp"
#include "ictl/models/inverse_kinematics.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#include "ictl/models/two_link_arm.hpp"

#include "ictl/baselines/clip_layer.hpp"
#include "ictl/baselines/franka_cartesian_impedance.hpp"
#include "ictl/baselines/joint_impedance.hpp"
#include "ictl/baselines/operational_space.hpp"
#include "ictl/saturation/functions.hpp"

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/fixed_period.hpp"
#include "ictl/controllers/pose_stiffness.hpp"
#include "ictl/controllers/potentials.hpp"
#include "ictl/controllers/rate_limit.hpp"
#include "ictl/controllers/robot_interface.hpp"
#include "ictl/controllers/sampled_loop.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/controllers/stiffness_design.hpp"

#include "ictl/environment/free_space.hpp"
#include "ictl/environment/plane.hpp"
#include "ictl/environment/ring.hpp"
#include "ictl/environment/space_environment.hpp"

#include "ictl/trajectories/planar.hpp"
#include "ictl/trajectories/space_reference.hpp"
#include "ictl/trajectories/spatial.hpp"
#include "ictl/trajectories/waypoints.hpp"

#include "ictl/sim/arm_run.hpp"
#include "ictl/sim/closed_loop.hpp"
#include "ictl/sim/forward_dynamics.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/rk4.hpp"
#include "ictl/sim/run_report.hpp"
#include "ictl/sim/sample.hpp"
#include "ictl/sim/sampled.hpp"
#include "ictl/sim/simulate.hpp"

#include "ictl/io/csv.hpp"
#include "ictl/io/record.hpp"

#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
