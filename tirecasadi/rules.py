"""The rules of a tire vector: checked in C (tc_check_tire, tirecasadi/csrc/tc_tire_rules.c, the
one copy that the Python API, the C API and the FMU share); this module keeps only each rule's
message text, keyed by the rule's name (derive/layout.py TIRE_RULES)."""
from __future__ import annotations

import math
from functools import lru_cache

from . import compiled, condensed, layout
from .errors import TireFileError

RULES = tuple(r[0] for r in layout.TIRE_RULES)
LEVELS = layout.TIRE_RULE_LEVELS
_TIRE = {t[0]: t for t in layout.TIRE}


def bound_text(name: str) -> str:
    """The mathematical bound of a parameter as text ("> 0", "in [0, 0.8)")."""
    _, _, _, lo, hi, lo_incl, hi_incl, _ = _TIRE[name]
    if math.isinf(hi):
        return f"{'>=' if lo_incl else '>'} {lo:g}"
    text = f"in {'[' if lo_incl else '('}{lo:g}, {hi:g}{']' if hi_incl else ')'}"
    for value, sym in ((math.pi, "pi"), (math.pi / 2, "pi/2")):
        if hi == value:
            text = text.replace(f"{hi:g}", sym)
    return text


def unit(name: str) -> str:
    return _TIRE[name][2]


def _message(rule: str, param: int, value: float, v: dict) -> TireFileError:
    """The TireFileError of a broken rule: the key it names and the text (v: the tire's values)."""
    name = layout.TIRE_NAMES[param] if param >= 0 else ""
    if rule == "bound":
        return TireFileError(name, f"must be {bound_text(name)} [{unit(name)}], got {v[name]!r}")
    if rule == "range":
        lo, hi = layout.TIRE_RANGE[name]
        u = "" if unit(name) == "1" else " " + unit(name)      # (a dimensionless one has no unit to print)
        return TireFileError(name, f"{v[name]!r}{u} is outside the physical range [{lo:g}, {hi:g}]"
                             f"{u} of the {_TIRE[name][7]} (tirecasadi.layout.TIRE_RANGE)")
    if rule == "r_C_below_r_D":
        return TireFileError("r_C", f"must be smaller than r_D = {v['r_D']} m, got {v['r_C']} m")
    if rule == "b_below_a":
        return TireFileError("b", f"belt width {v['b']} m must be smaller than the radius a = {v['a']} m")
    if rule == "cord_fraction":
        return TireFileError("n_c", f"n_c A_c = {value:.4g} m of steel per ply must be less than a ply's "
                             f"thickness h/2 = {v['h'] / 2:.4g} m (cord volume fraction < 1)")
    if rule == "tension":
        return TireFileError("phi_D", f"gives a non-positive circumferential tension N_y = {value:.4g} N/m "
                             "by eq (37); check phi_D, r_C, r_D, b")
    if rule == "r_D_inside_a":
        return TireFileError("r_D", f"the sidewall end D at r_D = {v['r_D']} m lies outside the belt radius "
                             f"a = {v['a']} m")
    if rule == "critical_speed":
        floor = layout.CONSTANTS["CRITICAL_SPEED_MIN"]
        return TireFileError("critical_speed", f"this tire's standing-wave onset V_c = {value:.4g} m/s is below "
                             f"{floor:g} m/s: its free belt (eq 1; D_x, K_r0, K_t, N_y, rho) leaves no useful "
                             "speed range")
    raise AssertionError(f"tc_check_tire returned rule {rule!r} without a message")   # pragma: no cover


@lru_cache(maxsize=1024)
def _check(vec: tuple, level: int) -> tuple:
    try:
        return compiled.check_tire(vec, level)
    except compiled.LibraryError:
        # without the library (backend="casadi"): the default tire, checked when its table was built
        if condensed.is_default(vec):
            return 0, -1, math.nan
        raise


def check(tire, level: str = "physical") -> None:
    """Raise the TireFileError of the first rule (tc_check_tire's order) that `tire` (a Tire or a
    dict of values) breaks, up to `level` ("value": every tire; "physical": a tire the model runs)."""
    v = tire if isinstance(tire, dict) else {k: getattr(tire, k) for k in layout.TIRE_NAMES}
    rule, param, value = _check(tuple(float(v[k]) for k in layout.TIRE_NAMES), LEVELS[level])
    if rule < 0:
        raise AssertionError(f"tc_check_tire refused its arguments (level {level!r})")   # pragma: no cover
    if rule:
        raise _message(RULES[rule], param, value, v)


def critical_speed(tire) -> float | None:
    """The consistent free belt's V_c [m/s] as the physical check found it (tc_check_tire returns it
    with every rule met: one critical-speed scan serves the rule and the speed limit), else None."""
    rule, _, value = _check(tuple(float(getattr(tire, k)) for k in layout.TIRE_NAMES), LEVELS["physical"])
    return value if rule == 0 and math.isfinite(value) else None
