"""The coupled solve from the load: tc.solve(tire, load, camber, speed) (paper eqs 1-73).

Newton on the nine contact unknowns z (layout Z); the ring enters through its response Q
at the contact end only: from the condensed ring (ring="table", default) or from the full
finite-difference ring (ring="full", any node count).  backend="compiled" runs the C
driver, backend="casadi" the same Functions in process, backend="reference" an
independent NumPy/SciPy oracle.  Every output comes from the report Function.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import backends, belt, compiled, condensed, inputs, iso, layout
from .backends import MAX_ITER, RESIDUAL_TOL, RESIDUAL_TOL_FULL  # noqa: F401 (the API's tolerances)
from .errors import InputError, PressureMapWarning, SolveError
from .ring import RingSolution, solve_ring
from .tire import Tire, speed_limit

FULL_FINEST = 640      # the finest full-ring level the coupled solve accepts (nodes x 4 if extrapolated)


@dataclass(frozen=True)
class Patch:
    """Trapezoidal contact patch (eqs 27, 32, 53); side 1 at x = -b/2."""

    ybar1: float   # half length on side 1 (x = -b/2) [m]
    ybar2: float   # half length on side 2 (x = +b/2) [m]
    width: float   # b [m]
    beta: float    # taper angle (27) [rad]
    c: float       # mean half length a theta0 [m]

    @property
    def area(self) -> float:
        """2 b c [m^2]."""
        return 2 * self.width * self.c

    def ybar(self, x):
        """Eq (32): the half length at x, linear between the sides [m]."""
        x = np.asarray(x, float)
        return 0.5 * (self.ybar1 + self.ybar2) + (self.ybar2 - self.ybar1) / self.width * x

    def contains(self, x, y):
        x, y = inputs.points(x, y)
        return (np.abs(x) <= self.width / 2) & (np.abs(y) <= self.ybar(x))


@dataclass(frozen=True)
class RingEnd:
    """The ring at the contact end, as the contact part saw it (SI)."""

    zeta: float     # elastic displacement towards the hub (28) [m]
    shear: float    # transverse shear F [N]
    torque: float   # torsional moment T (24) [N m]
    moment: float   # in-plane bending moment M (23) [N m]


@dataclass(frozen=True)
class Lifted:
    """Where the model's q(x, y) < 0 (floating-up; pressure reported as 0 there)."""

    area: float          # [m^2]
    fraction: float      # of the patch area
    x: np.ndarray        # sample grid (x, y) over the patch [m]
    y: np.ndarray
    mask: np.ndarray     # True where q < 0

    def __bool__(self) -> bool:
        return self.area > 0


_A0 = layout.REPORT_INDEX["a0"]
_N_COEF = 6


