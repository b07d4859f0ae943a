"""The floating-up grid: the model's pressure on the GRID_N x GRID_N grid over the patch
(x uniform across the belt, y = ybar(x) s with s uniform, trapezoidal weights, the edges
s = +-1 in the patch) that gives Solution.lifted's region, and the converged belt's peak
pressure and lifted area.  The paper scheme's peak pressure and lifted area (Solution's, the
sweep's through PressureGrid.__call__, the FMU's) come from the solution itself
(tc_pressure_extrema, csrc/tc_pressure_extrema.c).

It is computed in C, once for every caller (tc_pressure_grid, csrc/tc_pressure_grid.c): on
the grid q (48) is a polynomial of degree 9 in x and 4 in s, so it is interpolated exactly
from 10 x 5 Chebyshev nodes and checked at 21 grid points; where the check fails the whole
grid is evaluated instead (counted in full_grid_points).  About 10 us a point.
"""
from __future__ import annotations

import threading
from functools import lru_cache

import numpy as np

from . import layout

N = layout.CONSTANTS["GRID_N"]
_OUT = {n: i for i, n in enumerate(layout.GRID_NAMES)}
_MX = {n: i for i, n in enumerate(layout.MAP_EXTREMA_NAMES)}


class PressureGrid:
    """The floating-up grid of one tire and formulation (module docstring): its prepared tire
    and the grid memory (tc_grid_init), one per thread (ctypes releases the GIL during the
    call).  check_tol < 0 forces the whole grid (a test)."""

    N = N

    def __init__(self, tire, formulation: str, check_tol: float | None = None):
        from . import compiled, condensed
        self.prep = np.ascontiguousarray(condensed.prepared(tire, formulation), float)
        self._local, self._tol = threading.local(), check_tol
        self._memory, self._call = compiled.grid_memory, compiled.pressure_grid
        self._local.memory = self._memory(check_tol)      # this thread's; raises LibraryError without the library
        self.b = tire.b
        self.xs, self.ss, self.wx, self.ws = axes(self.b)
        self.full_grid_points = 0

    def evaluate(self, load, camber, speed, z, with_q: bool = True):
        """((peak pressure [Pa], lifted area [m^2]), q on the grid (unclipped) [Pa] or None) at a
        converged point: row i of q at xs[i], column j at y = ybar(xs[i]) ss[j]."""
        memory = getattr(self._local, "memory", None)
        if memory is None:
            memory = self._local.memory = self._memory(self._tol)
        st, out, Q = self._call(self.prep, np.array([load, camber, speed], float), z, memory, with_q)
        if st != 0:
            raise ValueError(f"tc_pressure_grid returned status {st}")
        self.full_grid_points += int(out[_OUT["full_grid"]])
        return (float(out[_OUT["peak_pressure"]]), float(out[_OUT["lifted_area"]])), Q

    def evaluate_belt(self, prep, op, basis, foundation_code: int, u, with_q: bool = True):
        """The same for a weak-form belt solution u of the prepared tire prep (its readings)
        (tc_belt_pressure_grid): q is the belt's linear law."""
        from . import compiled
        memory = getattr(self._local, "memory", None)
        if memory is None:
            memory = self._local.memory = self._memory(self._tol)
        st, out, Q = compiled.belt_pressure_grid(prep, np.asarray(op, float), basis, foundation_code, u, memory,
                                                 with_q)
        if st != 0:
            raise ValueError(f"tc_belt_pressure_grid returned status {st}")
        return (float(out[_OUT["peak_pressure"]]), float(out[_OUT["lifted_area"]])), Q

    def __call__(self, load, camber, speed, z):
        """(peak pressure [Pa], lifted area [m^2]) at a converged point of the paper's scheme: from
        the solution itself (tc_pressure_extrema, as Solution.peak_pressure and Solution.lifted.area),
        not the grid."""
        from . import compiled
        st, out = compiled.pressure_extrema(self.prep, (load, camber, speed), z)
        if st != 0:
            raise ValueError(f"tc_pressure_extrema returned status {st}")
        return float(out[_MX["peak_pressure"]]), float(out[_MX["lifted_area"]])


def axes(b: float, n: int = N):
    """The grid's x (uniform across the belt), s (uniform in [-1, 1]) and their trapezoidal weights."""
    xs, ss = np.linspace(-b / 2, b / 2, n), np.linspace(-1, 1, n)
    wx = np.full(n, xs[1] - xs[0])
    ws = np.full(n, ss[1] - ss[0])
    wx[[0, -1]] /= 2
    ws[[0, -1]] /= 2
    return xs, ss, wx, ws


@lru_cache(maxsize=16)
def for_tire(tire, formulation: str) -> PressureGrid:
    """The grid of a tire (cached: its prepared tire and grid memory)."""
    return PressureGrid(tire, formulation)
