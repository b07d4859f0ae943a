"""The ring behind one seam: the condensed ring (table) against the full FD ring.

The table of a tire is a Chebyshev fit in sqrt(theta0) and V^2 of the full ring's
Richardson-extrapolated response Q = (zeta, F, T_alpha, T_tan, M_alpha, M_tan) over
n, 2n, 4n intervals (n = TABLE_NODES).  Checked here against fresh full-ring solves that
did not make the table: interpolation, discretisation, the coupled outputs over the
envelope, the camber decomposition, and the cache.
"""
import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed, layout, reference

TIRE = tc.load_tire()
DEG = math.pi / 180
N0, LEVELS = layout.TABLE_NODES, layout.TABLE_LEVELS
PREP = condensed.prepared(TIRE)
LO, HI = condensed.theta0_range(PREP)
VMAX = condensed.speed_max(PREP)


def table_Q(prep, th, V):
    st, Q, _ = compiled.ring_response(prep, th, V)
    assert st == 0
    return Q


def full_Q(th, V, n=N0, levels=LEVELS, tire=TIRE):
    st, Q, _ = compiled.ring_response_full(0, tire.vector(), th, V, n, levels)
    assert st == 0
    return Q


@pytest.fixture(scope="module")
def scale():
    """Each quantity's scale: max |Q| over a grid of the table's domain (T and M change sign,
    so errors are measured against the scale, not the local value)."""
    Qs = [np.abs(table_Q(PREP, th, V)) for th in np.linspace(LO, HI, 25) for V in np.linspace(0, VMAX, 9)]
    return np.max(Qs, axis=0)


@pytest.fixture(scope="module")
def offnode():
    """Random off-node points and the full ring's extrapolated response there."""
    rng = np.random.default_rng(7)
    pts = [(rng.uniform(LO, HI), rng.uniform(0, VMAX)) for _ in range(60)]
    pts += [(LO * 1.01, 0.3 * VMAX), (HI * 0.99, VMAX * 0.999)]
    return pts, [full_Q(th, V) for th, V in pts]


def interpolation_error(prep, offnode, scale):
    pts, ref = offnode
    return np.max([np.abs(table_Q(prep, th, V) - q) / scale for (th, V), q in zip(pts, ref)], axis=0)


# The full ring's own floor near theta_min: its finest level (480 intervals) jumps by ~1e-7 of F's
# scale where its long-double Newton stops one iteration earlier or later (measured at theta0 =
# 0.0346, V = 0.37 V_max on the default tire calibrated on the junction, D_x = 4.64 N m^2: the
# second differences of F in theta0 are smooth at 120 and 240 intervals and jump at 480; the rows'
# floor scales with the unit-forcing response, large at small theta0 and with a stiffer belt).  The
# table, a smooth fit through such nodes, differs from a fresh solve there by that jump.
INTERP_TOL = 2e-7


def test_interpolation_error(offnode, scale):
    """At off-node points the table is within INTERP_TOL of the quantity's scale of a fresh
    full-ring solve made the way the table's nodes are.  Chebyshev tails are <= 1e-10 of the scale
    (sqrt(theta0) removes T's and M's branch point at theta0 = 0; 32 terms in V^2 reach the
    out-of-plane near-singularity beyond V_max), the Richardson-amplified ring noise ~1e-11 but for
    the floor's jumps near theta_min (INTERP_TOL); measured <= 1.1e-7 (F at theta0 = 0.032, below
    such a jump; 3.4e-8 with the clamped ends' calibration, D_x = 1.338)."""
    err = interpolation_error(PREP, offnode, scale)
    assert np.all(err <= INTERP_TOL), dict(zip(layout.RING_Q_NAMES, err))


def test_a_perturbed_coefficient_is_caught(offnode, scale):
    """One table coefficient off by 1e-6 of its quantity's scale breaks the INTERP_TOL bound."""
    bad = PREP.copy()
    q = layout.RING_Q_NAMES.index("T_alpha")
    off = layout.PREP_TABLE + len(layout.TABLE_DOMAIN_NAMES)
    k = off + (q * layout.SIZES["TABLE_SPEED"] + 2) * layout.SIZES["TABLE_THETA"] + 3
    bad[k] += 1e-6 * scale[q]
    err = interpolation_error(bad, offnode, scale)
    assert err[q] > INTERP_TOL and np.all(np.delete(err, q) <= INTERP_TOL)


