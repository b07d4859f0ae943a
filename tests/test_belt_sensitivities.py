"""tc.sensitivities of the weak-form contact belt (the default solve; issue 21) against central
differences of tc.solve, which they did not make.

The derivatives: the implicit function theorem on the belt's rows with their partial derivatives
from the belt's own C over dual numbers (tirecasadi/csrc/tc_belt_tangent.cpp), the outer unknowns
(theta0 from (57), the junction's end) closed in tirecasadi/belt_sensitivity.py.

Steps and tolerances.  The error measure is natural: |exact - difference| p / |y| (p the
parameter's size, y the output's), the error of the output's change per relative change of the
parameter.  Central differences with the relative step h = 1e-4 carry a truncation error ~h^2 ~1e-8
and a noise ~ the solve's own (the junction's rows at 1e-10, the belt's at the round-off) over h,
~1e-6 at most: the bound 1e-6 (measured: worst 3e-8 for the contact parameters and the operating
point).  A ring parameter changes the ring table, rebuilt for each perturbed tire: the table's
junction tangents carry their solve's noise (~1e-6 relative: tc_ring.c tangent_solve), which a
difference over h amplifies (measured: 1e-2 at h = 1e-4, 1e-3 at 1e-3, 1e-4 at 1e-2), and its fit
in theta0 differs from the full ring at theta0 by ~2e-5; so h = 1e-2 there (truncation ~1e-4) and
the bound 2e-3.  Outputs that are constants of the model (the junction's omega1, omega2 = 0; W_q = W
identically by row (56)) have a zero derivative, checked against the scale of the load's.
"""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import belt_sensitivity as bs, compiled, condensed, iso, layout, sensitivity as sens

TIRE = tc.load_tire()
OP = (4000.0, math.radians(1.7), 10.0)
H = 1e-4
SCALARS = [o for o in layout.REPORT_NAMES if not (o[0] == "a" and o[1:].isdigit())]
OUTS = SCALARS + ["W_q", "M_q", "Y_q"] + ["iso_" + k for k in iso.UNITS] + ["peak_pressure"]
OUTS = [o for o in OUTS if o in sens.OUTPUT_NAMES or o.startswith("iso_")]
OUTS = [o for o in sens.OUTPUT_NAMES if o in OUTS]          # (the Sensitivities' order)


def _values(sol):
    """The outputs of a weak-form Solution, as a user reads them (the peak: the map's polished maximum)."""
    v = dict(sol.report)
    v.update(zip(("W_q", "M_q", "Y_q"), sol.belt.moments()))
    v.update({"iso_" + k: x for k, x in iso.flat(sol.iso).items()})
    v["peak_pressure"] = bs.peak_point(bs.BeltPoint(sol))[0]
    return np.array([v[o] for o in OUTS], float)


def _scale(name, value=None):
    """The parameter's natural size: the operating point's typical values, a tire parameter's own."""
    op = {"load": OP[0], "camber": 0.05, "inclination": 0.05, "speed": 10.0}
    return op[name] if name in op else abs(value)


def _check(S, name, solve, h, bound, base):
    """S's column name against the central difference of solve(+-h) (natural error below bound)."""
    fd = (_values(solve(h)) - _values(solve(-h))) / (2 * h)
    an = np.array([S[o, name] for o in OUTS])
    p = _scale(name, getattr(TIRE, name, None) if name in layout.TIRE_NAMES else None)
    # a constant output (|y| ~ 0 or W_q): the scale of W instead
    y = np.where(np.abs(base) > 1e-12 * OP[0], np.abs(base), OP[0])
    err = np.abs(an - fd) * p / y
    bad = [(OUTS[i], an[i], fd[i], err[i]) for i in np.flatnonzero(~(err <= bound))]
    assert not bad, (name, bad)


@pytest.fixture(scope="module")
def default():
    names = ["load", "camber", "inclination", "speed", "K_m", "C_m", "D_xx", "D_yy", "D_xy", "D_ss", "G", "H"]
    S = sens.sensitivities(TIRE, *OP, wrt=names)
    assert S.solution.belt is not None and S.solution.ends == "junction"
    return S, _values(S.solution)