class Solution:
    """Converged coupled solution at one operating point (SI units).

    Built by one constructor from the report schema (layout REPORT, the report Function's vector):
    every report output is a property (theta0, omega1, omega2, a0..a5, deflection, camber_thrust,
    ybar1, ybar2, beta, zeta, shear, torque, moment, buckling_ratio, cornering_stiffness; a new
    output of the schema is one here too), and patch, ring_end and coefficients are views of it.
    The pressure map, the ISO view and the floating-up grid are computed on demand.  Immutable."""

    converged = True    # a Solution is a converged point (a failure raises SolveError)
    # the paper scheme's values of the fields the weak-form belt and the reference backend set
    # (__init__ stores them only when they differ)
    _coefficients = _patch = q_model = belt = basis = None
    foundation, ends = "bilateral", "clamped"

    def __init__(self, tire, load, camber, speed, report, formulation, backend, readings, ring_model, nodes,
                 residual_norm, iterations, z, extras=None, coefficients=None, patch=None, q_model=None,
                 basis=None, foundation="bilateral", belt=None, ends="clamped"):
        # (positional or keyword: tc.solve's hot path passes them in this order, half the binding cost)
        # extras: tc_solve_point's after the report (layout POINT: clipped_load_fraction, W_q, M_q, Y_q),
        # a clipped load fraction alone, or None (computed on demand); coefficients, patch: the
        # weak-form belt's and the reference backend's own (else the report's)
        d = self.__dict__     # (stores one by one: half the cost of one update with 21 keywords)
        d["tire"], d["load"], d["camber"], d["speed"], d["_report"] = tire, load, camber, speed, report
        d["formulation"], d["backend"], d["readings"], d["ring_model"] = formulation, backend, readings, ring_model
        d["nodes"], d["residual_norm"], d["iterations"], d["z"], d["_extras"] = nodes, residual_norm, iterations, z, extras
        if coefficients is not None or patch is not None or q_model is not None or belt is not None:
            d["_coefficients"], d["_patch"], d["q_model"], d["belt"] = coefficients, patch, q_model, belt
        if basis is not None or foundation != "bilateral" or ends != "clamped":
            d["basis"], d["foundation"], d["ends"] = basis, foundation, ends

    def __setattr__(self, name, value):
        raise AttributeError(f"a Solution is immutable (cannot set {name!r})")

    def __repr__(self) -> str:
        head = f"load={self.load!r}, camber={self.camber!r}, speed={self.speed!r}, formulation={self.formulation!r}"
        outs = ", ".join(f"{k}={getattr(self, k)!r}" for k in ("theta0", "omega1", "omega2", "deflection",
                                                                "camber_thrust", "clipped_load_fraction"))
        return f"Solution({head}, {outs}, basis={self.basis!r}, ends={self.ends!r})"

    @property
    def report(self) -> dict:
        """The report Function's outputs by name (layout REPORT, SI)."""
        return dict(zip(layout.REPORT_NAMES, self._report))

    @property
    def coefficients(self) -> np.ndarray:
        """a0..a5 of f(x) (63), SI: a_k in m^(-3-k) (the weak-form belt: its own basis's)."""
        c = self._coefficients
        return np.array(self._report[_A0:_A0 + _N_COEF]) if c is None else c

    @cached_property
    def patch(self) -> Patch:
        """The trapezoidal contact patch (27), (32), (53) of the report (ybar1, ybar2, beta, c = a theta0)."""
        if self._patch is not None:
            return self._patch
        r = self._report
        return Patch(ybar1=r[_I["ybar1"]], ybar2=r[_I["ybar2"]], width=self.tire.b, beta=r[_I["beta"]],
                     c=self.tire.a * r[_I["theta0"]])

    @cached_property
    def ring_end(self) -> RingEnd:
        """The ring at the contact end as the contact part saw it (the report's zeta, shear, torque, moment)."""
        r = self._report
        return RingEnd(r[_I["zeta"]], r[_I["shear"]], r[_I["torque"]], r[_I["moment"]])

    @cached_property
    def clipped_load_fraction(self) -> float:
        """int int max(q, 0) dA / W: the load the reported (clipped) map carries."""
        e = self._extras
        if e is None:
            from . import functions
            return float(np.asarray(functions.get("pressure_fractions")(self.z, self.params)).ravel()[0])
        return float(e) if np.ndim(e) == 0 else float(e[0])

    @property
    def moments(self):
        """(int int q dA, int int x q dA, int int y q dA) [N, N m, N m] from tc_solve_point, or None."""
        e = self._extras
        return None if e is None or np.ndim(e) == 0 else e[1:4]

    @property
    def params(self) -> np.ndarray:
        return np.array(layout.param_vector(self.tire.vector(), [self.load, self.camber, self.speed],
                                            self.readings))

    @cached_property
    def ring(self) -> RingSolution:
        """The free belt at this theta0 (full FD ring, default resolution; computed on demand)."""
        return solve_ring(self.tire, self.theta0, self.camber, self.speed, formulation=self.formulation,
                          nodes=self.nodes, end_condition=self.readings["end_condition"])

    def _at_points(self, name, x, y):
        """A pointwise Function (pressure, wbar) at the points (x, y) of broadcast arrays:
        (value, inside) of x's shape.  CasADi evaluates a Function column by column when its
        scalar inputs are given as rows."""
        from . import functions
        x, y = inputs.points(x, y)
        if x.size == 0:
            return np.zeros(x.shape), np.zeros(x.shape, bool)
        v, inside = functions.get(name)(self.z, self.params, x.ravel()[None, :], y.ravel()[None, :])
        return np.asarray(v, float).reshape(x.shape), np.asarray(inside, float).reshape(x.shape) != 0

    def pressure(self, x, y, clip: bool = True):
        """Eq (48): contact pressure q(x, y) [Pa]; 0 outside the patch and (clip) where q < 0."""
        x, y = inputs.points(x, y)
        if self.belt is not None:
            if clip:
                return self.belt.pressure(x, y)[0]
            # unclipped: the linear law (where a tensionless belt has lifted off, q < 0: the gap's measure)
            return self.belt.values(x, y)[0]
        if self.q_model is not None:
            q = np.where(self.patch.contains(x, y), self.q_model(x, y), 0.0)
        else:
            qf, inside = self._at_points("pressure", x, y)
            q = np.where(inside, qf, 0.0)
        return np.maximum(q, 0.0) if clip else q

    @cached_property
    def iso(self) -> "iso.IsoView":
        """The solution in ISO 8855 / TYDEX-W axes (tirecasadi/iso.py; docs/model.md, conventions)."""
        from . import functions
        if self.belt is not None:
            W_q, M_q, Y_q = (float(v) for v in self.belt.moments())
        elif self.moments is not None:
            W_q, M_q, Y_q = (float(v) for v in self.moments)
        elif self.z.size:
            W_q, M_q, Y_q = (float(v) for v in np.asarray(functions.get("pressure_moments")(self.z, self.params)).ravel())
        else:   # the reference backend: its own q, by quadrature
            W_q, M_q, Y_q = iso.quadrature_moments(lambda x, y: self.pressure(x, y, clip=False), self.patch.c,
                                                   math.tan(self.patch.beta), self.patch.width)
        return iso.from_moments(self.load, self.camber, self.camber_thrust, self.patch.c, self.patch.width,
                                W_q, M_q, Y_q)

    def pressure_iso(self, X, Y, clip: bool = True):
        """The contact pressure [Pa] at ISO points (X forward, Y left) [m] (pressure at x = -Y, y = X)."""
        return self.pressure(*iso.paper_points(*inputs.points(X, Y, ("X", "Y"))), clip=clip)

    def membrane_force_y(self, x, y):
        """Eqs (39)-(42): N_y = N_y_bar + N_B x over the contact belt [N/m] (nan outside the patch)."""
        from . import functions
        x, y = inputs.points(x, y)
        if x.size == 0:
            return np.zeros(x.shape)
        Ny = np.asarray(functions.get(f"membrane_force_{self.formulation}")(self.params, x.ravel()[None, :], self.ring_end.moment)[1], float).reshape(x.shape)
        return np.where(self.patch.contains(x, y), Ny, np.nan)

    @cached_property
    def _grid(self):
        """(q on the floating-up grid (unclipped), X, Y, area weights, (peak pressure, lifted
        area)) (tirecasadi/pressure_grid.py: tc_pressure_grid computes the last two)."""
        from . import pressure_grid
        if self.belt is not None:
            # the weak-form belt: its linear law on the same grid (tc_belt_pressure_grid)
            g = pressure_grid.for_tire(self.tire, self.formulation)
            stats, Q = g.evaluate_belt(self.belt.prep, self.belt.op, self.basis, self.belt.code, self.belt.u)
            xs, ss, wx, ws = g.xs, g.ss, g.wx, g.ws
            yb = self.patch.ybar(xs)
            dA = (wx * yb)[:, None] * ws[None, :]
            return Q, np.repeat(xs[:, None], ss.size, 1), yb[:, None] * ss[None, :], dA, stats
        try:
            g = pressure_grid.for_tire(self.tire, self.formulation) if self.z.size else None
        except compiled.LibraryError:
            g = None                       # backend="casadi" without the library: the whole grid below
        if g is not None:
            out, Q = g.evaluate(self.load, self.camber, self.speed, self.z)
            xs, ss, wx, ws = g.xs, g.ss, g.wx, g.ws
        else:   # the reference backend (its own q), or no library: q on the same grid point by point
            xs, ss, wx, ws = pressure_grid.axes(self.patch.width)
            out = None
        yb = self.patch.ybar(xs)
        if out is None:
            Q = self.pressure(xs[:, None] + 0 * ss[None, :], yb[:, None] * ss[None, :] * (1 - 1e-13), clip=False)
        dA = (wx * yb)[:, None] * ws[None, :]
        stats = out or (float(max(np.max(Q), 0.0)), float(np.sum(dA * (Q < 0))))
        return Q, np.repeat(xs[:, None], ss.size, 1), yb[:, None] * ss[None, :], dA, stats

    @cached_property
    def _extrema(self):
        """(peak pressure, smallest q, lifted area) from the solution itself (tc_pressure_extrema:
        exact along each column, docs/model.md "Pressure map"), or None where the grid gives them
        (the weak-form belt, the reference backend, no library)."""
        if self.belt is not None or not self.z.size:
            return None
        try:
            prep = condensed.prepared(self.tire, self.formulation)
            st, out = compiled.pressure_extrema(prep, (self.load, self.camber, self.speed), self.z)
        except compiled.LibraryError:
            return None
        if st != compiled.CONVERGED:
            raise SolveError("the map's extremes (tc_pressure_extrema)", math.nan, 0.0, {"status": st})
        return tuple(float(v) for v in out)

    @cached_property
    def lifted(self) -> Lifted:
        """Floating-up region, where q < 0: its area (the exact measure, tc_pressure_extrema, where
        the paper's scheme has it; else on the grid) and the region on the 201 x 201 grid in (x, s),
        y = ybar(x) s (edges in), computed on demand."""
        Q, X, Y, _dA, (_peak, area) = self._grid
        e = self._extrema
        area = area if e is None else e[2]
        return Lifted(area=area, fraction=area / self.patch.area, x=X, y=Y, mask=Q < 0)

    @property
    def peak_pressure(self) -> float:
        """Largest (clipped) q over the patch [Pa]: from the solution itself (tc_pressure_extrema),
        the weak-form belt's and the reference backend's over the grid."""
        e = self._extrema
        return self._grid[4][0] if e is None else e[0]

    @property
    def min_pressure(self) -> float:
        """Smallest q (48) over the patch, unclipped [Pa] (< 0 where the belt floats up)."""
        e = self._extrema
        return float(np.min(self._grid[0])) if e is None else e[1]

    def wbar(self, x, y):
        """Eq (61): the additional deflection w_bar(x, y) [m] (0 outside the patch)."""
        x, y = inputs.points(x, y)
        if self.belt is not None:
            return self.belt.values(x, y)[1]
        w, inside = self._at_points("wbar", x, y)
        return np.where(inside, w, 0.0)

    def belt_problem(self) -> dict:
        """The weak-form belt's plate problem at this solution (SI): the patch (b, c, tan_beta), the
        plate and membrane data, the tread, the load W, the edge springs' law and M_ext =
        (b/2)(S_1 - S_2) + n_T T, the end torques' and edge springs' part of (60), which then reads
        int int x q dA - p int int x dA + M_ext = 0 -- what an independent solver of the same weak
        form needs (tests/fe_plate.py)."""
        if self.belt is None:
            raise InputError("basis", "belt_problem belongs to a weak-form solution (solve with basis=...)")
        S = self.belt.setup()
        t = self.tire
        keys = ("b", "c", "tan_beta", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "K_m", "p",
                "W")
        out = {k: S[k] for k in keys}
        # the setup's M_60 also holds -p int int x dA (= p tan(beta) b^3/6, (32), (53))
        out["M_ext"] = S["M_60"] - S["p"] * S["tan_beta"] * S["b"] ** 3 / 6
        out.update(a=t.a, rho=t.rho, V=self.speed, C_m=t.C_m, cos_alpha=math.cos(self.camber),
                   zeta=self.ring_end.zeta, K_r0=t.K_r0, kappa_r=t.kappa_r, xi_s=t.xi_s)
        return out


