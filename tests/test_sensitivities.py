"""tc.sensitivities (issue 21, item 1) against central differences of solves it did not make.

The derivatives come from the implicit function theorem with CasADi's AD of the solve's
Functions (tirecasadi/sensitivity.py).  The differences here re-solve the perturbed problem:
* every tire parameter and the operating point on the full ring at 120 intervals, by the C's
  coupled Newton on the long-double ring (compiled.solve_full: no ring table to rebuild, the tire
  enters through the ring's Newton solves and the contact rows alike);
* the operating point, one ring parameter and one contact parameter through tc.solve itself
  (the ring table, rebuilt for the perturbed tire), with the peak pressure from the C's exact
  extrema and the ISO view from the Solution.

Steps and tolerances: central differences with a relative step h = 1e-4 have a truncation error
~ (h p)^2 |y'''| / 6, ~1e-8 of |y'| p for these smooth maps, and a noise ~ eps_solve / h with the
solves converged to ~1e-13 relative (Newton, quadratic): ~1e-9.  The derivatives' own error is
the in-process ring's: CasADi evaluates its stencils in double (the C in long double), so its Q is
within ~7e-9 of the C's at 120 intervals and its tire derivatives within ~2e-6 (measured; the
ring's radius a the worst); 3.5e-7 and ~3e-6 at 480 (the table's finest level).  So: 1e-6 of the
entry plus 1e-7 of the output's size per relative change of the parameter where no ring
derivative enters (the operating point: 100x the differences' error), 2e-5 and 2e-6 for the tire
parameters (10x the ring's); where the table's fit enters (a ring parameter through the rebuilt
table: its fit is 1e-6 of Q's scale, tests/test_condensed.py), 1e-4 relative.
"""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, layout, sensitivity as sens
from tirecasadi.errors import InputError

TIRE = tc.load_tire()
OP = (4000.0, math.radians(2), 10 / 3.6)
N = 120                      # the full ring's intervals for the difference checks
H = 1e-4                     # the relative step
OUT = list(sens.OUTPUT_NAMES[:-1])   # (the peak: through tc.solve, below)


def _outputs_full(tire_vector, op, z0):
    """The outputs (but the peak) of a solve on the full long-double ring at N intervals (C)."""
    P = np.array(layout.param_vector(tire_vector, op, layout.READINGS["consistent"]))
    st, z, rn, _, Q = compiled.solve_full(0, tire_vector, op, N, 1, z0=z0, tol=1e-13)
    assert st == compiled.CONVERGED and rn < 1e-12
    return np.asarray(sens._contact_parts("consistent")(z, P, Q)[3], float).ravel()


@pytest.fixture(scope="module")
def full():
    return sens.sensitivities(TIRE, *OP, basis="paper", ring="full", nodes=N)


def _check(name, fd, s, y, p, rtol=1e-6):
    """fd against s entry by entry: rtol of the entry plus rtol / 10 |y| / |p| (see the module)."""
    tol = rtol * np.abs(s) + rtol / 10 * np.abs(y) / max(abs(p), 1e-300)
    bad = np.flatnonzero(~(np.abs(fd - s) <= tol))
    assert not bad.size, (name, [(OUT[i], fd[i], s[i]) for i in bad])


@pytest.mark.parametrize("name", layout.TIRE_NAMES)
def test_every_tire_parameter_against_central_differences(full, name):
    """d(outputs)/d(tire parameter) on the full ring; a derived parameter's sources move it too
    (Tire.replace applies the rule), its own column sets it as an override (as Tire.replace)."""
    sol = full.solution
    v = getattr(TIRE, name)
    h = H * abs(v)
    plus, minus = (TIRE.replace(**{name: v + d}).vector() for d in (h, -h))
    fd = (_outputs_full(plus, OP, sol.z) - _outputs_full(minus, OP, sol.z)) / (2 * h)
    s = np.array([full[o, name] for o in OUT])
    y = _outputs_full(TIRE.vector(), OP, sol.z)
    _check(name, fd, s, y, v, rtol=2e-5)


