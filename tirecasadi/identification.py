"""Identifying a tire's free parameters from measured footprints (issue 21, item 2).

``tc.identify(tire, data, free=[...])`` fits the free tire parameters by weighted least squares
to a table of measurements: rows of a footprint map (x, y, pressure: one row per sensor point,
many rows per operating point) and scalar measurements (deflection, contact_length,
camber_thrust), each row at its operating point (load, camber or inclination, speed).  Rows with
the same (load, camber, speed) are one operating point: one solve, one set of derivatives.

The method: SciPy's ``least_squares`` (trust-region reflective, ``method="trf"``) on the weighted
residuals with the exact Jacobian of tc.sensitivities (``S.pressure(x, y, p)`` for the map rows,
``S[output, p]`` for the scalars).  Why not IPOPT through casadi.nlpsol: the model is a black
box to CasADi's NLP here (each residual is a converged Newton solve in C, its derivatives the
implicit function theorem's, not one expression graph), and a least-squares problem with simple
bounds is what trf is for: it takes the Jacobian as a callable, keeps the iterates strictly
inside the bounds, and a trial tire that cannot be solved is a rejected step (a large residual
makes the trust region shrink) instead of a failed NLP.  IPOPT would need the same callbacks and
its Hessian by a Gauss-Newton approximation anyway.

Scaling: each free parameter is fitted in its logarithm (a relative change) when its physical
range (layout.TIRE_RANGE) is positive, else in units of its starting value (or of its range's
upper end when it starts at 0); it stays inside its range (or the given ``bounds``, which must
lie inside it) and the trial tire must meet the tire rules (Tire.replace).

Weighting: each measured column c is divided by a scale sigma_c: the given ``sigma[c]`` (the
measurement's standard deviation, SI) or by default the root mean square of the column's measured
values (for the map: over all its rows); the residual of row i is (model_i - measured_i) / sigma_c.

The covariance is Gauss-Newton's, s^2 (J^T J)^-1 in the scaled parameters with s^2 = sum r^2 /
(m - n) from the residual (m measurements, n free parameters), carried to each parameter by its
scaling (the delta method): the standard errors and the correlation matrix of the result.  Data
that cannot identify a parameter (J rank deficient, a correlation above CORRELATION_MAX) give an
IdentificationWarning.  docs/identify.md.
"""
from __future__ import annotations

import csv
import dataclasses
import math
import re
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import inputs, layout
from .errors import IdentificationWarning, InputError, PressureMapWarning, SolveError

# the measured columns: the operating point's, the map's, the scalars' (SI units)
OP_COLUMNS = ("load", "camber", "inclination", "speed")
MAP_COLUMNS = ("x", "y", "pressure")
CELL_COLUMNS = ("cell_x", "cell_y")             # a sensor cell's extent along x and y: its map value is the cell's mean
ISO_COLUMNS = ("X", "Y")                         # the map's points in ISO 8855 axes: x = -Y, y = X
SCALAR_COLUMNS = ("deflection", "contact_length", "camber_thrust")
# each scalar column's output of tc.sensitivities (S[output, parameter]) and of a Solution
_SENSITIVITY_OUTPUT = {"deflection": "deflection", "contact_length": "iso_contact_length",
                       "camber_thrust": "camber_thrust"}
MEASURED = ("pressure",) + SCALAR_COLUMNS
UNITS = {"load": "N", "camber": "rad", "inclination": "rad", "speed": "m/s", "x": "m", "y": "m", "X": "m", "Y": "m",
         "cell_x": "m", "cell_y": "m", "pressure": "Pa", "deflection": "m", "contact_length": "m", "camber_thrust": "N"}
_PINT = {"N": "newton", "rad": "radian", "m/s": "meter / second", "m": "meter", "Pa": "pascal"}
# a column's SI suffix as the CLI writes them (load_N, x_m, pressure_Pa, speed_m_s, ...)
_SUFFIX = {"N": "_N", "rad": "_rad", "m/s": "_m_s", "m": "_m", "Pa": "_Pa"}
_UNIT_IN_NAME = re.compile(r"^\s*([A-Za-z_]+)\s*[\[(]\s*([^\])]+?)\s*[\])]\s*$")   # "x [mm]", "pressure (kPa)"

CORRELATION_MAX = 0.99       # |correlation| above it: the data identify only a combination (warns)
RANK_RTOL = 1e-9             # a singular value of the weighted J below RANK_RTOL x the largest: rank deficient
BOUND_TOL = 1e-6             # a parameter within this (scaled) distance of a bound is at it
PENALTY = 1e3                # a trial tire that cannot be solved: each residual PENALTY x (1 + the start's rms)
SAME_VALUE_RTOL = 1e-9       # a scalar column's values at one operating point must agree to this
CELL_GAUSS = 3               # Gauss-Legendre nodes along x and along y of a sensor cell's mean
_EDGE_INSIDE = 1e-9          # the patch end's pressure is taken this (relative) distance inside it
_SOLVE_FAILS = (SolveError, InputError)        # a trial tire refused (TireFileError, SpeedError) or unsolved


# ------------------------------------------------------------------ the data table
def _canonical(name) -> tuple:
    """(column, unit or None) of a table's column name: 'x', 'x_m' (SI suffix), 'x [mm]'; else (None, None)."""
    name = str(name).strip()
    if name in UNITS:
        return name, None
    m = _UNIT_IN_NAME.match(name)
    if m and m.group(1) in UNITS:
        return m.group(1), m.group(2)
    for col, unit in UNITS.items():
        if name == col + _SUFFIX[unit]:
            return col, unit
    return None, None


def _factor(column: str, unit) -> float:
    """The factor that takes a value in `unit` (text or a pint unit) to the column's SI unit."""
    if unit is None or str(unit) == UNITS[column]:
        return 1.0
    from . import units as _u
    ureg = _u.registry()
    try:
        q = ureg.Quantity(1.0, str(unit))
    except Exception as e:  # noqa: BLE001 - pint raises many kinds for malformed text
        raise InputError("units", f"column {column!r}: cannot read the unit {str(unit)!r} ({type(e).__name__})") from None
    si_name = column if column in inputs.SI_UNIT else None
    if si_name is None:          # x, y, X, Y, camber_thrust: a length or a force
        try:
            return float(q.m_as(_PINT[UNITS[column]]))
        except Exception:  # noqa: BLE001
            raise InputError("units", f"column {column!r}: {unit} is not a unit of {_PINT[UNITS[column]]}") from None
    try:
        return float(inputs.si(si_name, q))
    except InputError as e:
        raise InputError("units", f"column {column!r}: {str(e).split(': ', 1)[1]}") from None


