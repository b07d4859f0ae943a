"""Contact belt and the coupled solve (paper sections 4-8): CasADi assembly.

One root problem: the free-belt ring's nodal unknowns (tirecasadi.ring) and the
contact unknowns a0..a5, omega1, omega2, theta0, with equations (67)-(70),
(56) = W, (57) = W and (60).  Every expression comes from
``tirecasadi.generated.contact_expr`` (closed-form Galerkin integrals derived by
derive/contact.py) and ``ring_expr``.

Scaled unknowns of the contact part (appended after the ring's):
    ahat_k = a_k (b/2)^k a^3     (a_k in m^(-3-k); ahat ~ O(1))
    omega1hat = omega1 / a,  omega2 [rad],  theta0 [rad]
Rows are scaled to be dimensionless (by p (b/2)^6, p (b/2)^7, W, W b).
"""
from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np

from . import ring
from .errors import InputError
from .tire import PARAM_NAMES

N_CONTACT = 9
OP_NAMES = ("load", "camber", "speed")
# Convergence: infinity norm of the scaled residual <= RESIDUAL_TOL.  The contact
# rows' round-off floor is ~6e-12 (the load row (57) through F, a 4th difference
# of the ill-conditioned ring solution; measured); RESIDUAL_TOL = 1e-10 is 15x that.
# The ring rows have a floor of ~3e-16 and must reach 1e-14 (tirecasadi.ring), so
# they are weighted by 1e4 inside the coupled residual: one tolerance serves both
# (row weights do not change Newton's steps, only what "converged" means).
RESIDUAL_TOL = 1e-10
RING_ROW_WEIGHT = 1e4
MAX_ITER = 30


def _cx():
    from .generated import contact_expr
    return contact_expr


def _rx():
    from .generated import ring_expr
    return ring_expr


def n_unknowns(n: int) -> int:
    return ring.n_unknowns(n) + N_CONTACT


def unscale(zc, tire_a, tire_b):
    """(a0..a5 [SI], omega1 [m], omega2 [rad], theta0) from the scaled contact unknowns."""
    L = tire_b / 2
    coeffs = [zc[k] / (L**k * tire_a**3) for k in range(6)]
    return coeffs, zc[6] * tire_a, zc[7], zc[8]


def contact_rows(zc, ring_out, prm, formulation, cx=None, rx=None):
    """Equations (67)-(70), (56), (57), (60), scaled; zc = scaled contact unknowns (SX)."""
    cx = cx or _cx()
    rx = rx or _rx()
    a, b, p = prm["a"], prm["b"], prm["p"]
    W, al, V = prm["load"], prm["camber"], prm["speed"]
    coeffs, omega1, omega2, theta0 = unscale(zc, a, b)
    zeta, F, T = ring_out[0], ring_out[1], ring_out[2]

    N_x, N_y = rx.membrane_prestress(p, prm["r_C"], prm["r_D"], prm["phi_D"], b)
    beta, c, y1, y2, tanb = cx.patch_geometry(a, b, theta0, al)
    # (29) on the longer ("front") side: side 1 for camber > 0, side 2 for camber < 0, so
    # that camber -> -camber mirrors the model in x (A is odd in camber through sin(alpha)).
    (A,) = cx.relative_movement(a, ca.fmax(y1, y2), al)
    GA_H = prm["G"] * A / prm["H"]
    N_B = cx.membrane_bending(prm["h"], prm["E_m"], prm["alpha0"], al, a)[0]
    D = (prm["D_xx"], prm["D_yy"], prm["D_xy"], prm["D_ss"])
    r67, r68 = cx.galerkin_field(*coeffs, omega1, omega2, b, c, tanb, *D, p, prm["rho"], V,
                                 prm["K_m"], prm["C_m"], N_x, N_y, N_B, GA_H)
    Dedge = (prm["D_xx"], prm["D_xy"], prm["D_ss"])
    r69_1, r70_1 = cx.galerkin_edge1(*coeffs, b, y1, tanb, *Dedge)
    r69_2, r70_2 = cx.galerkin_edge2(*coeffs, b, y2, tanb, *Dedge)
    law = (a, prm["K_r0"], prm["kappa_r"], prm["xi_s"])
    S0_1, S1_1 = cx.sidewall_integrals(y1, zeta, *law)
    S0_2, S1_2 = cx.sidewall_integrals(y2, zeta, *law)
    cosal = ca.cos(al)
    # (49), (50) -> (69): edge shear balances half the radial spring force, (72)'s cos(alpha)
    e69_1 = r69_1 + 0.5 * cosal * S1_1
    e69_2 = r69_2 - 0.5 * cosal * S1_2
    W_q, M_q, area, x_area = cx.load_integrals(*coeffs, omega1, omega2, b, c, tanb, prm["K_m"],
                                               prm["C_m"], V)
    side1, side2 = 0.5 * cosal * S0_1, 0.5 * cosal * S0_2   # S_i of docs/model.md
    if formulation == "consistent":
        e56 = W_q - W
        e57 = p * area + 2 * F + side1 + side2 - W
        e60 = M_q - p * x_area + b / 2 * (side1 - side2) - 2 * T
    else:
        zero = [0] * 6
        W_0, M_0, _, _ = cx.load_integrals(*zero, omega1, omega2, b, c, tanb, prm["K_m"], prm["C_m"], V)
        e56 = W_0 - W                                                    # (58): wbar dropped
        e57 = (p * area + 2 * F + cx.sidewall_paper59(y1, zeta, *law)[0]
               + cx.sidewall_paper59(y2, zeta, *law)[0] - W)             # (59) as printed
        e60 = M_0 - p * x_area + b / 2 * (side1 - side2) - T            # (60): w0 only, one T
    L = b / 2
    s6, s7 = p * L**6, p * L**7
    return [r67 / s6, r68 / s7, e69_1 / s6, e69_2 / s6, r70_1 / s7, r70_2 / s7,
            e56 / W, e57 / W, e60 / (W * b)]


