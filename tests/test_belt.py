"""The converged contact belt: the weak form on the enrichable basis (tirecasadi/belt.py,
csrc/tc_belt.c, derive/belt.py; docs/model.md, "The contact belt's weak form").

Checks against things the C did not produce: the chain rule against SymPy's own derivatives,
the paper's trial space (6, 1) against a closed-form Ritz system written here from the weak
form, the load and moment balance by an independent quadrature, the symmetries, the
convergence over the basis, the tensionless foundation's complementarity.
"""
from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import sympy as sp
from scipy import integrate

import tirecasadi as tc
from tirecasadi import compiled, condensed, layout

TIRE = tc.load_tire()
V10, V60 = 10 / 3.6, 60 / 3.6


def solve(*args, **kw):
    """tc.solve on the clamped ends (62)."""
    return tc.solve(*args, ends="clamped", **kw)


def _grid_points(sol, n=41):
    """Points inside the patch (x, y) on an n x n grid in (xi, s), edges in (1e-9 inside)."""
    xi = np.linspace(-1, 1, n)
    s = np.linspace(-1, 1, n) * (1 - 1e-9)
    X = np.repeat(xi[:, None] * sol.patch.width / 2, n, 1)
    Y = sol.patch.ybar(X) * s[None, :]
    return X, Y


def _gauss_moments(sol, n=64):
    """int int q dA, int int x q dA, int int y q dA of the model's q by an n x n Gauss rule in (xi, s)
    (independent of the solve's own rule): the linear law where bilateral, the clipped (reported)
    q where tensionless."""
    g, w = np.polynomial.legendre.leggauss(n)
    b = sol.patch.width
    X = np.repeat(g[:, None] * b / 2, n, 1)
    yb = sol.patch.ybar(X)
    Y = yb * g[None, :]
    q = sol.pressure(X, Y, clip=sol.foundation == "tensionless")
    dA = (b / 2) * yb * w[:, None] * w[None, :]
    return np.sum(q * dA), np.sum(X * q * dA), np.sum(Y * q * dA)


# ---------------------------------------------------------------- the chain rule (derive/belt.py)
def test_chain_matrix_against_sympy_derivatives():
    """The chain matrix M times the products P^(a) R^(b) gives the derivatives of
    phi = (ybar/c)^4 P_i(2x/b) (1 - s^2)^2 L_j(s), s = y/ybar(x), that SymPy takes directly."""
    from derive import belt
    x, y = sp.symbols("x y", real=True)
    b, c, t = sp.Rational(3, 25), sp.Rational(6, 100), sp.Rational(2, 10)
    yb = c - t * x
    M = belt.chain_matrix()
    for i, j in ((0, 0), (3, 2), (5, 1), (7, 4)):
        Pi, Lj = sp.legendre(i, 2 * x / b), sp.legendre(j, y / yb)
        phi = (yb / c) ** 4 * Pi * (1 - (y / yb) ** 2) ** 2 * Lj
        direct = [phi, sp.diff(phi, x), sp.diff(phi, y), sp.diff(phi, x, 2), sp.diff(phi, y, 2), sp.diff(phi, x, y)]
        xi_, s_ = sp.Symbol("xi_"), sp.Symbol("s_")
        Pv = [sp.legendre(i, xi_), sp.diff(sp.legendre(i, xi_), xi_), sp.diff(sp.legendre(i, xi_), xi_, 2)]
        Rf = (1 - s_**2) ** 2 * sp.legendre(j, s_)
        Rv = [Rf, sp.diff(Rf, s_), sp.diff(Rf, s_, 2)]
        for xv, sv in ((sp.Rational(-7, 10), sp.Rational(1, 3)), (sp.Rational(2, 5), sp.Rational(-9, 10))):
            X = b * xv / 2
            Y = (c - t * X) * sv
            sub = {belt.xi: xv, belt.s: sv, belt.b: b, belt.c: c, belt.t: t}
            prods = [Pv[a].subs(xi_, xv) * Rv[bb].subs(s_, sv) for (a, bb) in belt.PRODUCTS]
            for r in range(6):
                via_M = sum(M[r, k].subs(sub) * prods[k] for k in range(9))
                exact = direct[r].subs({x: X, y: Y})
                assert sp.simplify(via_M - exact) == 0, (i, j, r)


