"""Exact first derivatives of a solution (issue 21): every output with respect to the operating
point and every tire parameter, by the implicit function theorem on the solve's unknowns.

A converged solve of the paper's scheme satisfies R(z; p, Q(theta0, V; tire)) = 0: the nine
contact rows (56), (57), (60), (67)-(70) (the contact_<formulation> Function) in the unknowns z
(layout Z), the parameters p (layout TIRE + OP + READING) and the ring's response Q at the contact
end (layout RING_Q).  With every partial derivative from CasADi's AD of the same Functions the
solve evaluates,

    dR/dz = R_z + R_Q Q_theta0 e_theta0^T,        dR/dp = R_p + R_Q Q_p,
    dz/dp = -(dR/dz)^-1 dR/dp,                    dy/dp = y_z dz/dp + y_p + y_Q (Q_theta0 dtheta0/dp + Q_p)

for the outputs y (the report_<formulation> Function, the pressure moments, the ISO view, the
contact length and area).  Q's derivatives: in theta0 and V those of the solve's own Q (the ring
table's Function, or the full ring's at the solve's nodes); in the tire parameters the full ring's
at that theta0, differentiated through its Newton solves (CasADi's rootfinder derivatives) at the
table's own construction (TABLE_NODES x 1, 2, 4 and its Richardson weights), never the table's fit
in theta0.  A derived tire parameter (layout DERIVED) follows its sources (the tire_derived
Function's Jacobian); its own column is the derivative with it set as an override (Tire.replace).

The peak pressure's derivative is Danskin's: the partial derivative of q at its maximiser in the
patch's fixed coordinates (xi = 2x/b, s = y/ybar(x)), where the maximiser is unique; where the
maximum is attained at two points whose derivatives differ it has none (NaN, with the reason in
``Sensitivities.notes``).  ``Sensitivities.pressure(x, y, parameter)`` is dq/dparameter at fixed
points (x, y) of the paper's frame (0 outside the patch and where the map is clipped).

docs/model.md, "Sensitivities"; tests/test_sensitivities.py (against central differences).
"""
from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np

from . import compiled, condensed, functions, inprocess, inputs, iso, layout
from .inprocess import ring_response_derivatives  # noqa: F401  (the ring's tire derivatives)
from .peak import danskin
from .errors import InputError, SolveError, _rebuild

# the outputs beyond the report: the pressure moments (closed form, as Solution.iso), the ISO 8855
# view (forces, moments, inclination, the patch's length, width and area, the centre of pressure), the peak
EXTRA_OUTPUTS = ([("W_q", "N"), ("M_q", "N m"), ("Y_q", "N m")]
                 + [("iso_" + k, u) for k, u in iso.UNITS.items()])     # the ISO view's fields (iso.flat)
OUTPUTS = list(layout.REPORT) + EXTRA_OUTPUTS + [("peak_pressure", "Pa")]
OUTPUT_NAMES = tuple(o[0] for o in OUTPUTS)
OUTPUT_UNITS = dict(OUTPUTS)
OP_PARAMETERS = [("load", "N"), ("camber", "rad"), ("inclination", "rad"), ("speed", "m/s")]
PARAMETERS = [(t[0], t[2]) for t in layout.TIRE] + OP_PARAMETERS
PARAMETER_NAMES = tuple(p[0] for p in PARAMETERS)
PARAMETER_UNITS = dict(PARAMETERS)
_I_TH = layout.Z["theta0"]
_I_SPEED = layout.N_TIRE + layout.OP_NAMES.index("speed")
# the peak's maximiser: a grid in (xi, s) to find it, then Newton on the gradient to this step
_PEAK_GRID = 25
_PEAK_XTOL = 1e-13
# two maxima whose values agree to this fraction of the peak are one tie (the map's round-off)
_PEAK_TIE = 1e-9


