"""Fitting a tire's free parameters to measurements (issue 11, item 4).

`tc.calibrate(tire, load=..., vertical_stiffness=..., contact_length=...)` fits the free
parameters (default: the tangential sidewall spring K_t and the belt's radial bending D_x,
with D_yy = D_x / b, the same belt per unit width) by least squares on the relative errors
of the given measurements at that load, camber 0, V = 0:
* vertical_stiffness: the secant W / delta (28) [N/m];
* contact_length: the patch length 2c (27) [m].
Every other parameter keeps its value.  Each evaluation solves with the full ring
Richardson-extrapolated as the table is built (a table per trial tire would be built and
cached otherwise), within the parameters' physical ranges (layout TIRE_RANGE).

The default tire was calibrated this way once, to 175 N/mm and 130 mm at 4 kN
(docs/model.md, "Calibration"; `make calibrate` reruns it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from . import inputs, layout
from .errors import InputError
from .tire import Tire, load_tire

DEFAULT_TARGETS = {"load": 4000.0, "vertical_stiffness": 175e3, "contact_length": 0.130}  # docs/sources.md
METRICS = ("vertical_stiffness", "contact_length")


@dataclass(frozen=True)
class CalibrationResult:
    """The fitted tire and how well it meets each measurement."""

    tire: Tire
    free: tuple            # the fitted parameters' names
    targets: dict          # metric -> measured value (SI)
    achieved: dict         # metric -> the fitted tire's value
    residuals: dict        # metric -> achieved / target - 1
    success: bool          # least squares converged and every residual below 1e-3

    def __str__(self):
        rows = [f"{k}: target {self.targets[k]:.6g}, achieved {self.achieved[k]:.6g} ({100 * self.residuals[k]:+.3f} %)"
                for k in self.targets]
        fit = ", ".join(f"{k} = {getattr(self.tire, k):.6g}" for k in self.free)
        return f"calibrated {fit}\n  " + "\n  ".join(rows)


def metrics(tire: Tire, load: float, ends: str | None = None) -> dict:
    """vertical_stiffness W/delta [N/m] and contact_length 2c [m] at the load, 0 deg, 0 km/h, with the
    contact belt's ends (None: the default, belt.DEFAULT_ENDS)."""
    from . import belt
    from .solve import solve
    if belt.check_ends(ends, True) == "junction":
        # the consistent junction: theta0 and delta follow from the belt's ends (the weak-form belt on
        # the trial tire's own table; at 0 deg the contact spans the rectangle |y| <= a theta0)
        s = solve(tire, load, 0.0, 0.0, ends="junction")
        return {"vertical_stiffness": load / s.deflection, "contact_length": 2 * tire.a * s.theta0}
    # clamped ends: theta0 (57) and the deflection (28) do not depend on the contact belt: the paper's
    # scheme, with the full ring (the reference of the table's accuracy)
    s = solve(tire, load, 0.0, 0.0, ring="full", nodes=layout.TABLE_NODES, extrapolate=True, basis="paper")
    return {"vertical_stiffness": load / s.deflection, "contact_length": 2 * s.patch.c}


def _with(base: Tire, free, p) -> Tire:
    ch = {k: math.exp(v) for k, v in zip(free, p)}
    return base.replace(**ch)                       # D_yy = D_x / b follows (layout DERIVED)


def calibrate(tire: Tire | None = None, *, load=4000.0, vertical_stiffness=None, contact_length=None,
              free=("K_t", "D_x"), ends: str | None = None) -> CalibrationResult:
    """Fit `free` so that the tire meets the given measurements at `load` (numbers in SI or pint
    quantities).  At least one measurement; as many free parameters as measurements is the
    well-posed case.  ends: the contact belt's ends the measurements are modelled with (tc.solve's
    ``ends``, default belt.DEFAULT_ENDS: "junction" solves the weak-form belt on each trial tire's own
    table, ~2 s a trial; "clamped" the paper's scheme with the full ring, theta0 from (57) alone)."""
    tire = load_tire() if tire is None else tire
    inputs.check_tire(tire)
    load = float(inputs.si("load", load))
    inputs.check_real("load", load)
    targets = {}
    for name, v in (("vertical_stiffness", vertical_stiffness), ("contact_length", contact_length)):
        if v is None:
            continue
        v = float(inputs.si(name, v))
        inputs.check_real(name, v)
        if not v > 0:
            raise InputError(name, f"must be > 0, got {v!r}")
        targets[name] = v
    if not targets:
        raise InputError("vertical_stiffness", "give at least one measurement (vertical_stiffness, contact_length)")
    from . import belt
    ends = belt.check_ends(ends, True)
    try:
        free = (free,) if isinstance(free, str) else tuple(free)     # one name, or a sequence of names
    except TypeError:
        raise InputError("free", f"must be a parameter name or a sequence of names, got {free!r}") from None
    if not free or len(set(free)) != len(free):
        raise InputError("free", f"must name at least one parameter, each once, got {free!r}")
    for k in free:
        if k not in layout.TIRE_RANGE or layout.TIRE_RANGE[k][0] <= 0:
            raise InputError("free", f"{k!r} is not a tire parameter with a positive physical range")
    lo = np.log([max(layout.TIRE_RANGE[k][0], 1e-300) for k in free])
    hi = np.log([layout.TIRE_RANGE[k][1] for k in free])

    def res(p):
        m = metrics(_with(tire, free, p), load, ends)
        return [m[k] / targets[k] - 1 for k in targets]

    p0 = np.clip(np.log([getattr(tire, k) for k in free]), lo + 1e-9, hi - 1e-9)
    out = least_squares(res, p0, x_scale=1.0, diff_step=1e-4, bounds=(lo, hi))
    fitted = _with(tire, free, out.x)
    m = metrics(fitted, load, ends)
    resid = {k: m[k] / targets[k] - 1 for k in targets}
    return CalibrationResult(tire=fitted, free=free, targets=targets, achieved={k: m[k] for k in targets},
                             residuals=resid, success=bool(out.success and max(map(abs, resid.values())) < 1e-3))


def main() -> int:
    """Recalibrate the default tire to the anchors (docs/sources.md)."""
    r = calibrate(load_tire(), load=DEFAULT_TARGETS["load"], vertical_stiffness=DEFAULT_TARGETS["vertical_stiffness"],
                  contact_length=DEFAULT_TARGETS["contact_length"])
    print(r)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
