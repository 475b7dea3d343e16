"""A user's own arm: either law on any chain with a reference, an environment, a sensor and a loop
period of one's choosing, on the library's plant or on MuJoCo (ictl::run_arm in C++).

``simulate(law, reference, ...)`` runs a law object already built (ictl.SaturatingStiffness or
ictl.AdaptiveImpedance on a chain) and returns an ictl.Run with the scenarios' columns and an arm
summary. ``ArmScenario`` holds a whole run as plain data (the URDF, the law and its gains, the
reference, the environment, the loop), so that ``ictl.run`` runs it and ``ictl.sweep`` varies any
of its fields, in threads or on Dask workers (it pickles).

    arm = ictl.ArmScenario("press", urdf="puma560.urdf", base="base_link", tip="tool0",
                           law="stiffness", gains=dict(K_P=1500, K_D=100, T=[...]),
                           reference=ictl.hold([0.5, 0.1, 0.3]),
                           environment=ictl.plane([0, 0, 0.32], [0, 0, 1], 2e4),
                           q0=[...], duration=3, period=1e-3)
    run = ictl.run(arm)
"""

import copy
import os
from types import SimpleNamespace

from . import _ictl
from .scenarios import Run


def hold(x):
    """x_d held from t = 0."""
    return _ictl.Reference.hold(x)


def line(start, end, duration):
    """The straight line at constant speed, then `end` held."""
    return _ictl.Reference.line(start, end, duration)


def waypoints(start, points, durations):
    """From `start` through each point at constant speed, the last one held."""
    return _ictl.Reference.waypoints(start, list(points), list(durations))


def move(start, end, duration, start_time=0.0):
    """The straight line with the minimum-jerk profile (x_d C^2 in time)."""
    return _ictl.Reference.move(start, end, duration, start_time)


def circle(centre, normal, start, omega, ramp=0.0):
    """The circle through `start` about `centre` in the plane of `normal`, at omega rad/s after a
    minimum-jerk ramp of `ramp` seconds."""
    return _ictl.Reference.circle(centre, normal, start, omega, ramp)


def plane(point, normal, k_e):
    """A plane the tool point presses on: a point on it, its normal towards the free side, its
    stiffness k_e [N/m] (the unilateral spring (8))."""
    return _ictl.Environment.plane(point, normal, k_e)


def free():
    """Free space."""
    return _ictl.Environment.free()


def simulate(law, reference, *, q0, duration, environment=None, period=None, sensor=None,
             rate_limit=None, plant=None, mujoco=None, mujoco_timestep=1e-4, step=1e-4, qd0=None,
             columns=True, orientation=None):
    """Runs `law` on a chain from rest at q0 for `duration` seconds, tracking `reference`
    (ictl.hold, line, waypoints, move, circle) in `environment` (ictl.plane; None: free space).

    orientation: for a pose law (built with rotation=), the tool frame's orientation held while
        the tool point follows `reference`: a unit quaternion (w, x, y, z) in the base frame; None
        holds the tool's orientation at q0 (on the law's model). The columns then carry qw..qz,
        qdw..qdz, eo and me, and the summary the tool's tilt (tilt_max, tilt_tail, tilt_end).

    period: None runs the law in continuous time with exact readings; a period [s] runs it in a
        loop of that period (zero-order hold), the command before the first tick being g(q0).
    sensor: an ictl.Sensor read at every tick (needs a period).
    rate_limit: |du_i/dt| [N m/s] of a sampled loop's command (a scalar or one per joint).
    plant: the arm as it is (an ictl.Model of the law's kind), by default the law's own model; a
        different one is how a payload or a tool the law does not know is simulated.
    mujoco: a URDF or MJCF file: MuJoCo is the plant (needs a period, a multiple of MuJoCo's
        step: mujoco_timestep for a URDF, the MJCF's own otherwise); the plant model must be the
        chain of that file (its tool point at q0 is checked against MuJoCo's).
    step: the library plant's RK4 step [s].
    columns: False to skip the columns (a sweep needs only the summary).

    The summary: the command against the limits (u_peak, margin, clipped), its rate and chatter,
    the tracking error (error_rms, error_tail over the last second), its growth, the contact force
    (fe_max, fe_tail: the mean over the last second), for the stiffness law fe_star, the force of
    the equilibrium (26), for the adaptive law the final estimates; and how the run ended. A run
    that diverges is not an exception: summary["diverged"] is True and the columns end there."""
    if mujoco is not None and not _ictl.have_mujoco:
        raise RuntimeError("this build of ictl has no MuJoCo (apt-get install libmujoco-dev)")
    if rate_limit is not None and not hasattr(rate_limit, "__len__"):
        rate_limit = float(rate_limit)
    cols, summary = _ictl._simulate(
        law, reference, environment if environment is not None else free(), q0, duration,
        qd0=qd0, period=period or 0.0, step=step, sensor=sensor, rate_limit=rate_limit,
        plant=plant, mujoco=os.fspath(mujoco) if mujoco is not None else "",
        mujoco_timestep=mujoco_timestep, columns=columns, orientation=orientation)
    return Run(cols, summary)