@lru_cache(maxsize=None)
def _contact_parts(formulation: str) -> ca.Function:
    """The contact rows' and the outputs' partial derivatives at (z, p, Q) (in-process AD)."""
    z, P, Q = ca.MX.sym("z", layout.N_Z), ca.MX.sym("p", layout.N_PARAMS), ca.MX.sym("Q", layout.N_Q)
    R = functions.get(f"contact_{formulation}")(z, P, Q)
    y = _outputs(z, P, Q, formulation)
    return ca.Function("sensitivity_parts", [z, P, Q],
                       [ca.jacobian(R, z), ca.jacobian(R, P), ca.jacobian(R, Q),
                        y, ca.jacobian(y, z), ca.jacobian(y, P), ca.jacobian(y, Q)])


def _outputs(z, P, Q, formulation):
    """The outputs OUTPUTS but the peak, as CasADi expressions of (z, p, Q): the report, the pressure
    moments and the ISO view of them (iso.from_moments, as Solution.iso)."""
    rep = functions.get(f"report_{formulation}")(z, P, Q)
    mom = functions.get("pressure_moments")(z, P)
    W_q, M_q, Y_q = mom[0], mom[1], mom[2]
    a, b = P[layout.TIRE_NAMES.index("a")], P[layout.TIRE_NAMES.index("b")]
    load, camber = (P[layout.N_TIRE + layout.OP_NAMES.index(k)] for k in ("load", "camber"))
    c = a * z[_I_TH]                                # the patch's mean half length a theta0 (27)
    view = iso.from_moments(load, camber, rep[layout.REPORT_INDEX["camber_thrust"]], c, b, W_q, M_q, Y_q)
    return ca.vertcat(rep, W_q, M_q, Y_q, *iso.flat(view).values())


@lru_cache(maxsize=None)
def _table_q() -> ca.Function:
    """The ring table's Q at (theta0, V) and its derivatives in theta0 and V (the solve's own Q)."""
    th, V, tab = ca.MX.sym("theta0"), ca.MX.sym("speed"), ca.MX.sym("table", layout.N_TABLE)
    Q = functions.get("ring_table")(th, V, tab)[0]
    return ca.Function("table_q", [th, V, tab], [Q, ca.jacobian(Q, ca.vertcat(th, V))])


@lru_cache(maxsize=None)
def _derived_jacobian_fn() -> ca.Function:
    t, m = ca.MX.sym("tire", layout.N_TIRE), ca.MX.sym("override", len(layout.DERIVED))
    return ca.Function("derived_jac", [t, m], [ca.jacobian(functions.get("tire_derived")(t, m), t)])


def _derived_jacobian(tire) -> np.ndarray:
    """d(tire vector)/d(tire parameters): the derived ones (layout DERIVED, not overrides) follow
    their sources; a derived parameter's own column is that of it set as an override (as
    Tire.replace does: the derived ones that depend on it still follow it)."""
    names = list(layout.DERIVED)
    mask = [1.0 if k in tire.overrides else 0.0 for k in names]
    fn = _derived_jacobian_fn()
    D = np.asarray(fn(tire.vector(), mask), float)
    for j, k in enumerate(names):
        if k not in tire.overrides:
            i = layout.TIRE_NAMES.index(k)
            m = list(mask)
            m[j] = 1.0
            D[:, i] = np.asarray(fn(tire.vector(), m), float)[:, i]
    return D


