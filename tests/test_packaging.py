"""The wheel: the generated C is compiled when the wheel is built (setup.py), so the installed
package carries its library, and importing it and solving run no compiler and write nothing
into the package folder (issue 11, "Built, not compiled at first use").

Offline: the wheel is built with the test venv's setuptools (--no-build-isolation, --no-index)
and installed (--no-deps) into a fresh venv that sees this venv's dependencies through a .pth
file (not its editable tirecasadi: a path in a .pth file does not run that folder's .pth files).
"""
from __future__ import annotations

import ctypes
import json
import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LIB = "tirecasadi/_lib/libtirecasadi.so"
C_API = ("tc_work_size", "tc_prepare", "tc_prepare_from_table", "tc_solve", "tc_report", "tc_pressure",
         "tc_solve_many", "tc_solve_full", "tc_ring_solve", "tc_critical_speed")


def _compiler():
    cc = os.environ.get("CC")
    if cc:
        return shutil.which(shlex.split(cc)[0])
    return shutil.which("cc") or shutil.which("gcc")


pytestmark = pytest.mark.skipif(not _compiler(), reason="no C compiler on this machine: building the wheel "
                                "compiles the generated C")

SCRIPT = r"""
import json, sys
import tirecasadi as tc, tirecasadi.compiled as c
theta0 = tc.solve(tc.load_tire(), 4000.0).theta0
# the weak-form belt at the richest basis, from the wheel's library (no compiler at run time)
belt = tc.solve(tc.load_tire(), 4000.0, 0.03, 10.0, basis=(tc.belt.NX_MAX, tc.belt.NY_MAX)).omega1
lib = c.library_path()
# the weak-form belt's sensitivities from the wheel's tangent library (built with it: a C++ compiler here)
dth = tc.sensitivities(tc.load_tire(), 4000.0, 0.03, 10.0, wrt=["K_m"], peak=False)["theta0", "K_m"]
print(json.dumps({"file": tc.__file__, "checkout": c.is_checkout(), "lib": str(lib),
                  "stamp_ok": c._recorded_digest(lib) == c._digest(), "theta0": repr(theta0), "belt": repr(belt),
                  "tangent": str(c.ensure_tangent_library()), "dtheta0": repr(dth),
                  "editable": [m for m in sys.modules if "editable" in m]}))
"""


def _run(cmd, timeout=120, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{r.stdout}\n{r.stderr}"
    return r


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    _run([sys.executable, "-m", "pip", "wheel", ".", "--no-deps", "--no-build-isolation", "--no-index", "-q",
          "-w", str(out)], timeout=300, cwd=ROOT)
    (whl,) = out.glob("tirecasadi-*.whl")
    return whl


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory):
    """(python, package folder, work folder) of the wheel installed in a fresh venv."""
    base = tmp_path_factory.mktemp("installed")
    venv = base / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    py = venv / "bin" / "python"
    site = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"]).stdout.strip())
    deps = dict.fromkeys([sysconfig.get_path("purelib"), sysconfig.get_path("platlib")])
    (site / "_tirecasadi_test_deps.pth").write_text("".join(f"{d}\n" for d in deps))
    _run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "--no-index", "-q", str(wheel)])
    # compilers that record a call and fail: no compiler may run, whatever it is looked up as
    fake = base / "fakebin"
    fake.mkdir()
    for name in ("cc", "gcc", "clang", "c99", "x86_64-linux-gnu-gcc"):
        f = fake / name
        f.write_text(f"#!/bin/sh\necho \"$0 $*\" >> {base / 'compiler_called'}\nexit 1\n")
        f.chmod(0o755)
    return py, site / "tirecasadi", base


def _env(base: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("TIRECASADI") and k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.update(CC="/nonexistent", PATH=f"{base / 'fakebin'}{os.pathsep}{env.get('PATH', '')}",
               TIRECASADI_CACHE=str(base / "cache"))
    return env


def _snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in [folder, *folder.rglob("*")]}


def _chmod_tree(folder: Path, writable: bool):
    for p in [*folder.rglob("*"), folder]:
        if p.is_dir():
            p.chmod(0o755 if writable else 0o555)
        else:
            p.chmod((0o644 | (p.stat().st_mode & 0o111)) if writable else (0o444 | (p.stat().st_mode & 0o111)))


