"""The coupled solve (eqs 1-73): equilibrium, symmetries, monotonicity, backends, bad input."""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed, inputs, layout
from tirecasadi.solve import RESIDUAL_TOL

TIRE = tc.load_tire()
DEG = math.radians(1.0)
XG, WG = np.polynomial.legendre.leggauss(24)


def integrate_patch(sol, fun):
    """int int fun dA over the trapezoid, Gauss-Legendre 24 x 24 in (x, s), y = ybar(x) s
    (exact for the polynomial q of degree <= 16 in x and y)."""
    b = sol.patch.width
    x = b / 2 * XG
    yb = sol.patch.ybar(x)
    X = np.repeat(x[:, None], XG.size, 1)
    Y = yb[:, None] * XG[None, :]
    return float(np.sum((b / 2 * WG)[:, None] * yb[:, None] * WG[None, :] * fun(X, Y)))


@pytest.fixture(scope="module")
def sols():
    pts = {}
    for al in (-2, -1, 0, 1, 2):
        for V in (0.0, 60 / 3.6):
            # the paper's scheme: this module tests its nine-unknown Newton (the converged belt's
            # balance, mirror and symmetry are tests/test_belt.py's)
            pts[(al, V)] = tc.solve(TIRE, 4000.0, al * DEG, V, basis="paper")
    return pts


# ---------------------------------------------------------------- equilibrium
@pytest.mark.parametrize("al, V", [(0, 0.0), (2, 60 / 3.6), (-1, 0.0)])
def test_equilibrium_consistent(sols, al, V):
    """(56): int int q dA = W.  The model's q (unclipped) integrates to W to the Newton
    tolerance (1e-10 relative on the load rows); clipping the floating-up part (q < 0)
    can only add load, by exactly the negative part."""
    s = sols[(al, V)]
    Wq = integrate_patch(s, lambda x, y: s.pressure(x, y, clip=False))
    assert Wq == pytest.approx(4000.0, rel=1e-9)
    Wc = integrate_patch(s, lambda x, y: s.pressure(x, y))
    neg = integrate_patch(s, lambda x, y: np.minimum(s.pressure(x, y, clip=False), 0.0))
    assert Wc == pytest.approx(Wq - neg, rel=1e-12)


def test_equilibrium_paper_formulation():
    """The paper's (58) drops int int wbar dA from (56), so its q = K_m (omega1 + omega2 x
    - wbar) integrates to W - K_m int int wbar dA; we check it is off by exactly that."""
    s = tc.solve(TIRE, 4000.0, 2 * DEG, 10 / 3.6, formulation="paper")
    Wq = integrate_patch(s, lambda x, y: s.pressure(x, y, clip=False))
    wbar_int = integrate_patch(s, lambda x, y: s.wbar(x, y))
    assert Wq == pytest.approx(4000.0 - TIRE.K_m * wbar_int, rel=1e-9)
    assert abs(Wq - 4000.0) / 4000.0 > 1e-3   # the dropped term is not negligible


def test_load_balance_two_ways(sols):
    """(57): the upward load from the free belt, springs and inflation equals W too, with the
    ring's F and zeta from the full ring (extrapolated as the table is built), not the table."""
    for (al, V), s in sols.items():
        W57 = tc.load_from_theta0(TIRE, s.theta0, al * DEG, V, ring="full", ends="clamped")   # the paper scheme's
        # table and full ring agree to the table's interpolation error (~3e-8 of F's scale)
        assert W57 == pytest.approx(4000.0, rel=1e-6)


# ---------------------------------------------------------------- symmetries
def _grid(s):
    b = s.patch.width
    x = np.linspace(-0.45 * b, 0.45 * b, 9)
    return x


def test_camber_zero_symmetric_in_x(sols):
    s = sols[(0, 60 / 3.6)]
    assert abs(s.camber_thrust) == 0.0 and abs(s.omega2) < 1e-12
    for x in _grid(s):
        ys = np.linspace(-1, 1, 7) * s.patch.ybar(x) * 0.99
        np.testing.assert_allclose(s.pressure(x, ys, clip=False), s.pressure(-x, ys, clip=False),
                                   rtol=1e-8, atol=1e-6 * TIRE.p)