_I = layout.REPORT_INDEX


def _report_properties(cls, item, what):
    """One property per output of the report schema (layout REPORT) on cls: item(report, i)."""
    def prop(i, name, unit):
        return property(lambda self: item(self._report, i), doc=f"{name} [{unit}]{what} (layout REPORT)")
    for i, (name, unit) in enumerate(layout.REPORT):
        if not hasattr(cls, name):
            setattr(cls, name, prop(i, name, unit))


_report_properties(Solution, lambda r, i: r[i], "")


# ------------------------------------------------------------------ runners
def _check(tire, load, camber, speed, formulation, backend, ring, nodes, extrapolate):
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    inputs.check_operating_point(load, camber, speed, tire, formulation)
    inputs.check_choice("backend", backend, inputs.BACKENDS)
    inputs.check_choice("ring", ring, inputs.RINGS)
    if not isinstance(extrapolate, bool):
        raise InputError("extrapolate", f"must be True or False, got {extrapolate!r}")
    if ring == "table":
        if nodes is not None or extrapolate:
            raise InputError("nodes", "nodes and extrapolate belong to ring='full' (the table is built "
                             f"at {layout.TABLE_NODES} x 1, 2, 4 intervals with Richardson extrapolation)")
        return None
    if backend == "casadi" and extrapolate:
        raise InputError("extrapolate", "the in-process full ring solves one resolution; use backend='compiled'")
    n = inputs.check_nodes(nodes)
    finest = n * (2 ** (layout.TABLE_LEVELS - 1) if extrapolate else 1)
    if finest > FULL_FINEST:
        raise InputError("nodes", f"{n} gives a finest ring of {finest} intervals; the coupled solve takes at "
                         f"most {FULL_FINEST} (beyond it the ring's round-off floor exceeds the contact tolerance)")
    return n


_CLIP_WARN_AT = 1 + layout.CONSTANTS["CLIP_WARN"]


def _warn_pressure_map(clipped, load, camber, speed):
    """The PressureMapWarning of a point whose clipped map carries more than (1 + CLIP_WARN) W (its
    callers compare clipped with _CLIP_WARN_AT, so that the hot path makes no call)."""
    warnings.warn(PressureMapWarning(
        f"at load {load:.6g} N, camber {math.degrees(camber):.3g} deg, speed {speed:.6g} m/s the model's q < 0 over "
        f"part of the patch (Solution.lifted); the reported (clipped) pressure carries {clipped:.3f} W "
        f"(Solution.clipped_load_fraction; the model's q carries W)"), stacklevel=3)


def _warn_batch_pressure_map(clipped, W, al, V):
    """solve_many's PressureMapWarning, one for the batch: the points whose clipped map carries more
    than (1 + CLIP_WARN) W (known where the clipped fraction is: pressure_map=True, the belt)."""
    over = np.flatnonzero(np.nan_to_num(clipped, nan=0.0) > _CLIP_WARN_AT)
    if over.size:
        i = over[np.argmax(clipped[over])]
        warnings.warn(PressureMapWarning(
            f"at {over.size} of {clipped.size} points the model's q < 0 over part of the patch; the reported "
            f"(clipped) pressure carries up to {clipped[i]:.3f} W (load {W[i]:.6g} N, camber "
            f"{math.degrees(al[i]):.3g} deg, speed {V[i]:.6g} m/s; Batch.clipped_load_fraction per point)"),
            stacklevel=3)


def sides_in_envelope(ybar1, ybar2):
    """The envelope's patch condition: the short side's half length positive and at least
    SIDE_RATIO_MIN of the long side's (docs/model.md, "Envelope").  Works on arrays.  C's
    tc_sides_ok is the rule of every compiled path; this copy stays for backend="casadi", which
    runs without the library (tests/test_validity.py::test_the_side_rule_is_c_s holds them equal)."""
    ys, yl = np.minimum(ybar1, ybar2), np.maximum(ybar1, ybar2)
    with np.errstate(invalid="ignore"):         # NaN sides (a point without a report): not ok
        return (ys > 0) & (ys >= layout.CONSTANTS["SIDE_RATIO_MIN"] * yl)


def _range_error(tire, load, camber, speed, formulation, report, prep):
    """The InputError for a converged point outside the model's envelope (named after the load)."""
    r = dict(zip(layout.REPORT_NAMES, report)) if report is not None else None
    if r is None or not sides_in_envelope(r["ybar1"], r["ybar2"]):
        wmin = min_load(tire, camber, speed, formulation, ends="clamped")
        ratio = layout.CONSTANTS["SIDE_RATIO_MIN"]
        sides = "" if r is None else (f" ({1e3 * min(r['ybar1'], r['ybar2']):.3g} mm against "
                                      f"{1e3 * max(r['ybar1'], r['ybar2']):.3g} mm)")
        return InputError("load", f"{load:.6g} N is too small for camber {math.degrees(camber):.3g} deg: the patch's "
                          f"short side{sides} is below {ratio:g} of the long side, where the pressure is "
                          f"ill-conditioned; the model "
                          f"needs a load above about {wmin:.0f} N here (both shoulders touch from "
                          f"{min_load_both_shoulders(tire, camber, speed, formulation):.0f} N; paper, Fig 8 remark)")
    lo, hi = condensed.theta0_range(prep) if prep is not None else (0.0, layout.THETA0_MAX)
    return InputError("load", f"{load:.6g} N gives theta0 = {r['theta0']:.4g} rad, outside the model's range "
                      f"[{lo:g}, {hi:g}] (the ring table's domain)")


def _junction_range_error(tire, load, camber, speed, formulation, prep):
    """The InputError for a load outside the junction's envelope (tc_belt_load_range)."""
    lo, hi = condensed.theta0_range(prep)
    try:
        w_lo, w_hi = load_range(tire, camber, speed, formulation, ends="junction")
    except SolveError:
        w_lo = w_hi = math.nan
    if load < w_lo:
        why = ("the far side's kinematic half length is below "
               f"{layout.CONSTANTS['SIDE_RATIO_MIN']:g} of the leaning side's" if camber != 0 else
               f"theta0 is below the ring table's range (from {lo:g} rad)")
        return InputError("load", f"{load:.6g} N is too small for camber {math.degrees(camber):.3g} deg with the "
                          f"junction ends: {why}; the model needs a load above {w_lo:.0f} N here "
                          f"(its envelope: [{w_lo:.0f}, {w_hi:.0f}] N)")
    if load > w_hi:
        return InputError("load", f"{load:.6g} N is above {w_hi:.0f} N, the junction's load at theta0 = {hi:g} rad, "
                          "the upper end of the ring table's range")
    return InputError("load", f"{load:.6g} N is outside the junction's envelope at camber "
                      f"{math.degrees(camber):.3g} deg (its load range [{w_lo:.0f}, {w_hi:.0f}] N; the solve's "
                      "theta0 left the ring table's range)")


