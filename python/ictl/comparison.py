"""The comparison of controllers (docs/comparison.md): both laws of the library and the
controllers users run today (Franka's Cartesian impedance, robosuite's OSC, libfranka's joint
impedance, a clip-based safety layer), each with its published and its matched gains, on the
Panda's scenes behind the Franka robot interface, on the library's plant or MuJoCo.

    import ictl
    table = ictl.arena(scenes=["step", "impact_050"])      # an ictl.sweep.Table
    table.column("max_u_over_T")
    ictl.arena_run("step", "osc", "defaults")              # one run's figures, a dict

Runs go through the sweep engine (threads, or Dask with scheduler=...): a spec whose "scenario"
is "arena" is one run. The stress map (arena_stress_specs, stress_class) sweeps the gain scale and
the step's size of the step scene.
"""

import csv

from . import _ictl, sweep
from ._paths import MODEL_DIR

SCENES = tuple(_ictl.arena_scene_names) if hasattr(_ictl, "arena_scene_names") else ()
CONTROLLERS = tuple(_ictl.arena_controller_names) if hasattr(_ictl, "arena_controller_names") else ()
LAWS = ("ss_spsd", "ss_spd", "ai")
COLUMNS = ("controller", "tuning", "scene", "plant", "max_u_over_T", "samples_at_limit", "max_rate",
           "clip_fraction", "stop_events", "pose_rms", "pose_max", "tilt_max", "force_overshoot",
           "settling_time", "force_error", "effort", "energy", "diverged", "angle_max", "force_peak",
           "contact_speed", "force_final", "position_final", "ticks")


def tunings(controller):
    """The tunings a controller runs with: the library's laws their own gains ("matched", what
    the baselines' matched gains are matched to), a baseline its published and matched gains."""
    return ("matched",) if controller in LAWS else ("defaults", "matched")


def arena_run(scene, controller, tuning="matched", plant="builtin", duration=None, gain_scale=1.0,
              step=None):
    """One run's figures (a dict with the columns of arena.csv after plant). duration shortens the
    scene; gain_scale multiplies every stiffness (and every damping by its square root); step sets
    the step scene's jump [m] (the orientation's in proportion, 90 degrees at 0.4 m)."""
    if not hasattr(_ictl, "_arena_run"):
        raise RuntimeError("this build of ictl has no urdfdom: the arena needs the Panda's URDF")
    f = _ictl._arena_run(scene, controller, tuning, plant, duration, float(gain_scale), step,
                         f"{MODEL_DIR}/urdf", f"{MODEL_DIR}/mjcf")
    return f.dict()


def arena_row(spec):
    """The sweep engine's row of an arena spec: the spec's choices, then the figures (an `error`
    for a run the library rejects)."""
    row = {k: spec[k] for k in ("index", "controller", "tuning", "scene") if k in spec}
    row["plant"] = spec.get("plant", "builtin")
    for k in ("gain_scale", "step", "duration"):
        if spec.get(k) is not None:
            row[k] = spec[k]
    try:
        figures = arena_run(spec["scene"], spec["controller"], spec.get("tuning", "matched"),
                            row["plant"], spec.get("duration"), spec.get("gain_scale", 1.0),
                            spec.get("step"))
    except (ValueError, TypeError) as e:
        row["error"] = str(e)
        return row
    row["error"] = ""
    row.update(figures)
    return row


def arena_specs(scenes=None, controllers=None, plants=("builtin",), duration=None):
    """The specs of the table: every scene x controller x its tunings x plant."""
    specs = []
    for p in plants:
        for s in scenes or SCENES:
            for c in controllers or CONTROLLERS:
                for t in tunings(c):
                    specs.append({"index": len(specs), "scenario": "arena", "scene": s,
                                  "controller": c, "tuning": t, "plant": p, "duration": duration})
    return specs


def arena(scenes=None, controllers=None, plants=("builtin",), duration=None, workers=None,
          scheduler=None, progress=False, out=None):
    """Runs the comparison's table and returns it (an ictl.sweep.Table, one row per run); with
    `out`, writes it as arena.csv (CONVENTIONS.md's columns) to that path."""
    table = sweep.execute(arena_specs(scenes, controllers, plants, duration), workers=workers,
                          scheduler=scheduler, progress=progress)
    if out:
        write_csv(table, out)
    return table


def write_csv(table, path):
    """The table with arena.csv's columns, in their order."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in table.rows:
            w.writerow([int(r[c]) if isinstance(r.get(c), bool) else r.get(c, "") for c in COLUMNS])


def arena_stress_specs(controllers=None, gain_scales=(0.25, 0.5, 1, 2, 4),
                       steps=(0.05, 0.1, 0.2, 0.4), duration=2.0, plant="builtin"):
    """The stress map's specs: the step scene for every controller and tuning, each gain scale x
    step size."""
    specs = []
    for c in controllers or CONTROLLERS:
        for t in tunings(c):
            for g in gain_scales:
                for e in steps:
                    specs.append({"index": len(specs), "scenario": "arena", "scene": "step",
                                  "controller": c, "tuning": t, "plant": plant,
                                  "duration": duration, "gain_scale": float(g), "step": float(e)})
    return specs


def stress_class(row):
    """Where a run kept its promises: "stop" (a tick that would stop a Franka: a torque step
    beyond 1000 N m/s before any limiter, a total beyond 87 / 12 N m, a non-finite command),
    "beyond" (a command at or beyond T_i before any clip, no stop), "within" (neither)."""
    if row.get("stop_events", 0) > 0 or row.get("diverged"):
        return "stop"
    if row.get("samples_at_limit", 0) > 0:
        return "beyond"
    return "within"
