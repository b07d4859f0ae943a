"""The in-process backend (backend="casadi"): the same model evaluated by CasADi in Python.

Composes the generated Functions (tirecasadi.functions) and the ring's node kernels
(generated/ring_kernels.py, the same SymPy expressions as the compiled kernels, in double):

* the full ring at n intervals: each kernel becomes one casadi.Function mapped over the
  nodes (``Function.map``), the gathers apply the apex reflections (11), (18), (19); the
  in-plane rows are solved by CasADi's Newton rootfinder, the linear out-of-plane rows for
  the two forcings (f_alpha, f_tan) likewise;
* the coupled problem on the nine unknowns z by CasADi's Newton rootfinder, with Q from the
  table Function or from the full ring (nested rootfinders; CasADi differentiates through
  them by the implicit function theorem).

The compiled backend runs hand-written Newton loops in C over the same expressions; the two
agree to the ring's conditioning floor in double (docs/model.md, "Accuracy").
"""
from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np

from . import functions, layout
from .generated import ring_kernels as K

N_COEF = len(K.RING_COEF)
IC = {n: i for i, n in enumerate(K.RING_COEF)}


def _kernel(name: str, ns: int, n_rows: int, coef: bool = True) -> ca.Function:
    s = ca.SX.sym("s", ns)
    c = ca.SX.sym("c", N_COEF)
    fn = getattr(K, name)
    out = fn(s, c) if coef else fn(s)
    return ca.Function(name, [s, c] if coef else [s], [ca.vertcat(*out[:n_rows])])


def _v_ext(v, n):
    """v_k for k = -3..n+3 (index k + 3): v_n = 0, v_(n+j) = -v_(n-j) (11)."""
    return ca.vertcat(v, 0, -v[n + 2], -v[n + 1], -v[n])


def _u_ext(u, n):
    """u_k for k = -2..n+2 (index k + 2): u_(n+j) = u_(n-j) (18)."""
    return ca.vertcat(u, u[n + 1], u[n])


def _phi_ext(phi, n):
    """phi_k for k = -1..n+1 (index k + 1): phi_(n+j) = phi_(n-j) (19)."""
    return ca.vertcat(phi, phi[n])


def _rows(M, j, count):
    return M[j: j + count].T


