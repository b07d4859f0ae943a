"""Tables and objects (issue 20, item 4): xarray grids of any shape, solve_many's one summary
PressureMapWarning, short reprs, Tire.to_toml round trips, units in the pandas table."""
import math
import warnings

import numpy as np
import pytest

import tirecasadi as tc

TIRE = tc.load_tire()
W = np.array([3000.0, 4000.0, 5000.0])
AL = np.radians([0.0, 1.0])


def test_xarray_of_a_2d_batch_has_its_axes():
    b = tc.solve_many(TIRE, W[:, None], AL[None, :], 0.0, basis="paper")
    ds = b.to_xarray()
    assert dict(ds.sizes) == {"load": 3, "camber": 2}
    np.testing.assert_array_equal(ds["load"].values, W)
    np.testing.assert_array_equal(ds["camber"].values, AL)
    for Wi in W:
        for ai in AL:
            ref = tc.solve(TIRE, float(Wi), float(ai), basis="paper")
            assert ds.theta0.sel(load=Wi, camber=ai).item() == pytest.approx(ref.theta0, rel=1e-12)
    assert ds.theta0.attrs["units"] == "rad" and ds.iso_Fy.attrs["units"] == "N"


def test_xarray_names_only_the_axes_one_input_spans():
    b = tc.solve_many(TIRE, np.array([[3000.0, 4000.0], [3500.0, 4500.0]]), 0.0, 0.0, basis="paper")
    ds = b.to_xarray()
    assert dict(ds.sizes) == {"dim_0": 2, "dim_1": 2} and ds["load"].dims == ("dim_0", "dim_1")
    b3 = tc.solve_many(TIRE, W[:, None, None], AL[None, :, None], np.array([0.0, 10.0])[None, None, :], basis="paper")
    assert dict(b3.to_xarray().sizes) == {"load": 3, "camber": 2, "speed": 2}
    assert dict(tc.solve_many(TIRE, W, 0.0, 0.0, basis="paper").to_xarray().sizes) == {"load": 3}


def test_solve_many_warns_once_per_batch():
    loads = np.array([2450.0, 2500.0, 4000.0])
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        b = tc.solve_many(TIRE, loads, math.radians(4), 10 / 3.6, basis="paper", pressure_map=True)
    maps = [x for x in w if issubclass(x.category, tc.PressureMapWarning)]
    over = int(np.sum(b.clipped_load_fraction > 1 + tc.layout.CONSTANTS["CLIP_WARN"]))
    assert over >= 1 and len(maps) == 1 and f"{over} of 3 points" in str(maps[0].message)
    # solve warns at the same points
    for Wi, c in zip(loads, b.clipped_load_fraction):
        with warnings.catch_warnings(record=True) as w1:
            warnings.simplefilter("always")
            tc.solve(TIRE, float(Wi), math.radians(4), 10 / 3.6, basis="paper")
        assert any(issubclass(x.category, tc.PressureMapWarning) for x in w1) == (c > 1.05)
    with warnings.catch_warnings():
        warnings.simplefilter("error", tc.PressureMapWarning)
        tc.solve_many(TIRE, W, 0.0, 0.0, basis="paper", pressure_map=True)     # nothing lifted: no warning


def test_reprs_are_short():
    b = tc.solve_many(TIRE, np.linspace(2000.0, 6000.0, 1000), 0.0, 0.0, basis="paper")
    assert len(repr(b)) < 600 and "1000 points" in repr(b)
    assert len(repr(tc.solve(TIRE, 3000.0, basis="paper"))) < 400


@pytest.mark.parametrize("changes", [{}, {"b": 0.13, "K_m": 5e8}, {"D_yy": 200.0}, {"name": "mine", "p": 2.2e5}])
def test_tire_to_toml_reads_back_equal(changes, tmp_path):
    t = TIRE.replace(**changes)
    path = tmp_path / "t.toml"
    text = t.to_toml(path)
    back = tc.load_tire(path)
    assert back == t and back.vector() == t.vector() and back.name == t.name
    assert path.read_text() == text
    for k in ("D_yy",):       # an override stays one, a derived value stays derived
        assert back.derived(k) == t.derived(k)


def test_pandas_table_carries_units():
    df = tc.solve_many(TIRE, W, AL[1], 0.0, basis="paper").to_pandas()
    units = df.attrs["units"]
    assert units["load"] == "N" and units["theta0"] == "rad" and units["iso_Mx"] == "N m"
    assert set(df.columns) <= set(units)
