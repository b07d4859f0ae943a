"""Contact-free belt ring (paper sections 2-3): CasADi assembly and solve.

The grid spans the free belt theta in [theta0, pi] with n intervals,
h = (pi - theta0)/n, so theta0 is a smooth input.  Unknowns (dimensionless,
lengths divided by a):

    v_-3 .. v_(n-1)   in-plane tangential displacement (v_n = 0; v odd about the apex)
    u_-2 .. u_n       lateral displacement (u even about the apex, eq 18)
    phi_-1 .. phi_n   twist (even about the apex, eq 19)

Nodes with negative index are ghost nodes outside the free belt carrying the
contact-end conditions (12)-(14), (20)-(22).  Every row comes from
``tirecasadi.generated.ring_expr`` (derived by derive/ring.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from .errors import InputError, SolveError, SpeedError
from .tire import PARAM_NAMES, Tire

DEFAULT_NODES = 320          # chosen by tests/test_ring.py::test_resolution (F: 0.28 % on doubling; 240 gave 0.49-0.51 %)
THETA0_MAX = 0.5             # rad; c = a theta0 up to ~150 mm, beyond any passenger-tire patch
CAMBER_MAX = math.radians(6.0)
FORMULATIONS = ("consistent", "paper")
OP_NAMES = ("theta0", "camber", "speed")
NEWTON_ABSTOL = 1e-15        # on the scaled rows (lengths / a): stop at the round-off floor
NEWTON_ABSTOLSTEP = 1e-16    # a step this small is no progress
NEWTON_MAX_ITER = 40
# A solve is converged when the infinity norm of the scaled residual is at most
# RESIDUAL_TOL.  The rows are sums of ~20 terms of size |v|/a <~ 0.1 that cancel
# to O(h^6): evaluating them leaves a floor of ~3e-16 (measured).  1e-14 is 30x
# that floor.  The 7-point stencil (9) is ill-conditioned (cond(J) ~ 5e10,
# ||J^-1||_inf ~ 1e9 at 240 intervals), so two solves of the same point from
# different starts agree to ~5e-8 relative, not to machine precision; the
# discretisation error (~1e-3) is far larger (docs/model.md, "Accuracy").
RESIDUAL_TOL = 1e-14


def n_unknowns(n: int) -> int:
    return 3 * n + 8


def _expr():
    from .generated import ring_expr
    return ring_expr


class _Grid:
    """Index map of the unknowns, with the apex reflections (11), (18), (19)."""

    def __init__(self, X, n, scale):
        self.X, self.n, self.s = X, n, scale

    def v(self, k):
        n = self.n
        if k < n:
            return self.s * self.X[k + 3]
        if k == n:
            return 0
        return -self.v(2 * n - k)

    def u(self, k):
        n = self.n
        if k > n:
            return self.u(2 * n - k)
        return self.s * self.X[n + 3 + k + 2]

    def phi(self, k):
        n = self.n
        if k > n:
            return self.phi(2 * n - k)
        return self.X[2 * n + 6 + k + 1]


def assemble(n: int, formulation: str = "consistent", ex=None):
    """Residual and contact-end outputs of the ring as CasADi SX expressions.

    Returns (X, P, residual, outputs) with P = tire vector + (theta0, camber, speed).
    """
    if formulation not in FORMULATIONS:
        raise InputError("formulation", f"must be one of {FORMULATIONS}, got {formulation!r}")
    ex = ex or _expr()
    P = ca.SX.sym("p", len(PARAM_NAMES) + len(OP_NAMES))
    prm = {k: P[i] for i, k in enumerate(PARAM_NAMES + OP_NAMES)}
    a, b = prm["a"], prm["b"]
    theta0, alpha, V = prm["theta0"], prm["camber"], prm["speed"]
    X = ca.SX.sym("x", n_unknowns(n))
    g = _Grid(X, n, a)
    h = (math.pi - theta0) / n

    _, N_y = ex.membrane_prestress(prm["p"], prm["r_C"], prm["r_D"], prm["phi_D"], b)
    alpha_fn = ex.alpha_consistent if formulation == "consistent" else ex.alpha_paper
    a1, a2_0, a3, c_r = alpha_fn(a, b, prm["D_x"], N_y, prm["rho"], V, prm["K_t"])
    d1, d2, d3, d4 = ex.delta_coefficients(a, b, prm["D_z"], prm["Gamma"], N_y, prm["rho"], V,
                                           prm["K_s"], prm["p"])
    law = (prm["K_r0"], prm["kappa_r"], prm["xi_s"])

    rows = []
    # (1) / (9): in-plane equation at nodes 0..n-1 (v_n = 0 by symmetry)
    for k in range(n):
        vs = [g.v(k + j) for j in range(-3, 4)]
        if formulation == "consistent":
            wp, wm = ex.staggered_w(g.v(k - 1), g.v(k), g.v(k + 1), h)
            fp = ex.sidewall_radial(wp, *law)[1]
            fm = ex.sidewall_radial(wm, *law)[1]
            rows.append(ex.inplane_row(*vs, a1, a2_0, a3, h)[0] + ex.spring_row(fp, fm, c_r, h)[0])
        else:  # secant stiffness K_r(xi_i) in alpha_2i, as in (10)
            xi_k = ex.centered_w(g.v(k - 1), g.v(k + 1), h)[0]
            Ksec = ex.sidewall_radial(xi_k, *law)[0]
            rows.append(ex.inplane_row(*vs, a1, a2_0 + c_r * Ksec, a3, h)[0])
    # (12)-(14) at the contact end
    bc_fn = ex.bc_inplane_consistent if formulation == "consistent" else ex.bc_inplane_paper
    rows += list(bc_fn(*[g.v(j) for j in range(-2, 3)], a, theta0, h))
    zeta = ex.contact_end_zeta(g.v(-1), g.v(0), g.v(1), theta0, h)[0]

    # (4), (6) / (15): out-of-plane equations at nodes 0..n
    def twist_coeffs(k):
        xi_k = ex.centered_w(g.v(k - 1), g.v(k + 1), h)[0]
        Ksec, _, Ktan = ex.sidewall_radial(xi_k, *law)
        K = Ktan if formulation == "consistent" else Ksec
        return ex.gamma_coefficients(a, b, prm["D_z"], prm["Gamma"], prm["I"], V, K)

    for k in range(n + 1):
        g1, g2 = twist_coeffs(k)
        r4, r6 = ex.outofplane_rows(*[g.u(k + j) for j in range(-2, 3)],
                                    *[g.phi(k + j) for j in range(-1, 2)], d1, d2, d3, d4, g1, g2, h)
        rows += [r4, r6]
    # (20), (21) and the third end condition
    rows += list(ex.bc_outofplane_common(g.u(0), g.phi(0), zeta, a, theta0, alpha))
    if formulation == "consistent":
        rows.append(ex.bc_slope(g.u(-1), g.u(1), a, theta0, alpha, h)[0])
    else:
        int_u = h * (0.5 * g.u(0) + sum(g.u(k) for k in range(1, n)) + 0.5 * g.u(n))
        rows.append(ex.bc_shear_paper(*[g.u(j) for j in range(-2, 3)], *[g.phi(j) for j in range(-1, 2)],
                                      int_u, a, prm["D_z"], prm["Gamma"], prm["K_s"], h)[0])
    residual = ca.vertcat(*rows) / a

    g1_0, g2_0 = twist_coeffs(0)
    F, T, M = ex.contact_end_outputs(*[g.v(j) for j in range(-2, 3)], g.u(-1), g.u(1),
                                     *[g.phi(j) for j in range(-1, 2)], a, prm["D_x"], prm["D_z"],
                                     prm["Gamma"], g1_0, g2_0, h)
    outputs = ca.vertcat(zeta, F, T, M)
    return X, P, residual, outputs


def functions(n: int, formulation: str = "consistent", ex=None) -> dict:
    """The ring's casadi.Functions: residual, outputs, Newton solve (composed)."""
    X, P, r, out = assemble(n, formulation, ex)
    tag = f"{formulation}_n{n}"
    residual = ca.Function(f"ring_residual_{tag}", [X, P], [r], ["x", "p"], ["r"])
    outputs = ca.Function(f"ring_outputs_{tag}", [X, P], [out], ["x", "p"], ["zeta_F_T_M"])
    newton = ca.rootfinder(f"ring_newton_{tag}", "fast_newton", residual,
                           {"abstol": NEWTON_ABSTOL, "abstolStep": NEWTON_ABSTOLSTEP, "max_iter": NEWTON_MAX_ITER,
                            "error_on_fail": False})
    x0 = ca.MX.sym("x0", X.shape[0])
    p = ca.MX.sym("p", P.shape[0])
    x = newton(x0, p)
    rn = ca.norm_inf(residual(x, p))
    solve = ca.Function(f"ring_solve_{tag}", [x0, p], [x, rn, outputs(x, p)],
                        ["x0", "p"], ["x", "residual_norm", "zeta_F_T_M"])
    return {"residual": residual, "outputs": outputs, "newton": newton, "solve": solve}