@pytest.mark.parametrize("al", [1, 2])
@pytest.mark.parametrize("V", [0.0, 60 / 3.6])
def test_negative_camber_mirrors(sols, al, V):
    """camber -> -camber: q(x, y) -> q(-x, y), Q_x -> -Q_x, same deflection and theta0.
    Tolerance 1e-7 relative: the ring's round-off floor (~5e-8, ring.RESIDUAL_TOL)."""
    p, m = sols[(al, V)], sols[(-al, V)]
    assert m.camber_thrust == pytest.approx(-p.camber_thrust, rel=1e-7)
    assert p.camber_thrust > 0
    assert m.theta0 == pytest.approx(p.theta0, rel=1e-7)
    assert m.deflection == pytest.approx(p.deflection, rel=1e-7)
    assert m.omega2 == pytest.approx(-p.omega2, rel=1e-6)
    assert m.patch.ybar1 == pytest.approx(p.patch.ybar2, rel=1e-7)
    for x in _grid(p):
        ys = np.linspace(-1, 1, 7) * p.patch.ybar(x) * 0.99
        np.testing.assert_allclose(m.pressure(-x, ys, clip=False), p.pressure(x, ys, clip=False),
                                   rtol=0, atol=1e-6 * TIRE.p)


def test_speed_zero_symmetric_in_y(sols):
    """V = 0 (or C_m = 0): q(x, y) = q(x, -y); with V > 0 the viscous term breaks it."""
    for key, sym in (((2, 0.0), True), ((2, 60 / 3.6), False)):
        s = sols[key]
        x = -0.0415
        ys = np.linspace(0.1, 0.95, 6) * s.patch.ybar(x)
        d = np.max(np.abs(s.pressure(x, ys, clip=False) - s.pressure(x, -ys, clip=False)))
        assert (d < 1e-6 * TIRE.p) == sym, (key, d)
    s = tc.solve(TIRE.replace(C_m=0.0), 4000.0, 2 * DEG, 60 / 3.6)
    ys = np.linspace(0.1, 0.95, 6) * s.patch.ybar(-0.0415)
    np.testing.assert_allclose(s.pressure(-0.0415, ys, clip=False), s.pressure(-0.0415, -ys, clip=False),
                               rtol=0, atol=1e-6 * TIRE.p)


def test_deflection_increases_with_load():
    d = [tc.solve(TIRE, W, 1 * DEG, 10 / 3.6).deflection for W in np.arange(2000.0, 6001.0, 500.0)]
    assert all(b > a for a, b in zip(d, d[1:]))


# ---------------------------------------------------------------- backends
@pytest.mark.parametrize("formulation", inputs.FORMULATIONS)
def test_compiled_equals_casadi(formulation):
    """The same Functions, C Newton vs CasADi's Newton in process: both stop at rows <= 1e-10
    (scaled) from the same start, so they agree to ~1e-10 times the conditioning of the 9 x 9
    Jacobian (measured 1e-13 on z); 1e-9 relative keeps a margin."""
    c = tc.solve(TIRE, 4000.0, 2 * DEG, 60 / 3.6, formulation=formulation, basis="paper")
    p = tc.solve(TIRE, 4000.0, 2 * DEG, 60 / 3.6, formulation=formulation, backend="casadi", basis="paper")
    scale = np.max(np.abs(p.z))
    assert np.max(np.abs(c.z - p.z)) <= 1e-9 * scale
    for q in ("theta0", "omega1", "omega2", "deflection", "camber_thrust"):
        assert getattr(c, q) == pytest.approx(getattr(p, q), rel=1e-9, abs=1e-300)


@pytest.mark.parametrize("formulation", inputs.FORMULATIONS)
def test_full_ring_compiled_equals_casadi(formulation):
    """ring='full' at 160 intervals: the C ring (long double) against the in-process ring
    (double): the ring's double floor (~5e-8 on v, amplified to ~4e-7 on T; test_ring.py)
    carries into theta0 and the outputs; 1e-6 relative."""
    c = tc.solve(TIRE, 4000.0, 2 * DEG, 30 / 3.6, formulation=formulation, ring="full", nodes=160)
    p = tc.solve(TIRE, 4000.0, 2 * DEG, 30 / 3.6, formulation=formulation, ring="full", nodes=160,
                 backend="casadi")
    for q in ("theta0", "omega1", "omega2", "deflection", "camber_thrust"):
        assert getattr(c, q) == pytest.approx(getattr(p, q), rel=1e-6), q


