"""The Python run of each paper scenario is the C++ program's run, bit for bit."""
import csv

import numpy as np
import pytest

import ictl

PAPER = [n for n in ictl.scenario_names() if not n.startswith("panda")]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


@pytest.mark.parametrize("name", PAPER)
def test_paper_scenario_equals_the_cpp_csv(name, reproduce_csv):
    # 2 s of each (the whole runs take the same code path; the C++ suite checks the claims).
    header, data = read_csv(reproduce_csv(name, "--duration", "2"))
    s = ictl.scenario(name)
    s.duration = 2.0
    r = ictl.run(s)
    assert list(r.columns) == header
    for i, n in enumerate(header):
        assert np.array_equal(r.columns[n], data[:, i]), n  # %.17g round-trips every double


def test_sampled_loop_with_sensor_equals_the_cpp_csv(reproduce_csv):
    header, data = read_csv(reproduce_csv("stiffness_t1_scara", "--duration", "1",
                                          "--period", "1e-3", "--noise", "1e-5,1e-3,1e-5,0.1",
                                          "--encoder", "1e-5", "--seed", "7"))
    s = ictl.scenario("stiffness_t1_scara")
    s.duration = 1.0
    r = ictl.run(s, period=1e-3, sensor=ictl.Sensor(q_noise=1e-5, qd_noise=1e-3, x_noise=1e-5,
                                                    fe_noise=0.1, encoder=1e-5, seed=7))
    assert list(r.columns) == header
    for i, n in enumerate(header):
        assert np.array_equal(r.columns[n], data[:, i]), n


def test_summary_of_the_stiffness_test1():
    s = ictl.scenario("stiffness_t1_rotradi")
    r = ictl.run(s, columns=False)
    assert r.columns == {}
    assert not r.summary["diverged"]
    # [SS]'s claim: the actuators never saturate; (26) holds at rest.
    assert r.summary["margin"] > 0
    assert r.summary["residual"] < 1e-2
    assert r.summary["rows"] == 5001


def test_columns_are_float64_arrays_and_matrix_stacks_them():
    s = ictl.scenario("stiffness_t1_scara")
    s.duration = 0.1
    r = ictl.run(s)
    q = r.matrix("q")
    assert q.shape == (101, 3) and q.dtype == np.float64
    assert np.array_equal(q[:, 1], r["q2"])
    assert r["t"].flags.c_contiguous and r["t"].flags.owndata is False  # the C++ storage


def test_divergence_is_a_row_not_an_exception():
    s = ictl.scenario("impedance_t1_lissajous")
    s.duration = 2.0
    r = ictl.run(s, period=2e-3)  # the paper's Gamma_d needs a loop of >= 5 kHz
    assert r.summary["diverged"]
    assert r.summary["diverged_at"] < 2.0
    assert "diverged" in r.summary["divergence"]


def test_scenario_fields_are_validated_and_copied():
    s = ictl.scenario("stiffness_t1_scara")
    with pytest.raises(ValueError, match=r"K_P must have shape \(3,\), got \(2,\)"):
        s.K_P = [1.0, 2.0]
    with pytest.raises(TypeError, match="K_P must be real numbers"):
        s.K_P = ["a", "b", "c"]
    s.K_P = 5
    assert np.array_equal(s.K_P, [5.0, 5.0, 5.0])
    c = s.copy()
    c.K_P = 7
    assert s.K_P[0] == 5.0
    with pytest.raises(ValueError, match="unknown scenario"):
        ictl.scenario("nope")


def test_invalid_gains_surface_with_the_cpp_message():
    s = ictl.scenario("stiffness_t1_scara")
    s.K_D = [100.0, -1.0, 100.0]
    with pytest.raises(ValueError, match=r"ictl::SaturatingStiffnessController: K_D"):
        ictl.run(s)
    s = ictl.scenario("impedance_t1_lissajous")
    s.gains.B_d = [1.0, 1.0]  # (12) b_di >= sqrt(4 k_di m_di)
    with pytest.raises(ValueError, match=r"\(12\)"):
        ictl.run(s)


def test_sensor_needs_a_period_and_valid_levels():
    with pytest.raises(ValueError, match="give a period"):
        ictl.run("stiffness_t1_scara", sensor=ictl.Sensor(q_noise=1e-4))
    with pytest.raises(ValueError, match="q_noise"):
        ictl.Sensor(q_noise=-1.0)
    with pytest.raises(ValueError, match="period"):
        ictl.run("stiffness_t1_scara", period=-1e-3)


