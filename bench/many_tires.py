"""`make bench-tires`: what tc.solve_many_tires costs per tire, measured on this machine.

In this process: a ring table's build (condensed.build, 1 and 2 threads) per tire, its disk
entry's size and read time, a tire's batch of N points (solve_many, 1 thread) for the default
belt, its clamped ends and the paper's scheme.  On a dask LocalCluster (2 worker processes of one
thread, a fresh cache folder): tires whose tables are built by the workers, then read from the disk
cache, the per-task overhead (cached tables, 1-point batches) and each worker's resident memory.
Writes bench/many_tires.json and prints it with the extrapolation to a 10^5-design study that
docs/many_tires.md quotes.  Nothing is asserted.  About a minute.
"""
from __future__ import annotations

import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import tirecasadi as tc  # noqa: E402
from tirecasadi import condensed, layout  # noqa: E402

TIRE = tc.load_tire()
DEG = np.pi / 180


def variants(n, seed):
    """n tires around the default: inflation pressure, tread and sidewall stiffness moved +-10 %."""
    rng = np.random.default_rng(seed)
    f = rng.uniform(0.9, 1.1, size=(n, 3))
    return [TIRE.replace(p=TIRE.p * a, K_t=TIRE.K_t * b, K_r0=TIRE.K_r0 * c) for a, b, c in f]


def rss_mb() -> float:
    import psutil
    return psutil.Process().memory_info().rss / 2**20


def worker_rss():
    import psutil
    return psutil.Process().memory_info().rss / 2**20


def set_cache(folder):
    os.environ["TIRECASADI_CACHE"] = folder


def worker_tables():
    from tirecasadi import condensed as c
    return sum(isinstance(k, tuple) for k in c._MEMORY)


def med(xs):
    return float(statistics.median(xs))


def main():
    # a fresh cache folder, set in main (not at import: the workers' processes are spawned, and
    # re-import this script's top level: each would make a folder of its own) before the cluster
    # starts: the workers inherit it
    cache = tempfile.mkdtemp(prefix="tirecasadi-bench-tires-")
    os.environ["TIRECASADI_CACHE"] = cache
    out = {"machine": {"cores": os.cpu_count(), "load_average_at_start": os.getloadavg()}}
    code = layout.FORMULATION_CODE["consistent"]

    # --- the table: build (1, 2 threads), size, read back
    tires = variants(3, 1)
    b1, b2 = [], []
    for t in tires:
        v = np.array(t.vector())
        for th, acc in ((1, b1), (2, b2)):
            t0 = time.perf_counter()
            condensed.build(v, code, threads=th)
            acc.append(time.perf_counter() - t0)
    prep = condensed.prepared(tires[0])
    entry = next(Path(cache).glob("*.npy"))
    reads = []
    for _ in range(20):
        t0 = time.perf_counter()
        np.load(entry)
        reads.append(time.perf_counter() - t0)
    out["table"] = {"build_s_1_thread": b1, "build_s_2_threads": b2, "build_s_1_thread_median": med(b1),
                    "build_s_2_threads_median": med(b2), "entry_bytes": entry.stat().st_size,
                    "in_memory_bytes": int(prep.nbytes), "read_ms_median": 1e3 * med(reads)}

    # --- a tire's batch, 1 thread (its table in memory)
    t = tires[0]
    cases = {"default belt (11, 6), junction ends": ({}, np.linspace(2500, 5500, 16)),
             "belt (11, 6), clamped ends": ({"ends": "clamped"}, np.linspace(2500, 5500, 64)),
             "paper's scheme": ({"basis": "paper"}, np.linspace(2500, 5500, 10_000))}
    out["batch"] = {}
    for name, (opts, W) in cases.items():
        times = []
        for _ in range(3 if W.size > 20 else 1):
            t0 = time.perf_counter()
            b = tc.solve_many(t, W, 1 * DEG, 10.0, threads=1, **opts)
            times.append(time.perf_counter() - t0)
        s = min(times)
        out["batch"][name] = {"points": int(W.size), "s_per_batch": s, "ms_per_point": 1e3 * s / W.size,
                              "converged": int(b.converged.sum())}
    out["process_rss_mb_after_solves"] = rss_mb()

    # --- on a LocalCluster
    from dask.distributed import Client, LocalCluster
    many = variants(8, 2)
    W = np.linspace(3000, 5000, 8)
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cl, \
            Client(cl) as client:
        client.run(lambda: __import__("tirecasadi"))
        tc.solve_many_tires([TIRE, TIRE], W, 1 * DEG, 10.0, client=client)     # warm: the library loaded
        rss0 = client.run(worker_rss)
        d = {"workers": 2, "threads_per_worker": 1, "tires": len(many), "points_per_tire": int(W.size),
             "rss_mb_idle": list(rss0.values())}
        for label, opts in (("paper's scheme", {"basis": "paper"}), ("default belt", {})):
            os.environ["TIRECASADI_CACHE"] = fresh = tempfile.mkdtemp(dir=cache)
            client.run(set_cache, fresh)
            t0 = time.perf_counter()
            tc.solve_many_tires(many, W, 1 * DEG, 10.0, client=client, **opts)
            built = time.perf_counter() - t0
            entries = {p.name: p.stat().st_mtime_ns for p in Path(fresh).glob("*.npy")}
            t0 = time.perf_counter()
            tc.solve_many_tires(many, W, 1 * DEG, 10.0, client=client, **opts)
            cached = time.perf_counter() - t0
            again = {p.name: p.stat().st_mtime_ns for p in Path(fresh).glob("*.npy")}
            d[label] = {"wall_s_tables_built": built, "wall_s_tables_from_disk": cached,
                        "s_per_tire_built": built / len(many), "s_per_tire_from_disk": cached / len(many),
                        "entries_written": len(entries), "entries_rewritten_by_the_second_run":
                        sum(again.get(k) != v for k, v in entries.items())}
        n = 40
        one = [TIRE] * n
        t0 = time.perf_counter()
        tc.solve_many_tires(one, W[:1], 1 * DEG, 10.0, client=client, basis="paper")
        d["task_overhead_ms"] = 1e3 * (time.perf_counter() - t0) * 2 / n      # 2 workers
        d["rss_mb_after"] = list(client.run(worker_rss).values())
        d["tables_held_after"] = list(client.run(worker_tables).values())
    out["dask"] = d

    # --- the extrapolation: 10^5 designs, each a table and a batch, on N single-threaded workers
    per = {name: out["table"]["build_s_1_thread_median"] + c["s_per_batch"] + d["task_overhead_ms"] / 1e3
           for name, c in out["batch"].items()}
    out["study_1e5"] = {name: {"core_hours": 1e5 * s / 3600, "hours_on_workers": {n: 1e5 * s / 3600 / n
                                                                                    for n in (2, 16, 64, 256)}}
                        for name, s in per.items()}
    out["study_1e5"]["disk_cache_gb"] = 1e5 * out["table"]["entry_bytes"] / 1e9
    out["machine"]["load_average_at_end"] = os.getloadavg()
    path = ROOT / "bench" / "many_tires.json"
    path.write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    print(f"written {path}")


if __name__ == "__main__":
    main()
