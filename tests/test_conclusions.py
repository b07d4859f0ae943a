"""The paper's six conclusions (section 10) on the default (calibrated) tire.

Where the model does not reproduce a claim, the test is a strict xfail with the
reason (docs/model.md, "Conclusions"): it fails loudly if the model starts to
reproduce it, and is never loosened to pass.
"""
import math

import numpy as np
import pytest

import tirecasadi as tc

TIRE = tc.load_tire()
DEG = math.radians(1.0)
XG, WG = np.polynomial.legendre.leggauss(24)


def sol(W=4000.0, camber=0.0, kmh=0.0):
    return tc.solve(TIRE, W, camber * DEG, kmh / 3.6, basis="paper")     # the paper's scheme (67)-(70)


def centroid_y(s):
    """int int y q dA / int int q dA of the model's q (Gauss-Legendre, exact for polynomial q)."""
    b = s.patch.width
    x = b / 2 * XG
    yb = s.patch.ybar(x)
    X = np.repeat(x[:, None], XG.size, 1)
    Y = yb[:, None] * XG[None, :]
    w = (b / 2 * WG)[:, None] * yb[:, None] * WG[None, :]
    q = s.pressure(X, Y, clip=False)
    return float(np.sum(w * Y * q) / np.sum(w * q))


# 1. vertical spring effect: slightly up with speed, down with camber
def test_1_vertical_stiffness_speed_and_camber():
    d = {(al, V): sol(4000.0, al, V).deflection for al in (0, 1, 2) for V in (0, 60)}
    for al in (0, 1, 2):
        assert d[(al, 60)] < d[(al, 0)]                              # stiffer with speed
        assert (d[(al, 0)] - d[(al, 60)]) / d[(al, 0)] < 0.05        # ... slightly
    for V in (0, 60):
        assert d[(0, V)] < d[(1, V)] < d[(2, V)]                     # softer with camber


# 2. camber thrust: steeply with load, linearly with camber, slightly with speed
def test_2_camber_thrust_load_and_camber():
    q = [sol(W, 2).camber_thrust for W in (2000.0, 3000.0, 4000.0, 5000.0, 6000.0)]
    assert all(b > a for a, b in zip(q, q[1:]))
    assert q[-1] / q[1] > 2.0                                        # "steeply": faster than W
    qa = [sol(4000.0, al).camber_thrust for al in (0.5, 1.0, 1.5, 2.0)]
    assert all(b > a for a, b in zip(qa, qa[1:])) and sol(4000.0, 0).camber_thrust == 0.0


@pytest.mark.xfail(strict=True, reason=(
    "the camber thrust falls slightly with speed (15.45 N at 0, 15.17 N at 60 km/h, 2 deg, 4 kN: -1.9 %): "
    "the rolling brush's A = M c^2/(2 D_z) follows the free belt's moment M (23), which the transported "
    "belt mass lowers (27.8 -> 27.1 N m), more than the slightly longer patch raises it; with Kagami's "
    "A (29), a function of theta0 alone, it rose with the patch (+1 %)"))
def test_2_camber_thrust_rises_slightly_with_speed():
    q0, q60 = sol(4000.0, 2, 0).camber_thrust, sol(4000.0, 2, 60).camber_thrust
    assert q60 > q0 and (q60 - q0) / q0 < 0.05


def test_2_camber_thrust_linear_in_camber():
    """With the rolling brush's A = M c^2/(2 D_z) (the free belt's moment M (23) is linear in the
    camber), Q_x/alpha is constant within 2 % over 0.5-2 deg (measured 7.77 -> 7.73 N/deg, 0.6 %;
    7.63 -> 7.58 at 60 km/h).  With Kagami's A (29) on the front side's angle (the paper formulation)
    it grows by 84 % over the same range (1.26 -> 2.31 N/deg)."""
    for V in (0, 60):
        r = [sol(4000.0, al, V).camber_thrust / al for al in (0.5, 1.0, 1.5, 2.0)]
        assert max(r) / min(r) - 1 < 0.02, r
    p = [tc.solve(TIRE, 4000.0, al * DEG, 0.0, formulation="paper").camber_thrust / al for al in (0.5, 2.0)]
    assert p[1] / p[0] - 1 > 0.2, p