@pytest.mark.parametrize("name", ["load", "camber", "speed"])
def test_the_operating_point_against_central_differences(full, name):
    sol = full.solution
    i = layout.OP_NAMES.index(name)
    h = H * abs(OP[i])
    ops = [list(OP), list(OP)]
    ops[0][i] += h
    ops[1][i] -= h
    fd = (_outputs_full(TIRE.vector(), ops[0], sol.z) - _outputs_full(TIRE.vector(), ops[1], sol.z)) / (2 * h)
    s = np.array([full[o, name] for o in OUT])
    _check(name, fd, s, _outputs_full(TIRE.vector(), OP, sol.z), OP[i])
    if name == "camber":
        assert np.array_equal(np.array([full[o, "inclination"] for o in OUT]), -s)


def test_the_outputs_are_the_solutions():
    """The differentiated outputs at the solution are the Solution's own: its report, ISO view,
    contact length and area, the pressure moments; the peak the C's exact one."""
    S = sens.sensitivities(TIRE, *OP, basis="paper")
    sol = S.solution
    y = dict(zip(OUT, sens._contact_parts("consistent")(sol.z, sol.params,
                                                        sens._ring_derivatives(sol, 1)[0])[3].full().ravel()))
    for k in layout.REPORT_NAMES:
        assert y[k] == pytest.approx(getattr(sol, k), rel=1e-12, abs=1e-300), k
    iso = sol.iso
    for k, v in (("iso_Fz", iso.Fz), ("iso_Fy", iso.Fy), ("iso_Mx", iso.Mx), ("iso_My", iso.My),
                 ("iso_inclination", iso.inclination), ("iso_contact_length", iso.contact_length),
                 ("iso_contact_width", iso.contact_width), ("iso_contact_area", iso.contact_area),
                 ("iso_center_of_pressure_x", iso.center_of_pressure[0]),
                 ("iso_center_of_pressure_y", iso.center_of_pressure[1])):
        assert y[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k
    assert S.notes["peak_value"] == pytest.approx(sol.peak_pressure, rel=1e-7)


def _solve_outputs(tire, W, al, V):
    s = tc.solve(tire, W, al, V, basis="paper")
    iso = s.iso
    return np.array([s.theta0, s.omega2, s.deflection, s.camber_thrust, iso.Mx, iso.My, s.peak_pressure])


_SOLVE_OUT = ["theta0", "omega2", "deflection", "camber_thrust", "iso_Mx", "iso_My", "peak_pressure"]


@pytest.mark.parametrize("name", ["load", "camber", "inclination", "speed", "K_m", "K_r0"])
def test_through_tc_solve_with_the_table(name):
    """The default ring (the table): the operating point, a contact parameter (K_m) and a ring
    parameter (K_r0, the table rebuilt for each step) against differences of tc.solve, the peak
    pressure from the C's exact extrema.  K_r0 moves the table: its fit's error enters the
    difference (1e-6 of Q's scale), so 1e-4 relative there."""
    S = sens.sensitivities(TIRE, *OP, basis="paper")
    s = np.array([S[o, name] for o in _SOLVE_OUT])
    W, al, V = OP
    if name in ("load", "camber", "speed", "inclination"):
        i = {"load": 0, "camber": 1, "inclination": 1, "speed": 2}[name]
        h = H * abs(OP[i])
        sign = -1.0 if name == "inclination" else 1.0
        ops = [list(OP), list(OP)]
        ops[0][i] += sign * h
        ops[1][i] -= sign * h
        fd = (_solve_outputs(TIRE, *ops[0]) - _solve_outputs(TIRE, *ops[1])) / (2 * h)
        p = OP[i]
        rtol = 1e-6
    else:
        v = getattr(TIRE, name)
        h = H * v
        fd = (_solve_outputs(TIRE.replace(**{name: v + h}), W, al, V)
              - _solve_outputs(TIRE.replace(**{name: v - h}), W, al, V)) / (2 * h)
        p = v
        rtol = 1e-6 if name == "K_m" else 1e-4
    y = _solve_outputs(TIRE, W, al, V)
    tol = rtol * np.abs(s) + rtol / 10 * np.abs(y) / abs(p)
    bad = np.flatnonzero(~(np.abs(fd - s) <= tol))
    assert not bad.size, (name, [(_SOLVE_OUT[i], fd[i], s[i]) for i in bad])


def test_the_pressure_map_sensitivity_at_points():
    """S.pressure(x, y, p) against differences of the map at fixed points (inside, where q > 0),
    and 0 outside the patch."""
    S = sens.sensitivities(TIRE, *OP, basis="paper")
    sol = S.solution
    x = np.array([-0.04, 0.0, 0.03, 0.05, 0.2])
    y = np.array([0.02, -0.05, 0.0, 0.03, 0.0])
    q = sol.pressure(x, y)
    assert np.all(q[:4] > 0) and q[4] == 0
    for name in ("load", "camber", "K_m", "D_xx"):
        d = S.pressure(x, y, name)
        if name in ("load", "camber"):
            i = {"load": 0, "camber": 1}[name]
            h = H * OP[i]
            ops = [list(OP), list(OP)]
            ops[0][i] += h
            ops[1][i] -= h
            fd = (tc.solve(TIRE, *ops[0], basis="paper").pressure(x, y)
                  - tc.solve(TIRE, *ops[1], basis="paper").pressure(x, y)) / (2 * h)
            p = OP[i]
        else:
            v = getattr(TIRE, name)
            h = H * v
            fd = (tc.solve(TIRE.replace(**{name: v + h}), *OP, basis="paper").pressure(x, y)
                  - tc.solve(TIRE.replace(**{name: v - h}), *OP, basis="paper").pressure(x, y)) / (2 * h)
            p = v
        assert d[4] == 0
        np.testing.assert_allclose(d[:4], fd[:4], rtol=1e-6, atol=1e-7 * np.max(q) / abs(p), err_msg=name)
    every = S.pressure(x, y)           # all the parameters at once, along a last axis
    assert every.shape == (5, len(S.parameters))
    for j, name in enumerate(S.parameters):
        # the same sums in another order (a matrix product): round-off, with the terms' cancellation
        np.testing.assert_allclose(every[:, j], S.pressure(x, y, name), rtol=1e-12, atol=1e-12 * np.max(np.abs(every)))


def test_a_tied_peak_has_no_derivative():
    """At 0 deg and standing the paper scheme's peak sits on both edges alike: its camber
    derivative does not exist (the two edges' derivatives have opposite signs): NaN, said in notes;
    the load's exists (the same at both)."""
    S = sens.sensitivities(TIRE, 4000.0, 0.0, 0.0, basis="paper")
    assert math.isnan(S["peak_pressure", "camber"]) and "peak_pressure" in S.notes
    assert math.isfinite(S["peak_pressure", "load"])


def test_bad_input_is_named():
    for kw, arg in (({"wrt": ["K_x"]}, "wrt"), ({"wrt": "nope"}, "wrt"), ({"wrt": []}, "wrt"),
                    ({"wrt": ["load", "load"]}, "wrt"), ({"backend": "reference"}, "backend")):
        with pytest.raises(InputError) as e:
            sens.sensitivities(TIRE, *OP, basis="paper", **kw)
        assert e.value.argument == arg
    S = sens.sensitivities(TIRE, *OP, basis="paper", wrt=["load", "K_m"])
    assert S.parameters == ("load", "K_m")
    with pytest.raises(InputError) as e:
        S["theta0", "K_t"]
    assert e.value.argument == "parameter"
    with pytest.raises(InputError) as e:
        S["nope", "load"]
    assert e.value.argument == "output"
    with pytest.raises(InputError) as e:
        S.units("thet0", "load")
    assert e.value.argument == "output"


def test_many_and_pandas():
    """sensitivities_many is the points one by one; to_pandas has the matrix and its units."""
    many = sens.sensitivities_many(TIRE, [3500.0, 4500.0], OP[1], OP[2], basis="paper", wrt=["load", "a"])
    for W, S in zip((3500.0, 4500.0), many):
        one = sens.sensitivities(TIRE, W, OP[1], OP[2], basis="paper", wrt=["load", "a"])
        assert np.array_equal(S.matrix, one.matrix, equal_nan=True)
    df = many[0].to_pandas()
    assert df.loc["theta0", "load"] == many[0]["theta0", "load"]
    assert df.attrs["units"][("theta0", "load")] == "(rad) / (N)"


def test_a_subset_is_the_full_ones_columns():
    """wrt=[...] gives the full call's columns, each parameter alone and in groups (the ring's tire
    derivatives are skipped where no column asked for needs them: K_m, the operating point; not
    where a derived source reaches the ring: E_c moves D_z); the ring's structural dependence is
    the one its derivatives show."""
    full = sens.sensitivities(TIRE, *OP, basis="paper")
    for wrt in [[n] for n in sens.PARAMETER_NAMES] + [["K_m", "load", "inclination"], ["E_c", "G"], ["K_t", "K_m"]]:
        sub = sens.sensitivities(TIRE, *OP, basis="paper", wrt=wrt)
        cols = [full.parameters.index(n) for n in wrt]
        np.testing.assert_array_equal(sub.matrix, full.matrix[:, cols], err_msg=str(wrt))
    mask = sens._RING_MASK
    _, J = sens.ring_response_derivatives("consistent", "continuity", 0.2, 2.0, np.array(TIRE.vector()),
                                          layout.TABLE_NODES, 1)
    np.testing.assert_array_equal(mask, np.any(J[:, 2:] != 0, axis=0))


def test_many_names_a_failing_point_and_keeps_the_others():
    """A point outside the envelope fails alone: the error names it, carries the others' results;
    an array of inclinations is the cambers' (a review found it refused)."""
    with pytest.raises(InputError) as e:
        sens.sensitivities_many(TIRE, [4000.0, 300.0, 3500.0], OP[1], OP[2], basis="paper", wrt=["load"])
    assert e.value.argument == "load" and str(e.value).startswith("point 1 (load 300 N")
    assert [r is None for r in e.value.results] == [False, True, False] and list(e.value.failures) == [1]
    a = sens.sensitivities_many(TIRE, 4000.0, speed=OP[2], inclination=-np.array([0.01, 0.02]), basis="paper",
                                wrt=["load"])
    b = sens.sensitivities_many(TIRE, 4000.0, np.array([0.01, 0.02]), OP[2], basis="paper", wrt=["load"])
    assert all(np.array_equal(x.matrix, y.matrix, equal_nan=True) for x, y in zip(a, b))


def test_peak_false_skips_the_peak_only():
    """peak=False: the peak's row NaN, every other the same."""
    a = sens.sensitivities(TIRE, *OP, basis="paper", wrt=["load", "K_m"])
    b = sens.sensitivities(TIRE, *OP, basis="paper", wrt=["load", "K_m"], peak=False)
    i = a.outputs.index("peak_pressure")
    assert np.all(np.isnan(b.matrix[i])) and np.all(np.isfinite(a.matrix[i]))
    np.testing.assert_array_equal(np.delete(a.matrix, i, 0), np.delete(b.matrix, i, 0))
    with pytest.raises(InputError) as e:
        sens.sensitivities(TIRE, *OP, basis="paper", peak="no")
    assert e.value.argument == "peak"
