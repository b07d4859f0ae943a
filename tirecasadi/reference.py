"""Independent NumPy/SciPy reference (oracle) of tirecasadi's *consistent* formulation.

This module re-implements, from docs/model.md ("Notation", "Equations", "Radial
sidewall spring", "Ring discretisation", "Contact belt and coupled solve") and the
paper, the discrete free-belt ring and the coupled contact-belt problem.  It shares
NO derived code with the project's SymPy/CasADi pipeline (derive/, generated/,
tirecasadi/ring.py, derive/contact.py, compiled.py): every row, coefficient and integral is
written out here by hand, so that agreement between the two is evidence of both.

Implementation choices that do not change the model:

* Ring rows are the paper's difference equations (9), (15), (16) with the stencil
  coefficients beta, nu, lambda, gammabar of (10), (17).  The residual evaluates
  them in the algebraically identical nested-difference form (e.g. beta-row =
  delta^6 v + alpha1 h^2 delta^4 v + alpha2,0 h^4 delta^2 v + alpha3 h^6 v) and in
  ``numpy.longdouble``, with the Newton iterate kept in long double, so that the
  ill-conditioned 7-point system (cond ~ 5e10) is solved to far below double
  round-off and the outputs zeta, F, T are smooth functions of theta0.  The Newton
  Jacobian is sparse, analytic, assembled in double from the beta/nu/lambda/gammabar
  coefficients (10), (17) and solved with scipy.sparse.linalg.spsolve.
* Contact-belt integrals (56), (60), (67)-(70) and the sidewall integrals S_i use
  Gauss-Legendre quadrature on the trapezoid (y = ybar(x) s), exact for the
  polynomial parts; the derivatives of wbar = f(x)(ybar^2 - y^2)^2 are exact
  (2-D polynomial algebra with numpy.polynomial.polynomial).

Units are SI throughout; camber in radians, speed in m/s.
"""
from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from numpy.polynomial import polynomial as npoly
from scipy.optimize import brentq, root
from scipy.sparse.linalg import spsolve

from .errors import InputError, SolveError
from .tire import Tire, load_tire

LD = np.longdouble
PI_LD = np.arccos(LD(-1))
RING_RESIDUAL_TOL = 1e-14      # max |row| / a at which a ring solve counts as converged
COUPLED_RESIDUAL_TOL = 1e-9    # max |scaled equation| of the nine coupled equations
THETA0_BRACKET = (0.03, 0.5)   # rad, bracket of the 1-D root of eq (57)


# ----------------------------------------------------------------------------------
# Sidewall law (docs/model.md "Radial sidewall spring")
# ----------------------------------------------------------------------------------

def _spring_params(tire: Tire, xi):
    """(K_r0, kappa_r, xi_s) in the precision of xi (long double for the ring residual)."""
    vals = (tire.K_r0, tire.kappa_r, tire.xi_s)
    return tuple(LD(v) for v in vals) if np.asarray(xi).dtype == LD else vals


def radial_spring_force(tire: Tire, xi):
    """f(xi) = K_r(xi) xi with the secant K_r = K_r0 (1 - kappa_r tanh(xi/xi_s))."""
    k0, kap, xs = _spring_params(tire, xi)
    return k0 * (1 - kap * np.tanh(xi / xs)) * xi


def radial_spring_tangent(tire: Tire, xi):
    """f'(xi) = K_r0 [1 - kappa_r (tanh t + t sech^2 t)], t = xi/xi_s."""
    k0, kap, xs = _spring_params(tire, xi)
    t = xi / xs
    return k0 * (1 - kap * (np.tanh(t) + t / np.cosh(t) ** 2))


def radial_spring_curvature(tire: Tire, xi):
    """f''(xi) = -(2 K_r0 kappa_r / xi_s) sech^2 t (1 - t tanh t) (Newton Jacobian only)."""
    t = np.asarray(xi, dtype=float) / tire.xi_s
    return -2 * tire.K_r0 * tire.kappa_r / tire.xi_s / np.cosh(t) ** 2 * (1 - t * np.tanh(t))


# ----------------------------------------------------------------------------------
# Free-belt ring: coefficients (3), (5), (7) and stencils (10), (17)
# ----------------------------------------------------------------------------------

def ring_coefficients(tire: Tire, speed: float) -> dict:
    """alpha1, alpha2,0, alpha3, c_r of (3) (consistent), delta1-4 of (5), gamma1 of (7); long double."""
    a, b, V = LD(tire.a), LD(tire.b), LD(speed)
    Dx, Dz, Gam = LD(tire.D_x), LD(tire.D_z), LD(tire.Gamma)
    Ny, rho, I_ = LD(tire.N_y), LD(tire.rho), LD(tire.I)
    tension = Ny * a**2 * b / Dx               # N_y a^2 b / D_x
    inertia = rho * a**2 * b * V**2 / Dx       # rho a^4 b Omega^2 / D_x, Omega = V/a
    # the twist's stiffness: torsion + the tension's Wagner term - the transported rotary inertia
    Ge = Gam + Ny * b**3 / 12 - I_ * V**2       # I = rho b^3/12 unless overridden
    return {
        "alpha1": 2 - tension + inertia,
        "alpha20": 1 - tension + 2 * inertia,  # consistent +2 (paper prints -6); no K_r term
        "alpha3": inertia - LD(tire.K_t) * a**4 / Dx,
        "c_r": a**4 / Dx,
        "delta1": -Ny * b * a**2 / Dz - Ge / Dz + rho * a**2 * b * V**2 / Dz,
        "delta2": LD(tire.K_s) * a**4 / Dz,
        "delta3": a + a * Ge / Dz,
        "delta4": -LD(tire.p) * a**4 * b / Dz,
        # (7) derived from the energy: torsion resists twist, gamma1 = minus the printed one
        # (docs/model.md, "Torsion in (6)")
        "gamma1": -Ge * a / (Ge + Dz),
        "gamma2_K": a**3 * b**2 / (4 * (Ge + Dz)),   # gamma2 = gamma2_0 + gamma2_K * K
        "gamma2_0": Dz * a / (Ge + Dz),
        "Gamma_e": Ge,
    }


