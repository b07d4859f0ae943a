"""The junction's outer rows (57) and (60) WITH CAMBER, rebuilt from pieces the solve did not produce
(docs/model.md, "The contact belt's ends", "Built: the 2-D junction": Rows, The ring's response,
Sidewall springs, Report).

The default ends (ends="junction") solve a quasi-Newton on (theta0, s, m, psi) whose rows are
(57) W = 2 p b Y + S1 + S2 + 2 F - 2 (N_y - rho V^2) b s and the belt's rows, among them
(56) int int q dA = W and (60) int int x q dA - p int int x dA + (b/2)(S1 - S2) + n_T (T + s M) = 0,
with T (and M) the free ring's at the end's twist alpha - psi (the package splits it as M_60's
n_T (T + psi T_alpha + s M) plus T_psi psi, T_psi = -n_T T_alpha; on the rectangle
int int x dA = 0).  This file checks both rows at 2 and 4 deg (4 kN, 10 km/h) and the mirror at -2.

Independent here:
* int int q dA and int int x q dA: our own composite Gauss rule (40 x 40 panels of 8 points) over the
  map's rectangle |x| <= b/2, |y| <= Y = a theta0, on the reported map sol.pressure(x, y); its error
  measured by halving the panels;
* the sidewall springs S1, S2: SciPy's adaptive quad of the law written here from the docs,
  K_r(xi) = K_r0 (1 - kappa_r tanh(xi / xi_s)), f = K_r(xi) xi (derive/ring.py::sidewall_radial; the
  generated generated/belt_expr.py::belt_edge carries -K_r0 xi (kappa_r tanh(xi/xi_s) - 1) on 20
  Gauss points, read, not imported), xi_i = (Y^2 - y^2)/(2a) + zeta -+ (b/2)(sin(alpha) - psi), side 1
  (x = -b/2) the more compressed for alpha > 0, times 0.5 cos(alpha) (72);
* the full nonlinear ring at the solve's end: compiled.ring_solve(..., end=(s, m)) (the FD ring, not
  the condensed table), Richardson over n = 200/400/800; its T and M at the end's twist alpha - psi
  put together here from its camber decomposition T = (alpha - psi) T_alpha + tan(alpha) T_tan
  (tc_ring_solve's Q does not depend on the camber argument: the out-of-plane ring is linear in
  the end's twist (20) and the lateral forcing (21));
* N_y = tire.N_y, rho, V, a, b, p from the tire and the operating point; n_T = readings["torque_ends"].

Not independent: the solve's own (theta0, s, m, psi) (sol.belt.u's slots, as
tests/test_contact_ends.py::ends_of), the map itself, and, for the table's rows, sol.ring_end
(zeta, F, T, M of the condensed ring, linear in (s, m)).  One diagnostic uses the package's own rule
(sol.belt.moments()) to show where the tensionless residual sits.
"""
from __future__ import annotations

import math
import warnings
from functools import lru_cache
from types import SimpleNamespace

import numpy as np
import pytest
from scipy import integrate

import tirecasadi as tc
from tirecasadi import compiled, layout

TIRE = tc.load_tire()
W = 4000.0
V = 10 / 3.6
CODE = layout.variant_code("consistent", layout.READINGS["consistent"])   # the table's ring (consistent)
G8, W8 = np.polynomial.legendre.leggauss(8)


def ends_of(sol):
    """(s, psi, m [N m]) of a junction solution: the belt's slots after the modes."""
    nx, ny = sol.basis
    u = sol.belt.u
    nb = 2 * nx * ny
    return u[nb], u[nb + 1], u[nb + 2] * sol.load * TIRE.b


def gauss_rule(f, half_x, half_y, panels):
    """(int int f dA, int int x f dA) over |x| <= half_x, |y| <= half_y: panels x panels of 8-point
    Gauss-Legendre (symmetric in x and y)."""
    e = np.linspace(-1.0, 1.0, panels + 1)
    c, h = (e[:-1] + e[1:]) / 2, np.diff(e) / 2
    t = (c[:, None] + h[:, None] * G8).ravel()
    w = (h[:, None] * W8).ravel()
    X, Yg = np.meshgrid(half_x * t, half_y * t, indexing="ij")
    wt = np.outer(half_x * w, half_y * w)
    q = f(X, Yg)
    return float(np.sum(wt * q)), float(np.sum(wt * X * q))


