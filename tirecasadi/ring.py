"""The contact-free belt ring (paper sections 2-3, eqs 1-24): tc.solve_ring.

The grid spans the free belt theta in [theta0, pi] with n intervals, h = (pi - theta0)/n,
so theta0 is a smooth input.  Unknowns: v_-3..v_(n-1), u_-2..u_n, phi_-1..phi_n (ghost nodes
with negative index carry the end conditions (12)-(14), (20)-(22); v_n = 0 and the apex
reflections (11), (18), (19)).  The rows are the node kernels of derive/ring_kernels.py:
compiled (csrc/tc_ring.c, long double rows, banded LU) or in process
(tirecasadi.inprocess, CasADi).  What the contact part sees of the ring is only its
response Q at the contact end (the seam; tirecasadi.condensed for the table).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import compiled, inputs, layout
from .errors import InputError, SolveError
from .tire import Tire

# A compiled ring solve is converged when its in-plane rows are at the long-double floor
# (tc_ring.c: <= 1e4 eps_ld ~ 1e-15; floor ~1e-19).  In process (double) the rows'
# round-off floor is ~3e-16 (sums of ~20 terms of size |v|/a <~ 0.1 that cancel to
# O(h^6)); RESIDUAL_TOL = 1e-14 is 30x that.
RESIDUAL_TOL = 1e-14


def critical_speed(tire: Tire, formulation: str = "consistent") -> float:
    """Standing-wave onset of (1) [m/s] (C: tc_critical_speed; docs/model.md)."""
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    return inputs.speed_limit(tire, formulation)[1]


def speed_max(tire: Tire, formulation: str = "consistent") -> float:
    """The model's speed limit V_max = 0.8 V_c [m/s] (docs/model.md, speed limit)."""
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    return inputs.speed_limit(tire, formulation)[0]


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
    response: np.ndarray  # the seam's Q (layout RING_Q): zeta, F, T_alpha, T_tan, M_alpha, M_tan
    residual_norm: float
    converged: bool
    theta0: float
    camber: float
    speed: float
    nodes: int
    formulation: str
    backend: str
    x: np.ndarray       # v_-3..v_(n-1), u_-2..u_n, phi_-1..phi_n [m, rad] (warm starts)


def ring_end(Q, camber) -> tuple:
    """(zeta, F, T, M) at camber from the seam's Q (the ring_end Function)."""
    from . import inprocess
    return tuple(float(v) for v in inprocess.evaluate("ring_end", Q, camber)[0].ravel())


def solve_ring(tire: Tire, theta0: float, camber: float = 0.0, speed: float = 0.0, *,
               nodes: int | None = None, backend: str = "compiled",
               formulation: str = "consistent", x0=None, end_condition: str | None = None) -> RingSolution:
    """Solve the contact-free belt for a contact end at theta0 (eqs 1-24), at any node count.

    backend="compiled" runs csrc/tc_ring.c (long double rows); backend="casadi" the same
    kernels in process.  end_condition (layout END_CONDITIONS; None: the formulation's) is the third
    out-of-plane end condition (docs/model.md, "Readings").  Raises SolveError when a solve stops above its tolerance.
    """
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    inputs.check_choice("backend", backend, ("compiled", "casadi"))
    n = inputs.check_nodes(nodes)
    inputs.check_theta0(theta0)
    inputs.check_camber_speed(camber, speed, tire, formulation)
    theta0, camber, speed = float(theta0), float(camber), float(speed)
    r = inputs.check_readings(formulation, {"end_condition": end_condition})
    f = layout.variant_code(formulation, r)
    if backend == "compiled":
        v0 = None
        if x0 is not None:
            x0 = np.asarray(x0, float)
            if x0.shape != (3 * n + 8,) or not np.all(np.isfinite(x0)):
                raise InputError("x0", f"must have {3 * n + 8} finite entries for nodes={n}")
            v0 = x0[: n + 3]
        st, x, Q, _, info = compiled.ring_solve(f, tire.vector(), theta0, speed, n, camber, v0)
        rn, converged = info.residual_norm, st == compiled.CONVERGED
    else:
        from . import inprocess
        sol = inprocess.ring_functions(n, formulation, r["end_condition"])["solution"](theta0, speed, tire.vector())
        v, xa, xt, Q, rnv, rnx = (np.asarray(s, float).ravel() for s in sol)
        x = np.concatenate([v, camber * xa + math.tan(camber) * xt])
        rn = float(max(rnv[0], rnx[0]))
        converged = bool(np.isfinite(rn) and rn <= RESIDUAL_TOL and np.all(np.isfinite(x)))
    if not converged:
        raise SolveError("ring Newton solve", rn, RESIDUAL_TOL,
                         {"theta0": theta0, "camber": camber, "speed": speed, "nodes": n})
    from .generated import ring_expr
    zeta, F, T, M = ring_end(Q, camber)
    h = (math.pi - theta0) / n
    v_full = np.concatenate([x[: n + 3], [0.0], -x[n + 2:2:-1][:3]])   # v_-3 .. v_(n+3)
    return RingSolution(theta=theta0 + h * np.arange(n + 1), v=v_full[3: n + 4],
                        w=ring_expr.centered_w(v_full[2: n + 3], v_full[4: n + 5], h)[0],   # (2)
                        u=x[n + 3 + 2: 2 * n + 6], phi=x[2 * n + 6 + 1:], zeta=zeta, shear=F, torque=T,
                        moment=M, response=np.asarray(Q, float), residual_norm=float(rn), converged=True,
                        theta0=theta0, camber=camber, speed=speed, nodes=n, formulation=formulation,
                        backend=backend, x=np.asarray(x, float))