def gamma2(coef: dict, K):
    """gamma2 = (D_z + K a^2 b^2/4) a / (Gamma + D_z) of (7), K = f'(xi_k) (consistent)."""
    return coef["gamma2_0"] + coef["gamma2_K"] * K


def stencil_coefficients(coef: dict, h: float) -> dict:
    """beta1..beta5 of (10) with alpha2 -> alpha2,0, and nu1, nu2, lambda1, lambda2 of (17) (double)."""
    a1, a2, a3 = float(coef["alpha1"]), float(coef["alpha20"]), float(coef["alpha3"])
    d1, d2, d3, d4 = (float(coef[k]) for k in ("delta1", "delta2", "delta3", "delta4"))
    h2, h4, h6 = h**2, h**4, h**6
    return {
        "beta1": -6 + a1 * h2,
        "beta2": 15 - 4 * a1 * h2 + a2 * h4,
        "beta3": -20 + 6 * a1 * h2 - 2 * a2 * h4 + a3 * h6,
        "beta4": 15 - 4 * a1 * h2 + a2 * h4,
        "beta5": -6 + a1 * h2,
        "nu1": d1 * h2 - 4,
        "nu2": 6 - 2 * d1 * h2 + d2 * h4,
        "lambda1": d3 * h2,
        "lambda2": d4 * h4 - 2 * d3 * h2,
    }


# ----------------------------------------------------------------------------------
# Free-belt ring: unknowns, ghost nodes (11), (18), (19), residual and Jacobian
# ----------------------------------------------------------------------------------

class _RingGrid:
    """Unknowns v_{-3..n-1}, u_{-2..n}, phi_{-1..n}; ghosts v_n = 0, v_{n+k} = -v_{n-k},
    u_{n+k} = u_{n-k}, phi_{n+k} = phi_{n-k} (apex symmetry (11), (18), (19))."""

    def __init__(self, n: int):
        if n < 4:
            raise InputError("nodes", f"need at least 4 intervals, got {n}")
        self.n = n
        self.nv, self.nu, self.nphi = n + 3, n + 3, n + 2
        self.size = self.nv + self.nu + self.nphi
        # extended arrays: v on nodes -3..n+3, u on -2..n+2, phi on -1..n+1
        self.nve, self.nue, self.nphie = n + 7, n + 5, n + 3
        self.ou, self.ophi = self.nve, self.nve + self.nue   # offsets in the extended vector
        self.ghost = self._ghost_map()

    def split(self, x):
        n = self.n
        return x[: n + 3], x[n + 3: 2 * n + 6], x[2 * n + 6:]

    def extend(self, x):
        """(v_ext, u_ext, phi_ext) with the apex reflections applied."""
        n = self.n
        v, u, ph = self.split(x)
        zero = np.zeros(1, dtype=x.dtype)
        v_ext = np.concatenate([v, zero, -v[n: n + 3][::-1]])       # v_n = 0, v_{n+k} = -v_{n-k}
        u_ext = np.concatenate([u, u[n: n + 2][::-1]])              # u_{n+k} = u_{n-k}
        ph_ext = np.concatenate([ph, ph[n: n + 1]])                 # phi_{n+1} = phi_{n-1}
        return v_ext, u_ext, ph_ext

    def _ghost_map(self):
        """Sparse P with X_ext = P x (the same reflections as `extend`)."""
        n = self.n
        rows, cols, vals = [], [], []
        for i in range(n + 3):                      # v_{-3..n-1}
            rows.append(i), cols.append(i), vals.append(1.0)
        for m in range(1, 4):                       # v_{n+m} = -v_{n-m}; v_ext index of v_i is i+3
            rows.append(n + m + 3), cols.append(n - m + 3), vals.append(-1.0)
        for i in range(n + 3):                      # u_{-2..n}
            rows.append(self.ou + i), cols.append(self.nv + i), vals.append(1.0)
        for m in range(1, 3):
            rows.append(self.ou + n + m + 2), cols.append(self.nv + n - m + 2), vals.append(1.0)
        for i in range(n + 2):                      # phi_{-1..n}
            rows.append(self.ophi + i), cols.append(self.nv + self.nu + i), vals.append(1.0)
        rows.append(self.ophi + n + 2), cols.append(self.nv + self.nu + n), vals.append(1.0)
        shape = (self.nve + self.nue + self.nphie, self.size)
        return sp.csr_matrix((vals, (rows, cols)), shape=shape)

    # positions in the extended vector
    def pv(self, k):
        return np.asarray(k) + 3

    def pu(self, k):
        return self.ou + np.asarray(k) + 2

    def pphi(self, k):
        return self.ophi + np.asarray(k) + 1


def _ring_setup(tire: Tire, theta0: float, camber: float, speed: float, n: int) -> dict:
    t0 = LD(theta0)
    h = (PI_LD - t0) / n
    return {"tire": tire, "grid": _RingGrid(n), "theta0": t0, "h": h, "alpha": LD(camber),
            "coef": ring_coefficients(tire, speed), "a": LD(tire.a)}


