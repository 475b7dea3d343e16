"""The scenarios by name, and running one: ictl.run(scenario) returns the output contract's
columns as numpy arrays and the run's summary (the figures ictl_reproduce prints)."""

import numpy as np

from . import _ictl
from ._paths import MODEL_DIR

SCENARIOS = {
    "impedance_t1_lissajous": _ictl.impedance_t1_lissajous,
    "impedance_t2_ring": _ictl.impedance_t2_ring,
    "impedance_t2_ring_phased": _ictl.impedance_t2_ring_phased,
    "stiffness_t1_rotradi": _ictl.stiffness_t1_rotradi,
    "stiffness_t1_scara": _ictl.stiffness_t1_scara,
    "stiffness_t2_rotradi": _ictl.stiffness_t2_rotradi,
    "stiffness_t2_scara": _ictl.stiffness_t2_scara,
    "stiffness_t3a_rotradi": _ictl.stiffness_t3a_rotradi,
    "stiffness_t3b_rotradi": _ictl.stiffness_t3b_rotradi,
}
for _name in ("panda_stiffness_press", "panda_stiffness_slide", "panda_impedance_tool"):
    if hasattr(_ictl, _name):
        SCENARIOS[_name] = getattr(_ictl, _name)


def scenario_names():
    """Every scenario this build has (the Panda's need urdfdom)."""
    return sorted(SCENARIOS)


def scenario(name):
    """A fresh scenario object by name; change its fields, then run() it."""
    try:
        return SCENARIOS[name]()
    except KeyError:
        raise ValueError(f"unknown scenario {name!r}; known: {', '.join(scenario_names())}") from None


class Run:
    """One run: `columns`, a dict of 1-d float64 arrays named as the CSV's columns (t, q1..qn,
    dq1.., u1.., tau1.., x1.., xd1.., fe1.., then the controller's and the paper's), and
    `summary`, a dict of the run's figures (diverged, peak torque, margin, tracking error...)."""

    def __init__(self, columns, summary):
        self.columns = columns
        self.summary = summary

    def __getitem__(self, name):
        return self.columns[name]

    def matrix(self, prefix):
        """The columns prefix1..prefixK stacked as a (rows, K) array, e.g. run.matrix("q")."""
        k = 1
        cols = []
        while f"{prefix}{k}" in self.columns:
            cols.append(self.columns[f"{prefix}{k}"])
            k += 1
        if not cols:
            raise KeyError(f"no columns {prefix}1, {prefix}2, ...")
        return np.column_stack(cols)

    def __repr__(self):
        rows = len(next(iter(self.columns.values()))) if self.columns else 0
        return f"<ictl.Run: {rows} rows, {len(self.columns)} columns, diverged={self.summary.get('diverged')}>"


def run(scenario, *, period=None, sensor=None, loop=None, columns=True):
    """Runs `scenario` (a scenario object, an ictl.ArmScenario or a name).

    period: None for the continuous formulation (the scenario's RK4 step), or the period [s] of a
        fixed-period loop (ictl::step, zero-order hold; the plant at the scenario's step).
    sensor: an ictl.Sensor read at every tick (needs a period).
    loop: "mujoco" runs a paper scenario with MuJoCo as the plant (without Coulomb friction,
        which MuJoCo's joints do not model; ictl_reproduce_mujoco); the Panda scenarios run
        "sampled" (1 kHz, the 1000 N m/s rate limit; the default) or "continuous".
    columns: False to skip the columns (a sweep needs only the summary).

    An ictl.ArmScenario (a user's arm) runs as its fields say; period, sensor and loop ("library",
    "mujoco") override them when given.

    The simulation runs with the GIL released, so runs in threads use all cores. A run that
    diverges is not an exception: summary["diverged"] is True and the columns end there."""
    if isinstance(scenario, str):
        scenario = globals()["scenario"](scenario)
    if hasattr(scenario, "build_law"):  # an ictl.ArmScenario: period None keeps its own
        return scenario.run(period=period, sensor=sensor, loop=loop, columns=columns)
    panda = type(scenario).__name__.startswith("Panda")
    if panda:
        if period is not None:
            raise ValueError("the Panda scenarios run at 1 kHz (loop='sampled') or continuously")
        cols, summary = _ictl._run(scenario, loop=loop or "sampled", sensor=sensor,
                                   columns=columns, urdf_dir=f"{MODEL_DIR}/urdf")
    elif loop == "mujoco":
        if not _ictl.have_mujoco:
            raise RuntimeError("this build of ictl has no MuJoCo (apt-get install libmujoco-dev)")
        if period is not None or sensor is not None:
            raise ValueError("the MuJoCo runner runs at MuJoCo's step with exact readings")
        cols, summary = _ictl._run_mujoco(scenario, f"{MODEL_DIR}/mjcf", columns=columns)
    elif loop is not None:
        raise ValueError(f"loop={loop!r}: a paper scenario takes loop=None or 'mujoco'")
    else:
        cols, summary = _ictl._run(scenario, period=period, sensor=sensor, columns=columns)
    return Run(cols, summary)
