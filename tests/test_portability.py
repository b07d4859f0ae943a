"""The glibc floor (issue 20, item 7): the library and the FMU's binary require no glibc symbol
version above GLIBC_2.17 (manylinux_2_17 / manylinux2014), so the wheel and the FMU load on
RHEL 8, Ubuntu 20.04 and older.  tirecasadi/_build.py forces csrc/tc_glibc_floor.h into every
compile on x86-64 glibc, which binds pthread_create, pow and the like to GLIBC_2.2.5.

The symbol versions are read from the ELF file itself (.dynsym, .gnu.version, .gnu.version_r:
no tool needed; cross-checked with objdump -T where it is installed).  The pinned functions are
checked to compute what the newest versions do: the pinned library's tc.solve bit for bit against
a library built without the floor, and the math functions of this machine's libm directly
(dlvsym: old and new version side by side).
"""
from __future__ import annotations

import ctypes
import json
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tirecasadi import _build, compiled

pytestmark = pytest.mark.skipif(not _build.glibc_x86_64(), reason="the glibc floor applies to x86-64 glibc Linux "
                                "only (elsewhere nothing is pinned)")

FLOOR = _build.GLIBC_FLOOR

SHT_DYNAMIC, SHT_DYNSYM, SHT_VERNEED, SHT_VERSYM = 6, 11, 0x6ffffffe, 0x6fffffff
DT_NEEDED = 1


def _version(v: str) -> tuple[int, ...]:
    return tuple(int(x) for x in v.split("_", 1)[1].split("."))