@pytest.mark.parametrize("name", ["load", "camber", "inclination", "speed"])
def test_the_operating_point_of_the_default_solve(default, name):
    S, base = default
    W, al, V = OP
    step = {"load": H * W, "camber": H / 10, "inclination": H / 10, "speed": H * V}[name]

    def solve(h):
        if name == "inclination":
            return tc.solve(TIRE, W, inclination=-al + h, speed=V)
        return tc.solve(TIRE, *[v + (h if k == name else 0.0) for k, v in zip(("load", "camber", "speed"), OP)])
    _check(S, name, solve, step, 1e-6, base)


@pytest.mark.parametrize("name", ["K_m", "C_m", "D_xx", "D_yy", "D_xy", "D_ss", "G", "H"])
def test_the_contact_parameters_of_the_default_solve(default, name):
    """The contact belt's and the tread's parameters (a derived one, D_xy, as an override)."""
    S, base = default
    v = getattr(TIRE, name)
    _check(S, name, lambda h: tc.solve(TIRE.replace(**{name: v + h}), *OP), H * v, 1e-6, base)


@pytest.mark.parametrize("name", ["K_r0", "r_C"])
def test_a_ring_parameter_through_the_rebuilt_table(name):
    """A ring parameter: the full ring's tire derivatives with the junction's tangents (see the module
    for the step and the bound: the table's own noise)."""
    S = sens.sensitivities(TIRE, *OP, wrt=[name])
    v = getattr(TIRE, name)
    _check(S, name, lambda h: tc.solve(TIRE.replace(**{name: v + h}), *OP), 1e-2 * v, 2e-3, _values(S.solution))


@pytest.mark.parametrize("options", [{"ends": "clamped"}, {"ends": "clamped", "foundation": "bilateral"},
                                     {"foundation": "bilateral"}])
def test_the_other_ends_and_foundations(options):
    """The clamped ends (theta0 from (57) alone, the report of the standard plane) and the bilateral
    foundation (no contact line)."""
    names = ["load", "camber", "K_m", "D_xx"]
    S = sens.sensitivities(TIRE, *OP, wrt=names, **options)
    base = _values(S.solution)
    W, al, V = OP
    _check(S, "load", lambda h: tc.solve(TIRE, W + h, al, V, **options), H * W, 1e-6, base)
    _check(S, "camber", lambda h: tc.solve(TIRE, W, al + h, V, **options), H / 10, 1e-6, base)
    for k in ("K_m", "D_xx"):
        v = getattr(TIRE, k)
        _check(S, k, lambda h: tc.solve(TIRE.replace(**{k: v + h}), *OP, **options), H * v, 1e-6, base)


