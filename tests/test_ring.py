"""The contact-free belt solver: resolution, backends, physics checks, bad input."""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, inputs, ring

TIRE = tc.load_tire()
POINT = dict(theta0=0.25, camber=math.radians(1.0), speed=10 / 3.6)
QUANTITIES = ("zeta", "shear", "torque", "moment")


@pytest.mark.parametrize("formulation", inputs.FORMULATIONS)
def test_resolution(formulation):
    """At the default resolution zeta, F, T change by < 0.5 % when the node count doubles."""
    s1 = tc.solve_ring(TIRE, **POINT, formulation=formulation)
    s2 = tc.solve_ring(TIRE, **POINT, nodes=2 * inputs.DEFAULT_NODES, formulation=formulation)
    for q in QUANTITIES:
        a, b = getattr(s1, q), getattr(s2, q)
        assert abs(a - b) <= 5e-3 * abs(b), (q, a, b)


@pytest.mark.parametrize("formulation", inputs.FORMULATIONS)
@pytest.mark.parametrize("point", [POINT, dict(theta0=0.12, camber=-0.03, speed=0.0),
                                   dict(theta0=0.4, camber=0.05, speed=25.0)])
def test_compiled_equals_casadi(formulation, point):
    """The same node kernels: compiled (long-double rows, banded LU, tc_ring.c) against in
    process (CasADi map + Newton in double).  They agree to the double solve's round-off floor:
    the 7-point stencil (9) has cond(J) ~ 2e10 at 320 intervals and rows that cancel to
    O(h^6) of their terms, so a double solve of the same rows is good to ~5e-8 relative on v
    (measured 0.6-5.5e-8), and the out-of-plane solve on top of it amplifies that by up to ~10
    in u, phi, T, M (measured <= 4.2e-7).  1e-6 is that floor with a margin, far below the
    discretisation error (~1e-3 at 320 intervals)."""
    c = tc.solve_ring(TIRE, **point, formulation=formulation)
    p = tc.solve_ring(TIRE, **point, formulation=formulation, backend="casadi")
    assert c.backend == "compiled" and p.backend == "casadi"
    for f in ("v", "u", "phi"):
        a, b = getattr(c, f), getattr(p, f)
        assert np.max(np.abs(a - b)) <= 1e-6 * np.max(np.abs(b)), f
    for q in QUANTITIES:
        assert getattr(c, q) == pytest.approx(getattr(p, q), rel=1e-6, abs=1e-12), q


def test_camber_mirror():
    """camber -> -camber flips u, phi, T, M; the in-plane ring does not see camber."""
    s = tc.solve_ring(TIRE, **POINT)
    m = tc.solve_ring(TIRE, **{**POINT, "camber": -POINT["camber"]})
    # Tolerance: the compiled rows are solved to the long-double floor; T, M of two solves
    # agree to ~1e-11 relative (measured by finite differences in theta0); 1e-9 keeps a margin.
    tol = 1e-9
    for f, sign in (("v", 1), ("u", -1), ("phi", -1), ("w", 1)):
        ref = getattr(s, f)
        np.testing.assert_allclose(getattr(m, f), sign * ref, rtol=0, atol=tol * np.max(np.abs(ref)))
    assert m.torque == pytest.approx(-s.torque, rel=tol)
    assert m.moment == pytest.approx(-s.moment, rel=tol)
    z = tc.solve_ring(TIRE, **{**POINT, "camber": 0.0})
    assert np.max(np.abs(z.u)) < 1e-14 and abs(z.torque) < 1e-9


def test_contact_end_conditions_hold():
    """The returned shape meets (20), (21) and the consistent slope condition."""
    s = tc.solve_ring(TIRE, **POINT)
    al, t0, a = POINT["camber"], POINT["theta0"], TIRE.a
    assert s.phi[0] == pytest.approx(-al, rel=1e-12)
    assert s.u[0] == pytest.approx((a * (1 - math.cos(t0)) + s.zeta) * math.tan(al), rel=1e-10)
    assert s.zeta == pytest.approx(s.v[0] * math.sin(t0) + s.w[0] * math.cos(t0), rel=1e-12)
    assert abs(s.v[-1]) == 0.0  # apex: v odd about pi


def test_softening_spring_matters():
    """The nonlinear K_r(xi) (section 3) softens: larger elastic displacement than linear."""
    soft = tc.solve_ring(TIRE, **POINT, backend="casadi")
    lin = tc.solve_ring(TIRE.replace(kappa_r=0.0), **POINT, backend="casadi")
    assert soft.zeta > lin.zeta * 1.01
    assert np.max(soft.w) > 0  # inward deflection near the contact end


