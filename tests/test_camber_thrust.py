"""The rolling brush's camber thrust and cornering stiffness (issue 18, item 4; docs/model.md,
"The contact belt's ends").

The tread tips, stuck to the road from the leading edge on, run straight; the belt's middle line
is bent in its plane by the free belt's moment M (23), curvature M/D_z, so the tread deflects by
(M/D_z)(ybar^2 - y^2)/2: A = M c^2/(2 D_z) in (33), and Q_x = (G A/H)(4/3) b c by (35).  The same
brush at a slip angle gives C_F_alpha = (G/H) int 2 ybar^2 dx.  Checked here from the solution's
own M and patch by quadrature, independently of the generated expressions.
"""
import math

import numpy as np
import pytest

import tirecasadi as tc

TIRE = tc.load_tire()
DEG = math.pi / 180


def kinematic_patch(s):
    """(c, tan beta) of the patch the brush runs on: the clamped ends' trapezoid (27), (53), or the
    junction's kinematic sides ybar_i (its report, through solve_many: each fibre meets the road where
    the end section's tilt psi is taken up by the end slope s; Solution.patch is its map's rectangle)."""
    if s.ends == "clamped":
        return s.patch.c, math.tan(s.patch.beta)
    b = tc.solve_many(TIRE, s.load, s.camber, s.speed, ends=s.ends)
    y1, y2 = float(b.ybar1), float(b.ybar2)
    return 0.5 * (y1 + y2), (y1 - y2) / TIRE.b


@pytest.mark.parametrize("ends", ["junction", "clamped"])
@pytest.mark.parametrize("deg, kmh", [(0.5, 0), (2, 10), (-2, 10), (4, 60)])
def test_camber_thrust_is_the_rolling_brush_on_the_bent_line(deg, kmh, ends):
    s = tc.solve(TIRE, 4000.0, deg * DEG, kmh / 3.6, ends=ends)
    c, tb = kinematic_patch(s)
    A = s.ring_end.moment * c**2 / (2 * TIRE.D_z)
    # int int (1 - y^2/ybar^2) dA = int (4/3) ybar dx over the trapezoid, by Gauss-Legendre (exact)
    xg, wg = np.polynomial.legendre.leggauss(8)
    x = TIRE.b / 2 * xg
    area = np.sum(wg * 4 / 3 * (c - tb * x)) * TIRE.b / 2
    # 1e-12: float round-off of the closed form against the quadrature of a linear integrand
    assert s.camber_thrust == pytest.approx(TIRE.G / TIRE.H * A * area, rel=1e-12)
    assert math.copysign(1, s.camber_thrust) == math.copysign(1, deg)      # towards the lean (side 1)
    Cfa = np.sum(wg * 2 * (c - tb * x) ** 2) * TIRE.b / 2 * TIRE.G / TIRE.H
    assert s.cornering_stiffness == pytest.approx(Cfa, rel=1e-12)


def test_camber_stiffness_linear_and_steep_in_load():
    """Linear in camber within 3 % over 0.5-2 deg (the issue's bound; measured 0.5 %) and steeper
    than the load: Q_x ~ M c^3, both growing with W."""
    r = [tc.solve(TIRE, 4000.0, a * DEG, 0.0).camber_thrust / a for a in (0.5, 1.0, 1.5, 2.0)]
    assert max(r) / min(r) - 1 < 0.03, r
    q3, q6 = (tc.solve(TIRE, W, 1 * DEG, 0.0).camber_thrust for W in (3000.0, 6000.0))
    assert q6 / q3 > 2.0


def test_reference_backend_agrees():
    """The reference backend (its own ring and contact belt, tirecasadi/reference.py): the ring's M
    and so Q_x to the ring's discretisation (240 intervals against the table's Richardson limit:
    O(h^2) ~ 1e-4 relative), the cornering stiffness to theta0's."""
    r = tc.solve(TIRE, 4000.0, 2 * DEG, 10 / 3.6, backend="reference")
    s = tc.solve(TIRE, 4000.0, 2 * DEG, 10 / 3.6, ends="clamped")     # the reference's ends (62)
    assert r.camber_thrust == pytest.approx(s.camber_thrust, rel=2e-3)
    assert r.cornering_stiffness == pytest.approx(s.cornering_stiffness, rel=2e-3)