@pytest.mark.parametrize("al, V", [(0, 0.0), (1, 10 / 3.6), (2, 60 / 3.6), (-2, 0.0)])
def test_compiled_equals_reference(al, V):
    """The independent NumPy/SciPy oracle (tirecasadi/reference.py) against ring='full' at the
    oracle's own node count: 1e-6 relative on theta0, omega1, omega2, a, delta, Q_x and the
    pressure at sample points.  (Both solve the same discrete ring; what differs is the
    ring's round-off floor, ~5e-8 in the oracle's long double sparse solve vs ours.)"""
    n = 240
    c = tc.solve(TIRE, 4000.0, al * DEG, V, ring="full", nodes=n)
    r = tc.solve(TIRE, 4000.0, al * DEG, V, backend="reference", ring="full", nodes=n)
    for q in ("theta0", "omega1", "deflection"):
        assert getattr(c, q) == pytest.approx(getattr(r, q), rel=1e-6), q
    if al:
        assert c.omega2 == pytest.approx(r.omega2, rel=1e-6)
        assert c.camber_thrust == pytest.approx(r.camber_thrust, rel=1e-6)
    L = TIRE.b / 2
    scale = np.array([L**k for k in range(6)])        # compare a_k (b/2)^k: the terms of f
    ca_, ra_ = c.coefficients * scale, r.coefficients * scale
    assert np.max(np.abs(ca_ - ra_)) <= 1e-6 * np.max(np.abs(ra_))
    x = np.linspace(-0.9, 0.9, 7) * L
    for xi in x:
        ys = np.linspace(-0.95, 0.95, 9) * c.patch.ybar(xi)
        np.testing.assert_allclose(c.pressure(xi, ys, clip=False), r.pressure(xi, ys, clip=False),
                                   rtol=0, atol=1e-6 * np.max(np.abs(r.pressure(xi, ys, clip=False))))


# ---------------------------------------------------------------- sweep
def test_sweep_converges_everywhere_it_is_defined():
    """1-6 kN, camber 0-2 deg, speed 0-60 km/h: every point converges, except where the
    load is below the envelope's minimum (tc.min_load: short side >= SIDE_RATIO_MIN of the long
    one; then InputError)."""
    failures = []
    for W in np.arange(1000.0, 6001.0, 500.0):
        for al in (0.0, 0.5, 1.0, 1.5, 2.0):
            wmin = tc.min_load(TIRE, al * DEG)
            for V in (0.0, 30 / 3.6, 60 / 3.6):
                try:
                    s = tc.solve(TIRE, W, al * DEG, V)
                    assert s.converged and s.residual_norm <= RESIDUAL_TOL
                    assert W > wmin * 0.98
                except tc.InputError as e:
                    assert e.argument == "load" and W < wmin * 1.02, (W, al, V, str(e))
                except tc.SolveError as e:   # pragma: no cover - reported below
                    failures.append((W, al, V, str(e)))
    assert not failures


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("kw, name", [
    (dict(load=0.0), "load"), (dict(load=-5.0), "load"), (dict(load=float("nan")), "load"),
    (dict(camber=float("nan")), "camber"), (dict(camber=0.2), "camber"),
    (dict(speed=-1.0), "speed"), (dict(speed=1e3), "speed"),
    (dict(backend="gpu"), "backend"), (dict(formulation="x"), "formulation"),
    (dict(nodes=100), "nodes"), (dict(load="4 kN"), "load"), (dict(ring="fd"), "ring"),
])
def test_bad_input_names_argument(kw, name):
    args = dict(load=4000.0, camber=DEG, speed=10.0, **{k: v for k, v in kw.items() if k not in ("load", "camber", "speed")})
    for k in ("load", "camber", "speed"):
        if k in kw:
            args[k] = kw[k]
    with pytest.raises(ValueError) as e:
        tc.solve(TIRE, **args)
    assert isinstance(e.value, tc.InputError) and e.value.argument == name, str(e.value)


