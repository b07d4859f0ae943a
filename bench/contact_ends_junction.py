"""The consistent junction in one dimension: the contact belt's ends with zero tread compression.

    python bench/contact_ends_junction.py     (~20 s; writes bench/contact_ends_junction.json)

The 1-D (wheel-plane, 0 deg, V = 0) version of the junction derived in docs/model.md ("The contact
belt's ends", *Not built yet*), solved with the project's own free ring (`compiled.ring_solve`,
consistent formulation, with the junction's end rotation and end moment in (12), (13)) and a
contact strip solved here by finite differences.  It answers issue 18, item 3's "the theta0 that
then follows", before the 2-D build.

Strip (y in [0, c], c = a theta0, even in y): e(y) the belt's inward displacement from the plane of
zero tread compression (e < 0 where the tread is compressed, q = -K_m e):
    D_x e'''' - N_y b e'' + K_m b e = -p b - f(xi(y)),   xi = (c^2 - y^2)/(2a) + zeta   (47), (51)
(the sidewall springs' line load f = K_r(xi) xi of the two edges, with w-bar left out of xi as in
(51); the 1-D reading of bench/contact_ends_1d.py, which reproduces the project's theta0 and c).
Junction at y = c (theta = theta0), all four quantities continuous:
    displacement  e(c) = 0 (the end at zero compression; (28) then gives delta exactly, (14));
    rotation      rot = e'(c) is the ring's end rotation of (12);
    moment        e''(c) = 1/a + m/D_x, m the ring's end moment of (13) (curvature continuity);
    shear         D_x e'''(c) = F(theta0, rot, m), the ring's end shear (57), both normal to the
                  common tangent: by the strip's balance int_0^c (q b - p b - f) dy = F - N_y b rot
                  (the tension, along the tangent on both sides, has the vertical part N_y b rot).
Unknowns theta0, rot, m; rows: the rotation (rot = e'(c) of the strip solved with its moment
condition), the shear, and the load W = 2 int_0^c q b dy.  The paper's 1-D scheme (rot = m = 0 on
the ring, the strip clamped, omega1 keeping the shear) is the comparison, with the project's own
tc.solve at 0 deg, and the unilateral ring of bench/contact_ends_1d.json.

Discretisation: the strip by second-order central differences on N intervals (ghost nodes: even
at y = 0, the moment condition at y = c), its integrals by the trapezoidal rule; the ring at
n = 400 and 800 intervals with Richardson (its h^2 term).  The stated error: N = 250 and 500 (each
with 2N for Richardson), both from the same cold start, printed and stored.  (N = 1000 does not
converge from a cold start: the fourth difference's condition ~ N^4 puts the rows' noise above the
Newton's 2e-7 W; at 500 it is ~3e-8 W.)

Shared with the unilateral ring of bench/contact_ends_1d.py, and so not validated by the agreement
of the two: the strip's tension N_y b (the ring's own axial force at theta0 is 30-57 % lower; with
it theta0 moves by -1.6 to -2 %, the peak by +2 to +6 %, F by -10 to -18 %, the end moment at 4 kN
from 0.26 to 0.49 N m: an independent review's numbers).
"""
from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import scipy.linalg as sl

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import tirecasadi as tc  # noqa: E402
from tirecasadi import compiled, layout  # noqa: E402

TIRE = tc.load_tire()
T = TIRE.vector()
A, B, P, DX, KM = TIRE.a, TIRE.b, TIRE.p, TIRE.D_x, TIRE.K_m
NYB = TIRE.N_y * B
CONSISTENT = layout.FORMULATION_CODE["consistent"]


def spring(xi):
    """Section 3: f(xi) = K_r0 (1 - kappa_r tanh(xi/xi_s)) xi [N/m]."""
    return TIRE.K_r0 * (1 - TIRE.kappa_r * np.tanh(xi / TIRE.xi_s)) * xi


def ring(theta0, rot, m):
    """(zeta, F) of the free ring with the junction's (rot, m), Richardson over n = 400, 800."""
    q = [compiled.ring_solve(CONSISTENT, T, theta0, 0.0, n, 0.0, end=(rot, m)) for n in (400, 800)]
    if q[0][0] or q[1][0]:
        raise RuntimeError(f"ring not converged at theta0 = {theta0}, end = {(rot, m)}")
    z = (4 * q[1][2] - q[0][2]) / 3
    return z[0], z[1]          # layout RING_Q: zeta, F first


