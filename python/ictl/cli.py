"""ictl-sweep: a parameter sweep of an ictl scenario from the command line.

    ictl-sweep impedance_t1_lissajous --grid 'period=1/500,1/2000,1/10000' \\
        --grid 'gains.Gamma_d*=0.01,0.1,1' --out sweep.csv \\
        --map tracking_error_tail --x period --y 'gains.Gamma_d*' --log-x --log-y --log-z

Values: a comma-separated list (fractions like 1/2000 allowed), or LO:HI:N for N evenly spaced
values (LO:HI:N:log for geometric spacing). --sample NAME=LO:HI[:log] with --runs N draws a
seeded random sample instead of a grid. --set NAME=VALUE fixes a value in every run.
"""

import argparse
import sys

import numpy as np

from .scenarios import scenario_names
from .sweep import grid_specs, execute, plot_map, sample_specs


def _number(text):
    text = text.strip()
    if "/" in text:
        a, b = text.split("/", 1)
        return float(a) / float(b)
    try:
        return int(text)
    except ValueError:
        return float(text)


def _value(text):
    """A number, a comma-list of numbers, or a plain string (e.g. a loop name)."""
    try:
        if "," in text:
            return [_number(t) for t in text.split(",")]
        return _number(text)
    except ValueError:
        return text


def _values(text):
    parts = text.split(":")
    if len(parts) in (3, 4) and all(p for p in parts[:3]):
        lo, hi, n = _number(parts[0]), _number(parts[1]), int(parts[2])
        log = len(parts) == 4 and parts[3] == "log"
        return list(np.geomspace(lo, hi, n) if log else np.linspace(lo, hi, n))
    return [_number(t) for t in text.split(",")]


def _pair(text, what):
    if "=" not in text:
        raise SystemExit(f"ictl-sweep: {what} needs NAME=VALUES, got {text!r}")
    name, values = text.split("=", 1)
    return name.strip(), values


def main(argv=None):
    p = argparse.ArgumentParser(prog="ictl-sweep", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", help="one of: " + ", ".join(scenario_names()))
    p.add_argument("--grid", action="append", default=[], metavar="NAME=VALUES",
                   help="a swept parameter and its values (repeat for a multi-dimensional grid)")
    p.add_argument("--sample", action="append", default=[], metavar="NAME=LO:HI[:log]",
                   help="a parameter drawn uniformly (or log-uniformly) per run")
    p.add_argument("--runs", type=int, help="number of runs of a --sample sweep")
    p.add_argument("--seed", type=int, default=0, help="seed of a --sample sweep's draw")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a value every run takes (e.g. period=1e-3, sensor.q_noise=1e-4)")
    p.add_argument("--workers", type=int, help="threads or Dask workers (default: every core)")
    p.add_argument("--scheduler", help="'local' for a Dask LocalCluster, or a scheduler address")
    p.add_argument("--out", default="sweep.csv", help="the table (CSV)")
    p.add_argument("--map", dest="z", help="the figure to map over --x and --y")
    p.add_argument("--x", help="the parameter on the map's x axis")
    p.add_argument("--y", help="the parameter on the map's y axis")
    p.add_argument("--figure", help="the map's PNG (default: the table's name with .png)")
    p.add_argument("--title", help="the map's title")
    p.add_argument("--log-x", action="store_true")
    p.add_argument("--log-y", action="store_true")
    p.add_argument("--log-z", action="store_true", help="a logarithmic colour scale")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    a = p.parse_args(argv)

    if a.scenario not in scenario_names():
        p.error(f"unknown scenario {a.scenario!r}")
    fixed = {}
    for s in a.set:
        name, value = _pair(s, "--set")
        fixed[name] = _value(value)
    if bool(a.grid) == bool(a.sample):
        p.error("give --grid or --sample (with --runs)")
    if a.grid:
        grid = {}
        for g in a.grid:
            name, values = _pair(g, "--grid")
            grid[name] = _values(values)
        specs = grid_specs(a.scenario, grid, fixed)
    else:
        if not a.runs:
            p.error("--sample needs --runs N")
        ranges = {}
        for s in a.sample:
            name, values = _pair(s, "--sample")
            parts = values.split(":")
            ranges[name] = (_number(parts[0]), _number(parts[1])) + (("log",) if parts[2:] == ["log"] else ())
        specs = sample_specs(a.scenario, ranges, a.runs, a.seed, fixed)

    table = execute(specs, workers=a.workers, scheduler=a.scheduler, progress=not a.no_progress)
    table.to_csv(a.out)
    failed = sum(1 for r in table.rows if r.get("error"))
    diverged = sum(1 for r in table.rows if r.get("diverged") is True)
    print(f"ictl-sweep: {len(table)} runs ({diverged} diverged, {failed} rejected) -> {a.out}")
    if failed:
        first = next(r["error"] for r in table.rows if r.get("error"))
        print(f"  first rejection: {first}")
    if a.z:
        if not (a.x and a.y):
            p.error("--map needs --x and --y")
        fig = a.figure or (a.out.rsplit(".", 1)[0] + ".png")
        plot_map(table, a.x, a.y, a.z, fig, log_x=a.log_x, log_y=a.log_y, log_z=a.log_z,
                 title=a.title)
        print(f"  map of {a.z} -> {fig}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
