"""No silent wrong answers (issue 10): the envelope near the minimum load, a pressure map
that says what it carries, and validity apart from convergence in C and in Python.

The envelope tests here are the trapezoid's (53) with theta0 from (57) alone: the paper's scheme
and the weak-form belt with the clamped ends (CLAMPED), C tc_load_range and tc_load_at_deflection.
The default junction ends find theta0 with the belt inside, and their envelope on the junction
itself (tc_belt_load_range): tests/test_contact_ends.py::test_the_junction_envelope_is_where_the_solve_is,
and the junction's load at a deflection below."""
import math
import warnings

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed, layout, reference
from tirecasadi.errors import InputError, PressureMapWarning

TIRE = tc.load_tire()
RATIO = layout.CONSTANTS["SIDE_RATIO_MIN"]
CLAMPED = {"ends": "clamped"}      # theta0 from (57) alone: the trapezoid's envelope (53)


@pytest.mark.parametrize("deg, bound", [(0.1, "table"), (1.0, "ratio"), (2.0, "ratio"), (6.0, "ratio")])
def test_envelope_load_puts_the_short_side_at_the_ratio(deg, bound):
    """min_load (tc_load_range's lower end): theta0 from (53) with ybar2/ybar1 = SIDE_RATIO_MIN,
    then W by (57), or the load at the table's theta_min where that theta0 lies below it (at 0.1 deg
    on the default tire: theta0 0.0195 against theta_min 0.02, measured; 0.0616 at 1 deg).  A solve there has that
    ratio (to the load's rounding) or that theta0; just below it is an InputError naming the load."""
    al = math.radians(deg)
    w = tc.min_load(TIRE, al, **CLAMPED)
    th_min = condensed.theta0_range(condensed.prepared(TIRE))[0]
    assert w > tc.min_load_both_shoulders(TIRE, al)
    s = tc.solve(TIRE, w * (1 + 1e-6), al, 0.0, **CLAMPED)
    if bound == "ratio":
        assert s.patch.ybar2 / s.patch.ybar1 == pytest.approx(RATIO, rel=1e-3)
        assert s.theta0 > th_min
    else:
        assert s.theta0 == pytest.approx(th_min, rel=1e-5) and s.patch.ybar2 / s.patch.ybar1 > RATIO
        assert w == pytest.approx(tc.load_from_theta0(TIRE, th_min, al, **CLAMPED), rel=1e-12)
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, w * (1 - 1e-3), al, 0.0, **CLAMPED)
    assert e.value.argument == "load" and ("short side" if bound == "ratio" else "theta0") in str(e.value)


def test_just_above_the_touch_load_is_outside_the_envelope():
    """The issue's case: 1.003 x the load at which side 2 touches.  The short side is 0.15 mm, the
    peak pressure 35 MPa and its sensitivity to the load ~300 (measured): refused, in C too."""
    al = math.radians(2)
    W = 1.003 * tc.min_load_both_shoulders(TIRE, al, 10.0)
    with pytest.raises(InputError):
        tc.solve(TIRE, W, al, 10.0, **CLAMPED)
    st = compiled.solve(condensed.prepared(TIRE), [W, al, 10.0])[0]
    assert st == compiled.OUT_OF_RANGE
    b = tc.solve_many(TIRE, [W, 4000.0], al, 10.0, **CLAMPED)
    assert list(b.converged) == [False, True] and "short side" in b.reason[0]


@pytest.mark.parametrize("deg, kmh", [(0.0, 0.0), (2.0, 10.0), (-4.0, 60.0)])
def test_load_range_in_c_is_the_envelope(deg, kmh):
    """tc_load_range: the smallest load is tc.min_load (the short side's bound (53)) or, without
    camber, the load at theta_min; the largest the load at theta_max (both from (57), in process)."""
    al, V = math.radians(deg), kmh / 3.6
    prep = condensed.prepared(TIRE)
    st, (lo, hi) = compiled.load_range(prep, [1.0, al, V])
    assert st == compiled.CONVERGED
    th_lo, th_hi = condensed.theta0_range(prep)
    w_lo = tc.min_load(TIRE, al, V, **CLAMPED) if deg else tc.load_from_theta0(TIRE, th_lo, 0.0, V, **CLAMPED)
    # the same expressions evaluated in C and in process: round-off of a sum of ~10 terms
    assert lo == pytest.approx(w_lo, rel=1e-12)
    assert hi == pytest.approx(tc.load_from_theta0(TIRE, th_hi, abs(al), V, **CLAMPED), rel=1e-12)
    assert (lo, hi) == pytest.approx(tc.load_range(TIRE, al, V, **CLAMPED), rel=1e-15)