def _contact_end_zeta(s: dict, v_ext):
    """zeta = v_0 sin theta0 + w_0 cos theta0, w_0 = (v_1 - v_{-1})/(2h) (docs: zeta at the end)."""
    t0, h = s["theta0"], s["h"]
    return v_ext[3] * np.sin(t0) + (v_ext[4] - v_ext[2]) / (2 * h) * np.cos(t0)


def ring_residual(s: dict, x):
    """Rows of the discrete ring, each divided by a: (9) k=0..n-1, (12), (13), (14),
    (15) and (16) k=0..n, (20), (21), u'(theta0) = theta0 (u''(theta0) + a phi(theta0))."""
    tire, g, n, h, t0 = s["tire"], s["grid"], s["grid"].n, s["h"], s["theta0"]
    c, a, alpha = s["coef"], s["a"], s["alpha"]
    v_ext, u_ext, ph_ext = g.extend(x)
    h2, h4, h6 = h**2, h**4, h**6
    # (9) with (10): delta^6 v + alpha1 h^2 delta^4 v + alpha2,0 h^4 delta^2 v + alpha3 h^6 v
    #     + h^5 c_r [f(w_{k+1/2}) - f(w_{k-1/2})],  w_{k+1/2} = (v_{k+1} - v_k)/h
    fw = radial_spring_force(tire, np.diff(v_ext) / h)
    r_in = (np.diff(v_ext, 6)[:n] + c["alpha1"] * h2 * np.diff(v_ext, 4)[1: n + 1]
            + c["alpha20"] * h4 * np.diff(v_ext, 2)[2: n + 2] + c["alpha3"] * h6 * v_ext[3: n + 3]
            + h**5 * c["c_r"] * (fw[3: n + 3] - fw[2: n + 2]))
    vm2, vm1, v0, v1, v2 = v_ext[1:6]
    r12 = (v1 - 2 * v0 + vm1) + h2 * v0 + a * t0 * h2
    r13 = (v2 - 2 * v1 + 2 * vm1 - vm2) + h2 * (v1 - vm1)
    r14 = -(v1 - vm1) * np.sin(t0) + 2 * h * v0 * np.cos(t0) - 2 * h * a * (t0 - np.sin(t0))
    # (15), (16) at k = 0..n with nu, lambda, gammabar of (17); K = f'(xi_k) at node k
    xi = (v_ext[4: n + 5] - v_ext[2: n + 3]) / (2 * h)
    g2 = gamma2(c, radial_spring_tangent(tire, xi))
    d2u, d2p = np.diff(u_ext, 2)[1: n + 2], np.diff(ph_ext, 2)[: n + 1]
    uk, pk = u_ext[2: n + 3], ph_ext[1: n + 2]
    r15 = (np.diff(u_ext, 4)[: n + 1] + c["delta1"] * h2 * d2u + c["delta2"] * h4 * uk
           + c["delta3"] * h2 * d2p + c["delta4"] * h4 * pk)
    r16 = d2u + c["gamma1"] * d2p + g2 * h2 * pk
    zeta = _contact_end_zeta(s, v_ext)
    um1, u0, u1 = u_ext[1:4]
    r20 = a * (ph_ext[1] + alpha)
    r21 = u0 - (a * (1 - np.cos(t0)) + zeta) * np.tan(alpha)
    # the third end condition, continuity with the contact belt: u' = theta0 (u'' + a phi) (times 2h)
    r22 = (u1 - um1) - 2 * t0 * (u1 - 2 * u0 + um1) / h - 2 * h * t0 * a * ph_ext[1]
    rows = np.concatenate([r_in, [r12, r13, r14], r15, r16, [r20, r21, r22]])
    return rows / a