# 3. deep concave along the crown centre, shallow convex along both sides
def _shape(s, x):
    """q at y = 0 and y = +-0.7 ybar(x) (unclipped)."""
    yb = float(s.patch.ybar(np.array([x]))[0])
    return s.pressure(x, np.array([0.0, 0.7 * yb, -0.7 * yb]), clip=False)


@pytest.mark.parametrize("camber", [
    0.0,
    pytest.param(1.0, marks=pytest.mark.xfail(strict=True, reason=(
        "at 1 deg side 1 (the longer, x < 0) is concave, 367 kPa at y = 0 against 437 kPa at 0.7 ybar: the "
        "tilt omega2 and the lower N_y = N_y_bar + N_B x on side 1 move the load to the shoulders of side 1 "
        "(docs/model.md, Conclusions)"))),
    pytest.param(2.0, marks=pytest.mark.xfail(strict=True, reason=(
        "at 2 deg side 1 is concave (321 against 497 kPa) and side 2 is low at 0.7 ybar (137 kPa): as "
        "at 1 deg"))),
])
def test_3_pressure_shape(camber):
    s = sol(4000.0, camber, 0)
    centre = _shape(s, 0.0)
    assert centre[0] < centre[1] and centre[0] < centre[2]          # concave: dip at y = 0
    depth = 1 - centre[0] / max(centre[1:])
    for x in (-0.9 * TIRE.b / 2, 0.9 * TIRE.b / 2):
        side = _shape(s, x)
        assert side[0] > side[1] and side[0] > side[2]              # convex: bulge at y = 0
        bulge = side[0] / min(side[1:]) - 1
        assert bulge < depth                                        # shallow vs deep


# 4. pressure rises more along the trailing edge (viscosity)
def test_4_trailing_edge_rises_with_speed():
    assert abs(centroid_y(sol(4000.0, 2, 0))) < 1e-9 * TIRE.b         # V = 0: symmetric in y
    yc = [centroid_y(sol(4000.0, 2, V)) for V in (10, 30, 60)]
    assert all(y < 0 for y in yc)                                    # towards the trailing edge -ybar
    assert yc[0] > yc[1] > yc[2]                                     # more with speed


# 5. N_y compressive along the front side at camber 1 deg (W = 4 kN, V = 0)
def test_5_membrane_force_lower_on_the_front_side():
    """What stands of conclusion 5: camber lowers N_y on the front side (side 1) and raises it on
    side 2, linearly across the width, N_B b^3/12 = M (moment continuity with the free belt)."""
    s = sol(4000.0, 1, 0)
    b2 = TIRE.b / 2
    lo, hi, mid = (float(s.membrane_force_y(x, 0.0)) for x in (-0.999 * b2, 0.999 * b2, 0.0))
    assert lo < mid < hi and mid == pytest.approx(TIRE.N_y, rel=1e-12)
    assert (hi - lo) / (2 * 0.999 * b2) * TIRE.b**3 / 12 == pytest.approx(s.ring_end.moment, rel=1e-9)


@pytest.mark.xfail(strict=True, reason=(
    "with N_B from moment continuity, N_B b^3/12 = M (23), N_y at side 1's edge is 27.2 kN/m at 1 deg "
    "(N_y_bar = 33.0 kN/m, M = 13.9 N m): it turns compressive only where M > N_y_bar b^2/6 = 79 N m, beyond "
    "the envelope's 6 deg at 4 kN; "
    "the print's N_B = h E_y sin(alpha)/a with (41)'s h E_y = 8.1e5 N/m needs ~12 deg.  It held only with "
    "the laminate's h E_y = 2.1e7 N/m in the printed N_B, a contact belt bent with 13x the moment the free "
    "belt gives it (docs/model.md, \"The contact belt's ends\")"))