def _records(data) -> tuple:
    """(labels, {name: list of values}) of a DataFrame, a list of mappings or a mapping of columns."""
    if hasattr(data, "to_dict") and hasattr(data, "columns") and hasattr(data, "index"):     # a DataFrame
        cols = {str(c): list(data[c]) for c in data.columns}
        labels = cols["source"] if "source" in cols else list(data.index)
        return [str(i) for i in labels], cols
    if isinstance(data, dict):
        cols = {}
        n = None
        for k, v in data.items():
            try:
                vals = list(v)
            except TypeError:
                raise InputError("data", f"column {k!r} must be a sequence of values, got {type(v).__name__}") from None
            if n is not None and len(vals) != n:
                raise InputError("data", f"column {k!r} has {len(vals)} values, the others {n}")
            n = len(vals)
            cols[str(k)] = vals
        return [str(i) for i in range(n or 0)], cols
    if isinstance(data, (str, bytes, Path)):
        raise InputError("data", "must be a table (a DataFrame or a list of records); read a file with "
                         "tc.read_measurements(path)")
    try:
        rows = list(data)
    except TypeError:
        raise InputError("data", f"must be a DataFrame or a list of records (dicts), got {type(data).__name__}") from None
    names: dict = {}
    for i, r in enumerate(rows):
        if not hasattr(r, "keys"):
            raise InputError("data", f"row {i} is not a record (a dict of column: value), got {type(r).__name__}")
        for k in r.keys():
            names.setdefault(str(k), None)
    cols = {k: [r.get(k) for r in rows] for k in names}
    return [str(r.get("source", i)) if hasattr(r, "get") else str(i) for i, r in enumerate(rows)], cols


def _number(column, label, v, factor) -> float:
    """A cell as an SI float (NaN when missing: None, '', NaN); a pint quantity by its own unit."""
    if v is None or (isinstance(v, str) and not v.strip()):
        return math.nan
    if hasattr(v, "m_as") and hasattr(v, "units"):
        try:
            return float(_factor(column, v.units) * v.magnitude)
        except InputError as e:
            raise InputError("data", f"row {label}, column {column!r}: {str(e).split(': ', 1)[1]}") from None
    if isinstance(v, bool):
        raise InputError("data", f"row {label}, column {column!r}: must be a number, got {v!r}")
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise InputError("data", f"row {label}, column {column!r}: must be a number, got {v!r}") from None
    if math.isinf(x):
        raise InputError("data", f"row {label}, column {column!r}: must be finite, got {v!r}")
    return x * factor


@dataclass
class _Point:
    """One operating point of the data: its rows, map points and scalar measurements."""

    load: float
    camber: float
    speed: float
    rows: list                     # labels of its rows
    map_rows: list = field(default_factory=list)
    x: np.ndarray = None
    y: np.ndarray = None
    pressure: np.ndarray = None
    cell: np.ndarray = None        # (rows, 2): each map row's cell (dx, dy), NaN: the value at the point
    scalars: dict = field(default_factory=dict)     # column -> (value, row label)


def _table(data, units=None, cell=None) -> list:
    """The data's operating points (in the order they first appear), every value in SI; a map row's
    cell from its cell_x, cell_y columns, else ``cell`` (dx, dy), else none (the value at its point)."""
    labels, cols = _records(data)
    units = dict(units or {})
    for k in units:
        if k not in UNITS:
            raise InputError("units", f"{k!r} is not a column of the data ({', '.join(UNITS)})")
    got: dict = {}
    for name, vals in cols.items():
        col, unit = _canonical(name)
        if col is None:
            continue                      # other columns (a sensor's id, 'lifted', 'source') are not read
        if col in got:
            raise InputError("data", f"column {col!r} is given twice ({got[col][0]!r} and {name!r})")
        if unit is not None and col in units:
            raise InputError("units", f"column {name!r} carries its unit; units[{col!r}] = {units[col]!r} too")
        f = _factor(col, unit if unit is not None else units.get(col))
        got[col] = (name, np.array([_number(col, lab, v, f) for lab, v in zip(labels, vals)], float))
    n = len(labels)
    if n == 0:
        raise InputError("data", "has no rows")
    # the map's points: the paper's frame (x, y) or ISO 8855 (X, Y): x = -Y, y = X
    if "X" in got or "Y" in got:
        if "x" in got or "y" in got:
            raise InputError("data", "give the map's points in the paper's frame (x, y) or in ISO axes (X, Y), not both")
        for a, b in (("X", "y"), ("Y", "x")):
            if a in got:
                name, v = got.pop(a)
                got[b] = (name, v if a == "X" else -v)
    for c in ("load", "speed"):
        if c not in got:
            raise InputError("data", f"column {c!r} is missing (every row needs load, camber or inclination, speed; "
                             "SI units, or name the unit: 'load [kN]')")
    if "camber" in got and "inclination" in got:
        raise InputError("data", "give the paper's camber or the ISO inclination (= -camber), not both")
    if "camber" not in got and "inclination" not in got:
        raise InputError("data", "column 'camber' (or 'inclination') is missing")
    W, V = got["load"][1], got["speed"][1]
    al = got["camber"][1] if "camber" in got else -got["inclination"][1]
    for name, arr in (("load", W), ("camber" if "camber" in got else "inclination", al), ("speed", V)):
        bad = np.flatnonzero(np.isnan(arr))
        if bad.size:
            raise InputError("data", f"row {labels[bad[0]]}: column {name!r} is missing a value")
    if not any(c in got for c in MEASURED):
        raise InputError("data", "has no measurement: give 'pressure' (with 'x', 'y') or one of "
                         f"{', '.join(SCALAR_COLUMNS)}")
    has_map = "pressure" in got
    if has_map or "x" in got or "y" in got:
        for c in MAP_COLUMNS:
            if c not in got:
                raise InputError("data", f"column {c!r} is missing (a map's rows need x, y and pressure)")
        given = np.column_stack([~np.isnan(got[c][1]) for c in MAP_COLUMNS])
        partial = np.flatnonzero(given.any(axis=1) & ~given.all(axis=1))
        if partial.size:
            i = partial[0]
            miss = [c for c, g in zip(MAP_COLUMNS, given[i]) if not g]
            raise InputError("data", f"row {labels[i]}: column {miss[0]!r} is missing a value (a map row needs x, y and pressure)")
    points: dict = {}
    for i in range(n):
        key = (float(W[i]), float(al[i]), float(V[i]))
        p = points.get(key)
        if p is None:
            p = points[key] = _Point(*key, rows=[])
        p.rows.append(labels[i])
        if has_map and not np.isnan(got["pressure"][1][i]):
            p.map_rows.append(i)
        for c in SCALAR_COLUMNS:
            if c in got and not np.isnan(got[c][1][i]):
                v = float(got[c][1][i])
                if c in p.scalars:
                    v0, lab0 = p.scalars[c]
                    if not abs(v - v0) <= SAME_VALUE_RTOL * max(abs(v), abs(v0)):
                        raise InputError("data", f"row {labels[i]}: column {c!r} = {v:.6g} differs from row {lab0}'s "
                                         f"{v0:.6g} at the same operating point (one value per point: average "
                                         "repeated measurements first)")
                else:
                    p.scalars[c] = (v, labels[i])
    cells = np.full((n, 2), np.nan)
    if cell is not None:
        cells[:] = cell
    if ("cell_x" in got) != ("cell_y" in got):
        raise InputError("data", f"column {'cell_y' if 'cell_x' in got else 'cell_x'!r} is missing (a sensor cell "
                         "needs both cell_x and cell_y)")
    if "cell_x" in got:
        cx, cy = got["cell_x"][1], got["cell_y"][1]
        if not np.array_equal(np.isnan(cx), np.isnan(cy)):
            i = int(np.flatnonzero(np.isnan(cx) != np.isnan(cy))[0])
            raise InputError("data", f"row {labels[i]}: a sensor cell needs both cell_x and cell_y")
        given = ~np.isnan(cx)
        cells[given] = np.column_stack([cx, cy])[given]
    if has_map:
        bad = np.flatnonzero(~np.isnan(got["pressure"][1]) & ~np.isnan(cells[:, 0]) & ~(np.min(cells, axis=1) > 0))
        if bad.size:
            raise InputError("data", f"row {labels[bad[0]]}: a sensor cell's cell_x, cell_y must be > 0, got "
                             f"{tuple(cells[bad[0]])}")
    out = []
    for p in points.values():
        idx = np.array(p.map_rows, int)
        if has_map:
            p.x, p.y, p.pressure = (got[c][1][idx] for c in MAP_COLUMNS)
            p.cell = cells[idx]
            p.map_rows = [labels[i] for i in idx]
        else:
            p.x = p.y = p.pressure = np.zeros(0)
            p.cell = np.zeros((0, 2))
        if p.pressure.size or p.scalars:
            out.append(p)
    if not out:
        raise InputError("data", "has no measured values (every measurement column is empty)")
    return out


