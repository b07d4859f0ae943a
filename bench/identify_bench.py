"""The identification's cost (issue 21, item 2): a fit of 3-5 free parameters to three 25 x 25
footprint maps of a known tire with seeded Gaussian noise, from a start 20-30 % off.

    .venv/bin/python bench/identify_bench.py [--ring] [--json bench/identify.json]

The default case frees contact-belt and tread parameters (K_m, D_xx, C_m): every trial tire shares
the start's ring table (condensed.RING_PARAMETERS), the maps are sampled at the mat's points.
--ring adds the case K_m, D_xx, D_x, K_r0: D_x and K_r0 are ring parameters (each trial tire builds
its own ring table, tc_prepare, ~1-3 s on this shared machine; a fresh cache folder, so none is
found from an earlier run) and move the patch's ends, where the paper scheme's map jumps: its maps
are the sensels' cell means (a 24 x 24 midpoint rule) fitted with cell=.
Prints the wall time, the evaluations, the recovered values against the truth in standard errors.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time

import numpy as np

import tirecasadi as tc

OPS = [(3000.0, math.radians(1.0), 10 / 3.6), (4000.0, math.radians(2.0), 30 / 3.6), (5000.0, math.radians(3.0), 60 / 3.6)]
GRID = (np.linspace(-0.07, 0.07, 25), np.linspace(-0.10, 0.10, 25))   # a sensor mat's points [m]
NOISE = 0.02                                                          # of the map's peak


CELL = (GRID[0][1] - GRID[0][0], GRID[1][1] - GRID[1][0])


def synthetic(tire, ops=OPS, noise=NOISE, seed=1, cells=False):
    """Rows (load, camber, speed, x, y, pressure) of the tire's maps on GRID with Gaussian noise (cells:
    each the mean over its cell by a 24 x 24 midpoint rule)."""
    rng = np.random.default_rng(seed)
    X, Y = np.meshgrid(*GRID, indexing="ij")
    u = (np.arange(24) + 0.5) / 24 - 0.5
    rows = []
    for W, al, V in ops:
        sol = tc.solve(tire, W, al, V, basis="paper")
        if cells:
            q = sum(sol.pressure(X + a * CELL[0], Y + b * CELL[1]) for a in u for b in u).ravel() / u.size ** 2
        else:
            q = sol.pressure(X, Y).ravel()
        q = q + noise * q.max() * rng.standard_normal(q.size)
        rows += [{"load": W, "camber": al, "speed": V, "x": x, "y": y, "pressure": p}
                 for x, y, p in zip(X.ravel(), Y.ravel(), q)]
    return rows


def run(free, factors, label, cells=False):
    base = tc.load_tire()
    truth = {k: getattr(base, k) for k in free}
    rows = synthetic(base, cells=cells)
    start = base.replace(**{k: truth[k] * f for k, f in zip(free, factors)})
    t0 = time.perf_counter()
    r = tc.identify(start, rows, free=free, cell=CELL if cells else None, basis="paper")   # (its maps: the paper scheme's)
    wall = time.perf_counter() - t0
    z = {k: (r.values[k] - truth[k]) / r.stderr[k] for k in free}
    print(f"{label}: {wall:.2f} s, {r.iterations} Jacobians, {r.evaluations} evaluations, success {r.success}")
    for k in free:
        print(f"  {k:6s} true {truth[k]:.6g} start {r.initial[k]:.6g} fitted {r.values[k]:.6g} "
              f"+- {r.stderr[k]:.3g} ({100 * r.relative_stderr[k]:.2f} %): {z[k]:+.2f} SE")
    return {"label": label, "free": list(free), "cells": cells, "seconds": wall,
            "jacobians": r.iterations, "evaluations": r.evaluations, "success": r.success,
            "truth": truth, "fitted": r.values, "stderr": r.stderr, "z": z}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--ring", action="store_true", help="also free ring parameters (D_x, K_r0), on cell means")
    ap.add_argument("--json", default=None)
    a = ap.parse_args(argv)
    # a fresh cache: a ring parameter's trial tires build tables that no earlier run left behind
    os.environ.setdefault("TIRECASADI_CACHE", tempfile.mkdtemp(prefix="tc-identify-bench-"))
    out = [run(("K_m", "D_xx", "C_m"), (1.25, 0.8, 1.3), "contact parameters K_m, D_xx, C_m (one shared table)")]
    if a.ring:
        out.append(run(("K_m", "D_xx", "D_x", "K_r0"), (1.25, 0.8, 1.2, 0.8),
                       "with ring parameters K_m, D_xx, D_x, K_r0 (a ring table per trial tire; cell means)", cells=True))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
