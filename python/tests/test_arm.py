"""A user's own arm: ictl.simulate and ictl.ArmScenario on the PUMA 560 URDF, the references and
environments it takes, the rejections, sweeps in threads and on Dask, and the worked example."""
import importlib.util
import math
import os
import pickle

import numpy as np
import pytest

import ictl
from ictl import sweep

pytestmark = pytest.mark.skipif(not ictl.have_urdf, reason="needs urdfdom")

URDF = os.path.join(ictl.model_dir(), "urdf", "puma560.urdf")
ROTORS = {"joint1": 0.784, "joint2": 2.3248, "joint3": 0.5769, "joint4": 0.1908,
          "joint5": 0.1707, "joint6": 0.1941}
T = [90, 190, 90, 20, 20, 20]
Q0 = [0, -math.pi / 4, math.pi / 2 + 0.3, 0, 0.6, 0]


@pytest.fixture(scope="module")
def arm():
    return ictl.chain(ictl.load_urdf(URDF, "base_link", "tool0").with_armature(ROTORS))


def stiffness(model, **extra):
    env = ictl.tune(model, T=T, null_bound=1.0)
    g = dict(K_P=1500, K_D=100, T=T, M_P=env["M_P"], M_D=env["M_D"], null_damping=20,
             null_bound=1.0)
    g.update(extra)
    return ictl.SaturatingStiffness(model, **g)


def press_scenario(**extra):
    x0 = ictl.chain(ictl.load_urdf(URDF, "base_link", "tool0")).position(Q0)
    kw = dict(urdf=URDF, base="base_link", tip="tool0", armature=ROTORS, law="stiffness",
              gains=dict(K_P=1500, K_D=100, T=T, null_damping=20, null_bound=1.0),
              reference=("hold", {"x": list(x0 - [0, 0, 0.03])}),
              environment=("plane", {"point": list(x0 - [0, 0, 0.02]), "normal": [0, 0, 1],
                                     "k_e": 2e4}),
              q0=Q0, duration=0.5, period=1e-3)
    kw.update(extra)
    return ictl.ArmScenario("puma_press", **kw)


def test_references_and_environments_evaluate_as_in_cpp():
    r = ictl.move([0, 0, 0], [0.1, 0, 0], 2.0)
    assert r.kind == "move" and r.rest_time == 2.0
    mid = r.at(1.0)
    assert np.allclose(mid["x"], [0.05, 0, 0]) and np.isclose(mid["xd"][0], 1.875 * 0.1 / 2.0)
    c = ictl.circle([0, 0, 0], [0, 0, 1], [0.1, 0, 0], 2.0)
    assert c.kind == "circle" and math.isinf(c.rest_time)
    q = c.at(math.pi / 4)  # a quarter turn at 2 rad/s
    assert np.allclose(q["x"], [0, 0.1, 0], atol=1e-12)
    assert ictl.hold([1, 2, 3]).kind == "hold"
    w = ictl.waypoints([0, 0, 0], [[0.1, 0, 0], [0.1, 0.1, 0]], [1.0, 1.0])
    assert w.kind == "waypoints" and np.allclose(w.at(1.5)["x"], [0.1, 0.05, 0])
    p = ictl.plane([0, 0, 0], [0, 0, 2], 1e4)  # the normal is normalised
    assert np.allclose(p.force([0, 0, -0.01]), [0, 0, -100]) and not p.is_free
    assert np.allclose(ictl.free().force([0, 0, -1]), 0) and ictl.free().is_free
    with pytest.raises(ValueError, match="duration"):
        ictl.move([0, 0, 0], [1, 0, 0], -1.0)
    with pytest.raises(ValueError, match="perpendicular"):
        ictl.circle([0, 0, 0], [0, 0, 1], [0.1, 0, 0.1], 1.0)
    with pytest.raises(ValueError, match="k_e"):
        ictl.plane([0, 0, 0], [0, 0, 1], 0.0)