def test_5_membrane_force_compressive_front_side():
    s = sol(4000.0, 1, 0)
    b2 = TIRE.b / 2
    assert s.membrane_force_y(-0.999 * b2, 0.0) < 0                 # side 1 (front): compressive
    assert s.membrane_force_y(0.999 * b2, 0.0) > 0                  # side 2: tension
    assert sol(4000.0, 0, 0).membrane_force_y(-0.999 * b2, 0.0) > 0  # not without camber


# 6. partial floating-up when the camber grows
def test_6_floating_up_with_camber():
    """Section 9: floating-up "might take place due to camber angle without the velocity": read as
    caused by the camber alone (at V = 0 already), which the speed changes little (measured on the
    paper's scheme: 0, 0, 7.3e-4 m^2 at 0, 2, 4 deg; 6.8e-4 at 4 deg and 60 km/h: -6.5 %; 10 %: a
    small share against the 0 -> 7.3e-4 m^2 that 2 -> 4 deg makes)."""
    area = [sol(4000.0, al, 0).lifted.area for al in (0, 2, 4)]
    assert area[0] == 0.0 and area[2] > 0 and area[0] <= area[1] < area[2]
    assert abs(sol(4000.0, 4, 60).lifted.area / area[2] - 1) < 0.1


def _front_centre_min(s):
    """min of the unclipped q over the crown-centre parts of the front side: x from -45 to -10 mm
    (side 1, the longer side, for camber > 0), |y| < ybar(x)/2 (paper, Figs 10, 11)."""
    out = []
    for x in np.linspace(-0.045, -0.010, 15):
        yb = float(s.patch.ybar(np.array([x]))[0])
        y = np.linspace(-yb / 2, yb / 2, 21)
        out.append(s.pressure(np.full_like(y, x), y, clip=False))
    return float(np.min(out))


def test_6_no_floating_up_of_the_front_centre_at_1_deg():
    for kmh in (10, 60):
        assert _front_centre_min(sol(4000.0, 1, kmh)) > 0


@pytest.mark.xfail(strict=True, reason=(
    "the front side's centre stays at 178 kPa (10 km/h) and 176 kPa (60 km/h) at 2 deg: with N_B from "
    "the free belt's moment (N_B b^3/12 = M) the contact belt is in tension across its width (22 kN/m "
    "at side 1's edge); the lift needed the printed N_B with the laminate's h E_y, 13x that moment; "
    "the torque and end-condition readings do not lift it either (docs/results.md, Readings)"))
@pytest.mark.parametrize("kmh", [10, 60])
def test_6_floating_up_at_the_front_centre_at_2_deg(kmh):
    assert _front_centre_min(sol(4000.0, 2, kmh)) <= 0


# ---------------------------------------------------------------- the converged contact belt
# The same conclusions on the converged model: the weak form on the default basis with the
# tensionless tread and the default junction ends (docs/model.md, "The contact belt's ends";
# docs/results.md, "Conclusions on the converged belt"), and, where it differs, on the clamped ends
# (62).  1, 2 and 5 depend on theta0 and the membrane forces: with the clamped ends they read as on
# the paper's scheme (theta0 from (57) alone); the junction's theta0 follows from the belt.
CONVERGED = {"basis": tc.belt.DEFAULT_BASIS, "foundation": "tensionless"}


def conv(W=4000.0, camber=0.0, kmh=0.0, tire=TIRE, ends=None):
    return tc.solve(tire, W, camber * DEG, kmh / 3.6, ends=ends, **CONVERGED)


def test_1_2_5_converged_clamped_as_the_paper_scheme():
    for al, V in ((0, 0), (1, 0), (2, 60)):
        a, b = conv(4000.0, al, V, ends="clamped"), sol(4000.0, al, V)
        assert a.deflection == pytest.approx(b.deflection, rel=1e-12)
        assert a.camber_thrust == pytest.approx(b.camber_thrust, rel=1e-12, abs=1e-12)
        x = np.array([-0.999, 0.999]) * TIRE.b / 2
        assert np.allclose(a.membrane_force_y(x, 0 * x), b.membrane_force_y(x, 0 * x), rtol=1e-12)


