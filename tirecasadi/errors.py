"""Exceptions of tirecasadi."""
from __future__ import annotations


class InputError(ValueError):
    """A bad argument or parameter; ``argument`` names it."""

    def __init__(self, argument: str, message: str):
        self.argument = argument
        super().__init__(f"{argument}: {message}")


class SpeedError(InputError):
    """Speed at or past the standing-wave onset of the free belt."""

    def __init__(self, speed: float, critical: float):
        self.speed = speed
        self.critical_speed = critical
        super().__init__(
            "speed", f"{speed:.6g} m/s is at or above the critical (standing-wave) speed "
            f"{critical:.6g} m/s ({critical * 3.6:.1f} km/h) of this tire; the free-belt "
            "equation (1) has no decaying solution there")


class TireFileError(InputError):
    """A tire file with an unknown, missing or non-physical key."""


class SolveError(RuntimeError):
    """Newton did not reach the residual tolerance; the result is not returned."""

    def __init__(self, what: str, residual_norm: float, tol: float, point: dict):
        self.residual_norm = residual_norm
        self.point = point
        pt = ", ".join(f"{k}={v:.6g}" for k, v in point.items())
        super().__init__(f"{what} did not converge: residual norm {residual_norm:.3e} > "
                         f"tolerance {tol:.1e} at {pt}")