def spring_law(xi):
    """(49)-(52): the sidewall's radial force per unit length, K_r(xi) xi, the secant K_r of derive/ring.py."""
    return TIRE.K_r0 * (1.0 - TIRE.kappa_r * math.tanh(xi / TIRE.xi_s)) * xi


def springs(Y, zeta, alpha, psi):
    """(S1, S2): 0.5 cos(alpha) int_-Y^Y f(xi_i) dy, xi_i = (Y^2 - y^2)/(2a) + zeta -+ (b/2)(sin alpha - psi)."""
    half = (math.sin(alpha) - psi) * TIRE.b / 2
    out = []
    for lift in (+half, -half):    # side 1 (x = -b/2): + ; side 2 (x = +b/2): -
        val, err = integrate.quad(lambda y: spring_law((Y**2 - y**2) / (2 * TIRE.a) + zeta + lift), -Y, Y,
                                  epsabs=0.0, epsrel=1e-12, limit=200)
        assert err <= 1e-10 * abs(val)
        out.append(0.5 * math.cos(alpha) * val)
    return tuple(out)


def ring_q(theta0, end, levels=(200, 400, 800), tangents=False):
    """The full FD ring's Q (layout RING_Q, as a dict) at the end (s, m), Richardson over three levels
    (h^2 and h^4 out); with tangents also dQ/d(s, m) (2 x N_Q), extrapolated likewise."""
    outs = [compiled.ring_solve(CODE, TIRE.vector(), theta0, V, n, 0.0, end=end, end_tangents=tangents)
            for n in levels]
    assert all(o[0] == compiled.CONVERGED for o in outs)
    rich = lambda k: (64 * outs[2][k] - 20 * outs[1][k] + outs[0][k]) / 45
    Q = rich(2)
    return (Q, rich(5)) if tangents else Q


def at_twist(Q, alpha, psi):
    """(zeta, F, T, M) of a RING_Q vector with the end section tilted by psi: the twist part at
    alpha - psi, the lateral part at tan(alpha)."""
    d = dict(zip(layout.RING_Q_NAMES, Q))
    T = (alpha - psi) * d["T_alpha"] + math.tan(alpha) * d["T_tan"]
    M = (alpha - psi) * d["M_alpha"] + math.tan(alpha) * d["M_tan"]
    return d["zeta"], d["F"], T, M


def up57(Y, S1, S2, F, s_end):
    """(57) with the junction: the upward load [N]."""
    return 2 * TIRE.p * TIRE.b * Y + S1 + S2 + 2 * F - 2 * (TIRE.N_y - TIRE.rho * V**2) * TIRE.b * s_end


def row60(xq, S1, S2, T, M, s_end, n_T):
    """(60) on the rectangle (int int x dA = 0): int int x q dA + (b/2)(S1 - S2) + n_T (T + s M) [N m]."""
    return xq + TIRE.b / 2 * (S1 - S2) + n_T * (T + s_end * M)


@lru_cache(maxsize=None)
def case(camber_deg, foundation="tensionless"):
    """Every piece of (56), (57), (60) at 4 kN, 10 km/h, the default basis (11, 6)."""
    alpha = math.radians(camber_deg)
    with warnings.catch_warnings():     # the clipped map carries > 1.05 W (PressureMapWarning): expected
        warnings.simplefilter("ignore", tc.PressureMapWarning)
        sol = tc.solve(TIRE, W, alpha, V, foundation=foundation)
    assert sol.converged and sol.ends == "junction" and sol.basis == (11, 6)
    s_end, psi, m = ends_of(sol)
    Y = TIRE.a * sol.theta0
    clip = foundation == "tensionless"
    f = lambda x, y: sol.pressure(x, y, clip=clip)   # tensionless: the reported (clipped) map; bilateral: the model's q
    q40, xq40 = gauss_rule(f, TIRE.b / 2, Y, 40)
    q20, xq20 = gauss_rule(f, TIRE.b / 2, Y, 20)
    re = sol.ring_end
    S1, S2 = springs(Y, re.zeta, alpha, psi)
    n_T = sol.readings["torque_ends"]
    Qf = ring_q(sol.theta0, (s_end, m))
    Qc = ring_q(sol.theta0, (s_end, m), levels=(100, 200, 400))
    zf, Ff, Tf, Mf = at_twist(Qf, alpha, psi)
    S1f, S2f = springs(Y, zf, alpha, psi)
    return SimpleNamespace(sol=sol, alpha=alpha, s=s_end, psi=psi, m=m, Y=Y, n_T=n_T,
                           q=q40, xq=xq40, dq=q40 - q20, dxq=xq40 - xq20, S1=S1, S2=S2,
                           zeta=re.zeta, F=re.shear, T=re.torque, M=re.moment,
                           Qf=Qf, Qf_err=np.abs(Qf - Qc), zf=zf, Ff=Ff, Tf=Tf, Mf=Mf, S1f=S1f, S2f=S2f)