REPORT_NAMES = ("theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5", "deflection",
                "camber_thrust", "ybar1", "ybar2", "beta", "zeta", "shear", "torque", "moment")


def report_rows(zc, ring_out, prm, cx=None):
    """Outputs of a solution: theta0, omega1, omega2, a0..a5 (SI), delta (28), Q_x (35),
    ybar1, ybar2, beta, and the ring's zeta, F, T, M."""
    cx = cx or _cx()
    a, b, al = prm["a"], prm["b"], prm["camber"]
    coeffs, omega1, omega2, theta0 = unscale(zc, a, b)
    beta, c, y1, y2, tanb = cx.patch_geometry(a, b, theta0, al)
    y_front = ca.fmax(y1, y2)
    (A,) = cx.relative_movement(a, y_front, al)
    (Qx,) = cx.camber_thrust(b, c, tanb, prm["G"] * A / prm["H"])
    (delta,) = cx.deflection(a, y_front, ring_out[0], al)
    return [theta0, omega1, omega2, *coeffs, delta, Qx, y1, y2, beta, *[ring_out[i] for i in range(4)]]


def pressure_expr(zc, prm, x, y, cx=None):
    """Eq (48): the model's q(x, y) (unclipped; the caller zeroes it outside the patch)."""
    cx = cx or _cx()
    a, b = prm["a"], prm["b"]
    coeffs, omega1, omega2, theta0 = unscale(zc, a, b)
    _, c, _, _, tanb = cx.patch_geometry(a, b, theta0, prm["camber"])
    w, wy = cx.wbar_value(*coeffs, c, tanb, x, y)
    inside = ca.logic_and(ca.fabs(x) <= b / 2, ca.fabs(y) <= c - tanb * x)
    return prm["K_m"] * (omega1 + omega2 * x - w) + prm["C_m"] * prm["speed"] * wy, inside


def assemble(n: int, formulation: str = "consistent"):
    """Coupled residual R(z, P) as SX; P = tire vector + (load, camber, speed)."""
    if formulation not in ring.FORMULATIONS:
        raise InputError("formulation", f"must be one of {ring.FORMULATIONS}, got {formulation!r}")
    Xr, Pr, r_ring, out_ring = ring.assemble(n, formulation)
    ring_res = ca.Function("ring_res", [Xr, Pr], [r_ring])
    ring_out = ca.Function("ring_out", [Xr, Pr], [out_ring])
    nr = ring.n_unknowns(n)
    z = ca.SX.sym("z", nr + N_CONTACT)
    P = ca.SX.sym("p", len(PARAM_NAMES) + len(OP_NAMES))
    prm = {k: P[i] for i, k in enumerate(PARAM_NAMES + OP_NAMES)}
    xr, zc = z[:nr], z[nr:]
    theta0 = zc[8]
    pr = ca.vertcat(P[: len(PARAM_NAMES)], theta0, prm["camber"], prm["speed"])
    rr = ring_res(xr, pr)
    ro = ring_out(xr, pr)
    rows = contact_rows(zc, ro, prm, formulation)
    R = ca.vertcat(RING_ROW_WEIGHT * rr, *rows)
    return z, P, R, ro, prm


