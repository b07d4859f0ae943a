"""The two switchable readings (docs/model.md, "Readings"): the number of contact ends whose
torque T enters (60), and the ring's third end condition (the slope condition or the shear
condition (22)).  Every variant runs on every path (the table, the full ring, C and in
process) and agrees between them; the shear condition's pole is kept out of the table."""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed, layout
from tirecasadi.errors import InputError

TIRE = tc.load_tire()
AL, V = math.radians(2), 10 / 3.6


@pytest.mark.parametrize("formulation", layout.FORMULATIONS)
@pytest.mark.parametrize("end", layout.END_CONDITIONS)
def test_table_of_each_end_condition_matches_the_full_ring(formulation, end):
    """tc_prepare's table against the full ring (Richardson 120/240/480, as the table's nodes)
    at theta0 = 0.2126: the fit's error, 1e-7 (tests/test_condensed.py), with 10x margin."""
    r = layout.readings(formulation, None, end)
    prep = condensed.prepared(TIRE, formulation, r)
    st, Q, _ = compiled.ring_response(prep, 0.2126, V)
    assert st == compiled.CONVERGED
    code = layout.variant_code(formulation, r)
    st, Qf, _ = compiled.ring_response_full(code, TIRE.vector(), 0.2126, V, layout.TABLE_NODES, layout.TABLE_LEVELS)
    assert st == compiled.CONVERGED
    scale = np.max(np.abs(Qf))
    np.testing.assert_allclose(Q, Qf, rtol=0, atol=1e-6 * scale)


def test_the_shear_conditions_pole_fails_the_table_check():
    """With (22) and the printed (6) (the paper formulation) the ring's response has a pole near
    theta0 = 0.08 (it changes sign through infinity): a table over [0.02, 0.5] cannot follow it,
    and tc_prepare says so.  With the derived (6) (consistent) the same end condition has none."""
    v = np.array(TIRE.vector())
    dom = condensed.domain(v, "paper", "shear")
    code = layout.variant_code("paper", layout.readings("paper"))
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.CONVERGED
    dom[0] = layout.THETA0_MIN
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.NOT_CONVERGED
    code = layout.variant_code("consistent", layout.readings("consistent", None, "shear"))
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.CONVERGED


@pytest.mark.parametrize("ends,end", [(1, "slope"), (2, "shear"), (1, "shear")])
def test_variants_agree_between_c_and_in_process(ends, end):
    """The compiled driver (variant code) and CasADi's Newton (readings in p, kernels by name)
    reach the same root: 1e-9, the table tolerance's margin over conditioning (test_solve.py)."""
    c = tc.solve(TIRE, 4000.0, AL, V, torque_ends=ends, end_condition=end, basis="paper")
    p = tc.solve(TIRE, 4000.0, AL, V, torque_ends=ends, end_condition=end, backend="casadi", basis="paper")
    assert c.readings == p.readings == {"torque_ends": ends, "end_condition": end}
    np.testing.assert_allclose(c.z, p.z, rtol=1e-9, atol=1e-9)


def test_full_ring_with_the_shear_condition_matches_the_table():
    """ring='full' with (22) (Richardson, as the table's nodes) against the table: 1e-6 on z."""
    t = tc.solve(TIRE, 4000.0, AL, V, end_condition="shear", basis="paper")
    f = tc.solve(TIRE, 4000.0, AL, V, end_condition="shear", ring="full", nodes=120, extrapolate=True, basis="paper")
    np.testing.assert_allclose(t.z, f.z, rtol=1e-6, atol=1e-8)


