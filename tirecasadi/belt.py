"""The converged contact belt: the weak form of (47)-(55) on an enrichable basis, with a bilateral
or tensionless tread foundation (consistent formulation; docs/model.md, "The contact belt's weak
form").  The C does the work (tirecasadi/csrc/tc_belt.c over kernels derived in derive/belt.py);
this module checks the arguments, calls it and maps its status to the package's errors.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

from . import compiled, condensed, layout
from .errors import InputError, SolveError

NX_MAX = layout.CONSTANTS["BELT_NX_MAX"]
NY_MAX = layout.CONSTANTS["BELT_NY_MAX"]
FOUNDATIONS = layout.FOUNDATIONS
ENDS = layout.ENDS            # "clamped": the paper's trial functions (62); "junction": the consistent ends
# the consistent formulation's default foundation and ends, from the schema's tc_solve_belt argument
# (layout BELT_DEFAULT_FOUNDATION): tensionless, with the junction ends (the tread's compression
# vanishes at the contact ends)
_DEFAULT_CODE = layout.CONSTANTS["BELT_DEFAULT_FOUNDATION"]
DEFAULT_FOUNDATION = FOUNDATIONS[_DEFAULT_CODE & ~layout.CONSTANTS["BELT_FLAGS"]]
DEFAULT_ENDS = ENDS[1] if _DEFAULT_CODE & layout.CONSTANTS["BELT_JUNCTION"] else ENDS[0]
PAPER_BASIS = (6, 1)        # the paper's quintic f(x) (63) times (ybar^2 - y^2)^2 (61)
# the smallest basis whose map is within 1 % of p of the next richer one (docs/results.md,
# "Convergence of the contact belt"; tests/test_belt.py checks the choice)
DEFAULT_BASIS = (layout.CONSTANTS["BELT_DEFAULT_NX"], layout.CONSTANTS["BELT_DEFAULT_NY"])   # the schema's


def check_basis(basis) -> tuple[int, int]:
    """A pair (n_x, n_y) of integers with 1 <= n_x <= NX_MAX, 1 <= n_y <= NY_MAX, else InputError('basis')."""
    if isinstance(basis, str):
        raise InputError("basis", f"must be a pair (n_x, n_y) of positive integers or 'paper' (the paper's "
                         f"scheme, in tc.solve), got {basis!r}")
    try:
        nx, ny = basis
    except (TypeError, ValueError):
        raise InputError("basis", f"must be a pair (n_x, n_y) of positive integers, got {basis!r}") from None
    for v in (nx, ny):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral):
            raise InputError("basis", f"must be a pair (n_x, n_y) of positive integers, got {basis!r}")
    nx, ny = int(nx), int(ny)
    if not (1 <= nx <= NX_MAX and 1 <= ny <= NY_MAX):
        raise InputError("basis", f"({nx}, {ny}) is outside the supported range 1 <= n_x <= {NX_MAX}, "
                         f"1 <= n_y <= {NY_MAX} (Legendre modes across the belt, even modes along it)")
    return nx, ny


def check_foundation(foundation) -> int:
    """The foundation's code (layout FOUNDATIONS), else InputError('foundation')."""
    if not isinstance(foundation, str) or foundation not in FOUNDATIONS:
        raise InputError("foundation", f"must be one of {', '.join(map(repr, FOUNDATIONS))}, got {foundation!r}")
    return FOUNDATIONS.index(foundation)


def check_ends(ends, weak_form: bool) -> str:
    """The contact belt's ends (layout ENDS; None: DEFAULT_ENDS for the weak-form belt, "clamped"
    for the paper's scheme), else InputError('ends'); weak_form: whether the solve is the weak-form
    belt (belt.choose gave a basis) rather than the paper's scheme, which has the clamped ends (62) only."""
    if ends is None:
        return DEFAULT_ENDS if weak_form else "clamped"
    if not isinstance(ends, str) or ends not in ENDS:
        raise InputError("ends", f"must be one of {', '.join(map(repr, ENDS))}, got {ends!r}")
    if not weak_form and ends != "clamped":
        raise InputError("ends", "the consistent junction at the contact ends is the weak-form belt's "
                         "(consistent formulation, basis (n_x, n_y)); the paper's scheme has the clamped ends (62)")
    return ends


def code(foundation: str, ends: str = "clamped") -> int:
    """tc_solve_belt's foundation argument: the foundation's code (check_foundation) with the ends'
    flag (layout CONSTANTS BELT_JUNCTION for "junction")."""
    return check_foundation(foundation) | (layout.CONSTANTS["BELT_JUNCTION"] if ends == "junction" else 0)


