"""tc.identify (issue 21, item 2): fitting free tire parameters to measured footprints and scalars by
least squares with the exact Jacobian of tc.sensitivities.

Synthetic measurements from a known tire (its maps sampled at 25 x 25 points of a sensor mat at three
operating points, seeded Gaussian noise of 2 % of the peak), fitted from a start 20-30 % off: the
true values are within 3 reported standard errors (a 3-sigma band: a correct fit misses it for one
parameter of three in ~1 % of seeds; the seed is fixed).  Data that cannot identify a parameter warn;
bad input is named; a trial tire that cannot be solved is stepped back from; the CLI round trip.
"""
import math
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import identification as ident
from tirecasadi.errors import IdentificationWarning, InputError, SolveError

ROOT = Path(__file__).resolve().parents[1]
TIRE = tc.load_tire()
DEG = math.pi / 180
OPS = [(3000.0, 1 * DEG, 10 / 3.6), (4000.0, 2 * DEG, 30 / 3.6), (5000.0, 3 * DEG, 60 / 3.6)]
MAT = (np.linspace(-0.07, 0.07, 25), np.linspace(-0.10, 0.10, 25))     # x across, y along [m]
NOISE = 0.02
FOOTPRINTS = sorted((ROOT / "examples" / "footprints").glob("footprint_*kN.csv"))
EXAMPLE_TRUTH = {"K_m": 7.2e8, "D_xx": 240.0}      # examples/footprints/make_footprints.py (the default solve)
PAPER = {"basis": "paper"}     # the tests' synthetic maps are the paper scheme's (fast), fitted with it


def maps(tire, ops=OPS, mat=MAT, noise=NOISE, seed=11, cell_rule=0, basis="paper", **options):
    """Rows of the tire's maps on the mat (cell_rule k > 0: each a k x k midpoint mean over its cell;
    basis: the solve's, the paper's scheme unless None, the weak-form belt)."""
    rng = np.random.default_rng(seed)
    X, Y = np.meshgrid(*mat, indexing="ij")
    dx, dy = mat[0][1] - mat[0][0], mat[1][1] - mat[1][0]
    rows = []
    for W, al, V in ops:
        sol = tc.solve(tire, W, al, V, basis=basis, **options)
        if cell_rule:
            u = (np.arange(cell_rule) + 0.5) / cell_rule - 0.5
            q = sum(sol.pressure(X + a * dx, Y + b * dy) for a in u for b in u) / cell_rule ** 2
        else:
            q = sol.pressure(X, Y)
        q = q + noise * q.max() * rng.standard_normal(q.shape)
        rows += [{"load": W, "camber": al, "speed": V, "x": x, "y": y, "pressure": p}
                 for x, y, p in zip(X.ravel(), Y.ravel(), q.ravel())]
    return rows


@pytest.fixture(scope="module")
def data():
    return maps(TIRE)


