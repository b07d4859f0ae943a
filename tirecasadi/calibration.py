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

A fit that does not meet every measurement to TOL (relative) raises CalibrationError, which names
the unmet measurements (achieved against target), the free parameters that ended at a bound of their
physical range and, for the contact length, the model's bound 2c <= W/(p b) when the target is beyond
it (docs/model.md, "Calibration"); with strict=False the result is returned with a
CalibrationWarning of the same text instead.

The default tire was calibrated this way once, to 175 N/mm and 130 mm at 4 kN
(docs/model.md, "Calibration"; `make calibrate` reruns it).
"""
from __future__ import annotations

import dataclasses
import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from . import inputs, layout
from .errors import CalibrationError, CalibrationWarning, InputError, SolveError
from .tire import SPEC, Tire, load_tire

DEFAULT_TARGETS = {"load": 4000.0, "vertical_stiffness": 175e3, "contact_length": 0.130}  # docs/sources.md
METRICS = ("vertical_stiffness", "contact_length")
TOL = 1e-3              # a measurement is met when |achieved / target - 1| < TOL
BOUND_TOL = 1e-4        # a free parameter is at a bound when within this relative distance of it
PENALTY = 1e3           # the residual of a trial tire that cannot be solved (far above any reachable one)
UNITS = {"vertical_stiffness": ("N/mm", 1e-3), "contact_length": ("mm", 1e3)}


@dataclass(frozen=True)
class CalibrationResult:
    """The fitted tire and how well it meets each measurement."""

    tire: Tire
    free: tuple            # the fitted parameters' names
    targets: dict          # metric -> measured value (SI)
    achieved: dict         # metric -> the fitted tire's value
    residuals: dict        # metric -> achieved / target - 1
    success: bool          # least squares converged and every residual below TOL
    load: float = math.nan                               # the measurements' load W [N]
    ends: str = ""                                       # the contact belt's ends the fit used
    at_bounds: dict = field(default_factory=dict)        # parameter -> (value, "lower"/"upper", bound)
    limits: tuple = ()                                   # the model's bounds that limit the fit (text)

    @property
    def unmet(self) -> dict:
        """metric -> (achieved, target) for every measurement not met to TOL."""
        return {k: (self.achieved[k], self.targets[k]) for k in self.targets if not abs(self.residuals[k]) < TOL}

    def _row(self, k) -> str:
        unit, f = UNITS.get(k, ("", 1.0))
        return (f"{k}: target {self.targets[k] * f:.6g} {unit}, achieved {self.achieved[k] * f:.6g} {unit} "
                f"({100 * self.residuals[k]:+.3f} %)").replace("  ", " ")

    @property
    def message(self) -> str:
        """Why the fit failed (empty when it succeeded): the unmet measurements, the parameters at
        their bounds, the model's bound that limits it."""
        if self.success:
            return ""
        where = f"W = {self.load:.6g} N, camber 0, V = 0, ends={self.ends!r}"
        lines = [f"calibration of {', '.join(self.free)} did not meet its targets ({where}):"]
        unmet = self.unmet
        lines += [f"  {'unmet' if k in unmet else 'met'} {self._row(k)}" for k in self.targets]
        if not unmet:
            lines.append("  the least-squares fit did not converge (every residual is below tolerance, but "
                         "the optimiser stopped without convergence)")
        if self.at_bounds:
            lines.append("  at the bound of its physical range (tirecasadi.layout.TIRE_RANGE): " + "; ".join(
                f"{k} = {v:.6g} {SPEC[k][1]} ({side} bound {b:g})".replace("  ", " ")
                for k, (v, side, b) in self.at_bounds.items()))
        else:
            lines.append("  no free parameter is at a bound of its physical range: the targets are not met "
                         "together by these parameters (free others with free=...)")
        lines += [f"  model bound: {t}" for t in self.limits]
        return "\n".join(lines)

    def __str__(self):
        rows = [self._row(k) for k in self.targets]
        fit = ", ".join(f"{k} = {getattr(self.tire, k):.6g}" for k in self.free)
        if not self.success:
            return f"calibration FAILED ({fit})\n{self.message}"
        return f"calibrated {fit}\n  " + "\n  ".join(rows)

    def summary(self) -> str:
        """One line for a tire's provenance: the fit's targets and achieved values."""
        rows = ", ".join(self._row(k) for k in self.targets)
        state = "met" if self.success else "NOT met"
        return (f"tc.calibrate of {', '.join(self.free)} at W = {self.load:.6g} N, camber 0, V = 0, ends={self.ends!r}: "
                f"{rows} (targets {state} to {TOL:g})")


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


def _contact_length_bound(tire: Tire, load: float, target: float, achieved: float) -> str:
    """The model's bound on the patch length (57): the inflation pressure over the patch,
    p b 2c, is one of the upward forces that carry W with the sidewall springs S1, S2 >= 0 and the
    free belt's shear 2F, so 2c <= W / (p b) as long as those are not negative.  (With the
    junction ends (57) gains the tension term -2 N_y b s, which can be negative: the bound then
    holds to a fraction of a percent, docs/model.md, "Calibration".)"""
    lmax = load / (tire.p * tire.b)
    share = tire.p * tire.b * achieved / load
    if not target < lmax:
        return (f"the contact length cannot exceed W/(p b) = {1e3 * lmax:.4g} mm (the inflation pressure "
                f"p = {tire.p:.6g} Pa over the patch of width b = {tire.b:.6g} m carries at most the load, "
                f"eq. (57)); the target {1e3 * target:.4g} mm is beyond it: no parameter values meet it")
    return (f"the contact length is bounded by W/(p b) = {1e3 * lmax:.4g} mm (eq. (57): p b 2c carries "
            f"{100 * share:.3g} % of W at the fit, the rest the sidewalls and the belt); the target is "
            f"{100 * target / lmax:.3g} % of that bound")