@lru_cache(maxsize=16)
def _casadi_functions(n, formulation):
    return functions(n, formulation)


# ------------------------------------------------------------------ speed limit
def critical_speed(tire: Tire, formulation: str = "consistent") -> float:
    """Standing-wave onset of (1) [m/s] (cached per tire and formulation; see _critical_speed)."""
    return _critical_speed_cached(tire, formulation)


@lru_cache(maxsize=64)
def _critical_speed_cached(tire: Tire, formulation: str) -> float:
    return _critical_speed(tire, formulation)


def _critical_speed(tire: Tire, formulation: str = "consistent") -> float:
    """Standing-wave onset of (1): the lowest V at which v = exp(i m theta) solves it.

    With lambda = s^2 = -mu (mu = m^2 >= 0) the symbol of (1) is
    R(mu) = mu^3 - alpha1 mu^2 + alpha2 mu - alpha3 > 0 for all mu >= 0 when every
    solution decays or grows (no real wavenumber).  The alphas are affine in V^2:
    R = R0(mu) - V^2 S(mu); V_c^2 = min over mu with S > 0 of R0/S (K_r at zero
    deflection, K_r0).
    """
    ex = _expr()
    fn = ex.alpha_consistent if formulation == "consistent" else ex.alpha_paper
    N_y = tire.N_y

    def R(mu, speed):
        a1, a2_0, a3, c_r = fn(tire.a, tire.b, tire.D_x, N_y, tire.rho, speed, tire.K_t)
        a2 = a2_0 + c_r * tire.K_r0
        return mu**3 - a1 * mu**2 + a2 * mu - a3

    mu = np.concatenate([np.linspace(0.0, 4.0, 4001), np.geomspace(4.0, 1e7, 20001)])
    R0 = R(mu, 0.0)
    S = R0 - R(mu, 1.0)
    ok = S > 1e-12 * np.maximum(1.0, np.abs(R0))
    if not ok.any():
        return math.inf
    ratio = np.where(ok, R0 / np.where(ok, S, 1.0), np.inf)
    i = int(np.argmin(ratio))
    # polish the minimum on a fine local grid
    lo, hi = mu[max(i - 1, 0)], mu[min(i + 1, len(mu) - 1)]
    fine = np.linspace(lo, hi, 2001)
    r0f = R(fine, 0.0)
    sf = r0f - R(fine, 1.0)
    vals = np.where(sf > 0, r0f / np.where(sf > 0, sf, 1.0), np.inf)
    best = min(float(np.min(vals)), float(ratio[i]))
    return math.sqrt(best) if best > 0 else 0.0