def test_1_2_5_converged():
    """On the junction ends: 1, stiffer with speed, slightly (22.86 -> 22.33 mm at 0 deg, -2.3 %),
    softer with camber (22.86, 23.71, 24.51 mm at 0, 1, 2 deg); 2, the camber thrust steep in the
    load (6.9 N at 3 kN, 53.4 N at 6 kN, 2 deg) and linear in the camber within 3 % (the issue's
    bound; 8.47 -> 8.23 N/deg over 0.5-2 deg, 2.9 %: the patch lengthens with the camber); 5, N_y
    lower on side 1 (28.2, 33.0, 37.8 kN/m across at 1 deg) with N_B b^3/12 = M."""
    d = {(al, V): conv(4000.0, al, V).deflection for al in (0, 1, 2) for V in (0, 60)}
    for al in (0, 1, 2):
        assert d[(al, 60)] < d[(al, 0)] and (d[(al, 0)] - d[(al, 60)]) / d[(al, 0)] < 0.05
    for V in (0, 60):
        assert d[(0, V)] < d[(1, V)] < d[(2, V)]
    q = [conv(W, 2).camber_thrust for W in (2000.0, 3000.0, 4000.0, 5000.0, 6000.0)]
    assert all(b > a for a, b in zip(q, q[1:])) and q[-1] / q[1] > 2.0
    r = [conv(4000.0, al).camber_thrust / al for al in (0.5, 1.0, 1.5, 2.0)]
    assert max(r) / min(r) - 1 < 0.03, r
    s = conv(4000.0, 1, 0)
    b2 = TIRE.b / 2
    lo, hi, mid = (float(s.membrane_force_y(x, 0.0)) for x in (-0.999 * b2, 0.999 * b2, 0.0))
    assert lo < mid < hi and mid == pytest.approx(TIRE.N_y, rel=1e-12)
    assert (hi - lo) / (2 * 0.999 * b2) * TIRE.b**3 / 12 == pytest.approx(s.ring_end.moment, rel=1e-9)


def _clamped_holds(junction_reason):
    """ends = clamped (the conclusion holds) and junction (a strict xfail with the measured reason)."""
    return pytest.mark.parametrize("ends", [
        "clamped", pytest.param("junction", marks=pytest.mark.xfail(strict=True, reason=junction_reason))])


@_clamped_holds(
    "on the junction ends the crown centre is hardly lower: 274 kPa at y = 0 against 283 kPa at 0.7 ybar "
    "(0 deg, -3 %), and higher with camber (275 against 264 kPa at 1 deg, 276 against 232 at 2 deg): the "
    "clamped ends' dip (191 against 284 kPa) came with their end ridge, the rise to the clamped trial "
    "functions' contact ends (62), which the junction's zero end compression removes")
def test_3_converged_crown_concave(ends):
    """Deep concave along the crown centre (clamped ends: 191 kPa at y = 0 against 284 kPa at 0.7
    ybar, 0 deg)."""
    for camber in (0.0, 1.0, 2.0):
        centre = _shape(conv(4000.0, camber, 0, ends=ends), 0.0)
        assert centre[0] < 0.85 * min(centre[1:])


@pytest.mark.xfail(strict=True, reason=(
    "on the converged belt the sides are concave, not convex, at 0 deg (x = 0.9 b/2: junction 251 kPa at y = 0 "
    "against 280 kPa at 0.7 ybar; clamped ends 300 against 332 kPa); the paper scheme's shallow convex sides "
    "(test_3_pressure_shape at 0 deg) were its single mode's shape"))
def test_3_converged_sides_convex():
    for ends in ("junction", "clamped"):
        s = conv(4000.0, 0.0, 0, ends=ends)
        for x in (-0.9 * TIRE.b / 2, 0.9 * TIRE.b / 2):
            side = _shape(s, x)
            assert side[0] > side[1] and side[0] > side[2]