def _envelope_error(tire, load, camber, speed, formulation, prep, readings):
    """The InputError for a load outside the envelope of theta0 from (57) alone (the paper's scheme,
    the clamped ends, the reference backend), or None inside it."""
    lo, hi = condensed.theta0_range(prep)
    w_hi = load_from_theta0(tire, hi, abs(camber), speed, formulation, ends="clamped")
    if load > w_hi:
        return InputError("load", f"{load:.6g} N is above {w_hi:.0f} N, the load at theta0 = {hi:g} rad, "
                          "the upper end of the ring table's range")
    if camber != 0 and load < min_load(tire, camber, speed, formulation, ends="clamped"):
        return _range_error(tire, load, camber, speed, formulation, None, prep)
    w_lo = load_from_theta0(tire, lo, abs(camber), speed, formulation, ends="clamped")
    if load < w_lo:
        return InputError("load", f"{load:.6g} N is below {w_lo:.0f} N, the load at theta0 = {lo:g} rad, "
                          "the lower end of the ring table's range"
                          + (" (the shear end condition (22) has a pole below it; docs/model.md, "
                             "Readings)" if readings["end_condition"] == "shear" else ""))
    return None


_PLANS: dict = {}    # tc.solve's checked options -> (tire, nodes, readings, belt choice, ends, backend or None, V_max)


def _op_si(load, camber, speed, inclination, batch=False):
    """load, camber, speed in SI from numbers or pint quantities; camber from the ISO inclination
    gamma = -camber when that is given instead (docs/model.md, conventions); batch: arrays of them
    (solve_many: their values are checked there)."""
    if inclination is None and type(load) is float and type(camber) is float and type(speed) is float:
        return load, camber, speed      # plain SI numbers: nothing to convert
    load, camber, speed = (inputs.si(n, v) for n, v in (("load", load), ("camber", camber), ("speed", speed)))
    if inclination is not None:
        if not (isinstance(camber, (int, float)) and camber == 0):
            raise InputError("inclination", "give the paper's camber or the ISO inclination, not both")
        from .iso import camber_from_inclination
        inclination = inputs.si("inclination", inclination)
        if batch and np.ndim(inclination) > 0:
            try:
                inclination = np.asarray(inclination, float)
            except (TypeError, ValueError):
                raise InputError("inclination", f"must be real numbers, got {inclination!r}") from None
            if not np.all(np.isfinite(inclination)):
                raise InputError("inclination", "must be finite")
        else:
            inputs.check_real("inclination", inclination)
        camber = camber_from_inclination(inclination)
    return load, camber, speed


def solve(tire: Tire, load: float, camber: float = 0.0, speed: float = 0.0, *,
          backend: str = "compiled", formulation: str = "consistent", ring: str = "table",
          nodes: int | None = None, extrapolate: bool = False, z0=None, inclination: float | None = None,
          basis=None, foundation: str | None = None, ends: str | None = None, **readings) -> Solution:
    """Contact pressure of the tire at load W [N], camber [rad], speed [m/s] (eqs 1-73).

    Each of load, camber, speed (and inclination) is a number in SI or a pint quantity;
    ``inclination`` is the ISO 8855 inclination angle gamma = -camber, an alternative to the
    paper's camber (``sol.iso`` gives the ISO forces, moments and patch).

    ring="table" (default) takes the ring's response from the tire's condensed ring;
    ring="full" solves the full FD ring at ``nodes`` intervals at every iterate (with
    ``extrapolate=True``: Richardson over nodes x 1, 2, 4, as the table is built).
    The readings of the printed text a user may switch (docs/model.md, "Readings"; the schema's
    layout.READING_CHOICES) are keywords; None or absent takes the formulation's own:
{readings}
    ``basis=(n_x, n_y)`` and ``foundation`` ("tensionless" or "bilateral") solve the consistent
    formulation's contact belt as a weak form on an enrichable basis (docs/model.md, "The contact
    belt's weak form"; n_x Legendre modes across, n_y even modes along the patch and as many odd
    ones when the tread's damping acts); the consistent formulation's default is
    belt.DEFAULT_BASIS with the "tensionless" foundation (the converged, admissible map).
    ``basis="paper"``, the paper formulation, or an option only the paper's scheme has
    (backend "casadi" or "reference", ring "full", z0) without basis and foundation: the paper's
    scheme (67)-(70) on its quintic, a Newton on nine unknowns.
    ``ends`` (the weak-form belt's): "junction" (default, belt.DEFAULT_ENDS: the consistent junction
    with the free ring, zero tread compression at the ends, theta0 and the end's slope, moment and
    tilt from continuity; docs/model.md, "The contact belt's ends") or "clamped" (the paper's trial
    functions (62), the tread compressed by omega1 + omega2 x at the contact ends).
    Raises SolveError (never an unconverged result), InputError naming a bad argument.
    """
    load, camber, speed = _op_si(load, camber, speed, inclination)
    # the options' checks and choices, made once per choice of options (the operating point is
    # checked every call); a choice with a value of another type (a list basis, True for 1) is not
    # kept and checked each time
    # (the int-like options' types are in the key: True == 1 hashes alike, but only 1 is a node count)
    # (the tire by identity: a plan keeps its tire, so the id is not reused while the plan lives)
    key = (id(tire), backend, formulation, ring, nodes, extrapolate, basis, foundation,
           ends, type(nodes), type(extrapolate), tuple(map(type, basis)) if type(basis) is tuple else type(basis),
           tuple(sorted((k, v, type(v)) for k, v in readings.items())) if readings else ())
    try:
        plan = _PLANS.get(key) if z0 is None and backend != "reference" else None
    except TypeError:            # an unhashable option (a list basis): checked each time
        plan, key = None, None
    if plan is not None and plan[0] is tire:      # (else: checked in full below)
        n, readings, chosen, ends, run, vmax = plan[1:]
        inputs.check_operating_point(load, camber, speed, tire, formulation, vmax)
        readings = dict(readings)
    else:
        n = _check(tire, load, camber, speed, formulation, backend, ring, nodes, extrapolate)
        readings = inputs.check_readings(formulation, readings)
        # the paper scheme's own options select it when no belt is asked for (docs/model.md, "Formulations")
        own = () if backend == "compiled" and ring == "table" and z0 is None else \
            [k for k, v in (("backend", backend != "compiled"), ("ring", ring != "table"), ("z0", z0 is not None)) if v]
        chosen = belt.choose(formulation, basis, foundation, own)
        ends = belt.check_ends(ends, chosen is not None)
        run = None
        if z0 is None and backend != "reference" and key is not None:
            if chosen is None and ring == "table":    # (ring="full": the runner depends on camber != 0)
                run = backends.runner(tire, formulation, backend, ring, n, extrapolate, readings, camber)
            if type(tire) is Tire:
                _PLANS[key] = (tire, n, dict(readings), chosen, ends, run, speed_limit(tire, formulation)[0])
    load, camber, speed = float(load), float(camber), float(speed)
    if chosen is not None:
        return _solve_belt(tire, load, camber, speed, formulation, backend, ring, readings, *chosen, z0, ends)
    if z0 is not None:
        z0 = np.asarray(z0, float)
        if z0.shape != (layout.N_Z,) or not np.all(np.isfinite(z0)):
            raise InputError("z0", f"must have {layout.N_Z} finite entries (layout Z), got shape {z0.shape}")
        th0 = z0[layout.Z_NAMES.index("theta0")]
        if not 0 < th0 <= layout.THETA0_MAX:
            raise InputError("z0", f"its theta0 must be in (0, {layout.THETA0_MAX}] rad, got {th0!r}")
    if backend == "reference":
        for name, given in (("z0", z0 is not None), ("extrapolate", extrapolate)):
            if given:
                raise InputError(name, "the reference backend solves (57) by its own bracket and its ring at "
                                 "`nodes` intervals: it takes no start z0 and no extrapolation")
        return _solve_reference(tire, load, camber, speed, formulation, n, readings)
    if run is None:
        run = backends.runner(tire, formulation, backend, ring, n, extrapolate, readings, camber)
    op = (load, camber, speed)
    # the compiled paths run the solve's fallbacks in C (TC_CONTINUE: a failed warm start retries
    # cold, then the continuations in camber and load; tirecasadi.h); backend="casadi", the
    # in-process check of the compiled Functions, runs one Newton solve without them
    status, z, rn, total, Q = run(op, z0)
    if status not in (compiled.CONVERGED, compiled.OUT_OF_RANGE):
        if run.prep is not None:
            # beyond the table's theta0 range the root is outside the model's range: say so (the load)
            err = _envelope_error(tire, load, camber, speed, formulation, run.prep, run.readings)
            if err is not None:
                raise err
        raise SolveError("coupled Newton solve", rn, run.tol,
                         {"load": load, "camber": camber, "speed": speed, "iterations": total})
    if status == compiled.OUT_OF_RANGE:
        raise _range_error(tire, load, camber, speed, formulation, run.report(op, z, Q), run.prep)
    report, clipped, extras = run.outputs(op, z, Q)
    r_list = report if type(report) is list else report.tolist()
    if not run.checks_envelope:          # (the table's C solve checked it: tc__in_range)
        r = dict(zip(layout.REPORT_NAMES, r_list))
        lo, hi = condensed.theta0_range(run.prep) if run.prep is not None else (0.0, layout.THETA0_MAX)
        if not (sides_in_envelope(r["ybar1"], r["ybar2"]) and lo <= r["theta0"] <= hi):
            raise _range_error(tire, load, camber, speed, formulation, report, run.prep)
    if clipped > _CLIP_WARN_AT:
        _warn_pressure_map(clipped, load, camber, speed)
    extras = clipped if extras is None else extras
    return Solution(tire, load, camber, speed, r_list, formulation, backend, readings, ring, n, float(rn), int(total),
                    z if type(z) is np.ndarray and z.dtype == np.float64 else np.asarray(z, float), extras)