# ------------------------------------------------------------------ API
@dataclass(frozen=True)
class RingSolution:
    """The free belt theta in [theta0, pi] and its contact-end quantities (SI)."""

    theta: np.ndarray   # nodes theta0 .. pi [rad]
    v: np.ndarray       # tangential displacement [m]
    w: np.ndarray       # inward radial displacement w = v' (2) [m]
    u: np.ndarray       # lateral displacement [m]
    phi: np.ndarray     # twist [rad]
    zeta: float         # elastic displacement of the contact end towards the hub (28) [m]
    shear: float        # transverse shear F at the contact end [N]
    torque: float       # torsional moment T (24) [N m]
    moment: float       # in-plane bending moment M (23) [N m]
    residual_norm: float
    converged: bool
    theta0: float
    camber: float
    speed: float
    nodes: int
    formulation: str
    backend: str
    x: np.ndarray       # raw unknown vector (for warm starts)


def check_real(name, val):
    """A finite real number, else InputError naming it."""
    if isinstance(val, bool) or not isinstance(val, (int, float, np.floating, np.integer)):
        raise InputError(name, f"must be a real number, got {val!r}")
    if not math.isfinite(val):
        raise InputError(name, f"must be finite, got {val!r}")


def check_tire(tire):
    if not isinstance(tire, Tire):
        raise InputError("tire", f"must be a tirecasadi.Tire (tc.load_tire()), got {type(tire).__name__}")


def check_formulation(formulation):
    if formulation not in FORMULATIONS:
        raise InputError("formulation", f"must be one of {FORMULATIONS}, got {formulation!r}")


