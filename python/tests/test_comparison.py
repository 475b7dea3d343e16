"""The comparison of controllers from Python (ictl.arena): the same runs as ictl_arena, the table
through the sweep engine, the stress classes, and the rejections."""
import csv

import pytest

import ictl
from ictl import comparison

pytestmark = pytest.mark.skipif(not ictl.have_urdf, reason="the arena needs urdfdom")


def test_the_step_keeps_the_stiffness_law_within_the_limits_and_not_osc():
    law = ictl.arena_run("step", "ss_spsd", duration=1.0)
    osc = ictl.arena_run("step", "osc", "defaults", duration=1.0)
    assert law["max_u_over_T"] < 1 and law["samples_at_limit"] == 0 and law["stop_events"] == 0
    # robosuite's OSC demands beyond T at the step and jumps faster than 1000 N m/s.
    assert osc["max_u_over_T"] > 1 and osc["stop_events"] > 0
    assert ictl.stress_class(law) == "within" and ictl.stress_class(osc) == "stop"


def test_the_table_runs_on_the_sweep_engine_and_writes_arena_csv(tmp_path):
    out = tmp_path / "arena.csv"
    table = ictl.arena(scenes=["press_low"], controllers=["ss_spd", "franka_ci"], duration=0.5,
                       workers=2, out=str(out))
    assert [(r["controller"], r["tuning"]) for r in table.rows] == [
        ("ss_spd", "matched"), ("franka_ci", "defaults"), ("franka_ci", "matched")]
    assert all(r["error"] == "" and r["ticks"] == 500 for r in table.rows)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert tuple(rows[0].keys()) == comparison.COLUMNS
    assert rows[1]["controller"] == "franka_ci" and rows[1]["scene"] == "press_low"


def test_a_larger_gain_scale_and_step_push_a_baseline_beyond_its_limits():
    small = ictl.arena_run("step", "franka_ci", "matched", duration=1.0, step=0.05)
    large = ictl.arena_run("step", "franka_ci", "matched", duration=1.0, step=0.4, gain_scale=4)
    assert small["max_u_over_T"] < large["max_u_over_T"]
    assert ictl.stress_class(small) == "within" and ictl.stress_class(large) != "within"


def test_rejections_name_the_choice():
    with pytest.raises(ValueError, match="controller must be one of"):
        ictl.arena_run("step", "pid")
    with pytest.raises(ValueError, match="own gains only"):
        ictl.arena_run("step", "ss_spsd", "defaults")
    with pytest.raises(ValueError, match="no arena scene"):
        ictl.arena_run("stairs", "osc", "defaults")
    with pytest.raises(ValueError, match="gain_scale"):
        ictl.arena_run("step", "osc", "defaults", gain_scale=0)
    row = comparison.arena_row({"index": 0, "scenario": "arena", "scene": "step",
                                "controller": "osc", "tuning": "defaults", "step": 2.0})
    assert "step must lie" in row["error"]
