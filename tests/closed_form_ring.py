"""Exact closed-form solution of the linear, constant-coefficient ring (tire belt) BVP.

Independent oracle (numpy only) for checking the finite-difference solver.
All quantities are dimensionless; theta lies in [theta0, pi], x = theta - pi.

In-plane (6th order), v odd about the apex theta = pi:
    v'''''' + A1 v'''' + A2 v'' + A3 v = 0
    v''(t0) + v(t0) = -t0,   v'''(t0) + v'(t0) = 0,
    v(t0) cos t0 - v'(t0) sin t0 = H   (H = t0 - sin t0 by default)
    zeta = v(t0) sin t0 + v'(t0) cos t0
Out-of-plane (coupled), u and phi even about the apex:
    u'''' + d1 u'' + d2 u + d3 phi'' + d4 phi = 0,   u'' + g1 phi'' + g2 phi = 0
    phi(t0) = -alpha,  u(t0) = (1 - cos t0 + zeta) tan alpha,  u'(t0) = sin t0 tan alpha

Method: characteristic roots lambda = s^2 of a cubic (np.roots); in-plane modes
sinh(s x)/s (even in s, -> x as s -> 0), out-of-plane modes cosh(s x) with
phi/u = r = -lambda/(g1 lambda + g2).  Each mode is divided by exp(|Re s| |x0|)
so that the complex 3x3 contact-end system is well conditioned; the solution is
returned as the real part (imaginary part asserted to be at rounding level).
"""
from dataclasses import dataclass

import numpy as np

_IMAG_TOL = 1e-8


def _roots3(coeffs):
    lam = np.roots(np.asarray(coeffs, dtype=float)).astype(complex)
    if lam.size != 3:
        raise ValueError(f"characteristic polynomial is not cubic: {coeffs}")
    return lam, np.sqrt(lam)


def _mode(s, x, k, odd):
    """k-th x-derivative of sinh(s x)/s (odd=True) or cosh(s x) (odd=False).

    s: shape (m,), x: shape (n,) -> complex array (n, m); unscaled."""
    sx = np.multiply.outer(x, s)
    if odd:  # d^k sinh(sx)/s = s^(k-1) * (sinh if k even else cosh)(sx)
        f = np.sinh(sx) if k % 2 == 0 else np.cosh(sx)
        zero = s == 0
        with np.errstate(divide="ignore", invalid="ignore"):
            out = f * np.where(zero, 1.0, s) ** (k - 1)
        if np.any(zero):  # limit s -> 0 of sinh(sx)/s is x
            lim = {0: np.asarray(x, dtype=complex), 1: np.ones_like(x, dtype=complex)}
            col = lim.get(k, np.zeros_like(x, dtype=complex))
            out[:, zero] = col[:, None]
        return out
    f = np.cosh(sx) if k % 2 == 0 else np.sinh(sx)
    return f * s ** k


def _solve(M, rhs):
    cond = np.linalg.cond(M)
    if not np.isfinite(cond) or cond > 1e13:
        raise np.linalg.LinAlgError(f"degenerate mode system (cond = {cond:.3g}); repeated roots?")
    return np.linalg.solve(M, np.asarray(rhs, dtype=complex))


def _real(z):
    re = np.real(z)
    scale = max(np.max(np.abs(re), initial=0.0), 1e-300)
    err = np.max(np.abs(np.imag(z)), initial=0.0)
    assert err <= _IMAG_TOL * scale + 1e-280, f"non-real solution: |Im| = {err:.3g}, |Re| = {scale:.3g}"
    return re


def _out(theta, z):
    r = _real(z)
    return r if np.ndim(theta) else float(r[0])


@dataclass
class InPlane:
    s: np.ndarray       # characteristic exponents (one square root per lambda)
    coef: np.ndarray    # complex mode amplitudes (for scaled modes)
    scale: np.ndarray   # per-mode scale exp(|Re s| |x0|)
    theta0: float
    zeta: float = 0.0

    def v(self, theta, k=0):
        """k-th derivative (k = 0..6) of v at theta (scalar or array)."""
        x = np.atleast_1d(np.asarray(theta, dtype=float)) - np.pi
        return _out(theta, (_mode(self.s, x, k, True) / self.scale) @ self.coef)