def test_a_run_has_the_scenarios_columns_and_its_summary_agrees_with_them(arm):
    law = stiffness(arm, loop_period=1e-3)
    x0 = arm.position(Q0)
    sensor = ictl.Sensor(qd_noise=1e-3, fe_noise=0.1, seed=3)
    run = ictl.simulate(law, ictl.hold(x0 - [0, 0, 0.03]), q0=Q0, duration=0.5,
                        environment=ictl.plane(x0 - [0, 0, 0.02], [0, 0, 1], 2e4), period=1e-3,
                        sensor=sensor, rate_limit=1000)
    c, s = run.columns, run.summary
    for name in ("t", "q6", "dq6", "u6", "tau6", "x3", "xd3", "fe3", "xbar3", "u_law6", "qm6",
                 "fem3", "V", "fd3", "limit6"):
        assert name in c, name
    assert len(c["t"]) == s["rows"] == 501
    u = run.matrix("u")
    assert np.isclose(s["margin"], (np.array(T) - np.abs(u)).min())
    assert np.allclose(s["u_peak"], np.abs(u).max(axis=0))
    assert np.isclose(s["torque_rate"], (np.abs(np.diff(u, axis=0)) / 1e-3).max())
    assert s["torque_rate"] <= 1000 * (1 + 1e-9)  # the rate limit held
    e = np.linalg.norm(run.matrix("xd") - run.matrix("x"), axis=1)
    assert np.isclose(s["error_max"], e.max()) and np.isclose(s["error_end"], e[-1])
    fe = np.linalg.norm(run.matrix("fe"), axis=1)
    assert np.isclose(s["fe_tail"], fe[c["t"] >= 0.5 - 1.0 - 1e-9].mean())
    assert np.isclose(s["fe_star"], np.linalg.norm([c["fd1"][-1], c["fd2"][-1], c["fd3"][-1]]))
    # What the law read is the truth plus the sensor's noise, the force's at 0.1 N.
    assert 0.05 < np.std(c["fem3"] - c["fe3"]) < 0.2
    assert not s["diverged"] and s["faults"] == 0
    # The tool frame's orientation (qw..qz) and the tilt of its z axis from where it started.
    q = np.column_stack([c["qw"], c["qx"], c["qy"], c["qz"]])
    assert np.allclose(np.linalg.norm(q, axis=1), 1)
    w, x, y, z = q.T
    axis = np.column_stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    tilt = np.arccos(np.clip(axis @ axis[0], -1, 1))
    assert np.isclose(s["tilt_max"], tilt.max(), atol=1e-7)
    assert np.isclose(s["tilt_end"], tilt[-1], atol=1e-7)


def test_continuous_and_sampled_runs_meet_at_rest_on_26(arm):
    law = stiffness(arm)
    x0 = arm.position(Q0)
    table = ictl.plane(x0 - [0, 0, 0.02], [0, 0, 1], 2e4)
    ref = ictl.hold(x0 - [0, 0, 0.03])
    cont = ictl.simulate(law, ref, q0=Q0, duration=3.0, environment=table, columns=False).summary
    tick = ictl.simulate(law, ref, q0=Q0, duration=3.0, environment=table, period=1e-3,
                         columns=False).summary
    for s in (cont, tick):
        assert abs(s["fe_tail"] - s["fe_star"]) < 0.05 and s["margin"] > 0
    assert abs(cont["fe_end"] - tick["fe_end"]) < 0.05