@pytest.mark.parametrize("th, V", [(0.03, 0.0), (0.12, 20.0), (0.25, 35.0), (0.45, 50.0)])
def test_discretisation_error_of_the_extrapolation(th, V, scale):
    """The table's Q (Richardson over 120/240/480 intervals, h^2 and h^4 removed) against the
    same extrapolation one level finer (240/480/960): within 1e-5 of the scale (measured
    <= 2e-7; the issue's budget is 1e-5).  A single 320-interval ring (the full ring's default) is
    off by ~1e-3: the extrapolation, not the resolution, buys the accuracy."""
    V = min(V, VMAX)
    q1, q2 = full_Q(th, V), full_Q(th, V, n=2 * N0)
    assert np.all(np.abs(q1 - q2) / scale <= 1e-5), (q1 - q2) / scale
    q320 = full_Q(th, V, n=320, levels=1)
    assert np.max(np.abs(q320 - q2) / scale) > 1e-4


def test_second_order_then_extrapolated_against_closed_form():
    """Linear spring (kappa_r = 0): the compiled ring converges at second order to the closed
    form (tests/closed_form_ring.py), and the three-level extrapolation removes h^2 and h^4:
    its error at 120 intervals is < 1e-5 relative where the plain 480-interval ring's is ~1e-4."""
    import test_ring_convergence as trc
    tire = TIRE.replace(kappa_r=0.0)
    ex = trc.exact(tire)
    al = trc.CAMBER
    exact = np.array([ex["zeta"], ex["shear"], ex["torque"], ex["moment"]])

    def four(Q):
        return np.array([Q[0], Q[1], al * Q[2] + math.tan(al) * Q[3], al * Q[4] + math.tan(al) * Q[5]])

    rich = four(full_Q(trc.THETA0, trc.SPEED, tire=tire))
    plain = four(full_Q(trc.THETA0, trc.SPEED, n=4 * N0, levels=1, tire=tire))
    assert np.all(np.abs(rich - exact) <= 1e-5 * np.abs(exact)), (rich - exact) / exact
    assert np.max(np.abs(plain - exact) / np.abs(exact)) > 1e-4


def test_camber_decomposition_against_a_direct_solve():
    """T = alpha T_alpha + tan(alpha) T_tan (M likewise), exactly, because the out-of-plane
    ring is linear given v: the compiled ring's decomposed T, M against the reference
    oracle's ring solved directly at that camber (its own rows, forcing alpha in (20)-(22)).
    1e-6: the two ring solves' round-off floors (~5e-8 on v, amplified in T, M)."""
    for al in (0.5 * DEG, 4 * DEG, -3 * DEG):
        r = tc.solve_ring(TIRE, 0.2, al, 15.0, nodes=240)
        ref = reference.solve_ring_reference(TIRE, 0.2, al, 15.0, nodes=240)
        assert r.torque == pytest.approx(ref["torque"], rel=1e-6)
        assert r.moment == pytest.approx(ref["moment"], rel=1e-6)
        assert r.zeta == pytest.approx(ref["zeta"], rel=1e-6)


def _envelope(n, seed):
    rng = np.random.default_rng(seed)
    pts = []
    while len(pts) < n:
        al = rng.uniform(-6, 6) * DEG
        V = rng.uniform(0, VMAX)
        wmin = max(1.05 * tc.min_load_both_shoulders(TIRE, al, V), 600.0)
        pts.append((rng.uniform(wmin, 8000.0), al, V))
    return pts