class Sensitivities:
    """dy/dp of one solution: ``S[output, parameter]`` (SI), ``S.outputs``, ``S.parameters``,
    ``S.matrix`` (outputs x parameters), ``S.units(output, parameter)``, ``S.to_pandas()``,
    ``S.pressure(x, y, parameter)``; ``S.solution`` the solve it differentiates."""

    def __init__(self, solution, matrix, outputs, parameters, dz, dP, notes, belt_seeds=None):
        self.solution = solution
        self.matrix = matrix
        self.outputs = tuple(outputs)
        self.parameters = tuple(parameters)
        self._dz, self._dP = dz, dP          # dz/dparameter, dp/dparameter (columns as parameters)
        self._seeds = belt_seeds             # the weak-form belt's: d(theta0, end, p, Q)/dparameter
        notes = dict(notes)
        # the outputs' values at the solution (SI; the peak: the maximum the derivative is of)
        self.values = dict(zip(self.outputs, (float(v) for v in notes.pop("values"))))
        self.notes = notes
        self._row = {n: i for i, n in enumerate(self.outputs)}
        self._col = {n: i for i, n in enumerate(self.parameters)}

    def __repr__(self) -> str:
        return (f"<Sensitivities of {len(self.outputs)} outputs to {len(self.parameters)} parameters at "
                f"W={self.solution.load:g} N, camber={self.solution.camber:g} rad, V={self.solution.speed:g} m/s>")

    def _index(self, what, name, table):
        if not isinstance(name, str) or name not in table:
            raise InputError(what, f"{name!r} is not one of {list(table)}")
        return table[name]

    def __getitem__(self, key):
        if not (isinstance(key, tuple) and len(key) == 2):
            raise InputError("key", "S[output, parameter], e.g. S['theta0', 'load']")
        return float(self.matrix[self._index("output", key[0], self._row), self._index("parameter", key[1], self._col)])

    def units(self, output: str, parameter: str) -> str:
        """The SI unit of S[output, parameter]."""
        self._index("output", output, OUTPUT_UNITS)
        self._index("parameter", parameter, PARAMETER_UNITS)
        return f"({OUTPUT_UNITS[output]}) / ({PARAMETER_UNITS[parameter]})"

    def to_pandas(self):
        """The matrix as a DataFrame (outputs x parameters), its units in ``.attrs['units']``."""
        import pandas as pd
        df = pd.DataFrame(self.matrix, index=list(self.outputs), columns=list(self.parameters))
        df.attrs["units"] = {(o, p): self.units(o, p) for o in self.outputs for p in self.parameters}
        return df

    def pressure(self, x, y, parameter: str | None = None):
        """dq/dparameter [Pa per the parameter's unit] at the points (x, y) [m] of the paper's frame
        (broadcast arrays; pint lengths too): the reported map's (clipped at 0: 0 where q < 0; 0
        outside the patch).  parameter=None: every parameter of S at once, along a last axis."""
        cols = (list(range(len(self.parameters))) if parameter is None
                else [self._index("parameter", parameter, self._col)])
        sol = self.solution
        x, y = inputs.points(x, y)
        if x.size == 0:
            return np.zeros(x.shape + ((len(cols),) if parameter is None else ()))
        if self._seeds is not None:
            from . import belt_sensitivity
            d = belt_sensitivity.pressure(sol, self._seeds[:, cols], x.ravel(), y.ravel())
            return d.reshape(x.shape + (len(cols),)) if parameter is None else d[:, 0].reshape(x.shape)
        fn = _pressure_jacobian()
        q, qz, qp, inside = fn(sol.z, sol.params, x.ravel()[None, :], y.ravel()[None, :])
        q, inside = np.asarray(q, float).ravel(), np.asarray(inside, float).ravel() != 0
        qz, qp = np.asarray(qz, float).reshape(layout.N_Z, -1, order="F"), np.asarray(qp, float)
        qp = qp.reshape(layout.N_PARAMS, -1, order="F")
        d = (self._dz[:, cols].T @ qz + self._dP[:, cols].T @ qp).T       # points x columns
        d = np.where((inside & (q > 0))[:, None], d, 0.0)
        return d.reshape(x.shape + (len(cols),)) if parameter is None else d[:, 0].reshape(x.shape)


@lru_cache(maxsize=None)
def _pressure_jacobian() -> ca.Function:
    z, P, x, y = ca.MX.sym("z", layout.N_Z), ca.MX.sym("p", layout.N_PARAMS), ca.MX.sym("x"), ca.MX.sym("y")
    q, inside = functions.get("pressure")(z, P, x, y)
    return ca.Function("pressure_jac", [z, P, x, y], [q, ca.jacobian(q, z).T, ca.jacobian(q, P).T, inside])