def test_speed_stiffens_slightly():
    """Conclusion 1 of the paper in the free belt: zeta falls slightly with speed."""
    z = [tc.solve_ring(TIRE, 0.25, 0.0, v / 3.6).zeta for v in (0, 30, 60, 90)]
    assert all(b < a for a, b in zip(z, z[1:]))
    assert (z[0] - z[-1]) / z[0] < 0.1


# ---------------------------------------------------------------- critical speed
def _roots(tire, speed):
    a, b, D = tire.a, tire.b, tire.D_x
    nbar, mbar = tire.N_y * a**2 * b / D, tire.rho * a**2 * b * speed**2 / D
    A = [1, 2 - nbar + mbar, 1 + tire.K_r0 * a**4 / D - nbar + 2 * mbar, mbar - tire.K_t * a**4 / D]
    return np.roots(A)  # lambda = s^2 of eq (1)


def _has_standing_wave(lams):
    """A real lambda <= 0 gives s on the imaginary axis: a non-decaying wave."""
    return any(abs(lam.imag) < 1e-9 * abs(lam) and lam.real <= 0 for lam in lams)


def test_critical_speed_is_standing_wave_onset():
    vc = tc.critical_speed(TIRE)
    assert 30 < vc < 120  # m/s: standing waves of passenger tires appear at ~150-300 km/h
    assert not _has_standing_wave(_roots(TIRE, 0.999 * vc))
    assert _has_standing_wave(_roots(TIRE, 1.001 * vc))


def test_speed_past_the_limit_raises():
    """V_max = 0.8 V_c: solved at V_max, SpeedError (naming both speeds) just above it."""
    vc, vmax = tc.critical_speed(TIRE), tc.speed_max(TIRE)
    assert vmax == pytest.approx(0.8 * vc, rel=1e-15)
    tc.solve_ring(TIRE, 0.25, 0.0, vmax)
    with pytest.raises(tc.SpeedError) as e:
        tc.solve_ring(TIRE, 0.25, 0.0, 1.001 * vmax)
    assert isinstance(e.value, ValueError) and "speed" in str(e.value)
    assert f"{vc:.6g}" in str(e.value) and e.value.critical_speed == vc and e.value.speed_max == vmax


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("kw, name", [
    (dict(theta0=0.0), "theta0"), (dict(theta0=-0.1), "theta0"), (dict(theta0=0.6), "theta0"),
    (dict(theta0=float("nan")), "theta0"), (dict(theta0="0.2"), "theta0"),
    (dict(camber=float("nan")), "camber"), (dict(camber=0.2), "camber"),
    (dict(speed=-1.0), "speed"), (dict(speed=float("inf")), "speed"),
    (dict(nodes=5), "nodes"), (dict(nodes=2.5), "nodes"), (dict(nodes=100000), "nodes"),
    (dict(backend="gpu"), "backend"), (dict(formulation="exact"), "formulation"),
])
def test_bad_input_names_argument(kw, name):
    args = {**POINT, **kw}
    with pytest.raises(ValueError) as e:
        tc.solve_ring(TIRE, **args)
    assert isinstance(e.value, tc.InputError) and e.value.argument == name
    assert str(e.value).startswith(name)


def test_bad_tire_argument():
    with pytest.raises(tc.InputError, match="tire"):
        tc.solve_ring({"a": 0.3}, **POINT)


def test_unconverged_is_never_returned(monkeypatch):
    """In process: a tolerance no solve can meet raises; compiled: a C status 1 raises."""
    monkeypatch.setattr(ring, "RESIDUAL_TOL", 0.0)
    with pytest.raises(tc.SolveError, match="residual norm"):
        tc.solve_ring(TIRE, **POINT, backend="casadi")
    real = compiled.ring_solve
    monkeypatch.setattr(compiled, "ring_solve", lambda *a, **k: (1,) + real(*a, **k)[1:])
    with pytest.raises(tc.SolveError, match="residual norm"):
        tc.solve_ring(TIRE, **POINT)


def test_compiled_ring_at_any_node_count():
    """The compiled ring runs at any n (not one generated size): second order in h."""
    tire = TIRE.replace(kappa_r=0.0)
    vals = [tc.solve_ring(tire, **POINT, nodes=n).shear for n in (100, 200, 400)]
    order = math.log2((vals[1] - vals[0]) / (vals[2] - vals[1]))
    assert 1.9 < order < 2.1, vals
