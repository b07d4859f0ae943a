"""Checks of the API's arguments: each raises InputError naming the argument."""
from __future__ import annotations

import math

import numpy as np

from . import layout
from .errors import InputError, SpeedError
from .tire import Tire, check_physical, speed_limit
from .units import ANGLE_UNITS

FORMULATIONS = layout.FORMULATIONS
BACKENDS = ("compiled", "casadi", "reference")
RINGS = ("table", "full")
DEFAULT_NODES = 320   # the full ring's default resolution (docs/model.md, "Accuracy of the ring")
MAX_NODES = 1280      # beyond it the 7-point stencil (9) is at its long-double round-off floor


SI_UNIT = {"load": "newton", "camber": "radian", "inclination": "radian", "speed": "meter / second",
           "theta0": "radian", "vertical_stiffness": "newton / meter", "contact_length": "meter",
           "deflection": "meter", "pressure": "pascal", "x": "meter", "y": "meter", "X": "meter", "Y": "meter",
           "camber_thrust": "newton", "cell": "meter"}


def si(name, value):
    """A plain number (SI) as is; a pint Quantity (of any registry) of the argument's dimension
    in SI (an angle must carry an angle unit: "2 percent" is no camber)."""
    if not (hasattr(value, "m_as") and hasattr(value, "units")):
        return value
    unit = SI_UNIT[name]
    if unit == "radian" and not (value.dimensionless and str(value.units) in ANGLE_UNITS):
        raise InputError(name, f"is not an angle (use rad or deg): a quantity in {value.units}")
    try:
        return value.m_as(unit)
    except Exception as e:  # noqa: BLE001 - pint's DimensionalityError of whichever registry
        raise InputError(name, f"must be a quantity of {unit}, got {value.units} ({type(e).__name__})") from None


def points(x, y, names=("x", "y")):
    """Points of the map: broadcast float arrays in metres (numbers in SI, or pint lengths)."""
    x, y = (si(n, v) for n, v in zip(names, (x, y)))
    return np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))


def check_names(argument, names, allowed, what, hint=None, split=False) -> tuple:
    """A name or a sequence of names (split: also "a,b"), at least one, each once, each in allowed
    (calibrate's and identify's free, sensitivities' wrt); else InputError naming the argument.
    hint(name): more words for a name that is not allowed."""
    if isinstance(names, str):
        names = [n.strip() for n in names.split(",")] if split else [names]
    try:
        out = tuple(names)
    except TypeError:
        raise InputError(argument, f"must be a name or a sequence of names of a {what}, got {names!r}") from None
    if not out or len(set(out)) != len(out):
        raise InputError(argument, f"must name at least one {what}, each once, got {list(out)!r}")
    for k in out:
        if not isinstance(k, str) or k not in allowed:
            raise InputError(argument, f"{k!r} is not a {what}{hint(k) if hint else ''} (one of {', '.join(allowed)})")
    return out


def check_real(name, val):
    """A finite real number, else InputError naming it."""
    if isinstance(val, bool) or not isinstance(val, (int, float, np.floating, np.integer)):
        raise InputError(name, f"must be a real number, got {val!r}")
    if not math.isfinite(val):
        raise InputError(name, f"must be finite, got {val!r}")


def check_tire(tire):
    if not isinstance(tire, Tire):
        raise InputError("tire", f"must be a tirecasadi.Tire (tc.load_tire()), got {type(tire).__name__}")
    if tire not in _PHYSICAL_OK:
        check_physical(tire)
        _PHYSICAL_OK.add(tire)


_PHYSICAL_OK: set = set()     # tires that passed check_physical (Tire is frozen and hashable)


def check_choice(name, value, choices):
    if not isinstance(value, str) or value not in choices:
        raise InputError(name, f"must be one of {choices}, got {value!r}")


def check_formulation(formulation):
    check_choice("formulation", formulation, FORMULATIONS)


def check_readings(formulation, given: dict) -> dict:
    """The readings of a solve (layout READING_CHOICES: (60)'s torque, the ring's third end
    condition, ...; docs/model.md, "Readings"): each given one (None: the formulation's own) must
    be one of its choices; a keyword that is no reading is refused by name."""
    # the cache holds exact types only (True == 1 and hashes alike, but True is refused)
    key = (formulation,) + tuple(sorted(given.items())) if type(formulation) is str and all(
        v is None or type(v) in (int, str) for v in given.values()) else None
    known = _READINGS_OK.get(key) if key is not None else None
    if known is not None:
        return dict(known)
    r = _check_readings(formulation, given)
    if key is not None:
        _READINGS_OK[key] = dict(r)
    return r


_READINGS_OK: dict = {}     # (formulation, given readings) -> readings, once checked


def _unknown_option(name) -> str:
    """The message for a keyword that is neither an option of the solves nor a reading: the
    closest names, the options (from the solves' own signatures) and the readings."""
    import difflib
    import importlib
    import inspect
    _solve = importlib.import_module(__package__ + ".solve")   # (at the error only: solve imports this module)
    options = sorted({k for f in (_solve.solve, _solve.solve_many) for k, p in inspect.signature(f).parameters.items()
                      if p.kind is p.KEYWORD_ONLY})
    close = difflib.get_close_matches(name, options + list(layout.CHOICES), n=2, cutoff=0.6)
    hint = f" (did you mean {' or '.join(map(repr, close))}?)" if close else ""
    return (f"is not an option{hint}; the options are {', '.join(options)}, and the readings "
            f"{', '.join(layout.CHOICES)}")