def functions(n: int, formulation: str = "consistent") -> dict:
    """casadi.Functions of the coupled problem: residual, Newton step, ring outputs."""
    z, P, R, ro, prm = assemble(n, formulation)
    tag = f"{formulation}_n{n}"
    nr = ring.n_unknowns(n)
    report = ca.Function(f"coupled_report_{tag}", [z, P], [ca.vertcat(*report_rows(z[nr:], ro, prm))],
                         ["z", "p"], ["report"])
    xs, ys = ca.SX.sym("x"), ca.SX.sym("y")
    q, inside = pressure_expr(z[nr:], prm, xs, ys)
    pressure = ca.Function(f"coupled_pressure_{tag}", [z, P, xs, ys], [q, inside],
                           ["z", "p", "x", "y"], ["q", "inside"])
    residual = ca.Function(f"coupled_residual_{tag}", [z, P], [R], ["z", "p"], ["r"])
    jac = ca.Function(f"coupled_jacobian_{tag}", [z, P], [ca.jacobian(R, z)], ["z", "p"], ["J"])
    outputs = ca.Function(f"coupled_ring_outputs_{tag}", [z, P], [ro], ["z", "p"], ["zeta_F_T_M"])
    zm = ca.MX.sym("z", z.shape[0])
    pm = ca.MX.sym("p", P.shape[0])
    Rm = residual(zm, pm)
    dz = _newton_direction(jac, Rm, zm, pm, n)
    step = ca.Function(f"coupled_step_{tag}", [zm, pm], [zm - dz, ca.norm_inf(Rm)],
                       ["z", "p"], ["z_next", "residual_norm"])
    return {"residual": residual, "jacobian": jac, "outputs": outputs, "step": step,
            "report": report, "pressure": pressure}


def _newton_direction(jac, R, z, p, n):
    """J^-1 R by block elimination along the problem's structure (sparse QR per block).

    Unknowns [v | u, phi | contact], rows [in-plane (1) | out-of-plane (4), (6) | (56)-(70)]:
    J = [[A, 0, a], [B_v, B, b], [C_v, C_w, D]], where the ring rows depend on the contact
    unknowns only through theta0 (the last column: a, b have one non-zero column) and the
    in-plane rows not on u, phi.  Solving A, then B, then the 9 x 9 Schur complement is
    the same direction as one QR of J (to round-off) at about 30 % less time (make bench).
    """
    Jsp = jac.sparsity_out(0)
    N = Jsp.size1()
    iv, iw, ic = (list(range(0, n + 3)), list(range(n + 3, 3 * n + 8)), list(range(3 * n + 8, N)))
    rows, cols = (np.asarray(v) for v in Jsp.get_triplet())
    ring_rows = rows < ic[0]
    if np.any((rows < iw[0]) & (cols >= iw[0]) & (cols < ic[0])) or np.any(ring_rows & (cols >= ic[0])
                                                                            & (cols < ic[-1])):
        raise AssertionError("coupled Jacobian lost its block structure; use one QR of J")
    J = jac(z, p)
    Rv, Rw, Rc = R[iv], R[iw], R[ic]
    Xv = ca.solve(J[iv, iv], ca.horzcat(Rv, J[iv, ic[-1]]), "qr")
    Xw = ca.solve(J[iw, iw], ca.horzcat(Rw - ca.mtimes(J[iw, iv], Xv[:, 0]),
                                        J[iw, ic[-1]] - ca.mtimes(J[iw, iv], Xv[:, 1])), "qr")
    Cv, Cw, D = J[ic, iv], J[ic, iw], J[ic, ic]
    S = ca.horzcat(D[:, :-1], D[:, -1] - ca.mtimes(Cv, Xv[:, 1]) - ca.mtimes(Cw, Xw[:, 1]))
    dc = ca.solve(S, Rc - ca.mtimes(Cv, Xv[:, 0]) - ca.mtimes(Cw, Xw[:, 0]), "qr")
    dth = dc[-1]
    return ca.vertcat(Xv[:, 0] - Xv[:, 1] * dth, Xw[:, 0] - Xw[:, 1] * dth, dc)


@lru_cache(maxsize=8)
def casadi_functions(n: int, formulation: str):
    return functions(n, formulation)