@lru_cache(maxsize=None)
def _mapped_pressure() -> ca.Function:
    """q in the patch's fixed coordinates (xi, s) (x = xi b/2, y = s ybar(x), ybar = c - tan(beta) x),
    with its gradient and Hessian in (xi, s) and its derivatives in z and p at fixed (xi, s)."""
    z, P = ca.MX.sym("z", layout.N_Z), ca.MX.sym("p", layout.N_PARAMS)
    u = ca.MX.sym("u", 2)
    S = functions.get("map_state")(z, P)
    names = layout.MAP_STATE_NAMES
    b, c, tanb = S[names.index("b")], S[names.index("c")], S[names.index("tan_beta")]
    x = u[0] * b / 2
    y = u[1] * (c - tanb * x)
    q = functions.get("pressure")(z, P, x, y)[0]
    g = ca.gradient(q, u)
    return ca.Function("mapped_pressure", [z, P, u],
                       [q, g, ca.jacobian(g, u), ca.jacobian(q, z), ca.jacobian(q, P)]).expand()


def _peak_points(sol):
    """The maximisers (xi, s) of q over the patch: the best points of a grid, then Newton on the
    gradient (inside) or along the edge (on it), the ties among them."""
    f = _mapped_pressure()
    g = np.linspace(-1.0, 1.0, _PEAK_GRID)
    XI, SS = np.meshgrid(g, g, indexing="ij")
    U = np.vstack([XI.ravel(), SS.ravel()])
    fm = f.map(U.shape[1])
    qv = np.asarray(fm(sol.z, sol.params, U)[0], float).ravel()
    # candidates: the grid's local maxima (8 neighbours, edges included)
    Qg = qv.reshape(_PEAK_GRID, _PEAK_GRID)
    pad = np.pad(Qg, 1, constant_values=-np.inf)
    neigh = np.max([pad[1 + di: 1 + di + _PEAK_GRID, 1 + dj: 1 + dj + _PEAK_GRID]
                    for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj], axis=0)
    cand = np.argwhere(Qg >= neigh)
    pts = []
    for i, j in cand:
        u = np.array([g[i], g[j]])
        for _ in range(30):
            q, gr, H = (np.asarray(v, float) for v in f(sol.z, sol.params, u)[:3])
            free = [k for k in range(2) if not (abs(u[k]) == 1.0 and gr.ravel()[k] * u[k] > 0)]
            if not free:
                break
            Hf = H[np.ix_(free, free)]
            step = np.zeros(2)
            try:
                step[free] = -np.linalg.solve(Hf, gr.ravel()[free])
            except np.linalg.LinAlgError:
                break
            u_new = np.clip(u + step, -1.0, 1.0)
            done = np.max(np.abs(u_new - u)) < _PEAK_XTOL
            u = u_new
            if done:
                break
        pts.append((float(np.asarray(f(sol.z, sol.params, u)[0]).ravel()[0]), u))
    best = max(p[0] for p in pts)
    # the C's exact peak (tc_pressure_extrema: per column exact, Brent's polish) is the check
    exact = float(sol.peak_pressure)
    if not abs(best - exact) <= 1e-7 * abs(exact):
        raise SolveError("the peak pressure's maximiser", abs(best - exact) / abs(exact), 1e-7,
                         {"peak (C)": exact, "peak (the maximiser's search)": best})
    ties = [p for p in pts if p[0] >= best - _PEAK_TIE * abs(best)]
    # one point per maximiser (the grid gives neighbours of the same one)
    uniq = []
    for q, u in ties:
        if all(np.max(np.abs(u - v)) > 1e-6 for _, v in uniq):
            uniq.append((q, u))
    return best, [u for _, u in uniq]


