"""The consistent junction at the contact ends (issue 18, item 3; docs/model.md, "The contact belt's
ends"): the weak-form belt between the free ring's end sections with zero tread compression there.

Checked against what the solve does not produce: the 1-D junction of bench/contact_ends_junction.py
(an independent finite-difference strip on the full ring, nonlinear in the end rotation and moment,
where the 2-D solve takes the table's tangents), the belt's balance by an independent quadrature and
the upward load (57) rebuilt from the report with the sidewall law integrated by SciPy, the
mirror, and the basis' refinement.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate

import tirecasadi as tc
from tirecasadi import condensed, layout
from tirecasadi.errors import InputError

ROOT = Path(__file__).resolve().parent.parent
TIRE = tc.load_tire()
W = 4000.0


def junction(load=W, camber_deg=0.0, speed=0.0, basis=None):
    return tc.solve(TIRE, load, math.radians(camber_deg), speed, ends="junction", basis=basis)


def ends_of(s):
    """(s, psi, m) of a junction solution: the belt's slots (C: u after the modes)."""
    nx, ny = s.basis
    u = s.belt.u
    nb = 2 * nx * ny
    return u[nb], u[nb + 1], u[nb + 2] * s.load * TIRE.b


@pytest.fixture(scope="module")
def one_d():
    """The 1-D junction of the bench at 4 kN, 0 deg, V = 0 (N = 250 intervals: its stated error
    against N = 500 is below 3e-6 in theta0, rot, delta and the pressure; bench/contact_ends_junction.json)."""
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        import contact_ends_junction as cj
    finally:
        sys.path.pop(0)
    r, _ = cj.consistent(W, N=250)
    return r


@pytest.fixture(scope="module")
def flat():
    """The default tire at 0 deg with the Poisson coupling D_xy off (1e-6 N m): the flattened
    belt's anticlastic curl, the one width effect of the plate that the 1-D strip cannot have."""
    return tc.solve(TIRE.replace(D_xy=1e-6), W, 0.0, 0.0, ends="junction")


def test_zero_camber_is_the_one_dimensional_junction(flat, one_d):
    """At 0 deg the plate's ends are straight and the 2-D junction reduces to the wheel-plane one.
    Measured (D_xy off): theta0 to 3.5e-5, the end slope to 1.6e-4, the end moment to 4e-3 N m, the
    deflection to 4e-4, the width's mean pressure at the crown to 2e-5.  Tolerances: the 1-D strip's
    own error (N = 250: below 3e-6), the 2-D solve's ring linear in (rot, m) from the table's
    tangents where the strip takes the full ring (F within 0.3 % at 0 deg, an independent review),
    the plate's bending across the width (D_xx) that the strip has not: theta0 within 2e-4, the end
    slope within 3e-3, the end moment (2.3 N m of a scale D_x / a = 15 N m) within 0.01 N m, the
    deflection within 2e-3, the mean pressure within 1e-3.  With the default's D_xy = 32.3 N m the
    anticlastic load -(D_xy/a) int int v_xx dA (106 N m/m) raises theta0 by 2.6e-3 and the end
    moment by 0.12 N m (measured; test_the_anticlastic_load_moves_the_junction)."""
    s_end, psi, m = ends_of(flat)
    assert flat.theta0 == pytest.approx(one_d["theta0"], rel=2e-4)
    assert s_end == pytest.approx(one_d["rot"], rel=3e-3)
    assert psi == 0.0 or abs(psi) < 1e-12
    assert abs(m - one_d["m"]) < 0.01
    assert flat.deflection == pytest.approx(one_d["delta"], rel=2e-3)
    x, wx = np.polynomial.legendre.leggauss(40)
    x = x * TIRE.b / 2
    q_mean = float(np.sum(wx * flat.pressure(x, np.zeros_like(x)))) / 2
    assert q_mean == pytest.approx(one_d["q_centre"], rel=1e-3)