@pytest.mark.parametrize("W, deg, kmh", [(4000.0, 2.0, 10.0), (2000.0, -1.0, 0.0), (6000.0, 4.0, 100.0),
                                         (800.0, 0.0, 0.0)])
@pytest.mark.parametrize("ends", ["clamped", "junction"])
def test_load_at_deflection_inverts_the_solve(W, deg, kmh, ends):
    """tc.load_at_deflection returns the load whose solution has that deflection.  Clamped ends (C:
    theta0 from delta (28), then (57)): 1e-10, theta0 found to 1e-13 and W ~ theta0^2 (measured
    3e-14 to 5e-13).  Junction (tc_belt_load_at_deflection: regula falsi in theta0 on the junction
    at a given theta0, delta to 1e-12, each evaluation's rows to 1e-10): 1e-8 (dlnW/dln(delta) ~
    1.5 times the rows' 1e-10 and the solve's own; measured 2e-13 to 3e-12)."""
    al, V = math.radians(deg), kmh / 3.6
    tol = 1e-10 if ends == "clamped" else 1e-8
    s = tc.solve(TIRE, W, al, V, ends=ends)
    assert tc.load_at_deflection(TIRE, s.deflection, al, V, ends=ends) == pytest.approx(W, rel=tol)
    assert tc.load_at_deflection(TIRE, s.deflection, inclination=-al, speed=V, ends=ends) == pytest.approx(W, rel=tol)


def test_load_at_deflection_refuses_what_it_cannot_answer():
    import pint
    u = pint.UnitRegistry()
    d = tc.solve(TIRE, 4000.0).deflection
    assert tc.load_at_deflection(TIRE, d * 1e3 * u.mm) == pytest.approx(4000.0, rel=1e-8)   # the junction's
    for bad in (0.0, -0.01, math.nan, "1 cm"):
        with pytest.raises(InputError) as e:
            tc.load_at_deflection(TIRE, bad)
        assert e.value.argument == "deflection"
    for ends in ("clamped", "junction"):     # below the envelope's smallest load: its deflection named
        lo = tc.load_range(TIRE, math.radians(2), ends=ends)[0]
        d_lo = tc.solve(TIRE, lo * (1 + 1e-9), math.radians(2), ends=ends).deflection
        with pytest.raises(InputError, match=rf"outside the model's range \[{d_lo:.6g}") as e:
            tc.load_at_deflection(TIRE, 0.5 * d_lo, math.radians(2), ends=ends)
        assert e.value.argument == "deflection"
    with pytest.raises(InputError) as e:
        tc.load_at_deflection(TIRE, 0.02, math.radians(9))
    assert e.value.argument == "camber"


@pytest.mark.parametrize("W", [50.0, 300.0, 2e4, 1e5])
def test_no_root_inside_the_envelope_is_out_of_range(W):
    """Far outside the load range the coupled Newton finds no root: C says TC_OUT_OF_RANGE (not
    'not converged') with a NaN report, the batch names the range, tc.solve the load."""
    al = math.radians(2)
    prep = condensed.prepared(TIRE)
    st, _z, _rn, _it, rep = compiled.solve(prep, [W, al, 0.0])
    assert st == compiled.OUT_OF_RANGE
    lo, hi = compiled.load_range(prep, [1.0, al, 0.0])[1]
    b = tc.solve_many(TIRE, [W], al, 0.0, **CLAMPED)
    assert not b.converged[0]
    if W < 1000:      # measured: Newton finds no root (below, the short side is negative)
        assert np.isnan(rep[0]) and f"[{lo:.0f}, {hi:.0f}] N" in b.reason[0]
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, W, al, 0.0, **CLAMPED)
    assert e.value.argument == "load"