@lru_cache(maxsize=16)
def ring_functions(n: int, formulation: str, end_condition: str | None = None) -> dict:
    """casadi.Functions of the full ring at n intervals: coefficients, in-plane and
    out-of-plane residuals, their rootfinders, the contact-end values, and the response Q
    ("response"; "table_q": Q and the junction's tangents, layout TABLE_Q).
    end_condition (layout END_CONDITIONS; None: the formulation's) picks the out-of-plane end rows
    (20), (21) and the third condition (the C driver's KERNELS likewise)."""
    f = formulation
    fe = end_condition or layout.READINGS[f]["end_condition"]
    coef = _kernel(f"ring_coef_{f}", layout.N_TIRE + 3, N_COEF, coef=False)
    ip_row = _kernel(f"ring_ip_row_{f}", 7, 1).map(n)
    ip_end = _kernel(f"ring_ip_end_{f}", 7, 3)    # v_(-2..2), then the paper's junction (rot_end, m_end) = 0
    oop_row = _kernel(f"ring_oop_row_{f}", 10, 2).map(n + 1)
    oop_end = _kernel(f"ring_oop_end_{fe}", 14, 3)
    end = _kernel(f"ring_end_{f}", 10, 4)

    c = ca.MX.sym("c", N_COEF)
    v = ca.MX.sym("v", n + 3)
    ve = _v_ext(v, n)
    S = ca.vertcat(*[_rows(ve, j, n) for j in range(7)])          # v_(k-3+j), k = 0..n-1
    r_ip = ca.vertcat(ip_end(ca.vertcat(ve[1:6], 0, 0), c), ip_row(S, ca.repmat(c, 1, n)).T)
    inplane = ca.Function("inplane", [v, c], [r_ip])
    # the same rows with the junction's end rotation and moment (rot_end, m_end) as parameters (the
    # consistent junction's tangents, layout RING_JUNCTION; the C's tc_ring_solve dQe)
    jrm = ca.MX.sym("junction", 2)
    r_ipj = ca.vertcat(ip_end(ca.vertcat(ve[1:6], jrm), c), ip_row(S, ca.repmat(c, 1, n)).T)
    inplane_j = ca.Function("inplane_junction", [v, ca.vertcat(c, jrm)], [r_ipj])

    nw = 2 * n + 5
    x = ca.MX.sym("x", nw)                                        # u_-2..u_n, phi_-1..phi_n
    fa, ft = ca.MX.sym("f_alpha"), ca.MX.sym("f_tan")
    u, phi = x[: n + 3], x[n + 3:]
    ue, pe = _u_ext(u, n), _phi_ext(phi, n)
    Sw = ca.vertcat(*[_rows(ue, j, n + 1) for j in range(5)], *[_rows(pe, j, n + 1) for j in range(3)],
                    _rows(ve, 2, n + 1), _rows(ve, 4, n + 1))      # node k = 0..n
    int_u = c[IC["h"]] * (0.5 * u[2] + ca.sum1(u[3: n + 2]) + 0.5 * u[n + 2])
    r_end = oop_end(ca.vertcat(ue[0:5], pe[0:3], ve[2:5], int_u, fa, ft), c)
    r_oop = ca.vertcat(r_end, ca.vec(oop_row(Sw, ca.repmat(c, 1, n + 1))))
    outofplane = ca.Function("outofplane", [x, ca.vertcat(v, c, fa, ft)], [r_oop])

    # Out-of-plane by QR: CSparse's LU left the paper formulation's rows (the dense int_u row
    # of (22)) at ~1e-7 after 40 steps; QR solves them to the round-off floor in a few.  The
    # in-plane rows by CSparse (1e-8 against the long-double solve; QR gave 2e-7).
    opts = {"abstol": 1e-15, "abstolStep": 1e-17, "max_iter": 40, "error_on_fail": False}
    rf_v = ca.rootfinder("ring_inplane", "newton", inplane, {**opts, "linear_solver": "csparse"})
    rf_x = ca.rootfinder("ring_outofplane", "newton", outofplane, {**opts, "linear_solver": "qr"})
    rf_vj = ca.rootfinder("ring_inplane_junction", "newton", inplane_j, {**opts, "linear_solver": "csparse"})

    def end_values(vv, xx, coefficients):
        vx = _v_ext(vv, n)
        ux, px = _u_ext(xx[: n + 3], n), _phi_ext(xx[n + 3:], n)
        return end(ca.vertcat(vx[1:6], ux[1], ux[3], px[0:3]), coefficients)

    tire = ca.MX.sym("tire", layout.N_TIRE)
    th, V = ca.MX.sym("theta0"), ca.MX.sym("speed")
    cc = coef(ca.vertcat(tire, th, V, n))
    vs = rf_v(ca.DM.zeros(n + 3), cc)
    xa = rf_x(ca.DM.zeros(nw), ca.vertcat(vs, cc, 1, 0))
    xt = rf_x(ca.DM.zeros(nw), ca.vertcat(vs, cc, 0, 1))
    ea, et = end_values(vs, xa, cc), end_values(vs, xt, cc)
    Q = ca.vertcat(ea[0], ea[1], ea[2], et[2], ea[3], et[3])       # layout RING_Q
    iq = layout.index(layout.RING_Q_NAMES)
    assert [iq[k] for k in ("zeta", "F", "T_alpha", "T_tan", "M_alpha", "M_tan")] == list(range(6))
    rn_v = ca.norm_inf(inplane(vs, cc))
    # the out-of-plane rows scale with the size of the unit-forcing responses
    rn_x = ca.fmax(ca.norm_inf(outofplane(xa, ca.vertcat(vs, cc, 1, 0))) / ca.fmax(1, ca.norm_inf(xa)),
                   ca.norm_inf(outofplane(xt, ca.vertcat(vs, cc, 0, 1))) / ca.fmax(1, ca.norm_inf(xt)))
    response = ca.Function("ring_response", [th, V, tire], [Q], ["theta0", "speed", "tire"], ["Q"])
    # TABLE_Q: Q, then its tangents by the junction's end rotation and end moment at (0, 0)
    jr = ca.MX.sym("rot_m", 2)
    vj = rf_vj(ca.DM.zeros(n + 3), ca.vertcat(cc, jr))
    xaj = rf_x(ca.DM.zeros(nw), ca.vertcat(vj, cc, 1, 0))
    xtj = rf_x(ca.DM.zeros(nw), ca.vertcat(vj, cc, 0, 1))
    eaj, etj = end_values(vj, xaj, cc), end_values(vj, xtj, cc)
    Qj = ca.vertcat(eaj[0], eaj[1], eaj[2], etj[2], eaj[3], etj[3])
    QJ = ca.Function("qj", [th, V, tire, jr], [ca.vec(ca.jacobian(Qj, jr))])(th, V, tire, ca.DM.zeros(2))
    table_q = ca.Function("ring_table_q", [th, V, tire], [ca.vertcat(Q, QJ)], ["theta0", "speed", "tire"], ["Q"])
    solution = ca.Function("ring_solution", [th, V, tire], [vs, xa, xt, Q, rn_v, rn_x],
                           ["theta0", "speed", "tire"], ["v", "x_alpha", "x_tan", "Q", "rn_inplane", "rn_outofplane"])
    return {"response": response, "table_q": table_q, "solution": solution, "inplane": inplane,
            "outofplane": outofplane}


