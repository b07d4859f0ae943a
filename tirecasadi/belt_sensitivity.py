"""The weak-form contact belt's sensitivities (issue 21; the default solve's): exact first derivatives
of a converged belt solution by the implicit function theorem, its partial derivatives from the
belt's own C over dual numbers (tirecasadi/csrc/tc_belt_tangent.cpp, compiled.belt_tangent).

A belt solution is u(theta0, end; p, Q): the belt's rows A(S) u + r(S) = 0 at the setup S =
tcg_belt_setup(theta0, end, p, Q) (tc_belt.c; the tensionless foundation's contact line frozen at
u's, which moves the rows only at second order), Q the ring table's TABLE_Q at theta0.  The outer
unknowns X close it:

* clamped ends (62): X = theta0, from (57) alone, g = upward_load(theta0, p, Q) - W = 0
  (upward_load_<formulation>, the C's tcg_load_row);
* the junction (default): X = (theta0, s, m, psi), G = (up57 - W, e - end) = 0, e the belt's own end
  (slope u_s, moment u_m W b, tilt u_psi: tc_junction.c junction_end) and up57 the setup's (57).

tct_belt_tangent gives every output's derivative along the directions of X (with Q's theta0
derivative) and of each parameter column (p's, and Q's through the speed and the tire); then
dX/dparameter = -G_X^-1 G_parameter and dy/dparameter = y_parameter + y_X dX/dparameter.  Q's
theta0 and V derivatives are the table's (the solve's own Q); its tire derivatives the full ring's at
the table's construction (TABLE_NODES x 1, 2, 4 intervals, the Richardson weights), with the
junction's tangents (inprocess.ring_functions "table_q": CasADi's rootfinder derivatives).

The outputs are those of tirecasadi.sensitivity.OUTPUT_NAMES: the report (the quintic's a0..a5 are
not the weak form's: NaN), the moments (56), (60) of the reported map (clipped where tensionless,
as Solution.iso's), the ISO view from
them (iso.from_moments, as Solution.iso) and the peak pressure by Danskin's theorem at the map's
maximiser in the basis' coordinates (xi, s) (found on a grid, polished by Newton).
"""
from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np

from . import compiled, condensed, functions, inprocess, iso, layout
from .peak import danskin
from .errors import SolveError

N_TQ, N_RQ = layout.SIZES["TABLE_Q"], layout.SIZES["RING_Q"]
N_SETUP, N_REPORT = len(layout.BELT_SETUP_NAMES), len(layout.REPORT_NAMES)
# a tangent seed: d theta0, d end (3), d p, d Q (csrc/tc_belt_tangent.cpp SEED_*)
SEED_TH, SEED_END, SEED_P = 0, 1, 4
SEED_Q = SEED_P + layout.N_PARAMS
N_SEED = SEED_Q + N_TQ
_BS = layout.index(layout.BELT_SETUP_NAMES)
_I_LOAD = layout.N_TIRE + layout.OP_NAMES.index("load")
_I_CAMBER = layout.N_TIRE + layout.OP_NAMES.index("camber")
_I_SPEED = layout.N_TIRE + layout.OP_NAMES.index("speed")
_I_A, _I_B = layout.TIRE_NAMES.index("a"), layout.TIRE_NAMES.index("b")
_COEF = [layout.REPORT_INDEX[f"a{k}"] for k in range(6)]
# the peak's maximiser: a grid in (xi, s), then Newton on central differences of q (step _PEAK_H:
# q is a polynomial of degree ~ 2 n_x in xi; the differences' error h^2 q'''/6 ~ 1e-8 q moves the
# maximiser by ~1e-9, below the derivative's tolerance)
_PEAK_GRID = 41
_PEAK_H = 1e-4
# two maxima whose values agree to this fraction of the peak are one tie (the map's round-off)
_PEAK_TIE = 1e-9


@lru_cache(maxsize=None)
def _table_seam() -> ca.Function:
    """The table's TABLE_Q at (theta0, V) (ring_table's Q, ring_table_junction's tangents) and its
    derivatives in theta0 and V: the solve's own Q (tc__belt_setup_at)."""
    th, V, tab = ca.MX.sym("theta0"), ca.MX.sym("speed"), ca.MX.sym("table", layout.SIZES["TABLE"])
    Q = functions.get("ring_table")(th, V, tab)[0]
    QJ = functions.get("ring_table_junction")(th, functions.get("ring_table_speed")(V, tab))
    Qt = ca.vertcat(Q, QJ)
    return ca.Function("table_seam", [th, V, tab], [Qt, ca.jacobian(Qt, ca.vertcat(th, V))])