CAMBERS = [2.0, 4.0]


@pytest.mark.parametrize("camber_deg", CAMBERS)
def test_the_rule_and_56(camber_deg):
    """(56) int int q dA = W on the reported map by our rule.  Our rule's error, by halving the panels
    (40 x 40 against 20 x 20; the difference bounds the coarse rule's error, so the fine one's): 2.1e-7 W
    and 3.4e-7 W b at 2 deg, 2.9e-7 W and 5e-8 W b at 4 deg: assert 2e-6 (a 10x margin on the kink of
    max(q, 0) along the far side's contact line, which limits the rule to low order in the cut panels).
    Measured (56), (11, 6): +1.6e-7 W at 2 deg, +4.4e-8 W at 4 deg, within our rule's own error: the
    package's rows resolve the contact line (tc_belt.c, "the clipped foundation on the rule's lines";
    docs/model.md, "Built: the tensionless rows resolve the contact line"): assert 2e-6 W, our rule's
    bound.  (Before, with the contact set at the package's Gauss points, its rule defect was +1.72e-4 W
    at 2 deg, +2.77e-4 W at 4 deg, 1.18e-4 W and 4e-6 W at (16, 8), and the bound 5e-4 W.)  The
    package's own integration holds (56) to its rows' 1e-10 (belt.moments)."""
    c = case(camber_deg)
    print(f"{camber_deg} deg: (56) int int q / W - 1 = {c.q / W - 1:.3e}; rule halving {c.dq / W:.1e} W, "
          f"{c.dxq / (W * TIRE.b):.1e} W b")
    assert abs(c.dq) <= 2e-6 * W and abs(c.dxq) <= 2e-6 * W * TIRE.b
    assert abs(c.q - W) <= 2e-6 * W
    assert c.sol.belt.moments()[0] == pytest.approx(W, rel=1e-10)


@pytest.mark.parametrize("camber_deg", CAMBERS)
def test_57_with_the_table_ring(camber_deg):
    """(57) with the solve's ring (sol.ring_end: zeta, F of the table linear in (s, m)) and our quad
    springs: W = 2 p b Y + S1 + S2 + 2 F - 2 (N_y - rho V^2) b s.  Measured residual 2e-14 W at 2 deg,
    -1.3e-13 W at 4 deg.  Tolerance 1e-8 W: the solve's scaled rows (1e-10, JUNCTION_TOL) and the
    package's 20-point Gauss springs against our adaptive quad (1e-12) on a smooth law, with margin.
    The terms' sizes (2 deg): 2 p b Y 3.1e3 N, S1 + S2 894 N, 2F 550 N, the tension 2 (N_y - rho V^2) b s
    562 N (14 % of W: the check resolves it)."""
    c = case(camber_deg)
    r = up57(c.Y, c.S1, c.S2, c.F, c.s) - W
    print(f"{camber_deg} deg: (57) table residual {r / W:.2e} W; S1 {c.S1:.3f} S2 {c.S2:.3f} F {c.F:.3f} N, "
          f"tension {2 * (TIRE.N_y - TIRE.rho * V**2) * TIRE.b * c.s:.2f} N")
    assert abs(r) <= 1e-8 * W