def _namespace(d):
    return d if isinstance(d, SimpleNamespace) else SimpleNamespace(**(d or {}))


def _spec_of(obj, kinds):
    """A reference or environment as plain data: ("kind", {arguments})."""
    if obj is None:
        return None
    if isinstance(obj, (tuple, list)) and len(obj) == 2 and obj[0] in kinds:
        return SimpleNamespace(kind=obj[0], **obj[1])
    if isinstance(obj, SimpleNamespace):
        return obj
    raise TypeError(f"give it as (kind, {{arguments}}) with kind one of {', '.join(kinds)}")


_REFERENCES = {"hold": hold, "line": line, "waypoints": waypoints, "move": move, "circle": circle}
_ENVIRONMENTS = {"plane": plane, "free": free}


class ArmScenario:
    """A run of either law on a user's arm, as plain data that ictl.run runs and ictl.sweep varies.

    urdf, base, tip, tool, below_tip: the chain (ictl.load_urdf); mjcf instead of urdf loads an
        MJCF (ictl.load_mjcf). armature: {joint: rotor inertia} (ChainDescription.with_armature).
        tool_axis: the axis of theta_k, the tool offset the adaptive law estimates.
    law: "stiffness" (ictl.SaturatingStiffness) or "adaptive" (ictl.AdaptiveImpedance).
    gains: the law's keyword arguments (a namespace: sweep "gains.K_D"); with a `rotation` dict
        among them, the pose law. The stiffness law's M_P and M_D, when not given, are the tuning
        tool's (ictl.tune with T, form, null_bound, and for the pose law rotation_bound = M_R + M_W)
        times `envelope_scale`; loop_period defaults to `period`, so the sampled-loop check runs. The
        adaptive law's theta_d0 and theta_k0 default to the model's, plus `tool_error` on
        theta_k0 (the tool guessed that much long).
    reference: ("hold", {"x": ...}), ("line", {...}), ("waypoints", ...), ("move", ...) or
        ("circle", {...}), with the arguments of ictl.hold, line, ... (a namespace: sweep
        "reference.omega").
    environment: None (free space) or ("plane", {"point", "normal", "k_e"}).
    q0, duration, period, sensor (a dict of ictl.Sensor's fields), rate_limit, loop ("library" or
        "mujoco"), mujoco_timestep, step, orientation: as ictl.simulate takes them."""

    def __init__(self, name, *, law, gains, reference, q0, duration, urdf=None, mjcf=None,
                 base, tip, tool=(0.0, 0.0, 0.0), below_tip="merge", armature=None,
                 tool_axis=(0.0, 0.0, 1.0), environment=None, period=None, sensor=None,
                 rate_limit=None, loop="library", mujoco_timestep=1e-4, step=1e-4,
                 envelope_scale=1.0, tool_error=0.0, orientation=None):
        if (urdf is None) == (mjcf is None):
            raise ValueError("ArmScenario: give the arm's urdf or its mjcf (one of them)")
        if law not in ("stiffness", "adaptive"):
            raise ValueError(f"ArmScenario: law must be 'stiffness' or 'adaptive', got {law!r}")
        self.name = name
        self.urdf = os.path.abspath(urdf) if urdf is not None else None
        self.mjcf = os.path.abspath(mjcf) if mjcf is not None else None
        self.base, self.tip, self.tool, self.below_tip = base, tip, list(tool), below_tip
        self.armature = dict(armature or {})
        self.tool_axis = list(tool_axis)
        self.law = law
        self.gains = _namespace(gains)
        self.reference = _spec_of(reference, _REFERENCES)
        self.environment = _spec_of(environment, _ENVIRONMENTS)
        self.q0 = list(q0)
        self.duration = duration
        self.period = period
        self.sensor = dict(sensor) if sensor else None
        self.rate_limit = rate_limit
        self.loop = loop
        self.mujoco_timestep = mujoco_timestep
        self.step = step
        self.envelope_scale = envelope_scale
        self.tool_error = tool_error
        self.orientation = list(orientation) if orientation is not None else None

    def copy(self):
        return copy.deepcopy(self)

    def __repr__(self):
        return f"<ictl.ArmScenario {self.name}: {self.law} law on {self.urdf or self.mjcf}>"

    def description(self):
        """The chain's description, with the scenario's armature."""
        if self.urdf is not None:
            d = _ictl.load_urdf(self.urdf, self.base, self.tip, self.tool, below_tip=self.below_tip)
        else:
            d = _ictl.load_mjcf(self.mjcf, self.base, self.tip, self.tool)
        return d.with_armature(self.armature) if self.armature else d

    def model(self):
        """The law's model of the arm (ictl.chain)."""
        return _ictl.chain(self.description(), self.tool_axis)

    def build_law(self, model=None):
        """The law object, built on `model` (by default self.model())."""
        model = model or self.model()
        g = dict(vars(self.gains))
        if self.law == "stiffness":
            if "M_P" not in g and "M_D" not in g:
                rot = {}
                if g.get("rotation") is not None:  # the pose law's budget M_R + M_W
                    r = dict(g["rotation"])
                    for k in ("M_R", "M_W"):
                        if k not in r:
                            raise ValueError(f"ArmScenario: rotation['{k}'] was not set")
                    b = r["M_R"] + r["M_W"]
                    rot = dict(rotation_bound=b, rotation_split=r["M_W"] / b)
                env = _ictl.tune(model, T=g["T"], form=g.get("form", "sp-sd"),
                                 null_bound=g.get("null_bound", 0.0), **rot)
                g["M_P"] = self.envelope_scale * env["M_P"]
                g["M_D"] = self.envelope_scale * env["M_D"]
            if self.period and "loop_period" not in g:
                g["loop_period"] = self.period
            return _ictl.SaturatingStiffness(model, **g)
        g.setdefault("theta_d0", model.dynamic_parameters())
        g.setdefault("theta_k0", model.kinematic_parameters() + self.tool_error)
        if self.period and "loop_period" not in g:
            g["loop_period"] = self.period
        return _ictl.AdaptiveImpedance(model, **g)

    def build_reference(self):
        r = dict(vars(self.reference))
        kind = r.pop("kind")
        return _REFERENCES[kind](**r)

    def build_environment(self):
        if self.environment is None:
            return free()
        e = dict(vars(self.environment))
        kind = e.pop("kind")
        return _ENVIRONMENTS[kind](**e)

    def run(self, *, period=None, sensor=None, loop=None, columns=True):
        """Builds and runs it; period, sensor and loop ("library", "mujoco"), when given, override
        the scenario's."""
        if period is not None:
            s = self.copy()
            s.period = period
            return s.run(sensor=sensor, loop=loop, columns=columns)
        model = self.model()
        law = self.build_law(model)
        loop = loop or self.loop
        if loop not in ("library", "mujoco"):
            raise ValueError(f"loop must be 'library' or 'mujoco' for an arm, got {loop!r}")
        if sensor is None and self.sensor:
            sensor = _ictl.Sensor(**self.sensor)
        mujoco = None
        if loop == "mujoco":
            mujoco = self.urdf or self.mjcf
        return simulate(law, self.build_reference(), q0=self.q0, duration=self.duration,
                        environment=self.build_environment(), period=self.period, sensor=sensor,
                        rate_limit=self.rate_limit, mujoco=mujoco,
                        mujoco_timestep=self.mujoco_timestep, step=self.step, columns=columns,
                        orientation=self.orientation)