@pytest.fixture(scope="module")
def fit(data):
    start = TIRE.replace(K_m=TIRE.K_m * 1.25, D_xx=TIRE.D_xx * 0.8, C_m=TIRE.C_m * 1.3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", IdentificationWarning)       # an identifiable set: no warning
        return tc.identify(start, data, free=["K_m", "D_xx", "C_m"], **PAPER)


def test_recovers_the_true_values_within_three_standard_errors(fit):
    r = fit
    assert r.success and r.dof == 3 * 625 - 3 and r.counts == {"pressure": 1875}
    for k in r.free:
        true = getattr(TIRE, k)
        assert abs(r.values[k] - true) <= 3 * r.stderr[k], (k, r.values[k], true, r.stderr[k])
        assert abs(r.initial[k] / true - 1) > 0.199               # it started 20-30 % off
        assert 0 < r.relative_stderr[k] < 0.1 and r.stderr[k] == pytest.approx(r.relative_stderr[k] * r.values[k])
        assert getattr(r.tire, k) == r.values[k]
    # the residual's variance is the noise's: sigma^2 = (2 % of each map's peak / the scale)^2 on average
    peaks = [tc.solve(TIRE, *op, basis="paper").peak_pressure for op in OPS]
    expected = np.mean([(NOISE * p) ** 2 for p in peaks]) / r.scales["pressure"] ** 2
    assert r.sigma2 == pytest.approx(expected, rel=0.1)
    assert r.cost == pytest.approx(0.5 * float(r.residual @ r.residual)) and r.residual.size == 1875
    assert r.rms["pressure"] == pytest.approx(math.sqrt(r.sigma2 * r.dof / 1875) * r.scales["pressure"], rel=1e-9)
    # the covariance and correlation: Gauss-Newton's from the Jacobian the fit reports
    J = r.jacobian
    d = np.array([r.values["K_m"], r.values["D_xx"], r.initial["C_m"]])   # (logs; C_m in units of its start)
    cov = r.sigma2 * np.linalg.inv(J.T @ J) * np.outer(d, d)
    np.testing.assert_allclose(r.covariance, cov, rtol=1e-9)
    # ... and that Jacobian is the residual's in the fitted variables: log K_m, log D_xx, C_m / C_m(start)
    pts = ident._table(maps(TIRE))
    sols = [tc.solve(r.tire, p.load, p.camber, p.speed, basis="paper") for p in pts]
    J_si, _ = ident._jacobian(r.tire, pts, sols, r.scales, r.counts, r.free, {"basis": "paper"}, tc.sensitivities)
    np.testing.assert_allclose(J, J_si * d, rtol=1e-12, atol=1e-14 * np.max(np.abs(J)))
    np.testing.assert_allclose(np.diag(r.correlation), 1.0)
    np.testing.assert_allclose(r.correlation, r.correlation.T)
    assert r.rank == 3 and not r.warnings and r.iterations >= 2 and r.evaluations >= r.iterations


def test_the_weak_form_belt_is_fitted_with_its_own_derivatives():
    """basis=None: the default solve's map (the weak-form belt, tensionless, the junction ends), its
    Jacobian from the belt's tangent (tirecasadi/belt_sensitivity.py), sensor cells' means (the
    junction's map jumps at the leaning corner's front end in camber: the ends' Leibniz term on the
    rectangle |y| <= a theta0)."""
    data = maps(TIRE, basis=None, cell_rule=24)
    cell = (MAT[0][1] - MAT[0][0], MAT[1][1] - MAT[1][0])
    start = TIRE.replace(K_m=TIRE.K_m * 1.25, D_xx=TIRE.D_xx * 0.8)
    with warnings.catch_warnings():
        warnings.simplefilter("error", IdentificationWarning)
        fit = tc.identify(start, data, free=["K_m", "D_xx"], basis=None, cell=cell)
    assert fit.success
    for k in ("K_m", "D_xx"):
        assert abs(fit.values[k] - getattr(TIRE, k)) <= 3 * fit.stderr[k], (k, fit.values[k], fit.stderr[k])
    # the cells' Jacobian against central differences of their means at 3 deg (D_xx moves theta0, the
    # rectangle's ends, where the leaning corner's front end carries pressure)
    X, Y = np.meshgrid(*MAT, indexing="ij")
    x, y = X.ravel(), Y.ravel()
    cells = np.tile(cell, (x.size, 1))
    S = tc.sensitivities(TIRE, *OPS[2], wrt=["D_xx"], peak=False)
    J = ident.map_jacobian(S, x, y, cells, ["D_xx"])[:, 0]
    v = TIRE.D_xx
    fd = (ident.map_values(tc.solve(TIRE.replace(D_xx=v * (1 + 1e-4)), *OPS[2]), x, y, cells)
          - ident.map_values(tc.solve(TIRE.replace(D_xx=v * (1 - 1e-4)), *OPS[2]), x, y, cells)) / (2e-4 * v)
    # 1e-4: the differences' (as for the paper scheme's cells, above); and 2e-3 of the largest entry in
    # the few cells that the end and the tensionless contact line both cross (measured: 1 of 625, 1e-3):
    # the cell's rule integrates a kinked integrand there, whose differences are the rule's, not the mean's
    np.testing.assert_allclose(J, fd, rtol=1e-4, atol=2e-3 * np.max(np.abs(fd)))
    assert np.mean(np.abs(J - fd) <= 1e-4 * np.abs(fd) + 1e-5 * np.max(np.abs(fd))) > 0.99


def test_the_result_says_what_it_is_and_the_tire_what_it_was_fitted_to(fit, tmp_path):
    text = str(fit)
    assert text.startswith("tc.identify: converged") and "correlation:" in text
    for k in fit.free:
        assert k in text and k in repr(fit)
        assert fit.tire.notes[k] == fit.summary()
    assert "tc.identify of K_m, D_xx, C_m to 1875 measurements" in fit.tire.provenance
    fit.tire.to_toml(tmp_path / "fit.toml")
    back = tc.load_tire(tmp_path / "fit.toml")
    assert back.vector() == fit.tire.vector()


def test_the_jacobian_is_the_residuals_derivative(data):
    """The exact Jacobian (weighted, in the scaled parameters) against central differences of the
    residual: K_m, D_xx in logs, C_m (whose range starts at 0) in units of its start."""
    pts = ident._table(data)
    free = ("K_m", "D_xx", "C_m")
    scales = ident._scales(pts, {"pressure": 1875}, None)

    def residual(t):
        return ident._residual(pts, [tc.solve(t, p.load, p.camber, p.speed, basis="paper") for p in pts],
                               scales, {"pressure": 1})

    sols = [tc.solve(TIRE, p.load, p.camber, p.speed, basis="paper") for p in pts]
    J, _ = ident._jacobian(TIRE, pts, sols, scales, {"pressure": 1}, free, {"basis": "paper"}, tc.sensitivities)
    for j, k in enumerate(free):
        v = getattr(TIRE, k)
        h = 1e-4 * v
        fd = (residual(TIRE.replace(**{k: v + h})) - residual(TIRE.replace(**{k: v - h}))) / (2 * h)
        np.testing.assert_allclose(J[:, j], fd, rtol=1e-5, atol=1e-6 * np.max(np.abs(fd)), err_msg=k)


def test_the_cell_mean_and_its_jacobian_with_the_moving_ends():
    """A sensor cell's mean: against a fine midpoint rule, and its Jacobian (Leibniz's term where the
    patch's end crosses the cell) against central differences in D_x, which moves the ends (on the
    full ring: no table per step)."""
    opts = {"basis": "paper", "ring": "full", "nodes": 120}
    op = (4000.0, 0.0, 10 / 3.6)
    X, Y = np.meshgrid(*MAT, indexing="ij")
    x, y = X.ravel(), Y.ravel()
    cell = np.tile([MAT[0][1] - MAT[0][0], MAT[1][1] - MAT[1][0]], (x.size, 1))
    sol = tc.solve(TIRE, *op, **opts)
    k = 64
    u = (np.arange(k) + 0.5) / k - 0.5
    fine = sum(sol.pressure(x + a * cell[0, 0], y + b * cell[0, 1]) for a in u for b in u) / k ** 2
    mean = ident.map_values(sol, x, y, cell)
    ends = (fine > 0) & (np.abs(np.abs(y) - sol.patch.ybar(x)) < cell[0, 1])        # the cells the ends cross
    assert ends.sum() >= 20
    assert np.max(np.abs(mean - fine)) < 0.01 * sol.peak_pressure      # (the midpoint rule's error at the ends)
    S = tc.sensitivities(TIRE, *op, wrt=["D_x", "K_m"], **opts)
    J = ident.map_jacobian(S, x, y, cell, ["D_x", "K_m"])
    for j, name in enumerate(("D_x", "K_m")):
        v = getattr(TIRE, name)
        h = 1e-4 * v
        fd = (ident.map_values(tc.solve(TIRE.replace(**{name: v + h}), *op, **opts), x, y, cell)
              - ident.map_values(tc.solve(TIRE.replace(**{name: v - h}), *op, **opts), x, y, cell)) / (2 * h)
        np.testing.assert_allclose(J[:, j], fd, rtol=1e-4, atol=1e-5 * np.max(np.abs(fd)), err_msg=name)
    assert np.max(np.abs(J[ends, 0])) > 0.5 * np.max(np.abs(J[:, 0]))     # the ends' term is the large one


def test_a_ring_parameter_from_cell_means_and_scalars():
    """K_r0 (a ring parameter: a table per trial tire) moves the patch's ends: fitted with K_m to the
    cells' means of three 15 x 15 mats and the deflection and contact length at each load, from 20 %
    off: within 3 standard errors; the scalars' own columns and weights in the result."""
    mat = (np.linspace(-0.07, 0.07, 15), np.linspace(-0.10, 0.10, 15))
    cell = (mat[0][1] - mat[0][0], mat[1][1] - mat[1][0])
    rows = maps(TIRE, mat=mat, cell_rule=24, seed=5)
    rng = np.random.default_rng(3)
    for W, al, V in OPS:
        s = tc.solve(TIRE, W, al, V, basis="paper")
        rows.append({"load": W, "camber": al, "speed": V, "deflection": s.deflection * (1 + 0.005 * rng.standard_normal()),
                     "contact_length": s.iso.contact_length * (1 + 0.005 * rng.standard_normal())})
    start = TIRE.replace(K_m=TIRE.K_m * 0.8, K_r0=TIRE.K_r0 * 1.2)
    with warnings.catch_warnings():
        warnings.simplefilter("error", IdentificationWarning)
        r = tc.identify(start, rows, free=["K_m", "K_r0"], cell=cell, **PAPER,
                        sigma={"pressure": NOISE * 5e5, "deflection": 1e-4, "contact_length": 6e-4})
    assert r.success and r.counts == {"pressure": 675, "deflection": 3, "contact_length": 3}
    assert r.scales == {"pressure": NOISE * 5e5, "deflection": 1e-4, "contact_length": 6e-4}
    for k in r.free:
        assert abs(r.values[k] - getattr(TIRE, k)) <= 3 * r.stderr[k], (k, r.values[k], r.stderr[k])
    assert set(r.rms) == {"pressure", "deflection", "contact_length"} and r.rms["deflection"] < 3e-4


def test_map_rows_at_points_with_moving_ends_warn(data):
    """Without the sensor cell, the paper scheme's map jumps at the ends: freeing a parameter that
    moves them (K_r0) warns, naming it and the remedy (one short fit from the truth)."""
    with pytest.warns(IdentificationWarning, match=r"K_r0 moves the patch's ends.*cell_x, cell_y") as w:
        r = tc.identify(TIRE, data[:625], free=["K_m", "K_r0"], max_evaluations=1, **PAPER)
    assert "K_m" not in str(w[0].message).split("moves")[0] and r.warnings


def test_an_unidentifiable_parameter_warns(data):
    """G and H enter the map only through G/H (the tread's shear (33)): one combination of the two,
    rank 2 of 3; a rank-deficient Jacobian warns, naming them, and their standard errors are inf."""
    with pytest.warns(IdentificationWarning, match=r"cannot identify G, H: the weighted Jacobian has rank 2 of 3 "
                      r"\(no change of the data along \+0.707 log G \+0.707 log H\)"):
        r = tc.identify(TIRE.replace(K_m=TIRE.K_m * 1.1), data, free=["K_m", "G", "H"], **PAPER)
    assert r.rank == 2 and math.isinf(r.stderr["G"]) and math.isinf(r.stderr["H"])
    assert math.isfinite(r.stderr["K_m"]) and abs(r.values["K_m"] - TIRE.K_m) <= 3 * r.stderr["K_m"]
    assert np.isnan(r.correlation[0, 1]) and r.correlation[0, 0] == 1.0
    assert "cannot identify G, H" in str(r)


def test_correlated_parameters_warn(data):
    """K_m, D_xx, C_m and D_yy (the contact belt's two bendings with the tread) are told apart by these
    maps only as a combination: correlations above 0.99 warn, naming the pair."""
    with pytest.warns(IdentificationWarning, match=r"are correlated by [+-]0\.99\d+ \(\|r\| > 0\.99\)") as w:
        r = tc.identify(TIRE, data, free=["K_m", "D_xx", "C_m", "D_yy"], max_evaluations=3, **PAPER)
    offdiag = np.abs(r.correlation - np.eye(4))
    assert np.nanmax(offdiag) > 0.99 and r.rank == 4
    i, j = np.unravel_index(np.nanargmax(offdiag), offdiag.shape)
    assert f"{r.free[min(i, j)]} and {r.free[max(i, j)]} are correlated" in str(w[0].message)


@pytest.mark.parametrize("kind", ["solve", "refused"])
def test_a_trial_tire_that_cannot_be_solved_is_stepped_back_from(data, monkeypatch, kind):
    """A stand-in model whose tires with K_m above 6.03e8 fail (a SolveError) or are refused (a
    TireFileError, as Tire.replace refuses a tire outside the rules): the fit from half the truth
    (6e8) steps over 6.03e8 on its way (to 6.06e8 unpatched), is stepped back from there and still
    converges to the truth (5.96e8 +- 0.08e8 with this noise)."""
    solve_mod = sys.modules["tirecasadi.solve"]
    real = solve_mod.solve
    calls = {"failed": 0}

    def fake(tire, *a, **k):
        if tire.K_m > 6.03e8:
            calls["failed"] += 1
            if kind == "solve":
                raise SolveError("a stand-in failure", math.inf, 0.0, {"K_m": tire.K_m})
            raise tc.TireFileError("K_m", "a stand-in refusal")
        return real(tire, *a, **k)

    monkeypatch.setattr(solve_mod, "solve", fake)
    start = TIRE.replace(K_m=TIRE.K_m * 0.5)
    r = tc.identify(start, data[:625], free=["K_m"], bounds={"K_m": (1e8, 5e9)}, **PAPER)
    assert r.success and calls["failed"] >= 1 and r.refused == calls["failed"]
    assert abs(r.values["K_m"] - TIRE.K_m) <= 3 * r.stderr["K_m"]
    assert "stepped back from" in r.notes[0]


def test_bad_input_is_named(data):
    one = data[:625]
    cases = [
        (dict(free=["K_x"]), "free", "'K_x' is not a tire parameter"),
        (dict(free=["load"]), "free", "an operating point is the data's"),
        (dict(free=[]), "free", "at least one"),
        (dict(free=["K_m", "K_m"]), "free", "each once"),
        (dict(free=["K_m"], bounds={"K_m": (1e6, 1e9)}), "bounds", "inside its physical range"),
        (dict(free=["K_m"], bounds={"D_xx": (1, 2)}), "bounds", "not a free parameter"),
        (dict(free=["K_m"], sigma={"pressure": -1.0}), "sigma", "must be > 0"),
        (dict(free=["K_m"], sigma={"deflection": 1e-3}), "sigma", "not measured in the data"),
        (dict(free=["K_m"], units={"z": "mm"}), "units", "'z' is not a column"),
        (dict(free=["K_m"], cell=(0.005,)), "cell", "pair"),
        (dict(free=["K_m"], load=4000.0), "load", "the data's"),
    ]
    for kw, arg, text in cases:
        with pytest.raises(InputError) as e:
            tc.identify(TIRE, one, **kw, **PAPER)
        assert e.value.argument == arg and text in str(e.value), (kw, str(e.value))
    drop = [{k: v for k, v in r.items() if k != "load"} for r in one]
    tables = [
        (drop, "column 'load' is missing"),
        ([{k: v for k, v in r.items() if k != "y"} for r in one], "column 'y' is missing"),
        ([{k: v for k, v in r.items() if k not in ("camber",)} for r in one], "column 'camber' (or 'inclination')"),
        ([dict(r, inclination=0.0) for r in one], "not both"),
        ([{"load": 4000.0, "camber": 0.0, "speed": 0.0}], "has no measurement"),
        (one[:5] + [dict(one[5], pressure=None)] + one[6:], "row 5: column 'pressure' is missing a value"),
        (one[:7] + [dict(one[7], speed="fast")] + one[8:], "row 7, column 'speed': must be a number"),
        (one + [{"load": 100.0, "camber": 0.0, "speed": 0.0, "x": 0.0, "y": 0.0, "pressure": 1e5}],
         "row 625: W = 100 N, camber = 0 deg, V = 0 m/s is outside the model's envelope"),
        ([dict(one[0], deflection=0.02), dict(one[1], deflection=0.03)] + one[2:],
         "row 1: column 'deflection' = 0.03 differs from row 0's"),
        ("data.csv", "tc.read_measurements(path)"),
    ]
    for table, text in tables:
        with pytest.raises(InputError) as e:
            tc.identify(TIRE, table, free=["K_m"], **PAPER)
        assert e.value.argument == "data" and text in str(e.value), (text, str(e.value))
    with pytest.raises(InputError) as e:       # the envelope's row is the first row of its point
        tc.identify(TIRE, one + [{"load": 4000.0, "camber": 0.5, "speed": 0.0, "deflection": 0.02}], free=["K_m"], **PAPER)
    assert "row 625" in str(e.value) and e.value.row == "625" and "camber" in str(e.value)


def test_tables_of_every_kind_and_the_units():
    """A DataFrame, a list of records, a dict of columns, columns with units ('x [mm]', units=) or SI
    suffixes, ISO axes (X, Y) and the inclination: the same operating points and values in SI."""
    import pandas as pd
    recs = [{"load": 4000.0, "camber": 2 * DEG, "speed": 0.0, "x": -0.01, "y": 0.02, "pressure": 2e5},
            {"load": 4000.0, "camber": 2 * DEG, "speed": 0.0, "x": 0.01, "y": -0.02, "pressure": 3e5, "deflection": 0.02}]
    ref = ident._table(recs)
    same = [pd.DataFrame(recs), {k: [r.get(k) for r in recs] for k in recs[1]},
            [{"load [kN]": 4.0, "camber [deg]": 2.0, "speed [km/h]": 0.0, "x [mm]": -10.0, "y [mm]": 20.0,
              "pressure [kPa]": 200.0},
             {"load [kN]": 4.0, "camber [deg]": 2.0, "speed [km/h]": 0.0, "x [mm]": 10.0, "y [mm]": -20.0,
              "pressure [kPa]": 300.0, "deflection [mm]": 20.0}],
            [{"load_N": 4000.0, "inclination_rad": -2 * DEG, "speed_m_s": 0.0, "X_m": 0.02, "Y_m": 0.01,
              "pressure_Pa": 2e5},
             {"load_N": 4000.0, "inclination_rad": -2 * DEG, "speed_m_s": 0.0, "X_m": -0.02, "Y_m": -0.01,
              "pressure_Pa": 3e5, "deflection_m": 0.02}]]
    for table in same:
        got = ident._table(table)
        assert len(got) == 1
        for a in ("load", "camber", "speed"):
            assert getattr(got[0], a) == pytest.approx(getattr(ref[0], a), rel=1e-12, abs=1e-15)
        for a in ("x", "y", "pressure"):
            np.testing.assert_allclose(getattr(got[0], a), getattr(ref[0], a), rtol=1e-12)
        assert got[0].scalars["deflection"][0] == pytest.approx(0.02)
    mm = ident._table([{k: v for k, v in r.items()} for r in recs], units={"x": "mm"})
    np.testing.assert_allclose(mm[0].x, [-1e-5, 1e-5])
    with pytest.raises(InputError) as e:
        ident._table(recs, units={"x": "kPa"})
    assert e.value.argument == "units" and "'x'" in str(e.value)
    with pytest.raises(InputError) as e:
        ident._table([dict(recs[0], **{"camber [percent]": 2.0})])
    assert "twice" in str(e.value)


def test_a_sensor_mat_export_and_a_solve_csv_are_read(tmp_path):
    """The example's sensor-mat files (a '# key = value' header with units, ISO axes, mm and kPa,
    its sensel) and `tirecasadi solve --csv` output (SI suffixes; its header's deflection and camber
    thrust are read as measurements) both read; a noise-free solve CSV is fitted back exactly."""
    d = tc.read_measurements(*FOOTPRINTS)
    assert len(d) == 3 * 625 and d[0]["source"] == "footprint_3kN.csv:9"
    pts = ident._table(d)
    assert [p.load for p in pts] == [3000.0, 4000.0, 5000.0]
    assert [p.camber for p in pts] == pytest.approx([1 * DEG, 2 * DEG, 3 * DEG])
    assert pts[0].cell[0] == pytest.approx([140 / 24 * 1e-3, 200 / 24 * 1e-3], rel=1e-4)
    assert pts[1].y.max() == pytest.approx(0.1) and pts[1].x.max() == pytest.approx(0.07)     # ISO X, Y -> paper
    out = tmp_path / "s.csv"
    r = subprocess.run([sys.executable, "-m", "tirecasadi", "solve", "--load", "4 kN", "--camber", "2 deg", "--speed",
                        "30 km/h", "--basis", "paper", "--csv", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    rows = tc.read_measurements(out)
    assert len(rows) == 41 * 41 and rows[0]["deflection"] > 0 and "camber_thrust" in rows[0]
    assert "deflection" not in rows[1]                  # the header's scalars: once, on the first row
    # the grid's outer ring lies on the patch's edges, where the map jumps (its 7 digits put a point
    # in or out): the interior points, and the header's scalars on a row of their own
    scalars = {k: rows[0][k] for k in ("load", "camber", "speed", "deflection", "camber_thrust")}
    inner = [r for k, r in enumerate(rows) if 0 < k // 41 < 40 and 0 < k % 41 < 40]
    fit = tc.identify(TIRE.replace(K_m=TIRE.K_m * 1.3), inner + [scalars], free=["K_m"], **PAPER)
    assert fit.counts == {"pressure": 39 * 39, "deflection": 1, "camber_thrust": 1}
    assert fit.values["K_m"] == pytest.approx(TIRE.K_m, rel=1e-5)
    bad = tmp_path / "bad.csv"
    bad.write_text("# load = 4 kN\n# camber = 2 percent\n# speed = 0\nx,y,pressure\n0,0,1\n")
    with pytest.raises(InputError, match=r"bad.csv:2: camber = '2 percent'.*not an angle"):
        tc.read_measurements(bad)
    with pytest.raises(InputError) as e:
        tc.read_measurements(tmp_path / "missing.csv")
    assert e.value.argument == "path"


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tirecasadi", *args], capture_output=True, text=True, timeout=600,
                          cwd=cwd)


def test_cli_round_trip(tmp_path, capsys):
    """tirecasadi tire fit: the example's sensor-mat files to a fitted tire file (the truth within 3
    of the printed standard errors), '-' for stdout; bad input exits 2 and a fit that does not
    converge 3, one line, no file."""
    out = tmp_path / "fitted.toml"
    r = _cli("tire", "fit", "--data", *map(str, FOOTPRINTS), "--free", "K_m,D_xx", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "tc.identify: converged" in r.stdout and f"wrote {out}" in r.stdout and "Traceback" not in r.stderr
    t = tc.load_tire(out)
    assert "tc.identify of K_m, D_xx to 1875 measurements" in t.provenance
    table = {}
    for line in r.stdout.splitlines():          # the parameter rows (the first), not the correlations'
        if line.strip().startswith(("K_m ", "D_xx ")) and len(line.split()) > 5 and line.split()[4].endswith("%"):
            table.setdefault(line.split()[0], line.split())
    for k, true in EXAMPLE_TRUTH.items():
        start, fitted, se = (float(v) for v in table[k][1:4])
        assert start == getattr(TIRE, k) and getattr(t, k) == pytest.approx(fitted, rel=1e-5)
        assert abs(getattr(t, k) - true) <= 3 * se, (k, getattr(t, k), se)
    from tirecasadi import cli
    data = ["tire", "fit", "--data", *map(str, FOOTPRINTS)]
    capsys.readouterr()
    assert cli.main(data + ["--free", "K_m", "--sigma", "pressure=10 kPa", "--out", "-"]) == 0
    got = capsys.readouterr()
    assert got.out.startswith("# tirecasadi tire file") and "tc.identify: converged" in got.err
    assert "sigma^2" in got.err and "pressure 1e+04 Pa" in got.err
    for args, code, text in ((("--free", "K_x"), 2, "free: 'K_x' is not a tire parameter"),
                             (("--free", "K_m", "--max-evaluations", "1"), 3, "the fit did not converge"),
                             (("--free", "K_m", "--sigma", "pressure"), 2, "--sigma: expected COLUMN=VALUE"),
                             (("--free", "K_m", "--sigma", "pressure=10 kN"), 2, "--sigma: pressure:"),
                             (("--free", "K_m", "--cell", "5 mm"), 2, "--cell: expected DX,DY")):
        capsys.readouterr()
        code_got = cli.main(data + list(args) + ["--out", str(tmp_path / "no.toml")])
        err = capsys.readouterr().err
        assert code_got == code and text in err, (args, code_got, err)
        assert "Traceback" not in err and not (tmp_path / "no.toml").exists()
    assert cli.main(["tire", "fit", "--data", str(tmp_path / "missing.csv"), "--free", "K_m"]) == 2
    assert capsys.readouterr().err.startswith("tirecasadi: error: --data: cannot read")
