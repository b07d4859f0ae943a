"""The closed-form Galerkin integrals (generated/contact_expr.py) equal numerical quadrature.

The integrands are those of derive/contact.py (eqs 61-73, 56, 60, 35) evaluated
pointwise; the quadrature is a tensor Gauss-Legendre rule over the trapezoid
|x| <= b/2, |y| <= ybar(x) with enough points to be exact for their polynomial
degree (<= 16 in x and y), for random geometry and material values.  Tolerance 1e-12 relative to the integral
of |integrand| (the condition number of a sign-changing integral: both the closed
forms, sums of ~10^3 terms of mixed sign, and the quadrature lose digits to
cancellation in proportion to it, ~1e-15 in double precision).
"""
import math
import random

import numpy as np
import pytest
import sympy as sp
from scipy import integrate

from derive import contact as C
from tirecasadi.generated import contact_expr as gx

XG, WG = np.polynomial.legendre.leggauss(24)


class Q(float):
    """A quadrature value that also carries the integral of |integrand| (its scale)."""

    def __new__(cls, value, scale):
        obj = super().__new__(cls, value)
        obj.scale = scale
        return obj


def quad_trapezoid(fun, b, c, tb):
    """int_-b/2^b/2 int_-ybar^ybar fun(x, y) dy dx, ybar = c - tb x (exact to degree 47)."""
    x = b / 2 * XG
    wx = b / 2 * WG
    yb = c - tb * x
    X = np.repeat(x[:, None], XG.size, 1)
    Y = yb[:, None] * XG[None, :]
    Wt = wx[:, None] * yb[:, None] * WG[None, :]
    F = fun(X, Y)
    return Q(np.sum(Wt * F), np.sum(np.abs(Wt * F)))


def rel(a, b):
    scale = getattr(b, "scale", abs(b))
    return abs(a - b) / max(scale, 1e-300)


@pytest.fixture(scope="module", params=[1, 2, 3])
def point(request):
    rnd = random.Random(request.param)
    b = rnd.uniform(0.08, 0.16)
    c = rnd.uniform(0.03, 0.10)
    tb = rnd.uniform(-0.8, 0.8) * c / (b / 2)   # keep both half lengths positive
    vals = {C.b: b, C.c: c, C.tb: tb}
    for s_ in (C.D_xx, C.D_yy, C.D_xy, C.D_ss):
        vals[s_] = rnd.uniform(10, 500)
    vals.update({C.p: 1.8e5, C.rho: 12.0, C.V: rnd.uniform(0, 20), C.K_m: 6e8, C.C_m: 1e5,
                 C.N_x: 9e3, C.N_y: 3.3e4, C.N_B: rnd.uniform(-5e5, 5e5), C.GAH: rnd.uniform(0, 500)})
    for k in range(6):
        vals[C.A[k]] = rnd.uniform(-1, 1) * 100 / (b / 2) ** k
    vals[C.omega1] = rnd.uniform(1e-4, 1e-3)
    vals[C.omega2] = rnd.uniform(-0.02, 0.02)
    return vals


def lam(expr, vals):
    e = expr.subs({k: v for k, v in vals.items()})
    return sp.lambdify((C.x, C.y), e, "numpy")


def test_field_integrals_eq67_68(point):
    e, _ = C.field_residual()
    args = [point[s_] for s_ in list(C.A) + [C.omega1, C.omega2, C.b, C.c, C.tb, C.D_xx, C.D_yy, C.D_xy,
                                             C.D_ss, C.p, C.rho, C.V, C.K_m, C.C_m, C.N_x, C.N_y, C.N_B, C.GAH]]
    closed = gx.galerkin_field(*args)
    for w, got in zip((C.rho1, C.rho2), closed):
        want = quad_trapezoid(lam(e * w, point), point[C.b], point[C.c], point[C.tb])
        assert rel(got, want) < 1e-12, (got, want)


def test_load_and_moment_integrals_eq56_60(point):
    _, q = C.field_residual()
    args = [point[s_] for s_ in list(C.A) + [C.omega1, C.omega2, C.b, C.c, C.tb, C.K_m, C.C_m, C.V]]
    Wq, Mq, area, mx = gx.load_integrals(*args)
    b, c, tb = point[C.b], point[C.c], point[C.tb]
    for got, integrand in ((Wq, q), (Mq, C.x * q), (area, sp.S.One + 0 * C.x), (mx, C.x + 0 * C.y)):
        f = lam(integrand, point)
        want = quad_trapezoid(lambda X, Y: np.broadcast_to(f(X, Y), X.shape), b, c, tb)
        assert rel(got, want) < 1e-12, (integrand, got, want)


def test_camber_thrust_eq35(point):
    b, c, tb, g = point[C.b], point[C.c], point[C.tb], point[C.GAH]
    want = quad_trapezoid(lambda X, Y: g * (1 - Y**2 / (c - tb * X) ** 2), b, c, tb)
    assert rel(gx.camber_thrust(b, c, tb, g)[0], want) < 1e-12


def test_edge_integrals_eq69_70(point):
    b, c, tb = point[C.b], point[C.c], point[C.tb]
    e1 = (C.D_xy + 2 * C.D_ss) * sp.diff(C.wbar, C.x, C.y, 2) + C.D_xx * sp.diff(C.wbar, C.x, 3)
    e2 = C.D_xx * sp.diff(C.wbar, C.x, 2) + C.D_xy * sp.diff(C.wbar, C.y, 2)
    for side, xe, fn in ((1, -b / 2, gx.galerkin_edge1), (2, b / 2, gx.galerkin_edge2)):
        yb = c - tb * xe
        args = [point[s_] for s_ in C.A] + [b, yb, tb, point[C.D_xx], point[C.D_xy], point[C.D_ss]]
        g69, g70 = fn(*args)
        for expr, got in ((e1, g69), (e2, g70)):
            f = lam(expr * C.rho1, point)
            F = yb * WG * f(np.full_like(XG, xe), yb * XG)
            want = Q(np.sum(F), np.sum(np.abs(F)))
            assert rel(got, want) < 1e-12, (side, got, want)


@pytest.mark.parametrize("ybar, zeta", [(0.02, 0.0), (0.06, 0.02), (0.10, 0.05), (0.13, -0.005), (0.15, 0.06)])
def test_sidewall_quadrature_order(ybar, zeta):
    """20-point Gauss-Legendre of the nonlinear sidewall integrals (57), (69) is converged:
    it equals adaptive quadrature (scipy quad, epsrel 1e-13) to 1e-12 over the half lengths
    the solver can meet (ybar <= a theta0_max ~ 0.15 m).  12 points failed here (1.5e-8 at
    ybar = 0.13 m); 16 gave 6e-12; 20 gives <= 3e-14."""
    a, K0, kap, xs = 0.305, 5e5, 0.5, 0.02

    def fxi(y):
        xi = (ybar**2 - y**2) / (2 * a) + zeta
        return K0 * (1 - kap * math.tanh(xi / xs)) * xi

    S0 = integrate.quad(fxi, -ybar, ybar, epsabs=0, epsrel=1e-13)[0]
    S1 = integrate.quad(lambda y: fxi(y) * (ybar**2 - y**2) ** 2, -ybar, ybar, epsabs=0, epsrel=1e-13)[0]
    g0, g1 = gx.sidewall_integrals(ybar, zeta, a, K0, kap, xs)
    assert rel(g0, S0) < 1e-12 and rel(g1, S1) < 1e-12