# ------------------------------------------------------------------ reading files
_HEADER = re.compile(r"^#\s*([A-Za-z_][\w ]*?(?:\s*[\[(][^\])]*[\])])?)\s*[=:]\s*(.*?)\s*$")


def read_measurements(*paths, units=None) -> list:
    """The rows of measurement files (CSV) as a list of records (dicts; SI units, canonical column
    names, each with its 'source' (file:line)): tc.identify's ``data``.

    A file is a CSV table with a header row (the columns of tc.identify: load, camber or
    inclination, speed, x, y (or ISO X, Y), pressure, deflection, contact_length, camber_thrust;
    each name plain (SI, or a unit from ``units``), with an SI suffix as the CLI writes them
    (x_m, pressure_Pa, load_N, speed_m_s) or with its unit: 'x [mm]', 'pressure [kPa]'), after
    optional comment lines '# key = value' that give a column's value for every row of the file
    (a sensor mat's export of one load: '# load = 4 kN', '# camber = 2 deg', '# speed = 10 km/h';
    a bare number is SI).  A scalar measurement in the header ('# deflection = 24.1 mm') is one
    measurement of the file's operating point.  Other comment lines and columns are not read.
    A file of header lines only is one row."""
    out = []
    if len(paths) == 1 and isinstance(paths[0], (list, tuple)):
        paths = tuple(paths[0])
    if not paths:
        raise InputError("path", "give at least one file")
    for path in paths:
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as e:
            raise InputError("path", f"cannot read {str(path)!r}: {e.strerror or e}") from None
        header, body = {}, []
        lines = text.splitlines()
        first = None
        for k, line in enumerate(lines, 1):
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                m = _HEADER.match(s)
                if m:
                    col, unit = _canonical(m.group(1))
                    if col is not None:
                        header[col] = (m.group(2), unit, k)
                continue
            first = k
            break
        if first is not None:
            body = lines[first - 1:]
        src = path.name
        fixed = {}
        for col, (value, unit, k) in header.items():
            v = _header_value(src, k, col, value, unit, units)
            fixed[col] = v
        rows = []
        if body:
            reader = csv.reader(body)
            names = [c.strip() for c in next(reader)]
            canon = [_canonical(c) for c in names]
            for c, (col, _) in zip(names, canon):
                if col is not None and col in fixed:
                    raise InputError("data", f"{src}: {col!r} is given both in the header and as the column {c!r}")
            facs = [None if col is None else _factor(col, unit if unit is not None else (units or {}).get(col))
                    for col, unit in canon]
            for k, row in enumerate(reader, first + 1):
                if not row or all(not c.strip() for c in row) or row[0].lstrip().startswith("#"):
                    continue
                if len(row) != len(names):
                    raise InputError("data", f"{src}:{k}: {len(row)} fields, the header has {len(names)}")
                rec = {"source": f"{src}:{k}"}
                for (col, _), f, cell in zip(canon, facs, row):
                    if col is not None:
                        rec[col] = _number(col, f"{src}:{k}", cell, f)
                rows.append(rec)
        if not rows:
            rows = [{"source": f"{src}:1"}]
        # the header's scalar measurements: once, on the file's first row (one measurement of its point)
        for rec in rows:
            rec.update({c: v for c, v in fixed.items() if c not in SCALAR_COLUMNS})
        rows[0].update({c: v for c, v in fixed.items() if c in SCALAR_COLUMNS})
        out.extend(rows)
    return out


