"""The contact belt's weak form (consistent formulation), derived with SymPy (build time).

Replaces the paper's weighted-residual scheme (67)-(70) in the consistent formulation
(docs/model.md, "The contact belt's weak form").  The belt's extra deflection w = wbar of
(46) minimises, over trial functions clamped on the oblique sides (62),

    Pi(w) = int int [ U_b(w) + U_N(w) ] dA + int int p w dA
            + sum_i int 0.5 cos(alpha) K_r(xi_i) xi_i w(x_i, y) dy          (edge springs 49-52)

with the orthotropic bending energy of (47), U_b = 1/2 (D_xx w_xx^2 + 2 D_xy w_xx w_yy + D_yy
w_yy^2 + 4 D_ss w_xy^2), the membrane pre-stress (38)-(44) as geometric stiffness, U_N = 1/2
(N_x w_x^2 + 2 N_xy w_x w_y + (N_y - rho V^2) w_y^2) (the Lagrange-Euler term rho V^2 w_yy of
(47) moves to the effective tension), while the tread's pressure q (48) does the virtual work
-int int q v dA (q = K_m (omega1 + omega2 x - w) + C_m V w_y: the damping part is not
conservative; the tensionless foundation clips q at zero).  Its first variation in the
direction v is the weak form; the natural conditions on the free edges x = +-b/2 are (54),
(55) and the Kirchhoff edge shear D_xx w_xxx + (D_xy + 4 D_ss) w_xyy = -+0.5 cos(alpha) K_r xi
(49), (50) with 4 D_ss where the print has 2 D_ss.

The basis (docs/model.md, "Basis"): w = sum_ij a_ij phi_ij with
    phi_ij = (ybar(x)/c)^4 P_i(xi) R_j(s),   x = (b/2) xi,  y = ybar(x) s,
    R_j(s) = (1 - s^2)^2 L_j(s),
P_i, L_j Legendre polynomials: phi_ij = (ybar^2 - y^2)^2 P_i(2x/b) L_j(y/ybar) / c^4, the form
of (61) with f(x) enriched along x and y.  Even j are the modes symmetric fore and aft, odd j
the antisymmetric ones (only the C_m V w_y term of (48) couples them).

Every derivative of phi_ij at a point is a linear combination of the nine products
P^(a)(xi) R^(b)(s), a, b = 0..2, whose coefficients depend on the point alone (the chain
matrix M): the C assembly (tirecasadi/csrc/tc_belt.c) evaluates P_i, R_j on the rule's lines
once and M once per point.  Over (xi, s) every integrand of the weak form is a polynomial
(each x or y derivative lowers the power of ybar by one, and dA = (b/2) ybar dxi ds), so a
Gauss-Legendre rule of BELT_RULE points integrates it exactly.
"""
from __future__ import annotations

import sympy as sp

from .ring import Gen

# ---------------------------------------------------------------- sizes
NX_MAX = 16      # Legendre modes across the belt (P_0 .. P_15)
NY_MAX = 8       # even modes along y (L_0, L_2, .. L_14), and as many odd ones (L_1 .. L_15)
NL = 2 * NY_MAX  # Legendre polynomials L_0 .. L_15 along y


def rule_points(nx: int, ny: int) -> tuple[int, int]:
    """Gauss-Legendre points (in xi, in s) that integrate the weak form exactly for basis (nx, ny).

    Highest degrees (the foundation term K_m phi phi dA in xi, the shear membrane term
    N_xy phi_x phi_y dA in s): 2 nx + 7 in xi and 4 ny + 8 in s; m points are exact to 2m - 1.
    """
    return nx + 4, 2 * ny + 5


