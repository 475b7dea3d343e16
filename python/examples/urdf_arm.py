"""A user's own arm from Python, end to end (docs/bring_your_own_robot.md): the PUMA 560 of
models/urdf/puma560.urdf with its rotor inertias, the tuning tool's advice, both laws at 1 kHz
read through a sensor model, on the library's plant and on MuJoCo loading the same URDF, and a
sweep of the null-space damping across the sampled-loop check's limits. The Python twin of
examples/urdf_arm.cpp; exits non-zero when a run does not do what it should.

    /usr/bin/python3 python/examples/urdf_arm.py
"""

import math
import sys

import numpy as np

import ictl
from ictl import sweep

# The rotors URDF has no field for (G^2 J_m, kg m^2; Corke and Armstrong-Helouvry 1994).
ROTORS = {"joint1": 0.784, "joint2": 2.3248, "joint3": 0.5769, "joint4": 0.1908,
          "joint5": 0.1707, "joint6": 0.1941}
T = [90, 190, 90, 20, 20, 20]  # the torque limits chosen for the arm [N m]
Q0 = [0, -math.pi / 4, math.pi / 2 + 0.3, 0, 0.6, 0]
PERIOD = 1e-3
SENSOR = dict(q_noise=1e-5, qd_noise=1e-3, x_noise=1e-5, fe_noise=0.1, encoder=1e-5, seed=7)
STIFFNESS = dict(K_P=1500, K_D=100, T=T, null_damping=20, null_bound=1.0)


def main(urdf=None):
    urdf = urdf or f"{ictl.model_dir()}/urdf/puma560.urdf"
    ok = True

    def check(good, what):
        nonlocal ok
        print(f"  {what}: {'ok' if good else 'FAILED'}")
        ok = ok and bool(good)

    bare = ictl.load_urdf(urdf, "base_link", "tool0")
    arm = ictl.chain(bare.with_armature(ROTORS))
    sensor = ictl.Sensor(**SENSOR)

    # The tuning tool's advice: the largest bounds with |u_i| < T_i guaranteed.
    envelope = ictl.tune(arm, T=T, null_bound=STIFFNESS["null_bound"])
    print("envelope:", envelope["report"])

    # The stiffness law, checked at the loop's period.
    law = ictl.SaturatingStiffness(arm, **STIFFNESS, M_P=envelope["M_P"], M_D=envelope["M_D"],
                                   loop_period=PERIOD)
    print("stiffness law,", law.sampled_loop["report"])
    try:  # without its rotors the wrist is 100 times lighter: the same damping is unstable
        ictl.SaturatingStiffness(ictl.chain(bare), **STIFFNESS, M_P=envelope["M_P"],
                                 M_D=envelope["M_D"], loop_period=PERIOD)
        check(False, "the same gains on the arm without its rotors are rejected")
    except ValueError as e:
        print("without the rotors:", e)
        check(True, "the same gains on the arm without its rotors are rejected")

    # The press: a table 2 cm below the tool, the set point 1 cm into it, 1000 N m/s rate limit.
    x0 = arm.position(Q0)
    table = ictl.plane(x0 - [0, 0, 0.02], [0, 0, 1], 2e4)
    press = ictl.hold(x0 - [0, 0, 0.03])
    plants = [("library plant", None)] + ([("MuJoCo", urdf)] if ictl.have_mujoco else [])
    for where, mujoco in plants:
        run = ictl.simulate(law, press, q0=Q0, duration=3.0, environment=table, period=PERIOD,
                            sensor=sensor, rate_limit=1000, mujoco=mujoco)
        s = run.summary
        print(f"stiffness law, 1 kHz, {where}: {s['report']}")
        check(not s["diverged"] and abs(s["fe_tail"] - s["fe_star"]) < 0.05 and s["margin"] > 0
              and not s["chatter_fraction"] > 0.01,
              "at rest at the force of (26), within the limits, no chatter")
        check(np.all(np.abs(run.matrix("u")) <= np.array(T)), "every command within T")

    # The adaptive law: a circle with the tool offset guessed 3 cm short.
    impedance = ictl.AdaptiveImpedance(
        arm, K_P=3000, M_d=2, B_d=60, K_d=150, K_D=400, Gamma_d=1e-3, Gamma_k=0.5, Lambda_k=250,
        lambda_=10, lambda_a=1 / 60, theta_d0=arm.dynamic_parameters(),
        theta_k0=arm.kinematic_parameters() - 0.03, torque_limit=T, posture=Q0,
        posture_stiffness=20, posture_damping=3, loop_period=PERIOD)
    print("adaptive law,", impedance.sampled_loop["report"])
    tool = arm.kinematic_parameters()[0]
    path = ictl.circle(x0 - [0.05, 0, 0], [0, 0.3, 1], x0, 2 * math.pi / 4, ramp=2.0)
    for where, mujoco in plants:
        s = ictl.simulate(impedance, path, q0=Q0, duration=12.0, period=PERIOD, sensor=sensor,
                          rate_limit=1000, mujoco=mujoco, columns=False).summary
        print(f"adaptive law, 1 kHz, {where}: {s['report']}; tool offset estimate "
              f"{s['theta_k_end'][0]:.4f} m (true {tool:.4f})")
        check(not s["diverged"] and s["error_tail"] < 2e-3
              and abs(s["theta_k_end"][0] - tool) < 2e-3 and s["error_growth"] < 10,
              "tracks to 2 mm, the tool identified to 2 mm")

    # A sweep of the null-space damping across the sampled-loop check's limits (smooth up to 173,
    # ringing up to 346, rejected beyond), with a null-space bound of 5 N m so that the bound does
    # not hide what the damping does, and no rate limit: the largest torque rate grows with the
    # damping, and beyond the stable limit the law is refused before it runs.
    scenario = ictl.ArmScenario(
        "puma_press", urdf=urdf, base="base_link", tip="tool0", armature=ROTORS,
        law="stiffness", gains=dict(STIFFNESS, null_bound=5.0),
        reference=("hold", {"x": list(x0 - [0, 0, 0.03])}),
        environment=("plane", {"point": list(x0 - [0, 0, 0.02]), "normal": [0, 0, 1],
                               "k_e": 2e4}),
        q0=Q0, duration=1.0, period=PERIOD, sensor=SENSOR)
    table = sweep.sweep(scenario, grid={"gains.null_damping": [20, 150, 300, 400]})
    for row in table.rows:
        print(f"  null_damping {row['gains.null_damping']:5g}: "
              + (f"rejected ({row['error'][:60]}...)" if row["error"] else
                 f"largest |du/dt| {row['torque_rate']:.4g} N m/s, chatter on "
                 f"{100 * row['chatter_fraction']:.3g} % of the samples, margin "
                 f"{row['margin']:.3g} N m"))
    rate = table.column("torque_rate")
    check(rate[0] < rate[1] < rate[2] and table.column("margin")[:3].min() > 0
          and bool(table.rows[3]["error"]),
          "the torque rate grows with the damping, within the limits; beyond the stable limit "
          "the law is refused")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