def test_at_zero_camber_and_speed():
    """At camber 0 the junction's tilt psi is 0 and not solved, at speed 0 the odd modes vanish: their
    derivatives need not (the camber thrust's, the fore-aft moment's), and the tangent has them.  The
    junction is even in camber with a kink at 0 (its end sections turn about the leaning edge, which
    changes side): the outputs whose one-sided derivatives differ are NaN, and the differences from
    either side show the kink is there."""
    S = sens.sensitivities(TIRE, 4000.0, 0.0, 0.0, wrt=["camber", "speed", "load"])
    base = _values(S.solution)
    h = 1e-5
    right, left = ((_values(tc.solve(TIRE, 4000.0, s * h, 0.0)) - base) / (s * h) for s in (1, -1))
    an = np.array([S[o, "camber"] for o in OUTS])
    y = np.where(np.abs(base) > 1e-12 * 4000.0, np.abs(base), 4000.0)
    kinked = np.isnan(an)
    assert kinked.any() and "camber" in S.notes
    assert not np.isnan(S["camber_thrust", "camber"]) and not np.isnan(S["iso_Mx", "camber"])
    # one-sided differences: an error ~ h y'' / 2 ~ 1e-5 of the natural scale (0.05 rad)
    err = np.abs(an - 0.5 * (right + left)) * 0.05 / y
    assert np.all(err[~kinked] <= 1e-5), [(o, e) for o, e, k in zip(OUTS, err, kinked) if not k]
    assert np.all(np.abs(right - left)[kinked] * 0.05 / y[kinked] > 1e-4)
    assert abs(S["camber_thrust", "camber"]) > 0 and abs(S["iso_Mx", "camber"]) > 0
    # speed: one-sided from 0 (the map's odd part is linear in V at first order)
    fwd = (_values(tc.solve(TIRE, 4000.0, 0.0, 1e-3)) - base) / 1e-3
    an = np.array([S[o, "speed"] for o in OUTS])
    # the one-sided difference's error ~ h y'' / 2: the even outputs are quadratic in V (y' = 0 at 0);
    # the peak's is NaN: tied maxima (fore and aft) whose speed derivatives differ
    ok = ~np.isnan(an)
    assert np.isnan(S["peak_pressure", "speed"]) and "peak_pressure" in S.notes and ok.sum() == len(OUTS) - 1
    assert np.all(np.abs(an - fwd)[ok] * 10.0 / y[ok] <= 1e-4), [(o, a, f) for o, a, f in zip(OUTS, an, fwd)]
    assert abs(S["Y_q", "speed"]) > 0


def test_the_pressure_map_at_points(default):
    S, _ = default
    sol = S.solution
    x = np.array([0.0, 0.03, -0.05, 0.07, 0.0])
    y = np.array([0.0, 0.02, -0.04, 0.01, 0.2])        # the last outside the patch
    D = S.pressure(x, y)
    assert D.shape == (5, len(S.parameters)) and np.all(D[-1] == 0.0)
    for name in ("load", "K_m", "camber"):
        v = {"load": OP[0], "camber": OP[1]}.get(name, getattr(TIRE, name, 0.0))
        h = H * v if name != "camber" else 1e-5
        if name == "K_m":
            sp, sm = (tc.solve(TIRE.replace(K_m=v + s * h), *OP) for s in (1, -1))
        else:
            sp, sm = (tc.solve(TIRE, *[a + (s * h if k == name else 0.0) for k, a in zip(("load", "camber", "speed"), OP)])
                      for s in (1, -1))
        fd = (sp.pressure(x, y) - sm.pressure(x, y)) / (2 * h)
        an = S.pressure(x, y, name)
        assert np.allclose(an, D[:, S.parameters.index(name)], rtol=0, atol=0)
        # the map's scale (the peak) per relative change of the parameter, 1e-6 as above
        p = _scale(name, v)
        assert np.all(np.abs(an - fd) * p <= 1e-6 * sol.peak_pressure), (name, an, fd)


def test_the_tangent_library_is_sealed():
    """tct_ and tc_sensitivities entry points only (its C-linkage names carry dual types), no undefined symbol but libc's
    and libm's (it reaches nothing of the double library)."""
    import subprocess
    path = compiled.ensure_tangent_library()
    out = subprocess.run(["nm", "-D", "--defined-only", str(path)], capture_output=True, text=True, check=True).stdout
    names = {line.split()[-1] for line in out.splitlines() if line.split()[1:2] == ["T"]}
    assert names and all(n.startswith(("tct_", "tc_sensitivities")) for n in names), names
    und = subprocess.run(["nm", "-D", "--undefined-only", str(path)], capture_output=True, text=True, check=True).stdout
    assert not [line for line in und.splitlines() if "tc_" in line or "tcg_" in line]