def _solve_belt(tire, load, camber, speed, formulation, backend, ring, readings, basis, foundation, z0, ends):
    """The weak-form contact belt (tirecasadi/belt.py, tc_solve_belt) on a basis and foundation
    that belt.choose checked."""
    hint = " (without basis, or with basis='paper', the paper's scheme (67)-(70) runs there)"
    if backend != "compiled":
        raise InputError("backend", "the converged contact belt runs in the compiled library (backend='compiled')"
                         + hint)
    if ring != "table":
        raise InputError("ring", "the converged contact belt takes the ring's response from the table "
                         "(ring='table')" + hint)
    if z0 is not None:
        raise InputError("z0", "the converged contact belt needs no start (theta0 from (57), then a linear solve)"
                         + hint)
    prep = condensed.prepared(tire, formulation, readings)
    op = np.array([load, camber, speed])
    st, u, stats, report = belt.solve(prep, op, basis, foundation, RESIDUAL_TOL, ends)
    if st == compiled.OUT_OF_RANGE and ends == "junction":
        # the junction's theta0 follows from the belt: its envelope is found on the junction
        raise _junction_range_error(tire, load, camber, speed, formulation, prep)
    if st == compiled.OUT_OF_RANGE:
        rep = report if np.isfinite(report[layout.REPORT_INDEX["theta0"]]) else None
        if rep is None:
            lo, hi = condensed.theta0_range(prep)
            w_hi = load_from_theta0(tire, hi, abs(camber), speed, formulation, ends="clamped")
            if load > w_hi:
                raise InputError("load", f"{load:.6g} N is above {w_hi:.0f} N, the load at theta0 = {hi:g} rad, "
                                 "the upper end of the ring table's range")
        raise _range_error(tire, load, camber, speed, formulation, rep, prep)
    if st != compiled.CONVERGED:
        raise SolveError("contact belt weak form", stats.residual_norm, RESIDUAL_TOL,
                         {"load": load, "camber": camber, "speed": speed, "status": st})
    r_list = [float(v) for v in report]
    r = dict(zip(layout.REPORT_NAMES, r_list))
    state = belt.BeltState(tire, op, basis, foundation, u, readings, ends)
    patch = None
    if ends == "junction":
        # the map's domain: the rectangle between the end sections (where q > 0 inside it is the contact)
        Y = tire.a * r["theta0"]
        patch = Patch(ybar1=Y, ybar2=Y, width=tire.b, beta=0.0, c=Y)
    clipped = float(state.moments(clip=True)[0]) / load       # 1 to round-off where tensionless
    if foundation == "bilateral" and clipped > _CLIP_WARN_AT:
        _warn_pressure_map(clipped, load, camber, speed)
    return Solution(tire, load, camber, speed, r_list, formulation=formulation, backend=backend, readings=readings,
                    ring_model=ring, nodes=None, residual_norm=float(stats.residual_norm),
                    iterations=int(stats.active_sweeps), z=np.zeros(0), extras=clipped,
                    coefficients=state.coefficients(), patch=patch, basis=basis, foundation=foundation, belt=state,
                    ends=ends)


def _junction_envelope(formulation, ends):
    """The weak-form belt whose envelope a helper gives: (basis, code) for the junction ends, whose
    theta0 follows from the belt (C tc_belt_load_*), or None for (57) alone (the paper's scheme and
    the clamped ends: theta0 depends on the load alone)."""
    ends = belt.check_ends(ends, formulation == "consistent")
    return (belt.DEFAULT_BASIS, belt.code("tensionless", ends)) if ends == "junction" else None