@pytest.mark.parametrize("camber_deg", CAMBERS)
def test_the_full_ring_at_the_end(camber_deg):
    """The full FD ring at the solve's end (s, m): its Richardson value (200/400/800) against
    100/200/400 differs by <= 6e-8 relative in every Q (assert 1e-6: far below the 1e-3
    linearisation effects measured with it).  And the table's ring_end IS the full ring linearised in
    (s, m) at (0, 0) (its Q and tangents dQe, Richardson over the table's own levels 120/240/480):
    zeta, F, T, M agree to 8e-7 (2 deg), 4.3e-6 (4 deg) relative, 1.7e-6 and 5.6e-6 of the linear term
    (assert 1e-4 of the linear term plus 1e-6 of Q:
    TABLE_CHECK_TOL_JUNCTION on the tangents, the table's fit of Q).  The rest, full minus that
    linearisation, is second order: at half the end (s/2, m/2) it is 0.18-0.25 of the full remainder
    for F and T, 0.27-0.29 for M (1/4 for a pure quadratic; 1/2 would be a first-order error, e.g. a wrong tangent):
    assert it in [0.15, 0.30].  (The ring's tangents at n = 800 already carry ~1e-4 of round-off, and
    its Q at n = 1600 is 5e-4 off in zeta, n = 3200 does not converge: hence 120/240/480 here.)"""
    c = case(camber_deg)
    a, psi = c.alpha, c.psi
    assert np.all(c.Qf_err <= 1e-6 * np.abs(c.Qf))
    Q0, dQe = ring_q(c.sol.theta0, (0.0, 0.0), levels=(120, 240, 480), tangents=True)
    lin = lambda f: Q0 + f * (dQe[0] * c.s + dQe[1] * c.m)
    full = lambda f: ring_q(c.sol.theta0, (f * c.s, f * c.m), levels=(120, 240, 480))
    tab = np.array([c.zeta, c.F, c.T, c.M])
    L1, L0 = np.array(at_twist(lin(1.0), a, psi)), np.array(at_twist(Q0, a, psi))
    print(f"{camber_deg} deg: table vs the full ring's linearisation {np.abs(tab / L1 - 1).max():.1e}")
    assert np.all(np.abs(tab - L1) <= 1e-4 * np.abs(L1 - L0) + 1e-6 * np.abs(L1))
    R1 = np.array(at_twist(full(1.0), a, psi)) - L1
    Rh = np.array(at_twist(full(0.5), a, psi)) - np.array(at_twist(lin(0.5), a, psi))
    ratio = Rh / R1
    print(f"{camber_deg} deg: remainder (zeta, F, T, M) {R1}, half-end ratio {ratio}")
    assert np.all((0.15 <= ratio[1:3]) & (ratio[1:3] <= 0.30))


@pytest.mark.parametrize("camber_deg, dF_docs", [(2.0, 0.024), (4.0, 0.087)])
def test_57_with_the_full_ring(camber_deg, dF_docs):
    """(57) with the full ring's F at the end (the table's zeta in the springs), and with its F and
    zeta both.  The residual is the table's linearisation in (s, m) (test_the_full_ring_at_the_end):
    measured 2 dF = -8.8e-4 W at 2 deg, -1.81e-3 W at 4 deg (F_table / F_full - 1 = 0.64 %, 1.74 %); with
    the full zeta too -6.4e-4 W, -1.26e-3 W (zeta 0.22 %, 0.50 % higher: the springs carry +0.9, +2.2 N
    more).  Bounds from docs/model.md ("The ring's response", measured at the earlier calibration's
    larger end slopes, s = 4.9 and 7.1 deg against 4.07 and 5.66 deg now): F off by at most 2.4 %, 8.7 %,
    and at 4 deg 2 dF ~ 0.3 % of W: assert |residual| <= 0.3 % W at both cambers, both ways, and the
    sign (the full ring carries less: the sidewall law's softening)."""
    c = case(camber_deg)
    r_F = up57(c.Y, c.S1, c.S2, c.Ff, c.s) - W
    r_Fz = up57(c.Y, c.S1f, c.S2f, c.Ff, c.s) - W
    print(f"{camber_deg} deg: (57) full F {r_F / W:.3e} W, full F and zeta {r_Fz / W:.3e} W; "
          f"F {c.F:.3f} (table) {c.Ff:.3f} (full) N: {c.F / c.Ff - 1:.4f}; zeta {c.zf / c.zeta - 1:.4f}")
    assert abs(c.F / c.Ff - 1) <= dF_docs
    assert -3e-3 * W <= r_F < 0 and -3e-3 * W <= r_Fz < 0