def ring_jacobian(s: dict, x) -> sp.csc_matrix:
    """Analytic sparse Jacobian of `ring_residual` from the beta, nu, lambda, gammabar of (10), (17)."""
    tire, g, n = s["tire"], s["grid"], s["grid"].n
    h, t0, c = float(s["h"]), float(s["theta0"]), s["coef"]
    a, alpha = float(s["a"]), float(s["alpha"])
    st = stencil_coefficients(c, h)
    c_r = float(c["c_r"])
    v_ext, u_ext, ph_ext = (e.astype(float) for e in g.extend(x))
    R, C, Vv = [], [], []

    def add(rows, cols, vals):
        rows, cols, vals = np.broadcast_arrays(np.atleast_1d(rows), np.atleast_1d(cols),
                                               np.atleast_1d(np.asarray(vals, dtype=float)))
        R.append(rows.ravel()), C.append(cols.ravel()), Vv.append(vals.ravel())

    k = np.arange(n)                                   # in-plane rows (9)
    fp = radial_spring_tangent(tire, np.diff(v_ext) / h)
    fpp, fpm = fp[k + 3], fp[k + 2]                    # f'(w_{k+1/2}), f'(w_{k-1/2})
    beta = {3: 1.0, 2: st["beta1"], 1: st["beta2"], 0: st["beta3"], -1: st["beta4"],
            -2: st["beta5"], -3: 1.0}
    spring = {1: h**4 * c_r * fpp, 0: -h**4 * c_r * (fpp + fpm), -1: h**4 * c_r * fpm}
    for j, bj in beta.items():
        add(k, g.pv(k + j), bj + spring.get(j, 0.0))
    hh = h * h                                         # end rows (12), (13), (14)
    add(n, g.pv([1, 0, -1]), [1.0, hh - 2, 1.0])
    add(n + 1, g.pv([2, 1, -1, -2]), [1.0, -(2 - hh), 2 - hh, -1.0])
    add(n + 2, g.pv([1, 0, -1]), [-math.sin(t0), 2 * h * math.cos(t0), math.sin(t0)])
    k = np.arange(n + 1)                               # (15)
    r15 = n + 3 + k
    for j, cj in {2: 1.0, 1: st["nu1"], 0: st["nu2"], -1: st["nu1"], -2: 1.0}.items():
        add(r15, g.pu(k + j), cj)
    for j, cj in {1: st["lambda1"], 0: st["lambda2"], -1: st["lambda1"]}.items():
        add(r15, g.pphi(k + j), cj)
    r16 = n + 3 + (n + 1) + k                          # (16), gammabar_1k = gamma2_k h^2 - 2 gamma1
    xi = (v_ext[k + 4] - v_ext[k + 2]) / (2 * h)
    g1 = float(c["gamma1"])
    g2 = float(c["gamma2_0"]) + float(c["gamma2_K"]) * radial_spring_tangent(tire, xi)
    for j, cj in {1: 1.0, 0: -2.0, -1: 1.0}.items():
        add(r16, g.pu(k + j), cj)
    add(r16, g.pphi(k + 1), g1), add(r16, g.pphi(k - 1), g1)
    add(r16, g.pphi(k), g2 * hh - 2 * g1)
    dg2 = hh * ph_ext[k + 1] * float(c["gamma2_K"]) * radial_spring_curvature(tire, xi) / (2 * h)
    add(r16, g.pv(k + 1), dg2), add(r16, g.pv(k - 1), -dg2)
    base = 3 * n + 5                                   # (20), (21), continuity
    ta = math.tan(alpha)
    add(base, g.pphi(0), a)
    add(base + 1, g.pu(0), 1.0)
    add(base + 1, g.pv([0, 1, -1]), [-ta * math.sin(t0), -ta * math.cos(t0) / (2 * h),
                                     ta * math.cos(t0) / (2 * h)])
    add(base + 2, g.pu([1, 0, -1]), [1.0 - 2 * t0 / h, 4 * t0 / h, -1.0 - 2 * t0 / h])
    add(base + 2, g.pphi(0), -2 * h * t0 * a)
    J_ext = sp.csr_matrix((np.concatenate(Vv), (np.concatenate(R), np.concatenate(C))),
                          shape=(g.size, g.ghost.shape[0]))
    return (J_ext @ g.ghost / a).tocsc()


def _ring_outputs(s: dict, x) -> dict:
    """F (shear), T (24), M (23) and zeta at the contact end (docs: Ring discretisation, Outputs)."""
    tire, g, n, h, t0 = s["tire"], s["grid"], s["grid"].n, s["h"], s["theta0"]
    c, a = s["coef"], s["a"]
    v_ext, u_ext, ph_ext = g.extend(x)
    vm2, vm1, v0, v1, v2 = v_ext[1:6]
    shear = LD(tire.D_x) / a**3 * ((v2 - 4 * v1 + 6 * v0 - 4 * vm1 + vm2) / h**4
                                   + (v1 - 2 * v0 + vm1) / h**2)
    phm1, ph0, ph1 = ph_ext[0:3]
    um1, u1 = u_ext[1], u_ext[3]
    torque = c["Gamma_e"] / (2 * a * h) * (ph1 - phm1 - (u1 - um1) / a)
    xi0 = (v1 - vm1) / (2 * h)
    g2_0 = gamma2(c, radial_spring_tangent(tire, xi0))
    moment = LD(tire.D_z) / a**2 * (c["gamma1"] * (ph1 - 2 * ph0 + phm1) / h**2 + (g2_0 - a) * ph0)
    nodes = np.arange(n + 1)
    return {
        "theta": (t0 + nodes * h).astype(float),
        "v": v_ext[3: n + 4].astype(float),
        "w": ((v_ext[4: n + 5] - v_ext[2: n + 3]) / (2 * h)).astype(float),
        "u": u_ext[2: n + 3].astype(float),
        "phi": ph_ext[1: n + 2].astype(float),
        "zeta": float(_contact_end_zeta(s, v_ext)),
        "shear": float(shear),
        "torque": float(torque),
        "moment": float(moment),
    }


def solve_ring_reference(tire: Tire, theta0: float, camber: float, speed: float,
                         nodes: int = 240) -> dict:
    """Discrete free belt on [theta0, pi] (eqs 1-24, consistent), solved by sparse Newton."""
    s = _ring_setup(tire, theta0, camber, speed, int(nodes))
    g = s["grid"]
    x = np.zeros(g.size, dtype=LD)
    r = ring_residual(s, x)
    rn = float(np.max(np.abs(r)))
    iterations = 0
    for iterations in range(1, 51):
        dx = spsolve(ring_jacobian(s, x), -r.astype(float))
        x_new = x + dx.astype(LD)
        r_new = ring_residual(s, x_new)
        rn_new = float(np.max(np.abs(r_new)))
        if not rn_new < rn:                            # residual stopped decreasing
            break
        x, r, rn = x_new, r_new, rn_new
        if np.max(np.abs(dx)) <= 1e-14 * float(np.max(np.abs(x))):
            break
    if not rn <= RING_RESIDUAL_TOL:
        raise SolveError("reference ring Newton", rn, RING_RESIDUAL_TOL,
                         {"theta0": float(theta0), "camber": float(camber), "speed": float(speed)})
    out = _ring_outputs(s, x)
    out.update(residual_norm=rn, iterations=iterations, nodes=g.n, h=float(s["h"]),
               theta0=float(theta0), camber=float(camber), speed=float(speed),
               coefficients={k: float(v) for k, v in s["coef"].items()})
    return out