@pytest.mark.parametrize("options", [{}, {"ends": "clamped"}, {"foundation": "bilateral"}])
def test_the_c_entry_agrees_with_python(options):
    """tc_sensitivities (csrc/tc_sensitivities.h, for C and FMU users): the same derivatives with its own
    chain in C (Q at (theta0, V) through the table's kernels over duals, (57) and the clamped ends'
    report by their kernels, the outer rows' solve) against Python's (CasADi's AD of the same Functions,
    numpy's solve): equal to 1e-12 (two evaluation orders of the same exact derivative, through the
    outer rows' solve; measured 2e-14).  A direction that moves a ring parameter is refused."""
    names = ["load", "camber", "speed", "K_m", "D_xx", "C_m", "G"]
    S = sens.sensitivities(TIRE, *OP, wrt=names, peak=False, **options)
    sol = S.solution
    dP = sens._parameter_jacobian(sol)[:, [sens.PARAMETER_NAMES.index(n) for n in names]]
    dt, do = dP[: layout.N_TIRE].T, dP[layout.N_TIRE: layout.N_TIRE + 3].T
    st, dr, dm, du = compiled.sensitivities_c(sol.belt.prep, sol.belt.op, sol.basis, sol.belt.code, sol.belt.u, dt, do)
    assert st == compiled.CONVERGED
    for j, n in enumerate(names):
        for i, o in enumerate(layout.REPORT_NAMES):
            if o[0] == "a" and o[1:].isdigit():
                assert math.isnan(dr[j, i])
                continue
            assert dr[j, i] == pytest.approx(S[o, n], rel=1e-12, abs=1e-12 * abs(S.values[o] or 1.0)), (o, n)
        for i, o in enumerate(("W_q", "M_q", "Y_q")):
            assert dm[j, i] == pytest.approx(S[o, n], rel=1e-12, abs=1e-9 * OP[0]), (o, n)
        assert du[j, -1] == pytest.approx(S["theta0", n], rel=1e-12)
    ring = np.zeros((1, layout.N_TIRE))
    ring[0, layout.TIRE_NAMES.index("K_r0")] = 1.0
    st, *_ = compiled.sensitivities_c(sol.belt.prep, sol.belt.op, sol.basis, sol.belt.code, sol.belt.u, ring,
                                      np.zeros((1, 3)))
    assert st == compiled.BAD_INPUT
    paper = condensed.prepared(TIRE, "paper")
    st, *_ = compiled.sensitivities_c(paper, sol.belt.op, sol.basis, sol.belt.code, sol.belt.u, dt, do)
    assert st == compiled.BAD_INPUT


def test_a_term_that_is_zero_keeps_its_derivative():
    """At D_xy = 0 (an override) the junction's anticlastic load -D_xy/a is 0 and the assembly skips it
    (tc_belt.c TC_ZERO), but its derivative along D_xy is not 0: the tangent keeps it.  The derivative
    at 0 equals that at 1e-9 (a change of 1e-9 in D_xy moves the solution by ~1e-14 of itself: 1e-6 is
    the round-off of the two solves' tangents); found by a review (it was 35 % off)."""
    at = [sens.sensitivities(TIRE.replace(D_xy=v), *OP, wrt=["D_xy"], peak=False) for v in (0.0, 1e-9)]
    for o in ("theta0", "deflection", "camber_thrust", "M_q", "Y_q", "moment"):
        assert at[0][o, "D_xy"] == pytest.approx(at[1][o, "D_xy"], rel=1e-6), o


def test_the_c_entry_refuses_a_u_that_is_not_the_solution():
    """tc_sensitivities at an op whose solution u is not (another load's u): TC_BAD_INPUT, not the
    derivatives of a mixed state (the belt's solve at u's contact line and (57) checked there)."""
    sol = tc.solve(TIRE, *OP)
    other = tc.solve(TIRE, OP[0] * 1.05, *OP[1:])
    dt, do = np.zeros((1, layout.N_TIRE)), np.array([[1.0, 0.0, 0.0]])
    st, *_ = compiled.sensitivities_c(sol.belt.prep, sol.belt.op, sol.basis, sol.belt.code, sol.belt.u, dt, do)
    assert st == compiled.CONVERGED
    st, *_ = compiled.sensitivities_c(sol.belt.prep, sol.belt.op, sol.basis, sol.belt.code, other.belt.u, dt, do)
    assert st == compiled.BAD_INPUT