@_clamped_holds(
    "on the junction ends the centre of pressure moves to the leading edge with speed: +0.39, +1.15, "
    "+2.33 mm at 10, 30, 60 km/h (2 deg, 4 kN): the Kelvin-Voigt tread enters compression at the leading "
    "end at the rate V s, C_m V s (13 kPa at 10 km/h), which the clamped ends (wbar_y = 0 there) do not "
    "have; a rolling tire's vertical resultant ahead of the contact centre is what its rolling "
    "resistance moment measures")
def test_4_converged_trailing_edge_rises_with_speed(ends):
    """The centre of pressure moves to the trailing edge with speed (clamped ends: -0.08, -0.25,
    -0.51 mm at 10, 30, 60 km/h, 2 deg); the damping term C_m V w_y couples the odd y-modes."""
    s0 = conv(4000.0, 2, 0, ends=ends)
    assert abs(s0.iso.center_of_pressure[0]) < 1e-9 * TIRE.b
    yc = [conv(4000.0, 2, V, ends=ends).iso.center_of_pressure[0] for V in (10, 30, 60)]   # ISO X = paper y
    assert yc[0] < 0 and yc[0] > yc[1] > yc[2]


def test_6_converged_floating_up_with_camber():
    """Floating-up takes place as the camber grows, at V = 0 already.  Junction ends: 0.78 / 10.0 /
    21.0 / 32.5 cm^2 at 0 / 1 / 2 / 3 deg (at 0 deg the free edges' corners at the contact ends,
    curled away by the flattened belt's anticlastic bending; with camber the far side's contact
    ends, the taper); 20.4 cm^2 at 2 deg and 60 km/h (-3 %).  Clamped ends: 0 / 0 / 0 / 0.49 cm^2."""
    area = [conv(4000.0, al, 0).lifted.area for al in (0, 1, 2, 3)]
    assert 0 < area[0] < 0.1 * area[1] and area[1] < area[2] < area[3]
    assert abs(conv(4000.0, 2, 60).lifted.area / area[2] - 1) < 0.1
    clamped = [conv(4000.0, al, 0, ends="clamped").lifted.area for al in (0, 1, 2, 3)]
    assert clamped[:3] == [0.0, 0.0, 0.0] and clamped[3] > 0


def test_6_converged_no_floating_up_of_the_front_centre_at_1_deg():
    for kmh in (10, 60):
        assert _front_centre_min(conv(4000.0, 1, kmh)) > 0


@pytest.mark.xfail(strict=True, reason=(
    "the converged belt's front-side centre stays at 279 kPa (10 km/h) and 280 kPa (60 km/h) at 2 deg on the "
    "junction ends (clamped: 200, 199 kPa), higher than on the paper scheme (178 kPa); it stays in contact over "
    "the whole envelope (test_6_converged_front_centre_never_lifts)"))
@pytest.mark.parametrize("kmh", [10, 60])
def test_6_converged_floating_up_at_the_front_centre_at_2_deg(kmh):
    assert _front_centre_min(conv(4000.0, 2, kmh)) <= 0


def test_6_converged_front_centre_never_lifts():
    """The front side's centre stays in contact over the envelope at 4 kN (0-6 deg, bilateral
    converged belt: its q there is 185-201 kPa), and the contact belt is far from its widthwise
    buckling (buckling_ratio -0.038, -0.019, -0.007 at 0, 2, 4 deg: tension everywhere; +0.0006 at
    6 deg, side 1's edge at -1 kN/m): with N_B = 12 M / b^3 the buckling that conclusion 6's
    front-centre lift needed (h E_y ~ 5.2e7 N/m in the printed N_B) is outside the model's range."""
    bil = {"basis": tc.belt.DEFAULT_BASIS, "foundation": "bilateral"}
    for deg in (0, 2, 4, 6):
        s = tc.solve(TIRE, 4000.0, deg * DEG, 10 / 3.6, **bil)
        assert _front_centre_min(s) > 0.5 * TIRE.p and s.buckling_ratio < 0.01, deg