def _header_value(src, line, col, text, unit, units):
    """A header line's value in SI: 'value unit' (pint), or a bare number (SI, or the key's unit)."""
    try:
        v = float(text)
        return v * _factor(col, unit if unit is not None else (units or {}).get(col))
    except ValueError:
        pass
    from . import units as _u
    try:
        q = _u.registry().Quantity(text)
    except Exception as e:  # noqa: BLE001
        raise InputError("data", f"{src}:{line}: cannot read {col} = {text!r} ({type(e).__name__})") from None
    if not hasattr(q, "units"):
        return float(q) * _factor(col, unit)
    try:
        return float(_factor(col, q.units) * q.magnitude)
    except InputError as e:
        raise InputError("data", f"{src}:{line}: {col} = {text!r}: {str(e).split(': ', 1)[1]}") from None


# ------------------------------------------------------------------ the fit
@dataclass(frozen=True)
class IdentificationResult:
    """The fitted tire and what the data say about each free parameter.

    ``tire`` the fitted Tire (its provenance and notes say what it was fitted to); ``values``,
    ``initial``: the free parameters' fitted and starting values (SI); ``stderr`` their standard
    errors (Gauss-Newton, sigma^2 (J^T J)^-1 with sigma^2 = sum r^2 / dof, carried through the
    scaling; inf where the data do not determine the parameter), ``relative_stderr`` = stderr /
    |value|; ``covariance`` (SI, in the order of ``free``), ``correlation``; ``residual`` the
    weighted residual vector at the fit, ``cost`` = sum r^2 / 2, ``sigma2`` = 2 cost / dof,
    ``dof`` = m - n; ``rms`` the root-mean-square misfit of each measured column (SI);
    ``scales`` the weights' scales (SI); ``success``, ``status``, ``message`` (least_squares');
    ``iterations`` (Jacobian evaluations: the start and each accepted step), ``evaluations``
    (residual evaluations, rejected trials included), ``rank`` of the weighted Jacobian (weighted
    residuals by the scaled parameters: ``jacobian``, ``singular_values``), ``at_bounds``,
    ``warnings`` (the IdentificationWarning's reasons), ``notes`` (trial tires stepped back from),
    ``points`` the operating points (load, camber, speed), ``elapsed`` [s]."""

    tire: object
    free: tuple
    values: dict
    initial: dict
    stderr: dict
    relative_stderr: dict
    covariance: np.ndarray
    correlation: np.ndarray
    residual: np.ndarray
    cost: float
    sigma2: float
    dof: int
    rms: dict
    scales: dict
    counts: dict
    success: bool
    status: int
    message: str
    iterations: int
    evaluations: int
    rank: int
    singular_values: np.ndarray
    jacobian: np.ndarray
    at_bounds: dict
    warnings: tuple
    notes: tuple
    points: tuple
    options: dict
    refused: int
    elapsed: float

    def summary(self) -> str:
        """One line for a tire's provenance: what the fit used and what it gave."""
        meas = ", ".join(f"{c} {n}" for c, n in self.counts.items())
        pts = len(self.points)
        vals = ", ".join(f"{k} = {self.values[k]:.6g} +- {self.stderr[k]:.3g}" for k in self.free)
        state = "converged" if self.success else "NOT converged"
        return (f"tc.identify of {', '.join(self.free)} to {sum(self.counts.values())} measurements ({meas}) at "
                f"{pts} operating point{'s' if pts != 1 else ''} ({_options_text(self.options)}): {vals} "
                f"(1 standard error; rms misfit " + ", ".join(f"{c} {_si(c, v)}" for c, v in self.rms.items())
                + f"; {state})")

    def __str__(self) -> str:
        w = max(len(k) for k in self.free)
        lines = [f"tc.identify: {'converged' if self.success else 'NOT converged'} ({self.message.rstrip('.')}); "
                 f"{self.iterations} Jacobians, {self.evaluations} evaluations, {self.elapsed:.1f} s",
                 f"  {sum(self.counts.values())} measurements at {len(self.points)} operating points ("
                 + ", ".join(f"{c} {n}" for c, n in self.counts.items()) + f"), {len(self.free)} free, dof {self.dof}",
                 f"  cost {self.cost:.6g}, sigma^2 = 2 cost / dof = {self.sigma2:.4g} (weighted; scales "
                 + ", ".join(f"{c} {_si(c, s)}" for c, s in self.scales.items()) + ")",
                 "  rms misfit: " + ", ".join(f"{c} {_si(c, v)}" for c, v in self.rms.items())]
        lines.append(f"  {'parameter':<{w}}  {'start':>12}  {'fitted':>12}  {'std error':>10}  {'rel':>8}  unit")
        from .tire import SPEC
        for k in self.free:
            rel = self.relative_stderr[k]
            flag = f"  (at its {self.at_bounds[k][0]} bound)" if k in self.at_bounds else ""
            lines.append(f"  {k:<{w}}  {self.initial[k]:>12.6g}  {self.values[k]:>12.6g}  {self.stderr[k]:>10.3g}  "
                         f"{100 * rel:>7.3g}%  {SPEC[k][1]}{flag}")
        if len(self.free) > 1:
            lines.append("  correlation:")
            for i, k in enumerate(self.free):
                lines.append(f"    {k:<{w}} " + " ".join(f"{v:>7.3f}" for v in self.correlation[i]))
        lines += [f"  warning: {t}" for t in self.warnings] + [f"  note: {t}" for t in self.notes]
        return "\n".join(lines)

    def __repr__(self) -> str:
        vals = ", ".join(f"{k}={self.values[k]:.6g}+-{self.stderr[k]:.2g}" for k in self.free)
        return f"<IdentificationResult {'converged' if self.success else 'NOT converged'}: {vals}; cost={self.cost:.4g}>"


def _si(col, v) -> str:
    return f"{v:.4g} {UNITS.get(col, '')}".strip()


def _options_text(options) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in options.items())


def _check_free(free) -> tuple:
    return inputs.check_names("free", free, layout.TIRE_NAMES, "tire parameter", split=True,
                              hint=lambda k: " (an operating point is the data's, not a parameter)" if k in OP_COLUMNS else "")