@lru_cache(maxsize=None)
def _ring_table_q(formulation: str, end_condition: str, n: int) -> ca.Function:
    """The full ring's TABLE_Q at n intervals and its derivatives in the tire parameters."""
    th, V, T = ca.MX.sym("theta0"), ca.MX.sym("speed"), ca.MX.sym("tire", layout.N_TIRE)
    Q = inprocess.ring_functions(n, formulation, end_condition)["table_q"](th, V, T)
    return ca.Function("ring_table_q", [th, V, T], [Q, ca.jacobian(Q, T)])


def ring_tire_derivatives(formulation, end_condition, theta0, speed, tire_vector, junction=True):
    """dQ/dtire (TABLE_Q x N_TIRE) of the full ring at the table's construction: TABLE_NODES x 1, 2, 4
    intervals, combined by the table's Richardson weights (a linear combination: its derivative is
    the same one).  Without junction only the RING_Q rows (the clamped ends' setup reads no more)."""
    if not junction:
        _, J = inprocess.ring_response_derivatives(formulation, end_condition, theta0, speed, tire_vector,
                                         layout.TABLE_NODES, layout.TABLE_LEVELS)
        return np.vstack([J[:, 2:], np.zeros((N_TQ - N_RQ, layout.N_TIRE))])
    num, den = layout.RICHARDSON[layout.TABLE_LEVELS]
    J = 0.0
    for w, lev in zip(num, range(layout.TABLE_LEVELS)):
        _, j = _ring_table_q(formulation, end_condition, layout.TABLE_NODES * 2 ** lev)(theta0, speed, tire_vector)
        J = J + w * np.asarray(j, float)
    return J / den


@lru_cache(maxsize=None)
def _iso_parts() -> ca.Function:
    """The ISO view's fields (iso.flat of iso.from_moments, as Solution.iso) and their Jacobian in
    (load, camber, Q_x, c, b, W_q, M_q, Y_q)."""
    a = ca.SX.sym("a", 8)
    y = ca.vertcat(*iso.flat(iso.from_moments(*[a[k] for k in range(8)])).values())
    return ca.Function("iso_parts", [a], [y, ca.jacobian(y, a)])


@lru_cache(maxsize=None)
def _load_row(formulation: str) -> ca.Function:
    """(57) alone, g = upward_load(theta0, p, Q) - W (the clamped ends' theta0; tcg_load_row), and its
    derivatives in theta0, p, Q."""
    th, P, Q = ca.MX.sym("theta0"), ca.MX.sym("p", layout.N_PARAMS), ca.MX.sym("Q", N_RQ)
    g = functions.get(f"upward_load_{formulation}")(th, P, Q) - P[_I_LOAD]
    return ca.Function("load_row", [th, P, Q], [g, ca.jacobian(g, th), ca.jacobian(g, P), ca.jacobian(g, Q)])


@lru_cache(maxsize=None)
def _clamped_report(formulation: str) -> ca.Function:
    """The clamped ends' report (tc_solve_belt: tc_report_q at z = (theta0, omega1hat = omega1 / a,
    omega2)) and its derivatives in (z, p, Q)."""
    z, P, Q = ca.MX.sym("z", layout.N_Z), ca.MX.sym("p", layout.N_PARAMS), ca.MX.sym("Q", N_RQ)
    r = functions.get(f"report_{formulation}")(z, P, Q)
    return ca.Function("clamped_report", [z, P, Q], [r, ca.jacobian(r, z), ca.jacobian(r, P), ca.jacobian(r, Q)])