@pytest.mark.parametrize("fac", [1.0001, 1.05, 1.5])
def test_inside_the_envelope_the_answer_is_unique_and_mirrors(fac):
    """From the envelope's edge on: cold start, warm start from far away (4 kN) and the mirrored
    camber agree to the solver's tolerance over the conditioning (1e-8 relative on z)."""
    al = math.radians(2)
    W = fac * tc.min_load(TIRE, al, 10.0, **CLAMPED)     # the paper scheme's envelope
    s = tc.solve(TIRE, W, al, 10.0, basis="paper")
    far = tc.solve(TIRE, 4000.0, al, 10.0, basis="paper")
    warm = tc.solve(TIRE, W, al, 10.0, z0=far.z, basis="paper")
    m = tc.solve(TIRE, W, -al, 10.0, basis="paper")
    np.testing.assert_allclose(warm.z, s.z, rtol=1e-8, atol=1e-10)
    assert m.omega2 == pytest.approx(-s.omega2, rel=1e-8)
    assert m.theta0 == pytest.approx(s.theta0, rel=1e-12)


def test_six_degrees_is_accepted():
    """CAMBER_MAX is math.radians(6) itself (it was 1 ulp below it)."""
    tc.solve(TIRE, 4000.0, math.radians(6.0), 0.0)
    with pytest.raises(InputError):
        tc.solve(TIRE, 4000.0, math.radians(6.0) * (1 + 1e-12), 0.0)


@pytest.mark.parametrize("W,deg,kmh", [(4000.0, 0.0, 0.0), (4000.0, 2.0, 10.0), ("edge", 2.0, 0.0),
                                       (6000.0, 1.0, 60.0), (3000.0, -2.0, 30.0)])
def test_pressure_fractions_against_the_reference_quadrature(W, deg, kmh):
    """The report's clipped_load_fraction (24 x 24 Gauss-Legendre in (x, s)) against the
    reference's own 400 x 400 midpoint rule on the compiled solution's q.  The clipped q has a
    kink where q = 0: error ~1e-4 measured, 1e-3 allowed.  Solution.lifted.fraction (201 x 201
    grid) against the midpoint rule's share of q < 0: 1e-2 (an indicator on two grids).  "edge":
    1.1 x the paper scheme's smallest load at 2 deg, where most of the patch lifts."""
    if W == "edge":
        W = 1.1 * tc.min_load(TIRE, math.radians(deg), kmh / 3.6, **CLAMPED)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PressureMapWarning)
        s = tc.solve(TIRE, W, math.radians(deg), kmh / 3.6, basis="paper")
    ref = reference.pressure_fractions(TIRE, lambda x, y: s.pressure(x, y, clip=False), s.patch.c,
                                       math.tan(s.patch.beta), W)
    assert s.clipped_load_fraction == pytest.approx(ref["clipped_load_fraction"], abs=1e-3)
    assert s.lifted.fraction == pytest.approx(ref["lifted_fraction"], abs=1e-2)
    if ref["lifted_fraction"] == 0:
        assert s.clipped_load_fraction == pytest.approx(1.0, abs=1e-9)


def test_pressure_map_warning_past_the_threshold():
    with warnings.catch_warnings():
        warnings.simplefilter("error", PressureMapWarning)
        tc.solve(TIRE, 4000.0, math.radians(2), 10 / 3.6, basis="paper")          # clipped map carries 1.001 W: quiet
    with pytest.warns(PressureMapWarning, match="carries 1.1"):
        s = tc.solve(TIRE, 2450.0, math.radians(4), 0.0, basis="paper")           # 1.14 W (measured)
    assert s.clipped_load_fraction > 1 + layout.CONSTANTS["CLIP_WARN"]


