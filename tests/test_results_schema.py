"""Results from the schema (issue 19, item 2): every output of the report schema (layout REPORT)
reaches Solution, Batch, the tables' units, the CLI's columns and the FMU's outputs by one rule,
with the same values; so a new output touches the schema and its derivation only
(docs/model.md, "Where to change what": derive/layout.py REPORT and derive/functions.py
report_rows, then `make regenerate`)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import cli, layout
from tirecasadi.fmu import OUTPUTS, REPORT_OUTPUTS

TIRE = tc.load_tire()
SCALARS = [n for n in layout.REPORT_NAMES if not (n[0] == "a" and n[1:].isdigit())]   # (its own copy: the check)


@pytest.mark.parametrize("kw", [{"basis": "paper"}, {}, {"ends": "clamped"}])
def test_every_report_output_is_on_solution_and_batch_alike(kw):
    """Solution's and Batch's report properties are the report vector's entries (same index, same
    value: solve and solve_many solve the same point), for the paper scheme and both belts."""
    s = tc.solve(TIRE, 4000.0, math.radians(2), 10.0, **kw)
    b = tc.solve_many(TIRE, [4000.0], math.radians(2), 10.0, **kw)
    assert list(s.report) == list(layout.REPORT_NAMES) == list(b.report)
    for name in layout.REPORT_NAMES:
        v, bv = getattr(s, name), getattr(b, name)[0]
        assert (math.isnan(v) and math.isnan(bv)) or v == pytest.approx(bv, rel=1e-9, abs=1e-12), name
    assert s.patch.ybar1 == s.ybar1 or kw.get("ends", "junction") == "junction"   # the junction's map is the rectangle
    assert s.ring_end == tc.RingEnd(s.zeta, s.shear, s.torque, s.moment)
    with pytest.raises(AttributeError):
        s.theta0 = 0.0                                      # immutable, as the dataclass was


def test_tables_columns_and_fmu_outputs_follow_the_schema():
    """Each report scalar has a column in Batch's tables with its schema unit, a column in the CLI's
    scalars and sweep CSV named by its unit, and an FMU output report.<name> in the schema's unit."""
    units = tc.Batch.units()
    report_units = dict(layout.REPORT)
    for name in SCALARS:
        assert name in tc.Batch.FIELDS and units[name] == report_units[name]
        assert cli.column(name, report_units[name]) in cli.SWEEP_FIELDS
    assert list(REPORT_OUTPUTS) == SCALARS
    fmu_units = {o[0]: o[1] for o in OUTPUTS}
    assert all(fmu_units[f"report.{n}"] == report_units[n] for n in SCALARS)
    s = tc.solve(TIRE, 4000.0, basis="paper")
    sc = cli.scalars(s)
    assert all(sc[cli.column(n, report_units[n])] == getattr(s, n) for n in SCALARS)


def test_pandas_and_xarray_carry_the_units():
    """to_pandas has the units in attrs (it had none), to_xarray on each variable; both from Batch.units."""
    b = tc.solve_many(TIRE, np.array([3000.0, 4000.0]), 0.0, 0.0, basis="paper")
    df = b.to_pandas()
    assert df.attrs["units"]["theta0"] == "rad" and df.attrs["units"]["iso_Mx"] == "N m"
    assert set(df.attrs["units"]) <= set(df.columns) and "zeta" in df.columns
    ds = b.to_xarray()
    assert ds["moment"].attrs["units"] == "N m" and ds["iso_contact_area"].attrs["units"] == "m^2"
