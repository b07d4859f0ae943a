"""The ISO 8855 / TYDEX-W view of a solution (docs/model.md, "Conventions and signs").

The paper's contact frame has x across the belt (side 1 at x = -b/2), y along the
direction of travel and z the belt's inward normal (up at the contact).  ISO 8855 /
TYDEX-W: X forward, Z up, Y = Z x X to the left, origin at the contact centre:

    X_ISO = y,   Y_ISO = -x,   Z_ISO = z,   inclination gamma = -alpha (paper camber).

Forces and moments are those of the road on the tire; the moments are about the origin
of the contact frame, from the model's pressure q (48) (which carries W exactly).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class IsoView:
    """Forces, moments and patch of a solution in ISO 8855 / TYDEX-W axes, SI units."""

    Fz: float                    # road force on the tire along +Z (up) = W [N]
    Fy: float                    # lateral force: the camber thrust Q_x (35), towards +Y for gamma < 0 [N]
    Mx: float                    # overturning moment about X from the pressure, int int Y q dA [N m]
    My: float                    # moment about Y from the pressure, -int int X q dA [N m]
    inclination: float           # gamma = -camber [rad]
    contact_length: float        # along X at the belt's centre line, 2c [m]
    contact_width: float         # along Y, the belt width b [m]
    contact_area: float          # the trapezoid, 2bc [m^2]
    center_of_pressure: tuple    # (X, Y) = (int int X q, int int Y q) / W [m]


# the view's units, by field (the tables' iso_* columns; the centre of pressure as its X and Y)
UNITS = {"Fz": "N", "Fy": "N", "Mx": "N m", "My": "N m", "inclination": "rad", "contact_length": "m",
         "contact_width": "m", "contact_area": "m^2", "center_of_pressure_x": "m", "center_of_pressure_y": "m"}


def flat(view: IsoView) -> dict:
    """The view's fields by UNITS' names, the centre of pressure as its _x and _y (scalars, or the
    arrays of a Batch's view): the tables' and the CLI's iso_* columns."""
    vals = {k: getattr(view, k) for k in UNITS if not k.startswith("center_of_pressure")}
    vals["center_of_pressure_x"], vals["center_of_pressure_y"] = view.center_of_pressure
    return vals


def camber_from_inclination(gamma):
    """The paper's camber alpha of an ISO inclination angle gamma (alpha = -gamma)."""
    return -gamma


def from_moments(load, camber, camber_thrust, c, b, W_q, M_q, Y_q) -> IsoView:
    """The view from the paper-frame moments int int q, int int x q, int int y q (closed form,
    the pressure_moments Function).  Works on arrays too (elementwise)."""
    X_cp, Y_cp = Y_q / W_q, -M_q / W_q
    return IsoView(Fz=load, Fy=camber_thrust, Mx=-M_q, My=-Y_q, inclination=-camber,
                   contact_length=2 * c, contact_width=b, contact_area=2 * b * c,
                   center_of_pressure=(X_cp, Y_cp))


def paper_points(X, Y):
    """(x, y) in the paper's frame of ISO points (X, Y)."""
    X, Y = np.broadcast_arrays(np.asarray(X, float), np.asarray(Y, float))
    return -Y, X


def iso_points(x, y):
    """(X, Y) in ISO axes of paper points (x, y): the inverse of paper_points."""
    x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
    return y, -x


def quadrature_moments(pressure, c, tan_beta, b, n=16):
    """int int q, int int x q, int int y q by n x n Gauss-Legendre in (x, s), y = ybar(x) s, of any
    pressure(x, y) (the reference backend's own q; q is a polynomial of degree <= 13 in x and 8
    in s on the trapezoid, so 16 points are exact)."""
    xg, wg = np.polynomial.legendre.leggauss(n)
    x = b / 2 * xg
    yb = c - tan_beta * x
    X = np.repeat(x[:, None], n, 1)
    Y = yb[:, None] * xg[None, :] * (1 - 1e-12)
    w = (b / 2 * wg)[:, None] * yb[:, None] * wg[None, :]
    q = pressure(X, Y)
    return float(np.sum(w * q)), float(np.sum(w * X * q)), float(np.sum(w * Y * q))