def _check_bounds(free, bounds) -> dict:
    """Each free parameter's (lo, hi): its physical range, or the given one inside it."""
    out = {k: tuple(map(float, layout.TIRE_RANGE[k])) for k in free}
    if bounds is None:
        return out
    if isinstance(bounds, dict):
        given = dict(bounds)
        for k in given:
            if k not in free:
                raise InputError("bounds", f"{k!r} is not a free parameter ({', '.join(free)})")
    else:
        try:
            pairs = list(bounds)
        except TypeError:
            raise InputError("bounds", f"must be a dict {{parameter: (lo, hi)}} or (lo, hi) pairs, got {bounds!r}") from None
        if len(pairs) != len(free):
            raise InputError("bounds", f"gives {len(pairs)} pairs for {len(free)} free parameters")
        given = dict(zip(free, pairs))
    for k, b in given.items():
        try:
            lo, hi = (float(v) for v in b)
        except (TypeError, ValueError):
            raise InputError("bounds", f"{k}: must be a pair (lo, hi) of numbers, got {b!r}") from None
        rlo, rhi = out[k]
        if not (rlo <= lo < hi <= rhi):
            raise InputError("bounds", f"{k}: ({lo:g}, {hi:g}) must be an interval inside its physical range "
                             f"[{rlo:g}, {rhi:g}] (tirecasadi.layout.TIRE_RANGE)")
        out[k] = (lo, hi)
    return out