@pytest.mark.parametrize("camber_deg", CAMBERS)
def test_60_with_the_table_ring(camber_deg):
    """(60) on the rectangle: int int x q dA + (b/2)(S1 - S2) + n_T (T + s M) = 0, the table's T and M
    at the end's twist alpha - psi (sol.ring_end), our quad springs, our rule's int int x q dA.
    Measured: -1.9e-8 W b at 2 deg, 3.7e-8 W b at 4 deg, within our rule's error (its halving bound,
    test_the_rule_and_56): assert 2e-6 W b.  (Before the package's rows resolved the contact line, its
    rule defect in int int x q dA: 7.85e-5, 2.43e-5 W b, 4.8e-5, 9.2e-5 W b at (16, 8), and the bound
    2e-4 W b.)  With int int x q dA of the package's own rule
    (belt.moments) the same row closes to 1e-12 W b (assert 1e-8, the solve's 1e-10 with margin): the
    rest of the row (springs, T, M, the sign convention) is exact, the residual is the quadrature of
    the clipped map.  The terms (2 deg, N m): int int x q -31.25, (b/2)(S1 - S2) 2.89, n_T T 25.21,
    n_T s M 3.19 (= 6.6e-3 W b: resolved 30x over the bound)."""
    c = case(camber_deg)
    Wb = W * TIRE.b
    r = row60(c.xq, c.S1, c.S2, c.T, c.M, c.s, c.n_T)
    r_pkg = row60(float(c.sol.belt.moments()[1]), c.S1, c.S2, c.T, c.M, c.s, c.n_T)
    print(f"{camber_deg} deg: (60) table {r / Wb:.3e} W b, with the package's int int x q {r_pkg / Wb:.1e} W b; "
          f"terms xq {c.xq:.4f}, springs {TIRE.b / 2 * (c.S1 - c.S2):.4f}, n_T T {c.n_T * c.T:.4f}, "
          f"n_T s M {c.n_T * c.s * c.M:.4f} N m")
    assert c.n_T == 2
    assert abs(r) <= 2e-6 * Wb
    assert abs(r_pkg) <= 1e-8 * Wb


@pytest.mark.parametrize("camber_deg, dT_docs", [(2.0, 0.0048), (4.0, 0.009)])
def test_60_with_the_full_ring(camber_deg, dT_docs):
    """(60) with the full ring's T and M at alpha - psi (the table's zeta in the springs; and with the
    full zeta too).  Measured: 2.69e-4 W b at 2 deg, 7.59e-4 W b at 4 deg (full zeta: 2.67e-4,
    7.47e-4); T_full / T_table - 1 = 0.37 %, 0.78 %, M 0.05 %, 0.11 %.  Bound: the docs' linearisation
    sizes (T_alpha 0.48 %, 0.9 % at 2, 4 deg; M_alpha <= 0.4 %), so |dT| <= c_T |T|, |dM| <= 0.004 |M|,
    the springs' difference (b/2)|dS1 - dS2| <= b 0.5 cos(alpha) K_r0 2Y |d zeta| (the law's tangent
    below K_r0), on top of our rule's 2e-6 W b of test_60_with_the_table_ring."""
    c = case(camber_deg)
    Wb = W * TIRE.b
    r = row60(c.xq, c.S1, c.S2, c.Tf, c.Mf, c.s, c.n_T)
    r_z = row60(c.xq, c.S1f, c.S2f, c.Tf, c.Mf, c.s, c.n_T)
    print(f"{camber_deg} deg: (60) full T, M {r / Wb:.3e} W b, full zeta too {r_z / Wb:.3e} W b; "
          f"T {c.Tf / c.T - 1:.4f} M {c.Mf / c.M - 1:.4f}")
    assert abs(c.Tf / c.T - 1) <= dT_docs and abs(c.Mf / c.M - 1) <= 0.004
    bound = 2e-6 * Wb + c.n_T * (dT_docs * abs(c.T) + 0.004 * c.s * abs(c.M))
    spring = TIRE.b * 0.5 * math.cos(c.alpha) * TIRE.K_r0 * 2 * c.Y * abs(c.zf - c.zeta)
    assert abs(r) <= bound
    assert abs(r_z) <= bound + spring