def check_nodes(nodes, backend):
    """The ring resolution; the compiled library exists at DEFAULT_NODES only."""
    n = DEFAULT_NODES if nodes is None else nodes
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 16:
        raise InputError("nodes", f"must be an integer >= 16, got {nodes!r}")
    if backend == "compiled" and n != DEFAULT_NODES:
        raise InputError("nodes", f"the compiled library is generated for nodes={DEFAULT_NODES}; "
                         f"use backend='casadi' for nodes={n}")
    return int(n)


def check_camber_speed(camber, speed, tire, formulation):
    """Camber within the documented range; 0 <= speed < the critical speed."""
    check_real("camber", camber)
    check_real("speed", speed)
    if abs(camber) > CAMBER_MAX:
        raise InputError("camber", f"|camber| must be <= {CAMBER_MAX:.6g} rad (6 deg), got {camber!r}")
    if speed < 0:
        raise InputError("speed", f"must be >= 0 m/s, got {speed!r}")
    vc = critical_speed(tire, formulation)
    if speed >= vc:
        raise SpeedError(float(speed), vc)


def check_operating_point(theta0, camber, speed, tire, formulation):
    """Validate (theta0, camber, speed); raise InputError naming the argument."""
    check_real("theta0", theta0)
    if not 0 < theta0 <= THETA0_MAX:
        raise InputError("theta0", f"must be in (0, {THETA0_MAX}] rad, got {theta0!r}")
    check_camber_speed(camber, speed, tire, formulation)


def solve_ring(tire: Tire, theta0: float, camber: float = 0.0, speed: float = 0.0, *,
               nodes: int | None = None, backend: str = "compiled",
               formulation: str = "consistent", x0=None) -> RingSolution:
    """Solve the contact-free belt for a contact end at theta0 (eqs 1-24).

    backend="compiled" runs the generated C (default resolution only);
    backend="casadi" evaluates the same Functions in process at any ``nodes``.
    Raises SolveError when Newton stops above RESIDUAL_TOL.
    """
    check_tire(tire)
    check_formulation(formulation)
    if backend not in ("compiled", "casadi"):
        raise InputError("backend", f"must be 'compiled' or 'casadi', got {backend!r}")
    n = check_nodes(nodes, backend)
    check_operating_point(theta0, camber, speed, tire, formulation)
    pvec = np.array(tire.vector() + [float(theta0), float(camber), float(speed)])
    x0 = np.zeros(n_unknowns(n)) if x0 is None else np.asarray(x0, float)
    if x0.shape != (n_unknowns(n),):
        raise InputError("x0", f"must have {n_unknowns(n)} entries for nodes={n}")
    if backend == "compiled":
        from .compiled import ring_solve
        fn = ring_solve(formulation)
    else:
        fn = _casadi_functions(n, formulation)["solve"]
    x, rn, out = fn(x0, pvec)
    x = np.asarray(x, float).ravel()
    rn = float(rn)
    converged = bool(np.isfinite(rn) and rn <= RESIDUAL_TOL and np.all(np.isfinite(x)))
    if not converged:
        raise SolveError("ring Newton solve", rn, RESIDUAL_TOL,
                         {"theta0": theta0, "camber": camber, "speed": speed, "nodes": n})
    return solution_from_x(tire, x, theta0, camber, speed, n, formulation, backend, rn, np.asarray(out).ravel())


def solution_from_x(tire, x, theta0, camber, speed, n, formulation, backend, rn, outputs):
    """RingSolution from the unknown vector (nodes 0..n; v, u in metres) and (zeta, F, T, M)."""
    x = np.asarray(x, float)
    zeta, F, T, M = (float(q) for q in outputs)
    a = tire.a
    h = (math.pi - theta0) / n
    v_full = np.concatenate([x[: n + 3], [0.0], -x[n + 2:2:-1][: 3]]) * a  # v_-3 .. v_(n+3)
    v = v_full[3: n + 4]
    w = (v_full[4: n + 5] - v_full[2: n + 3]) / (2 * h)
    u = x[n + 3 + 2: 2 * n + 6] * a
    phi = x[2 * n + 6 + 1:]
    return RingSolution(theta=theta0 + h * np.arange(n + 1), v=v, w=w, u=u, phi=phi,
                        zeta=zeta, shear=F, torque=T, moment=M, residual_norm=float(rn),
                        converged=True, theta0=float(theta0), camber=float(camber),
                        speed=float(speed), nodes=n, formulation=formulation, backend=backend, x=x)