def load_from_theta0(tire, theta0, camber=0.0, speed=0.0, formulation="consistent", ring="table", nodes=None, *,
                     ends=None):
    """Eq (57)/(59): the upward load W carried at a contact half angle theta0 [N] (the
    upward_load Function with the ring's Q from the table or the full ring).  ends (consistent
    formulation; None: belt.DEFAULT_ENDS): "junction", the load whose junction solution has this
    theta0 (C tc_belt_load_at_theta0: the belt inside, theta0 in the ring table's range)."""
    from . import inprocess
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    inputs.check_theta0(theta0)
    inputs.check_camber_speed(camber, speed, tire, formulation)
    f = layout.FORMULATION_CODE[formulation]
    junction = _junction_envelope(formulation, ends)
    if junction is not None:
        if ring != "table":
            raise InputError("ring", "the junction's load at theta0 takes the ring's response from the table")
        prep = condensed.prepared(tire, formulation)
        lo, hi = condensed.theta0_range(prep)
        if not lo <= theta0 <= hi:
            raise InputError("theta0", f"{theta0!r} rad is outside the ring table's range [{lo:g}, {hi:g}] "
                             "(the junction's load at theta0 solves the belt with the table's ring)")
        st, W, *_ = compiled.belt_load_at_theta0(prep, [1.0, camber, speed], *junction, theta0, RESIDUAL_TOL)
        if st != compiled.CONVERGED:
            raise SolveError("junction at a given theta0", math.inf, RESIDUAL_TOL,
                             {"theta0": theta0, "camber": camber, "speed": speed, "status": st})
        return W
    if ring == "table":
        prep = condensed.prepared(tire, formulation)
        lo, _ = condensed.theta0_range(prep)
        if theta0 >= lo:
            try:
                st, Q, _ = compiled.ring_response(prep, float(theta0), float(speed))
            except compiled.LibraryError:   # in process, the same table Function
                from . import functions
                st = compiled.CONVERGED
                Q = np.asarray(functions.get("ring_table")(float(theta0), float(speed),
                                                           prep[layout.PREP_TABLE:])[0]).ravel()
        else:
            ring = "full"
    if ring == "full":
        n = layout.TABLE_NODES if nodes is None else nodes
        st, Q, _ = compiled.ring_response_full(f, tire.vector(), float(theta0), float(speed), n,
                                               layout.TABLE_LEVELS if nodes is None else 1)
    if st != compiled.CONVERGED:
        raise SolveError("ring response", math.inf, 0.0, {"theta0": theta0, "speed": speed})
    P = np.array(layout.param_vector(tire.vector(), [1.0, camber, speed], layout.READINGS[formulation]))
    return float(inprocess.evaluate(f"upward_load_{formulation}", theta0, P, Q)[0].ravel()[0])


def _side_ratio_load(tire, camber, speed, formulation, ratio):
    from . import inprocess
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    camber, speed = inputs.si("camber", camber), inputs.si("speed", speed)
    inputs.check_camber_speed(camber, speed, tire, formulation)     # the helpers' checks, as tc.solve's
    if camber == 0:
        return 0.0
    P = np.array(layout.param_vector(tire.vector(), [1.0, float(camber), float(speed)], layout.READINGS[formulation]))
    th = float(inprocess.evaluate("short_side_theta0", P, ratio)[0].ravel()[0])
    return load_from_theta0(tire, th, abs(camber), speed, formulation, ends="clamped")


def min_load_both_shoulders(tire, camber, speed=0.0, formulation="consistent"):
    """Load at which ybar2 = 0 (side 2 just touches): theta0^2 = b tan|alpha| / (2a), eq (53)."""
    return _side_ratio_load(tire, camber, speed, formulation, 0.0)


def load_at_deflection(tire, deflection, camber=0.0, speed=0.0, *, formulation: str = "consistent",
                       inclination=None, ends=None) -> float:
    """The load W [N] at which the deflection delta (28) of the longer side is ``deflection`` [m]
    (a number in SI or a pint quantity), at this camber (or ISO inclination) and speed: for a
    vehicle model that knows the tire's deflection.  delta depends on theta0 alone, so theta0
    first, then (57) (C: tc_load_at_deflection); tc.solve(tire, W, ...) gives the rest.  Raises
    InputError naming the deflection outside the envelope.  ends (None: belt.DEFAULT_ENDS):
    "junction", whose deflection follows from the belt (C tc_belt_load_at_deflection)."""
    deflection = inputs.si("deflection", deflection)
    _, camber, speed = _op_si(1.0, camber, speed, inclination)
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    if isinstance(deflection, bool) or not isinstance(deflection, (int, float)) or not math.isfinite(deflection) \
            or deflection <= 0:
        raise InputError("deflection", f"must be a finite length > 0, got {deflection!r}")
    inputs.check_operating_point(1.0e3, camber, speed, tire, formulation)
    prep = condensed.prepared(tire, formulation)
    junction = _junction_envelope(formulation, ends)
    op = [1.0, float(camber), float(speed)]
    if junction is not None:
        st, W, _ = compiled.belt_load_at_deflection(prep, op, *junction, float(deflection), RESIDUAL_TOL)
    else:
        st, W, _ = compiled.load_at_deflection(prep, op, float(deflection))
    if st == compiled.OUT_OF_RANGE:
        lo, hi = load_range(tire, camber, speed, formulation, ends=ends)
        with warnings.catch_warnings():          # the range's ends, for the message only
            warnings.simplefilter("ignore", PressureMapWarning)
            # just inside both ends: the range's own ends sit on theta0_min, theta0_max to round-off
            d = [solve(tire, w, camber, speed, formulation=formulation, ends=ends).deflection
                 for w in (lo * (1 + 1e-9), hi * (1 - 1e-9))]
        raise InputError("deflection", f"{deflection:.6g} m is outside the model's range [{d[0]:.6g}, {d[1]:.6g}] m "
                         f"at camber {math.degrees(camber):.3g} deg, speed {speed:.6g} m/s (loads {lo:.0f} to {hi:.0f} N)")
    if st != compiled.CONVERGED:
        raise SolveError("load at deflection", math.nan, 0.0, {"deflection": deflection, "camber": camber,
                                                                "speed": speed, "status": st})
    return W


def min_load(tire, camber, speed=0.0, formulation="consistent", *, ends=None):
    """The envelope's smallest load at this camber (docs/model.md, "Envelope"): load_range's lower
    end, the short side SIDE_RATIO_MIN of the long one (the trapezoid (53) with theta0 from (57),
    or for the junction ends, None: belt.DEFAULT_ENDS, the far side's kinematic half length
    SIDE_RATIO_MIN of the leaning side's), or the load at the table's theta_min where that is
    larger (always at zero camber, and at small camber)."""
    return load_range(tire, camber, speed, formulation, ends=ends)[0]


def load_range(tire, camber=0.0, speed=0.0, formulation="consistent", *, ends=None):
    """The envelope's (smallest, largest) load [N] at this camber and speed: C tc_load_range, or
    for the junction ends (None: belt.DEFAULT_ENDS) tc_belt_load_range, found on the junction."""
    inputs.check_tire(tire)
    inputs.check_formulation(formulation)
    _, camber, speed = _op_si(1.0, camber, speed, None)
    inputs.check_camber_speed(camber, speed, tire, formulation)
    junction = _junction_envelope(formulation, ends)
    prep = condensed.prepared(tire, formulation)
    op = [1.0, float(camber), float(speed)]
    st, rng = compiled.belt_load_range(prep, op, *junction, RESIDUAL_TOL) if junction else compiled.load_range(prep, op)
    if st != compiled.CONVERGED:
        raise SolveError("the envelope's load range", math.inf, RESIDUAL_TOL,
                         {"camber": camber, "speed": speed, "status": st})
    return float(rng[0]), float(rng[1])


