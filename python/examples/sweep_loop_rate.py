"""[AI] Test 1 over loop rate x Gamma_d scale: where the paper's adaptation gains need which rate.

Each run is [AI] Test 1 (10 s of the Lissajous path (39), the paper's gains and Table 1 plant)
in a fixed-period loop (ictl::step, zero-order hold, the plant RK4 at 1e-4 s or the period if
shorter), with Gamma_d scaled; the figure is the largest tracking error |x_d - x| over the last
second, a diverged run hatched.

    python3 sweep_loop_rate.py [OUT_DIR] [--scheduler local|ADDRESS] [--workers N]
"""
import argparse
import os

from ictl import sweep

RATES_HZ = [500, 1000, 2000, 5000, 10000, 20000]
SCALES = [0.01, 0.03, 0.1, 0.3, 1.0, 3.0]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", nargs="?", default="results")
    p.add_argument("--scheduler")
    p.add_argument("--workers", type=int)
    a = p.parse_args()
    os.makedirs(f"{a.out}/figures", exist_ok=True)
    table = sweep.sweep("impedance_t1_lissajous",
                        grid={"period": [1.0 / r for r in RATES_HZ], "gains.Gamma_d*": SCALES},
                        workers=a.workers, scheduler=a.scheduler, progress=True)
    csv = f"{a.out}/sweep_loop_rate.csv"
    table.to_csv(csv)
    for r in table.rows:
        r["loop rate [kHz]"] = 1e-3 / r["period"]
    sweep.plot_map(table, "loop rate [kHz]", "gains.Gamma_d*", "tracking_error_tail",
                   f"{a.out}/figures/sweep_loop_rate.png", log_x=True, log_y=True, log_z=True,
                   title="[AI] Test 1: max |x_d - x| over the last second [m]\n"
                         "loop rate x Gamma_d / the paper's (hatched: diverged)",
                   label="max |x_d - x|, last 1 s [m]")
    diverged = [(r["period"], r["gains.Gamma_d*"]) for r in table.rows if r.get("diverged")]
    print(f"sweep_loop_rate: {len(table)} runs, {len(diverged)} diverged -> {csv}")
    for scale in SCALES:
        ok = [1 / r["period"] for r in table.rows
              if r["gains.Gamma_d*"] == scale and not r.get("diverged")
              and r["tracking_error_tail"] < 0.01]
        print(f"  Gamma_d x {scale:g}: within 1 cm from {min(ok):.0f} Hz" if ok
              else f"  Gamma_d x {scale:g}: never within 1 cm")


if __name__ == "__main__":
    main()