# ----------------------------------------------------------------------------------
# Contact belt (sections 4-8, docs "Contact belt and coupled solve")
# ----------------------------------------------------------------------------------

def _polymul2d(A, B):
    """Product of two 2-D power-series coefficient arrays c[i, j] x^i y^j."""
    out = np.zeros((A.shape[0] + B.shape[0] - 1, A.shape[1] + B.shape[1] - 1))
    for i, j in np.ndindex(A.shape):
        if A[i, j] != 0.0:
            out[i: i + B.shape[0], j: j + B.shape[1]] += A[i, j] * B
    return out


def _d(C, nx=0, ny=0):
    """Exact partial derivative d^{nx+ny}/dx^nx dy^ny of a 2-D coefficient array."""
    if nx:
        C = npoly.polyder(C, nx, axis=0)
    if ny:
        C = npoly.polyder(C, ny, axis=1)
    return C if C.size else np.zeros((1, 1))


def belt_membrane_stiffness(tire: Tire) -> float:
    """h E_y [N/m] of the belt package by lamination theory in matrix form: each ply's
    stiffness Q rotated by T(+-alpha0) (Q_bar = T^-1 Q T^-T), A = sum h_k Q_bar_k, the carcass
    ply's widthwise S_k added, N_x = N_xy = 0: h E_y = 1 / (A^-1)_yy.  Ply constants by the
    rule of mixtures and Halpin-Tsai (nu_cord = 0.3, nu_rubber = 0.5, G_rubber = E_m / 3)."""
    Ec, Em, h = tire.E_c, tire.E_m, tire.h
    V = tire.n_c * tire.A_c / (h / 2)
    E1 = Ec * V + Em * (1 - V)
    r = Ec / Em
    E2 = Em * (1 + 2 * V * (r - 1) / (r + 2)) / (1 - V * (r - 1) / (r + 2))
    Gm, Gc = Em / 3, Ec / 2.6
    e6 = (Gc / Gm - 1) / (Gc / Gm + 1)
    G12 = Gm * (1 + e6 * V) / (1 - e6 * V)
    nu12 = 0.3 * V + 0.5 * (1 - V)
    S = np.array([[1 / E1, -nu12 / E1, 0], [-nu12 / E1, 1 / E2, 0], [0, 0, 1 / G12]])  # ply compliance
    Q = np.linalg.inv(S)
    A = np.zeros((3, 3))
    for ang in (tire.alpha0, -tire.alpha0):   # the cords at ang to the circumferential axis (index 0 = y)
        c, s_ = math.cos(ang), math.sin(ang)
        T = np.array([[c * c, s_ * s_, 2 * c * s_], [s_ * s_, c * c, -2 * c * s_], [-c * s_, c * s_, c * c - s_ * s_]])
        Tinv = np.linalg.inv(T)
        A += h / 2 * Tinv @ Q @ Tinv.T     # stress transform for the engineering-shear Q (Reuter R folded in)
    A[1, 1] += tire.S_k                      # index 1 = x (widthwise): the radial carcass cords
    return float(1.0 / np.linalg.inv(A)[0, 0])


def buckling_ratio(tire: Tire, c: float, tb: float, N_B: float, n: int = 33) -> float:
    """max over n points of x of -N_y(x) / N_cr(ybar(x)); N_cr by the Rayleigh quotient of the
    single-hump mode (ybar^2 - y^2)^2 along y, integrated here by Gauss-Legendre."""
    s, w = np.polynomial.legendre.leggauss(12)
    out = -np.inf
    for x in np.linspace(-tire.b / 2, tire.b / 2, n):
        yb = max(c - tb * x, 1e-6 * tire.b)
        y = yb * s
        m, m1, m2 = (yb**2 - y**2) ** 2, -4 * y * (yb**2 - y**2), -4 * yb**2 + 12 * y**2
        Ncr = (tire.D_yy * np.sum(w * m2**2) + tire.K_m * np.sum(w * m**2)) / np.sum(w * m1**2)
        out = max(out, -(tire.N_y + N_B * x) / Ncr)
    return float(out)


def contact_geometry(tire: Tire, theta0: float, camber: float, moment: float) -> dict:
    """c = a theta0, tan(beta) = tan(alpha)/theta0 (27), ybar1,2 (53); the contact belt's in-plane
    bending from the free belt's moment M (23) at its end (docs/model.md, "The contact belt's
    ends"): N_B = 12 M / b^3 and the tread's A = M c^2 / (2 D_z) of the rolling brush."""
    a, b = tire.a, tire.b
    c = a * theta0
    tb = math.tan(camber) / theta0
    y1, y2 = c + b / 2 * tb, c - b / 2 * tb
    s1 = max(y1, y2) / a   # theta1 of (28) on the longer (front) side: mirror-symmetric in camber
    cos1 = math.sqrt(1 - s1 * s1)
    A = moment * c * c / (2 * tire.D_z)        # the tread's deflection: the belt's middle line at -M/D_z
    return {"c": c, "tan_beta": tb, "beta": math.atan(tb), "ybar1": y1, "ybar2": y2,
            "sin_theta1": s1, "cos_theta1": cos1, "A": A, "N_B": 12 * moment / b**3}


def ybar_squared_minus_y2(c: float, tb: float):
    """(ybar(x)^2 - y^2) as a 2-D coefficient array, ybar = c - x tan(beta) (32)."""
    G = np.zeros((3, 3))
    G[0, 0], G[1, 0], G[2, 0], G[0, 2] = c * c, -2 * c * tb, tb * tb, -1.0
    return G


