"""Tests of the independent finite-element plate solver tests/fe_plate.py (``pytest -k fe``).

The solver (Argyris quintic triangles, clamped oblique sides imposed exactly, union-jack mesh
graded towards the corners) is checked here against things that do not come from the
Galerkin code: mesh convergence at the measured order, global balance by an independent
quadrature, exact symmetry, closed forms (uniform pressure; a 1-D beam on a Winkler
foundation with free, line-loaded ends; a manufactured 2-D solution that exercises every term
of the weak form, including the factor 4 of D_ss and both signs of the non-symmetric C_m V
term), and the tensionless complementarity.  Tolerances are stated next to each check with
their reason.  The last test compares the converged FE pressure with the Galerkin solution
(``tc.solve(..., basis=tc.belt.DEFAULT_BASIS, ends="clamped")``, its ``Solution.belt_problem``: the
clamped trial space (62) this solver imposes; the junction ends have tests/test_fe_junction.py).
"""

import math

import numpy as np
import pytest

import fe_plate as fe

# skfem 12's ElementGlobal writes DiscreteField.value internally (DeprecationWarning per call)
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

# the typical 175SR14 data of the brief
PRM0 = dict(b=0.12, c=0.061, tan_beta=0.0, a=0.29, D_xx=300.0, D_yy=11.15, D_xy=20.0,
            D_ss=20.0, N_x=4000.0, N_y0=30000.0, N_B=0.0, GA_H=0.0, rho=10.0, V=0.0,
            K_m=3e8, C_m=0.0, p=180000.0, W=4000.0, cos_alpha=1.0, zeta=0.004, K_r0=1.5e6,
            kappa_r=0.3, xi_s=0.01, M_ext=0.0)
PRM2 = dict(PRM0, tan_beta=0.58, N_B=4.4e4, GA_H=2e3, V=16.7, C_m=1e4, cos_alpha=0.99939,
            M_ext=20.0)
# 2 deg data with a reversed external moment: the bilateral q_lin is negative on a part of
# the patch (down to about -2.1e5 Pa), so the tensionless solution has a real contact line
PRM2_LIFT = dict(PRM2, M_ext=-20.0)


def grid(prm, n=25, m=25, shrink=1.0):
    """n x m points covering the trapezoid (edges and oblique sides included if shrink=1)."""
    X, Y = np.meshgrid(np.linspace(-1, 1, n) * prm["b"] / 2 * shrink,
                       np.linspace(-1, 1, m) * shrink, indexing="ij")
    return X, Y * (prm["c"] - prm["tan_beta"] * X)