def test_too_small_load_is_a_clear_error():
    """Below the envelope's smallest load an InputError names the load and the load the model needs:
    the paper's scheme (the trapezoid's short side, where both shoulders touch) and the default
    junction ends (the far side's kinematic half length)."""
    wmin = tc.min_load_both_shoulders(TIRE, 2 * DEG)
    with pytest.raises(tc.InputError, match="both shoulders") as e:
        tc.solve(TIRE, 0.8 * wmin, 2 * DEG, 0.0, basis="paper")
    assert e.value.argument == "load"
    tc.solve(TIRE, 1.1 * tc.min_load(TIRE, 2 * DEG, ends="clamped"), 2 * DEG, 0.0, basis="paper")
    w_j = tc.min_load(TIRE, 2 * DEG)
    with pytest.raises(tc.InputError, match=f"needs a load above {w_j:.0f} N") as e:
        tc.solve(TIRE, 0.9 * w_j, 2 * DEG, 0.0)
    assert e.value.argument == "load"
    tc.solve(TIRE, 1.01 * w_j, 2 * DEG, 0.0)


def test_unconverged_is_never_returned(monkeypatch):
    import sys
    monkeypatch.setattr(sys.modules["tirecasadi.backends"], "RESIDUAL_TOL", 1e-30)      # the backends' tolerances
    monkeypatch.setattr(sys.modules["tirecasadi.backends"], "RESIDUAL_TOL_FULL", 1e-30)
    for backend, ring in (("compiled", "table"), ("casadi", "table"), ("compiled", "full")):
        with pytest.raises(tc.SolveError) as e:
            tc.solve(TIRE, 4000.0, DEG, 10.0, backend=backend, ring=ring, basis="paper")
        msg = str(e.value)
        assert "residual norm" in msg and "load=4000" in msg and "iterations" in msg


def test_warm_starts_retry_cold_on_failure():
    """The solve's fallbacks are C's (TC_CONTINUE, issue 19), for every entry: a warm start that
    fails retries cold.  Plain Newton on nine (TC_NEWTON_ON_NINE) from a far start (theta0 0.79,
    beyond the table, and the coefficients' signs flipped) needs 7 iterations, from the initial
    guess 3: with max_iter 3 the warm start fails alone and converges with its cold retry, to the
    cold solve's root (the same iterates: bit-equal)."""
    prep = condensed.prepared(TIRE)
    op = np.array([4000.0, 2 * DEG, 10.0])
    cold = compiled.solve(prep, op, None, 1e-10, 3, newton_on_nine=True, fallbacks=False)
    assert cold[0] == compiled.CONVERGED
    z = cold[1].copy()
    z[-1], z[:6] = 0.79, -2 * z[:6]
    alone = compiled.solve(prep, op, z, 1e-10, 3, newton_on_nine=True, fallbacks=False)
    assert alone[0] != compiled.CONVERGED
    st, zz, rn, it, rep = compiled.solve(prep, op, z, 1e-10, 3, newton_on_nine=True)
    assert st == compiled.CONVERGED and np.array_equal(zz, cold[1]) and it == 3 + cold[3]


@pytest.mark.parametrize("deg, paths", [(2, 2), (0, 1)])
def test_a_cold_failure_runs_the_continuations(deg, paths):
    """A cold start that does not converge is continued in camber from the symmetric solution (with
    camber), then in load from max(LOAD_START_FRACTION W, LOAD_START_MARGIN x the smallest load):
    with max_iter 2 (Newton on nine needs 3 here) every path's first step fails too, so the
    iterations count the cold solve and each path's first step: 2 (1 + paths)."""
    prep = condensed.prepared(TIRE)
    op = np.array([4000.0, deg * DEG, 10.0])
    alone = compiled.solve(prep, op, None, 1e-10, 2, newton_on_nine=True, fallbacks=False)
    st, z, rn, it, rep = compiled.solve(prep, op, None, 1e-10, 2, newton_on_nine=True)
    assert alone[0] == st == compiled.NOT_CONVERGED and alone[3] == 2
    assert it == 2 * (1 + paths)