def elf_requirements(path) -> tuple[list[str], list[tuple[str, str, str]]]:
    """(DT_NEEDED libraries, [(symbol, library, version)] of the versioned undefined symbols) of an
    ELF64 little-endian shared object, from its section headers."""
    data = Path(path).read_bytes()
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, f"{path}: not an ELF64 little-endian file"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, _ = struct.unpack_from("<HHH", data, 0x3A)
    secs = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]

    def section(kind):
        return next(s for s in secs if s[1] == kind)

    def cstr(strtab, off):
        start = strtab[4] + off
        return data[start:data.index(b"\0", start)].decode()

    dyn = section(SHT_DYNAMIC)
    dynstr = secs[dyn[6]]
    needed = []
    for off in range(dyn[4], dyn[4] + dyn[5], 16):
        tag, val = struct.unpack_from("<qQ", data, off)
        if tag == DT_NEEDED:
            needed.append(cstr(dynstr, val))

    vn = section(SHT_VERNEED)
    vnstr = secs[vn[6]]
    versions = {}                    # version index -> (library, version name)
    off = vn[4]
    while True:
        _, cnt, file_, aux, nxt = struct.unpack_from("<HHIII", data, off)
        a = off + aux
        for _ in range(cnt):
            _, _, other, name, anext = struct.unpack_from("<IHHII", data, a)
            versions[other] = (cstr(vnstr, file_), cstr(vnstr, name))
            a += anext
        if not nxt:
            break
        off += nxt

    sym, versym = section(SHT_DYNSYM), section(SHT_VERSYM)
    symstr = secs[sym[6]]
    required = []
    for i in range(sym[5] // 24):
        name, _, _, shndx, _, _ = struct.unpack_from("<IBBHQQ", data, sym[4] + 24 * i)
        ndx, = struct.unpack_from("<H", data, versym[4] + 2 * i)
        if shndx == 0 and (ndx & 0x7fff) in versions:
            required.append((cstr(symstr, name), *versions[ndx & 0x7fff]))
    return needed, required


def above_floor(path) -> list[str]:
    _, required = elf_requirements(path)
    return sorted(f"{s}@{v} ({lib})" for s, lib, v in required if v.startswith("GLIBC_") and _version(v) > FLOOR)


def _check_binary(path) -> None:
    needed, required = elf_requirements(path)
    assert required, f"{path}: no versioned symbols read"
    bad = above_floor(path)
    assert not bad, (f"{path} requires glibc above {'.'.join(map(str, FLOOR))} (the manylinux_2_17 floor): "
                     f"{', '.join(bad)}; pin them in tirecasadi/csrc/tc_glibc_floor.h")
    if any(s.startswith("pthread_") for s, _, _ in required):
        # glibc < 2.34 has pthread_create in libpthread.so.0, not in libc.so.6
        assert "libpthread.so.0" in needed, f"{path}: calls pthreads but does not need libpthread.so.0 ({needed})"
    objdump = shutil.which("objdump")
    if objdump:   # the reader above agrees with binutils
        out = subprocess.run([objdump, "-T", str(path)], capture_output=True, text=True, check=True).stdout
        theirs = set(re.findall(r"\*UND\*\s+\S+\s+\(?(GLIBC_[0-9.]+)\)?\s+(\S+)$", out, re.M))
        assert {(v, s) for s, _, v in required if v.startswith("GLIBC_")} == theirs


def test_library_needs_no_glibc_above_the_floor():
    _check_binary(compiled.ensure_library())


def test_fmu_binary_needs_no_glibc_above_the_floor(tmp_path):
    pytest.importorskip("jinja2", reason="building the FMU needs jinja2 (the fmu extra)")
    from tirecasadi.fmu import build_fmu
    fmu = build_fmu(tmp_path / "floor.fmu")
    with zipfile.ZipFile(fmu) as z:
        (name,) = [n for n in z.namelist() if n.startswith("binaries/") and n.endswith(".so")]
        so = tmp_path / Path(name).name
        so.write_bytes(z.read(name))
    _check_binary(so)
    lib = ctypes.CDLL(str(so))     # and it loads here
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b"2.0"


PROBE = r"""
import json, numpy as np, tirecasadi as tc, tirecasadi.compiled as c
t = tc.load_tire()
out = {"lib": str(c.ensure_library())}
for args, kw in [((4000.0,), {}), ((4000.0, 0.03, 10.0), {}), ((2500.0, -0.02, 25.0), {}),
                 ((4000.0, 0.03, 10.0), {"basis": (tc.belt.NX_MAX, tc.belt.NY_MAX)})]:
    s = tc.solve(t, *args, **kw)
    v = np.concatenate([np.ravel(np.asarray(s._report, float)), np.ravel(np.asarray(s.z, float))])
    out[repr((args, kw))] = v.tobytes().hex()
print(json.dumps(out))
"""


def _probe(lib: Path) -> dict:
    env = dict(os.environ, TIRECASADI_LIB=str(lib))
    r = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out.pop("lib") == str(lib)
    return out


def test_pinned_library_solves_bit_for_bit_as_the_unpinned_one(tmp_path):
    """tc.solve (the table ring, the weak-form belt, camber, speed) from the pinned library equals,
    bit for bit, the same from a library built without the floor (the newest symbol versions)."""
    pinned = compiled.ensure_library()
    plain = _build.compile_shared(compiled.sources(), [compiled.generated_dir(), compiled.CSRC],
                                  tmp_path / compiled.LIB_NAME, glibc_floor=False)
    libc = os.confstr("CS_GNU_LIBC_VERSION").split()[1]
    if tuple(int(x) for x in libc.split(".")[:2]) >= (2, 34):
        # the check would catch it: without the floor, pthread_create@GLIBC_2.34 is required
        assert any("pthread_create@GLIBC_2.34" in b for b in above_floor(plain))
    assert _probe(pinned) == _probe(plain)


# (name, newest version, arguments): the functions tc_glibc_floor.h pins, against their default
MATH = [("pow", "GLIBC_2.29", 2), ("exp", "GLIBC_2.29", 1), ("exp2", "GLIBC_2.29", 1), ("log", "GLIBC_2.29", 1),
        ("log2", "GLIBC_2.29", 1), ("powf", "GLIBC_2.27", 2), ("expf", "GLIBC_2.27", 1),
        ("exp2f", "GLIBC_2.27", 1), ("logf", "GLIBC_2.27", 1), ("log2f", "GLIBC_2.27", 1)]
SPECIAL = [0.0, -0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 3.0, -3.0, 1e-320, -1e-320, 1e-10, 1e300, 1e308, -1e308,
           709.8, 710.0, -745.2, -746.0, 1024.0, -1075.0, 1.0000000000000002, 0.9999999999999999, math.inf,
           -math.inf, math.nan]


@pytest.mark.parametrize("name,new,nargs", MATH, ids=[m[0] for m in MATH])
def test_pinned_math_function_equals_the_newest(name, new, nargs):
    """On this glibc, f@GLIBC_2.2.5 (the pinned version) returns the bits and sets the errno that
    f@<newest> does, over special values and random arguments; the one difference: log, log2, logf,
    log2f of a negative number give +NaN instead of -NaN (both quiet NaNs, EDOM both)."""
    libm = ctypes.CDLL("libm.so.6")
    dlvsym = ctypes.CDLL(None).dlvsym
    dlvsym.restype, dlvsym.argtypes = ctypes.c_void_p, [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_char_p]
    t, fmt = (ctypes.c_float, "<f") if name.endswith("f") else (ctypes.c_double, "<d")
    proto = ctypes.CFUNCTYPE(t, *[t] * nargs, use_errno=True)
    addr_old, addr_new = (dlvsym(libm._handle, name.encode(), v.encode()) for v in ("GLIBC_2.2.5", new))
    if not addr_new:
        pytest.skip(f"this glibc has no {name}@{new}: the pinned version is the default here")
    assert addr_old, f"{name}@GLIBC_2.2.5 missing from this libm"
    old, newest = proto(addr_old), proto(addr_new)
    rng = random.Random(20)
    if nargs == 1:
        xs = SPECIAL + [rng.uniform(-800, 800) for _ in range(2000)] + \
             [math.ldexp(rng.random(), rng.randint(-1074, 1023)) for _ in range(2000)]
        cases = [(x,) for x in xs] + [(-x,) for x in xs]
    else:
        cases = [(x, y) for x in SPECIAL for y in SPECIAL] + \
                [(rng.uniform(0, 10), rng.uniform(-400, 400)) for _ in range(5000)] + \
                [(-float(rng.randint(1, 9)), float(rng.randint(-300, 300))) for _ in range(1000)] + \
                [(rng.uniform(-5, 0), rng.uniform(-5, 5)) for _ in range(500)]
    diffs = []
    for args in cases:
        ctypes.set_errno(0)
        a = old(*args)
        ea = ctypes.get_errno()
        ctypes.set_errno(0)
        b = newest(*args)
        eb = ctypes.get_errno()
        same_bits = struct.pack(fmt, a) == struct.pack(fmt, b)
        nan_sign_only = name.startswith("log") and math.isnan(a) and math.isnan(b) and args[0] < 0
        if ea != eb or not (same_bits or nan_sign_only):
            diffs.append((args, a, ea, b, eb))
    assert not diffs, f"{name}@GLIBC_2.2.5 differs from {name}@{new} at {len(diffs)} arguments, e.g. {diffs[:3]}"