def choose(formulation: str, basis, foundation, scheme_options=()):
    """The contact belt a solve asks for: the weak form's (basis, foundation), checked, with the
    defaults DEFAULT_BASIS and DEFAULT_FOUNDATION (the consistent formulation's), or None for
    the paper's scheme (67)-(70): the paper formulation, basis "paper" (with at most the bilateral
    foundation), or, with neither basis nor foundation given, a request for one of the paper
    scheme's own options (scheme_options: the names of the given backend, ring, z0 that only its
    nine-unknown Newton has).  The one rule of tc.solve, solve_many and build_fmu; InputError
    naming the argument."""
    if isinstance(basis, str) and basis == "paper":
        if foundation not in (None, "bilateral"):
            raise InputError("foundation", "the paper's scheme has the bilateral tread foundation of (48)")
        return None
    if basis is None and foundation is None and (formulation != "consistent" or scheme_options):
        return None
    if formulation != "consistent":
        raise InputError("basis", "the paper formulation is the print's scheme (67)-(70) on its quintic; "
                         "basis and foundation belong to the consistent formulation's weak form")
    basis = check_basis(DEFAULT_BASIS if basis is None else basis)
    foundation = DEFAULT_FOUNDATION if foundation is None else foundation
    check_foundation(foundation)
    return basis, foundation


def solve(prep, op, basis, foundation: str, tol: float, ends: str = "clamped"):
    """(u, stats, report) of the belt at op; SolveError (contact set cycling, not converged)."""
    st, u, stats, rep = compiled.solve_belt(prep, op, basis, code(foundation, ends), tol)
    if st == compiled.NOT_CONVERGED:
        point = {"load": float(op[0]), "camber": float(op[1]), "speed": float(op[2]), "basis": tuple(basis),
                 "foundation": foundation, "active-set sweeps": stats.active_sweeps}
        if stats.active_cycle:
            raise SolveError("tensionless contact set (the damped semi-smooth Newton stalled: no step along "
                             "its direction decreases the rows, the contact set cycles)", math.inf, tol, point)
        if stats.active_sweeps >= layout.CONSTANTS["BELT_ACTIVE_MAX"] and not math.isfinite(stats.residual_norm):
            raise SolveError(f"tensionless contact set (it still changed after {stats.active_sweeps} sweeps)",
                             math.inf, tol, point)
        raise SolveError("contact belt weak form", stats.residual_norm, tol, point)
    return st, u, stats, rep


class BeltState:
    """A belt solution's evaluation at points: pressure, wbar, moments (all in C)."""

    def __init__(self, tire, op, basis, foundation, u, readings, ends="clamped"):
        self.prep = condensed.prepared(tire, "consistent", readings)
        self.op = np.asarray(op, float)
        self.basis = tuple(basis)
        self.foundation = foundation
        self.ends = ends
        self.code = code(foundation, ends)
        self.u = np.asarray(u, float)

    def _ok(self, st, what):
        if st != compiled.CONVERGED:
            raise SolveError(f"{what} of a converged belt", math.nan, 0.0, {"status": st})

    def pressure(self, x, y):
        """The reported q(x, y) [Pa] (clipped at 0 when tensionless; 0 outside) and inside."""
        st, q, inside = compiled.belt_pressure(self.prep, self.op, self.basis, self.code, self.u, x, y)
        self._ok(st, "pressure")
        return q, inside

    def values(self, x, y):
        """The linear law's q (unclipped) and wbar at the points (x, y), 0 outside the patch."""
        st, q, wb = compiled.belt_values(self.prep, self.op, self.basis, self.code, self.u, x, y)
        self._ok(st, "pressure")
        return q, wb

    def grid(self, xi, s):
        """The linear law's q (unclipped) and wbar on the tensor grid xi x s (rule coordinates)."""
        st, q, wb = compiled.belt_grid(self.prep, self.op, self.basis, self.code, self.u, xi, s)
        self._ok(st, "pressure grid")
        return q, wb

    def moments(self, clip: bool | None = None):
        """int int q dA, int int x q dA, int int y q dA of the reported q (clip: of max(q, 0))."""
        st, m = compiled.belt_moments(self.prep, self.op, self.basis, code("tensionless", self.ends) if clip else self.code,
                                      self.u)
        self._ok(st, "moments")
        return m

    def setup(self) -> dict:
        """The belt's problem at this theta0 (layout BELT_SETUP), by name."""
        st, s = compiled.belt_setup(self.prep, self.op, self.basis, self.code, self.u)
        self._ok(st, "setup")
        return dict(zip(layout.BELT_SETUP_NAMES, (float(v) for v in s)))

    def coefficients(self) -> np.ndarray:
        """a_ik [m] as an array (parity, i, k): parity 0 the even y-modes L_2k, 1 the odd L_2k+1."""
        nx, ny = self.basis
        return self.u[: 2 * nx * ny].reshape(2, nx, ny)