def test_zero_start_is_bad_input_in_c():
    """A warm start with theta0 <= 0 is not a start: TC_BAD_INPUT, not a NaN residual."""
    st = compiled.solve(condensed.prepared(TIRE), [4000.0, 0.0, 0.0], np.zeros(layout.N_Z))[0]
    assert st == compiled.BAD_INPUT


@pytest.mark.parametrize("bad,name", [(["4000"], "load"), (np.ma.masked_array([4000.0, 3000.0], mask=[0, 1]), "load"),
                                      ([4000.0 + 1j], "load"), ([True], "load"), ([[4000.0], [1.0, 2.0]], "load")])
def test_batch_and_scalar_refuse_the_same_inputs(bad, name):
    """One checker (inputs.check_operating_points) for tc.solve and tc.solve_many: strings,
    masked arrays, complex numbers and bools are refused by both, naming the argument."""
    with pytest.raises(InputError) as e:
        tc.solve_many(TIRE, bad)
    assert e.value.argument == name
    scalar = bad[0] if isinstance(bad, list) and not isinstance(bad[0], list) else bad
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, scalar)
    assert e.value.argument == name


def test_batch_names_the_bad_argument():
    for kw, name in (({"camber": [0.0, np.nan]}, "camber"), ({"speed": [-1.0]}, "speed"),
                     ({"camber": [0.2]}, "camber")):
        with pytest.raises(InputError) as e:
            tc.solve_many(TIRE, [4000.0], **kw)
        assert e.value.argument == name


def test_solve_error_message_with_text_fields():
    """A SolveError whose point holds text (the table build's formulation) formats (the fuzz run
    found it raising ValueError instead)."""
    e = tc.SolveError("ring table build", math.inf, 0.0, {"formulation": "consistent", "variant": 8, "status": 1})
    assert "formulation=consistent" in str(e) and "variant=8" in str(e)


@pytest.mark.parametrize("ring", ["table", "full"])
def test_a_tire_with_a_singular_free_belt_is_refused_on_every_path(ring):
    """The paper formulation's printed (6) (torsion with the wrong sign) gives the free belt's
    response poles; with K_r0 x 1.1 and (22) one sits near theta0 = 0.25: the table check refuses
    the tire, and ring='full' (which has no table) asks for the same check when there is camber
    (without it the out-of-plane response does not enter), so no path returns the nonsense near
    the pole.  The consistent formulation (derived (6)) has no pole for this tire."""
    t = TIRE.replace(K_r0=TIRE.K_r0 * 1.1)
    nodes = None if ring == "table" else 120
    with pytest.raises(tc.SolveError, match="pole"):
        tc.solve(t, 4000.0, 0.01, 0.0, ring=ring, nodes=nodes, formulation="paper")
    assert tc.solve(t, 4000.0, 0.01, 0.0, ring=ring, nodes=nodes).converged


def test_solve_error_message_never_contradicts_itself():
    e = tc.SolveError("coupled Newton solve", 0.0, 1e-10, {"load": 4000.0})
    assert ">" not in str(e) and "stopped" in str(e)
    e = tc.SolveError("coupled Newton solve", 1e-3, 1e-10, {"load": 4000.0})
    assert "1.000e-03 > tolerance" in str(e)


def test_helpers_name_their_bad_arguments():
    """The envelope helpers check their inputs as tc.solve does (issue 19): a camber beyond 6 deg, a
    speed beyond V_max, a string inclination, a theta0 outside (0, THETA0_MAX] name the argument; a
    single free-parameter name is one name, not its letters."""
    vmax = tc.speed_max(TIRE)
    with pytest.raises(InputError) as e:
        tc.min_load(TIRE, 0.2)
    assert e.value.argument == "camber"
    with pytest.raises(tc.SpeedError):
        tc.load_from_theta0(TIRE, 0.2, speed=2 * vmax)
    with pytest.raises(InputError) as e:
        tc.load_from_theta0(TIRE, 0.79)
    assert e.value.argument == "theta0"
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, 4000.0, inclination="2deg")
    assert e.value.argument == "inclination"
    with pytest.raises(InputError) as e:
        tc.calibrate(TIRE, vertical_stiffness=1.7e5, free="K_x")
    assert e.value.argument == "free" and "'K_x'" in str(e.value)


