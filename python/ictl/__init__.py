"""ictl: interaction controllers for robot manipulators, from Python.

The C++ library's models, both laws ([AI]'s adaptive impedance law and [SS]'s saturating
stiffness law), their design check and tuning tool, the paper scenarios and the Panda scenarios,
the sensor model and (where MuJoCo is present) the MuJoCo runner; and parameter sweeps that run
on all cores or on a Dask cluster (ictl.sweep, the ictl-sweep command).

    import ictl
    s = ictl.scenario("impedance_t1_lissajous")
    s.gains.Gamma_d = s.gains.Gamma_d / 10
    run = ictl.run(s, period=1e-3)
    run.columns["x1"], run.summary["tracking_error_tail"]
"""

from . import _ictl
from ._ictl import (  # noqa: F401
    AdaptiveImpedance,
    ChainDescription,
    DesignRule,
    ImpedanceGains,
    ImpedanceScenario,
    Environment,
    Model,
    Reference,
    SaturatingStiffness,
    Sensor,
    StiffnessForm,
    StiffnessScenario,
    __version__,
    chain,
    have_mujoco,
    have_urdf,
    rotradi,
    scara,
    tune,
    two_link_arm,
)
from ._paths import MODEL_DIR
from .comparison import arena, arena_run, arena_stress_specs, stress_class  # noqa: F401
from .arm import ArmScenario, circle, free, hold, line, move, plane, simulate, waypoints  # noqa: F401
from .scenarios import SCENARIOS, Run, run, scenario, scenario_names  # noqa: F401

if have_urdf:
    from ._ictl import load_urdf  # noqa: F401
if have_mujoco:
    from ._ictl import load_mjcf  # noqa: F401


def model_dir():
    """Where the robot description files are (urdf/ and mjcf/ below it)."""
    return MODEL_DIR