class BeltPoint:
    """A belt solution's base point for its tangent: theta0, end, p, Q, u and the tangent's call."""

    def __init__(self, sol):
        st = sol.belt
        self.sol, self.state = sol, st
        self.nx, self.ny = sol.basis
        self.nb = 2 * self.nx * self.ny
        self.u = np.asarray(st.u, float)
        self.nu = self.u.size
        self.junction = sol.ends == "junction"
        self.theta0 = float(self.u[-1])
        self.p = np.asarray(sol.params, float)
        W, b = self.p[_I_LOAD], self.p[_I_B]
        # the junction's end of u (tc_belt.c of_belt: slope, moment u_m W b, tilt); unused when clamped
        self.end = (np.array([self.u[self.nb], self.u[self.nb + 2] * W * b, self.u[self.nb + 1]]) if self.junction
                    else np.zeros(3))
        tab = st.prep[layout.PREP_TABLE:]
        Qt, J = (np.asarray(v, float) for v in _table_seam()(self.theta0, sol.speed, tab))
        self.Q, self.Q_th, self.Q_V = Qt.ravel(), J[:, 0], J[:, 1]
        self.o_u, self.o_S = 0, self.nu
        self.o_rep = self.nu + N_SETUP
        self.o_mom = self.o_rep + N_REPORT
        self.o_pts = self.o_mom + 3

    def tangent(self, seeds, points=None, at_map=False):
        """(value, deriv) of tct_belt_tangent along the columns of seeds (N_SEED x k)."""
        st, value, deriv = compiled.belt_tangent(self.nx, self.ny, self.state.code, self.theta0, self.end, self.p,
                                                 self.Q, self.u, np.asarray(seeds, float).T, points, at_map)
        if st != compiled.CONVERGED:
            raise SolveError("the belt's tangent (tct_belt_tangent)", math.nan, 0.0, {"status": st})
        modes = slice(0, self.nu - 1)       # (theta0's slot is copied, not solved)
        gap = np.max(np.abs(value[modes] - self.u[modes])) / max(np.max(np.abs(self.u[modes])), 1e-300)
        # the tangent's solve at u's contact line reproduces u: to the rows' round-off times the basis'
        # condition (measured <= 1e-12); a larger gap is another contact line, whose derivatives are not u's
        if not gap <= 1e-8:
            raise SolveError("the belt's tangent: its solve at u's contact line does not give u back", gap, 1e-8, {})
        return value, deriv.T


def derivatives(sol, dP, cols, names, peak=True):
    """(seeds, dy, notes): the total seeds d(theta0, end, p, Q)/dparameter (N_SEED x n_param; for
    Sensitivities.pressure) and dy/dparameter over OUTPUT_NAMES, the columns in cols computed (the
    others 0); dP = dp/dparameter (N_PARAMS x n_param), names the parameters' (for the notes)."""
    B = BeltPoint(sol)
    n_par = dP.shape[1]
    need_tire = bool(np.any(dP[: layout.N_TIRE][np.array(layout.RING_MASK)][:, cols] != 0))
    Q_T = np.zeros((N_TQ, layout.N_TIRE))
    if need_tire:
        Q_T = ring_tire_derivatives(sol.formulation, sol.readings["end_condition"], B.theta0, sol.speed,
                                    np.array(sol.tire.vector()), B.junction)
    # the parameters' explicit directions: p, and Q through the speed and the tire
    Dp = np.zeros((N_SEED, n_par))
    Dp[SEED_P:SEED_Q] = dP
    Dp[SEED_Q:] = np.outer(B.Q_V, dP[_I_SPEED]) + Q_T @ dP[: layout.N_TIRE]
    # X's directions: theta0 (Q along with it), then the junction's end
    nX = 4 if B.junction else 1
    DX = np.zeros((N_SEED, nX))
    DX[SEED_TH, 0] = 1.0
    DX[SEED_Q:, 0] = B.Q_th
    for k in range(1, nX):
        DX[SEED_END + k - 1, k] = 1.0
    # the peak's maximisers (Danskin: q's derivative there, the point held in (xi, s)) in the same pass
    peak_at = peak_points(B) if peak else None
    value, D = B.tangent(np.hstack([DX, Dp[:, cols]]), points=None if peak_at is None else np.array(peak_at[1]),
                         at_map=True)
    dX_dir, dp_dir = D[:, :nX], np.zeros((D.shape[0], n_par))
    dp_dir[:, cols] = D[:, nX:]
    # G_X, G_parameter of the outer rows
    if B.junction:
        GX, Gp = (_junction_rows(B, value, d, dirs) for d, dirs in ((dX_dir, DX), (dp_dir, Dp)))
    else:
        g, g_th, g_p, g_Q = (np.asarray(v, float) for v in _load_row(sol.formulation)(B.theta0, B.p, B.Q[:N_RQ]))
        GX = np.atleast_2d(g_th + g_Q @ B.Q_th[:N_RQ])
        Gp = g_p @ dP + g_Q @ Dp[SEED_Q:SEED_Q + N_RQ]
        Gp = np.atleast_2d(Gp)
    dX = -np.linalg.solve(GX, Gp)                       # nX x n_par
    Dt = dp_dir + dX_dir @ dX                           # every output's total derivative
    seeds = Dp + DX @ dX
    dy = _outputs(B, value, Dt, seeds, sol)
    notes = {}
    d_peak = np.full(n_par, np.nan)
    if peak:
        d_peak = _peak_derivative(B, peak_at, Dt[B.o_pts:], notes, names)
    matrix = np.vstack([dy, d_peak[None, :]])
    notes["values"] = _values(B, value, sol, notes.get("peak_value", float(sol.peak_pressure)))
    return seeds, matrix, notes