def sensitivities(tire, load, camber=0.0, speed=0.0, *, wrt=None, inclination=None, peak: bool = True,
                  **options) -> Sensitivities:
    """Exact derivatives of a solution's outputs (OUTPUT_NAMES) with respect to the operating point
    (load, camber, inclination = -camber, speed) and every tire parameter (PARAMETER_NAMES), or
    those named in ``wrt``.  ``options``: those of tc.solve (the paper's scheme: basis="paper",
    formulation="paper", ring="full", backend="casadi").  peak=False skips the peak pressure's
    maximiser (its row is then NaN).  The weak-form belt (the default solve) and the paper's scheme
    (basis="paper") alike.  At camber 0 a camber or inclination column is checked against the
    derivative from the other side: NaN where they differ (S.notes["camber"]).  Raises InputError for
    an unknown name in wrt, and for the reference backend."""
    if not isinstance(peak, bool):
        raise InputError("peak", f"must be True or False, got {peak!r}")
    names = list(PARAMETER_NAMES) if wrt is None else _check_wrt(wrt)
    return _sensitivities(tire, load, camber, speed, inclination, names, peak, options, True)


def _sensitivities(tire, load, camber, speed, inclination, names, peak, options, both_sides):
    from .solve import solve       # (solve imports nothing of this module)
    sol = solve(tire, load, camber, speed, inclination=inclination, **options)
    if sol.backend == "reference":
        raise InputError("backend", "the reference backend is an independent oracle without derivatives")
    S = _at(sol, names, peak, options)
    side = [n for n in names if n in ("camber", "inclination")]
    if sol.camber == 0.0 and side and both_sides:
        # at camber 0 the model is even in camber, and may have a kink there (the weak-form belt's
        # junction turns its end sections about the leaning edge, which changes side): the derivative
        # from the other side (a camber of -5e-324, the same solution on the other branch) must agree
        left = _sensitivities(tire, sol.load, -5e-324, sol.speed, None, side, peak, options, False)
        _one_sided(S, left, side)
    return S


def _at(sol, names, peak, options):
    """The Sensitivities of a solution, columns names."""
    cols = [PARAMETER_NAMES.index(n) for n in names]
    if sol.belt is not None:          # the weak-form belt (the default): tirecasadi/belt_sensitivity.py
        from . import belt_sensitivity
        dP = _parameter_jacobian(sol)
        seeds, matrix, notes = belt_sensitivity.derivatives(sol, dP, cols, PARAMETER_NAMES, peak)
        assert matrix.shape[0] == len(OUTPUT_NAMES)
        return Sensitivities(sol, matrix[:, cols], OUTPUT_NAMES, names, None, dP[:, cols], notes, seeds[:, cols])
    levels = layout.TABLE_LEVELS if options.get("extrapolate") else 1
    dz, dP, matrix, notes = _derivatives(sol, levels, cols, peak)
    return Sensitivities(sol, matrix[:, cols], OUTPUT_NAMES, names, dz[:, cols], dP[:, cols], notes)


# one-sided derivatives agree when within this fraction of the larger, or 1e-8 per radian of the
# output's size (its value, or its unit's scale at the solution where it is 0 by symmetry: the
# belt's zero derivatives, e.g. W_q's, carry ~1e-9 of it, the frozen contact line's)
_SIDE_RTOL, _SIDE_FLOOR = 1e-6, 1e-8


def _unit_scales(S) -> dict:
    """A physical size per output unit at S's solution: the load, the load times the patch's half
    length, the half length, its square, a radian, the peak, 1."""
    sol = S.solution
    c = sol.tire.a * sol.theta0
    return {"N": sol.load, "N/rad": sol.load, "N m": sol.load * c, "m": c, "m^2": c * c, "rad": 1.0,
            "Pa": sol.load / (c * sol.tire.b), "1": 1.0}


