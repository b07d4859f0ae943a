"""Seeded random use of tirecasadi and the invariants every answer must meet (issue 10).

Shared by tests/test_fuzz.py (a few hundred points in `make test`) and bench/fuzz.py (the
10^5-point run behind `make fuzz`).  For every point the outcome is either a converged
Solution that passes the invariants, or a typed error (InputError and its subclasses,
SolveError); anything else, or an invariant that fails, is a silent wrong answer and raises.

The invariants are computed here, not by the solver:
* load balance: the unclipped q integrated by Gauss-Legendre in (x, s) equals W (q is a
  polynomial of degree <= 13 in x and 8 in s on the trapezoid: the 16-point rule is exact);
* mirror: camber -> -camber gives the same theta0 and the opposite omega2;
* start independence: a warm start from another point's answer lands on the same root;
* (on a sample) the reference backend at the same ring resolution.
"""
from __future__ import annotations

import math
import warnings
from collections import Counter

import numpy as np

import tirecasadi as tc
from tirecasadi import iso, layout
from tirecasadi.errors import InputError, PressureMapWarning, SolveError

DEG = math.pi / 180


def load_integral(s) -> float:
    """int int q dA over the trapezoid by 16 x 16 Gauss-Legendre (tirecasadi.iso.quadrature_moments,
    the reference backend's quadrature; the compiled solve does not use it)."""
    return iso.quadrature_moments(lambda x, y: s.pressure(x, y, clip=False), s.patch.c, math.tan(s.patch.beta),
                                  s.patch.width)[0]


def random_point(rng, vmax):
    """Load log-uniform in [300, 9000] N, camber in [-7, 7] deg, speed in [0, 1.1 V_max]: the
    envelope and beyond it."""
    return (float(np.exp(rng.uniform(math.log(300.0), math.log(9000.0)))), float(rng.uniform(-7, 7) * DEG),
            float(rng.uniform(0.0, 1.1 * vmax)))


def _solved(tire, W, al, V, **options):
    """(the solution, None), or (None, its outcome 'ErrorType:argument' / 'SolveError') for a typed
    error; the PressureMapWarning is the map's own report, not an outcome."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", PressureMapWarning)
            return tc.solve(tire, W, al, V, **options), None
    except InputError as e:
        return None, f"{type(e).__name__}:{e.argument}"
    except SolveError:
        return None, "SolveError"


def check_point(tire, W, al, V, *, reference=False) -> str:
    """Solve one point with the paper's scheme (its Newton: warm starts, the backends); return its
    outcome ('converged' or 'ErrorType:argument'); raise AssertionError on a silent wrong answer.
    check_belt_point does the same for the converged belt, the consistent formulation's default."""
    s, outcome = _solved(tire, W, al, V, basis="paper")
    if s is None:
        return outcome
    assert s.converged and s.residual_norm <= 1e-10, (W, al, V, s.residual_norm)
    # the load balance (56) by independent quadrature: the rows' tolerance 1e-10 W, 1e-9 allowed
    assert abs(load_integral(s) - W) <= 1e-9 * W, (W, al, V, load_integral(s))
    # mirror symmetry in camber (tolerance: the solver's, over the rows' conditioning)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PressureMapWarning)
        m = tc.solve(tire, W, -al, V, basis="paper")
        assert abs(m.theta0 - s.theta0) <= 1e-10 * s.theta0, (W, al, V)
        assert abs(m.omega2 + s.omega2) <= 1e-8 * max(abs(s.omega2), 1e-6), (W, al, V, m.omega2, s.omega2)
        # a warm start from the default load's answer at the same camber and speed
        try:
            far = tc.solve(tire, 4000.0, al, V, basis="paper")
        except InputError:
            far = None
        if far is not None:
            w = tc.solve(tire, W, al, V, z0=far.z, basis="paper")
            assert np.allclose(w.z, s.z, rtol=1e-8, atol=1e-10), (W, al, V, np.max(np.abs(w.z - s.z)))
    assert np.all(np.isfinite(s.coefficients)) and math.isfinite(s.buckling_ratio)
    if reference:
        n = 240
        c = tc.solve(tire, W, al, V, ring="full", nodes=n, basis="paper")
        r = tc.solve(tire, W, al, V, backend="reference", ring="full", nodes=n, basis="paper")
        for q in ("theta0", "omega1", "deflection"):
            assert getattr(c, q) == _approx(getattr(r, q), 1e-6), (q, W, al, V)
    return "converged"