def test_the_anticlastic_load_moves_the_junction(flat):
    """The flattened belt's natural curvature 1/a with the Poisson coupling loads the modes by
    -(D_xy/a) int int v_xx dA: its free edges curl away from the road, the patch lengthens and the
    end moment falls in size (measured at 0 deg, 4 kN: theta0 +0.26 %, m -2.33 -> -2.21 N m, the
    crown's mean pressure -0.8 %).  Bounds: the direction, and a size between 0.05 % and 1 % of
    theta0 (D_xy/a = 106 N m/m against the belt's D_x/a = 15 N m)."""
    full = junction()
    assert 5e-4 < full.theta0 / flat.theta0 - 1 < 1e-2
    assert abs(ends_of(full)[2]) < abs(ends_of(flat)[2])


@pytest.mark.parametrize("camber_deg", [0.0, 2.0])
def test_tread_compression_vanishes_at_the_ends(camber_deg):
    """At V = 0 the tread is uncompressed along both end sections: the belt lies on the road at the
    leaning side's corner and above it elsewhere (the end section tilted by psi), so the linear law
    is <= 0 there and the reported pressure 0; it rises from the leaning corner as K_m s (Y - y)
    (the belt leaving the road at the end slope s), to within the quadratic term over 1 % of Y."""
    s = junction(camber_deg=camber_deg)
    s_end, psi, _ = ends_of(s)
    Y = TIRE.a * s.theta0
    x = np.linspace(-TIRE.b / 2, TIRE.b / 2, 41)
    for y in (Y, -Y):
        q_lin, wbar = s.belt.values(x, np.full_like(x, y))
        lift = psi * (x + TIRE.b / 2)           # the end section's tilt about the leaning edge
        assert np.allclose(wbar, lift, atol=1e-9 + 1e-9 * np.abs(lift).max())
        assert np.all(q_lin <= 1e-6 * s.peak_pressure)
        assert np.all(s.pressure(x, np.full_like(x, y)) <= 1e-6 * s.peak_pressure)
    h = 0.01 * Y
    q_in = s.pressure(np.array([-TIRE.b / 2]), np.array([Y - h]))[0]
    assert q_in == pytest.approx(TIRE.K_m * s_end * h, rel=0.05)


def test_clamped_ends_compress_the_tread_at_the_ends():
    """The paper's clamped trial functions (62) leave the tread compressed by omega1 + omega2 x at the
    ends (the jump the junction removes): the same check fails there."""
    s = tc.solve(TIRE, W, 0.0, 0.0, ends="clamped")
    Y = TIRE.a * s.theta0
    assert s.pressure(np.array([0.0]), np.array([Y * (1 - 1e-9)]))[0] > 0.5 * s.peak_pressure


@pytest.mark.parametrize("camber_deg, speed", [(0.0, 0.0), (2.0, 10 / 3.6), (4.0, 10 / 3.6)])
def test_belt_balance_and_the_upward_load(camber_deg, speed):
    """(56): the reported map carries W, by an independent 120 x 120 Gauss rule over the rectangle.
    The solve holds (56) with the contact line resolved (tc_belt.c, "the clipped foundation on the
    rule's lines"): by 480 x 480 the map carries W to 3e-8 W; this rule's own error at the kink of
    max(q, 0), where the belt lifts, is 6.1e-7 W at 2 deg and 1.5e-6 W at 4 deg (measured): within
    1e-4 W.  (Before, with the contact set at the rule's points, the exact integral differed from W by
    1.7e-4 W at 2 deg and 2.8e-4 W at 4 deg on the default basis (1.4e-4 and 2.6e-3 at the earlier
    calibration), and the tolerance was 3e-3 W.)  (57) with the
    junction: W = 2 p b Y + S1 + S2 + 2 F - 2 (N_y - rho V^2) b s, rebuilt from the report's F and
    zeta, the springs' law integrated by SciPy's adaptive quad (to 1e-10): within 1e-6 W (the
    table's interpolation of F at the end, TABLE_CHECK_TOL_JUNCTION of its tangents)."""
    s = junction(camber_deg=camber_deg, speed=speed)
    s_end, psi, m = ends_of(s)
    Y, b, a = TIRE.a * s.theta0, TIRE.b, TIRE.a
    g, wg = np.polynomial.legendre.leggauss(120)
    X, S = np.meshgrid(g * b / 2, g * Y, indexing="ij")
    q = s.pressure(X, S)
    assert float(np.sum(np.outer(wg, wg) * q)) * (b / 2) * Y == pytest.approx(W, rel=1e-4)
    al = math.radians(camber_deg)
    zeta, F = s.ring_end.zeta, s.ring_end.shear

    def spring(y, lift):
        xi = (Y**2 - y**2) / (2 * a) + zeta - lift
        return TIRE.K_r0 * (1 - TIRE.kappa_r * math.tanh(xi / TIRE.xi_s)) * xi

    half_lift = (math.sin(al) - psi) * b / 2       # the end section's edges about its centreline
    sides = [0.5 * math.cos(al) * integrate.quad(spring, -Y, Y, args=(lf,), epsabs=0, epsrel=1e-10)[0]
             for lf in (-half_lift, half_lift)]
    N_y = s.belt.setup()["N_y0"]
    rhoV2 = TIRE.rho * speed**2
    up = 2 * TIRE.p * b * Y + sum(sides) + 2 * F - 2 * (N_y - rhoV2) * b * s_end
    assert up == pytest.approx(W, rel=1e-6)


