"""Issue 20, item 6: the .tir bridge (tc.tire_from_tir, `tirecasadi tire from-tir`; docs/tir.md) on
Project Chrono's public PAC2002 files (tests/data/tir/README.md).  The fits use the clamped ends (the
paper's scheme with the full ring: ~3 s a tire; the junction default takes ~1-2 min a tire, each trial
building its ring table) and are checked against an independent solve of the written tire."""
import math
import subprocess
import sys
from pathlib import Path

import functools

import pytest

import tirecasadi as tc
from tirecasadi import tir

DATA = Path(__file__).parent / "data" / "tir"
# file: (rim diameter [in], pressure given [Pa] or None for the file's header comment)
FILES = {"mf_185_80R14.tir": (14, None), "pactest.tir": (15, None), "UAZBUS_Pac02Tire.tir": (16, 2.2e5),
         "Sedan_Pac02Tire.tir": (18, 2.5e5)}       # 185/80R14, 235/60R15, 225/75R16, 245/40R18 (low profile)


@functools.lru_cache(maxsize=None)
def _tire(name, pressure=None):
    """The clamped-ends fit of a file, once per test session (~3 s each)."""
    return tc.tire_from_tir(DATA / name, pressure=pressure, ends="clamped")


def test_reader_handles_sections_quotes_comments_tables_and_units(tmp_path):
    f = tmp_path / "x.tir"
    f.write_text("[MDI_HEADER]\nFILE_TYPE ='tir'\n! : COMMENT : Infl. pressure (Pa) 190000\n"
                 "$---- units\n[UNITS]\nLENGTH = 'mm' $ millimetres\nFORCE = 'newton'\n[MODEL]\n"
                 "PROPERTY_FILE_FORMAT = 'MF_61 $not a comment' $ a comment\nFITTYP = 61\n"
                 "[DIMENSION]\nUNLOADED_RADIUS = 376.0 ! mm\nWIDTH = 1.85D+02\nRIM_RADIUS = 177.8\n"
                 "[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 1.0\n[VERTICAL]\nFNOMIN = 3800\n"
                 "VERTICAL_STIFFNESS = 175\n")
    t = tir.read_tir(f)
    assert t.sections["MODEL"]["PROPERTY_FILE_FORMAT"] == "MF_61 $not a comment"
    assert t.sections["DIMENSION"] == {"UNLOADED_RADIUS": 376.0, "WIDTH": 185.0, "RIM_RADIUS": 177.8}
    assert t.sections["SHAPE"] == {}
    assert tir._unit_factor(t, "LENGTH", "meter", "meter") == pytest.approx(1e-3)
    # the pressure from the header comment; 175 N/mm in mm units is 175e3 N/m
    assert tir._pressure(t, None, 1.0)[0] == 190000.0
    mm = tc.tire_from_tir(f, ends="clamped")
    assert mm.a == pytest.approx(0.376 - 0.016) and "VERTICAL_STIFFNESS 175000 N/m" in mm.provenance


def test_bad_files_and_keys_are_input_errors_naming_them(tmp_path):
    with pytest.raises(tc.InputError) as e:
        tc.tire_from_tir(tmp_path / "none.tir")
    assert e.value.argument == "path" and "none.tir" in str(e.value)
    b = tmp_path / "bin.tir"
    b.write_bytes(b"\x7fELF\x00\x01[UNITS]\n")
    with pytest.raises(tc.InputError, match="binary") as e:
        tc.tire_from_tir(b)
    assert e.value.argument == "path"
    src = (DATA / "mf_185_80R14.tir").read_text()
    cut = tmp_path / "cut.tir"
    cut.write_text("\n".join(l for l in src.splitlines() if not l.startswith("VERTICAL_STIFFNESS")))
    with pytest.raises(tc.InputError) as e:
        tc.tire_from_tir(cut)
    assert e.value.argument == "VERTICAL_STIFFNESS" and str(cut) in str(e.value)
    with pytest.raises(tc.InputError) as e:          # a PAC2002 file without a pressure
        tc.tire_from_tir(DATA / "Sedan_Pac02Tire.tir")
    assert e.value.argument == "NOMPRES" and "pressure=" in str(e.value)
    with pytest.raises(tc.InputError) as e:
        tc.tire_from_tir(DATA / "Sedan_Pac02Tire.tir", pressure=-1.0)
    assert e.value.argument == "pressure"