def strip(c, zeta, kappa_end, N):
    """e on y_j = j c/N, j = 0..N (e_N = 0), with e'' (c) = kappa_end; returns y, e, e'(c)."""
    h = c / N
    y = np.linspace(0.0, c, N + 1)
    load = -P * B - spring((c**2 - y[:N] ** 2) / (2 * A) + zeta)
    # banded matrix over e_0..e_(N-1): D (d4) - T (d2) + K_m b, ghosts e_-j = e_j, e_N = 0,
    # e_(N+1) = kappa_end h^2 - e_(N-1)
    n = N
    ab = np.zeros((5, n))          # solve_banded layout, (l, u) = (2, 2)
    rhs = load.copy()
    c4, c2 = DX / h**4, NYB / h**2
    stencil = {-2: c4, -1: -4 * c4 - c2, 0: 6 * c4 + 2 * c2 + KM * B, 1: -4 * c4 - c2, 2: c4}

    def add(i, j, v):
        if j < 0:
            j = -j                 # even in y
        if j == N:
            return                 # e_N = 0
        if j == N + 1:             # ghost: kappa_end h^2 - e_(N-1)
            rhs[i] -= v * kappa_end * h**2
            add(i, N - 1, -v)
            return
        ab[2 + i - j, j] += v

    for i in range(n):
        for k, v in stencil.items():
            add(i, i + k, v)
    e = np.append(sl.solve_banded((2, 2), ab, rhs), 0.0)
    # e'(c) by the central difference through the ghost node
    slope = (kappa_end * h**2 - 2 * e[N - 1]) / (2 * h)
    return y, e, slope


def trap(f, y):
    return float(np.sum((f[1:] + f[:-1]) * np.diff(y)) / 2)


def strip_values(c, zeta, kappa_end, N):
    """(e'(c), int_0^c q b dy, int_0^c (q b - p b - f) dy) by Richardson over N and 2N intervals
    (the scheme and the trapezoidal rule are O(h^2)), and the 2N solution (y, e).  N stays ~500:
    the fourth difference's condition grows as N^4 (at N = 2000 the slope is noisy at 5e-6)."""
    out = []
    for n in (N, 2 * N):
        y, e, slope = strip(c, zeta, kappa_end, n)
        q = -KM * e
        xi = (c**2 - y**2) / (2 * A) + zeta
        out.append(np.array([slope, trap(q * B, y), trap(q * B - P * B - spring(xi), y)]))
    return (4 * out[1] - out[0]) / 3, y, e


def _state(th, m, N, rot0=0.045):
    """The ring and the strip at (theta0, m), with rot the fixed point rot = e'(c) (the ring's end
    rotation from the strip's end slope; a contraction, |d slope/d rot| ~ 0.01 through zeta)."""
    c, rot = A * th, rot0
    for _ in range(60):
        zeta, F = ring(th, rot, m)
        vals, y, e = strip_values(c, zeta, 1 / A + m / DX, N)
        if abs(vals[0] - rot) <= 1e-12:    # rad
            break
        rot = vals[0]
    else:
        raise RuntimeError("the end rotation's fixed point did not converge")
    return c, rot, zeta, F, vals, y, e


def consistent(W, N=500, x0=None):
    """The consistent junction at load W: theta0, rot, m and the strip."""
    def rows(x):
        th, m = x
        c, rot, zeta, F, vals, y, e = _state(th, m, N)
        # the shear: the strip's bending shear D_x e'''(c) = react + N_y b e'(c) equals the ring's F
        # (both normal to the common tangent; the tension N_y b along it is the same on both sides)
        return np.array([(vals[2] + NYB * rot - F) / W, (2 * vals[1] - W) / W])

    # Newton on (theta0, m) with a central-difference Jacobian (steps 1e-5 rad, 1e-3 N m: the rows
    # are linear in m and smooth in theta0 at that scale, measured)
    x = np.array([0.24 * math.sqrt(W / 4000), 0.25]) if x0 is None else np.array(x0, float)
    steps = np.array([1e-5, 1e-3])
    for _ in range(30):
        r = rows(x)
        if np.max(np.abs(r)) <= 2e-7:    # of W: the strip's round-off floor (cond ~ N^4) is ~3e-8 W, measured
            break
        J = np.column_stack([(rows(x + d) - rows(x - d)) / (2 * d[k]) for k, d in enumerate(np.diag(steps))])
        x = x - np.linalg.solve(J, r)
    else:
        raise RuntimeError(f"the junction did not converge at W = {W}")
    th, m = x
    c, rot, zeta, F, vals, y, e = _state(th, m, N)
    q = -KM * e
    return {"theta0": th, "c": c, "rot": rot, "m": m, "zeta": zeta, "F": F,
            "delta": A * (1 - math.cos(th)) + zeta, "peak": float(q.max()), "y_peak": float(y[np.argmax(q)]),
            "q_centre": float(q[0]), "q_min": float(q.min()),
            "half_rise": float(c - y[len(q) - 1 - int(np.argmax(q[::-1] >= 0.5 * q.max()))]),
            "q_slope_end": float((q[-2] - q[-1]) / (y[-1] - y[-2])),
            "load_check": 2 * vals[1], "residual": [float(v) for v in rows(x)],
            "y_profile": [float(v) for v in np.linspace(0, c, 41)],
            "q_profile": [float(v) for v in np.interp(np.linspace(0, c, 41), y, q)]}, x


