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
    r = layout.readings(formulation, {"end_condition": end})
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
    dom = condensed.domain(v, "paper", {"end_condition": "shear"})
    code = layout.variant_code("paper", layout.readings("paper"))
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.CONVERGED
    dom[0] = layout.THETA0_MIN
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.NOT_CONVERGED
    code = layout.variant_code("consistent", layout.readings("consistent", {"end_condition": "shear"}))
    st, _ = compiled.prepare(code, v, dom, 2)
    assert st == compiled.CONVERGED


@pytest.mark.parametrize("ends,end", [(1, "slope"), (2, "shear"), (1, "shear")])
def test_variants_agree_between_c_and_in_process(ends, end):
    """The compiled driver (variant code) and CasADi's Newton (readings in p, kernels by name)
    reach the same root: 1e-9, the table tolerance's margin over conditioning (test_solve.py)."""
    c = tc.solve(TIRE, 4000.0, AL, V, torque_ends=ends, end_condition=end, basis="paper")
    p = tc.solve(TIRE, 4000.0, AL, V, torque_ends=ends, end_condition=end, backend="casadi", basis="paper")
    assert c.readings == p.readings == layout.readings("consistent", {"torque_ends": ends, "end_condition": end})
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
    assert {k: p.readings[k] for k in ("torque_ends", "end_condition")} == {"torque_ends": 1, "end_condition": "shear"}
    assert p.readings == layout.READINGS["paper"]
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
    (layout.VARIANTS) and C (TC_VARIANT_*_OF): every code decodes alike in both (the formulation,
    each reading's choice, the values entering the parameter vector), every reading set has one
    code, and the bit layout the table was built from holds for it (the formulation code in
    VARIANT_BASE, then per reading its field: 0 for the formulation's own, else 1 + the index)."""
    import ctypes
    C = layout.CONSTANTS
    lib = compiled.clib()
    names = list(layout.CHOICES)
    params = [n for n, kind, *_ in layout.READING_CHOICES if kind == "param"]
    assert params == list(layout.READING_NAMES)
    shift = C["VARIANT_BASE"].bit_length()
    fields = []
    for n in names:
        bits = len(layout.CHOICES[n]).bit_length()
        fields.append((n, shift, bits))
        shift += bits
    n_codes = 1 << shift
    seen = set()
    for code in range(n_codes + 1):
        v = layout.VARIANTS.get(code)
        choice_c = [lib.tc_variant_choice(code, k) for k in range(len(names))]
        vals = (ctypes.c_double * max(1, len(params)))()
        st = lib.tc_variant_params(code, ctypes.cast(vals, ctypes.c_void_p))
        if v is None:
            assert choice_c == [-1] * len(names) and st == -1 and lib.tc_end_condition(code) == -1, code
            continue
        f, choices = v
        r = dict(zip(names, choices))
        assert choice_c == [layout.CHOICES[n].index(r[n]) for n in names], code
        assert st == 0 and list(vals)[: len(params)] == [float(r[n]) for n in params], code
        assert lib.tc_end_condition(code) == layout.END_CONDITIONS.index(r["end_condition"])
        assert code & C["VARIANT_BASE"] == layout.FORMULATION_CODE[f]
        own = layout.READINGS[f]
        for n, sh, bits in fields:
            field = (code >> sh) & ((1 << bits) - 1)
            assert field == 0 and r[n] == own[n] or field == 1 + layout.CHOICES[n].index(r[n]), (code, n)
        canonical = layout.variant_code(f, r)
        assert layout.readings_of_code(canonical) == (f, r)
        seen.add(canonical)
    expect = len(layout.FORMULATIONS) * math.prod(len(c) for c in layout.CHOICES.values())
    assert len(seen) == expect
    assert lib.tc_variant_choice(0, len(names)) == -1 and lib.tc_variant_choice(0, -1) == -1
    assert lib.tc_end_condition(-1) == -1 and lib.tc_end_condition(n_codes) == -1
    # a table's variant keeps the ring's readings and takes the formulation's own for the rest
    for code in seen:
        f, r = layout.readings_of_code(code)
        ft, rt = layout.readings_of_code(layout.table_code(code))
        assert ft == f and all(rt[n] == (r[n] if kind == "ring" else layout.READINGS[f][n])
                               for n, kind, *_ in layout.READING_CHOICES)


def test_an_unknown_reading_keyword_is_named():
    """A keyword that is no option and no reading of the schema is refused by its name."""
    for call in (lambda: tc.solve(TIRE, 4000.0, AL, V, torque_end=1),
                 lambda: tc.solve_many(TIRE, [4000.0], AL, V, endcondition="slope")):
        with pytest.raises(InputError) as e:
            call()
        assert e.value.argument in ("torque_end", "endcondition")
        assert "torque_ends" in str(e.value) and "end_condition" in str(e.value) and "did you mean" in str(e.value)
        assert "basis" in str(e.value)      # the options too, not only the readings