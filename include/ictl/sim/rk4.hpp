// Classical fourth-order Runge-Kutta, generic over the state type.
#pragma once

namespace ictl {

/// One RK4 step of dx/dt = f(t, x) from (t, x) with step h.
///
/// `State` needs `State + State` and `Scalar * State` (fixed-size Eigen vectors, or any type of a
/// user's with those operators); `f(t, x)` returns the derivative as a `State`. With fixed-size
/// Eigen states every stage lives on the stack: no allocation.
template <class State, class Scalar, class F>
State rk4_step(F&& f, Scalar t, const State& x, Scalar h) {
  const Scalar half = h / Scalar(2);
  const State k1 = f(t, x);
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return State(x + (h / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4));
}

}  // namespace ictl
