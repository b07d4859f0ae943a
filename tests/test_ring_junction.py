"""The free ring's response to the junction's end rotation and end moment (12), (13) (docs/model.md,
"The contact belt's ends": the consistent junction gives the ring the contact belt's end slope
and moment in place of the paper's flat, moment-free end).

* against the closed form (tests/closed_form_ring.py, the continuous problem with linear springs,
  solved by characteristic roots): the finite-difference ring with a given (rot, m) converges to
  it as at (0, 0);
* the tangents dQ/d(rot, m) that tc_ring_solve returns (implicit function theorem on its own
  factorisations) against central differences of the ring, both formulations, nonlinear springs;
* (rot, m) = (0, 0) is the paper's rows, bit for bit.
"""
import math

import numpy as np
import pytest

import closed_form_ring as cf
import tirecasadi as tc
from tirecasadi import compiled, layout

THETA0, SPEED = 0.2, 60 / 3.6
JUNCTIONS = [(0.03, 0.0), (0.0, -2.0), (0.03, -2.0)]   # rad, N m: the sizes of the 1-D study's junction


def _closed(tire, rot, m):
    a, b, Dx = tire.a, tire.b, tire.D_x
    nbar = tire.N_y * a**2 * b / Dx
    mbar = tire.rho * a**2 * b * SPEED**2 / Dx
    A1, A2, A3 = 2 - nbar + mbar, 1 + tire.K_r0 * a**4 / Dx - nbar + 2 * mbar, mbar - tire.K_t * a**4 / Dx  # (3)
    ip = cf.inplane(A1, A2, A3, THETA0, rot=rot, moment=m * a / Dx)
    return np.array([a * ip.zeta, Dx / a**2 * float(ip.v(THETA0, 4) + ip.v(THETA0, 2))])


def _richardson(tire, end):
    q = {n: compiled.ring_solve(layout.FORMULATION_CODE["consistent"], tire.vector(), THETA0, SPEED, n, 0.0,
                                end=end)[2][:2] for n in (160, 320)}
    return (4 * q[320] - q[160]) / 3


@pytest.mark.parametrize("end", JUNCTIONS)
def test_end_rotation_and_moment_match_the_closed_form(end):
    tire = tc.load_tire().replace(kappa_r=0.0)
    exact, exact0 = _closed(tire, *end), _closed(tire, 0.0, 0.0)
    got, got0 = _richardson(tire, end), _richardson(tire, (0.0, 0.0))
    # Richardson over 160/320 intervals leaves the h^4 term: 2e-5 (zeta) and 7e-5 (F) of the
    # value, measured, the same with and without the junction; 2e-4 bounds it
    assert np.all(np.abs(got - exact) <= 2e-4 * np.abs(exact)), (end, got, exact)
    # the junction's own effect (the change from (0, 0)), where the common discretisation error
    # cancels: within 1e-3 of the change (a sign or a factor a wrong would be 100 %)
    assert np.all(np.abs((got - got0) - (exact - exact0)) <= 1e-3 * np.abs(exact - exact0)), (end, got - got0,
                                                                                           exact - exact0)


@pytest.mark.parametrize("formulation", ["consistent", "paper"])
@pytest.mark.parametrize("theta0, speed", [(0.12, 0.0), (0.25, 20.0)])
def test_end_tangents_match_central_differences(formulation, theta0, speed):
    t = tc.load_tire().vector()
    f = layout.FORMULATION_CODE[formulation]
    n = 240
    out = compiled.ring_solve(f, t, theta0, speed, n, math.radians(1.0), end=(0.0, 0.0), end_tangents=True)
    assert out[0] == 0
    dQe = out[5]
    for e, eps in ((0, 1e-4), (1, 1e-2)):      # rad, N m: ~1e-3 of theta0, of D_x/a
        step = np.zeros(2)
        step[e] = eps
        qp = compiled.ring_solve(f, t, theta0, speed, n, 0.0, end=step)[2]
        qm = compiled.ring_solve(f, t, theta0, speed, n, 0.0, end=-step)[2]
        fd = (qp - qm) / (2 * eps)
        # central differences: truncation eps^2 Q'''/6, measured ~3e-7 of the derivative (the
        # springs' tanh); the solves' round-off ~1e-13 Q / eps ~ 1e-9: 3e-6 bounds both for the
        # in-plane (zeta, F).  The out-of-plane columns (T, M) come from one double solve with the
        # factored B, unrefined (as dQ/dtheta0): at theta0 = 0.12 the paper's B limits them to
        # 3.5e-6, the same for eps from 2.5e-5 to 4e-4 (measured): cond(B) eps_double; 2e-5 there
        tol = np.where(np.arange(layout.N_Q) < 2, 3e-6, 2e-5)
        assert np.all(np.abs(fd - dQe[e]) <= tol * np.abs(fd) + 1e-9 * np.abs(qp)), (e, fd, dQe[e])


def test_zero_junction_is_the_papers_rows():
    t = tc.load_tire().vector()
    for f in layout.FORMULATION_CODE.values():
        a = compiled.ring_solve(f, t, 0.2, 10.0, 120, 0.02)
        b = compiled.ring_solve(f, t, 0.2, 10.0, 120, 0.02, end=(0.0, 0.0), end_tangents=True)
        for x, y in zip(a[1:4], b[1:4]):
            assert np.array_equal(x, y)