def _with(base: Tire, free, p) -> Tire:
    ch = {k: math.exp(v) for k, v in zip(free, p)}
    return base.replace(**ch)                       # D_yy = D_x / b follows (layout DERIVED)


def calibrate(tire: Tire | None = None, *, load=4000.0, vertical_stiffness=None, contact_length=None,
              free=("K_t", "D_x"), ends: str | None = None, strict: bool = True) -> CalibrationResult:
    """Fit `free` so that the tire meets the given measurements at `load` (numbers in SI or pint
    quantities).  At least one measurement; as many free parameters as measurements is the
    well-posed case.  ends: the contact belt's ends the measurements are modelled with (tc.solve's
    ``ends``, default belt.DEFAULT_ENDS: "junction" solves the weak-form belt on each trial tire's own
    table, ~2 s a trial; "clamped" the paper's scheme with the full ring, theta0 from (57) alone).

    A fit that leaves a measurement unmet (|achieved/target - 1| >= TOL) raises CalibrationError
    naming the unmet targets, the parameters at their bounds and the model bound that limits it;
    strict=False returns the result with a CalibrationWarning instead (``result.success`` False,
    ``str(result)`` says the same).  A trial tire that cannot be solved is a CalibrationError too."""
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
    free = inputs.check_names("free", free, [k for k in layout.TIRE_NAMES if layout.TIRE_RANGE[k][0] > 0],
                              "tire parameter with a positive physical range")
    lo = np.log([max(layout.TIRE_RANGE[k][0], 1e-300) for k in free])
    hi = np.log([layout.TIRE_RANGE[k][1] for k in free])

    if not isinstance(strict, bool):
        raise InputError("strict", f"must be True or False, got {strict!r}")

    def trial(p):
        t = _with(tire, free, p)
        try:
            return metrics(t, load, ends)
        except SolveError as e:
            pt = ", ".join(f"{k} = {getattr(t, k):.6g}" for k in free)
            raise CalibrationError(f"calibration of {', '.join(free)} stopped: the trial tire with {pt} cannot be "
                                   f"solved at W = {load:.6g} N (ends={ends!r}): {e}") from e

    refused = []

    def res(p):
        # a trial tire the model cannot solve (e.g. its free belt's response has a pole in the table's
        # domain) is stepped back from: a residual far above any reachable one makes the trust region
        # reject the step and shrink (the least-squares iterates stay on solvable tires)
        try:
            m = trial(p)
        except CalibrationError as e:
            if len(refused) < 1000:
                refused.append(str(e))
            return [PENALTY] * len(targets)
        return [m[k] / targets[k] - 1 for k in targets]

    p0 = np.clip(np.log([getattr(tire, k) for k in free]), lo + 1e-9, hi - 1e-9)
    trial(p0)                    # the starting tire itself must solve (else the CalibrationError says why)
    out = least_squares(res, p0, x_scale=1.0, diff_step=1e-4, bounds=(lo, hi))
    fitted = _with(tire, free, out.x)
    m = trial(out.x)
    resid = {k: m[k] / targets[k] - 1 for k in targets}
    achieved = {k: m[k] for k in targets}
    ok = bool(out.success and max(map(abs, resid.values())) < TOL)
    at_bounds = {}
    for i, k in enumerate(free):
        for side, b, x in (("lower", lo[i], out.x[i]), ("upper", hi[i], out.x[i])):
            if abs(x - b) <= BOUND_TOL:
                at_bounds[k] = (getattr(fitted, k), side, layout.TIRE_RANGE[k][0 if side == "lower" else 1])
    limits = ()
    if refused:
        limits += (f"{len(refused)} trial tire(s) could not be solved and were stepped back from (the first: "
                   f"{refused[0].split(': ', 1)[-1][:200]})",)
    if "contact_length" in targets and not abs(resid["contact_length"]) < TOL and resid["contact_length"] < 0:
        limits += (_contact_length_bound(fitted, load, targets["contact_length"], achieved["contact_length"]),)
    r = CalibrationResult(tire=fitted, free=free, targets=targets, achieved=achieved, residuals=resid, success=ok,
                          load=load, ends=ends, at_bounds=at_bounds, limits=limits)
    # the fitted tire says what it was fitted to, and how well (its file's notes and provenance)
    notes = dict(fitted.notes)
    for k in free:
        notes[k] = r.summary()
    prov = "\n".join(x for x in (tire.provenance, r.summary()) if x)
    r = dataclasses.replace(r, tire=fitted.replace(notes=notes, provenance=prov))
    if not ok:
        if strict:
            raise CalibrationError(r.message, r)
        warnings.warn(r.message, CalibrationWarning, stacklevel=2)
    return r


def main() -> int:
    """Recalibrate the default tire to the anchors (docs/sources.md)."""
    r = calibrate(load_tire(), load=DEFAULT_TARGETS["load"], vertical_stiffness=DEFAULT_TARGETS["vertical_stiffness"],
                  contact_length=DEFAULT_TARGETS["contact_length"])
    print(r)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