def test_mirror():
    """camber -> -camber mirrors the map in x, the tilt psi changes sign, theta0 and s stay."""
    p, n = junction(camber_deg=2.0, speed=10 / 3.6), junction(camber_deg=-2.0, speed=10 / 3.6)
    (sp_, pp, mp), (sn, pn, mn) = ends_of(p), ends_of(n)
    assert n.theta0 == pytest.approx(p.theta0, rel=1e-9)
    assert sn == pytest.approx(sp_, rel=1e-7) and mn == pytest.approx(mp, rel=1e-6)
    assert pn == pytest.approx(-pp, rel=1e-7)
    x = np.linspace(-TIRE.b / 2, TIRE.b / 2, 9)
    y = np.linspace(-0.9, 0.9, 7) * TIRE.a * p.theta0
    X, Y = np.meshgrid(x, y)
    assert np.allclose(n.pressure(-X, Y), p.pressure(X, Y), atol=1e-6 * p.peak_pressure)


@pytest.mark.parametrize("camber_deg", [0.0, 2.0])
def test_basis_refinement(camber_deg):
    """The default basis (11, 6) against the richest (16, 8), 10 km/h: the map within 1 % of p (the
    default basis' rule, docs/results.md) and theta0 within 2e-4.  Measured: 3.2e-4 p at 0 deg, 8.5e-4 p
    at 2 deg ((13, 7) 3.3e-4 p off (16, 8): monotone, the contact line resolved in the rows; with the
    contact set at the rule's points, before, 5.4e-4 p, 1.2e-3 p and an erratic 4.5e-3 p at (13, 7));
    theta0 to 1.7e-6 and 1.8e-5 relative (before 2.6e-5 and 3.9e-5)."""
    sols = [junction(camber_deg=camber_deg, speed=10 / 3.6, basis=b) for b in ((11, 6), (16, 8))]
    x = np.linspace(-TIRE.b / 2, TIRE.b / 2, 41)
    Y = TIRE.a * min(s.theta0 for s in sols)
    X, Yg = np.meshgrid(x, np.linspace(-Y, Y, 81))
    d = float(np.max(np.abs(sols[0].pressure(X, Yg) - sols[1].pressure(X, Yg)))) / TIRE.p
    print(f"map (11,6) vs (16,8): {d:.4f} p; theta0 {[round(s.theta0, 6) for s in sols]}")
    assert d <= 0.01
    assert abs(sols[0].theta0 - sols[1].theta0) <= 2e-4 * sols[1].theta0


def test_ends_are_checked():
    with pytest.raises(InputError, match="ends"):
        tc.solve(TIRE, W, 0.0, 0.0, ends="free")
    with pytest.raises(InputError, match="ends"):
        tc.solve(TIRE, W, 0.0, 0.0, ends="junction", basis="paper")
    assert layout.ENDS == ("clamped", "junction")


