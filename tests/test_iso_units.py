"""Issue 11, items 2, 3, 5: the ISO 8855 / TYDEX-W view, units in the API and in tire
files, and batches as tables."""
import math
import tomllib
from importlib import resources

import numpy as np
import pint
import pytest

import tirecasadi as tc
from tirecasadi import iso
from tirecasadi.errors import InputError, TireFileError
from tirecasadi.tire import tire_from_dict

TIRE = tc.load_tire()
U = pint.UnitRegistry()


# ---------------------------------------------------------------- the ISO view
def test_transformation_on_a_hand_made_case():
    """A rectangle 2c x b with q = q0 + q1 x + q2 y in the paper's frame: W = 2bc q0,
    int int x q = q1 (2c) b^3/12, int int y q = q2 b (2c)^3/12 by hand.  In ISO axes (X = y,
    Y = -x): Fz = W, Mx = int int Y q = -q1 (2c) b^3/12, My = -int int X q, the centre of
    pressure (X, Y) = (int int y q, -int int x q) / W; a point (X, Y) is the paper's (-Y, X)."""
    c, b, q0, q1, q2 = 0.065, 0.12, 2e5, -1e6, 3e5
    W, Mx_p, My_p = q0 * 2 * b * c, q1 * 2 * c * b**3 / 12, q2 * b * (2 * c) ** 3 / 12
    got = iso.quadrature_moments(lambda x, y: q0 + q1 * x + q2 * y, c, 0.0, b)
    np.testing.assert_allclose(got, [W, Mx_p, My_p], rtol=1e-9)
    v = iso.from_moments(W, 0.02, 5.0, c, b, *got)
    assert v.Fz == W and v.Fy == 5.0 and v.inclination == -0.02
    assert v.Mx == pytest.approx(-Mx_p, rel=1e-9) and v.My == pytest.approx(-My_p, rel=1e-9)
    assert v.center_of_pressure[0] == pytest.approx(My_p / W, rel=1e-9)       # along travel
    assert v.center_of_pressure[1] == pytest.approx(-Mx_p / W, rel=1e-9)      # to the left
    assert v.contact_length == 2 * c and v.contact_width == b and v.contact_area == pytest.approx(2 * b * c)
    x, y = iso.paper_points(0.01, 0.02)
    assert (float(x), float(y)) == (-0.02, 0.01)


@pytest.mark.parametrize("deg,kmh", [(0.0, 0.0), (2.0, 10.0), (-1.0, 60.0), (4.0, 30.0)])
def test_iso_moments_closed_form_against_quadrature(deg, kmh):
    """Solution.iso (the pressure_moments Function: the closed-form integrals of (56), (60) and
    of y q) against Gauss-Legendre of the solution's own q (exact for its polynomial): 1e-9."""
    s = tc.solve(TIRE, 4000.0, math.radians(deg), kmh / 3.6, basis="paper")
    W, Mx_p, My_p = iso.quadrature_moments(lambda x, y: s.pressure(x, y, clip=False), s.patch.c,
                                           math.tan(s.patch.beta), TIRE.b)
    v = s.iso
    assert W == pytest.approx(4000.0, rel=1e-9)
    assert v.Mx == pytest.approx(-Mx_p, rel=1e-9, abs=1e-9)
    assert v.My == pytest.approx(-My_p, rel=1e-9, abs=1e-9)
    assert v.contact_area == pytest.approx(s.patch.area, rel=1e-12)


def test_inclination_is_minus_camber_and_the_signs_follow():
    """gamma = -alpha: negative inclination (top towards +Y) is the paper's camber > 0, which
    loads side 1 (+Y): Fy > 0 (camber thrust towards the lean), Mx > 0, centre of pressure at +Y;
    positive gamma mirrors all three.  At V > 0 the centre of pressure moves forward on the default
    junction ends (X > 0: the tread's damping at its entry, tests/test_conclusions.py's conclusion 4),
    back on the clamped ends (X < 0, conclusion 4 as printed)."""
    a = tc.solve(TIRE, 4000.0, inclination=math.radians(-2), speed=10.0)
    b = tc.solve(TIRE, 4000.0, math.radians(2), 10.0)
    assert a.z.tolist() == b.z.tolist() and a.iso.inclination == pytest.approx(math.radians(-2))
    assert a.iso.Fy > 0 and a.iso.Mx > 0 and a.iso.center_of_pressure[1] > 0 and a.iso.center_of_pressure[0] > 0
    c = tc.solve(TIRE, 4000.0, inclination=math.radians(-2), speed=10.0, ends="clamped")
    assert c.iso.Fy > 0 and c.iso.Mx > 0 and c.iso.center_of_pressure[1] > 0 and c.iso.center_of_pressure[0] < 0
    m = tc.solve(TIRE, 4000.0, inclination=math.radians(2), speed=10.0)
    assert m.iso.Fy == pytest.approx(-a.iso.Fy, rel=1e-9)
    assert m.iso.Mx == pytest.approx(-a.iso.Mx, rel=1e-8)
    assert m.iso.center_of_pressure[0] == pytest.approx(a.iso.center_of_pressure[0], rel=1e-8)
    X, Y = 0.02, 0.03
    assert a.pressure_iso(X, Y) == a.pressure(-Y, X)


