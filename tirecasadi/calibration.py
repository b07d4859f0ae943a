"""One-time calibration of the default tire against the plausibility anchors.

Targets (docs/sources.md, near 4 kN): secant vertical stiffness
W/delta = 175 N/mm at W = 4 kN, camber 0, V = 0 (PAC2002 185/80R14), and a contact
patch length 2c = 130 mm (lower end of the anchors' 0.13-0.18 m; the model's load
path caps it near there).  Free parameters: the tangential sidewall spring K_t and
the belt's radial bending D_x (with D_yy = D_x / b, the same belt per unit width).
Everything else keeps its literature value.  Run `python -m tirecasadi.calibration`;
the result is written into docs/model.md by hand with the residuals it prints.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares

from .layout import TABLE_NODES
from .solve import solve as _solve_fn
from .tire import Tire, load_tire

TARGET_STIFFNESS = 175e3   # N/m
TARGET_LENGTH = 0.130      # m
LOAD = 4000.0


def metrics(tire: Tire) -> tuple[float, float]:
    """(secant vertical stiffness W/delta [N/m], patch length 2c [m]) at 4 kN, 0 deg, 0 km/h.

    With the full ring extrapolated as the table is built (each trial tire would otherwise
    build and cache a table of its own)."""
    s = _solve_fn(tire, LOAD, 0.0, 0.0, ring="full", nodes=TABLE_NODES, extrapolate=True)
    return LOAD / s.deflection, 2 * s.patch.c


def _tire(base: Tire, p) -> Tire:
    K_t, D_x = math.exp(p[0]), math.exp(p[1])
    return base.replace(K_t=K_t, D_x=D_x, D_yy=D_x / base.b)


def calibrate(base: Tire | None = None):
    base = base or load_tire()

    def res(p):
        k, L = metrics(_tire(base, p))
        return [k / TARGET_STIFFNESS - 1, L / TARGET_LENGTH - 1]

    p0 = np.log([base.K_t, base.D_x])
    out = least_squares(res, p0, x_scale=1.0, diff_step=1e-4, bounds=(np.log([1e4, 0.5]), np.log([1e7, 50.0])))
    return _tire(base, out.x), out


def main() -> int:
    t, out = calibrate()
    k, L = metrics(t)
    print(f"K_t = {t.K_t:.4g} N/m^2, D_x = {t.D_x:.4g} N m^2, D_yy = {t.D_yy:.4g} N m")
    print(f"stiffness {k / 1e3:.1f} N/mm (target {TARGET_STIFFNESS / 1e3:.0f}), "
          f"patch length {L * 1e3:.1f} mm (target {TARGET_LENGTH * 1e3:.0f}); cost {out.cost:.2e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