def test_c_report_and_pressure_refuse_without_writing_nonsense():
    """C API (issue 19): tc_report beyond the ring table's theta0 is TC_OUT_OF_RANGE with a NaN
    report (it returned TC_CONVERGED with a NaN deflection); tc_pressure with a NaN point is
    TC_BAD_INPUT with q untouched (it had written the points before it)."""
    lib = compiled.clib()
    prep = condensed.prepared(TIRE)
    s = tc.solve(TIRE, 4000.0, math.radians(1), 10.0, basis="paper")
    op = np.array([4000.0, math.radians(1), 10.0])
    work = np.zeros(int(lib.tc_work_size()))
    rep = np.zeros(layout.N_REPORT)
    z = np.array(s.z)
    assert lib.tc_report(prep.ctypes.data, op.ctypes.data, z.ctypes.data, rep.ctypes.data, work.ctypes.data) == 0
    assert rep[layout.REPORT_INDEX["theta0"]] == s.theta0
    z[-1] = 0.6                                      # theta0 beyond the table's 0.5
    assert lib.tc_report(prep.ctypes.data, op.ctypes.data, z.ctypes.data, rep.ctypes.data,
                         work.ctypes.data) == compiled.OUT_OF_RANGE
    assert np.all(np.isnan(rep))
    x, y = np.array([0.0, 0.01, np.nan, 0.02]), np.zeros(4)
    q, inside = np.full(4, 7.0), np.zeros(4, dtype=np.intc)
    z = np.array(s.z)
    assert lib.tc_pressure(prep.ctypes.data, op.ctypes.data, z.ctypes.data, 4, x.ctypes.data, y.ctypes.data,
                           q.ctypes.data, inside.ctypes.data, work.ctypes.data) == compiled.BAD_INPUT
    assert np.all(q == 7.0)


def test_the_reference_backend_has_the_compiled_envelope():
    """backend="reference" (issue 19): the same envelope as the compiled paths, by the same rule
    (tc_load_range; it returned a patch whose short side was 1 % of the long one, and refused
    theta0 < 0.03 that the table accepts); it takes no z0 and no extrapolation (it ignored them,
    even a NaN z0).  A z0 whose theta0 is outside (0, THETA0_MAX] is an InputError naming z0 on
    every path (a SolveError 'residual inf', or CasADi's RuntimeError)."""
    al = math.radians(3)
    w = tc.min_load(TIRE, al, **CLAMPED)
    for backend in ("compiled", "reference"):
        with pytest.raises(InputError) as e:
            tc.solve(TIRE, 0.99 * w, al, 0.0, backend=backend, basis=None if backend == "reference" else "paper")
        assert e.value.argument == "load" and "short side" in str(e.value)
    r = tc.solve(TIRE, 1.01 * w, al, 0.0, backend="reference")
    c = tc.solve(TIRE, 1.01 * w, al, 0.0, basis="paper")
    assert r.theta0 == pytest.approx(c.theta0, rel=1e-3)      # the reference's 240 intervals: O(h^2)
    lo = tc.load_range(TIRE, 0.0, 0.0, **CLAMPED)[0]          # the table's theta_min, 0.02
    assert tc.solve(TIRE, 1.01 * lo, backend="reference").theta0 < 0.03
    z = tc.solve(TIRE, 4000.0, basis="paper").z.copy()
    for kw in ({"z0": z}, {"ring": "full", "nodes": 100, "extrapolate": True}):
        with pytest.raises(InputError) as e:
            tc.solve(TIRE, 4000.0, backend="reference", **kw)
        assert e.value.argument in ("z0", "extrapolate")
    for th in (-0.1, 0.0, 0.79):
        z[-1] = th
        for backend in ("compiled", "casadi"):
            with pytest.raises(InputError) as e:
                tc.solve(TIRE, 4000.0, backend=backend, z0=z)
            assert e.value.argument == "z0"