def gauss_patch(prm, n=160):
    """Independent tensor Gauss-Legendre rule on the trapezoid (x = b/2 X, y = ybar(x) Y),
    split into 8 x 8 panels.  Returns points and weights."""
    g, wg = np.polynomial.legendre.leggauss(n // 8)
    edges = np.linspace(-1, 1, 9)
    s = np.concatenate([0.5 * (edges[k + 1] - edges[k]) * g + 0.5 * (edges[k + 1] + edges[k])
                        for k in range(8)])
    ws = np.concatenate([0.5 * (edges[k + 1] - edges[k]) * wg for k in range(8)])
    X, Y = np.meshgrid(s, s, indexing="ij")
    WX, WY = np.meshgrid(ws, ws, indexing="ij")
    x = prm["b"] / 2 * X
    yb = prm["c"] - prm["tan_beta"] * x
    return x, yb * Y, WX * WY * prm["b"] / 2 * yb


# --------------------------------------------------------------------------------------------
def test_fe_convergence_order():
    """Levels 1, 2, 3 (h halves) on the 2 deg data.  The max-norm differences of q over a
    25 x 25 grid covering the whole patch (oblique sides and corners included) must fall at an
    order >= 1.4 (measured 1.7 - 2.0: corner-singularity limited, see fe_plate docstring), the
    global scalars omega1, omega2 too, and the level-3 Richardson error estimate must be well
    under 0.5 % of p (it is ~ 0.01 %)."""
    prm = PRM2
    X, Y = grid(prm)
    res = fe.converged_pressure(prm, X, Y, "bilateral", levels=(1, 2, 3))
    d = res["diffs"]
    order = math.log2(d[0] / d[1])
    assert order >= 1.4, d
    assert res["err"] < 0.001 * prm["p"], res["err"]
    om = np.array([[s.omega1, s.omega2] for s in res["solutions"]])
    dom = np.abs(np.diff(om, axis=0))
    assert np.all(np.log2(dom[0] / dom[1]) >= 1.4), dom
    # the element count quadruples per level
    n = [s.n_elements for s in res["solutions"]]
    assert n[1] == 4 * n[0] and n[2] == 4 * n[1]


def test_fe_global_balance():
    """Row (56) int q dA = W and row (60) int x q dA - p int x dA + M_ext = 0, evaluated by an
    independent 160 x 160 Gauss rule of pressure(x, y) (not the FE quadrature).  Bilateral: q is
    a piecewise polynomial with C0 kinks across element sides, so the independent rule is good
    to ~1e-6 relative; tolerance 1e-5 W and 1e-5 W*b.  Tensionless: max(q_lin, 0) has a kink on
    the contact line inside elements, both rules then err by O(h^2): tolerance 2e-3 W."""
    for prm, found, tol in ((PRM2, "bilateral", 1e-5), (PRM0, "bilateral", 1e-5),
                            (PRM2_LIFT, "tensionless", 2e-3)):
        s = fe.solve_plate(prm, found, level=2)
        x, y, w = gauss_patch(prm)
        q = s.pressure(x, y)
        area, xmom = fe.patch_integrals(fe._check_prm(prm))
        assert abs(np.sum(w) - area) < 1e-12 * area
        F = np.sum(q * w)
        M = np.sum(x * q * w) - prm["p"] * xmom + prm["M_ext"]
        assert abs(F - prm["W"]) < tol * prm["W"], (found, F)
        assert abs(M) < tol * prm["W"] * prm["b"], (found, M)


def test_fe_symmetry():
    """At tan_beta = N_B = GA_H = M_ext = C_m V = 0 the mesh (union jack) and the problem are
    symmetric in x and y: q(x, y) = q(-x, y) = q(x, -y) to round-off (1e-7 p; the LU solve is
    the only source of asymmetry) and omega2 = 0, for both foundations (the tensionless case
    with W = 1500 N has a real contact line)."""
    X, Y = grid(PRM0, 17, 17)
    for prm, found in ((PRM0, "bilateral"), (dict(PRM0, W=1500.0), "tensionless")):
        s = fe.solve_plate(prm, found, level=2)
        q = s.pressure(X, Y)
        assert np.max(np.abs(q - s.pressure(-X, Y))) < 1e-7 * prm["p"]
        assert np.max(np.abs(q - s.pressure(X, -Y))) < 1e-7 * prm["p"]
        assert abs(s.omega2) * prm["K_m"] * prm["b"] < 1e-7 * prm["p"]
        if found == "tensionless":
            assert q.min() == 0.0  # the contact really is partial


def test_fe_uniform_pressure_closed_form():
    """With no edge load (K_r0 = 0), W = p * area and M_ext = 0, w = 0, q = p, omega1 = p/K_m,
    omega2 = 0 solves the problem exactly for any D, N, rho, C_m V (all w-terms vanish) -- also on
    a trapezoid.  Checks the relative sign of p and q and the p-term of row (60).  (Row (60) as
    written gives M_ext = 0 here, since int x q dA = p int x dA; the brief's suggestion
    M_ext = p int x dA would not be a solution.)  Tolerance 1e-9 p: round-off only."""
    prm = dict(PRM2, K_r0=0.0, M_ext=0.0)
    area, _ = fe.patch_integrals(fe._check_prm(prm))
    prm["W"] = prm["p"] * area
    s = fe.solve_plate(prm, "bilateral", level=1)
    X, Y = grid(prm, 9, 9, shrink=0.999)
    assert np.max(np.abs(s.pressure(X, Y) - prm["p"])) < 1e-9 * prm["p"]
    assert np.max(np.abs(s.deflection(X, Y))) < 1e-12
    assert abs(s.omega1 - prm["p"] / prm["K_m"]) < 1e-12
    assert abs(s.omega2) < 1e-10


def _beam_closed_form(D, K, p, g0, X0, x):
    """q(x) of the free-free beam D w'''' + K w = K omega1 - p on [-X0, X0] with line loads g0
    (same sign as p) at both ends: w = omega1 - p/K + A ch(lx)cos(lx) + B sh(lx)sin(lx),
    l^4 = K/(4D); D w''(X0) = 0 and D w'''(X0) = g0 (from integrating the weak form by parts);
    q = K(omega1 - w) does not depend on omega1."""
    lam = (K / (4 * D)) ** 0.25
    z = lam * X0
    f1, f2 = math.cosh(z) * math.cos(z), math.sinh(z) * math.sin(z)
    f1p = lam * (math.sinh(z) * math.cos(z) - math.cosh(z) * math.sin(z))
    f2p = lam * (math.cosh(z) * math.sin(z) + math.sinh(z) * math.cos(z))
    # w'' = -2 l^2 (A f2 - B f1);  D w''' = 2 D l^2 (-A f2' + B f1')
    A, B = np.linalg.solve([[f2, -f1], [-2 * D * lam ** 2 * f2p, 2 * D * lam ** 2 * f1p]],
                           [0.0, g0])
    return p - K * (A * np.cosh(lam * x) * np.cos(lam * x) + B * np.sinh(lam * x) * np.sin(lam * x))


def test_fe_beam_closed_form():
    """A long rectangle (b = 0.12, c = 0.3) with D_xx only (plus a small D_yy so that the clamped
    sides have a resolvable boundary layer, decay length (D_yy/K)^(1/4) = 1.4 cm) and a uniform
    edge line load g0 (a -> huge, kappa_r = 0: g = cos_alpha K_r0 zeta / 2): away from the
    clamped sides (|y| <= 0.1, > 14 decay lengths) q(x) is the free-free beam-on-foundation
    closed form.  Fails if the edge-load sign or factor 0.5, the D_xx term or K_m were wrong.
    The edge load changes q by ~ 9 % of p at the edges; tolerance 1e-4 p (FE error ~1e-6 p)."""
    prm = dict(PRM0, c=0.3, a=1e12, D_yy=2.0, D_xy=0.0, D_ss=0.0, N_x=0.0, N_y0=0.0,
               rho=0.0, kappa_r=0.0, K_r0=3e6, cos_alpha=0.9)
    g0 = 0.5 * prm["cos_alpha"] * prm["K_r0"] * prm["zeta"]
    prm["W"] = 2 * prm["c"] * (prm["p"] * prm["b"] + 2 * g0)  # consistent: no side reactions
    s = fe.solve_plate(prm, "bilateral", nx=16, ny=64)
    x = np.linspace(-0.06, 0.06, 25)
    q_ref = _beam_closed_form(prm["D_xx"], prm["K_m"], prm["p"], g0, 0.06, x)
    assert np.ptp(q_ref) > 0.05 * prm["p"]  # the check is not vacuous
    for yv in (0.0, 0.05, -0.1):
        q = s.pressure(x, np.full_like(x, yv))
        assert np.max(np.abs(q - q_ref)) < 1e-4 * prm["p"], yv
    # the edge load pushes the belt onto the road: more pressure at the edges than inside
    assert q_ref[0] > q_ref[12]


def test_fe_manufactured_solution():
    """Manufactured solution on the 2 deg trapezoid with every coefficient non-zero and distinct
    (so a wrong factor -- e.g. 2 instead of 4 on D_ss, a missing D_xy term, the sign of N_xy,
    of N_B x, of rho V^2 or of C_m V w_y -- shows):  w* = A phi(x) psi(x, y),
    phi = (1 - (2x/b)^2)^4 (w*, w*_x, w*_xx, w*_xxx vanish on the free edges, so the natural
    conditions hold with no edge load, K_r0 = 0), psi = (1 - (y/ybar)^2)^2 (clamped).  The body
    load extra_load = q* - p - L w* is the strong form computed by SymPy, W and M_ext from q*.
    The solution is smooth, so the quintic element converges fast: tolerance 2e-4 p on q and
    1e-3 relative on omega1, omega2 at level 2."""
    sympy = pytest.importorskip("sympy")
    prm = dict(PRM2, D_xy=7.0, D_ss=13.0, D_yy=17.0, GA_H=5e5, N_B=3e5, rho=30.0, K_r0=0.0,
               V=16.7, C_m=3e4)
    P = prm
    x, y = sympy.symbols("x y", real=True)
    yb = P["c"] - P["tan_beta"] * x
    Amp, om1, om2 = 2e-4, 8e-4, 0.012
    w = Amp * (1 - (2 * x / P["b"]) ** 2) ** 4 * (1 - (y / yb) ** 2) ** 2
    Nxy = -P["GA_H"] * (y - y ** 3 / (3 * yb ** 2))
    Nyt = P["N_y0"] + P["N_B"] * x - P["rho"] * P["V"] ** 2
    Mxx = P["D_xx"] * w.diff(x, 2) + P["D_xy"] * w.diff(y, 2)
    Myy = P["D_xy"] * w.diff(x, 2) + P["D_yy"] * w.diff(y, 2)
    Mxy = 2 * P["D_ss"] * w.diff(x, y)  # int 4 D_ss w_xy v_xy = int 2 Mxy v_xy
    Lw = (Mxx.diff(x, 2) + 2 * Mxy.diff(x, y) + Myy.diff(y, 2)
          - (P["N_x"] * w.diff(x) + Nxy * w.diff(y)).diff(x)
          - (Nxy * w.diff(x) + Nyt * w.diff(y)).diff(y))
    q = P["K_m"] * (om1 + om2 * x - w) + P["C_m"] * P["V"] * w.diff(y)
    f_extra = sympy.lambdify((x, y), q - P["p"] - Lw, "numpy")
    q_f = sympy.lambdify((x, y), q, "numpy")
    w_f = sympy.lambdify((x, y), w, "numpy")
    xg, yg, wg = gauss_patch(P)
    area, xmom = fe.patch_integrals(fe._check_prm(P))
    prm["W"] = float(np.sum(q_f(xg, yg) * wg))
    prm["M_ext"] = float(P["p"] * xmom - np.sum(xg * q_f(xg, yg) * wg))
    s = fe.solve_plate(prm, "bilateral", level=2, extra_load=f_extra)
    X, Y = grid(P, 21, 21)
    assert np.max(np.abs(s.pressure(X, Y) - q_f(X, Y))) < 2e-4 * P["p"]
    assert np.max(np.abs(s.deflection(X, Y) - w_f(X, Y))) < 1e-3 * Amp
    assert abs(s.omega1 - om1) < 1e-3 * om1 and abs(s.omega2 - om2) < 1e-3 * om2
    # and the amplitude is large enough for the w-terms to matter: K_m * Amp ~ 0.3 p, the
    # C_m V w_y term ~ 0.05 p, the D_ss part of L w* ~ 0.03 p


def test_fe_tensionless():
    """Tensionless: q >= 0 everywhere, contact really partial, q = q_lin where q_lin > 0,
    int q dA = W (FE rows: to round-off on the FE quadrature; here checked by the independent
    rule, tolerance 2e-3 W because of the in-element kink), and where the bilateral q_lin is
    positive everywhere (typical 2 deg data) the tensionless solution is the bilateral one
    (one active-set step, identical omegas, pressures equal to round-off 1e-8 p)."""
    X, Y = grid(PRM2_LIFT, 31, 31)
    st = fe.solve_plate(PRM2_LIFT, "tensionless", level=2)
    q = st.pressure(X, Y)
    ql = st.pressure_linear(X, Y)
    assert q.min() >= 0.0
    assert (ql < -0.05 * PRM2_LIFT["p"]).any() and (q > 0).mean() > 0.5
    assert np.array_equal(q, np.maximum(ql, 0.0))
    xg, yg, wg = gauss_patch(PRM2_LIFT)
    assert abs(np.sum(st.pressure(xg, yg) * wg) - PRM2_LIFT["W"]) < 2e-3 * PRM2_LIFT["W"]
    sb = fe.solve_plate(PRM2_LIFT, "bilateral", level=2)
    assert sb.pressure(X, Y).min() < 0  # the bilateral answer is the unphysical one here

    X, Y = grid(PRM2, 21, 21)
    sb = fe.solve_plate(PRM2, "bilateral", level=2)
    st = fe.solve_plate(PRM2, "tensionless", level=2)
    assert sb.pressure(X, Y).min() > 0
    assert st.active_set_iterations == 1
    assert abs(st.omega1 - sb.omega1) <= 1e-12 * abs(sb.omega1)
    assert abs(st.omega2 - sb.omega2) <= 1e-12 * abs(sb.omega2)
    assert np.max(np.abs(st.pressure(X, Y) - sb.pressure(X, Y))) < 1e-8 * PRM2["p"]


def test_fe_bad_input():
    with pytest.raises(KeyError):
        fe.solve_plate({k: v for k, v in PRM0.items() if k != "W"})
    with pytest.raises(ValueError):
        fe.solve_plate(dict(PRM0, tan_beta=2.0))
    with pytest.raises(ValueError):
        fe.solve_plate(PRM0, "unilateral")


# --------------------------------------------------------------------------------------------
def test_fe_matches_galerkin():
    """The Galerkin solution (the default basis) against the converged FE pressure on a grid inside
    the patch: max |q_galerkin - q_fe| <= 0.01 p, for 0 / 2 deg camber, 10 / 60 km/h, both
    foundations, and at 4 deg tensionless with 5.9 cm^2 lifted (measured: 0.05 % at 0 deg, 0.25 %
    at 2 deg, 0.43 % at 60 km/h, 0.15 % at 4 deg (0.25 % with the contact set at the rule's points,
    before the contact line was resolved in the rows); 0.18 % at 2 deg with (16, 8)).  The grid stays
    5 % inside the patch: at the corners, where the clamped sides meet the free edges, the FE
    converges slowly (its corner singularity)."""
    import tirecasadi as tc
    tire = tc.load_tire()
    failures = []
    cases = [(c, v, f) for c, v in ((0.0, 10 / 3.6), (math.radians(2), 10 / 3.6), (math.radians(2), 60 / 3.6))
             for f in ("bilateral", "tensionless")]
    # 4 deg: the tensionless belt lifts 5.9 cm^2, a real contact line for the foundation (0.15 % of p)
    cases.append((math.radians(4), 10 / 3.6, "tensionless"))
    for camber, speed, found in cases:
        sol = tc.solve(tire, 4000.0, camber, speed, basis=tc.belt.DEFAULT_BASIS, foundation=found, ends="clamped")
        prm = sol.belt_problem()
        X, Y = grid(prm, 21, 21, shrink=0.95)
        ref = fe.converged_pressure(prm, X, Y, found, levels=(1, 2, 3))
        assert ref["err"] < 0.002 * prm["p"], (camber, speed, found, ref["err"])
        diff = np.max(np.abs(np.asarray(sol.pressure(X, Y, clip=found == "tensionless")) - ref["q"]))
        if diff > 0.01 * prm["p"]:
            # diagnostics: the Galerkin pressure's own rows (56), (60) by the independent rule
            xg, yg, wg = gauss_patch(prm)
            qg = np.asarray(sol.pressure(xg, yg))
            _, xmom = fe.patch_integrals(fe._check_prm(prm))
            r60 = np.sum(xg * qg * wg) - prm["p"] * xmom + prm["M_ext"]
            failures.append(f"camber {camber:.4f} V {speed:.2f} {found}: max|dq| = "
                            f"{diff / prm['p']:.4f} p; Galerkin row (56) residual "
                            f"{np.sum(qg * wg) - prm['W']:.3g} N, row (60) residual {r60:.3g} N m "
                            f"(p int x dA = {prm['p'] * xmom:.3g} N m)")
    assert not failures, "\n".join(failures)