# ---------------------------------------------------------------- units
def test_quantities_of_any_registry():
    other = pint.UnitRegistry()
    ref = tc.solve(TIRE, 4000.0, math.radians(2), 30 / 3.6)
    for W, al, V in ((4 * U.kN, 2 * U.deg, 30 * U("km/h")), (4000 * other.N, 2 * other.deg, 30 * other("km/h"))):
        s = tc.solve(TIRE, W, al, V)
        assert s.theta0 == pytest.approx(ref.theta0, rel=1e-14)
    b = tc.solve_many(TIRE, np.array([3.0, 4.0]) * U.kN, 2 * U.deg, 30 * U("km/h"))
    assert b.theta0[1] == pytest.approx(ref.theta0, rel=1e-12)


@pytest.mark.parametrize("kw,name", [({"load": 4 * U.m}, "load"), ({"load": 4000.0, "camber": 2 * U.percent}, "camber"),
                                     ({"load": 4000.0, "speed": 3 * U.N}, "speed"),
                                     ({"load": 4000.0, "camber": 0.01, "inclination": 0.01}, "inclination")])
def test_wrong_quantities_are_named(kw, name):
    with pytest.raises(InputError) as e:
        tc.solve(TIRE, **kw)
    assert e.value.argument == name


def _doc():
    return tomllib.loads(resources.files("tirecasadi").joinpath("data/175SR14.toml").read_text())


def test_tire_file_units_convert():
    doc = _doc()
    doc["inflation"]["p"] = {"value": 180.0, "unit": "kPa"}
    doc["geometry"]["b"] = {"value": 12.0, "unit": "cm"}
    doc["contact_belt"]["E_c"] = {"value": 180.0, "unit": "GPa"}
    doc["contact_belt"]["alpha0"] = {"value": math.degrees(0.349), "unit": "deg"}
    t = tire_from_dict(doc)
    assert t.p == pytest.approx(TIRE.p) and t.b == pytest.approx(TIRE.b) and t.E_c == pytest.approx(TIRE.E_c)
    assert t.alpha0 == pytest.approx(TIRE.alpha0, rel=1e-12)


@pytest.mark.parametrize("unit", ["kg", "kPaa", "percent"])
def test_tire_file_wrong_units_are_named(unit):
    doc = _doc()
    doc["inflation"]["p"] = {"value": 180.0, "unit": unit}
    with pytest.raises(TireFileError) as e:
        tire_from_dict(doc)
    assert e.value.argument == "inflation.p"


# ---------------------------------------------------------------- tables
def test_grid_batch_as_xarray_and_pandas():
    W, al, V = np.array([2000.0, 4000.0]), np.radians([0.0, 1.0, 2.0]), np.array([0.0, 10.0])
    b = tc.solve_many(TIRE, W[:, None, None], al[None, :, None], V[None, None, :])
    ds = b.to_xarray()
    assert dict(ds.sizes) == {"load": 2, "camber": 3, "speed": 2}
    np.testing.assert_array_equal(ds["theta0"].values, b.theta0)
    assert ds["iso_Mx"].attrs["units"] == "N m"
    s = tc.solve(TIRE, 4000.0, al[2], 10.0)
    assert float(ds["iso_Mx"].sel(load=4000.0, camber=al[2], speed=10.0)) == pytest.approx(s.iso.Mx, rel=1e-9)
    df = b.to_pandas()
    assert len(df) == 12 and set(["load", "camber", "speed", "iso_Fy", "converged"]) <= set(df.columns)
    flat = tc.solve_many(TIRE, [3000.0, 4000.0, 5000.0], 0.01).to_xarray()
    assert dict(flat.sizes) == {"load": 3}      # the axis the one varying input spans is named after it


def test_c_entry_of_the_moments_equals_the_function():
    """tc_pressure_moments (the C API, used by the FMU) is the same generated Function as
    Solution.iso's: equal to round-off."""
    from tirecasadi import compiled, condensed
    s = tc.solve(TIRE, 4000.0, math.radians(2), 10.0, basis="paper")
    st, m = compiled.pressure_moments(condensed.prepared(TIRE), [4000.0, math.radians(2), 10.0], s.z)
    assert st == compiled.CONVERGED
    v = s.iso
    assert m[0] == pytest.approx(4000.0, rel=1e-9)
    assert -m[1] == pytest.approx(v.Mx, rel=1e-12) and -m[2] == pytest.approx(v.My, rel=1e-12)


def test_map_points_take_lengths():
    """Solution.pressure, wbar, pressure_iso and Sensitivities.pressure take pint lengths (mm here)
    as their SI values; a point that is no length is named (a review found 10 mm read as 10 m)."""
    from tirecasadi import sensitivity
    t = tc.load_tire()
    for kw in ({"basis": "paper"}, {}):
        sol = tc.solve(t, 4000.0, 0.03, 2.0, **kw)
        x, y = np.array([0.0, 12.0, -30.0]), np.array([10.0, -20.0, 5.0])
        for f in (sol.pressure, sol.wbar, sol.pressure_iso):
            np.testing.assert_array_equal(f(x * U.mm, y * U.mm), f(x / 1e3, y / 1e3))
        with pytest.raises(InputError) as e:
            sol.pressure(1 * U.N, 0.0)
        assert e.value.argument == "x"
    S = sensitivity.sensitivities(t, 4000.0, 0.03, 2.0, basis="paper", wrt=["load"])
    np.testing.assert_array_equal(S.pressure(x * U.mm, y * U.mm, "load"), S.pressure(x / 1e3, y / 1e3, "load"))
    assert np.all(S.pressure(x / 1e3, y / 1e3, "load")[:1] != 0)