def _solve_reference(tire, load, camber, speed, formulation, n, readings):
    if formulation != "consistent":
        raise InputError("formulation", "the reference backend implements formulation='consistent' only")
    other = [k for k, v in readings.items() if v != layout.READINGS["consistent"][k]]
    if other:
        raise InputError(other[0], "the reference backend implements the consistent readings only "
                         f"({layout.READINGS['consistent']})")
    from . import reference
    # the envelope is the compiled paths' (its rule once: the table's theta0 domain, the short side's
    # bound (53) through tc_load_range); the table also says the ring is regular over the domain
    prep = condensed.prepared(tire, formulation, readings)
    err = _envelope_error(tire, load, camber, speed, formulation, prep, readings)
    if err is not None:
        raise err
    n = inputs.DEFAULT_NODES if n is None else n
    r = reference.solve_reference(tire, load, camber, speed, nodes=n, theta0_min=condensed.theta0_range(prep)[0])
    patch = Patch(ybar1=float(r["ybar1"]), ybar2=float(r["ybar2"]), width=tire.b, beta=float(r["beta"]),
                  c=float(r["c"]))
    rg = reference.solve_ring_reference(tire, r["theta0"], camber, speed, nodes=n)
    # the report's schema from the reference's own values (its ring's end, its coefficients)
    own = {**{k: r[k] for k in r if k in layout.REPORT_INDEX},
           **{f"a{k}": float(v) for k, v in enumerate(np.asarray(r["coefficients"], float))},
           **{k: float(rg[k]) for k in ("zeta", "shear", "torque", "moment")}}
    rep = [float(own.get(k, math.nan)) for k in layout.REPORT_NAMES]
    return Solution(tire, load, camber, speed, rep, formulation=formulation, backend="reference", readings=readings,
                    ring_model="full", nodes=n, residual_norm=float(r["residual_norm"]),
                    iterations=int(r.get("iterations", -1)), z=np.array([]),
                    extras=float(r["clipped_load_fraction"]), coefficients=np.asarray(r["coefficients"], float),
                    patch=patch, q_model=r["pressure"])


