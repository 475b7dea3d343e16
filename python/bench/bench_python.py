"""What Python costs on top of the C++ library (docs/performance.md, "From Python"):

1. one step() call of each law from Python, against the C++ step of the same law in the same
   session (Google Benchmark, bench_ictl: BM_AdaptiveImpedance_Step, BM_SpSd_Scara_Step);
2. a whole paper scenario from Python (ictl.run, without and with the columns) against the same
   scenario in C++ (BM_Scenario/<name>, no output) and against the program (ictl_reproduce,
   which also writes the CSV);
3. sweeps: runs per second on 1 and 2 workers, in-process (threads) and on a Dask LocalCluster,
   and the cluster's overhead per run (runs of zero duration).

    python3 bench_python.py ICTL_BENCH ICTL_REPRODUCE   (build/test/bench/ictl_bench, build/test/examples/ictl_reproduce)
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import ictl
from ictl import sweep


def best_of(f, repeat=7):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times), statistics.median(times)


def cpp(bench, pattern):
    """Median real time [s] of each benchmark matching `pattern`, by name (without its
    /min_time suffix)."""
    with tempfile.NamedTemporaryFile(suffix=".json") as f:
        subprocess.run([bench, f"--benchmark_filter={pattern}", f"--benchmark_out={f.name}",
                        "--benchmark_out_format=json", "--benchmark_repetitions=3",
                        "--benchmark_report_aggregates_only=true"],
                       capture_output=True, text=True, check=True)
        data = json.load(open(f.name))
    res = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
            res[b["run_name"].split("/min_time")[0]] = b["real_time"] * scale
    return res


def step_overhead(bench):
    arm = ictl.two_link_arm()
    ai = ictl.AdaptiveImpedance(arm, M_d=2, B_d=50, K_d=150, K_D=2000,
                                Gamma_d=[200, 0.0007, 0.08, 20, 0.15], Gamma_k=1.2, Lambda_k=50,
                                lambda_=10, lambda_a=1 / 60, K_P=15000,
                                theta_d0=[2.0, 0.15, 0.15, 30.0, 1.0], theta_k0=[0.5, 0.6])
    q, qd = np.array([0.1, 1.2]), np.array([0.2, -0.1])
    x = arm.position(q)
    fe, xd = np.zeros(2), x + 0.01
    n = 20000

    def ai_loop():
        for _ in range(n):
            ai.step(q, qd, x, fe, xd, dt=1e-3)

    sc = ictl.scara()
    ss = ictl.SaturatingStiffness(sc, K_P=[1550, 1550, 1250], K_D=[100, 100, 370],
                                  T=[150, 15, 130], M_P=[25, 20, 63.5], M_D=[3, 3, 32],
                                  rule="remark2")
    q3, qd3 = np.array([0.3, 1.2, 0.05]), np.zeros(3)
    x3 = sc.position(q3)
    fe3, xd3 = np.zeros(3), x3 + 0.01

    def ss_loop():
        for _ in range(n):
            ss.step(q3, qd3, x3, fe3, xd3)

    t_ai = best_of(ai_loop, 5)[0] / n
    t_ss = best_of(ss_loop, 5)[0] / n
    c = cpp(bench, "^(BM_AdaptiveImpedance_Step|BM_SpSd_Scara_Step)$")
    print("| call | Python | C++ (bench_ictl, same session) | Python overhead |")
    print("|---|---|---|---|")
    for label, t, key in (("AdaptiveImpedance.step (2-DOF, [AI] Test 1)", t_ai,
                           "BM_AdaptiveImpedance_Step"),
                          ("SaturatingStiffness.step (SCARA, SP-SD)", t_ss, "BM_SpSd_Scara_Step")):
        print(f"| {label} | {t * 1e9:.0f} ns | {c[key] * 1e9:.0f} ns | "
              f"{(t - c[key]) * 1e9:.0f} ns |")


def whole_runs(bench, reproduce):
    names = ["impedance_t1_lissajous", "stiffness_t1_rotradi", "stiffness_t2_scara"]
    c = cpp(bench, "^BM_Scenario(Summary)?/(" + "|".join(names) + ")/")
    print("\n| scenario | C++ run (BM_Scenario) | C++ run + summary (BM_ScenarioSummary) | "
          "ictl.run, columns=False | ictl.run (columns) | ictl_reproduce (CSV, process) |")
    print("|---|---|---|---|---|---|")
    for name in names:
        s = ictl.scenario(name)
        t_no = best_of(lambda: ictl.run(s, columns=False))[1]
        t_cols = best_of(lambda: ictl.run(s))[1]
        with tempfile.TemporaryDirectory() as d:
            t_prog = best_of(lambda: subprocess.run([reproduce, "--out", d, name], check=True,
                                                    stdout=subprocess.DEVNULL), 5)[1]
        bare, ref = c[f"BM_Scenario/{name}"], c[f"BM_ScenarioSummary/{name}"]
        print(f"| `{name}` | {bare * 1e3:.1f} ms | {ref * 1e3:.1f} ms | {t_no * 1e3:.1f} ms "
              f"({100 * (t_no / ref - 1):+.1f} %) | {t_cols * 1e3:.1f} ms | {t_prog * 1e3:.1f} ms |")


def scaling():
    grid = {"K_P": [1000 + 10 * i for i in range(12)]}
    fixed = {"duration": 5.0, "rule": ictl.DesignRule.remark2}
    specs = sweep.grid_specs("stiffness_t1_rotradi", grid, fixed)
    zero = sweep.grid_specs("stiffness_t1_rotradi", {"K_P": [1000 + i for i in range(200)]},
                            {"duration": 0.0})
    from distributed import Client, LocalCluster

    runs = specs + [dict(s, index=s["index"] + 12) for s in specs]
    print("\n| path | workers | runs/s (24 runs of stiffness_t1_rotradi, 5 s each) | "
          "time per run of 0 s (200 runs: the path's own overhead) | start-up |")
    print("|---|---|---|---|---|")
    for sched in ("threads", "dask"):
        for w in (1, 2):
            t0 = time.perf_counter()
            if sched == "dask":
                cluster = LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
                client = Client(cluster)
                sweep.execute(zero[:w], scheduler=client)  # workers import ictl
            start = time.perf_counter() - t0
            target = client if sched == "dask" else None
            t0 = time.perf_counter()
            sweep.execute(runs, workers=w, scheduler=target)
            rate = len(runs) / (time.perf_counter() - t0)
            t0 = time.perf_counter()
            sweep.execute(zero, workers=w, scheduler=target)
            per = (time.perf_counter() - t0) / len(zero)
            if sched == "dask":
                client.close()
                cluster.close()
            print(f"| {'Dask LocalCluster' if sched == 'dask' else 'in-process threads'} | {w} | "
                  f"{rate:.1f} | {per * 1e3:.2f} ms | "
                  f"{f'{start:.1f} s' if sched == 'dask' else '-'} |")


def main():
    bench, reproduce = sys.argv[1], sys.argv[2]
    print(f"ictl {ictl.__version__}, {os.cpu_count()} cores\n")
    step_overhead(bench)
    whole_runs(bench, reproduce)
    scaling()


if __name__ == "__main__":
    main()