def test_lifted_region_consistent(sols):
    s = sols[(2, 0.0)]
    lf = s.lifted
    q = s.pressure(lf.x, lf.y, clip=False)
    assert np.array_equal(lf.mask, q < 0)
    assert np.all(s.pressure(lf.x[lf.mask], lf.y[lf.mask]) == 0.0)
    assert 0 <= lf.fraction < 1 and lf.area == pytest.approx(lf.fraction * s.patch.area)
    assert np.all(s.pressure(np.array([0.0, 0.2]), np.array([1.0, 0.0])) == 0.0)  # outside the patch


@pytest.mark.parametrize("formulation", inputs.FORMULATIONS)
def test_structured_solve_equals_newton_on_nine(formulation):
    """tc_solve's structured step (theta0 from the load row (57), then one linear step for the
    other eight) against plain Newton on all nine rows (TC_NEWTON_ON_NINE, the fallback path):
    the same root.  Both stop at rows <= 1e-10 (scaled); at these points cond(J) of the 9 x 9
    Jacobian is 3e4-8e5, which keeps z within ~2e-11 (measured); 1e-9 relative keeps a margin.
    (Just above the minimum load cond(J) grows to ~1e10 and the a_k become indeterminate:
    2500 N at -4 deg, 1.1 W_min in the paper formulation, differs by 2e-8; issue 10.)"""
    from tirecasadi import compiled, condensed
    prep = condensed.prepared(TIRE, formulation)
    for W, al, V in ((4000.0, 2 * DEG, 10 / 3.6), (3500.0, -3 * DEG, 40.0), (7000.0, 0.5 * DEG, 0.0)):
        op = np.array([W, al, V])
        st_s, z_s, rn_s, it_s, _ = compiled.solve(prep, op, tol=RESIDUAL_TOL)
        st_n, z_n, rn_n, it_n, _ = compiled.solve(prep, op, tol=RESIDUAL_TOL, newton_on_nine=True)
        assert st_s == st_n == 0 and rn_s <= RESIDUAL_TOL and rn_n <= RESIDUAL_TOL
        assert it_s == 1 < it_n                        # one Jacobian against Newton's several
        assert np.max(np.abs(z_s - z_n)) <= 1e-9 * np.max(np.abs(z_n))


def test_every_tire_parameter_reaches_the_reference_backend():
    """The oracle reads the tire's parameters by name (tirecasadi/reference.py), the compiled model
    through the schema's vector: a parameter the oracle ignored would agree on the default tire and
    nowhere else.  Each parameter moved by 5 % (a derived one as an override): compiled and reference
    agree as in test_compiled_equals_reference (1e-6 relative, the rings' round-off), and the move
    changes the compiled answer (else the check says nothing of it; the ones the paper's scheme does
    not read are listed and must be the weak-form belt's own)."""
    from tirecasadi.tire import PARAM_NAMES
    n, op = 160, (4000.0, DEG, 10 / 3.6)
    keys = ("theta0", "omega1", "omega2", "deflection", "camber_thrust", "q_off_centre")

    def out(s):     # the outputs, and q at (0, ybar/2), which the tread's damping C_m V w_y moves
        d = {q: getattr(s, q) for q in keys[:-1]}
        d["q_off_centre"] = float(s.pressure(0.0, 0.5 * s.patch.ybar(0.0), clip=False))
        return d

    base = out(tc.solve(TIRE, *op, ring="full", nodes=n, basis="paper"))
    unread = []
    for k in PARAM_NAMES:
        v = getattr(TIRE, k)
        lo, hi = tc.layout.TIRE_RANGE[k]
        t = TIRE.replace(**{k: v * 1.05 if v * 1.05 <= hi else v * 0.95})
        try:
            c = tc.solve(t, *op, ring="full", nodes=n, basis="paper")
        except (tc.InputError, tc.SolveError, tc.TireFileError):
            continue          # (a move the rules refuse: nothing to compare)
        c = out(c)
        if all(c[q] == base[q] for q in keys):
            unread.append(k)
            continue
        r = out(tc.solve(t, *op, backend="reference", ring="full", nodes=n))
        for q in keys:
            assert c[q] == pytest.approx(r[q], rel=1e-6, abs=1e-9 * abs(base["q_off_centre"]) if q[0] == "q" else 0), (k, q)
    # the contact belt's weak form alone reads its plate stiffnesses and shear moduli (D_xx ... D_ss)
    assert set(unread) <= {"D_xx", "D_yy", "D_xy", "D_ss"}, unread