def test_a_tire_outside_the_model_s_ranges_is_refused_by_the_c_rules():
    """7 bar is above the pressure range (TIRE_RANGE p <= 600 kPa): the rules' TireFileError, naming p
    and the file, before any fit."""
    with pytest.raises(tc.TireFileError) as e:
        tc.tire_from_tir(DATA / "mf_185_80R14.tir", pressure=7e5, ends="clamped")
    assert e.value.argument == "p" and "physical range" in str(e.value) and "mf_185_80R14.tir" in str(e.value)


@pytest.mark.parametrize("name", list(FILES))
def test_chrono_pac2002_files_map_and_meet_their_vertical_stiffness(name):
    rim_in, p = FILES[name]
    t = _tire(name, p)
    f = tir.read_tir(DATA / name)
    d, v = f.sections["DIMENSION"], f.sections["VERTICAL"]
    assert d["RIM_RADIUS"] * 2 / 0.0254 == pytest.approx(rim_in, abs=0.1)
    # the geometric rules of docs/tir.md, recomputed from the file
    assert t.a == pytest.approx(d["UNLOADED_RADIUS"] - 0.016, rel=1e-12)
    assert t.b == pytest.approx(d["WIDTH"] * 120 / 175, rel=1e-12)
    assert t.r_C == pytest.approx(d["RIM_RADIUS"] + 0.47 * (d["UNLOADED_RADIUS"] - d["RIM_RADIUS"]), rel=1e-12)
    assert t.r_D == pytest.approx(t.a - 0.005, rel=1e-12)
    assert t.p == (p if p is not None else {"mf_185_80R14.tir": 1.9e5, "pactest.tir": 2e5}[name])
    # the fit meets VERTICAL_STIFFNESS at FNOMIN: an independent solve of the tire (the paper's scheme on
    # the tire's table, not the extrapolated full ring the fit used: they agree to ~1e-7), within the
    # fit's tolerance 1e-3 and the table's error
    s = tc.solve(t, v["FNOMIN"], ends="clamped", basis="paper")
    assert v["FNOMIN"] / s.deflection == pytest.approx(v["VERTICAL_STIFFNESS"], rel=2e-3)
    assert t.K_r0 != tc.load_tire().K_r0 and t.K_t == tc.load_tire().K_t   # K_r0 fitted, the rest kept
    prov = t.provenance
    assert name in prov and "targets met" in prov and "contact length: not fitted" in prov
    assert "camber stiffness" in prov and "not fitted" in prov


def test_the_file_s_camber_stiffness_is_reported_beside_the_model_s():
    """185/80R14 at FNOMIN = 3800 N, by hand from its coefficients: K_ya = PKY1 Fz0 sin(2 atan(1/PKY2)),
    K_yg = K_ya PHY3 + Fz PVY3 (dfz = 0) = -54.95 N/deg (docs/sources.md quotes 57-64 N/deg at 4 kN)."""
    f = tir.read_tir(DATA / "mf_185_80R14.tir")
    kya = -12.536 * 3800 * math.sin(2 * math.atan(1 / 1.3856))
    k = kya * 0.037561 + 3800 * -0.38166
    got, how = tir.camber_stiffness(f, 3800.0)
    assert got == pytest.approx(k, rel=1e-12) and "PAC2002" in how
    assert k * math.pi / 180 == pytest.approx(-54.95, abs=0.01)
    t = _tire("mf_185_80R14.tir")
    assert f"file {k:.6g} N/rad" in t.provenance and "model -" in t.provenance


def test_cli_from_tir_writes_a_tire_file_that_loads_back(tmp_path):
    out = tmp_path / "t.toml"
    cli = [sys.executable, "-m", "tirecasadi.cli", "tire", "from-tir"]
    r = subprocess.run(cli + [str(DATA / "Sedan_Pac02Tire.tir"), "--pressure", "250 kPa", "--ends", "clamped",
                              "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    back = tc.load_tire(out)
    direct = _tire("Sedan_Pac02Tire.tir", 2.5e5)
    assert back.vector() == direct.vector() and back.provenance == direct.provenance
    assert back.name == "Sedan_Pac02Tire"
    for args, where in (([str(tmp_path / "no.tir")], "FILE"), ([str(DATA / "Sedan_Pac02Tire.tir")], "NOMPRES"),
                        ([str(DATA / "Sedan_Pac02Tire.tir"), "--pressure", "2 m"], "--pressure")):
        r = subprocess.run(cli + args + ["--out", str(tmp_path / "x.toml")], capture_output=True, text=True,
                           timeout=300)
        assert r.returncode == 2 and f"error: {where}" in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert not (tmp_path / "x.toml").exists()
