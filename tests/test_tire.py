"""Tire files: the default loads; unknown, missing and non-physical keys are named."""
import dataclasses
import json
import math
import tomllib
from importlib import resources

import pytest

import tirecasadi as tc
from tirecasadi.errors import TireFileError
from tirecasadi import layout
from tirecasadi.tire import SPEC

DEFAULT = tomllib.loads(resources.files("tirecasadi").joinpath("data/175SR14.toml").read_text())


def _toml(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return json.dumps(v) if isinstance(v, str) else repr(v)  # JSON strings are TOML basic strings


def write(tmp_path, doc):
    lines = []
    for sec, entries in doc.items():
        lines.append(f"[{sec}]")
        for k, e in entries.items():
            if isinstance(e, dict):
                lines.append(f"{k} = {{ " + ", ".join(f"{kk} = {_toml(vv)}" for kk, vv in e.items()) + " }")
            else:
                lines.append(f"{k} = {_toml(e)}")
    path = tmp_path / "t.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def modified(section, key, field=None, value=None, drop=False):
    doc = {s: dict(v) for s, v in DEFAULT.items()}
    if drop:
        del doc[section][key]
    elif field is None:
        doc[section][key] = value
    else:
        doc[section][key] = {**doc[section][key], field: value}
    return doc


def test_default_tire():
    t = tc.load_tire()
    assert t.a == 0.305 and t.p == 0.18e6 and set(t.notes) == set(SPEC) - set(layout.DERIVED)
    # eq (37) gives a positive circumferential tension of the expected order (p a ~ 55 kN/m)
    assert 10e3 < t.N_y < 60e3 and t.N_x > 0


def test_roundtrip_file(tmp_path):
    assert tc.load_tire(write(tmp_path, DEFAULT)) == tc.load_tire()


@pytest.mark.parametrize("doc, key", [
    (modified("geometry", "a", drop=True), "geometry.a"),
    (modified("geometry", "wheelbase", value=1.0), "geometry.wheelbase"),
    (modified("belt", "D_x", "value", -6.0), "D_x"),
    (modified("geometry", "b", "value", 0.0), "b"),
    (modified("sidewall", "K_r0", "value", float("nan")), "K_r0"),
    (modified("sidewall", "kappa_r", "value", 0.9), "kappa_r"),
    (modified("belt", "rho", "unit", "g/cm^3"), "belt.rho"),
    (modified("belt", "Gamma", "value", "stiff"), "belt.Gamma"),
    (modified("inflation", "phi_D", "value", 0.3), "phi_D"),   # N_y < 0 by eq (37)
])
def test_bad_files_name_the_key(tmp_path, doc, key):
    with pytest.raises(tc.TireFileError) as e:
        tc.load_tire(write(tmp_path, doc))
    assert isinstance(e.value, ValueError)
    assert str(e.value).startswith(key), str(e.value)


def test_missing_file():
    with pytest.raises(tc.TireFileError, match="no tire file"):
        tc.load_tire("/nonexistent/tire.toml")


def test_replace_validates():
    with pytest.raises(tc.TireFileError, match="^K_s"):
        tc.load_tire().replace(K_s=-1.0)
    assert tc.load_tire().replace(K_s=2e5).K_s == 2e5
    assert math.isclose(tc.load_tire().replace(p=0.2e6).N_y / tc.load_tire().N_y, 0.2 / 0.18)


def test_default_tire_meets_the_calibration_targets():
    """The calibration's targets (docs/model.md, "Calibration") at 4 kN, 0 deg, 0 km/h: secant
    vertical stiffness 175 N/mm and patch length 2c = 130 mm.  The fit left 0.1 % on each;
    a change of the tire that moves either (say the membrane stiffness leaking into zero
    camber) fails here."""
    import tirecasadi as tc
    s = tc.solve(tc.load_tire(), 4000.0, 0.0, 0.0)
    assert 4000.0 / s.deflection == pytest.approx(175e3, rel=1e-3)
    assert 2 * s.patch.c == pytest.approx(0.130, rel=1e-3)


@pytest.mark.parametrize("key,value", [("K_t", 0.0), ("K_m", 1e-30), ("E_c", 1e15), ("a", 2.0), ("n_c", 50.0)])
def test_physical_ranges_name_the_key_and_range(tmp_path, key, value):
    """A value inside the mathematical bounds but outside the physical range (layout
    TIRE_RANGE): refused by load_tire and by a solve of a programmatic Tire, naming the key."""
    import tirecasadi as tc
    text = resources.files("tirecasadi").joinpath("data/175SR14.toml").read_text()
    sec = tc.layout.TIRE[tc.layout.TIRE_NAMES.index(key)][1]
    doc = tomllib.loads(text)
    doc[sec][key]["value"] = value
    path = tmp_path / "t.toml"
    path.write_text("\n".join(f"[{s}]\n" + "\n".join(f"{k} = {v!r}" if not isinstance(v, dict) else
                                                      f"{k} = {{ value = {v['value']!r}, unit = \"{v['unit']}\" }}"
                                                      for k, v in e.items()) for s, e in doc.items()))
    with pytest.raises(TireFileError) as e:
        tc.load_tire(path)
    assert e.value.argument == key and "physical range" in str(e.value)
    t = tc.load_tire()
    bad = t.replace(**{key: value}) if key != "a" else None
    if bad is not None:
        with pytest.raises(TireFileError) as e:
            tc.solve(bad, 4000.0)
        assert e.value.argument == key


def test_critical_speed_floor():
    """A tire whose free belt has its standing-wave onset below CRITICAL_SPEED_MIN is refused by
    name: heavy and soft in every parameter within its range."""
    import tirecasadi as tc
    t = tc.load_tire().replace(rho=100.0, I=0.1, K_t=1e4, K_r0=1e4, D_x=0.05, D_yy=0.1, p=0.05e6)
    with pytest.raises(TireFileError) as e:
        tc.solve(t, 2000.0)
    assert e.value.argument == "critical_speed"


# ---------------------------------------------------------------- derived parameters (layout DERIVED)
def test_derived_parameters_follow_their_sources():
    """D_yy = D_x/b, I = rho b^3/12, D_z = h E_y b^3/12, D_xy = 0.3 sqrt(D_xx D_yy), D_ss =
    (sqrt(D_xx D_yy) - D_xy)/2, each written here from its rule's text, not from the Function;
    replace() of a source updates them (issue 18, item 5).  1e-12: float round-off of a few ops."""
    t = tc.load_tire()

    def expected(t):
        g = math.sqrt(t.D_xx * t.D_yy)
        return {"D_yy": t.D_x / t.b, "I": t.rho * t.b**3 / 12, "D_z": t.membrane_stiffness() * t.b**3 / 12,
                "D_xy": 0.3 * g, "D_ss": (g - 0.3 * g) / 2}
    for tt in (t, t.replace(D_x=2.0), t.replace(b=0.13), t.replace(rho=20.0, D_xx=500.0), t.replace(n_c=900.0)):
        for k, v in expected(tt).items():
            assert getattr(tt, k) == pytest.approx(v, rel=1e-12), k
        assert not tt.overrides
    assert t.replace(D_x=2.0).D_yy != t.D_yy and t.replace(b=0.13).I != t.I and t.replace(b=0.13).D_z != t.D_z


def test_an_override_is_kept_and_can_be_dropped():
    t = tc.load_tire().replace(D_yy=50.0)
    assert t.D_yy == 50.0 and t.overrides == {"D_yy"} and not t.derived("D_yy") and t.derived("D_xy")
    assert t.D_xy == pytest.approx(0.3 * math.sqrt(t.D_xx * 50.0), rel=1e-12)   # D_xy uses the override
    assert t.replace(D_x=2.0).D_yy == 50.0                                       # the override stays
    assert t.replace(D_yy=None).D_yy == pytest.approx(t.D_x / t.b, rel=1e-12)


def test_a_stale_derived_value_is_refused_naming_both_keys(tmp_path):
    """A derived value written without `override = true` must agree with its rule to DERIVED_TOL
    (0.5 %: three significant figures); otherwise the file is refused, naming the key and its sources."""
    t0 = tc.load_tire()
    ok = modified("contact_belt", "D_yy", value={"value": float(f"{t0.D_x / t0.b:.4g}"), "unit": "N m"})   # = D_x / b
    assert tc.load_tire(write(tmp_path, ok)).D_yy == pytest.approx(t0.D_x / t0.b, rel=1e-3)
    bad = modified("contact_belt", "D_yy", value={"value": 50.0, "unit": "N m"})
    with pytest.raises(TireFileError, match=r"contact_belt\.D_yy.*contradicts.*belt\.D_x, geometry\.b"):
        tc.load_tire(write(tmp_path, bad))
    over = modified("contact_belt", "D_yy", value={"value": 50.0, "unit": "N m", "override": True})
    t = tc.load_tire(write(tmp_path, over))
    assert t.D_yy == 50.0 and t.overrides == {"D_yy"}
    with pytest.raises(TireFileError, match=r"belt\.D_x.*not a derived parameter"):
        tc.load_tire(write(tmp_path, modified("belt", "D_x", "override", True)))
    with pytest.raises(TireFileError, match="override must be true or false"):
        tc.load_tire(write(tmp_path, modified("contact_belt", "D_yy", value={"value": 50.0, "override": 1})))
    # the dataclass itself refuses a stale derived value (dataclasses.replace bypasses the rule)
    import dataclasses
    with pytest.raises(TireFileError, match="D_xy.*contradicts"):
        dataclasses.replace(tc.load_tire(), D_xy=37.0)


def test_the_template_round_trips_derived_and_overridden(tmp_path):
    t = tc.load_tire().replace(D_z=2500.0, D_x=1.5)
    path = tmp_path / "t.toml"
    path.write_text(tc.tire_template("x", t))
    u = tc.load_tire(path)
    assert u.overrides == {"D_z"} and u.D_z == 2500.0 and u.D_yy == pytest.approx(1.5 / t.b)


def test_the_c_rule_is_the_python_rule():
    """tc_tire_derived (C, the FMU's) and Tire (Python) call the one generated rule: bit-equal."""
    import ctypes
    import numpy as np
    from tirecasadi import compiled
    t = tc.load_tire().replace(D_x=2.0, b=0.13, D_xy=10.0)
    lib = compiled.clib()
    vec = np.array(t.vector())
    vec[[layout.TIRE_NAMES.index(k) for k in layout.DERIVED]] = 0.0     # the C must compute them
    vec[layout.TIRE_NAMES.index("D_xy")] = 10.0
    mask = (ctypes.c_int * len(layout.DERIVED))(*[int(k in t.overrides) for k in layout.DERIVED])
    out = np.zeros(layout.N_TIRE)
    work = np.zeros(lib.tc_work_size())
    assert lib.tc_tire_derived(compiled._p(vec), mask, compiled._p(out), compiled._p(work)) == 0
    assert out.tolist() == t.vector()


def test_a_binary_file_is_a_tire_file_error_naming_it(tmp_path):
    """load_tire of a file that is not text (issue 19: it raised a bare UnicodeDecodeError): a
    TireFileError naming the path."""
    path = tmp_path / "t.toml"
    path.write_bytes(bytes(range(128, 256)))
    with pytest.raises(TireFileError) as e:
        tc.load_tire(path)
    assert e.value.argument == "path" and str(path) in str(e.value)


def test_a_pickled_tire_hashes_as_one_made_there():
    """A Tire sent to another process (a Dask worker) keeps its hash; it must equal that of the same
    tire made there, or the worker's table lookups (keyed by the tire) miss.  Subprocess: a fresh
    string-hash seed, as a worker has."""
    import pickle
    import subprocess
    import sys
    t = tc.load_tire()
    code = ("import pickle, sys, tirecasadi as tc; t = pickle.loads(sys.stdin.buffer.read()); "
            "u = tc.load_tire(); print(hash(t) == hash(u) and t == u)")
    out = subprocess.run([sys.executable, "-c", code], input=pickle.dumps(t), capture_output=True, check=True,
                         env={**__import__("os").environ, "PYTHONHASHSEED": "random"})
    assert out.stdout.decode().strip() == "True"
