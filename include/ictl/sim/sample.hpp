// One logged tick of a fixed-period run, shared by the runners that have ticks
// (ictl::simulate_sampled, ictl::mujoco::run) and by their logging.
#pragma once

#include "ictl/core/types.hpp"

namespace ictl {

template <class Controller>
struct Sample {
  double t = 0;
  typename Controller::MeasurementType measurement;  ///< the plant as it is: q, qd, x, f_e
  typename Controller::MeasurementType measured;     ///< what the controller read (sensor model)
  typename Controller::Reference reference;
  typename Controller::Output output;
  typename Controller::State controller_state;  ///< before this tick's step
  Vector<typename Controller::Scalar, Controller::N> tau =
      Vector<typename Controller::Scalar, Controller::N>::Zero();  ///< after the actuator limits
};

}  // namespace ictl