def test_torque_count_enters_only_the_moment_balance():
    """torque_ends moves omega2 (the tilt that (60) balances) and, with the clamped ends, leaves
    theta0, which (57) fixes alone, and Q_x (35), which depends on theta0 and camber only.  With the
    junction ends (60) sets the end section's tilt psi, which enters (57) through the springs: both
    move."""
    two, one = (tc.solve(TIRE, 4000.0, AL, V, torque_ends=k, ends="clamped") for k in (2, 1))
    assert two.theta0 == one.theta0 and two.camber_thrust == one.camber_thrust
    # the second end's T (14.5 N m here, continuity condition) tilts the patch further the same
    # way: |omega2| 0.0095 against 0.0064 (x1.49; x1.6 with the earlier slope reading, T = 19 N m).
    # A quarter: far above the Newton tolerance, and it fails if T did not enter (60).
    assert two.omega2 * one.omega2 > 0 and abs(two.omega2) > 1.25 * abs(one.omega2)
    assert two.ring_end.torque == one.ring_end.torque
    two, one = (tc.solve(TIRE, 4000.0, AL, V, torque_ends=k) for k in (2, 1))
    psi = [s.belt.u[2 * s.basis[0] * s.basis[1] + 1] for s in (two, one)]
    assert psi[0] * psi[1] > 0 and abs(psi[0]) > 1.1 * abs(psi[1]) and two.theta0 != one.theta0


def test_paper_formulation_defaults_and_switches():
    p = tc.solve(TIRE, 4000.0, AL, V, formulation="paper")
    assert p.readings == {"torque_ends": 1, "end_condition": "shear"}
    q = tc.solve(TIRE, 4000.0, AL, V, formulation="paper", torque_ends=2, end_condition="slope")
    assert q.omega2 != p.omega2


@pytest.mark.parametrize("kw", [{"torque_ends": 3}, {"torque_ends": True}, {"torque_ends": "2"},
                                {"end_condition": "(22)"}, {"end_condition": None, "torque_ends": 0}])
def test_bad_readings_are_named(kw):
    name = "torque_ends" if "torque_ends" in kw and kw["torque_ends"] is not None else "end_condition"
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, 4000.0, AL, V, **kw)
    assert e.value.argument == name


def test_shear_condition_range_is_named():
    """With (22) the table starts at THETA0_MIN_SHEAR (above the pole): a load whose theta0 lies
    below it is an InputError naming the load, not a SolveError."""
    for W in (1000.0, 2000.0):
        with pytest.raises(InputError) as e:
            tc.solve(TIRE, W, 0.0, 0.0, formulation="paper")
        assert e.value.argument == "load"
    assert tc.solve(TIRE, 3500.0, 0.0, 0.0, formulation="paper").theta0 > layout.CONSTANTS["THETA0_MIN_SHEAR"]


def test_the_variant_table_is_one_for_python_and_c():
    """The variant codes' readings exist once (derive/layout.py variant_table), rendered for Python
    (layout.VARIANTS) and C (TC_VARIANT_*_OF): every code below 64 decodes alike in both, every
    reading set has one code, and the bit layout the table was built from holds for it
    (formulation code in VARIANT_BASE, the torque flag, 1 + the end condition in VARIANT_END)."""
    C = layout.CONSTANTS
    lib = compiled.clib()
    seen = set()
    for code in range(64):
        v = layout.VARIANTS.get(code)
        end_c = lib.tc_end_condition(code)
        if v is None:
            assert end_c == -1, code
            continue
        f, torque, end = v
        assert end_c == layout.END_CONDITIONS.index(end), code
        assert code & C["VARIANT_BASE"] == layout.FORMULATION_CODE[f]
        own = layout.READINGS[f]
        assert bool(code & C["VARIANT_TORQUE"]) == (torque != own["torque_ends"])
        field = (code & C["VARIANT_END"]) >> C["VARIANT_END_SHIFT"]
        assert field == 0 and end == own["end_condition"] or field == 1 + layout.END_CONDITIONS.index(end)
        canonical = layout.variant_code(f, {"torque_ends": torque, "end_condition": end})
        assert layout.readings_of_code(canonical) == (f, {"torque_ends": torque, "end_condition": end})
        seen.add(canonical)
    n_ends = {r["torque_ends"] for r in layout.READINGS.values()}
    assert len(seen) == len(layout.FORMULATIONS) * len(n_ends) * len(layout.END_CONDITIONS)
    assert lib.tc_end_condition(-1) == -1 and lib.tc_end_condition(64) == -1
    # a table's variant drops the torque reading only
    for code in seen:
        f, _, end = layout.VARIANTS[code]
        assert layout.VARIANTS[layout.table_code(code)] == (f, layout.READINGS[f]["torque_ends"], end)