def check_belt_point(tire, W, al, V, foundation) -> str:
    """The converged contact belt with the clamped ends (62; the junction's: check_junction_point) at
    one point: its outcome, or AssertionError on a silent wrong answer: the rows' backward error, the load and moment balance by the solve's rule (exact:
    1e-9 W), q >= 0 where tensionless, the mirror in camber (omega2 odd, 1e-8 of its size: the
    rows' conditioning), the same point through solve_many."""
    s, outcome = _solved(tire, W, al, V, basis=tc.belt.DEFAULT_BASIS, foundation=foundation, ends="clamped")
    if s is None:
        return outcome
    assert s.converged and s.residual_norm <= 1e-10, (W, al, V, s.residual_norm)
    m0, m1, _ = s.belt.moments()
    assert abs(m0 - W) <= 1e-9 * W, (W, al, V, m0)
    prm = s.belt_problem()
    x_area = -prm["tan_beta"] * prm["b"] ** 3 / 6
    assert abs(m1 - prm["p"] * x_area + prm["M_ext"]) <= 1e-9 * W * tire.b, (W, al, V)
    q = s.pressure(s.lifted.x[::8, ::8], s.lifted.y[::8, ::8] * (1 - 1e-12))
    assert np.all(np.isfinite(q)) and (foundation == "bilateral" or q.min() >= 0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PressureMapWarning)
        m = tc.solve(tire, W, -al, V, basis=tc.belt.DEFAULT_BASIS, foundation=foundation, ends="clamped")
        b = tc.solve_many(tire, np.array([W]), al, V, basis=tc.belt.DEFAULT_BASIS, foundation=foundation,
                          ends="clamped")
    assert abs(m.omega2 + s.omega2) <= 1e-8 * max(abs(s.omega2), 1e-6), (W, al, V, m.omega2, s.omega2)
    assert b.converged[0] and np.array_equal(b.z[0], s.belt.u), (W, al, V)
    return "converged"


def check_junction_point(tire, W, al, V) -> str:
    """The belt with the junction ends (ends="junction") at one point: its outcome, or AssertionError
    on a silent wrong answer: the rows' backward error; (56), (60) and (57) with the junction by the
    solve's rule and setup (the outer rows' tolerance JUNCTION_TOL = 1e-10 of W, W b, with margin
    1e-9); q >= 0; the end sections on the road's tilt, w = psi (x + sigma b/2); the mirror in camber
    (theta0 even, psi odd, 1e-7: the quasi-Newton's tolerance over the rows' conditioning); the same
    point through solve_many, bit for bit."""
    s, outcome = _solved(tire, W, al, V, ends="junction")
    if s is None:
        return outcome
    assert s.converged and s.residual_norm <= 1e-10, (W, al, V, s.residual_norm)
    nx, ny = s.basis
    nb = 2 * nx * ny
    u = s.belt.u
    s_end, psi = u[nb], u[nb + 1]
    S = s.belt.setup()
    m0, m1, _ = s.belt.moments()
    assert abs(m0 - W) <= 1e-9 * W, (W, al, V, m0)
    assert abs(m1 + S["M_60"] + S["T_psi"] * psi) <= 1e-9 * W * tire.b, (W, al, V, m1)
    assert abs(S["up57"] - W) <= 1e-9 * W, (W, al, V, S["up57"])
    Y = tire.a * s.theta0
    x = np.linspace(-tire.b / 2, tire.b / 2, 9)
    for y in (Y, -Y):
        q_lin, wbar = s.belt.values(x, np.full_like(x, y))
        lift = psi * (x + S["sigma"] * tire.b / 2)
        assert np.allclose(wbar, lift, atol=1e-9 + 1e-9 * np.abs(lift).max()), (W, al, V)
    q = s.pressure(s.lifted.x[::8, ::8], s.lifted.y[::8, ::8])
    assert np.all(np.isfinite(q)) and q.min() >= 0.0
    m = tc.solve(tire, W, -al, V, ends="junction")
    b = tc.solve_many(tire, np.array([W]), al, V, ends="junction")
    assert abs(m.theta0 - s.theta0) <= 1e-7 * s.theta0, (W, al, V)
    assert abs(m.belt.u[nb + 1] + psi) <= 1e-7 * max(abs(psi), 1e-6), (W, al, V, psi)
    assert b.converged[0] and np.array_equal(b.z[0], u), (W, al, V)
    return "converged"