def test_what_the_run_rejects(arm, tmp_path):
    law = stiffness(arm)
    ref = ictl.hold(arm.position(Q0))
    with pytest.raises(ValueError, match="sensor model acts at control ticks"):
        ictl.simulate(law, ref, q0=Q0, duration=1.0, sensor=ictl.Sensor(qd_noise=1e-3))
    with pytest.raises(ValueError, match="rate limit acts at control ticks"):
        ictl.simulate(law, ref, q0=Q0, duration=1.0, rate_limit=1000)
    with pytest.raises(ValueError, match="duration"):
        ictl.simulate(law, ref, q0=Q0, duration=0.0)
    with pytest.raises(ValueError, match="q0"):
        ictl.simulate(law, ref, q0=[0, 0, 0], duration=1.0)
    with pytest.raises(ValueError, match="q0"):
        ictl.simulate(law, ref, q0=[math.nan] * 6, duration=1.0)
    with pytest.raises(ValueError, match="rate_limit"):
        ictl.simulate(law, ref, q0=Q0, duration=1.0, period=1e-3, rate_limit=0.0)
    with pytest.raises(ValueError, match="step"):
        ictl.simulate(law, ref, q0=Q0, duration=1.0, period=1e-4, step=1e-3)
    panda = ictl.chain(ictl.load_urdf(os.path.join(ictl.model_dir(), "urdf", "panda.urdf"),
                                      "panda_link0", "panda_link8"))
    with pytest.raises(TypeError, match="not a chain of 6 joints"):
        ictl.simulate(law, ref, q0=Q0, duration=1.0, plant=panda)
    scara = ictl.SaturatingStiffness(ictl.scara(), K_P=100, K_D=10, T=[50, 50, 50], M_P=5,
                                     M_D=2)
    with pytest.raises(TypeError, match="runs a law on a chain"):
        ictl.simulate(scara, ref, q0=[0, 0, 0], duration=1.0)
    if ictl.have_mujoco:
        with pytest.raises(ValueError, match="give a period"):
            ictl.simulate(law, ref, q0=Q0, duration=1.0, mujoco=URDF)
        with pytest.raises(ValueError, match="whole multiple"):
            ictl.simulate(law, ref, q0=Q0, duration=1.0, period=1.5e-4, mujoco=URDF)
        # MuJoCo loading an arm whose upper arm is 1 cm longer than the chain's.
        text = open(URDF).read()
        assert text.count('<origin xyz="0.4318 0 0"') == 1
        longer = tmp_path / "puma_longer.urdf"
        longer.write_text(text.replace('<origin xyz="0.4318 0 0"', '<origin xyz="0.4418 0 0"'))
        with pytest.raises(ValueError, match="different arms"):
            ictl.simulate(law, ref, q0=Q0, duration=1.0, period=1e-3, mujoco=longer)


def test_a_plant_other_than_the_laws_model(arm):
    # The adaptive law told the tool is 3 cm shorter than it is: a plant of the same kind but
    # the true arm is how an unknown tool is simulated; here the law's model is the truth and
    # theta_k0 the guess, and the estimate converges to the truth.
    law = ictl.AdaptiveImpedance(
        arm, K_P=3000, M_d=2, B_d=60, K_d=150, K_D=400, Gamma_d=1e-3, Gamma_k=0.5, Lambda_k=250,
        lambda_=10, lambda_a=1 / 60, theta_d0=arm.dynamic_parameters(),
        theta_k0=arm.kinematic_parameters() - 0.03, torque_limit=T, posture=Q0,
        posture_stiffness=20, posture_damping=3)
    x0 = arm.position(Q0)
    path = ictl.circle(x0 - [0.05, 0, 0], [0, 0.3, 1], x0, 2 * math.pi / 4, ramp=2.0)
    s = ictl.simulate(law, path, q0=Q0, duration=8.0, period=1e-3, columns=False,
                      plant=arm).summary
    assert abs(s["theta_k_end"][0] - arm.kinematic_parameters()[0]) < 2e-3
    assert s["error_tail"] < 2e-3 and s["error_growth"] < 10 and not s["diverged"]


def test_an_arm_scenario_is_plain_data_that_runs_and_pickles():
    a = press_scenario()
    b = pickle.loads(pickle.dumps(a))
    ra, rb = a.run(columns=False).summary, ictl.run(b, columns=False).summary
    assert ra["margin"] == rb["margin"] and ra["fe_end"] == rb["fe_end"]
    # The same run built by hand.
    model = a.model()
    law = a.build_law(model)
    direct = ictl.simulate(law, a.build_reference(), q0=a.q0, duration=a.duration,
                           environment=a.build_environment(), period=a.period,
                           columns=False).summary
    assert direct["fe_end"] == ra["fe_end"]
    # Its M_P, M_D are the tuning tool's; its loop_period its period, so the check runs.
    assert law.sampled_loop["period"] == 1e-3 and law.sampled_loop["smooth"]
    with pytest.raises(ValueError, match="urdf or its mjcf"):
        ictl.ArmScenario("x", law="stiffness", gains={}, reference=("hold", {"x": [0, 0, 0]}),
                         q0=Q0, duration=1, base="a", tip="b")
    with pytest.raises(ValueError, match="'stiffness' or 'adaptive'"):
        press_scenario(law="osc")