# ---------------------------------------------------------------- (6, 1): a closed-form Ritz system
def _closed_form_ritz(prm):
    """The weak form on the paper's trial space phi_k = x^k (ybar^2 - y^2)^2, k < 6, written here
    from docs/model.md ("The contact belt's weak form") and integrated in closed form over the
    trapezoid: every integrand is a polynomial in (x, y) (SymPy Poly), integrated term by term,
    int_-ybar^ybar y^n dy = 2 ybar^(n+1)/(n+1) (n even), then int x^m ybar(x)^k dx exactly by the
    binomial expansion of ybar = c - t x; the shear membrane force's y^3/ybar^2 (44) lowers the
    power of ybar by two after the y integral.  The edge springs' work by adaptive quadrature
    (scipy.integrate.quad).  Returns the bilateral solution's q(x, y) and the unknowns."""
    x, y = sp.symbols("x y", real=True)
    b, c, t = (float(prm[k]) for k in ("b", "c", "tan_beta"))

    def x_integral(m, k):
        """int_-b/2^b/2 x^m (c - t x)^k dx, exactly (binomial sum)."""
        h = b / 2
        return sum(math.comb(k, j) * c ** (k - j) * (-t) ** j * (h ** (m + j + 1) - (-h) ** (m + j + 1)) / (m + j + 1)
                   for j in range(k + 1))

    def I(g, ybar_power=0):
        """int int g ybar^ybar_power dA for a polynomial g in (x, y)."""
        P = sp.Poly(sp.expand(g), x, y, domain="RR")
        tot = 0.0
        for (m, n), a in P.terms():
            if n % 2 == 0:
                tot += float(a) * 2 / (n + 1) * x_integral(m, n + 1 + ybar_power)
        return tot

    yb = c - t * x
    phis = [x**k * (yb**2 - y**2) ** 2 for k in range(6)]
    f = {k: float(prm[k]) for k in ("D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "K_m", "p")}
    rV2, CmV, Km = prm["rho"] * prm["V"] ** 2, prm["C_m"] * prm["V"], f["K_m"]

    def d(g, *v):
        return sp.diff(g, *v)

    def bilinear(w, v):
        """The weak form's terms of trial w and test v; N_xy = -GA_H (y - y^3/(3 ybar^2)) (44)."""
        wxvy = d(w, x) * d(v, y) + d(w, y) * d(v, x)
        terms = [(f["D_xx"], d(w, x, 2) * d(v, x, 2)), (f["D_xy"], d(w, x, 2) * d(v, y, 2) + d(w, y, 2) * d(v, x, 2)),
                 (f["D_yy"], d(w, y, 2) * d(v, y, 2)), (4 * f["D_ss"], d(w, x, y) * d(v, x, y)),
                 (f["N_x"], d(w, x) * d(v, x)), (-f["GA_H"], y * wxvy),
                 (f["N_y0"] - rV2, d(w, y) * d(v, y)), (f["N_B"], x * d(w, y) * d(v, y)),
                 (Km, w * v), (-CmV, d(w, y) * v)]
        return sum(k * I(e) for k, e in terms) + f["GA_H"] / 3 * I(y**3 * wxvy, ybar_power=-2)

    n = 8
    A = np.zeros((n, n))
    r = np.zeros(n)
    for i, v in enumerate(phis):
        for j, w in enumerate(phis):
            A[i, j] = bilinear(w, v)
        A[i, 6] = -Km * I(v)
        A[i, 7] = -Km * I(x * v)
        r[i] = f["p"] * I(v)
    # (56): int q = W;  (60): int x q - p int x + M_ext = 0,  q = K_m (omega1 + omega2 x - w) + C_m V w_y
    for j, w in enumerate(phis):
        A[6, j] = -Km * I(w) + CmV * I(d(w, y))
        A[7, j] = -Km * I(x * w) + CmV * I(x * d(w, y))
    A[6, 6], A[6, 7], A[7, 6], A[7, 7] = Km * I(1), Km * I(x), Km * I(x), Km * I(x**2)
    r[6], r[7] = -prm["W"], prm["M_ext"] - f["p"] * I(x)
    # the edge springs: + int g_i(y) v(x_i, y) dy,  g = 0.5 cos(alpha) K_r(xi) xi
    for xe in (-b / 2, b / 2):
        ybi = c - t * xe

        def g(yy):
            xi_ = (ybi**2 - yy**2) / (2 * prm["a"]) + prm["zeta"]
            return 0.5 * prm["cos_alpha"] * prm["K_r0"] * (1 - prm["kappa_r"] * math.tanh(xi_ / prm["xi_s"])) * xi_

        for k in range(6):
            val, _ = integrate.quad(lambda yy: g(yy) * xe**k * (ybi**2 - yy**2) ** 2, -ybi, ybi, epsabs=0,
                                    epsrel=1e-13)
            r[k] += val
    u = np.linalg.solve(A, -r)
    wq = sum(u[k] * phis[k] for k in range(6))
    fw, fy = sp.lambdify((x, y), wq), sp.lambdify((x, y), sp.diff(wq, y))

    def q(X, Y):
        return prm["K_m"] * (u[6] + u[7] * X - fw(X, Y)) + prm["C_m"] * prm["V"] * fy(X, Y)

    return q, u


@pytest.mark.parametrize("camber, speed", [(0.0, 0.0), (math.radians(2), V10), (math.radians(2), V60)])
def test_paper_trial_space_matches_closed_form_ritz(camber, speed):
    """At basis (6, 1) the C's Gauss-Legendre assembly and a closed-form Ritz system on the same
    trial space give the same solution.  The tire has C_m = 0 here: on an even-only trial space
    the damping term integrates to zero anyway, and the C would otherwise add the odd modes.
    Differences: the rule is exact (polynomial integrands), the edge springs' 20-point rule
    against adaptive quadrature (~1e-12 of the load), and the solve's round-off (condition
    ~1e8 times 1e-16): 1e-7 of p is ~1000x above that."""
    tire = TIRE.replace(C_m=0.0)
    sol = solve(tire, 4000.0, camber, speed, basis=(6, 1), foundation="bilateral")
    q, _ = _closed_form_ritz(sol.belt_problem())
    X, Y = _grid_points(sol, 15)
    assert np.max(np.abs(sol.pressure(X, Y, clip=False) - q(X, Y))) < 1e-7 * TIRE.p


def test_odd_modes_vanish_without_damping():
    """With C_m V = 0 the odd y-modes are not coupled to the even ones and carry no load: solved
    anyway (TC_BELT_ODD) they come out zero to round-off, which is why the C skips them."""
    prep = condensed.prepared(TIRE, "consistent")
    op = np.array([4000.0, math.radians(2), 0.0])
    st, u, stats, _ = compiled.solve_belt(prep, op, (8, 3), 0 | 4)
    assert st == compiled.CONVERGED
    nx, ny = 8, 3
    even, odd = u[: nx * ny], u[nx * ny: 2 * nx * ny]
    assert np.max(np.abs(odd)) < 1e-12 * np.max(np.abs(even))
    st2, u2, _, _ = compiled.solve_belt(prep, op, (8, 3), 0)
    assert np.allclose(u2[: nx * ny], even, rtol=0, atol=1e-12 * np.max(np.abs(even)))
    # with the damping term they do not vanish: the map is asymmetric fore and aft
    sol = solve(TIRE, 4000.0, 0.0, V60, basis=(8, 3), foundation="bilateral")
    assert np.max(np.abs(sol.coefficients[1])) > 1e-3 * np.max(np.abs(sol.coefficients[0]))


# ---------------------------------------------------------------- balance and symmetry
@pytest.mark.parametrize("foundation", ["bilateral", "tensionless"])
@pytest.mark.parametrize("camber, speed", [(0.0, V10), (math.radians(2), V10), (math.radians(4), V60)])
def test_load_and_moment_balance_by_independent_quadrature(foundation, camber, speed):
    """int int q dA = W and the moment row (60) by a 64 x 64 Gauss rule of the reported map.
    Bilateral: q is a polynomial in (xi, s) of lower degree than the rule is exact for: 1e-9 W.
    Tensionless: the reported q has a kink along the contact line, which the solve resolves (tc_belt.c,
    "the clipped foundation on the rule's lines": by a 256 x 256 rule its rows miss the map's integrals
    by 1.4e-7 W at 4 deg) and this 64 x 64 rule does not: 1e-4 W (measured 2.9e-6 W at 4 deg, nothing
    lifts at 2 deg; with the contact set at the solve's rule points, as before, 2.3e-4 W whatever the
    independent rule, and the tolerance was 2e-3)."""
    sol = solve(TIRE, 4000.0, camber, speed, basis=(10, 3), foundation=foundation)
    W_q, M_q, _ = _gauss_moments(sol)
    prm = sol.belt_problem()
    tol = 1e-9 if foundation == "bilateral" or not sol.lifted else 1e-4
    assert abs(W_q - 4000.0) < tol * 4000.0
    x_area = -prm["tan_beta"] * prm["b"] ** 3 / 6
    assert abs(M_q - prm["p"] * x_area + prm["M_ext"]) < tol * 4000.0 * sol.patch.width
    # the ISO view takes its moments from the same map
    assert abs(sol.iso.Fz - 4000.0) < tol * 4000.0


def test_symmetric_at_zero_camber():
    """At 0 deg the patch, the loads and the operator are symmetric in x; at V = 0 also in y."""
    sol = solve(TIRE, 4000.0, 0.0, 0.0, basis=(10, 3))
    X, Y = _grid_points(sol, 21)
    q = sol.pressure(X, Y)
    assert np.max(np.abs(q - sol.pressure(-X, Y))) < 1e-9 * TIRE.p
    assert np.max(np.abs(q - sol.pressure(X, -Y))) < 1e-9 * TIRE.p
    # rolling with damping: symmetric in x still, not in y
    sol = solve(TIRE, 4000.0, 0.0, V60, basis=(10, 3))
    q = sol.pressure(X, Y)
    assert np.max(np.abs(q - sol.pressure(-X, Y))) < 1e-9 * TIRE.p
    assert np.max(np.abs(q - sol.pressure(X, -Y))) > 1e-3 * TIRE.p


@pytest.mark.parametrize("foundation", ["bilateral", "tensionless"])
def test_mirror_in_camber(foundation):
    """camber -> -camber mirrors the model in x: q(x, y; alpha) = q(-x, y; -alpha)."""
    a = solve(TIRE, 4000.0, math.radians(2), V10, basis=(10, 3), foundation=foundation)
    b = solve(TIRE, 4000.0, -math.radians(2), V10, basis=(10, 3), foundation=foundation)
    X, Y = _grid_points(a, 21)
    assert np.max(np.abs(a.pressure(X, Y) - b.pressure(-X, Y))) < 1e-8 * TIRE.p
    assert a.lifted.area == pytest.approx(b.lifted.area, rel=1e-9, abs=1e-12)


# ---------------------------------------------------------------- the tensionless foundation
def test_tensionless_is_the_bilateral_solution_where_nothing_lifts():
    """Where the bilateral q > 0 at every rule point, both foundations give the same solution."""
    bil = solve(TIRE, 4000.0, 0.0, 0.0, basis=(10, 3), foundation="bilateral")
    ten = solve(TIRE, 4000.0, 0.0, 0.0, basis=(10, 3), foundation="tensionless")
    assert bil.lifted.area == 0
    assert np.array_equal(bil.coefficients, ten.coefficients)


def test_tensionless_pressure_is_nonnegative_and_carries_the_load():
    """At 4 deg and 6 kN the bilateral map goes negative near the short side's ends; the
    tensionless one is >= 0, carries W (reported as clipped_load_fraction = 1), and where it is
    zero the linear law is <= 0 (the belt has left the road)."""
    op = (6000.0, math.radians(4), V10)
    bil = solve(TIRE, *op, basis=(10, 3), foundation="bilateral")
    ten = solve(TIRE, *op, basis=(10, 3), foundation="tensionless")
    assert bil.lifted.area > 0 and bil.clipped_load_fraction > 1.0
    X, Y = _grid_points(ten, 61)
    q = ten.pressure(X, Y)
    assert q.min() >= 0.0
    assert abs(ten.clipped_load_fraction - 1.0) < 1e-12     # (56) by the solve's rule: round-off
    law = ten.pressure(X, Y, clip=False)
    assert np.all(law[q == 0] <= 0) and np.all(law[q > 0] > 0)
    W_q, _, _ = _gauss_moments(ten)
    assert abs(W_q - 6000.0) < 1e-4 * 6000.0       # the 64-point rule's kink (see the balance test): 1.2e-6


def _line_integral(f, ngrid=801):
    """int_{-1}^{1} max(f(s), 0) ds, int s max(f, 0) ds of a smooth f (vectorised) and its roots' count:
    the sign changes bracketed on ngrid points and refined by brentq, 40-point Gauss-Legendre on each
    contact interval (independent of the C's roots and rules)."""
    from scipy.optimize import brentq
    s = np.linspace(-1.0, 1.0, ngrid)
    v = f(s)
    cuts = [-1.0] + [brentq(lambda t: float(f(np.array([t]))[0]), s[i], s[i + 1], xtol=1e-15, rtol=1e-15)
                     for i in np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]] + [1.0]
    g, w = np.polynomial.legendre.leggauss(40)
    i0 = i1 = 0.0
    for a, b in zip(cuts, cuts[1:]):
        t = 0.5 * (a + b) + 0.5 * (b - a) * g
        fv = f(t)
        if f(np.array([0.5 * (a + b)]))[0] > 0.0:
            i0 += 0.5 * (b - a) * np.sum(w * fv)
            i1 += 0.5 * (b - a) * np.sum(w * t * fv)
    return i0, i1, len(cuts) - 2


@pytest.mark.parametrize("ends, load, camber", [("clamped", 6000.0, 4.0), ("junction", 4000.0, 2.0)])
def test_clipped_rows_resolve_the_contact_line(ends, load, camber):
    """The tensionless foundation's rows integrate max(q, 0) with its contact line resolved (tc_belt.c,
    "the clipped foundation on the rule's lines").  The premises, checked on the law itself (tc_belt_grid
    at random points against the interpolants of its values at the rule's points): along a line of the
    rule q(s) is a polynomial of degree < ms = 2 n_y + 5, across at a point of the rule along s q(xi)
    one of degree < mx = n_x + 4 (1e-12 of max |q|).  Then tc_belt_moments of the clipped map (what (56),
    (60) hold for; clipped_load_fraction) against an independent integration: 20 panels x 8 Gauss points
    across, on each line the contact line's roots by brentq on an 801-point sample and 40-point Gauss on
    each contact interval: 1e-6 W and W b (measured 1.9e-7 W clamped, 7e-9 W junction: the remaining
    error across, and the reference's own; with the contact set at the rule's points, as before, 5.8e-5 W
    clamped, 2.8e-4 W junction).  And the solve's rows hold for it: the clipped map carries W to 1e-12."""
    nx, ny = 8, 4
    sol = tc.solve(TIRE, load, math.radians(camber), V10, basis=(nx, ny), ends=ends)
    mx, ms = nx + 4, 2 * ny + 5        # the rule of (nx, ny): generated/tirecasadi_belt_rules.h
    xr, _ = np.polynomial.legendre.leggauss(mx)
    sr, _ = np.polynomial.legendre.leggauss(ms)
    rng = np.random.default_rng(1)
    q_rule, _ = sol.belt.grid(xr, sr)
    qs = np.max(np.abs(q_rule))
    xt, st = np.sort(rng.uniform(-1, 1, 30)), np.sort(rng.uniform(-1, 1, 30))
    along = np.array([np.polynomial.legendre.legval(st, np.polynomial.legendre.legfit(sr, row, ms - 1))
                      for row in q_rule])
    across = np.array([np.polynomial.legendre.legval(xt, np.polynomial.legendre.legfit(xr, col, mx - 1))
                       for col in q_rule.T])
    assert np.max(np.abs(along - sol.belt.grid(xr, st)[0])) < 1e-12 * qs
    assert np.max(np.abs(across.T - sol.belt.grid(xt, sr)[0])) < 1e-12 * qs
    b = sol.patch.width
    g, wg = np.polynomial.legendre.leggauss(8)
    edges = np.linspace(-1.0, 1.0, 21)
    m0 = m1 = m2 = 0.0
    cut = 0
    for lo, hi in zip(edges, edges[1:]):
        for gk, wk in zip(g, wg):
            xi, wx = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gk, 0.5 * (hi - lo) * wk
            i0, i1, roots = _line_integral(lambda s: sol.belt.grid(np.array([xi]), np.asarray(s, float))[0][0])
            cut += roots > 0
            x = xi * b / 2
            yb = float(sol.patch.ybar(np.array([x]))[0])
            jac = (b / 2) * yb
            m0, m1, m2 = m0 + wx * jac * i0, m1 + wx * jac * x * i0, m2 + wx * jac * yb * i1
    assert cut > 10         # not vacuous: lines cut by the contact line (measured 18 of 160 clamped, 160 junction)
    mom = sol.belt.moments(clip=True)
    assert abs(mom[0] - m0) < 1e-6 * load
    assert abs(mom[1] - m1) < 1e-6 * load * b
    assert abs(mom[2] - m2) < 1e-6 * load * b
    assert abs(sol.clipped_load_fraction - 1.0) < 1e-12


def test_cycling_contact_set_is_a_solve_error(monkeypatch):
    """A contact set that comes back to an earlier one is refused with a SolveError saying so."""
    real = compiled.solve_belt

    def cycling(prep, op, basis, foundation, tol=1e-10):
        st, u, stats, rep = real(prep, op, basis, foundation, tol)
        stats.active_cycle = 1
        return compiled.NOT_CONVERGED, u, stats, rep

    monkeypatch.setattr(compiled, "solve_belt", cycling)
    with pytest.raises(tc.SolveError, match="cycles"):
        solve(TIRE, 4000.0, math.radians(2), V10, basis=(8, 2))


# ---------------------------------------------------------------- the basis
LADDER = [(4, 1), (6, 2), (8, 3), (10, 4), (12, 5), (14, 6), (16, 7), (16, 8)]
# the study's operating points (docs/results.md, "Convergence of the contact belt"), 4 kN
STUDY = [(math.radians(a), v / 3.6) for a in (0, 1, 2, 4) for v in (0, 10, 60)]


def _map(sol, n=31):
    X, Y = _grid_points(sol, n)
    return sol.pressure(X, Y, clip=False)


@pytest.mark.parametrize("camber, speed", [(0.0, V10), (math.radians(2), V10), (math.radians(2), V60),
                                           (math.radians(4), V10)])
def test_map_converges_with_the_basis(camber, speed):
    """Along the ladder (n_x, n_y) = (2k + 2, k) the bilateral map's change from one basis to the
    next falls from (10, 4) on (pre-asymptotic before: at 4 deg the step to (12, 5) is larger than
    the one before), is below 1 % of p from (14, 6) on and below 0.5 % at (16, 7) ->
    (16, 8).  Measured: the modes along y converge geometrically, about x3 per step at 2 deg and
    x2 at 4 deg (the steep rise to the clamped contact ends (62) of the long side), those across
    faster; the largest change sits at the free edges x = +-b/2."""
    maps = [_map(solve(TIRE, 4000.0, camber, speed, basis=bs, foundation="bilateral")) for bs in LADDER]
    steps = [np.max(np.abs(b - a)) / TIRE.p for a, b in zip(maps, maps[1:])]
    tail = steps[LADDER.index((10, 4)):]
    assert all(b < a for a, b in zip(tail, tail[1:])), steps
    assert max(steps[LADDER.index((14, 6)):]) < 0.01, steps
    assert steps[-1] < 0.005, steps


def test_default_basis_is_the_smallest_within_one_percent():
    """The choice of belt.DEFAULT_BASIS (docs/results.md): a basis whose bilateral map is within 1 %
    of p of the next richer one, (n_x + 2, n_y + 1), at every point of the study (0-4 deg, 0-60
    km/h, 4 kN), on the clamped ends (62), whose steep rise to the contact ends is the hardest case
    for the y-modes; on the junction ends (no such rise) the default is within 1 % too.  (11, 6)
    was the smallest such basis with the clamped ends' calibration (D_x = 1.338 N m^2); with the
    junction's stiffer belt the rule gives (9, 4) clamped and (6, 4) on the junction (measured):
    the default is kept at (11, 6), richer than the rule needs, until the tensionless rows' cut cells
    are integrated and the FE cross-check runs on a smaller basis (docs/results.md)."""
    cache = {}

    def qmap(bs, camber, speed, ends="clamped"):
        if (bs, camber, speed, ends) not in cache:
            cache[bs, camber, speed, ends] = _map(tc.solve(TIRE, 4000.0, camber, speed, basis=bs, foundation="bilateral",
                                                           ends=ends))
        return cache[bs, camber, speed, ends]

    nx0, ny0 = tc.belt.DEFAULT_BASIS
    found = []
    for nx in range(1, 15):
        for ny in range(1, tc.belt.NY_MAX):
            if nx * ny > nx0 * ny0:
                continue
            d = max(np.max(np.abs(qmap((nx + 2, ny + 1), c, v) - qmap((nx, ny), c, v))) / TIRE.p for c, v in STUDY)
            if d < 0.01:
                found.append((nx * ny, (nx, ny), d))
    assert tc.belt.DEFAULT_BASIS in [f[1] for f in found], sorted(found)
    assert min(found)[1] == (9, 4), sorted(found)          # the rule's own choice today (docstring)
    nxt = (nx0 + 2, ny0 + 1)
    d_j = max(np.max(np.abs(qmap(nxt, c, v, "junction") - qmap((nx0, ny0), c, v, "junction"))) / TIRE.p
              for c, v in STUDY)
    assert d_j < 0.01, d_j


def test_every_basis_solves():
    """Every basis from (1, 1) to (16, 8) solves (the installed library, no compiler at run time)."""
    prep = condensed.prepared(TIRE, "consistent")
    op = np.array([4000.0, math.radians(2), V60])
    for nx in range(1, tc.belt.NX_MAX + 1):
        for ny in range(1, tc.belt.NY_MAX + 1):
            st, u, stats, _ = compiled.solve_belt(prep, op, (nx, ny), 1)
            assert st == compiled.CONVERGED, (nx, ny, st)
            assert stats.residual_norm < 1e-10


def test_solution_reports_the_basis():
    sol = solve(TIRE, 4000.0, math.radians(1), V10, basis=(8, 2), foundation="bilateral")
    assert sol.basis == (8, 2) and sol.foundation == "bilateral"
    assert sol.coefficients.shape == (2, 8, 2)
    sol = solve(TIRE, 4000.0, foundation="tensionless")
    assert sol.basis == tc.belt.DEFAULT_BASIS
    default = tc.solve(TIRE, 4000.0)               # the consistent formulation's default
    assert default.basis == tc.belt.DEFAULT_BASIS and default.foundation == "tensionless"
    assert default.ends == "junction" == tc.belt.DEFAULT_ENDS
    named = solve(TIRE, 4000.0, 0.02, 5.0, basis="paper")   # the paper's scheme: nine unknowns
    assert named.basis is None and named.z.shape == (9,) and named.coefficients.shape == (6,)
    # the paper scheme's own options select it without a basis: the same root (Newton tolerance)
    other = solve(TIRE, 4000.0, 0.02, 5.0, backend="casadi")
    assert other.basis is None and np.allclose(other.z, named.z, rtol=1e-8, atol=1e-10)
    assert solve(TIRE, 4000.0, formulation="paper").basis is None
    with pytest.raises(tc.InputError, match="^foundation"):
        solve(TIRE, 4000.0, basis="paper", foundation="tensionless")


@pytest.mark.parametrize("basis", [(0, 1), (17, 1), (4, 9), (4, 0), (1.5, 2), "ab", (True, 2), (3,), 5])
def test_bad_basis_names_basis(basis):
    with pytest.raises(tc.InputError, match="^basis"):
        solve(TIRE, 4000.0, basis=basis)


def test_bad_foundation_and_formulation():
    with pytest.raises(tc.InputError, match="^foundation"):
        solve(TIRE, 4000.0, foundation="elastic")
    with pytest.raises(tc.InputError, match="^basis"):
        solve(TIRE, 4000.0, formulation="paper", basis=(6, 1))
    with pytest.raises(tc.InputError, match="^backend"):
        solve(TIRE, 4000.0, basis=(6, 1), backend="casadi")


def test_out_of_envelope_is_refused_before_the_belt():
    """A load whose patch has its short side below 5 % of the long one is an InputError naming
    the load (the belt is not solved: its basis is ill-conditioned there)."""
    with pytest.raises(tc.InputError, match="^load"):
        solve(TIRE, 1000.0, math.radians(4), V10, basis=(11, 6))


def test_tensionless_solves_the_whole_envelope():
    """Every point of a grid over the envelope (0-6 deg, 1.5-7 kN, 0/10/60 km/h) solves tensionless
    on the default basis with q >= 0 and the load carried.  With the printed N_B = h E_y sin(alpha)/a
    (8-13 x what the ring's moment allows) side 1's compressive N_y made the lifted belt unstable
    above ~4.5 deg (5044.7 N, 5.524 deg, 2.06 m/s was a SolveError); with N_B from moment continuity
    (issue 18) none is left.  Every point inside tc.load_range solves, every point outside is an
    InputError naming the load."""
    solved = 0
    for deg, W, V in itertools.product((0, 1, 2, 3, 4, 5, 5.524, 6), (1500, 2814, 4000, 5044.7, 7000),
                                      (0.0, 2.06, 60 / 3.6)):
        lo, hi = tc.load_range(TIRE, math.radians(deg), V, ends="clamped")
        if not lo <= W <= hi:
            with pytest.raises(tc.InputError) as e:
                solve(TIRE, W, math.radians(deg), V, basis=tc.belt.DEFAULT_BASIS, foundation="tensionless")
            assert e.value.argument == "load"
            continue
        s = solve(TIRE, W, math.radians(deg), V, basis=tc.belt.DEFAULT_BASIS, foundation="tensionless")
        solved += 1
        # 1e-12: the tensionless map carries W by construction (the load row's residual, round-off)
        assert abs(s.clipped_load_fraction - 1.0) < 1e-12
    assert solved >= 90, solved


def test_c_api_refuses_what_it_cannot_solve():
    """tc_solve_belt: a prepared tire of the paper formulation, a basis outside the range, a bad
    foundation code or a non-finite operating point is TC_BAD_INPUT, with u not written."""
    import ctypes
    lib = compiled.clib()
    paper = condensed.prepared(TIRE, "paper")
    prep = condensed.prepared(TIRE, "consistent")
    work = np.zeros(int(lib.tc_belt_work_size(8, 3)))
    assert lib.tc_belt_work_size(17, 3) == -1 and lib.tc_belt_work_size(8, 9) == -1 and lib.tc_belt_work_size(0, 1) == -1
    st = compiled.BeltStats()
    for pr, op, nx, ny, f in ((paper, [4000.0, 0.0, 0.0], 8, 3, 0), (prep, [4000.0, 0.0, 0.0], 8, 9, 0),
                              (prep, [4000.0, 0.0, 0.0], 8, 3, 2), (prep, [np.nan, 0.0, 0.0], 8, 3, 0),
                              (prep, [4000.0, 0.0, -1.0], 8, 3, 1)):
        u = np.full(2 * 8 * 9 + 3, 7.0)
        o = np.array(op)
        s = lib.tc_solve_belt(pr.ctypes.data, o.ctypes.data, nx, ny, f, u.ctypes.data, 1e-10, ctypes.byref(st),
                              None, work.ctypes.data)
        assert s == compiled.BAD_INPUT and np.all(u == 7.0)


@pytest.mark.parametrize("basis", [(1, 1), (6, 1), (11, 6), (16, 8)])
def test_pressure_grid_interpolates_the_law_exactly(basis):
    """tc_belt_pressure_grid (peak pressure, lifted area, the FMU's outputs) interpolates the linear
    law from (n_x + 4) x (2 n_y + 4) Chebyshev nodes: q is a polynomial of degree n_x + 3 in 2x/b and
    2 n_y + 3 in s, so the interpolation equals the law on the whole 201 x 201 grid (tc_belt_grid,
    point by point) to round-off: 1e-13 of max |q| (a degree-19 Chebyshev interpolation's Lebesgue
    constant ~3 times 1e-15), and its check passes (full_grid 0).  One node fewer in either
    direction is caught by the check at 5 deg (it then falls back to the grid point by point)."""
    n = layout.CONSTANTS["GRID_N"]
    t = np.linspace(-1.0, 1.0, n)
    prep = condensed.prepared(TIRE, "consistent")
    for deg, V in ((0.0, 0.0), (2.0, V10), (5.0, V60)):
        s = solve(TIRE, 4000.0, math.radians(deg), V, basis=basis)
        op = np.array([4000.0, math.radians(deg), V])
        code = tc.belt.check_foundation(s.foundation)
        st, out, Q = compiled.belt_pressure_grid(prep, op, basis, code, s.belt.u, compiled.grid_memory(), with_q=True)
        st2, q, _ = compiled.belt_grid(prep, op, basis, code, s.belt.u, t, t)
        assert st == st2 == compiled.CONVERGED and out[layout.GRID_NAMES.index("full_grid")] == 0
        assert np.max(np.abs(Q - q)) <= 1e-13 * np.max(np.abs(q))
        assert out[layout.GRID_NAMES.index("peak_pressure")] == pytest.approx(max(float(q.max()), 0.0), rel=1e-13)