def test_wheel_carries_the_library_and_the_package_data(wheel, tmp_path):
    assert not wheel.name.endswith("-any.whl"), wheel.name          # platform-specific: it holds a binary
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        meta = z.read("tirecasadi-0.1.0.dist-info/WHEEL").decode()
        z.extract(LIB, tmp_path)
    assert "Root-Is-Purelib: false" in meta
    for name in (LIB, "tirecasadi/_lib/libtirecasadi.sha256", "tirecasadi/data/175SR14.toml",
                 "tirecasadi/generated/default_tire.json", "tirecasadi/generated/functions.json.gz",
                 "tirecasadi/generated/tirecasadi_layout.h", "tirecasadi/generated/tirecasadi_registry.h", "tirecasadi/generated/tcg_contact_full_consistent.c",
                 "tirecasadi/csrc/tirecasadi.h", "tirecasadi/csrc/tc_ring.h", "tirecasadi/compiled.py"):
        assert name in names, name
    assert not [n for n in names if n.endswith(".o") or ".data/" in n], "objects or non-root files in the wheel"
    lib = ctypes.CDLL(str(tmp_path / LIB))                          # a plain shared library with the C API
    for sym in C_API:
        assert hasattr(lib, sym), sym


def test_installed_wheel_runs_without_compiler_and_writes_nothing(installed):
    import tirecasadi as tc
    expected = tc.solve(tc.load_tire(), 4000.0).theta0                # the checkout's library
    expected_belt = tc.solve(tc.load_tire(), 4000.0, 0.03, 10.0, basis=(tc.belt.NX_MAX, tc.belt.NY_MAX)).omega1
    py, pkg, base = installed
    before = _snapshot(pkg)
    _chmod_tree(pkg, writable=False)
    try:
        r = _run([str(py), "-c", SCRIPT], cwd=base, env=_env(base))
    finally:
        _chmod_tree(pkg, writable=True)
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert Path(out["file"]).parent == pkg and not out["checkout"] and not out["editable"], out
    assert Path(out["lib"]) == pkg / "_lib" / "libtirecasadi.so"
    assert out["stamp_ok"], "the wheel's recorded source hash differs from compiled._digest() of its sources"
    assert float(out["theta0"]) == expected, (out["theta0"], expected)
    assert float(out["belt"]) == expected_belt, (out["belt"], expected_belt)
    expected_d = tc.sensitivities(tc.load_tire(), 4000.0, 0.03, 10.0, wrt=["K_m"], peak=False)["theta0", "K_m"]
    assert Path(out["tangent"]) == pkg / "_lib" / "libtirecasadi_tangent.so"
    assert float(out["dtheta0"]) == expected_d, (out["dtheta0"], expected_d)
    assert not (base / "compiler_called").exists(), (base / "compiler_called").read_text()
    assert _snapshot(pkg) == before, "the installed package folder changed"


def test_installed_without_library_says_how_to_get_one(installed):
    py, pkg, base = installed
    lib = pkg / "_lib" / "libtirecasadi.so"
    shipped = sorted(p.name for p in lib.parent.iterdir())
    moved = base / "lib.so"
    lib.rename(moved)
    try:
        r = subprocess.run([str(py), "-c", "import tirecasadi as tc; tc.solve(tc.load_tire(), 4000.0)"],
                           capture_output=True, text=True, timeout=60, cwd=base, env=_env(base))
        left = sorted(p.name for p in lib.parent.iterdir())
    finally:
        moved.rename(lib)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("tirecasadi.compiled.LibraryError: no compiled library: "), r.stderr
    assert "make setup" in last and "wheel" in last
    assert not (base / "compiler_called").exists()
    assert left == [n for n in shipped if n != "libtirecasadi.so"], left   # nothing built or written in its place


def test_casadi_backend_without_the_library():
    """No loadable library: backend='casadi' still solves the default tire (its V_c and table come
    from the generated default_tire.json, the pressure grid point by point), agreeing with the
    compiled backend to the solver's tolerance; the compiled backend says how to fix it in one line."""
    code = ("import math, tirecasadi as tc\n"
            "t = tc.load_tire()\n"
            "s = tc.solve(t, 4000.0, math.radians(2), 10 / 3.6, backend='casadi')\n"
            "print(repr(s.theta0), repr(s.omega2), repr(s.lifted.area))\n"
            "try:\n    tc.solve(t, 4000.0)\nexcept RuntimeError as e:\n    print('ERR', e)\n")
    env = dict(os.environ, TIRECASADI_LIB="/nonexistent/libtirecasadi.so")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120,
                       cwd=tempfile.gettempdir())
    assert r.returncode == 0, r.stderr
    first, err = r.stdout.splitlines()[:2]
    th, om, area = (float(v) for v in first.split())
    import math as _m
    import tirecasadi as tc
    c = tc.solve(tc.load_tire(), 4000.0, _m.radians(2), 10 / 3.6, basis="paper")   # casadi's scheme
    assert th == pytest.approx(c.theta0, rel=1e-10) and om == pytest.approx(c.omega2, rel=1e-8)
    assert area == pytest.approx(c.lifted.area, rel=1e-6)
    assert err.startswith("ERR") and "TIRECASADI_LIB" in err