def _values(B, value, sol, peak):
    """The outputs' values (OUTPUT_NAMES order): the report, the moments, the ISO view, the peak."""
    rep = np.array([sol.report[k] for k in layout.REPORT_NAMES], float)
    mom = value[B.o_mom:B.o_mom + 3]
    a, b = B.p[_I_A], B.p[_I_B]
    args = np.array([B.p[_I_LOAD], B.p[_I_CAMBER], rep[layout.REPORT_INDEX["camber_thrust"]], a * B.theta0, b, *mom])
    y, _ = (np.asarray(v, float).ravel() for v in _iso_parts()(args))
    return np.concatenate([rep, mom, y, [peak]])


def _junction_rows(B, value, d, dirs):
    """dG along directions (the tangent's derivatives d, their seeds dirs): G = (up57 - W, u_s - s,
    u_m W b - m, u_psi - psi) (tc_junction.c junction_rows, unscaled: the IFT does not see the scale)."""
    nb, oS = B.nb, B.o_S
    W, b, um = value[oS + _BS["W"]], value[oS + _BS["b"]], value[nb + 2]
    dW, db = d[oS + _BS["W"]], d[oS + _BS["b"]]
    G = np.zeros((4, d.shape[1]))
    G[0] = d[oS + _BS["up57"]] - dW
    G[1] = d[nb] - dirs[SEED_END]
    G[2] = d[nb + 2] * W * b + um * dW * b + um * W * db - dirs[SEED_END + 1]
    G[3] = d[nb + 1] - dirs[SEED_END + 2]
    return G


def _outputs(B, value, Dt, seeds, sol):
    """dy/dparameter of the outputs but the peak: the report, the moments, the ISO view."""
    n_par = Dt.shape[1]
    if B.junction:
        d_rep = Dt[B.o_rep:B.o_rep + N_REPORT].copy()
    else:
        # the clamped ends' report at z = (theta0, omega1 / a, omega2) (tc_solve_belt)
        z = np.zeros(layout.N_Z)
        a = B.p[_I_A]
        z[layout.Z["theta0"]], z[layout.Z["omega1hat"]], z[layout.Z["omega2"]] = B.theta0, B.u[B.nb] / a, B.u[B.nb + 1]
        _, r_z, r_p, r_Q = (np.asarray(v, float) for v in _clamped_report(sol.formulation)(z, B.p, B.Q[:N_RQ]))
        dz = np.zeros((layout.N_Z, n_par))
        dz[layout.Z["theta0"]] = seeds[SEED_TH]
        dz[layout.Z["omega1hat"]] = Dt[B.nb] / a - B.u[B.nb] / a ** 2 * seeds[SEED_P + _I_A]
        dz[layout.Z["omega2"]] = Dt[B.nb + 1]
        d_rep = r_z @ dz + r_p @ seeds[SEED_P:SEED_Q] + r_Q @ seeds[SEED_Q:SEED_Q + N_RQ]
    d_rep[_COEF] = np.nan                     # the quintic's coefficients are not the weak form's
    d_mom = Dt[B.o_mom:B.o_mom + 3]
    rep = np.array([sol.report[k] for k in layout.REPORT_NAMES], float)
    # ISO: iso.from_moments(load, camber, Q_x, c = a theta0, b, W_q, M_q, Y_q) (Solution.iso)
    mom = value[B.o_mom:B.o_mom + 3]
    a, b = B.p[_I_A], B.p[_I_B]
    args = np.array([B.p[_I_LOAD], B.p[_I_CAMBER], rep[layout.REPORT_INDEX["camber_thrust"]], a * B.theta0, b, *mom])
    d_args = np.vstack([seeds[SEED_P + _I_LOAD], seeds[SEED_P + _I_CAMBER], d_rep[layout.REPORT_INDEX["camber_thrust"]],
                        seeds[SEED_P + _I_A] * B.theta0 + a * seeds[SEED_TH], seeds[SEED_P + _I_B], d_mom])
    _, J = (np.asarray(v, float) for v in _iso_parts()(args))
    return np.vstack([d_rep, d_mom, J @ d_args])