# ---------------------------------------------------------------- symbols
xi, s = sp.symbols("xi s", real=True)
x, y = sp.symbols("x y", real=True)
b, c, t = sp.symbols("b c tan_beta", real=True)
# the nine products P^(a) R^(b) and the six derivatives (w, w_x, w_y, w_xx, w_yy, w_xy)
P = sp.symbols("P0:3", real=True)
R = sp.symbols("R0:3", real=True)
DERIVS = ("w", "w_x", "w_y", "w_xx", "w_yy", "w_xy")
dv = sp.symbols(" ".join(DERIVS), real=True)
PRODUCTS = [(i, j) for j in range(3) for i in range(3)]     # (a, b): P^(a) R^(b), a fastest
D_xx, D_yy, D_xy, D_ss = sp.symbols("D_xx D_yy D_xy D_ss", real=True)
N_x, N_y0, N_B, GAH, rhoV2 = sp.symbols("N_x N_y0 N_B GA_H rhoV2", real=True)
K_m, C_mV, p = sp.symbols("K_m C_mV p", real=True)
omega1, omega2 = sp.symbols("omega1 omega2", real=True)


def ybar_of(xx):
    """Eq (32) with (53): ybar(x) = c - tan(beta) x."""
    return c - t * xx


# ---------------------------------------------------------------- the chain rule
def _dx(e):
    """d/dx at fixed y of an expression in x, y and the symbols P_a(xi(x)), R_b(s(x, y))."""
    sx = sp.diff(y / ybar_of(x), x)
    out = sp.diff(e, x)
    for k in range(2):
        out += sp.diff(e, P[k]) * P[k + 1] * 2 / b + sp.diff(e, R[k]) * R[k + 1] * sx
    return out


def _dy(e):
    """d/dy at fixed x (s = y / ybar(x))."""
    out = sp.diff(e, y)
    for k in range(2):
        out += sp.diff(e, R[k]) * R[k + 1] / ybar_of(x)
    return out


def chain_matrix():
    """M (6 x 9): (w, w_x, w_y, w_xx, w_yy, w_xy) of phi = (ybar/c)^4 P(xi) R(s) as combinations of
    the products P^(a) R^(b) (order PRODUCTS), at the point (xi, s)."""
    phi = (ybar_of(x) / c) ** 4 * P[0] * R[0]
    ders = [phi, _dx(phi), _dy(phi), _dx(_dx(phi)), _dy(_dy(phi)), _dx(_dy(phi))]
    sub = {x: b * xi / 2}
    rows = []
    for e in ders:
        e = sp.expand(e)
        row = []
        for (ia, ib) in PRODUCTS:
            coef = e.coeff(P[ia]).coeff(R[ib])
            # the other P, R do not appear in this coefficient: each term is one product
            coef = coef.subs({q: 0 for q in P + R})
            coef = sp.factor(sp.cancel(coef.subs(y, ybar_of(x) * s).subs(sub)))
            row.append(coef)
        rows.append(row)
    # check: the products reproduce the derivative
    for e, row in zip(ders, rows):
        back = sum(cf * P[ia] * R[ib] for cf, (ia, ib) in zip(row, PRODUCTS))
        assert sp.simplify(sp.expand(e).subs(y, ybar_of(x) * s).subs(sub) - back) == 0
    return sp.Matrix(rows)


def end_mode():
    """The junction's end-slope mode (docs/model.md, "The contact belt's ends"): Phi = (y^2 - ybar^2)/(2 ybar)
    = ybar (s^2 - 1)/2, zero on the ends y = +-ybar(x) with the slope dPhi/dy = +-1 there, uniform
    across the width (the ring's rigid end section turns by the end slope as one).  Its six
    derivatives (w, w_x, w_y, w_xx, w_yy, w_xy) at (xi, s), by the same chain rule as the basis."""
    Phi = (y**2 - ybar_of(x) ** 2) / (2 * ybar_of(x))
    ders = [Phi, sp.diff(Phi, x), sp.diff(Phi, y), sp.diff(Phi, x, 2), sp.diff(Phi, y, 2), sp.diff(Phi, x, y)]
    sub = {x: b * xi / 2}
    return [sp.factor(sp.cancel(e.subs(y, ybar_of(x) * s).subs(sub))) for e in ders]