@dataclass
class OutOfPlane:
    s: np.ndarray
    r: np.ndarray       # phi/u amplitude ratio per mode
    coef: np.ndarray
    scale: np.ndarray
    theta0: float

    def u(self, theta, k=0):
        """k-th derivative (k = 0..4) of u at theta."""
        x = np.atleast_1d(np.asarray(theta, dtype=float)) - np.pi
        return _out(theta, (_mode(self.s, x, k, False) / self.scale) @ self.coef)

    def phi(self, theta, k=0):
        """k-th derivative (k = 0..4) of phi at theta."""
        x = np.atleast_1d(np.asarray(theta, dtype=float)) - np.pi
        return _out(theta, (_mode(self.s, x, k, False) / self.scale) @ (self.r * self.coef))


def inplane(A1, A2, A3, theta0, horizontal=None, rot=0.0, moment=0.0) -> InPlane:
    """(1) on [theta0, pi] (a = 1) with (12) v'' + v = -theta0 + rot, (13) v''' + v' = moment
    (the junction's end rotation [rad], and end moment in units of D_x/a), (14), symmetry at pi."""
    t0 = float(theta0)
    H = t0 - np.sin(t0) if horizontal is None else float(horizontal)
    _, s = _roots3([1.0, A1, A2, A3])
    x0 = np.array([t0 - np.pi])
    scale = np.exp(np.abs(s.real) * abs(x0[0]))
    f = [(_mode(s, x0, k, True) / scale)[0] for k in range(4)]
    M = np.array([f[2] + f[0], f[3] + f[1], f[0] * np.cos(t0) - f[1] * np.sin(t0)])
    sol = InPlane(s=s, coef=_solve(M, [-t0 + rot, moment, H]), scale=scale, theta0=t0)
    v0, v1 = sol.v(t0), sol.v(t0, 1)
    sol.zeta = float(v0 * np.sin(t0) + v1 * np.cos(t0))
    return sol


def outofplane(d1, d2, d3, d4, g1, g2, theta0, alpha, zeta, end="continuity") -> OutOfPlane:
    """(15), (16) on [theta0, pi] (a = 1) with (20), (21) and the third end condition `end`:
    "continuity" u' = theta0 (u'' + phi) (the consistent one) or "slope" u' = sin(theta0) tan(alpha)."""
    t0 = float(theta0)
    # (lam^2 + d1 lam + d2)(g1 lam + g2) - lam (d3 lam + d4) = 0
    lam, s = _roots3([g1, g2 + d1 * g1 - d3, d1 * g2 + d2 * g1 - d4, d2 * g2])
    den = g1 * lam + g2
    if np.any(np.abs(den) < 1e-14 * (abs(g1 * lam) + abs(g2))):
        raise ValueError("g1*lambda + g2 = 0 for a characteristic root; phi/u ratio undefined")
    r = -lam / den
    x0 = np.array([t0 - np.pi])
    scale = np.exp(np.abs(s.real) * abs(x0[0]))
    f0, f1, f2 = [(_mode(s, x0, k, False) / scale)[0] for k in range(3)]
    ta = np.tan(alpha)
    if end == "continuity":
        M = np.array([r * f0, f0, f1 - t0 * (f2 + r * f0)])
        rhs = [-alpha, (1.0 - np.cos(t0) + zeta) * ta, 0.0]
    elif end == "slope":
        M = np.array([r * f0, f0, f1])
        rhs = [-alpha, (1.0 - np.cos(t0) + zeta) * ta, np.sin(t0) * ta]
    else:
        raise ValueError(end)
    return OutOfPlane(s=s, r=r, coef=_solve(M, rhs), scale=scale, theta0=t0)