def wbar_coefficients(coeffs, c: float, tb: float):
    """wbar = f(x) (ybar^2 - y^2)^2 (61), f = sum a_k x^k (63), as a 2-D coefficient array."""
    G = ybar_squared_minus_y2(c, tb)
    f = np.asarray(coeffs, dtype=float).reshape(-1, 1)
    return _polymul2d(f, _polymul2d(G, G))


class _ContactProblem:
    """The nine equations of docs "Contact belt and coupled solve" at fixed load, camber, speed."""

    def __init__(self, tire: Tire, load: float, camber: float, speed: float, nodes: int,
                 quad=(20, 20, 40)):
        self.tire, self.W, self.alpha = tire, float(load), float(camber)
        self.V, self.nodes = float(speed), int(nodes)
        self.gx, self.gs, self.ge = (np.polynomial.legendre.leggauss(m) for m in quad)
        self._ring_cache = {}
        b = tire.b
        hb = b / 2
        # equation scales: (67), (69) by p (b/2)^6; (68), (70) by p (b/2)^7; (56), (57) by W; (60) by W b
        p = tire.p
        self.eq_scale = np.array([p * hb**6, p * hb**7, p * hb**6, p * hb**6, p * hb**7, p * hb**7,
                                  self.W, self.W, self.W * b])
        # unknown scales: ahat_k = a_k (b/2)^k a^3, omega1/a, omega2, theta0
        self.x_scale = np.array([hb**-k / tire.a**3 for k in range(6)] + [tire.a, 1.0, 1.0])

    # -- ring ------------------------------------------------------------------------
    def ring(self, theta0: float) -> dict:
        key = float(theta0)
        if key not in self._ring_cache:
            self._ring_cache[key] = solve_ring_reference(self.tire, key, self.alpha, self.V,
                                                         self.nodes)
        return self._ring_cache[key]

    # -- sidewall (51), (52), (57) ----------------------------------------------------
    def sidewall(self, ybar_i: float, zeta: float):
        """(S_i, spring term of (69)) = 1/2 cos(alpha) int K_r(xi_i) xi_i (1, rho1) dy, xi_i of (51), (52)."""
        if ybar_i <= 0.0:
            return 0.0, 0.0
        t, w = self.ge
        y, wy = ybar_i * t, ybar_i * w
        xi = (ybar_i**2 - y**2) / (2 * self.tire.a) + zeta
        force = 0.5 * math.cos(self.alpha) * radial_spring_force(self.tire, xi)
        return float(wy @ force), float(wy @ (force * (ybar_i**2 - y**2) ** 2))

    def g57(self, theta0: float) -> float:
        """Equation 8, (57): 2 p b c + 2 F + S1 + S2 - W (depends on theta0 only)."""
        tire = self.tire
        ring = self.ring(theta0)
        geo = contact_geometry(tire, theta0, self.alpha, ring["moment"])
        S1, _ = self.sidewall(geo["ybar1"], ring["zeta"])
        S2, _ = self.sidewall(geo["ybar2"], ring["zeta"])
        return 2 * tire.p * tire.b * geo["c"] + 2 * ring["shear"] + S1 + S2 - self.W

    # -- all nine equations -----------------------------------------------------------
    def equations(self, theta0: float, coeffs, omega1: float, omega2: float) -> np.ndarray:
        """Residuals of (67), (68), (69) x2, (70) x2, (56), (57), (60), unscaled (SI)."""
        tire, V, alpha = self.tire, self.V, self.alpha
        b, p = tire.b, tire.p
        ring = self.ring(theta0)
        geo = contact_geometry(tire, theta0, alpha, ring["moment"])
        c, tb, y1, y2 = geo["c"], geo["tan_beta"], geo["ybar1"], geo["ybar2"]
        Cw = wbar_coefficients(coeffs, c, tb)
        # quadrature on the trapezoid: x = (b/2) t, y = ybar(x) s
        (tx, wx), (ts, ws) = self.gx, self.gs
        x = b / 2 * tx
        yb = c - x * tb
        X, S = np.meshgrid(x, ts, indexing="ij")
        YB = yb[:, None] * np.ones_like(S)
        Y = YB * S
        WT = (b / 2 * wx)[:, None] * ws[None, :] * YB
        ev = lambda C: npoly.polyval2d(X, Y, C)       # noqa: E731
        w = ev(Cw)
        w_y, w_xx, w_yy, w_xy = ev(_d(Cw, 0, 1)), ev(_d(Cw, 2, 0)), ev(_d(Cw, 0, 2)), ev(_d(Cw, 1, 1))
        w_xxxx, w_xxyy, w_yyyy = ev(_d(Cw, 4, 0)), ev(_d(Cw, 2, 2)), ev(_d(Cw, 0, 4))
        q = tire.K_m * (omega1 + omega2 * X - w) + tire.C_m * V * w_y           # (45)-(48)
        N_x = tire.N_x                                                           # (38)
        N_y = tire.N_y + geo["N_B"] * X                                          # (39)
        # (44) with the brush's load on the belt, S_x = -(G A/H)(1 - y^2/ybar^2) along +x (the
        # tread holds the belt, bent towards +x, back): N_xy = -int_0^y S_x dy
        N_xy = (tire.G * geo["A"] / tire.H) * (Y - Y**3 / (3 * YB**2))
        e = (tire.D_xx * w_xxxx + 2 * (tire.D_xy + 2 * tire.D_ss) * w_xxyy + tire.D_yy * w_yyyy
             + p + tire.rho * V**2 * w_yy - q - N_x * w_xx - N_y * w_yy - 2 * N_xy * w_xy)  # (71)
        rho1 = (YB**2 - Y**2) ** 2                                               # (65)
        E67 = np.sum(WT * e * rho1)
        E68 = np.sum(WT * e * X * rho1)                                          # (66)
        # edges x = -b/2 (side 1, ybar1) and x = +b/2 (side 2, ybar2): (69), (70) with (49), (50)
        zeta = ring["zeta"]
        edge = []
        for xe, ye in ((-b / 2, y1), (b / 2, y2)):
            te, we = self.ge
            yy, wy = ye * te, ye * we
            xx = np.full_like(yy, xe)
            evl = lambda C: npoly.polyval2d(xx, yy, C)   # noqa: E731, B023
            r1 = (ye**2 - yy**2) ** 2
            Qx = (tire.D_xy + 2 * tire.D_ss) * evl(_d(Cw, 1, 2)) + tire.D_xx * evl(_d(Cw, 3, 0))
            Mx = tire.D_xx * evl(_d(Cw, 2, 0)) + tire.D_xy * evl(_d(Cw, 0, 2))
            S_i, spring_i = self.sidewall(ye, zeta)
            edge.append((float(wy @ (Qx * r1)), float(wy @ (Mx * r1)), S_i, spring_i))
        (Q1, M1, S1, K1), (Q2, M2, S2, K2) = edge
        E69a = Q1 + K1                                                           # (49): Q_x1 = -1/2 K_r xi_1
        E69b = Q2 - K2                                                           # (50): Q_x2 = +1/2 K_r xi_2
        E56 = np.sum(WT * q) - self.W
        E57 = 2 * p * b * c + 2 * ring["shear"] + S1 + S2 - self.W
        # (60) derived: +2T, the free belt on both contact ends in the sense of +phi (docs/model.md, 60)
        E60 = np.sum(WT * X * (q - p)) + b / 2 * (S1 - S2) + 2 * ring["torque"]
        return np.array([E67, E68, E69a, E69b, M1, M2, E56, E57, E60], dtype=float)

    # -- scaled form -------------------------------------------------------------------
    def unpack(self, xhat):
        x = np.asarray(xhat, dtype=float) * self.x_scale
        return x[8], x[:6], x[6], x[7]

    def pack(self, theta0, coeffs, omega1, omega2):
        return np.concatenate([coeffs, [omega1, omega2, theta0]]) / self.x_scale

    def scaled_equations(self, xhat) -> np.ndarray:
        theta0, coeffs, om1, om2 = self.unpack(xhat)
        return self.equations(theta0, coeffs, om1, om2) / self.eq_scale

    def linear_solve(self, theta0: float):
        """For fixed theta0, equations 1-7 and 9 are linear in (a0..a5, omega1, omega2): solve them."""
        rows = [0, 1, 2, 3, 4, 5, 6, 8]
        zhat0 = np.zeros(8)

        def f(zhat):
            return self.scaled_equations(np.concatenate([zhat, [theta0]]))[rows]

        r0 = f(zhat0)
        A = np.column_stack([f(np.eye(8)[j]) - r0 for j in range(8)])
        zhat = np.linalg.solve(A, -r0)
        zhat = zhat + np.linalg.solve(A, -f(zhat))       # one refinement step
        return np.concatenate([zhat, [theta0]])