# ---------------------------------------------------------------- the energy and the virtual work
def energy_density():
    """U_b + U_N at a point, a quadratic form in the derivatives (w, w_x, .., w_xy) (x: the point's x)."""
    w, wx, wy, wxx, wyy, wxy = dv
    yb = ybar_of(x)
    N_xy = -GAH * (y - y**3 / (3 * yb**2))                  # eq (44)
    N_y = N_y0 + N_B * x                                     # eq (39)
    U_b = sp.Rational(1, 2) * (D_xx * wxx**2 + 2 * D_xy * wxx * wyy + D_yy * wyy**2 + 4 * D_ss * wxy**2)
    U_N = sp.Rational(1, 2) * (N_x * wx**2 + 2 * N_xy * wx * wy + (N_y - rhoV2) * wy**2)
    return U_b + U_N


def pressure_law():
    """q of (48) as a linear form: q = K_m (omega1 + omega2 x - w) + C_m V w_y."""
    w, wx, wy = dv[:3]
    return K_m * (omega1 + omega2 * x - w) + C_mV * wy


def point_law():
    """The weak form's integrand at a point, in the derivative vector d of the trial w and e of
    the test v:  e^T C d  - q(d) v + p v,  q(d) = g . d + K_m (omega1 + omega2 x).

    C = Hessian of the energy density in d (symmetric); g = dq/dd; the point's x and y in
    (xi, s) and the rule's weight factor dA/(dxi ds) = (b/2) ybar."""
    U = energy_density()
    C = sp.hessian(U, dv)
    q = pressure_law()
    g = [sp.diff(q, d_) for d_ in dv]
    sub = {x: b * xi / 2}
    yb = ybar_of(b * xi / 2)
    C = C.subs(y, ybar_of(x) * s).subs(sub)
    C = C.applyfunc(lambda e: sp.factor(sp.cancel(e)))
    xx = b * xi / 2
    jac = b / 2 * yb
    return C, g, xx, yb * s, jac


# ---------------------------------------------------------------- the 1-D bases
def legendre_rows(n, var):
    """P_0..P_(n-1) at var and their first and second derivatives, by the three-term recurrence
    (numerically stable to degree 15, unlike expanded monomials); var a SymPy or CasADi symbol
    (derive/functions.py generates the CasADi one: the recurrence stays a recurrence there)."""
    P0, P1, P2 = [1, var], [0, 1], [0, 0]
    for k in range(1, n - 1):
        P0.append(((2 * k + 1) * var * P0[k] - k * P0[k - 1]) / (k + 1))
        P1.append(P1[k - 1] + (2 * k + 1) * P0[k])
        P2.append(P2[k - 1] + (2 * k + 1) * P1[k])
    return P0[:n], P1[:n], P2[:n]


def x_shapes():
    """P_i(xi), P_i'(xi), P_i''(xi), i < NX_MAX."""
    return legendre_rows(NX_MAX, xi)


def y_shapes():
    """R_j(s) = (1 - s^2)^2 L_j(s) and its first two derivatives, j < NL."""
    L0, L1, L2 = legendre_rows(NL, s)
    B0 = (1 - s**2) ** 2
    B1, B2 = sp.diff(B0, s), sp.diff(B0, s, 2)
    return ([B0 * l for l in L0], [B1 * l + B0 * l1 for l, l1 in zip(L0, L1)],
            [B2 * l + 2 * B1 * l1 + B0 * l2 for l, l1, l2 in zip(L0, L1, L2)])


def gauss_legendre(n, digits=30):
    """Nodes and weights on [-1, 1] (SymPy, deterministic digits)."""
    from sympy.integrals.quadrature import gauss_legendre as gl
    xs, ws = gl(n, digits)
    return [sp.Float(v, 17) for v in xs], [sp.Float(v, 17) for v in ws]


def rules():
    """The Gauss-Legendre rules of 1 .. max points the bases up to (NX_MAX, NY_MAX) use, and the
    edge rule of the sidewall law (EDGE_POINTS)."""
    m = max(max(rule_points(NX_MAX, NY_MAX)), EDGE_POINTS)
    return {n: gauss_legendre(n) for n in range(1, m + 1)}


EDGE_POINTS = 20   # Gauss-Legendre points of the edge springs' integrals (smooth tanh law)