def _one_sided(S, left, side):
    """NaN in S's camber and inclination columns where the derivative from camber < 0 differs from
    S's (from camber >= 0): a kink, no derivative; S.notes["camber"] names the outputs."""
    kinked = []
    scales = _unit_scales(S)
    for name in side:
        j, jl = S.parameters.index(name), left.parameters.index(name)
        for i, out in enumerate(S.outputs):
            r, l = S.matrix[i, j], left.matrix[i, jl]
            if math.isnan(r) or math.isnan(l):
                continue
            size = max(abs(S.values.get(out, 0.0)), scales.get(OUTPUT_UNITS[out], 0.0))
            if abs(r - l) > _SIDE_RTOL * max(abs(r), abs(l)) + _SIDE_FLOOR * size:
                S.matrix[i, j] = math.nan
                kinked.append(out)
    if kinked:
        S.notes["camber"] = (f"at camber 0 the derivatives from either side differ (a kink: the model is even in "
                             f"camber with a nonzero slope from each side) for {sorted(set(kinked))}: NaN there")


def _check_wrt(wrt):
    return list(inputs.check_names("wrt", wrt, PARAMETER_NAMES, "tire parameter or operating-point input"))


# which tire parameters the ring's Q depends on: the schema's RING_PARAMETERS (its kernels'
# coefficients' inputs; tests/test_sensitivities.py checks them against the ring's derivatives)
_RING_MASK = np.array(layout.RING_MASK)


def _ring_derivatives(sol, levels, tire=True, speed=True):
    """(Q, Q_theta0, Q_V, Q_tire) of the solution's ring: Q and its theta0, V derivatives those of
    the solve's own ring (table or full), Q_tire the full ring's at the table's construction
    (zeros without tire: no tire column asked for depends on the ring; without speed on the full
    ring Q_V is zeros, not asked for either)."""
    f, end = sol.formulation, sol.readings["end_condition"]
    th, V, tv = float(sol.theta0), float(sol.speed), np.array(sol.tire.vector())
    zeros = np.zeros((layout.N_Q, layout.N_TIRE))
    if sol.ring_model == "table":
        prep = condensed.prepared(sol.tire, f, sol.readings)
        Q, J = _table_q()(th, V, prep[layout.PREP_TABLE:])
        Q, J = np.asarray(Q, float).ravel(), np.asarray(J, float)
        if not tire:
            return Q, J[:, 0], J[:, 1], zeros
        _, Jr = ring_response_derivatives(f, end, th, V, tv, layout.TABLE_NODES, layout.TABLE_LEVELS)
        return Q, J[:, 0], J[:, 1], Jr[:, 2:]
    # the solve's own Q and its theta0 derivative: the C's long-double ring (the in-process one's
    # double stencils are ~1e-7 off at 480 intervals); V and the tire in process
    st, Q, Q_th = compiled.ring_response_full(layout.variant_code(f, sol.readings), tv, th, V, sol.nodes, levels)
    if st != compiled.CONVERGED:
        raise SolveError("the full ring's response at the solution", math.inf, 0.0, {"theta0": th, "status": st})
    if not (tire or speed):
        return Q, Q_th, np.zeros(layout.N_Q), zeros
    _, J = ring_response_derivatives(f, end, th, V, tv, sol.nodes, levels)
    return Q, Q_th, J[:, 1], J[:, 2:]


def _parameter_jacobian(sol) -> np.ndarray:
    """dp/dparameter (N_PARAMS x PARAMETER_NAMES): the tire through the derived rule, the operating
    point, the inclination = -camber."""
    dP = np.zeros((layout.N_PARAMS, len(PARAMETER_NAMES)))
    dP[: layout.N_TIRE, : layout.N_TIRE] = _derived_jacobian(sol.tire)
    i_op = layout.N_TIRE
    for name in ("load", "camber", "speed"):
        dP[i_op + layout.OP_NAMES.index(name), PARAMETER_NAMES.index(name)] = 1.0
    dP[i_op + layout.OP_NAMES.index("camber"), PARAMETER_NAMES.index("inclination")] = -1.0
    return dP