def test_a_sweep_of_an_arm_in_threads_and_on_dask():
    grid = {"gains.null_damping": [20, 400], "environment.k_e": [1e4, 2e4]}
    t = sweep.sweep(press_scenario(), grid=grid, workers=2)
    assert len(t) == 4 and [r["scenario"] for r in t.rows] == ["puma_press"] * 4
    by = {(r["gains.null_damping"], r["environment.k_e"]): r for r in t.rows}
    assert "unstable" in by[(400, 1e4)]["error"] and by[(20, 1e4)]["error"] == ""
    assert by[(20, 2e4)]["fe_star"] > by[(20, 1e4)]["fe_star"] * 0.9  # a stiffer table, same law
    row = t.rows[0]
    spec = {"index": 0, "scenario": press_scenario(), "gains.null_damping": 20,
            "environment.k_e": 1e4}
    assert sweep.Table([sweep.run_row(spec)]) == sweep.Table([row])  # NaN equal to NaN
    pytest.importorskip("distributed")
    d = sweep.sweep(press_scenario(), grid=grid, workers=2, scheduler="local")
    assert d == t


ROTATION = dict(K_R=100, K_W=5, M_R=3, M_W=1)


def test_the_pose_stiffness_law_from_python(arm):
    # The envelope with 4 N m of every joint's headroom given to the rotation.
    e0 = ictl.tune(arm, T=T, null_bound=1.0)
    e = ictl.tune(arm, T=T, null_bound=1.0, rotation_bound=4.0, rotation_split=0.25)
    assert e["M_R"] == 3 and e["M_W"] == 1 and np.allclose(e["T_position"], np.array(T) - 4)
    assert (e["M_P"] < e0["M_P"]).all() and e["design"]["sufficient"]
    g = dict(K_P=1500, K_D=100, T=T, M_P=e["M_P"], M_D=e["M_D"], null_damping=20,
             null_bound=1.0)
    pose = ictl.SaturatingStiffness(arm, **g, rotation=ROTATION)
    assert pose.rotational_bound == 4 and ictl.SaturatingStiffness(arm, **g).rotational_bound is None
    # Without rotational gains it is the position law designed against T - (M_R + M_W).
    still = ictl.SaturatingStiffness(arm, **g, rotation=dict(ROTATION, K_R=0, K_W=0))
    reduced = ictl.SaturatingStiffness(arm, **dict(g, T=e["T_position"]))
    rng = np.random.default_rng(4)
    for _ in range(50):
        q, qd = np.array(Q0) + 0.3 * rng.standard_normal(6), rng.standard_normal(6)
        x = arm.position(q)
        x_d = x + 0.05 * rng.standard_normal(3)
        q_d = rng.standard_normal(4)
        q_d /= np.linalg.norm(q_d)
        assert np.allclose(still.step(q, qd, x, 0, x_d, q_d=q_d), reduced.step(q, qd, x, 0, x_d),
                           rtol=0, atol=1e-12)
    out = pose.evaluate(Q0, np.zeros(6), arm.position(Q0), 0, arm.position(Q0),
                        q_d=arm.orientation(Q0))
    assert np.allclose(out["e_R"], 0) and np.allclose(out["m_R"], 0) and out["status"] == "ok"
    # The press with the tool's orientation at q0 held, beside the position law on the same scene.
    x0 = arm.position(Q0)
    table = ictl.plane(x0 - [0, 0, 0.02], [0, 0, 1], 2e4)
    ref = ictl.hold(x0 - [0, 0, 0.03])
    held = ictl.simulate(pose, ref, q0=Q0, duration=3.0, environment=table, period=1e-3)
    free = ictl.simulate(ictl.SaturatingStiffness(arm, **g), ref, q0=Q0, duration=3.0,
                         environment=table, period=1e-3, columns=False).summary
    s, c = held.summary, held.columns
    for name in ("qdw", "qdx", "qdy", "qdz", "eo1", "me3", "mR1"):
        assert name in c, name
    assert np.allclose(c["qdw"], arm.orientation(Q0)[0])
    # Measured: 1.74 against 5.88 degrees of tilt, 0.14 degrees from the target at 3 s.
    assert s["tilt_max"] < 0.5 * free["tilt_max"] and s["angle_end"] < math.radians(0.5)
    assert s["margin"] > 0 and not s["diverged"] and "angle_max" not in free
    # The 5-row task: only the direction of the tool's z axis held; a target rolled about that
    # axis is the same target.
    tilt = ictl.SaturatingStiffness(arm, **g, rotation=dict(ROTATION, axis=[0, 0, 1]))
    w, x, y, z = arm.orientation(Q0)
    rolled = [w * 0.6 - z * 0.8, x * 0.6 + y * 0.8, y * 0.6 - x * 0.8, z * 0.6 + w * 0.8]
    for q_target in (arm.orientation(Q0), rolled):  # q0 (cos, 0, 0, sin) about its own z
        out = tilt.evaluate(Q0, np.zeros(6), x0, 0, x0, q_d=q_target)
        assert np.linalg.norm(out["e_R"]) < 1e-12
    assert np.linalg.norm(pose.evaluate(Q0, np.zeros(6), x0, 0, x0, q_d=rolled)["e_R"]) > 1