def solve_reference(tire: Tire, load: float, camber: float, speed: float, nodes: int = 240,
                    polish: bool = True, theta0_min: float | None = None) -> dict:
    """Coupled contact belt + free belt (eqs 25-73, consistent): theta0, omega1, omega2, a0..a5.
    theta0_min: the bracket's lower end (default THETA0_BRACKET's; tc.solve passes the ring table's)."""
    prob = _ContactProblem(tire, load, camber, speed, nodes)
    a, b = tire.a, tire.b
    # both shoulders touch only if ybar_short = a theta0 - (b/2)|tan(alpha)|/theta0 > 0
    theta_touch = math.sqrt(b * abs(math.tan(camber)) / (2 * a))
    th_min = THETA0_BRACKET[0] if theta0_min is None else theta0_min
    lo, hi = max(th_min, theta_touch * (1 + 1e-9)), THETA0_BRACKET[1]
    g_lo, g_hi = prob.g57(lo), prob.g57(hi)
    if g_lo >= 0:
        if lo > th_min:
            raise InputError("load", f"{load:.6g} N is too small for both shoulders to touch at "
                             f"camber {math.degrees(camber):.3g} deg: eq (57) is balanced before the "
                             f"short side (ybar2 = c - (b/2) tan(beta) for camber > 0, ybar1 for "
                             f"camber < 0) becomes positive, at theta0 = {theta_touch:.4g} rad "
                             f"(needs load > {load + g_lo:.6g} N)")
        raise InputError("load", f"{load:.6g} N is below the range of theta0 >= {lo} rad")
    if g_hi <= 0:
        raise InputError("load", f"{load:.6g} N needs theta0 > {hi} rad (outside the model's range)")
    theta0_b = brentq(prob.g57, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps, maxiter=200)
    x_staged = prob.linear_solve(theta0_b)
    r_staged = prob.scaled_equations(x_staged)
    x_final, r_final, polish_info = x_staged, r_staged, None
    if polish:
        sol = root(prob.scaled_equations, x_staged, method="hybr", options={"xtol": 1e-13})
        r_pol = prob.scaled_equations(sol.x)
        polish_info = {"success": bool(sol.success), "message": str(sol.message), "nfev": int(sol.nfev),
                       "residual_norm": float(np.max(np.abs(r_pol))),
                       "max_rel_change": float(np.max(np.abs(sol.x - x_staged))
                                               / np.max(np.abs(x_staged)))}
        if np.max(np.abs(r_pol)) <= np.max(np.abs(r_staged)):
            x_final, r_final = sol.x, r_pol
    return _result(prob, x_final, r_final, x_staged, r_staged, polish_info)