@pytest.mark.parametrize("camber_deg", CAMBERS)
def test_bilateral_rows_close_exactly(camber_deg):
    """With the bilateral foundation the model's q (unclipped) is a polynomial that both our rule and
    the package's integrate exactly: (56), (57) and (60), rebuilt as above (the same rows, the same
    M_60 and T_psi code), close to round-off.  Measured: (56) <= 2.2e-15 W, (57) <= 5e-14 W, (60) <=
    1.5e-15 W b.  Tolerance 1e-9 (the solve's 1e-10).  This pins the sign convention of (60) (with
    (b/2)(S2 - S1) it misses by 1.3e-2, 2.9e-2 W b at 2, 4 deg), T at the twist alpha - psi (T at alpha:
    1.1e-2, 2.2e-2 W b) and the n_T s M term (6.8e-3, 1.8e-2 W b) independently of the tensionless rule's defect."""
    c = case(camber_deg, "bilateral")
    Wb = W * TIRE.b
    r56 = c.q - W
    r57 = up57(c.Y, c.S1, c.S2, c.F, c.s) - W
    r60 = row60(c.xq, c.S1, c.S2, c.T, c.M, c.s, c.n_T)
    print(f"{camber_deg} deg bilateral: (56) {r56 / W:.1e} W, (57) {r57 / W:.1e} W, (60) {r60 / Wb:.1e} W b")
    assert abs(r56) <= 1e-9 * W and abs(r57) <= 1e-9 * W and abs(r60) <= 1e-9 * Wb


def test_mirror():
    """camber -> -camber: (57)'s terms equal (Y, s, F, zeta, int int q, S1 + S2, with S1 and S2
    swapped, the full ring's F), (60)'s terms opposite (int int x q, (b/2)(S1 - S2), T, M, psi, the full
    ring's T and M), so (57)'s residual is the same and (60)'s opposite.  Measured: to ~1e-14 of the
    terms.  Tolerance 1e-8 of W (forces) and of W b (moments): each side's solve to its rows' 1e-10."""
    p, n = case(2.0), case(-2.0)
    Wb = W * TIRE.b
    for key, scale in (("Y", TIRE.a), ("s", 1.0), ("m", 1.0), ("F", W), ("zeta", TIRE.a), ("q", W), ("Ff", W)):
        assert abs(getattr(n, key) - getattr(p, key)) <= 1e-8 * scale, key
    assert abs(n.S1 - p.S2) <= 1e-8 * W and abs(n.S2 - p.S1) <= 1e-8 * W
    for key, scale in (("xq", Wb), ("T", Wb), ("M", Wb), ("psi", 1.0), ("Tf", Wb), ("Mf", Wb)):
        assert abs(getattr(n, key) + getattr(p, key)) <= 1e-8 * scale, key
    r57 = [up57(c.Y, c.S1, c.S2, c.F, c.s) - W for c in (p, n)]
    r60 = [row60(c.xq, c.S1, c.S2, c.T, c.M, c.s, c.n_T) for c in (p, n)]
    print(f"mirror: (57) {r57[0] / W:.2e} / {r57[1] / W:.2e} W, (60) {r60[0] / Wb:.3e} / {r60[1] / Wb:.3e} W b")
    assert abs(r57[0] - r57[1]) <= 1e-8 * W
    assert abs(r60[0] + r60[1]) <= 1e-8 * Wb
    # (60)'s residual is our rule's own error now (1.9e-8 W b: the package's rows resolve the contact
    # line); before, the package's rule defect, 7.9e-5 W b, was there on both sides, mirrored
    assert abs(r60[0]) <= 2e-6 * Wb