def test_what_the_pose_laws_reject(arm):
    g = dict(K_P=1500, K_D=100, T=T, M_P=20, M_D=8)
    with pytest.raises(ValueError, match=r"rotation\['K_W'\] was not set"):
        ictl.SaturatingStiffness(arm, **g, rotation=dict(K_R=1, M_R=3, M_W=1))
    with pytest.raises(ValueError, match="no parameter 'k_r'"):
        ictl.SaturatingStiffness(arm, **g, rotation=dict(ROTATION, k_r=1))
    with pytest.raises(ValueError, match="M_R"):
        ictl.SaturatingStiffness(arm, **g, rotation=dict(ROTATION, M_R=-1))
    with pytest.raises(ValueError, match="must exceed the rotational bound"):
        ictl.SaturatingStiffness(arm, **g, rotation=dict(ROTATION, M_R=30))
    with pytest.raises(TypeError, match="a chain of 6 or 7 joints"):
        ictl.SaturatingStiffness(ictl.scara(), K_P=100, K_D=10, T=[50, 50, 50], M_P=5, M_D=2,
                                 rotation=ROTATION)
    with pytest.raises(ValueError, match="rotation_bound"):
        ictl.tune(ictl.scara(), T=[150, 15, 130], rotation_bound=1.0)
    with pytest.raises(ValueError, match="no headroom"):
        ictl.tune(arm, T=T, rotation_bound=25.0)
    pose = ictl.SaturatingStiffness(arm, **g, rotation=ROTATION)
    position = ictl.SaturatingStiffness(arm, **g)
    x = arm.position(Q0)
    with pytest.raises(ValueError, match="q_d.*required"):
        pose.step(Q0, np.zeros(6), x, 0, x)
    with pytest.raises(ValueError, match="unit quaternion"):
        pose.step(Q0, np.zeros(6), x, 0, x, q_d=[2, 0, 0, 0])
    with pytest.raises(ValueError, match="tool point only"):
        position.step(Q0, np.zeros(6), x, 0, x, q_d=[1, 0, 0, 0])
    with pytest.raises(ValueError, match="tool point only"):
        ictl.simulate(position, ictl.hold(x), q0=Q0, duration=0.1, orientation=[1, 0, 0, 0])
    with pytest.raises(ValueError, match="orientation must be a unit quaternion"):
        ictl.simulate(pose, ictl.hold(x), q0=Q0, duration=0.1, orientation=[1, 1, 0, 0])
    assert ictl.scara().orientation([0, 0, 0]) is None


PANDA = os.path.join(ictl.model_dir(), "urdf", "panda.urdf")
PANDA_Q0 = [0, -math.pi / 4, 0, -3 * math.pi / 4, 0, math.pi / 2, math.pi / 4]
PANDA_T = [87, 87, 87, 87, 12, 12, 12]


