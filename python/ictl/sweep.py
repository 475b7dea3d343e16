"""Parameter sweeps: one scenario over a grid or a seeded random sample of its parameters, one row
of figures per run, on all cores (threads: each run releases the GIL) or on a Dask cluster. The
scenario is one of the library's, by name, or a user's arm (an ictl.ArmScenario object).

A parameter is named by what it sets:

- ``period``: the loop period [s] of a fixed-period run (paper scenarios; None is continuous);
- ``sensor.<field>``: a field of the sensor model (``sensor.q_noise``, ``sensor.fe_noise``,
  ``sensor.encoder``, ``sensor.delay``, ...; ictl.Sensor);
- ``loop``: the Panda's loop ("sampled", "continuous") or "mujoco" for a paper scenario;
- anything else: a field of the scenario object, with dots for nested fields
  (``K_P``, ``gains.Gamma_d``, ``bound_scale``, ``plant_dynamics``; an arm's ``gains.K_D``,
  ``gains.null_damping``, ``reference.omega``, ``environment.k_e``, ``duration``, ``loop``
  "library" or "mujoco"); a scalar given for a vector
  field sets every component; an enum field (``form``, ``rule``) takes its name (``remark2``);
- a name ending in ``*`` scales the scenario's own value instead (``gains.Gamma_d*`` = 0.1 is a
  tenth of the paper's Gamma_d).

Every run is independent and rebuilt from its row alone (the scenario's name, the values, the
sensor seed), so ``run_row(spec)`` on any machine reproduces it; rows come back in the order of the
specs whatever ran where, so the in-process and the Dask paths give the same table.
"""

import concurrent.futures
import csv
import itertools
import math
import os
import sys
import time
from types import SimpleNamespace

import numpy as np

from . import _ictl
from .scenarios import run, scenario

RUN_OPTIONS = ("period", "loop")


def grid_specs(name, grid, fixed=None):
    """The specs of a full grid: every combination of the values of `grid` (a dict of name ->
    list), in row-major order (the last parameter varies fastest)."""
    names = list(grid)
    specs = []
    for i, values in enumerate(itertools.product(*(list(grid[n]) for n in names))):
        spec = {"index": i, "scenario": name}
        spec.update(fixed or {})
        spec.update(dict(zip(names, values)))
        specs.append(spec)
    return specs


def sample_specs(name, ranges, runs, seed=0, fixed=None):
    """The specs of `runs` runs drawn uniformly (or log-uniformly) from `ranges`: a dict of name ->
    (low, high) or (low, high, "log"). The draw is a function of `seed` alone."""
    rng = np.random.default_rng(seed)
    specs = []
    for i in range(runs):
        spec = {"index": i, "scenario": name}
        spec.update(fixed or {})
        for n, r in ranges.items():
            lo, hi = float(r[0]), float(r[1])
            log = len(r) > 2 and r[2] == "log"
            u = rng.random()
            spec[n] = math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo))) if log else lo + u * (hi - lo)
        specs.append(spec)
    return specs


def _set_path(obj, path, value, scale):
    *parents, leaf = path.split(".")
    for p in parents:
        obj = getattr(obj, p)
    if not hasattr(obj, leaf):
        if isinstance(obj, SimpleNamespace) and not scale:  # an arm's gains: a keyword argument
            setattr(obj, leaf, value)
            return
        raise ValueError(f"the scenario has no field {path!r}")
    current = getattr(obj, leaf)
    members = getattr(type(current), "__members__", None)
    if members is not None:  # an enum field (form, rule): by name or by value
        if isinstance(value, str):
            if value not in members:
                raise ValueError(f"{path} must be one of {', '.join(members)}, got {value!r}")
            value = members[value]
        else:
            value = type(current)(int(value))
    elif scale:
        value = np.asarray(current) * value
    setattr(obj, leaf, value)


def _named(s):
    return s if isinstance(s, str) else s.name


def build(spec):
    """The scenario object and the run options of one spec (its "scenario": a name, or an object
    such as an ictl.ArmScenario, copied)."""
    s = scenario(spec["scenario"]) if isinstance(spec["scenario"], str) else spec["scenario"].copy()
    options = {"period": None, "loop": None}
    sensor = {}
    for key, value in spec.items():
        if key in ("index", "scenario"):
            continue
        if key in RUN_OPTIONS:
            options[key] = value
        elif key.startswith("sensor."):
            sensor[key[len("sensor."):]] = value
        else:
            scale = key.endswith("*")
            _set_path(s, key[:-1] if scale else key, value, scale)
    if sensor:
        if "seed" not in sensor:
            sensor["seed"] = 1 + int(spec["index"])  # each run its own noise, fixed by its row
        if "delay" in sensor:
            sensor["delay"] = int(sensor["delay"])
        if "seed" in sensor:
            sensor["seed"] = int(sensor["seed"])
        options["sensor"] = _ictl.Sensor(**sensor)
    return s, options


