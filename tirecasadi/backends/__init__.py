"""The solve's backends behind one seam: the same calls for the compiled library (the ring table
or the full ring in C) and for the same Functions in process (CasADi), so that the API
(tirecasadi/solve.py) has no `if backend ==` chains.  A backend is made by ``runner(...)`` and
answers:

* ``run(op, z0) -> (status, z, residual norm, iterations, Q)``: one solve at op (the compiled
  ones with the library's fallbacks, TC_CONTINUE), Q what ``report`` takes;
* ``run.report(op, z, Q)``: the report vector (layout REPORT);
* ``run.outputs(op, z, Q)``: (report, clipped load fraction, extras: tc_solve_point's POINT tail
  or None) in one call (the generic one from ``clipped_load_fraction`` and ``extras``),
  ``run.checks_envelope`` (whether the solve's status already says the envelope: tc__in_range).

The reference backend (tirecasadi/reference.py) is an independent oracle with its own solve and
does not sit behind this seam.
"""
from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from .. import compiled, condensed, inprocess, layout
from ..errors import InputError, SolveError

RESIDUAL_TOL = 1e-10   # on the scaled contact rows; their round-off floor is ~1e-15 with the table
# With the full FD ring the rows inherit its round-off: Q's noise grows as n^6 (measured
# ~1e-10 relative at 480 intervals, ~1e-8 at 960, long double), through F/W and zeta into the
# load and moment rows: up to ~2e-10 with the finest level at 640 intervals.  5e-9 is 25x that.
RESIDUAL_TOL_FULL = 5e-9
MAX_ITER = 30
_POINT_CLIPPED = layout.POINT_NAMES.index("clipped_load_fraction")
_N_REPORT = layout.N_REPORT


class _Backend:
    checks_envelope = False

    def __init__(self, tire, formulation, ring, n, extrapolate, readings, camber=1.0):
        self.tire, self.formulation, self.ring = tire, formulation, ring
        self.n, self.levels = n, (layout.TABLE_LEVELS if extrapolate else 1)
        self.readings = readings
        self.f = layout.variant_code(formulation, readings)
        # the table of this tire and readings exists for ring="full" with camber too: its build
        # checks that the free belt's out-of-plane response is regular over the model's domain (no
        # pole, docs/model.md "Readings"); without camber that response does not enter (T = M = 0)
        prep = condensed.prepared(tire, formulation, readings) if ring == "table" or camber != 0 else None
        self.prep = prep if ring == "table" else None


    @property
    def tol(self) -> float:
        """The contact rows' tolerance (read at each call: a backend is made once per choice)."""
        return RESIDUAL_TOL if self.ring == "table" else RESIDUAL_TOL_FULL

    @cached_property
    def tv(self):
        """The tire vector (the full ring's and the in-process paths'; the table's is in prep)."""
        return np.array(self.tire.vector())

    def P(self, op):
        return np.array(layout.param_vector(self.tv, op, self.readings))

    def extras(self, Q):
        return None

    def outputs(self, op, z, Q):
        """(report, clipped load fraction, extras) of a solution."""
        return self.report(op, z, Q), self.clipped_load_fraction(op, z, Q), self.extras(Q)

    def clipped_load_fraction(self, op, z, Q=None):
        """int int max(q, 0) dA / W: the pressure_fractions Function in process (the C's twin)."""
        return float(inprocess.evaluate("pressure_fractions", z, self.P(op))[0].ravel()[0])


class CompiledTable(_Backend):
    """The C library with the ring table: tc_solve_point, one call for z, the report, the clipped
    load fraction and the moments (layout POINT)."""

    checks_envelope = True     # tc_solve's status says the envelope (tc__in_range)

    def __init__(self, *args):
        super().__init__(*args)
        self.address = compiled.address(self.prep)      # the prepared tire lives in condensed's cache

    def __call__(self, op, z0):
        st, z, rn, it, point = compiled.solve_point(self.prep, op, z0, self.tol, MAX_ITER, self.address)
        if st == compiled.OUT_OF_RANGE and not math.isfinite(point[layout.REPORT_INDEX["theta0"]]):
            st = compiled.NOT_CONVERGED      # no root inside the envelope: solve() names the load's range
        return st, z, rn, it, point          # the point stands for Q: report() takes it as is

    def report(self, op, z, Q):
        return Q[:_N_REPORT]                 # tc_solve_point returned the report of z

    def outputs(self, op, z, Q):
        """(report, clipped load fraction, extras) of a point in one call (tc.solve's hot path)."""
        return Q[:_N_REPORT], Q[_POINT_CLIPPED], Q[_N_REPORT:]


class CompiledFull(_Backend):
    """The C library with the full ring at every iterate (tc_solve_full)."""

    def __call__(self, op, z0):
        st, z, rn, it, Q = compiled.solve_full(self.f, self.tv, np.asarray(op, float), self.n, self.levels, z0,
                                               self.tol, MAX_ITER)
        if st == compiled.BAD_INPUT:
            raise InputError("z0" if z0 is not None else "load",
                             "the compiled solver rejected the input (non-finite start or parameters)")
        return st, z, rn, it, Q

    def report(self, op, z, Q):
        st, rep = compiled.report_q(self.f, self.tv, op, z, Q)
        if st != compiled.CONVERGED:
            raise SolveError("report of a converged point", math.nan, 0.0, {"status": st})
        return rep


class InProcess(_Backend):
    """The same Functions evaluated by CasADi in process (a check of the compiled library; one
    Newton solve, without the library's fallbacks)."""

    def __call__(self, op, z0):
        op = np.asarray(op, float)
        z0 = inprocess.evaluate("initial_guess", self.P(op))[0].ravel() if z0 is None else np.asarray(z0, float)
        data = self.prep[layout.PREP_TABLE:] if self.ring == "table" else np.zeros(0)
        z, rn, it, Q = inprocess.solve(self.formulation, self.ring, self.P(op), data, z0, self.n or 0,
                                       self.readings["end_condition"])
        st = compiled.CONVERGED if (math.isfinite(rn) and rn <= self.tol) else compiled.NOT_CONVERGED
        return st, z, rn, it, Q

    def report(self, op, z, Q):
        return inprocess.evaluate(f"report_{self.formulation}", z, self.P(op), Q)[0].ravel()


BACKENDS = {("compiled", "table"): CompiledTable, ("compiled", "full"): CompiledFull,
            ("casadi", "table"): InProcess, ("casadi", "full"): InProcess}


_RUNNERS: dict = {}    # the backends made, by their choice (as condensed's cache keeps the prepared tires)


def runner(tire, formulation, backend, ring, n, extrapolate, readings, camber=1.0) -> _Backend:
    """The backend of a (backend, ring) choice (checked by the caller), made once per choice."""
    key = (tire, layout.variant_code(formulation, readings), backend, ring, n, extrapolate,
           ring == "table" or camber != 0)
    run = _RUNNERS.get(key)
    if run is None:
        run = _RUNNERS[key] = BACKENDS[(backend, ring)](tire, formulation, ring, n, extrapolate, readings, camber)
    return run