def identify(tire, data, free, bounds=None, *, sigma=None, units=None, cell=None, max_evaluations=None, ftol=1e-8,
             xtol=1e-8, gtol=1e-8, **options) -> IdentificationResult:
    """Fit the tire parameters named in ``free`` to measurements ``data`` by weighted least squares
    with the exact Jacobian of tc.sensitivities (SciPy least_squares, trust-region reflective).

    data: a table (a pandas DataFrame, a list of records (dicts), a dict of columns, or
    tc.read_measurements(files)) with the columns load [N], camber [rad] (or inclination = -camber),
    speed [m/s] and any of: x, y [m] (the paper's frame; or X, Y in ISO 8855 axes) with pressure [Pa]
    (the rows of a footprint map: one row per sensor point), deflection [m] (delta (28)),
    contact_length [m] (2c), camber_thrust [N] (Q_x (35)).  SI units, or a column name that carries
    its unit ('x [mm]', 'pressure_Pa') or ``units={'x': 'mm', 'pressure': 'kPa'}``.  Rows with the same
    (load, camber, speed) are one operating point (one solve).  A scalar column has one value per
    point (given on one row, or the same on several).
    free: tire parameter names (layout.TIRE_NAMES; a string 'K_m,D_xx' too).
    bounds: None (each parameter's physical range, layout.TIRE_RANGE) or {name: (lo, hi)} inside it.
    sigma: {column: standard deviation} (SI) of the measurements; a column not given is scaled by the
    root mean square of its measured values.  max_evaluations, ftol, xtol, gtol: least_squares'.
    cell: a sensor cell (dx, dy) [m] for the map rows without cell_x, cell_y columns: the model's value
    of such a row is the mean of the map over the cell (a sensor mat's sensel), else the value at its
    point.  The paper scheme's map jumps to 0 at the patch's leading and trailing ends: free
    parameters that move them (the ring's, e.g. K_r0, D_x, K_t) need the cells (identify warns).
    options: those of tc.solve / tc.sensitivities: by default the model tc.solve runs by default (the
    converged weak-form belt, tensionless, the junction ends: its derivatives from the belt's tangent,
    tirecasadi/belt_sensitivity.py), basis="paper" the paper's scheme.  Both maps jump at the patch's
    ends somewhere (the paper scheme's clamped ends everywhere, the junction's at the leaning corner's
    front end in camber): sensor cells fit those means.  A free ring parameter (condensed.
    RING_PARAMETERS) builds a ring table for each trial tire (~1-3 s); the contact belt's and the
    tread's share the start's.

    Raises InputError naming a bad argument: an unknown parameter in free, a missing column of the
    data, a row outside the model's envelope at the starting tire (its index or source).  Warns
    (IdentificationWarning) when the data cannot identify a parameter (the weighted Jacobian rank
    deficient, or a correlation above CORRELATION_MAX), when the fit did not converge, or when a
    parameter ended at a bound.  docs/identify.md."""
    from scipy.optimize import least_squares

    from .solve import solve
    from .sensitivity import sensitivities
    from .tire import load_tire
    t_start = time.perf_counter()
    tire = load_tire() if tire is None else tire
    inputs.check_tire(tire)
    free = _check_free(free)
    bnd = _check_bounds(free, bounds)
    for k in ("load", "camber", "speed", "inclination", "wrt"):
        if k in options:
            raise InputError(k, "is the data's (its columns) or identify's own, not an option of the solve")
    options = dict(options)          # tc.solve's defaults: the converged belt (basis="paper": the paper's scheme)
    points = _table(data, units, _check_cell(cell))
    counts = {"pressure": sum(p.pressure.size for p in points)}
    for c in SCALAR_COLUMNS:
        counts[c] = sum(c in p.scalars for p in points)
    counts = {c: n for c, n in counts.items() if n}
    scales = _scales(points, counts, sigma)
    for c in counts:
        if not scales[c] > 0:
            raise InputError("data", f"column {c!r}: every measured value is 0; give sigma={{{c!r}: ...}}")
    m, n = sum(counts.values()), len(free)
    for k in (("ftol", ftol), ("xtol", xtol), ("gtol", gtol)):
        inputs.check_real(*k)
    if max_evaluations is not None and (isinstance(max_evaluations, bool) or not isinstance(max_evaluations, int)
                                        or max_evaluations < 1):
        raise InputError("max_evaluations", f"must be a positive integer, got {max_evaluations!r}")

    # the scaled parameters: log p (a positive range), else p / s
    p0 = np.array([float(getattr(tire, k)) for k in free])
    logs = np.array([bnd[k][0] > 0 for k in free])
    s = np.array([1.0 if lg else (abs(v) if v != 0 else bnd[k][1]) for k, v, lg in zip(free, p0, logs)])

    def to_x(p):
        return np.where(logs, np.log(np.where(logs, p, 1.0)), p / s)

    def to_p(x):
        return np.where(logs, np.exp(np.where(logs, x, 0.0)), x * s)

    lo = to_x(np.array([bnd[k][0] for k in free]))
    hi = to_x(np.array([bnd[k][1] for k in free]))
    width = hi - lo
    x0 = np.clip(to_x(p0), lo + 1e-9 * width, hi - 1e-9 * width)

    # the starting tire at every operating point: a row outside the envelope is the data's error
    start = to_trial(tire, free, to_p(x0))
    for pt in points:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", PressureMapWarning)
                solve(start, pt.load, pt.camber, pt.speed, **options)
        except InputError as e:
            if e.argument in ("load", "camber", "speed", "inclination"):
                raise _row_error(pt, e) from None
            raise
        except SolveError as e:
            raise _row_error(pt, e) from None

    cache: dict = {}
    refused: list = []
    notes: list = []

    def trial(x):
        key = x.tobytes()
        if key not in cache:
            try:
                t = to_trial(tire, free, to_p(x))
                sols = []
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", PressureMapWarning)
                    for pt in points:
                        sols.append(solve(t, pt.load, pt.camber, pt.speed, **options))
                cache.clear()
                cache[key] = (t, sols, None)
            except _SOLVE_FAILS as e:
                if len(refused) < 100:
                    refused.append(str(e))
                cache[key] = (None, None, e)
        return cache[key]

    r_start = []

    def fun(x):
        t, sols, err = trial(x)
        if err is not None:
            base = 1.0 + (np.sqrt(np.mean(r_start[0] ** 2)) if r_start else 0.0)
            return np.full(m, PENALTY * base)
        r = _residual(points, sols, scales, counts)
        if not r_start:
            r_start.append(r)
        return r

    last_jac: dict = {}
    last_S: list = []

    def jac(x, *_):
        key = x.tobytes()
        if key in last_jac:
            return last_jac[key]
        t, sols, err = trial(x)
        if err is not None:           # (least_squares asks for J only where the residual was finite)
            raise err
        try:
            J, last_S[:] = _jacobian(t, points, sols, scales, counts, free, options, sensitivities)
            J = J * np.where(logs, to_p(x), s)
        except SolveError as e:       # the exact derivatives failed here (e.g. the peak's search): differences
            notes.append(f"the exact Jacobian failed at {dict(zip(free, to_p(x)))} ({e}); central differences used")
            J = _difference_jacobian(fun, x, lo, hi)
        last_jac.clear()
        last_jac[key] = J
        return J

    out = least_squares(fun, x0, jac=jac, bounds=(lo, hi), method="trf", x_scale=1.0, ftol=ftol, xtol=xtol,
                        gtol=gtol, max_nfev=max_evaluations)
    x = out.x
    t, sols, err = trial(x)
    if err is not None:                 # (cannot happen: the accepted iterate was solved)
        raise err
    r = _residual(points, sols, scales, counts)
    J = jac(x)
    cost = 0.5 * float(r @ r)
    dof = m - n
    sigma2 = 2 * cost / dof if dof > 0 else math.nan
    U, S, Vt = np.linalg.svd(J, full_matrices=False)
    tol = RANK_RTOL * (S[0] if S.size and S[0] > 0 else 1.0)
    rank = int(np.sum(S > tol))
    Sinv = np.where(S > tol, 1.0 / np.where(S > tol, S, 1.0), 0.0)
    cov_x = (Vt.T * Sinv ** 2) @ Vt * sigma2            # the pseudo-inverse's: exact when J has full rank
    null = Vt[rank:]                                     # the directions the data do not see
    unseen = np.any(np.abs(null) > 1e-6, axis=0) if null.size else np.zeros(n, bool)
    d = np.where(logs, to_p(x), s)
    cov = cov_x * np.outer(d, d)
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    se = np.where(unseen, np.inf, se)
    if dof <= 0:
        se = np.full(n, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(np.sqrt(np.diag(cov)), np.sqrt(np.diag(cov)))
    corr[unseen, :] = np.nan
    corr[:, unseen] = np.nan
    np.fill_diagonal(corr, 1.0)
    pf = to_p(x)
    values = dict(zip(free, map(float, pf)))
    at_bounds = {}
    for i, k in enumerate(free):
        for side, b in (("lower", lo[i]), ("upper", hi[i])):
            if abs(x[i] - b) <= BOUND_TOL * max(1.0, abs(b)):
                at_bounds[k] = (side, float(bnd[k][0 if side == "lower" else 1]))
    # what the data cannot tell apart
    reasons = []
    if rank < n:
        combo = []
        for v in null:
            # the largest three, equal sizes in the parameters' order; the sign: the first one positive
            big = sorted(range(len(v)), key=lambda j: (-round(abs(v[j]), 3), j))[:3]
            v = v * (1.0 if v[big[0]] >= 0 else -1.0)
            combo.append(" ".join(f"{v[j]:+.3g} {'log ' if logs[j] else ''}{free[j]}" for j in big if abs(v[j]) > 1e-3))
        names = [free[j] for j in np.flatnonzero(unseen)]
        reasons.append(f"the data cannot identify {', '.join(names)}: the weighted Jacobian has rank {rank} of {n} "
                       f"(no change of the data along {'; '.join(combo)}); fix one of them or add measurements that "
                       "tell them apart")
    if n > 1 and dof > 0:
        for i in range(n):
            for j in range(i + 1, n):
                c = corr[i, j]
                if np.isfinite(c) and abs(c) > CORRELATION_MAX:
                    reasons.append(f"{free[i]} and {free[j]} are correlated by {c:+.4f} (|r| > {CORRELATION_MAX:g}): the "
                                   "data identify only a combination of them; their standard errors are large "
                                   f"({free[i]} {100 * se[i] / abs(pf[i]):.3g} %, {free[j]} {100 * se[j] / abs(pf[j]):.3g} %)")
    if dof <= 0:
        reasons.append(f"{m} measurements for {n} free parameters leave no degree of freedom: no standard errors")
    if not out.success:
        reasons.append(f"the least-squares fit did not converge: {out.message}")
    jump = _jump_note(points, sols, last_S, free)
    if jump:
        reasons.append(jump)
    for k, (side, b) in at_bounds.items():
        reasons.append(f"{k} ended at the {side} bound {b:g} of its range: its standard error assumes an interior "
                       "optimum")
    if refused:
        notes.append(f"{len(refused)} trial tire(s) could not be solved and were stepped back from (the first: "
                     f"{refused[0][:200]})")
    fit_rms = _rms(points, sols, counts)
    res = IdentificationResult(
        tire=t, free=free, values=values, initial=dict(zip(free, map(float, p0))),
        stderr=dict(zip(free, map(float, se))), relative_stderr={k: float(e / abs(v)) if v else math.inf
                                                                 for k, e, v in zip(free, se, pf)},
        covariance=cov, correlation=corr, residual=r, cost=cost, sigma2=sigma2, dof=dof, rms=fit_rms,
        scales={c: scales[c] for c in counts}, counts=counts, success=bool(out.success), status=int(out.status),
        message=str(out.message), iterations=int(out.njev or 0), evaluations=int(out.nfev),
        rank=rank, singular_values=S, jacobian=J, at_bounds=at_bounds, warnings=tuple(reasons), notes=tuple(notes),
        points=tuple((p.load, p.camber, p.speed) for p in points), options=dict(options), refused=len(refused),
        elapsed=time.perf_counter() - t_start)
    notes_t = dict(t.notes)
    summary = res.summary()
    for k in free:
        notes_t[k] = summary
    prov = "\n".join(v for v in (tire.provenance, summary) if v)
    res = dataclasses.replace(res, tire=t.replace(notes=notes_t, provenance=prov),
                              elapsed=time.perf_counter() - t_start)
    if reasons:
        warnings.warn("tc.identify: " + "; ".join(reasons), IdentificationWarning, stacklevel=2)
    return res


def _check_cell(cell):
    """A sensor cell (dx, dy) [m] (numbers in SI or pint lengths), or None."""
    if cell is None:
        return None
    try:
        vals = list(cell)
    except TypeError:
        raise InputError("cell", f"must be a pair (dx, dy) of lengths, got {cell!r}") from None
    if len(vals) != 2:
        raise InputError("cell", f"must be a pair (dx, dy) of lengths, got {cell!r}")
    out = []
    for v in vals:
        if hasattr(v, "m_as"):
            v = _factor("cell_x", v.units) * v.magnitude
        inputs.check_real("cell", v)
        if not v > 0:
            raise InputError("cell", f"must be > 0, got {cell!r}")
        out.append(float(v))
    return tuple(out)


def to_trial(tire, free, p):
    """The tire with the free parameters at p (Tire.replace: validated, the derived ones follow)."""
    return tire.replace(**{k: float(v) for k, v in zip(free, p)})


def _row_error(pt, e) -> InputError:
    rows = pt.rows[0] if len(pt.rows) == 1 else f"{pt.rows[0]} (and {len(pt.rows) - 1} more rows of its point)"
    msg = str(e)
    err = InputError("data", f"row {rows}: W = {pt.load:.6g} N, camber = {math.degrees(pt.camber):.4g} deg, "
                     f"V = {pt.speed:.6g} m/s is outside the model's envelope for this tire: {msg}")
    err.row = pt.rows[0]
    return err


def _scales(points, counts, sigma) -> dict:
    sigma = dict(sigma or {})
    for c in sigma:
        if c not in MEASURED:
            raise InputError("sigma", f"{c!r} is not a measured column ({', '.join(MEASURED)})")
        if c not in counts:
            raise InputError("sigma", f"{c!r} is not measured in the data")
    out = {}
    for c in counts:
        if c in sigma:
            v = sigma[c]
            if hasattr(v, "m_as"):
                v = _factor(c, v.units) * v.magnitude
            inputs.check_real(f"sigma[{c!r}]", v)
            if not v > 0:
                raise InputError("sigma", f"{c}: must be > 0, got {v!r}")
            out[c] = float(v)
        elif c == "pressure":
            vals = np.concatenate([p.pressure for p in points])
            out[c] = float(np.sqrt(np.mean(vals ** 2)))
        else:
            vals = np.array([p.scalars[c][0] for p in points if c in p.scalars])
            out[c] = float(np.sqrt(np.mean(vals ** 2)))
    return out


def _model_scalar(sol, c) -> float:
    if c == "contact_length":
        return float(sol.iso.contact_length)
    return float(getattr(sol, c))


def _residual(points, sols, scales, counts) -> np.ndarray:
    parts = []
    for pt, sol in zip(points, sols):
        if pt.pressure.size:
            parts.append((map_values(sol, pt.x, pt.y, pt.cell) - pt.pressure) / scales["pressure"])
        for c in SCALAR_COLUMNS:
            if c in pt.scalars:
                parts.append(np.array([(_model_scalar(sol, c) - pt.scalars[c][0]) / scales[c]]))
    return np.concatenate(parts)


def _rms(points, sols, counts) -> dict:
    sq = {c: [] for c in counts}
    for pt, sol in zip(points, sols):
        if pt.pressure.size:
            sq["pressure"].append((map_values(sol, pt.x, pt.y, pt.cell) - pt.pressure) ** 2)
        for c in SCALAR_COLUMNS:
            if c in pt.scalars:
                sq[c].append(np.array([(_model_scalar(sol, c) - pt.scalars[c][0]) ** 2]))
    return {c: float(np.sqrt(np.mean(np.concatenate(v)))) for c, v in sq.items()}


def _jacobian(tire, points, sols, scales, counts, free, options, sensitivities) -> np.ndarray:
    """d(weighted residual)/d(free parameters) (SI): S.pressure for the map rows, S[output, p] the scalars."""
    rows, out = [], []
    for pt, sol in zip(points, sols):
        S = sensitivities(tire, pt.load, pt.camber, pt.speed, wrt=list(free), peak=False, **options)   # (no peak column)
        if pt.pressure.size:
            rows.append(map_jacobian(S, pt.x, pt.y, pt.cell, free) / scales["pressure"])
        for c in SCALAR_COLUMNS:
            if c in pt.scalars:
                rows.append(np.array([[S[_SENSITIVITY_OUTPUT[c], k] for k in free]]) / scales[c])
        out.append(S)
    return np.vstack(rows), out


def _jump_note(points, sols, Ss, free) -> str:
    """Why map rows at points mislead a fit (empty if they do not): where the map jumps at the patch's
    ends (more than 1 % of the peak there: the paper scheme's clamped ends, the junction's leaning corner in
    camber) and a free parameter
    moves the ends, a row's value jumps as an end crosses its point, which the derivatives at fixed
    points do not see (the fit locks onto sensor rows; its standard errors are too small)."""
    if not Ss:
        return ""
    moving = set()
    for pt, sol, S in zip(points, sols, Ss):
        if not (pt.pressure.size and np.isnan(pt.cell[:, 0]).any()):
            continue
        xs = np.linspace(-0.45, 0.45, 7) * sol.patch.width
        yb = sol.patch.ybar(xs) * (1 - _EDGE_INSIDE)
        edge = np.max(np.concatenate([sol.pressure(xs, yb), sol.pressure(xs, -yb)]))
        if not edge > 0.01 * sol.peak_pressure:
            continue
        moving |= {k for k in free if S["ybar1", k] != 0 or S["ybar2", k] != 0}
    if not moving:
        return ""
    names = [k for k in free if k in moving]
    return (f"{', '.join(names)} move{'s' if len(names) == 1 else ''} the patch's ends, where the map jumps to 0 "
            "(more than 1 % of its peak at the end: the paper scheme's clamped ends, the junction's leaning corner in "
            "camber), and map rows without a sensor cell take the map at their point: "
            "the fit locks onto the sensor rows the ends fall between and its standard errors are too small; "
            "give the sensor cell (identify(cell=(dx, dy)) or the columns cell_x, cell_y) to fit the cells' means")


def _difference_jacobian(fun, x, lo, hi, h=1e-6) -> np.ndarray:
    cols = []
    for k in range(x.size):
        e = np.zeros_like(x)
        step = h * max(1.0, abs(x[k]))
        a, b = max(lo[k], x[k] - step), min(hi[k], x[k] + step)
        e[k] = 1.0
        cols.append((fun(x + (b - x[k]) * e) - fun(x + (a - x[k]) * e)) / (b - a))
    return np.column_stack(cols)


# ------------------------------------------------------------------ the model's map at the data's rows
def _cells(patch, x, y, cell):
    """Gauss-Legendre rules of the cells' means over the part of each cell [x -+ dx/2] x [y -+ dy/2]
    inside the patch |x| <= b/2, |y| <= ybar(x) (the map is 0 outside): the nodes (X, Y) (cells x
    CELL_GAUSS x CELL_GAUSS), their weights (/ dx dy), and per x node its weight, ybar and whether the
    y range ends at +ybar (top) or at -ybar (bottom) inside the cell (where the patch's end crosses it)."""
    g, w = np.polynomial.legendre.leggauss(CELL_GAUSS)
    dx, dy = cell[:, 0:1], cell[:, 1:2]
    half_b = patch.width / 2
    x0, x1 = np.maximum(x[:, None] - dx / 2, -half_b), np.minimum(x[:, None] + dx / 2, half_b)
    xh = np.maximum(x1 - x0, 0.0) / 2
    X = (x0 + x1) / 2 + xh * g[None, :]                      # (cells, G)
    wx = xh * w[None, :] / (dx * dy)                         # the x rule's weights over the cell's area
    yb = np.maximum(patch.ybar(X), 0.0)
    ylo, yhi = y[:, None] - dy / 2, y[:, None] + dy / 2
    lo, hi = np.maximum(ylo, -yb), np.minimum(yhi, yb)
    yh = np.maximum(hi - lo, 0.0) / 2
    Y = (lo + hi)[:, :, None] / 2 + yh[:, :, None] * g[None, None, :]      # (cells, G, G)
    W = (wx * yh)[:, :, None] * w[None, None, :]
    live = (yh > 0) & (xh > 0)
    top, bottom = live & (yb < yhi), live & (-yb > ylo)
    return np.broadcast_to(X[:, :, None], Y.shape), Y, W, X, wx, yb, top, bottom


def map_values(sol, x, y, cell=None) -> np.ndarray:
    """The model's map at the data's rows: the reported pressure at (x, y) [Pa], or where a row has a
    cell (dx, dy) (not NaN) the mean of the reported pressure over that sensor cell (Gauss-Legendre,
    CELL_GAUSS x CELL_GAUSS over its part inside the patch: the paper scheme's map jumps to 0 at the
    patch's ends, a cell's mean moves continuously with them)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    out = np.asarray(sol.pressure(x, y), float).copy()
    has = np.zeros(x.shape, bool) if cell is None else ~np.isnan(cell[:, 0])
    if has.any():
        X, Y, W, *_ = _cells(sol.patch, x[has], y[has], cell[has])
        out[has] = np.sum(W * sol.pressure(X, Y), axis=(1, 2))
    return out


def map_jacobian(S, x, y, cell, free) -> np.ndarray:
    """d(map_values)/d(free parameters) (rows x free): S.pressure at the points; for a cell's mean the
    rule's interior term and Leibniz's boundary term where the patch's end crosses the cell,
    q(x, +-ybar(x)) d ybar(x)/dp with ybar(x) = (ybar1 + ybar2)/2 + (ybar2 - ybar1) x / b from the
    sensitivities of ybar1, ybar2 (the sides x = +-b/2 taken fixed: b's own motion of them is not in it);
    the weak-form belt's junction map has the rectangle |y| <= a theta0: d(a theta0)/dp."""
    sol = S.solution
    x, y = np.asarray(x, float), np.asarray(y, float)
    J = np.zeros((x.size, len(free)))
    has = np.zeros(x.shape, bool) if cell is None else ~np.isnan(cell[:, 0])
    pts = ~has
    if pts.any():
        J[pts] = S.pressure(x[pts], y[pts])[:, [S.parameters.index(k) for k in free]]   # every column at once
    if has.any():
        patch = sol.patch
        X, Y, W, Xn, wx, yb, top, bottom = _cells(patch, x[has], y[has], cell[has])
        inner = yb * (1 - _EDGE_INSIDE)        # the end's value from inside (on it the patch test may round out)
        q_top = np.where(top, sol.pressure(Xn, inner), 0.0)
        q_bot = np.where(bottom, sol.pressure(Xn, -inner), 0.0)
        rectangle = sol.belt is not None and sol.ends == "junction"
        for j, k in enumerate(free):
            interior = np.sum(W * S.pressure(X, Y, k), axis=(1, 2))
            if rectangle:    # the junction's map: the rectangle |y| <= a theta0 between the end sections
                dyb = sol.tire.a * S["theta0", k] + (sol.theta0 if k == "a" else 0.0) + 0.0 * Xn
            else:
                d1, d2 = S["ybar1", k], S["ybar2", k]
                dyb = 0.5 * (d1 + d2) + (d2 - d1) / patch.width * Xn
                if k == "b":
                    dyb = dyb - (patch.ybar2 - patch.ybar1) / patch.width ** 2 * Xn
            J[has, j] = interior + np.sum(wx * dyb * (q_top + q_bot), axis=1)
    return J
