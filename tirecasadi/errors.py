"""Exceptions of tirecasadi."""
from __future__ import annotations


def _rebuild(cls, args, state):
    """An exception of cls with its message (args) and attributes, without calling its __init__."""
    e = cls.__new__(cls, *args)
    e.args = args
    e.__dict__.update(state)
    return e


class _Picklable:
    """Pickles (and copies) an exception whose __init__ takes other arguments than its message:
    BaseException's own reduce calls cls(*args), which these classes' __init__ refuse.  What a
    Dask worker or a multiprocessing pool raises reaches the caller with its type, message and
    attributes (argument, speed_max, residual_norm, point, ...)."""

    def __reduce__(self):
        return _rebuild, (type(self), self.args, dict(self.__dict__))


class InputError(_Picklable, ValueError):
    """A bad argument or parameter; ``argument`` names it."""

    def __init__(self, argument: str, message: str):
        self.argument = argument
        super().__init__(f"{argument}: {message}")


class SpeedError(InputError):
    """Speed above the model's limit V_max = 0.8 V_c, below the standing-wave onset V_c."""

    def __init__(self, speed: float, critical: float, limit: float | None = None):
        self.speed = speed
        self.critical_speed = critical
        self.speed_max = critical if limit is None else limit
        super().__init__(
            "speed", f"{speed:.6g} m/s is above this tire's speed limit {self.speed_max:.6g} m/s "
            f"({self.speed_max * 3.6:.1f} km/h), 0.8 x the critical (standing-wave) speed "
            f"{critical:.6g} m/s ({critical * 3.6:.1f} km/h) of the free-belt equation (1); nearer to it "
            "the solution is not unique (docs/model.md, speed limit)")


class TireFileError(InputError):
    """A tire file with an unknown, missing or non-physical key."""


class CalibrationError(_Picklable, ValueError):
    """tc.calibrate could not meet its targets: the message names each unmet target (achieved
    against target), the free parameters at the bounds of their physical ranges and the model's
    bound that limits the fit when one does; ``result`` is the CalibrationResult (its tire is not
    a fit to the targets), ``unmet`` {metric: (achieved, target)}, ``at_bounds`` {parameter:
    (value, "lower" | "upper", bound)}."""

    def __init__(self, message: str, result=None):
        self.result = result
        self.unmet = dict(getattr(result, "unmet", {}) or {})
        self.at_bounds = dict(getattr(result, "at_bounds", {}) or {})
        super().__init__(message)


class SolveError(_Picklable, RuntimeError):
    """Newton did not reach the residual tolerance; the result is not returned."""

    def __init__(self, what: str, residual_norm: float, tol: float, point: dict):
        self.residual_norm = residual_norm
        self.point = point
        pt = ", ".join(f"{k}={v:.6g}" if isinstance(v, (int, float)) and not isinstance(v, bool) else f"{k}={v}"
                       for k, v in point.items())
        why = (f"residual norm {residual_norm:.3e} > tolerance {tol:.1e}" if not residual_norm <= tol else
               f"the iteration stopped (a singular or non-finite step; last residual norm {residual_norm:.3e})")
        super().__init__(f"{what} did not converge: {why} at {pt}")


class PressureMapWarning(UserWarning):
    """The reported (clipped) pressure map does not carry the load: the model's q < 0 over part
    of the patch (floating-up), and clipping it to 0 adds load (docs/model.md, "Pressure map")."""


class CalibrationWarning(UserWarning):
    """tc.calibrate(..., strict=False) returned a fit that does not meet its targets (the same
    text as CalibrationError's)."""


class IdentificationWarning(UserWarning):
    """tc.identify's data cannot identify a free parameter (the weighted Jacobian is rank deficient,
    or two parameters are correlated above identification.CORRELATION_MAX), or its fit did not
    converge, or a parameter ended at a bound of its range: the result's ``warnings`` say which."""