@lru_cache(maxsize=32)
def coupled_rootfinder(formulation: str, ring: str, n: int = 0, end_condition: str | None = None):
    """Newton on z: R(z; p, data) = contact(z, p, Q(theta0)), data = the table or the tire."""
    z = ca.MX.sym("z", layout.N_Z)
    P = ca.MX.sym("p", layout.N_PARAMS)
    speed = P[layout.N_TIRE + layout.OP_NAMES.index("speed")]
    th = z[layout.Z["theta0"]]
    if ring == "table":
        data = ca.MX.sym("table", layout.N_TABLE)
        Q = functions.get("ring_table")(th, speed, data)[0]
    else:
        data = ca.MX.sym("tire", 0)
        Q = ring_functions(n, formulation, end_condition)["response"](th, speed, P[: layout.N_TIRE])
    R = functions.get(f"contact_{formulation}")(z, P, Q)
    res = ca.Function("coupled", [z, ca.vertcat(P, data)], [R])
    rf = ca.rootfinder("coupled_newton", "newton", res, {"abstol": 1e-12, "max_iter": 30,
                                                          "error_on_fail": False, "linear_solver": "csparse"})
    q_of = ca.Function("Q", [z, ca.vertcat(P, data)], [Q])
    return rf, res, q_of


def solve(formulation: str, ring: str, params, data, z0, n: int = 0, end_condition: str | None = None):
    """(z, residual norm, iterations, Q) by CasADi's Newton from z0."""
    rf, res, q_of = coupled_rootfinder(formulation, ring, n, None if ring == "table" else end_condition)
    pd = np.concatenate([np.asarray(params, float), np.asarray(data, float)])
    z = np.asarray(rf(z0, pd), float).ravel()
    rn = float(ca.norm_inf(res(z, pd)))
    return z, rn, int(rf.stats().get("iter_count", -1)), np.asarray(q_of(z, pd), float).ravel()


def evaluate(name: str, *args):
    """One generated Function on numbers: a tuple of numpy arrays."""
    out = functions.get(name)(*args)
    out = out if isinstance(out, tuple) else (out,)
    return tuple(np.asarray(o, float) for o in out)


# ---------------------------------------------------------------- the ring's tire derivatives
@lru_cache(maxsize=None)
def _ring_q(formulation: str, end_condition: str, n: int) -> ca.Function:
    """The full ring's Q at n intervals and its derivatives in (theta0, V, tire): CasADi
    differentiates its Newton solves (rootfinder) by the implicit function theorem."""
    th, V, T = ca.MX.sym("theta0"), ca.MX.sym("speed"), ca.MX.sym("tire", layout.N_TIRE)
    Q = ring_functions(n, formulation, end_condition)["response"](th, V, T)
    return ca.Function("ring_q", [th, V, T], [Q, ca.jacobian(Q, ca.vertcat(th, V, T))])


def ring_response_derivatives(formulation, end_condition, theta0, speed, tire_vector, n, levels):
    """(Q, dQ/d(theta0, V, tire)) of the full ring at n, 2n, .. intervals, Richardson-combined over
    `levels` as the table is built: a linear combination, so its derivative is the same one."""
    num, den = layout.RICHARDSON[levels]        # (the table's weights: tirecasadi.c richardson)
    Q, J = 0.0, 0.0
    for w, lev in zip(num, range(levels)):
        q, j = _ring_q(formulation, end_condition, n * 2 ** lev)(theta0, speed, tire_vector)
        Q, J = Q + w * np.asarray(q, float).ravel(), J + w * np.asarray(j, float)
    return Q / den, J / den