@pytest.mark.skipif(not ictl.have_mujoco, reason="built without MuJoCo")
def test_mujoco_runner_agrees_with_the_builtin_plant():
    s = ictl.scenario("stiffness_t1_scara")
    s.duration = 1.0
    s.coulomb_friction = False  # as on MuJoCo
    mj = ictl.run(s, loop="mujoco")
    own = ictl.run(s)
    assert not mj.summary["diverged"]
    # The same arm on two simulators (docs/mujoco.md): within a millimetre.
    assert np.max(np.abs(mj.matrix("x") - own.matrix("x"))) < 1e-3


@pytest.mark.skipif(not ictl.have_urdf, reason="built without urdfdom")
def test_panda_press_holds_the_paper_equilibrium():
    r = ictl.run("panda_stiffness_press")
    s = r.summary
    assert not s["diverged"] and s["clipped"] == 0
    assert s["margin"] > 0 and s["guaranteed_margin"] > 0
    assert abs(s["fe_end"] - s["fe_star"]) < 1e-3  # (26) at rest
    assert s["torque_rate"] <= 1000 * (1 + 1e-9)
    with pytest.raises(ValueError, match="sensor model acts at control ticks"):
        ictl.run("panda_stiffness_press", loop="continuous", sensor=ictl.Sensor(q_noise=1e-4))
    p = ictl.scenario("panda_stiffness_press")
    p.bound_scale = 1.5  # beyond the envelope: (22) fails and the law refuses
    with pytest.raises(ValueError, match="do not guarantee"):
        ictl.run(p)
    p.bound_scale = 0.0
    with pytest.raises(ValueError, match="bound_scale = 0 must be > 0"):
        ictl.run(p)


def test_scenario_options_equal_the_programs_options(reproduce_csv):
    # The Tanh(P)D potential and the Coulomb-free plant, set on the object as the program's flags.
    header, data = read_csv(reproduce_csv("impedance_t1_lissajous", "--duration", "1",
                                          "--potential", "tanh", "--no-coulomb"))
    s = ictl.scenario("impedance_t1_lissajous")
    s.duration, s.potential, s.coulomb_friction = 1.0, "tanh", False
    r = ictl.run(s)
    for i, n in enumerate(header):
        assert np.array_equal(r.columns[n], data[:, i]), n
    with pytest.raises(ValueError, match="potential must be"):
        s.potential = "quadratic"


@pytest.mark.skipif(not ictl.have_urdf, reason="built without urdfdom")
def test_panda_adaptive_scenario_runs_in_both_loops():
    s = ictl.scenario("panda_impedance_tool")
    s.duration = 2.0
    for loop in ("sampled", "continuous"):
        r = ictl.run(s, loop=loop)
        assert not r.summary["diverged"]
        assert r.summary["rows"] == 2001 and len(r["t"]) == 2001
        assert np.all(np.abs(r.matrix("u")) <= [87, 87, 87, 87, 12, 12, 12])
        assert r.summary["tool_true"] == pytest.approx(0.1)
        if loop == "sampled":  # the 1000 N m/s rate limit acts at ticks
            assert r.summary["torque_rate"] <= 1000 * (1 + 1e-9)
    with pytest.raises(ValueError, match="loop must be"):
        ictl.run(s, loop="mujoco")
    with pytest.raises(ValueError, match="1 kHz"):
        ictl.run(s, period=1e-3)


@pytest.mark.skipif(not ictl.have_mujoco, reason="built without MuJoCo")
def test_mujoco_runner_runs_the_adaptive_law():
    s = ictl.scenario("impedance_t1_lissajous")
    s.duration = 0.5
    r = ictl.run(s, loop="mujoco")
    assert not r.summary["diverged"] and r.summary["rows"] == 501
    with pytest.raises(ValueError, match="exact readings"):
        ictl.run(s, loop="mujoco", period=1e-3)


@pytest.mark.skipif(not ictl.have_urdf, reason="built without urdfdom")
def test_panda_slide_keeps_contact():
    s = ictl.scenario("panda_stiffness_slide")
    s.duration = 5.0  # settle, then 2 s of the slide
    r = ictl.run(s, columns=False)
    assert not r.summary["diverged"] and r.summary["lift"] > 0