def test_the_side_rule_is_c_s():
    """C's tc_sides_ok is the side rule of every compiled path (tc__in_range, the junction's
    envelope); solve.sides_in_envelope, kept for backend="casadi" without the library, gives the
    same answer: the short side's half length positive and at least SIDE_RATIO_MIN of the long
    side's, either side the short one, NaN not ok."""
    from tirecasadi.solve import sides_in_envelope
    ok = compiled.clib().tc_sides_ok
    r = RATIO
    pairs = [(1.0, r), (r, 1.0), (1.0, r * (1 - 1e-12)), (1.0, r * (1 + 1e-12)), (1.0, 0.0), (-0.1, 1.0),
             (np.nan, 1.0), (1.0, np.nan), (1.0, 0.5), (2.0, 1.0), (0.0, 0.0)]
    want = [True, True, False, True, False, False, False, False, True, True, False]
    with np.errstate(invalid="ignore"):
        assert [bool(ok(a, b)) for a, b in pairs] == want
    assert [bool(sides_in_envelope(a, b)) for a, b in pairs] == want
    got = sides_in_envelope(np.array([p[0] for p in pairs]), np.array([p[1] for p in pairs]))
    assert got.tolist() == want


@pytest.mark.parametrize("key, value, rule", [
    ("K_m", -6e8, "bound"), ("D_xx", -300.0, "bound"), ("G", 0.0, "bound"), ("a", math.nan, "bound"),
    ("r_C", 0.30, "r_C_below_r_D"), ("b", 0.4, "b_below_a"), ("n_c", 6000.0, "cord_fraction"),
    ("phi_D", 0.5, "tension"), ("K_m", 2e10, "range"), ("r_D", 0.32, "r_D_inside_a"),
    ("rho", 100.0, "critical_speed"),
])
def test_prepare_from_table_checks_the_tire(key, value, rule):
    """tc_check_tire is the one copy of the tire's rules (issue 19): each rule broken by one value
    is the rule tc_check_tire names, the TireFileError of Python's check names its key, and
    tc_prepare_from_table refuses the tire (it took K_m = -6e8, D_xx = -300, G = 0 and solved)."""
    from tirecasadi import rules
    from tirecasadi.tire import check_physical
    v = np.array(TIRE.vector())
    v[layout.TIRE_NAMES.index(key)] = value
    if key == "rho":
        v[layout.TIRE_NAMES.index("K_t")] = 1e4       # a heavy belt on soft springs: V_c below 20 m/s
    got, param, val = compiled.check_tire(v, layout.TIRE_RULE_LEVELS["physical"])
    assert rules.RULES[got] == rule
    named = dict(zip(layout.TIRE_NAMES, v))
    with pytest.raises(tc.TireFileError) as e:
        rules.check(named, "physical")
    want = {"bound": key, "range": key, "critical_speed": "critical_speed"}.get(rule, layout.TIRE_RULES[got][1])
    assert e.value.argument == want
    prep = np.zeros(layout.N_PREPARED)
    table = condensed.prepared(TIRE)[layout.PREP_TABLE:]
    assert compiled.clib().tc_prepare_from_table(0, v.ctypes.data, np.ascontiguousarray(table).ctypes.data,
                                                  prep.ctypes.data) == compiled.BAD_INPUT
    assert compiled.clib().tc_prepare_from_table(0, np.array(TIRE.vector()).ctypes.data,
                                                  np.ascontiguousarray(table).ctypes.data, prep.ctypes.data) == 0
    changes = {key: value, "K_t": 1e4} if key == "rho" else {key: value}
    if layout.TIRE_RULES[got][2] == "value":       # every tire's rules: no Tire breaks them
        with pytest.raises(tc.TireFileError):
            TIRE.replace(**changes)
    else:                          # a Tire may lie outside the physical ranges; every solve refuses it
        t = TIRE.replace(**changes)
        with pytest.raises(tc.TireFileError):
            check_physical(t)
        with pytest.raises(tc.TireFileError):
            tc.solve(t, 4000.0)