def _figures(summary):
    """The scalar figures of a summary, vectors expanded (u_peak -> u_peak1, ...)."""
    out = {}
    for k, v in summary.items():
        if isinstance(v, str):
            if k == "divergence":
                out[k] = v
            continue
        if isinstance(v, np.ndarray):
            for i, x in enumerate(v):
                out[f"{k}{i + 1}"] = float(x)
        elif isinstance(v, bool):
            out[k] = v
        else:
            out[k] = float(v)
    return out


def run_row(spec):
    """Runs one spec and returns its row: the spec's values, then the run's figures. A run whose
    parameters the library rejects is a row too, with `error` set (and no figures). A spec whose
    scenario is "arena" is one run of the comparison of controllers (ictl.arena)."""
    if spec.get("scenario") == "arena":
        from .comparison import arena_row

        return arena_row(spec)
    row = dict(spec)
    row["scenario"] = _named(spec["scenario"])
    try:
        s, options = build(spec)
        if "sensor" in options:
            row.setdefault("sensor.seed", options["sensor"].seed)
        r = run(s, columns=False, **options)
    except (ValueError, TypeError) as e:
        row["error"] = str(e)
        return row
    row["error"] = ""
    row.update(_figures(r.summary))
    return row


class Table:
    """The rows of a sweep (dicts), in the order of its specs."""

    def __init__(self, rows):
        self.rows = rows
        names = []
        for r in rows:
            for k in r:
                if k not in names:
                    names.append(k)
        self.names = names

    def __len__(self):
        return len(self.rows)

    def column(self, name):
        """One column as an array (float where the values are numbers, NaN where a row lacks it)."""
        values = [r.get(name, math.nan) for r in self.rows]
        try:
            return np.array(values, dtype=float)
        except (TypeError, ValueError):
            return np.array(values, dtype=object)

    def to_csv(self, path):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=self.names, restval="")
            w.writeheader()
            for r in self.rows:
                w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})

    def __eq__(self, other):
        return isinstance(other, Table) and _same_rows(self.rows, other.rows)

    def __repr__(self):
        return f"<ictl.sweep.Table: {len(self.rows)} rows, {len(self.names)} columns>"


def _same_rows(a, b):
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if x.keys() != y.keys():
            return False
        for k in x:
            u, v = x[k], y[k]
            if isinstance(u, float) and isinstance(v, float) and math.isnan(u) and math.isnan(v):
                continue
            if u != v:
                return False
    return True


class Progress:
    """A one-line progress bar on stderr: done/total, runs per second, time left."""

    def __init__(self, total, stream=None, width=30):
        self.total, self.done, self.width = total, 0, width
        self.stream = stream or sys.stderr
        self.start = time.monotonic()

    def update(self, n=1):
        self.done += n
        elapsed = time.monotonic() - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        fill = int(self.width * self.done / max(self.total, 1))
        self.stream.write(
            f"\r[{'#' * fill}{'.' * (self.width - fill)}] {self.done}/{self.total} runs, "
            f"{rate:.1f} runs/s, {left:.0f} s left ")
        if self.done == self.total:
            self.stream.write(f"\n")
        self.stream.flush()