def adaptive_pose(model, **rotation):
    th = model.dynamic_parameters()
    return ictl.AdaptiveImpedance(
        model, K_P=3000, M_d=2, B_d=60, K_d=150, K_D=400, Gamma_d=1e-3 * (th**2 + 1e-6),
        Gamma_k=0.1, Lambda_k=250, lambda_=10, lambda_a=1 / 60, theta_d0=th,
        theta_k0=model.kinematic_parameters(), torque_limit=PANDA_T, posture=PANDA_Q0,
        posture_stiffness=10, posture_damping=3,
        rotation=dict(dict(M_d=0.05, B_d=1.5, K_d=5, K_P=75, K_D=10), **rotation))


def test_the_adaptive_pose_law_from_python():
    # The Panda with a 10 cm tool (the gains of panda_impedance_tool_pose), asked to turn its tool
    # by 10 degrees about the base's x axis and to move 2 cm up, at 1 kHz behind the rate limit.
    panda = ictl.chain(ictl.load_urdf(PANDA, "panda_link0", "panda_link8", [0, 0, 0.1]))
    law = adaptive_pose(panda)
    x0, (w, x, y, z) = panda.position(PANDA_Q0), panda.orientation(PANDA_Q0)
    c, s = math.cos(math.radians(5)), math.sin(math.radians(5))
    q_d = [c * w - s * x, c * x + s * w, c * y - s * z, c * z + s * y]  # (c, s, 0, 0) q0
    out = law.evaluate(PANDA_Q0, np.zeros(7), x0, 0, x0, q_d=[w, x, y, z])
    assert np.allclose(out["e_R"], 0) and out["status"] == "ok"
    e = law.evaluate(PANDA_Q0, np.zeros(7), x0, 0, x0, q_d=q_d)["e_R"]
    assert np.allclose(e, [math.radians(10), 0, 0], atol=1e-9)  # base frame, R_d = exp([e]x) R
    run = ictl.simulate(law, ictl.hold(x0 + [0, 0, 0.02]), q0=PANDA_Q0, duration=2.0,
                        orientation=q_d, period=1e-3, rate_limit=1000, columns=False)
    sm = run.summary
    # Measured: 10 degrees at the start, 7e-5 degrees at 2 s; 9 um from x_d over the last second.
    assert math.isclose(sm["angle_max"], math.radians(10), rel_tol=1e-9)
    assert sm["angle_end"] < 1e-4 and sm["error_tail"] < 1e-4 and sm["margin"] > 0
    with pytest.raises(ValueError, match="K_D"):
        adaptive_pose(panda, K_D=0.04)  # K_D > M_d on the rotation
    with pytest.raises(ValueError, match=r"rotation\['K_P'\] was not set"):
        ictl.AdaptiveImpedance(panda, **{**law_args(panda), "rotation": dict(M_d=1, B_d=1,
                                                                             K_d=1, K_D=2)})
    with pytest.raises(ValueError, match="q_d.*required"):
        law.step(PANDA_Q0, np.zeros(7), x0, 0, x0, dt=1e-3)
    with pytest.raises(ValueError, match="contact moment"):
        adaptive_position(panda).step(PANDA_Q0, np.zeros(7), x0, 0, x0, dt=1e-3, me=0.0)


def law_args(model):
    th = model.dynamic_parameters()
    return dict(K_P=3000, M_d=2, B_d=60, K_d=150, K_D=400, Gamma_d=1e-3 * (th**2 + 1e-6),
                Gamma_k=0.1, Lambda_k=250, lambda_=10, lambda_a=1 / 60, theta_d0=th,
                theta_k0=model.kinematic_parameters(), torque_limit=PANDA_T)


def adaptive_position(model):
    return ictl.AdaptiveImpedance(model, **law_args(model))


@pytest.mark.skipif(not ictl.have_mujoco, reason="needs MuJoCo")
def test_mujoco_and_the_library_plant_agree_on_the_press():
    lib = press_scenario(duration=1.0).run(columns=False).summary
    mj = ictl.run(press_scenario(duration=1.0), loop="mujoco", columns=False).summary
    assert abs(lib["fe_end"] - mj["fe_end"]) < 0.05
    assert abs(lib["margin"] - mj["margin"]) < 0.05


def test_the_worked_example_runs():
    path = os.path.join(os.path.dirname(__file__), "..", "examples", "urdf_arm.py")
    spec = importlib.util.spec_from_file_location("urdf_arm_example", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    assert example.main(URDF) == 0