def test_table_against_full_ring_over_the_envelope():
    """>= 200 random points (loads 1.05 W_min..8 kN, camber +-6 deg, speed 0..V_max): the
    table against ring='full' made the way the table is (same resolutions and extrapolation).
    theta0, omega1, delta within 1e-6 relative, omega2 and Q_x (odd in camber) within 1e-6 of
    their value (1e-9 of their 6-degree scale near zero camber), pressure on a grid within 1e-6
    of the peak.  The table's interpolation error (<= 3.4e-8 of the scales) is what differs."""
    bad = []
    for W, al, V in _envelope(200, 11):
        t = tc.solve(TIRE, W, al, V, basis="paper")
        f = tc.solve(TIRE, W, al, V, ring="full", nodes=N0, extrapolate=True, basis="paper")
        for q in ("theta0", "omega1", "deflection"):
            if abs(getattr(t, q) - getattr(f, q)) > 1e-6 * abs(getattr(f, q)):
                bad.append((W, al, V, q, getattr(t, q), getattr(f, q)))
        for q, big in (("omega2", 0.03), ("camber_thrust", 40.0)):
            if abs(getattr(t, q) - getattr(f, q)) > 1e-6 * abs(getattr(f, q)) + 1e-9 * big:
                bad.append((W, al, V, q, getattr(t, q), getattr(f, q)))
        x = np.linspace(-0.95, 0.95, 7) * TIRE.b / 2
        X, S = np.meshgrid(x, np.linspace(-0.95, 0.95, 9), indexing="ij")
        Y = f.patch.ybar(X) * S
        qt, qf = t.pressure(X, Y, clip=False), f.pressure(X, Y, clip=False)
        if np.max(np.abs(qt - qf)) > 1e-6 * np.max(np.abs(qf)):
            bad.append((W, al, V, "pressure", np.max(np.abs(qt - qf)), np.max(np.abs(qf))))
    assert not bad, bad[:5]


@pytest.mark.parametrize("W, al, V", [(4000.0, 2 * DEG, 10 / 3.6), (2500.0, -4 * DEG, 40.0), (7000.0, 0.5 * DEG, 0.0)])
def test_table_against_a_finer_refinement(W, al, V):
    """Against an independent, finer refinement (the full ring extrapolated from 160/320/640
    intervals, the finest the coupled solve takes): theta0, delta, Q_x within 2e-5 relative
    (the table's discretisation budget 1e-5 through the coupled rows; measured <= 2e-7)."""
    t = tc.solve(TIRE, W, al, V, basis="paper")
    f = tc.solve(TIRE, W, al, V, ring="full", nodes=160, extrapolate=True, basis="paper")
    for q in ("theta0", "deflection", "camber_thrust", "omega1"):
        assert getattr(t, q) == pytest.approx(getattr(f, q), rel=2e-5), q


@pytest.mark.parametrize("formulation", layout.FORMULATIONS)
def test_generated_default_table_is_what_tc_prepare_builds(formulation):
    """generated/default_tire.json holds exactly the table the library builds (bit for bit):
    derive/table.py runs the same C with the same flags, deterministically."""
    vec = TIRE.vector()
    st, built = compiled.prepare(layout.FORMULATION_CODE[formulation], vec,
                                 condensed.domain(vec, formulation, layout.READINGS[formulation]))
    assert st == 0
    assert np.array_equal(built, condensed.prepared(TIRE, formulation))


def test_another_tire_is_built_once_and_cached(tmp_path, monkeypatch, capsys):
    """A tire with other ring parameters gets its own table, written to the cache folder and
    read back from disk by a fresh process's memory (no rebuild), keyed by its parameters."""
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path))
    monkeypatch.setattr(condensed, "_MEMORY", {})
    monkeypatch.setattr(condensed, "PROGRESS_AFTER", 0.0)
    other = TIRE.replace(K_t=TIRE.K_t * 1.05)
    prep = condensed.prepared(other)
    assert "building the ring table" in capsys.readouterr().err
    files = list(tmp_path.glob("*.npy"))
    assert len(files) == 1 and not np.array_equal(prep, PREP)
    monkeypatch.setattr(condensed, "_MEMORY", {})
    monkeypatch.setattr(condensed, "build", lambda *a, **k: pytest.fail("rebuilt instead of read from disk"))
    assert np.array_equal(condensed.prepared(other), prep)
    s = tc.solve(other, 4000.0, 1 * DEG, 10.0, basis="paper")       # the table against the full ring
    f = tc.solve(other, 4000.0, 1 * DEG, 10.0, ring="full", nodes=N0, extrapolate=True)
    assert s.theta0 == pytest.approx(f.theta0, rel=1e-6)