def _check_readings(formulation, given: dict) -> dict:
    check_formulation(formulation)
    for name, value in given.items():
        if name not in layout.CHOICES:
            raise InputError(name, _unknown_option(name))
        choices = layout.CHOICES[name]
        meaning = next(r[4] for r in layout.READING_CHOICES if r[0] == name)
        if value is not None and (type(value) is bool or value not in choices
                                  or type(value) is not type(choices[0]) and not isinstance(value, np.integer)):
            raise InputError(name, f"must be one of {list(choices)} ({meaning}), got {value!r}")
    return layout.readings(formulation, {k: (None if v is None else type(layout.CHOICES[k][0])(v))
                                         for k, v in given.items()})


def check_nodes(nodes):
    """The full ring's resolution (any count from 16 to MAX_NODES)."""
    n = DEFAULT_NODES if nodes is None else nodes
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 16 <= n <= MAX_NODES:
        raise InputError("nodes", f"must be an integer in [16, {MAX_NODES}], got {nodes!r}")
    return int(n)




def _real_array(name, val):
    """val as a float array: real numbers only (no strings, bools, complex, masked arrays)."""
    if isinstance(val, np.ma.MaskedArray):
        raise InputError(name, "must not be a masked array (fill or drop the masked entries first)")
    if isinstance(val, (str, bytes)):
        raise InputError(name, f"must be a real number or an array of real numbers, got {val!r}")
    try:
        arr = np.asarray(val)
    except Exception as e:   # ragged sequences and the like
        raise InputError(name, f"must be a real number or an array of real numbers: {e}") from None
    if arr.dtype == object:
        try:
            arr = arr.astype(float)
        except (TypeError, ValueError):
            raise InputError(name, f"must be a real number or an array of real numbers, got {val!r}") from None
    if arr.dtype.kind not in "iuf":
        raise InputError(name, f"must be a real number or an array of real numbers (got dtype {arr.dtype})")
    return arr.astype(float)


def _ranges(w_min, al_max, v_min, v_max, tire, formulation):
    """The rules of operating points, from their extremes (one place for tc.solve and
    tc.solve_many): load > 0, |camber| <= CAMBER_MAX, 0 <= speed <= V_max (unique solutions,
    docs/model.md).  Finiteness is the caller's (it knows where a NaN sits)."""
    if not w_min > 0:
        raise InputError("load", f"must be > 0 N, got {w_min!r}")
    if al_max > layout.CAMBER_MAX:
        raise InputError("camber", f"|camber| must be <= {layout.CAMBER_MAX:.6g} rad (6 deg), got {al_max!r}")
    if v_min < 0:
        raise InputError("speed", f"must be >= 0 m/s, got {v_min!r}")
    vmax, vc = speed_limit(tire, formulation)
    if v_max > vmax:
        raise SpeedError(float(v_max), vc, vmax)


_CAMBER_MAX = layout.CAMBER_MAX


def check_operating_points(load, camber, speed, tire, formulation):
    """The operating points of tc.solve_many: real arrays that broadcast, then _ranges.
    Returns the broadcast float arrays (W, camber, speed)."""
    W, al, V = (_real_array(n, v) for n, v in (("load", load), ("camber", camber), ("speed", speed)))
    try:
        W, al, V = np.broadcast_arrays(W, al, V)
    except ValueError as e:
        raise InputError("load", f"load, camber and speed do not broadcast together: {e}") from None
    for name, arr in (("load", W), ("camber", al), ("speed", V)):
        bad = ~np.isfinite(arr)
        if bad.any():
            raise InputError(name, f"must be finite, got {arr[bad].ravel()[0]!r} (index {int(np.argmax(bad.ravel()))})")
    if W.size:
        _ranges(float(np.min(W)), float(np.max(np.abs(al))), float(np.min(V)), float(np.max(V)), tire, formulation)
    return W, al, V


def check_camber_speed(camber, speed, tire, formulation):
    """Camber within +-CAMBER_MAX; 0 <= speed <= V_max (the rules of _ranges, at W = 1 N)."""
    check_real("camber", camber)
    check_real("speed", speed)
    _ranges(1.0, abs(float(camber)), float(speed), float(speed), tire, formulation)


def check_theta0(theta0):
    check_real("theta0", theta0)
    if not 0 < theta0 <= layout.THETA0_MAX:
        raise InputError("theta0", f"must be in (0, {layout.THETA0_MAX}] rad, got {theta0!r}")


def check_operating_point(load, camber, speed, tire, formulation, speed_max=None):
    """One operating point (tc.solve): real scalars, then the rules of _ranges (speed_max: the
    tire's speed_limit, when the caller has it)."""
    if type(load) is float and type(camber) is float and type(speed) is float:
        # plain floats inside the rules of _ranges (NaN fails every comparison): nothing to say
        if load > 0 and -_CAMBER_MAX <= camber <= _CAMBER_MAX and 0 <= speed <= \
                (speed_limit(tire, formulation)[0] if speed_max is None else speed_max) and load < math.inf:
            return
    for name, v in (("load", load), ("camber", camber), ("speed", speed)):
        check_real(name, v)
    _ranges(float(load), abs(float(camber)), float(speed), float(speed), tire, formulation)