def execute(specs, workers=None, scheduler=None, progress=False):
    """Runs the specs and returns their Table.

    workers: threads (in-process) or Dask workers of a LocalCluster; default: every core.
    scheduler: None runs in-process on threads; "local" starts a Dask LocalCluster of `workers`
        single-threaded worker processes (and stops it after); a string is a Dask scheduler's
        address ("tcp://host:8786") whose workers can import ictl; a distributed.Client is used
        as it is (and left open)."""
    bar = Progress(len(specs)) if progress else None
    rows = [None] * len(specs)
    if scheduler is None:
        n = workers or os.cpu_count() or 1
        with concurrent.futures.ThreadPoolExecutor(max_workers=n) as pool:
            futures = {pool.submit(run_row, s): i for i, s in enumerate(specs)}
            for f in concurrent.futures.as_completed(futures):
                rows[futures[f]] = f.result()
                if bar:
                    bar.update()
        return Table(rows)
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    own = True
    if not isinstance(scheduler, str):
        client, own = scheduler, False
    elif scheduler == "local":
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        futures = client.map(run_row, specs, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        for f in as_completed(futures):
            rows[index[f.key]] = f.result()
            if bar:
                bar.update()
    finally:
        if own:
            client.close()
        if cluster is not None:
            cluster.close()
    return Table(rows)


def sweep(name, *, grid=None, sample=None, runs=None, seed=0, fixed=None, workers=None,
          scheduler=None, progress=False):
    """Sweeps scenario `name` (a name, or a scenario object such as an ictl.ArmScenario) over `grid` (dict of name -> values) or `runs` draws from `sample`
    (dict of name -> (low, high[, "log"])), with `fixed` values in every run; returns a Table.
    See execute() for workers and scheduler."""
    if (grid is None) == (sample is None):
        raise ValueError("give either grid or sample (with runs)")
    if sample is not None:
        if not runs or runs < 1:
            raise ValueError("a sample needs runs >= 1")
        specs = sample_specs(name, sample, runs, seed, fixed)
    else:
        specs = grid_specs(name, grid, fixed)
    if isinstance(name, str):
        scenario(name)  # an unknown name fails here, not in every run
    return execute(specs, workers=workers, scheduler=scheduler, progress=progress)


def plot_map(table, x, y, z, path, *, log_x=False, log_y=False, log_z=False, title=None,
             label=None, mark_diverged=True):
    """A map of figure z over parameters x and y (a grid: one cell per pair; a sample: one dot
    per run), written to `path` (PNG). Diverged runs are hatched; rejected ones left blank."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    xs, ys, zs = table.column(x), table.column(y), table.column(z)
    div = table.column("diverged") if "diverged" in table.names else np.zeros(len(xs))
    div = np.array([bool(d) and d == d for d in div])
    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=110)
    ux, uy = np.unique(xs), np.unique(ys)
    norm = None
    finite = zs[np.isfinite(zs) & ~div]
    if log_z and finite.size and finite.min() > 0:
        norm = LogNorm(vmin=finite.min(), vmax=finite.max())
    if len(ux) * len(uy) == len(xs):  # a grid
        Z = np.full((len(uy), len(ux)), np.nan)
        D = np.zeros_like(Z, dtype=bool)
        for xi, yi, zi, di in zip(xs, ys, zs, div):
            j, i = np.searchsorted(ux, xi), np.searchsorted(uy, yi)
            Z[i, j] = np.nan if di else zi
            D[i, j] = di
        ex = _edges(ux, log_x)
        ey = _edges(uy, log_y)
        mesh = ax.pcolormesh(ex, ey, np.ma.masked_invalid(Z), norm=norm, cmap="viridis",
                             shading="flat")
        if mark_diverged and D.any():
            for i, j in zip(*np.nonzero(D)):
                ax.fill_between([ex[j], ex[j + 1]], ey[i], ey[i + 1], facecolor="none",
                                edgecolor="red", hatch="xx", linewidth=0)
        for i in range(len(uy)):
            for j in range(len(ux)):
                if D[i, j]:
                    ax.text(np.sqrt(ex[j] * ex[j + 1]) if log_x else 0.5 * (ex[j] + ex[j + 1]),
                            np.sqrt(ey[i] * ey[i + 1]) if log_y else 0.5 * (ey[i] + ey[i + 1]),
                            "div.", ha="center", va="center", color="red", fontsize=7)
                elif np.isfinite(Z[i, j]):
                    ax.text(np.sqrt(ex[j] * ex[j + 1]) if log_x else 0.5 * (ex[j] + ex[j + 1]),
                            np.sqrt(ey[i] * ey[i + 1]) if log_y else 0.5 * (ey[i] + ey[i + 1]),
                            f"{Z[i, j]:.2g}", ha="center", va="center", color="white",
                            fontsize=7)
    else:
        mesh = ax.scatter(xs[~div], ys[~div], c=zs[~div], norm=norm, cmap="viridis", s=18)
        if mark_diverged and div.any():
            ax.scatter(xs[div], ys[div], marker="x", color="red", s=18, label="diverged")
            ax.legend(loc="best", fontsize=8)
    if log_x:
        ax.set_xscale("log")
    if log_y:
        ax.set_yscale("log")
    if len(ux) * len(uy) == len(xs):  # a tick at every grid value
        ax.set_xticks(ux, [f"{v:g}" for v in ux], minor=False)
        ax.set_yticks(uy, [f"{v:g}" for v in uy], minor=False)
        ax.minorticks_off()
    fig.colorbar(mesh, ax=ax, label=label or z)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title or f"{z} over {x} and {y}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _edges(u, log):
    """Cell edges around sorted centres u (geometric midpoints on a log axis)."""
    if len(u) == 1:
        return np.array([u[0] * 0.9, u[0] * 1.1]) if log else np.array([u[0] - 0.5, u[0] + 0.5])
    v = np.log(u) if log else u.astype(float)
    mid = 0.5 * (v[1:] + v[:-1])
    e = np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])
    return np.exp(e) if log else e
