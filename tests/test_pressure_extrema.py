"""The map's extremes from the solution itself (tc_pressure_extrema; docs/model.md, "Pressure map"):
the peak pressure, the smallest q and the lifted area against an independent reference.

The reference does not use the C routine's columns, roots or quadrature: it takes the model's q
(Solution.pressure, unclipped: the pressure Function in process) at five s on each of many columns,
fits the quartic through them (q is a quartic in s = y / ybar(x) along a column: the generator
checks it, and the fit's residual at a sixth s is asserted here), finds its extremes and its
negative part from numpy's polynomial roots, and integrates the lifted length over x by a composite
rule on N_REF columns, refined once (N_REF / 2) to bound its own error.
"""
import math
import warnings

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed

TIRE = tc.load_tire()
N_REF = 8001          # reference columns (Chebyshev-Lobatto in xi: dense near the belt's edges)
S5 = np.array([-1.0, -0.5, 0.0, 0.5, 1.0])
# operating points of the paper's scheme: no lifting (the peak at an edge or inside), lifting at
# the lean side's edge (the map's q < 0 over part of the patch)
POINTS = [(3000.0, 1.0, 30.0), (4000.0, 2.0, 10.0), (6000.0, 0.0, 0.0), (1000.0, 0.5, 60.0),
          (2450.0, 4.0, 10.0), (2300.0, 3.0, 0.0), (2450.0, -4.0, 10.0), (3000.0, 5.0, 40.0)]


def _solve(W, deg, kmh):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tc.PressureMapWarning)     # the lifted maps' (what is tested)
        return tc.solve(TIRE, W, math.radians(deg), kmh / 3.6, basis="paper")


def reference(sol, n=N_REF):
    """(max q, min q, lifted area) of the solution by the quartic along n columns (module docstring)."""
    b = sol.tire.b
    xi = np.cos(np.pi * np.arange(n)[::-1] / (n - 1))            # Chebyshev-Lobatto, ascending, +-1 in
    x = b / 2 * xi
    yb = sol.patch.ybar(x)
    S = np.concatenate([S5, [0.77]])
    # (pulled in by 1e-12 at the patch's boundary, which pressure() counts as outside by a rounding:
    # the extremes move by ~1e-12 of their scale)
    Q = sol.pressure(x[:, None] * (1 - 1e-12) + 0 * S, yb[:, None] * S[None, :] * (1 - 1e-12), clip=False)
    V = np.vander(S5, 5)                                         # q(s) = c4 s^4 + ... + c0
    C = np.linalg.solve(V, Q[:, :5].T).T                         # (n, 5)
    fit = np.polyval(C.T, S[5])
    assert np.max(np.abs(fit - Q[:, 5])) <= 1e-9 * np.max(np.abs(Q))   # q is the quartic (round-off)
    qmax, qmin, neg = np.empty(n), np.empty(n), np.empty(n)
    for i, c in enumerate(C):
        crit = np.roots(np.polyder(c))
        cand = np.concatenate([[-1.0, 1.0], crit.real[(np.abs(crit.imag) < 1e-12) & (np.abs(crit.real) < 1)]])
        v = np.polyval(c, cand)
        qmax[i], qmin[i] = v.max(), v.min()
        r = np.roots(c)
        r = np.sort(np.concatenate([[-1.0, 1.0], r.real[(np.abs(r.imag) < 1e-12) & (np.abs(r.real) < 1)]]))
        mid = 0.5 * (r[1:] + r[:-1])
        neg[i] = np.sum(np.diff(r)[np.polyval(c, mid) < 0])
    L = yb * neg
    area = b / 2 * np.sum(0.5 * (L[1:] + L[:-1]) * np.diff(xi))  # trapezoid on the Lobatto columns
    return qmax.max(), qmin.min(), area