def paper(W):
    """The project's own solution at 0 deg (the paper's junction on the converged belt)."""
    s = tc.solve(TIRE, W, 0.0, 0.0)
    return {"theta0": s.theta0, "c": s.patch.c, "delta": s.deflection, "peak": s.peak_pressure,
            "q_end": KM * s.omega1, "F": s.ring_end.shear, "zeta": s.ring_end.zeta}


def sig(x):
    if isinstance(x, float):
        return float(f"{x:.4g}")
    if isinstance(x, dict):
        return {k: sig(v) for k, v in x.items()}
    if isinstance(x, list):
        return [sig(v) for v in x]
    return x


def main() -> int:
    t0 = time.perf_counter()
    out = {"notes": __doc__.split("\n\n")[1].strip()[:400], "loads": {}}
    uni = json.loads((ROOT / "bench" / "contact_ends_1d.json").read_text())["loads"]
    conv = {}
    for N in (250, 500):                 # each from the same cold start
        r, _ = consistent(4000.0, N, None)
        conv[N] = {k: r[k] for k in ("theta0", "rot", "m", "delta", "peak", "q_centre", "half_rise")}
    rel = {k: abs(conv[250][k] - conv[500][k]) / abs(conv[500][k]) for k in conv[500]}
    out["convergence_4kN"] = {"by_N": {str(k): v for k, v in conv.items()}, "relative_250_vs_500": rel}
    print("refinement at 4 kN (N = 250, 500, each with 2N for Richardson, cold starts):")
    for k in conv[500]:
        print(f"  {k:10s} " + "  ".join(f"{conv[N][k]:.7g}" for N in conv))
    print(f"{'W':>6} {'model':<22} {'theta0':>8} {'c mm':>7} {'delta mm':>9} {'peak kPa':>9} {'q end kPa':>9} "
          f"{'F N':>7} {'rot deg':>8} {'m N m':>7}")
    for W in (3000.0, 4000.0, 5000.0):
        r, x = consistent(W, 500, None)
        pp = paper(W)
        u = uni[str(int(W))]["unilateral"] if str(int(W)) in uni else uni[str(W)]["unilateral"]
        out["loads"][str(int(W))] = {"consistent_junction": r, "paper_junction_project": pp,
                                     "unilateral_ring": {k: u[k] for k in ("delta", "c", "peak", "half_rise")}}
        print(f"{W:6.0f} {'consistent junction':<22} {r['theta0']:8.4f} {r['c']*1e3:7.2f} {r['delta']*1e3:9.3f} "
              f"{r['peak']/1e3:9.1f} {0.0:9.1f} {r['F']:7.1f} {math.degrees(r['rot']):8.3f} {r['m']:7.3f}")
        print(f"{'':6} {'paper (project)':<22} {pp['theta0']:8.4f} {pp['c']*1e3:7.2f} {pp['delta']*1e3:9.3f} "
              f"{pp['peak']/1e3:9.1f} {pp['q_end']/1e3:9.1f} {pp['F']:7.1f} {0.0:8.3f} {0.0:7.3f}")
        print(f"{'':6} {'unilateral ring (1-D)':<22} {'':8} {u['c']*1e3:7.2f} {u['delta']*1e3:9.3f} "
              f"{u['peak']/1e3:9.1f} {0.0:9.1f}")
        print(f"{'':6} consistent: q_min {r['q_min']/1e3:.2f} kPa, half-rise {r['half_rise']*1e3:.2f} mm, "
              f"end slope {r['q_slope_end']/1e6:.1f} kPa/mm, load check {r['load_check']:.2f} N")
    out["runtime_s"] = time.perf_counter() - t0
    (ROOT / "bench" / "contact_ends_junction.json").write_text(json.dumps(sig(out), indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
