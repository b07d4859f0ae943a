"""tirecasadi: contact pressure of a rolling radial tire with camber.

Model: Hiraoka-type spring-bedded belt ring with a trapezoidal contact belt
(see docs/model.md for the paper, notation and equation map).  SI units.
"""
from . import belt
from .errors import (CalibrationError, CalibrationWarning, InputError, PressureMapWarning, SolveError, SpeedError,
                     TireFileError)
from .ring import RingSolution, critical_speed, solve_ring, speed_max
from .solve import (Batch, Lifted, Patch, RingEnd, Solution, load_at_deflection, load_from_theta0, load_range,
                    min_load, min_load_both_shoulders, solve, solve_many)
from .tire import Tire, load_tire, tire_template

__all__ = ["belt", "CalibrationError", "CalibrationWarning", "InputError", "PressureMapWarning", "SolveError", "SpeedError", "TireFileError", "RingSolution",
           "critical_speed", "speed_max", "solve_ring", "RingEnd", "load_at_deflection", "load_from_theta0", "load_range", "Tire", "load_tire", "solve", "Solution", "Patch",
           "Lifted", "min_load", "min_load_both_shoulders", "solve_many", "Batch", "tire_template",
           "calibrate", "CalibrationResult", "tire_from_tir", "sensitivities", "sensitivities_many", "Sensitivities",
           "solve_many_tires", "identify", "IdentificationResult", "IdentificationWarning", "read_measurements"]
from ._version import __version__  # noqa: E402


def __getattr__(name):
    """calibrate and CalibrationResult on first use (they import scipy.optimize: ~0.3 s); tire_from_tir;
    the sensitivities (tirecasadi.sensitivity); solve_many_tires (tirecasadi.many_tires)."""
    if name in ("calibrate", "CalibrationResult"):
        from . import calibration
        return getattr(calibration, name)
    if name in ("sensitivities", "sensitivities_many", "Sensitivities"):
        from . import sensitivity
        return getattr(sensitivity, name)
    if name in ("identify", "IdentificationResult", "IdentificationWarning", "read_measurements"):
        from . import identification
        return getattr(identification, name)
    if name == "tire_from_tir":
        from . import tir
        return tir.tire_from_tir
    if name == "solve_many_tires":    # many tires, in process or on a Dask cluster (dask: only with a client)
        from . import many_tires
        return many_tires.solve_many_tires
    raise AttributeError(f"module 'tirecasadi' has no attribute {name!r}")


def __dir__():
    """The module's names with the lazily loaded ones (calibrate, CalibrationResult, tire_from_tir,
    sensitivities, sensitivities_many, Sensitivities, solve_many_tires, identify, IdentificationResult,
    IdentificationWarning, read_measurements)."""
    return sorted(set(globals()) | set(__all__))
