"""Sweeps: the same table in-process and on a Dask LocalCluster, reproducible rows, the CLI."""
import csv
import subprocess
import sys

import numpy as np
import pytest

import ictl
from ictl import sweep


def small_grid():
    # [AI] Test 1 for 0.5 s: at 1 kHz the paper's Gamma_d diverges, a tenth of it does not.
    return dict(grid={"period": [1 / 1000, 1 / 10000], "gains.Gamma_d*": [0.1, 1.0]},
                fixed={"duration": 0.5})


def test_grid_specs_are_row_major_and_fixed_values_apply():
    specs = sweep.grid_specs("impedance_t1_lissajous", {"a": [1, 2], "b": [3, 4, 5]}, {"c": 0})
    assert [(s["a"], s["b"]) for s in specs] == [(1, 3), (1, 4), (1, 5), (2, 3), (2, 4), (2, 5)]
    assert all(s["c"] == 0 and s["scenario"] == "impedance_t1_lissajous" for s in specs)
    assert [s["index"] for s in specs] == list(range(6))


def test_sample_is_a_function_of_the_seed():
    r = {"K_P": (100, 1000, "log"), "period": (1e-4, 1e-3)}
    a = sweep.sample_specs("stiffness_t1_scara", r, 20, seed=3)
    b = sweep.sample_specs("stiffness_t1_scara", r, 20, seed=3)
    c = sweep.sample_specs("stiffness_t1_scara", r, 20, seed=4)
    assert a == b and a != c
    k = np.array([s["K_P"] for s in a])
    assert np.all((k >= 100) & (k <= 1000))


def test_rows_carry_the_run_and_are_reproducible_from_themselves():
    t = sweep.sweep("impedance_t1_lissajous", workers=2, **small_grid())
    assert len(t) == 4
    by = {(r["period"], r["gains.Gamma_d*"]): r for r in t.rows}
    assert by[(1 / 1000, 1.0)]["diverged"] is True  # the boundary the sweep exists to find
    assert by[(1 / 1000, 0.1)]["diverged"] is False
    assert by[(1 / 10000, 1.0)]["diverged"] is False
    # Each row is its run: rebuilding it from the row's own values gives the same figures.
    row = t.rows[1]
    spec = {k: row[k] for k in ("index", "scenario", "period", "gains.Gamma_d*", "duration")}
    assert sweep.run_row(spec) == row
    # The scaled parameter scaled the scenario's own value.
    s, _ = sweep.build(spec)
    assert np.allclose(s.gains.Gamma_d, ictl.scenario("impedance_t1_lissajous").gains.Gamma_d
                       * row["gains.Gamma_d*"])


def test_the_same_table_in_process_and_on_a_dask_local_cluster():
    pytest.importorskip("distributed")
    a = sweep.sweep("impedance_t1_lissajous", workers=2, **small_grid())
    b = sweep.sweep("impedance_t1_lissajous", workers=2, scheduler="local", **small_grid())
    assert a == b
    assert a.rows[0]["tracking_error_tail"] == b.rows[0]["tracking_error_tail"]


def test_sensor_parameters_and_rejected_runs():
    t = sweep.sweep("stiffness_t1_scara", grid={"sensor.q_noise": [0.0, 1e-4], "K_D": [100, -1]},
                    fixed={"period": 1e-3, "duration": 0.2}, workers=2)
    assert [r["sensor.seed"] for r in t.rows] == [1, 2, 3, 4]  # each run its own noise
    assert t.rows[1]["error"].startswith("ictl::SaturatingStiffnessController: K_D")
    assert t.rows[0]["error"] == "" and t.rows[0]["margin"] > 0
    with pytest.raises(ValueError, match="unknown scenario"):
        sweep.sweep("nope", grid={"K_P": [1]})
    bad = sweep.run_row({"index": 0, "scenario": "stiffness_t1_scara", "nonsense": 1})
    assert "no field 'nonsense'" in bad["error"]


def test_cli_writes_the_table_and_the_map(tmp_path):
    out = tmp_path / "t.csv"
    res = subprocess.run(
        [sys.executable, "-m", "ictl.cli", "impedance_t1_lissajous", "--grid",
         "period=1/1000,1/10000", "--grid", "gains.Gamma_d*=0.1,1", "--set", "duration=0.5",
         "--workers", "2", "--out", str(out), "--map", "tracking_error_tail", "--x", "period",
         "--y", "gains.Gamma_d*", "--log-x", "--log-y", "--log-z", "--no-progress"],
        capture_output=True, text=True, check=True)
    assert "4 runs (1 diverged, 0 rejected)" in res.stdout
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 4 and float(rows[0]["period"]) == 1 / 1000
    png = tmp_path / "t.png"
    assert png.stat().st_size > 10000 and png.read_bytes()[:4] == b"\x89PNG"
    # The table is the Python function's.
    t = sweep.sweep("impedance_t1_lissajous", workers=1, **small_grid())
    assert [float(r["tracking_error_tail"]) for r in rows] == list(t.column("tracking_error_tail"))