# ---------------------------------------------------------------- generated expressions
def functions():
    """The Gens of generated/belt_expr.py."""
    M = chain_matrix()
    C, g, xx, yy, jac = point_law()
    geo = [b, c, t]
    mat = [D_xx, D_yy, D_xy, D_ss, N_x, N_y0, N_B, GAH, rhoV2, K_m, C_mV]
    iu = [(i, j) for i in range(6) for j in range(i, 6)]
    return [
        Gen("belt_chain", "The chain matrix M (6 x 9, row-major): (w, w_x, w_y, w_xx, w_yy, w_xy) of "
            "phi = (ybar/c)^4 P(xi) R(s) from the products P^(a) R^(b), a fastest.", [xi, s] + geo,
            list(M), [f"M_{i}_{j}" for i in range(6) for j in range(9)]),
        Gen("belt_law", "The weak form's integrand at (xi, s): the energy's Hessian C (upper triangle, "
            "row-major), dq/d(w..w_xy) g, the point's x and dA/(dxi ds).", [xi, s] + geo + mat,
            [C[i, j] for i, j in iu] + g + [xx, yy, jac],
            [f"C_{i}_{j}" for i, j in iu] + [f"g_{k}" for k in range(6)] + ["x", "y", "jac"]),
        Gen("belt_end", "The junction's end-slope mode Phi = (y^2 - ybar^2)/(2 ybar): (w, w_x, w_y, w_xx, w_yy, "
            "w_xy) at (xi, s).", [xi, s] + geo, end_mode(), [f"end_{k}" for k in range(6)]),
        Gen("belt_coords", "The rule's coordinates of (x, y): xi = 2x/b, s = y/ybar(x) (32), (53).", [x, y] + geo,
            [2 * x / b, y / ybar_of(x)], ["xi", "s"]),
        edge_gen(),
    ]


def edge_gen():
    """The edge springs' work (49)-(52) on the even y-modes: E_k = (ybar_i/c)^4 ybar_i int_-1^1
    K_r(xi) xi R_2k(s) ds, xi = (ybar_i^2 - y^2)/(2a) + zeta, by EDGE_POINTS-point Gauss-Legendre
    (the odd modes' integrals vanish: the law is even in s).  The row of phi_ij gets
    0.5 cos(alpha) P_i(-+1) E_k."""
    from .ring import sidewall_radial, xi as xi_sym, K_r0, kappa_r, xi_s
    ybar_i, zeta, a = sp.Symbol("ybar_i", positive=True), sp.Symbol("zeta", real=True), sp.Symbol("a", positive=True)
    _, fxi, _ = sidewall_radial()
    nodes, weights = gauss_legendre(EDGE_POINTS)
    Rrow = y_shapes()[0]
    E = [0] * NY_MAX
    E_end = S0 = 0
    for sj, wj in zip(nodes, weights):
        fj = fxi.subs(xi_sym, (ybar_i**2 - (ybar_i * sj) ** 2) / (2 * a) + zeta)
        for k in range(NY_MAX):
            E[k] += wj * fj * Rrow[2 * k].subs(s, sj)
        E_end += wj * fj * (sj**2 - 1) / 2
        S0 += wj * fj
    scale = (ybar_i / c) ** 4 * ybar_i
    return Gen("belt_edge", f"Eqs (49)-(52) as boundary work: E_k = (ybar_i/c)^4 ybar_i int K_r(xi) xi R_2k(s) ds, "
               f"k < {NY_MAX}, on the junction's end mode E_end = ybar_i^2 int K_r(xi) xi (s^2 - 1)/2 ds, and "
               f"the edge's force S0 = ybar_i int K_r(xi) xi ds (as sidewall_integrals' S0, on the same nodes); "
               f"{EDGE_POINTS}-point Gauss-Legendre.", [ybar_i, zeta, a, K_r0, kappa_r, xi_s, c],
               [scale * e for e in E] + [ybar_i**2 * E_end, ybar_i * S0],
               [f"E_{k}" for k in range(NY_MAX)] + ["E_end", "S0"])