def test_solve_many_is_solve_point_by_point():
    """solve_many(ends="junction") runs tc_solve_belt_many with the junction flag: each point as
    tc.solve alone (bit for bit), and the points outside the junction's envelope marked with its own
    reasons and its own load range (tc_belt_load_range, not the clamped ends')."""
    loads = np.array([300.0, 2500.0, 4000.0, 30000.0])
    b = tc.solve_many(TIRE, loads, math.radians(2.0), 10 / 3.6, ends="junction", threads=2)
    assert list(b.converged) == [False, True, True, False]
    lo, hi = tc.load_range(TIRE, math.radians(2.0), 10 / 3.6, ends="junction")   # found on the junction itself
    assert lo > 300.0 and hi < 30000.0
    assert "kinematic" in b.reason[0] and f"[{lo:.0f}, {hi:.0f}] N" in b.reason[3]
    for i in (1, 2):
        s = junction(load=loads[i], camber_deg=2.0, speed=10 / 3.6)
        assert b.theta0[i] == s.theta0 and b.deflection[i] == s.deflection
    assert b.ends == "junction"


@pytest.mark.parametrize("load, text", [(300.0, "too small for camber"), (30000.0, "junction's load at theta0")])
def test_outside_the_envelope_is_named(load, text):
    """Outside the junction's envelope an InputError names the load and says which rule (the far
    side's kinematic half length below SIDE_RATIO_MIN, or theta0 beyond the ring table) and the
    junction's own load range (tc_belt_load_range)."""
    with pytest.raises(InputError, match=text) as e:
        junction(load=load, camber_deg=2.0, speed=10 / 3.6)
    assert e.value.argument == "load"
    lo, hi = tc.load_range(TIRE, math.radians(2.0), 10 / 3.6, ends="junction")
    assert f"{lo:.0f} N" in str(e.value) or f"{hi:.0f} N" in str(e.value)


@pytest.mark.parametrize("camber_deg", [0.0, 2.0, -4.0])
def test_the_junction_envelope_is_where_the_solve_is(camber_deg):
    """tc_belt_load_range, found on the junction itself: just inside both ends (1e-9 of the load:
    the bounds' roots hold to 1e-12 in the side ratio, their loads to ~1e-10) the solve converges,
    just outside (1e-6) it is refused; at the lower end with camber the far side's kinematic half
    length is SIDE_RATIO_MIN of the leaning side's (to 1e-6: the root's ratio to 1e-12, the solve's
    own theta0 to its rows' 1e-10), at the upper end theta0 is the table's end."""
    cam, V = math.radians(camber_deg), 10 / 3.6
    lo, hi = tc.load_range(TIRE, cam, V, ends="junction")
    th_lo, th_hi = condensed.theta0_range(condensed.prepared(TIRE, "consistent"))
    s_lo = junction(load=lo * (1 + 1e-9), camber_deg=camber_deg, speed=V)
    s_hi = junction(load=hi * (1 - 1e-9), camber_deg=camber_deg, speed=V)
    assert s_hi.theta0 == pytest.approx(th_hi, rel=1e-6)
    if camber_deg == 0.0:
        assert s_lo.theta0 == pytest.approx(th_lo, rel=1e-6)
    else:
        b = tc.solve_many(TIRE, lo * (1 + 1e-9), cam, V, ends="junction")   # its report's kinematic sides
        assert b.theta0 == s_lo.theta0 and s_lo.theta0 > th_lo
        ratio = min(b.ybar1, b.ybar2) / max(b.ybar1, b.ybar2)
        assert ratio == pytest.approx(layout.CONSTANTS["SIDE_RATIO_MIN"], rel=1e-6)
    for W in (lo * (1 - 1e-6), hi * (1 + 1e-6)):
        with pytest.raises(InputError) as e:
            junction(load=W, camber_deg=camber_deg, speed=V)
        assert e.value.argument == "load"
    # min_load is the range's lower end; load_from_theta0 and load_at_deflection invert the solve
    assert tc.min_load(TIRE, cam, V, ends="junction") == lo
    s = junction(load=4000.0, camber_deg=camber_deg, speed=V)
    assert tc.load_from_theta0(TIRE, s.theta0, cam, V, ends="junction") == pytest.approx(4000.0, rel=1e-8)
    assert tc.load_at_deflection(TIRE, s.deflection, cam, V, ends="junction") == pytest.approx(4000.0, rel=1e-8)

