"""[SS] on the Panda with the sensor model on: guaranteed torque margin and static accuracy over
K_P x M_P.

Each run is the Panda pressing on a table (panda_stiffness_press: the law's saturation bounds
are `bound_scale` times the torque envelope of (22)) in the 1 kHz loop with the 1000 N m/s rate
limit, reading the arm through a sensor model (Gaussian noise on q, qd, x, f_e). Two maps: the
margin the design guarantees, min_i (T_i - B_gi - B_n - B_Ji sqrt(sum (M_Pj + M_Dj)^2)), which
depends on M_P alone; and the static accuracy, the largest |x - x*| against the equilibrium (26)
over the last second (the arm at rest on the table), which the noise and K_P set.

    python3 sweep_panda_stiffness.py [OUT_DIR] [--scheduler local|ADDRESS] [--workers N]
"""
import argparse
import os

from ictl import sweep

K_P = [250, 500, 1000, 2000, 4000]
BOUND_SCALE = [0.2, 0.4, 0.6, 0.8, 1.0]
NOISE = {"sensor.q_noise": 1e-4, "sensor.qd_noise": 1e-3, "sensor.x_noise": 1e-4,
         "sensor.fe_noise": 0.5}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", nargs="?", default="results")
    p.add_argument("--scheduler")
    p.add_argument("--workers", type=int)
    a = p.parse_args()
    os.makedirs(f"{a.out}/figures", exist_ok=True)
    table = sweep.sweep("panda_stiffness_press", grid={"K_P": K_P, "bound_scale": BOUND_SCALE},
                        fixed=dict(NOISE), workers=a.workers, scheduler=a.scheduler,
                        progress=True)
    csv = f"{a.out}/sweep_panda_stiffness.csv"
    table.to_csv(csv)
    for r in table.rows:
        r["error_tail_mm"] = 1e3 * r["error_tail"]
    sweep.plot_map(table, "K_P", "bound_scale", "guaranteed_margin",
                   f"{a.out}/figures/sweep_panda_margin.png", log_x=True,
                   title="Panda, [SS] SP-SD: guaranteed margin min_i (T_i - bound_i) [N m]\n"
                         "K_P x (M_P, M_D) as a fraction of the torque envelope",
                   label="guaranteed margin [N m]")
    sweep.plot_map(table, "K_P", "bound_scale", "error_tail_mm",
                   f"{a.out}/figures/sweep_panda_accuracy.png", log_x=True, log_z=True,
                   title="Panda, [SS] SP-SD, sensor noise on: max |x - x*| at rest [mm]\n"
                         "K_P x (M_P, M_D) as a fraction of the torque envelope",
                   label="max |x - x*| over the last second [mm]")
    worst = min(r["margin"] for r in table.rows)
    print(f"sweep_panda_stiffness: {len(table)} runs -> {csv}; smallest measured margin "
          f"{worst:.3g} N m, largest torque rate {max(r['torque_rate'] for r in table.rows):.4g} "
          f"N m/s, clipped in {sum(r['clipped'] > 0 for r in table.rows)} runs")


if __name__ == "__main__":
    main()