@pytest.mark.parametrize("W, deg, kmh", POINTS)
def test_extrema_match_the_reference(W, deg, kmh):
    sol = _solve(W, deg, kmh)
    prep = condensed.prepared(TIRE, sol.formulation)
    st, out = compiled.pressure_extrema(prep, (W, math.radians(deg), kmh / 3.6), sol.z)
    assert st == compiled.CONVERGED
    peak, low, area = out
    rmax, rmin, rarea = reference(sol)
    _, _, rarea2 = reference(sol, N_REF // 2 + 1)
    scale = max(abs(rmax), abs(rmin))
    # the extremes: exact along each column, Brent across it to XI_TOL = 1e-7 (value error ~ q_xixi
    # 1e-14); the reference's columns sit at most pi/(N_REF - 1) ~ 4e-4 apart in angle, so it may
    # miss an interior extreme by ~ q_xixi h^2 ~ 1e-7 of the scale: the routine's must be at least
    # as extreme, and within that of the reference
    assert peak >= max(rmax, 0.0) - 1e-12 * scale and peak <= max(rmax, 0.0) + 2e-7 * scale
    assert low <= rmin + 1e-12 * scale and low >= rmin - 2e-7 * scale
    # the lifted area: the reference's own error from its refinement (the trapezoid at the lifted
    # part's square-root ends: O(h^1.5)), the routine's (Gauss-Legendre in an angle that smooths the
    # square root, 32 nodes) measured below 1e-4 of the area over these points (docs/model.md)
    ref_err = abs(rarea - rarea2)
    if rarea == 0.0:
        assert area == 0.0
    else:
        assert abs(area - rarea) <= 1e-4 * rarea + 3 * ref_err
    # Solution reports the same (Solution.peak_pressure, .min_pressure, .lifted.area)
    assert (sol.peak_pressure, sol.min_pressure, sol.lifted.area) == (peak, low, area)


def test_the_points_cover_lifting_and_not():
    """The points above include maps with and without a lifted part (else the area check is vacuous)."""
    lifted = [_solve(*p).lifted.area > 0 for p in POINTS]
    assert any(lifted) and not all(lifted)


def test_mirror_camber_mirrors_the_extremes():
    """Camber -alpha mirrors the map in x (docs/model.md, symmetries): the same extremes and area."""
    a, b = _solve(2450.0, 4.0, 10.0), _solve(2450.0, -4.0, 10.0)
    assert b.peak_pressure == pytest.approx(a.peak_pressure, rel=1e-9)
    assert b.min_pressure == pytest.approx(a.min_pressure, rel=1e-9)
    # the lifted area: its pieces' ends are found by bisections that run the other way in the mirror
    # map (to XI_SPLIT = 1e-6), so the two differ by the rule's error there (measured 5e-6)
    assert b.lifted.area == pytest.approx(a.lifted.area, rel=2e-5)


def test_bad_input_leaves_the_outputs():
    sol = _solve(3000.0, 1.0, 30.0)
    prep = condensed.prepared(TIRE, sol.formulation)
    z = sol.z.copy()
    z[0] = np.nan
    st, out = compiled.pressure_extrema(prep, (3000.0, 0.01, 8.0), z)
    assert st == compiled.BAD_INPUT and np.all(np.isnan(out))


def _bound(sol):
    from tirecasadi import functions
    return [float(v) for v in np.asarray(functions.get("pressure_lower_bound")(sol.z, sol.params)).ravel()]


def _points():
    rng = np.random.default_rng(7)
    pts = list(POINTS)
    for _ in range(24):
        pts.append((float(rng.uniform(1500, 6500)), float(rng.uniform(-5, 5)), float(rng.uniform(0, 120))))
    return pts


def test_the_pressure_lower_bound_is_below_the_smallest_q():
    """pressure_lower_bound (Bernstein bounds of q's column form, derive/functions.py) is a lower
    bound of q over the patch: never above the exact minimum (tc_pressure_extrema, itself held to the
    reference above), and tight where q's minimum sits on the patch's ends (within 20 % of the map's
    scale everywhere here: it is there to certify q > 0 cheaply, not to measure it)."""
    tight = 0
    for W, deg, kmh in _points():
        try:
            sol = _solve(W, deg, kmh)
        except tc.InputError:
            continue
        lb, scale = _bound(sol)
        # round-off of the bound's ~100 operations on values of its scale: 1e-12 of it
        assert lb <= sol.min_pressure + 1e-12 * scale, (W, deg, kmh, lb, sol.min_pressure)
        assert sol.min_pressure - lb <= 0.2 * scale
        tight += sol.min_pressure - lb <= 0.05 * scale
    assert tight >= 10


def test_the_point_s_clipped_fraction_is_the_rule_s():
    """tc_solve_point takes the clipped load fraction as W_q / W where the bound certifies q > 0, else
    the 24 x 24 rule (tc_clipped_load_fraction): either way the rule's value (exact for q >= 0, a
    polynomial of degree 10 x 4 in (xi, s), to round-off)."""
    certified = 0
    for W, deg, kmh in _points():
        try:
            sol = _solve(W, deg, kmh)
        except tc.InputError:
            continue
        prep = condensed.prepared(TIRE, sol.formulation)
        st, rule = compiled.clipped_load_fraction(prep, (W, math.radians(deg), kmh / 3.6), sol.z)
        assert st == compiled.CONVERGED
        assert sol.clipped_load_fraction == pytest.approx(rule, rel=1e-12, abs=1e-14)
        certified += _bound(sol)[0] > 0
    assert certified >= 10