# ------------------------------------------------------------------ batched
class Batch:
    """Results of tc.solve_many, arrays of the broadcast shape (NaN where not converged).

    Built by one constructor from the report schema (layout REPORT): every report output is an
    array property (theta0, omega1, ..., ybar1, ybar2, beta, zeta, shear, torque, moment, ...; a new
    output of the schema is one here too), as on Solution.  Immutable."""

    # the per-point columns of the tables (to_pandas, to_xarray): the report's scalars, then these
    FIELDS = layout.REPORT_SCALARS + ("clipped_load_fraction", "converged", "residual_norm", "iterations", "reason")

    def __init__(self, load, camber, speed, report, *, coefficients, clipped_load_fraction, converged, residual_norm,
                 iterations, reason, z, tire=None, readings=None, basis=None, foundation="bilateral", ends="clamped"):
        # report: shape + (N_REPORT,), NaN where not converged; coefficients: shape + (6,) (the paper's
        # scheme) or shape + (2, n_x, n_y) (the weak-form belt's); z: shape + (9,) or the belt's u
        self.__dict__.update(load=load, camber=camber, speed=speed, _report=report, coefficients=coefficients,
                             clipped_load_fraction=clipped_load_fraction, converged=converged,
                             residual_norm=residual_norm, iterations=iterations, reason=reason, z=z, tire=tire,
                             readings=readings, basis=basis, foundation=foundation, ends=ends)

    def __setattr__(self, name, value):
        raise AttributeError(f"a Batch is immutable (cannot set {name!r})")

    def __repr__(self) -> str:
        n, ok = self.load.size, int(np.sum(self.converged))
        return (f"Batch({n} points of shape {self.load.shape}, {ok} converged, basis={self.basis!r}, "
                f"ends={self.ends!r}; arrays: {', '.join(self.FIELDS)})")

    @property
    def report(self) -> dict:
        """name -> array of the batch's shape, the report's outputs (layout REPORT, SI)."""
        return {k: self._report[..., i] for i, k in enumerate(layout.REPORT_NAMES)}

    @cached_property
    def iso(self) -> "iso.IsoView":
        """ISO 8855 / TYDEX-W view of every point (arrays of the batch's shape; NaN where not
        converged), from the same closed-form moments as Solution.iso."""
        from . import functions
        shape = self.load.shape
        ok = self.converged.ravel()
        if self.basis is not None:
            m = np.full((3, ok.size), np.nan)
            ops = np.column_stack([self.load.ravel(), self.camber.ravel(), self.speed.ravel()])
            u = self.z.reshape(ok.size, -1)
            for i in np.flatnonzero(ok):
                m[:, i] = belt.BeltState(self.tire, ops[i], self.basis, self.foundation, u[i], self.readings,
                                         self.ends).moments()
            W_q, M_q, Y_q = (v.reshape(shape) for v in m)
            return iso.from_moments(np.where(self.converged, self.load, np.nan), self.camber, self.camber_thrust,
                                    self.tire.a * self.theta0, np.where(self.converged, self.tire.b, np.nan),
                                    W_q, M_q, Y_q)
        P = np.array([layout.param_vector(self.tire.vector(), op, self.readings)
                      for op in np.column_stack([self.load.ravel(), self.camber.ravel(), self.speed.ravel()])[ok]])
        m = np.full((3, ok.size), np.nan)
        if ok.any():
            m[:, ok] = np.asarray(functions.get("pressure_moments")(self.z.reshape(-1, layout.N_Z)[ok].T, P.T))
        c = self.tire.a * self.theta0
        W_q, M_q, Y_q = (v.reshape(shape) for v in m)
        return iso.from_moments(np.where(self.converged, self.load, np.nan), self.camber, self.camber_thrust,
                                c, np.where(self.converged, self.tire.b, np.nan), W_q, M_q, Y_q)

    def _columns(self) -> dict:
        """name -> array of the batch's shape: inputs, outputs, ISO view (SI)."""
        cols = {"load": self.load, "camber": self.camber, "speed": self.speed}
        cols.update({k: getattr(self, k) for k in self.FIELDS})
        cols.update({f"iso_{k}": a for k, a in iso.flat(self.iso).items()})
        return {k: np.broadcast_to(np.asarray(a), self.load.shape) for k, a in cols.items()}

    @staticmethod
    def units() -> dict:
        """The tables' units by column, from the schema (layout OP, REPORT) and the ISO view's."""
        u = {o: unit for o, unit, _ in layout.OP}
        u.update({k: unit for k, unit in layout.REPORT if k in Batch.FIELDS})
        u.update(clipped_load_fraction="1", residual_norm="1", iterations="1", converged="", reason="")
        u.update({f"iso_{k}": unit for k, unit in iso.UNITS.items()})
        return u

    def to_pandas(self):
        """One row per point (pandas, the optional extra `tirecasadi[tables]`)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Batch.to_pandas needs pandas: pip install 'tirecasadi[tables]'") from None
        df = pd.DataFrame({k: a.ravel() for k, a in self._columns().items()})
        df.attrs["units"] = {k: u for k, u in self.units().items() if k in df.columns}
        df.attrs["tire"] = self.tire.label if self.tire else ""
        return df

    def to_xarray(self):
        """An xarray Dataset with the batch's shape: an axis along which exactly one input (load,
        camber, speed) varies, and the others are constant, is named after it with that input as its
        coordinate (solve_many(t, W[:, None], al[None, :], V): dims (load, camber)); other axes are
        dim_0, dim_1, ... with the inputs as coordinates on all axes; a 0-d batch has none
        (optional extra `tirecasadi[tables]`)."""
        try:
            import xarray as xr
        except ImportError:
            raise ImportError("Batch.to_xarray needs xarray: pip install 'tirecasadi[tables]'") from None
        cols = self._columns()
        inputs_ = {"load": self.load, "camber": self.camber, "speed": self.speed}
        nd = self.load.ndim

        def varies(a, ax):      # a varies along axis ax (it has more than one value there)
            return a.shape[ax] > 1 and not np.all(a == np.take(a, [0], axis=ax))

        dims, coords = [], {}
        for ax in range(nd):
            along = [k for k, a in inputs_.items() if varies(a, ax)]
            only = (len(along) == 1 and not any(varies(inputs_[along[0]], o) for o in range(nd) if o != ax)
                    and along[0] not in dims)
            dims.append(along[0] if only else f"dim_{ax}")
        dims = tuple(dims)
        for k, a in inputs_.items():
            if k in dims:
                ax = dims.index(k)
                coords[k] = (k, a[tuple(slice(None) if o == ax else 0 for o in range(nd))])
            else:
                coords[k] = (dims, a)
        data = {k: (dims, a) for k, a in cols.items() if k not in inputs_}
        ds = xr.Dataset(data, coords=coords)
        units = self.units()
        for k, u in units.items():
            if k in ds.variables:
                ds[k].attrs["units"] = u
        ds.attrs.update({"tire": self.tire.label if self.tire else "", "frame": "paper (iso_* fields: ISO 8855)"})
        return ds


_report_properties(Batch, lambda r, i: r[..., i], " per point")


def solve_many(tire: Tire, load, camber=0.0, speed=0.0, *, formulation: str = "consistent",
               threads: int = 2, block: int = 16, pressure_map: bool = False, inclination=None, basis=None,
               foundation: str | None = None, ends: str | None = None, **readings) -> Batch:
    """Batched compiled solves over broadcast arrays of load, camber, speed (C, both cores).

    Points are solved in the flattened (C) order in blocks of ``block``: each block starts
    from the default guess and warm-starts along the sweep, so the results do not depend
    on ``threads`` (bit for bit).  A point that does not converge, or whose short side has
    no contact (load too small), is marked (converged False, reason) and its values NaN.
    Memory: 9 unknowns and the outputs per point.  The readings (torque_ends=...): as in solve.
    pressure_map=True also fills clipped_load_fraction (about 3 us a point; NaN otherwise); where the
    fraction is known (pressure_map=True, the weak-form belt) a batch whose clipped map carries more
    than (1 + CLIP_WARN) W at some points issues one PressureMapWarning, as solve does per point.
    Numbers in SI or pint quantities (arrays of them too); inclination: as in solve.
    basis, foundation, ends: the weak-form belt, as in solve (C tc_solve_belt_many; each point alone,
    so block does not apply; clipped_load_fraction is then always filled).
    """
    load, camber, speed = _op_si(load, camber, speed, inclination, batch=True)
    if not isinstance(pressure_map, bool):
        raise InputError("pressure_map", f"must be True or False, got {pressure_map!r}")
    inputs.check_tire(tire)
    readings = inputs.check_readings(formulation, readings)
    for name, val in (("threads", threads), ("block", block)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or not 1 <= val <= 2**20:
            raise InputError(name, f"must be an integer in [1, 2**20], got {val!r}")
    W, al, V = inputs.check_operating_points(load, camber, speed, tire, formulation)
    shape = W.shape
    W, al, V = W.ravel(), al.ravel(), V.ravel()
    prep = condensed.prepared(tire, formulation, readings)
    ops = np.column_stack([W, al, V])
    chosen = belt.choose(formulation, basis, foundation)
    ends = belt.check_ends(ends, chosen is not None)
    basis, foundation = chosen if chosen is not None else (None, None)
    if chosen is not None:
        code = belt.code(foundation, ends)
        _, z, rep, rn, it, st = compiled.solve_belt_many(prep, ops, basis, code, RESIDUAL_TOL, int(threads))
    else:
        _, z, rep, rn, it, st = compiled.solve_many(prep, ops, RESIDUAL_TOL, MAX_ITER, int(block), int(threads))
    col = {k: rep[:, i] for i, k in enumerate(layout.REPORT_NAMES)}
    ok = st == compiled.CONVERGED
    reason = np.where(ok, "", "Newton did not converge" if basis is None else
                      "the weak-form belt did not converge (a singular system or a cycling contact set)").astype(object)
    reason[st == compiled.BAD_INPUT] = "bad input"
    out_of_range = st == compiled.OUT_OF_RANGE
    no_root = out_of_range & np.isnan(col["theta0"])     # no root inside the envelope (tc_load_range)
    shoulder = out_of_range & ~no_root & ~sides_in_envelope(col["ybar1"], col["ybar2"])
    reason[out_of_range] = "theta0 outside the ring table's range"
    reason[shoulder] = (f"load too small for the camber: the patch's short side is below "
                        f"{100 * layout.CONSTANTS['SIDE_RATIO_MIN']:g} % of the long side (tc.min_load gives the "
                        "envelope's lower end)")
    if ends == "junction":
        # the junction's theta0 follows from the belt: its envelope is found on the junction
        reason[shoulder] = (f"load too small for the camber (the far side's kinematic half length below "
                            f"{100 * layout.CONSTANTS['SIDE_RATIO_MIN']:g} % of the leaning side's)")
    ranges = {}
    for i in np.flatnonzero(no_root):
        key = (float(ops[i, 1]), float(ops[i, 2]))
        if key not in ranges:        # per (camber, speed): the junction's is 0.1-1 s
            ranges[key] = (compiled.belt_load_range(prep, ops[i], basis, code, RESIDUAL_TOL) if chosen is not None
                           else compiled.load_range(prep, ops[i]))[1]
        lo, hi = ranges[key]
        reason[i] = f"no solution inside the model's envelope: the load must be in [{lo:.0f}, {hi:.0f}] N here"

    clipped = np.full(W.shape, np.nan)
    if basis is not None:
        nx, ny = basis
        for i in np.flatnonzero(ok):
            clipped[i] = belt.BeltState(tire, ops[i], basis, foundation, z[i], readings, ends).moments(clip=True)[0] / W[i]
        coeffs = np.where(ok[:, None], z[:, : 2 * nx * ny], np.nan).reshape(shape + (2, nx, ny))
    else:
        if pressure_map:
            for i in np.flatnonzero(ok):
                clipped[i] = compiled.clipped_load_fraction(prep, ops[i], z[i])[1]
        ia = layout.REPORT_INDEX["a0"]
        coeffs = np.where(ok[:, None], rep[:, ia: ia + 6], np.nan).reshape(shape + (6,))
    _warn_batch_pressure_map(clipped, W, al, V)
    report = np.where(ok[:, None], rep, np.nan).reshape(shape + (layout.N_REPORT,))
    return Batch(W.reshape(shape), al.reshape(shape), V.reshape(shape), report, coefficients=coeffs,
                 clipped_load_fraction=clipped.reshape(shape), converged=ok.reshape(shape),
                 residual_norm=rn.reshape(shape), iterations=it.reshape(shape).astype(int),
                 reason=reason.reshape(shape), z=z.reshape(shape + (z.shape[1],)), tire=tire, readings=readings,
                 basis=basis, foundation=foundation or "bilateral", ends=ends)


def _readings_doc() -> str:
    """The readings' lines of solve's docstring, from the schema (layout.READING_CHOICES)."""
    return "\n".join(f"    ``{n}``: one of {list(ch)} ({meaning}; consistent: {own['consistent']!r}, "
                     f"paper: {own['paper']!r})" for n, _, ch, own, meaning in layout.READING_CHOICES)


solve.__doc__ = solve.__doc__.replace("{readings}", _readings_doc())