def _approx(v, rel):
    import pytest
    return pytest.approx(v, rel=rel)


def random_tire(rng, base):
    """The default tire with five parameters scaled log-uniformly by [0.5, 2]: a valid tire, or a
    TireFileError (then the outcome names the key)."""
    keys = rng.choice(list(layout.TIRE_NAMES), size=5, replace=False)
    changes = {str(k): getattr(base, str(k)) * float(np.exp(rng.uniform(math.log(0.5), math.log(2.0))))
               for k in keys}
    changes.pop("kappa_r", None)
    return base.replace(**changes), changes


BAD_VALUES = [None, "4000", "4 kN", float("nan"), float("inf"), -1.0, 0.0, [4000.0], {}, True, 1e300, 4000 + 0j]


def check_bad_arguments(tire) -> Counter:
    """Every argument of tc.solve with junk: a typed InputError naming an argument, nothing else."""
    out = Counter()
    base = {"load": 4000.0, "camber": 0.01, "speed": 5.0}
    for name in ("load", "camber", "speed"):
        for bad in BAD_VALUES:
            kw = dict(base, **{name: bad})
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", PressureMapWarning)
                    tc.solve(tire, kw["load"], kw["camber"], kw["speed"])
                out["accepted"] += 1
                assert name in ("camber", "speed") and bad == 0.0 and not isinstance(bad, bool), (name, bad)
            except InputError as e:
                assert e.argument in ("load", "camber", "speed"), (name, bad, e.argument)
                out[f"InputError:{e.argument}"] += 1
    for kw in ({"formulation": "Consistent"}, {"backend": "gpu"}, {"ring": "half"}, {"nodes": 7},
               {"nodes": 3.5}, {"torque_ends": 3}, {"end_condition": "free"}, {"z0": [0.0] * 3},
               {"z0": np.full(9, np.nan)}, {"extrapolate": "yes"}):
        try:
            tc.solve(tire, 4000.0, **kw)
            raise AssertionError(f"accepted {kw}")
        except InputError as e:
            assert e.argument == next(iter(kw)), (kw, e.argument)
            out[f"InputError:{e.argument}"] += 1
    return out


def run(n_points: int, n_tires: int, points_per_tire: int, n_reference: int, seed: int = 2026) -> dict:
    """The whole fuzz run: counts of outcomes (raises on the first silent wrong answer)."""
    rng = np.random.default_rng(seed)
    base = tc.load_tire()
    vmax = tc.speed_max(base)
    counts = Counter()
    for i in range(n_points):
        counts[check_point(base, *random_point(rng, vmax), reference=i < n_reference)] += 1
    tires = Counter()
    for _ in range(n_tires):
        try:
            t, changes = random_tire(rng, base)
            tc.solve(t, 4000.0)
        except InputError as e:
            tires[f"{type(e).__name__}:{e.argument}"] += 1
            continue
        except SolveError:
            tires["SolveError"] += 1
            continue
        tires["usable"] += 1
        vm = tc.speed_max(t)
        for _ in range(points_per_tire):
            counts[check_point(t, *random_point(rng, vm))] += 1
    bad = check_bad_arguments(base)
    return {"points": dict(counts), "tires": dict(tires), "bad_arguments": dict(bad)}