def test_the_ring_parameters_are_what_the_ring_kernels_read():
    """condensed.RING_PARAMETERS (the table's key) is every tire parameter the ring's kernels read:
    the structural inputs of ring_coef_<formulation> (through which alone the ring sees the tire)."""
    import casadi as ca
    from tirecasadi.generated import ring_kernels as K
    for f in layout.FORMULATIONS:
        s = ca.SX.sym("s", layout.N_TIRE + 3)
        cols = set(ca.jacobian(ca.vertcat(*getattr(K, f"ring_coef_{f}")(s)), s).sparsity().get_col())
        assert tuple(layout.TIRE_NAMES[c] for c in sorted(cols) if c < layout.N_TIRE) == condensed.RING_PARAMETERS, f


def test_tires_with_the_same_ring_share_one_table(tmp_path, monkeypatch):
    """A tire that differs only in contact-belt and tread parameters (K_m, D_xx, G) uses the table
    of the tire with its ring (here the default's generated one): no build, the same table bit for
    bit, its own parameters in its prepared vector; its solve matches the full ring's.  A ring
    parameter's change (K_t) is another table, which such tires share in turn."""
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path))
    monkeypatch.setattr(condensed, "_MEMORY", {})
    built = []
    real_build = condensed.build
    monkeypatch.setattr(condensed, "build", lambda *a, **k: built.append(1) or real_build(*a, **k))
    other = TIRE.replace(K_m=TIRE.K_m * 1.2, D_xx=TIRE.D_xx * 0.7, G=TIRE.G * 1.1)
    prep = condensed.prepared(other)
    assert not built and not list(tmp_path.glob("*.npy"))
    assert np.array_equal(prep[layout.PREP_TABLE:], PREP[layout.PREP_TABLE:])
    assert np.array_equal(prep[layout.PREP_TIRE:layout.PREP_TABLE], other.vector())
    s = tc.solve(other, 4000.0, 2 * DEG, 10.0, basis="paper")
    f = tc.solve(other, 4000.0, 2 * DEG, 10.0, basis="paper", ring="full", nodes=N0, extrapolate=True)
    assert s.theta0 == pytest.approx(f.theta0, rel=1e-6) and s.omega2 == pytest.approx(f.omega2, rel=1e-5)
    assert s.omega2 != pytest.approx(tc.solve(TIRE, 4000.0, 2 * DEG, 10.0, basis="paper").omega2, rel=1e-3)
    soft = TIRE.replace(K_t=TIRE.K_t * 1.05)
    condensed.prepared(soft)
    assert len(built) == 1
    again = condensed.prepared(soft.replace(K_m=TIRE.K_m * 0.9))
    assert len(built) == 1 and np.array_equal(again[layout.PREP_TABLE:], condensed.prepared(soft)[layout.PREP_TABLE:])


def test_speed_limit_is_the_table_domain():
    """The table ends at V_max = 0.8 V_c: solved there, SpeedError above."""
    assert VMAX == pytest.approx(0.8 * tc.critical_speed(TIRE), rel=1e-15)
    tc.solve(TIRE, 4000.0, 1 * DEG, VMAX)
    with pytest.raises(tc.SpeedError):
        tc.solve(TIRE, 4000.0, 1 * DEG, 1.0001 * VMAX)


JUNCTION_NAMES = [n + "_rot" for n in layout.RING_Q_NAMES] + [n + "_mom" for n in layout.RING_Q_NAMES]


def _full_junction(th, V):
    """The full ring's junction tangents (layout RING_JUNCTION), extrapolated as the table's nodes."""
    q = []
    for L in range(LEVELS):
        out = compiled.ring_solve(layout.FORMULATION_CODE["consistent"], TIRE.vector(), th, V, N0 << L, 0.0,
                                  end=(0.0, 0.0), end_tangents=True)
        assert out[0] == 0
        q.append(out[5].ravel())                     # Q's tangents by rot, then by m (layout RING_JUNCTION)
    return (64 * q[2] - 20 * q[1] + q[0]) / 45