def peak_points(B):
    """(peak, [(xi, s), ..]): the reported map's maximum and its maximisers in the basis' coordinates
    (more than one where it is tied, within _PEAK_TIE: the mirror images at camber 0), each from a
    local maximum of a _PEAK_GRID^2 grid polished by Newton on central differences (along the edge
    when it lies on one)."""
    g = np.linspace(-1.0, 1.0, _PEAK_GRID)
    q, _ = B.state.grid(g, g)
    q = np.asarray(q, float).reshape(g.size, g.size)
    pad = np.pad(q, 1, constant_values=-np.inf)
    neigh = np.max([pad[1 + di: 1 + di + g.size, 1 + dj: 1 + dj + g.size]
                    for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj], axis=0)
    top = q.max()
    cand = [c for c in np.argwhere(q >= neigh) if q[tuple(c)] >= top - 1e-3 * abs(top)]
    pts = [_polish(B, np.array([g[i], g[j]])) for i, j in cand]
    best = max(v for v, _ in pts)
    uniq = []
    for v, x in sorted(pts, key=lambda t: -t[0]):
        if v >= best - _PEAK_TIE * abs(best) and all(np.max(np.abs(x - y)) > 1e-6 for y in uniq):
            uniq.append(x)
    return best, uniq


def peak_point(B):
    """(peak, (xi, s)): the map's maximum and its first maximiser (peak_points)."""
    best, pts = peak_points(B)
    return best, pts[0]


def _polish(B, x):
    """(q, (xi, s)) of Newton on central differences of q from x (see peak_points)."""
    h = _PEAK_H
    for _ in range(40):
        free = [k for k in range(2) if abs(x[k]) < 1.0]
        if not free:
            break
        # the stencil kept inside [-1, 1] (shifted off an edge it is not on)
        c = np.clip(x, -1.0 + h, 1.0 - h)
        xi, s = np.array([c[0] - h, c[0], c[0] + h]), np.array([c[1] - h, c[1], c[1] + h])
        Q9 = np.asarray(B.state.grid(xi, s)[0], float).reshape(3, 3)
        gr = np.array([(Q9[2, 1] - Q9[0, 1]), (Q9[1, 2] - Q9[1, 0])]) / (2 * h)
        H = np.array([[Q9[2, 1] - 2 * Q9[1, 1] + Q9[0, 1], (Q9[2, 2] - Q9[2, 0] - Q9[0, 2] + Q9[0, 0]) / 4],
                      [0.0, Q9[1, 2] - 2 * Q9[1, 1] + Q9[1, 0]]]) / h ** 2
        H[1, 0] = H[0, 1]
        gr = gr + H @ (x - c)                 # the gradient at x (the stencil's centre may be shifted)
        Hf = H[np.ix_(free, free)]
        step = np.zeros(2)
        try:
            step[free] = -np.linalg.solve(Hf, gr[free])
        except np.linalg.LinAlgError:
            break
        if np.any(np.linalg.eigvalsh(Hf) >= 0):          # not a maximum's neighbourhood: a short ascent
            step[free] = np.clip(gr[free] * 1e-3, -0.05, 0.05)
        x_new = np.clip(x + step, -1.0, 1.0)
        done = np.max(np.abs(x_new - x)) < 1e-12
        x = x_new
        if done:
            break
    return float(np.asarray(B.state.grid(x[:1], x[1:])[0]).ravel()[0]), x


def _peak_derivative(B, peak_at, d_q, notes, names):
    """d(peak)/dparameter by Danskin's theorem: dq at the maximiser held fixed in (xi, s) (d_q, the
    tangent's at each maximiser), after the maximum's check against the solution's grid maximum;
    NaN where tied maximisers' derivatives differ (the peak has none there: notes say so)."""
    peak, pts = peak_at
    grid_peak = float(B.sol.peak_pressure)
    # the polished maximum is at least the solution's grid maximum (to the map's round-off), and
    # within the grid's resolution of it (201 x 201 points: ~1e-4 of the peak)
    if not (peak >= grid_peak * (1 - 1e-12) and peak <= grid_peak * (1 + 1e-3)):
        raise SolveError("the peak pressure's maximiser", abs(peak - grid_peak) / grid_peak, 1e-3,
                         {"peak (grid)": grid_peak, "peak (polished)": peak})
    return danskin(peak, pts, d_q, notes, names)


def pressure(sol, seeds, x, y):
    """dq/dparameter at the points (x, y) [m] (flat arrays) for the seeds' columns: the reported
    map's (0 where q <= 0 and outside the patch)."""
    B = BeltPoint(sol)
    pts = np.column_stack([x, y])
    value, D = B.tangent(seeds, points=pts)
    q = value[B.o_pts:]
    _, inside = B.state.pressure(x, y)
    keep = np.asarray(inside) != 0
    if sol.foundation == "tensionless":       # the reported map is max(q, 0) there
        keep &= q > 0
    return np.where(keep[:, None], D[B.o_pts:], 0.0)
