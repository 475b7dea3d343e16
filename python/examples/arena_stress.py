"""The comparison's stress map: where each controller keeps its promises, over gain scale x error.

Each run is the arena's step scene (docs/comparison.md) for 2 s: x_d steps by e along y and the
orientation by 90 degrees x e / 0.4 m about z at 0.5 s, with every stiffness of the controller
scaled by g (every damping by sqrt(g)); 1 kHz behind the Franka robot interface, the library's
plant. A cell is red when a tick would stop a Franka (a torque step beyond 1000 N m/s before any
limiter, a total beyond 87 / 12 N m, a non-finite command), orange when the command reached T_i
before any clip without a stop, green when neither.

    python3 arena_stress.py [OUT_DIR] [--scheduler local|ADDRESS] [--workers N]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

import ictl  # noqa: E402
from ictl import comparison, sweep  # noqa: E402

SCALES = [0.25, 0.5, 1, 2, 4]
STEPS = [0.05, 0.1, 0.2, 0.4]
CLASSES = ["within", "beyond", "stop"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", nargs="?", default="results")
    p.add_argument("--scheduler")
    p.add_argument("--workers", type=int)
    a = p.parse_args()
    os.makedirs(f"{a.out}/figures", exist_ok=True)
    specs = ictl.arena_stress_specs(gain_scales=SCALES, steps=STEPS)
    table = sweep.execute(specs, workers=a.workers, scheduler=a.scheduler, progress=True)
    for r in table.rows:
        r["class"] = ictl.stress_class(r)
    table = sweep.Table(table.rows)  # with the new column
    table.to_csv(f"{a.out}/arena_stress.csv")
    runs = [(c, t) for c in comparison.CONTROLLERS for t in comparison.tunings(c)]
    cols = 4
    rows = (len(runs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), squeeze=False)
    cmap = ListedColormap(["#2ca02c", "#ff7f0e", "#d62728"])
    for ax, (c, t) in zip(axes.flat, runs):
        grid = [[CLASSES.index(next(r["class"] for r in table.rows
                                    if r["controller"] == c and r["tuning"] == t
                                    and r["gain_scale"] == g and r["step"] == e))
                 for g in SCALES] for e in STEPS]
        ax.imshow(grid, cmap=cmap, vmin=0, vmax=2, origin="lower", aspect="auto")
        ax.set_xticks(range(len(SCALES)), [f"{g:g}" for g in SCALES])
        ax.set_yticks(range(len(STEPS)), [f"{e:g}" for e in STEPS])
        ax.set_title(c if c in comparison.LAWS else f"{c} ({t})", fontsize=10)
        ax.set_xlabel("gain scale")
        ax.set_ylabel("step [m]")
    for ax in list(axes.flat)[len(runs):]:
        ax.axis("off")
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(3)]
    fig.legend(handles, ["within the limits", "beyond T_i (clipped)", "would stop a Franka"],
               loc="lower right", ncol=3)
    fig.suptitle("Panda, step of x_d (and 90 deg x step / 0.4 m) at 1 kHz behind the Franka "
                 "interface: gain scale x step")
    fig.tight_layout(rect=(0, 0.04, 1, 0.96))
    fig.savefig(f"{a.out}/figures/arena_stress.png", dpi=100)
    print(f"arena_stress: {len(table)} runs -> {a.out}/arena_stress.csv")
    for c, t in runs:
        within = sum(1 for r in table.rows
                     if r["controller"] == c and r["tuning"] == t and r["class"] == "within")
        print(f"  {c:16s} {t:8s}: within the limits in {within} of {len(SCALES) * len(STEPS)}")


if __name__ == "__main__":
    main()