def test_junction_columns_against_the_full_ring():
    """The table's junction columns (d(zeta, F)/d(end rotation, end moment), docs/model.md "The
    contact belt's ends": Q's tangents in the end rotation and the end moment) at off-node points
    against the full ring's tangents made as the nodes
    are: within 5e-5 of each column's scale.  The tangents come from one double solve with the
    ring's factored Jacobian, good to cond(J) eps_double (tc_ring.c tangent_solve): ~1e-6 at the
    table's 480 intervals with D_x = 1.338 N m^2 (cond ~ n^6; measured <= 3e-6 after the
    extrapolation's ~2x), and cond grows with the belt's bending stiffness: 3.5x with the
    junction's calibration D_x = 4.64 (the tangent against central differences of the long-double
    solves: 2-4e-6 of the scale at one level, measured; table against reference <= 2.5e-5, T_tan's
    moment column at theta0 = 0.475).  A coefficient off by 1e-3 of its column's scale is caught."""
    rng = np.random.default_rng(11)
    pts = [(rng.uniform(LO, HI), rng.uniform(0, VMAX)) for _ in range(8)] + [(LO * 1.02, 0.0), (HI * 0.98, VMAX * 0.95)]
    table = lambda prep, th, V: compiled.ring_junction(prep, th, V)[1]   # noqa: E731
    sc = np.max([np.abs(table(PREP, th, V)) for th in np.linspace(LO, HI, 15) for V in np.linspace(0, VMAX, 5)],
                axis=0)
    ref = [_full_junction(th, V) for th, V in pts]
    err = np.max([np.abs(table(PREP, th, V) - r) / sc for (th, V), r in zip(pts, ref)], axis=0)
    assert np.all(err <= 5e-5), dict(zip(JUNCTION_NAMES, err))
    bad = PREP.copy()
    q = len(layout.RING_Q_NAMES) + 1                                       # F_rot
    off = layout.PREP_TABLE + len(layout.TABLE_DOMAIN_NAMES)
    bad[off + (q * layout.SIZES["TABLE_SPEED"] + 1) * layout.SIZES["TABLE_THETA"] + 2] += 1e-3 * sc[1]
    err_bad = np.max([np.abs(table(bad, th, V) - r) / sc for (th, V), r in zip(pts, ref)], axis=0)
    assert err_bad[1] > 5e-5 and np.all(np.delete(err_bad, 1) <= 5e-5)
    # the junction is the consistent formulation's: a paper-formulation table has none to give
    assert compiled.ring_junction(condensed.prepared(TIRE, "paper"), 0.2, 0.0)[0] == compiled.BAD_INPUT


def test_the_table_domain_is_one_rule():
    """tc_table_domain, the one rule of the table's domain (issue 19: condensed.domain, the default
    table's build and the FMU each had a copy): theta0 from THETA0_MIN (THETA0_MIN_SHEAR for the
    paper formulation's shear end condition (22)), to THETA0_MAX, speed to SPEED_MAX_FRACTION V_c;
    the default tables' domains are its values (generated by derive/table.py through the same C);
    a non-finite tire is TC_BAD_INPUT."""
    c, v = layout.CONSTANTS, TIRE.vector()
    for form, end, lo in (("consistent", None, c["THETA0_MIN"]), ("paper", None, c["THETA0_MIN_SHEAR"]),
                          ("paper", "continuity", c["THETA0_MIN"]), ("consistent", "shear", c["THETA0_MIN"])):
        vmax = c["SPEED_MAX_FRACTION"] * condensed.critical_speed(v, form)
        assert condensed.domain(v, form, {"end_condition": end}) == [lo, c["THETA0_MAX"], vmax]
    for form in ("consistent", "paper"):
        prep = condensed.prepared(TIRE, form)
        assert list(prep[layout.PREP_TABLE: layout.PREP_TABLE + 3]) == condensed.domain(v, form)
    bad = np.array(v, float)
    bad[0] = np.nan
    assert compiled.table_domain(0, bad)[0] == compiled.BAD_INPUT