def _result(prob: _ContactProblem, xhat, r, x_staged, r_staged, polish_info) -> dict:
    """Outputs: geometry (27), (53), deflection (28), camber thrust (35), pressure (48)."""
    tire, alpha = prob.tire, prob.alpha
    theta0, coeffs, om1, om2 = prob.unpack(xhat)
    ring = prob.ring(theta0)
    geo = contact_geometry(tire, theta0, alpha, ring["moment"])
    for side in ("ybar1", "ybar2"):
        if geo[side] <= 0:
            raise InputError("load", f"{side} = {geo[side]:.4g} m <= 0: load {prob.W:.6g} N is too "
                             f"small for both shoulders to touch at camber {math.degrees(alpha):.3g} deg")
    s1, cos1 = geo["sin_theta1"], geo["cos_theta1"]
    deflection = (tire.a * s1 * s1 / (1 + cos1) + ring["zeta"]) * math.cos(alpha)     # (28)
    camber_thrust = 4 / 3 * tire.G * geo["A"] / tire.H * tire.b * geo["c"]           # (35)
    # the brush at a slip angle: (G/H) int 2 ybar^2 dx, ybar = c - x tan(beta) over [-b/2, b/2]
    cornering = 2 * tire.G / tire.H * (tire.b * geo["c"]**2 + geo["tan_beta"]**2 * tire.b**3 / 12)
    pressure = make_pressure(tire, coeffs, om1, om2, geo["c"], geo["tan_beta"], prob.V)
    th_s, co_s, o1_s, o2_s = prob.unpack(x_staged)
    return {
        "theta0": theta0, "omega1": om1, "omega2": om2, "coefficients": np.asarray(coeffs),
        "ybar1": geo["ybar1"], "ybar2": geo["ybar2"], "beta": geo["beta"], "c": geo["c"],
        "cornering_stiffness": cornering,
        "A": geo["A"], "N_B": geo["N_B"],
        "buckling_ratio": buckling_ratio(tire, geo["c"], geo["tan_beta"], geo["N_B"]),
        **pressure_fractions(tire, make_pressure(tire, coeffs, om1, om2, geo["c"], geo["tan_beta"], prob.V),
                             geo["c"], geo["tan_beta"], prob.W),
        "deflection": deflection, "camber_thrust": camber_thrust,
        "zeta": ring["zeta"], "shear": ring["shear"], "torque": ring["torque"],
        "moment": ring["moment"], "ring_residual_norm": ring["residual_norm"],
        "residual_norm": float(np.max(np.abs(r))), "residuals": np.asarray(r),
        "pressure": pressure,
        "staged": {"theta0": th_s, "omega1": o1_s, "omega2": o2_s, "coefficients": co_s,
                   "residual_norm": float(np.max(np.abs(r_staged)))},
        "polish": polish_info,
        "load": prob.W, "camber": alpha, "speed": prob.V, "nodes": prob.nodes,
    }


def pressure_fractions(tire: Tire, pressure, c: float, tb: float, load: float, n: int = 400) -> dict:
    """The clipped map's load share and the lifted share of the area, by the midpoint rule on an
    n x n grid in (x, s) (independent of the generated Gauss rule)."""
    b = tire.b
    x = (np.arange(n) + 0.5) / n * b - b / 2
    s = (np.arange(n) + 0.5) / n * 2 - 1
    yb = c - tb * x
    X, Y = np.repeat(x[:, None], n, 1), yb[:, None] * s[None, :]
    w = np.repeat((b / n) * yb[:, None] * (2 / n), n, 1)
    q = pressure(X, Y)
    return {"clipped_load_fraction": float(np.sum(w * np.maximum(q, 0)) / load),
            "lifted_fraction": float(np.sum(w * (q < 0)) / np.sum(w))}


def make_pressure(tire: Tire, coeffs, omega1: float, omega2: float, c: float, tb: float, speed: float):
    """q(x, y) = K_m (omega1 + omega2 x - wbar) + C_m V wbar_y on |y| <= ybar(x), |x| <= b/2, else 0 (48)."""
    Cw = wbar_coefficients(coeffs, c, tb)
    Cw_y = _d(Cw, 0, 1)
    half = tire.b / 2

    def pressure(x, y):
        x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        inside = (np.abs(x) <= half) & (np.abs(y) <= c - x * tb)
        q = (tire.K_m * (omega1 + omega2 * x - npoly.polyval2d(x, y, Cw))
             + tire.C_m * speed * npoly.polyval2d(x, y, Cw_y))
        return np.where(inside, q, 0.0)

    return pressure


if __name__ == "__main__":
    _tire = load_tire()
    _res = solve_reference(_tire, load=4000.0, camber=math.radians(2.0), speed=60 / 3.6)
    print(f"reference (consistent) for {_tire.label}: W = 4000 N, camber 2 deg, V = 60 km/h")
    for _k in ("theta0", "omega1", "omega2", "ybar1", "ybar2", "beta", "c", "deflection",
               "camber_thrust", "zeta", "shear", "torque", "residual_norm", "ring_residual_norm"):
        print(f"  {_k:>18} = {_res[_k]: .12g}")
    print("  coefficients a0..a5 (SI) =", np.array2string(_res["coefficients"], precision=10))
    print(f"  pressure at the centre q(0, 0) = {_res['pressure'](0.0, 0.0):.6g} Pa")
