// The columns every run logs, in the order of the output contract, then the controller's own. One
// place for them, shared by the built-in simulator and other plants (MuJoCo).
#pragma once

namespace ictl {

template <class Row, class Controller, class MeasurementT, class ReferenceT, class OutputT,
          class TorqueT>
void record_columns(Row& row, double t, const MeasurementT& m, const ReferenceT& ref,
                    const OutputT& out, const TorqueT& tau, const Controller& controller,
                    const typename Controller::State& state) {
  row.add("t", t);
  row.add("q", m.q);
  row.add("dq", m.qd);
  row.add("u", out.u);
  row.add("tau", tau);
  row.add("x", m.x);
  row.add("xd", ref.x);
  row.add("fe", m.fe);
  controller.record(out, state, row);
}

}  // namespace ictl