def _derivatives(sol, levels, cols=None, peak=True):
    """(dz/dparam, dp/dparam, dy/dparam, notes) over PARAMETER_NAMES (levels: a full ring's); the
    columns not in cols (None: all) are not all computed (the ring's tire derivatives only where a
    column in cols needs them)."""
    cols = list(range(len(PARAMETER_NAMES))) if cols is None else cols
    n_par = len(PARAMETER_NAMES)
    dP = _parameter_jacobian(sol)
    need_tire = bool(np.any(dP[: layout.N_TIRE][_RING_MASK][:, cols] != 0))
    need_speed = PARAMETER_NAMES.index("speed") in cols
    Q, Q_th, Q_V, Q_T = _ring_derivatives(sol, levels, need_tire, need_speed)
    Rz, Rp, RQ, y, yz, yp, yQ = (np.asarray(v, float) for v in _contact_parts(sol.formulation)(sol.z, sol.params, Q))
    # Q's explicit dependence on p: the speed (its V derivative) and the tire vector
    Q_p = np.zeros((layout.N_Q, layout.N_PARAMS))
    Q_p[:, _I_SPEED] = Q_V
    Q_p[:, : layout.N_TIRE] = Q_T
    Gz = Rz + np.outer(RQ @ Q_th, np.eye(layout.N_Z)[_I_TH])
    Gp = (Rp + RQ @ Q_p) @ dP
    dz = -np.linalg.solve(Gz, Gp)
    dy = yz @ dz + (yp + yQ @ Q_p) @ dP + np.outer(yQ @ Q_th, dz[_I_TH])
    notes = {}
    d_peak = np.full(n_par, np.nan)
    if peak:
        d_peak = _peak_derivative(sol, dz, dP, notes)
    matrix = np.vstack([dy, d_peak[None, :]])
    assert matrix.shape == (len(OUTPUT_NAMES), n_par)
    notes["values"] = np.append(np.asarray(y, float).ravel(), notes.get("peak_value", float(sol.peak_pressure)))
    return dz, dP, matrix, notes


def _peak_derivative(sol, dz, dP, notes):
    """d(peak pressure)/dparameter by Danskin's theorem at the maximiser(s); NaN where tied
    maximisers' derivatives differ (notes say so)."""
    peak, pts = _peak_points(sol)
    f = _mapped_pressure()
    rows = []
    for u in pts:
        _, _, _, qz, qp = (np.asarray(v, float) for v in f(sol.z, sol.params, u))
        rows.append((qz @ dz + qp @ dP).ravel())
    return danskin(peak, pts, rows, notes, PARAMETER_NAMES)


def sensitivities_many(tire, load, camber=0.0, speed=0.0, *, wrt=None, inclination=None, **options) -> list:
    """sensitivities at each point of broadcast arrays of load, camber (or inclination), speed
    (numbers in SI or pint quantities), in the flattened (C) order: a list of Sensitivities.  A
    point that fails does not stop the others: after all have run, the first failure is raised with
    its type, its message led by "point i (load, camber, speed)", carrying ``results`` (the list, None
    where a point failed) and ``failures`` ({i: error})."""
    from .solve import _op_si
    load, camber, speed = _op_si(load, camber, speed, inclination, batch=True)
    W, al, V = np.broadcast_arrays(*(np.asarray(v, float) for v in (load, camber, speed)))
    results, failures = [], {}
    for i, (w, a, v) in enumerate(zip(W.ravel(), al.ravel(), V.ravel())):
        try:
            results.append(sensitivities(tire, float(w), float(a), float(v), wrt=wrt, **options))
        except (InputError, SolveError) as e:
            if type(e) is InputError and e.argument not in ("load", "camber", "speed"):
                raise                 # a bad option or wrt: every point's, raised as it is
            results.append(None)
            failures[i] = e
    if failures:
        i, e = next(iter(failures.items()))
        named = _rebuild(type(e), (f"point {i} (load {W.ravel()[i]:g} N, camber {al.ravel()[i]:g} rad, speed "
                                   f"{V.ravel()[i]:g} m/s): {e}",), dict(vars(e)))
        named.results, named.failures, named.point_index = results, failures, i
        raise named from e
    return results
