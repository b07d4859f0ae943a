"""The one compile recipe and helper of the C library (standard library only).

setup.py (the wheel), tirecasadi.compiled (a checkout's build), tirecasadi.fmu (the FMU's binary)
and derive/table.py (the default tire's table) all compile through ``compile_shared``: the same
sources, flags and parallel objects.  setup.py and derive/ load this file by its path (they import
no runtime module); the runtime imports it as tirecasadi._build.
"""
from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import tempfile
from pathlib import Path

LIB_NAME = "libtirecasadi.so"
# the hand-written driver (tirecasadi/csrc); the generated sources are every generated/*.c (one
# file per generated Function, tcg_<name>.c, and the ring's kernels): generated_sources()
DRIVER_C = ("tirecasadi.c", "tc_ring.c", "tc_linalg.c", "tc_pressure_grid.c", "tc_belt.c", "tc_junction.c",
            "tc_tire_rules.c", "tc_pressure_extrema.c")
DRIVER_H = ("tirecasadi.h", "tc_ring.h", "tc_linalg.h", "tc_linalg_gb.inc.h", "tc_linalg_dense.inc.h", "tc_driver.h", "tc_belt.h",
            "tc_glibc_floor.h")
# the weak-form belt's tangent (tc.sensitivities): the belt's own C over dual numbers, one C++
# translation unit (csrc/tc_belt_tangent.cpp, which includes tc_belt.c and the belt's generated
# kernels) in its own library, all symbols but its tct_ entry points hidden, linked by the C compiler
# (it needs no C++ runtime); the solver library above needs only a C compiler
TANGENT_LIB_NAME = "libtirecasadi_tangent.so"
TANGENT_CPP = "tc_belt_tangent.cpp"
TANGENT_H = ("tc_dual.hpp", "tc_linalg_dense.inc.h", "tc_sensitivities.h")
# -O3: the dual numbers' loops over their directions vectorised, 6x faster than -O2 (measured: 40
# directions at the default basis 0.14 s against 0.80 s; TC_DUAL_N = 8 is the fastest chunk, 16 and
# 40 are slower)
TANGENT_CXXFLAGS = ("-O3", "-fvisibility=hidden", "-fno-exceptions", "-fno-rtti", "-std=c++11")
CFLAGS = ("-O2", "-fPIC")   # -O2: as fast as -O3 here (docs/sources.md)
LDLIBS = ("-lm", "-lpthread")

# The glibc floor (the wheel's manylinux_2_17 tag, the FMU's binary): on x86-64 glibc Linux every
# object is compiled with csrc/tc_glibc_floor.h forced in, which binds the few libc/libm functions
# whose default symbol version is newer (pthread_create@GLIBC_2.34, pow@GLIBC_2.29, ...) to their
# GLIBC_2.2.5 version, and libpthread.so.0 is linked as NEEDED (pthread_create is found there on
# glibc < 2.34; on 2.34+ it is an empty stub, which -lpthread alone no longer records).
GLIBC_FLOOR = (2, 17)
FLOOR_H = Path(__file__).resolve().parent / "csrc" / "tc_glibc_floor.h"


def glibc_x86_64() -> bool:
    """True on x86-64 Linux with glibc: where the floor's flags apply (nothing elsewhere)."""
    import platform
    import sys
    try:
        libc = os.confstr("CS_GNU_LIBC_VERSION") or ""
    except (AttributeError, ValueError, OSError):
        libc = ""
    return sys.platform.startswith("linux") and platform.machine() == "x86_64" and libc.startswith("glibc")


def floor_flags() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(cflags, ldflags) of the glibc floor on this machine: empty off x86-64 glibc."""
    if not glibc_x86_64():
        return (), ()
    return ("-include", str(FLOOR_H)), ("-Wl,--no-as-needed", "-l:libpthread.so.0")


MANIFEST = "c_sources.json"   # generated/: the generated C and headers (derive/generate.py writes it)


def _manifest(gendir: Path) -> dict:
    import json
    return json.loads((Path(gendir) / MANIFEST).read_text())


def generated_sources(gendir: Path) -> list[Path]:
    """The generated C of gendir's manifest (one file per Function, the ring kernels): the files
    derive/generate.py wrote, not whatever else a build tree holds."""
    return [Path(gendir) / n for n in _manifest(gendir)["c"]]


def generated_headers(gendir: Path) -> list[Path]:
    return [Path(gendir) / n for n in _manifest(gendir)["h"]]


def sources(gendir: Path, csrc: Path) -> list[Path]:
    """Every source of the library: the generated C, then the driver."""
    return generated_sources(gendir) + [Path(csrc) / n for n in DRIVER_C]


def headers(gendir: Path, csrc: Path) -> list[Path]:
    return generated_headers(gendir) + [Path(csrc) / n for n in DRIVER_H]


def compiler(cc: str | None = None) -> list[str]:
    """The C compiler command: cc, else $CC (may carry flags), else cc or gcc on the PATH."""
    if cc:
        return shlex.split(cc)
    env = os.environ.get("CC")
    if env:
        return shlex.split(env)
    found = shutil.which("cc") or shutil.which("gcc")
    if not found:
        raise RuntimeError("no C compiler found (install one or set CC)")
    return [found]


def compile_shared(srcs, includes, dest: Path, cc=None, cflags=(), ldflags=(), verbose: bool = False,
                   echo=None, glibc_floor: bool = True) -> Path:
    """Compile srcs (objects in parallel, CFLAGS + the glibc floor's + cflags, -I each of includes)
    and link them into the shared library dest (+ LDLIBS + the floor's + ldflags); written to a
    temporary file, then renamed.  glibc_floor=False leaves the floor out (only
    tests/test_portability.py does, to compare with a library bound to the newest versions)."""
    cmd0 = compiler(cc)
    floor_c, floor_ld = floor_flags() if glibc_floor else ((), ())
    cflags, ldflags = (*floor_c, *cflags), (*floor_ld, *ldflags)
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    inc = [a for d in includes for a in ("-I", str(d))]
    with tempfile.TemporaryDirectory(dir=dest.parent) as tmp:
        objs, procs = [], []
        try:
            for src in srcs:
                obj = Path(tmp) / (Path(src).stem + ".o")
                cmd = [*cmd0, *CFLAGS, *cflags, *inc, "-c", str(src), "-o", str(obj)]
                if verbose:
                    (echo or print)(" ".join(cmd))
                procs.append((subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True), cmd))
                objs.append(str(obj))
            failed = []
            for proc, cmd in procs:
                _, err = proc.communicate()
                if proc.returncode != 0:
                    failed.append((cmd, err))
            if failed:
                raise RuntimeError(f"compilation failed: {' '.join(failed[0][0])}\n{failed[0][1]}")
            out = Path(tmp) / dest.name
            link = [*cmd0, "-shared", *objs, "-o", str(out), *LDLIBS, *ldflags]
            if verbose:
                (echo or print)(" ".join(link))
            r = subprocess.run(link, capture_output=True, text=True)
            if r.returncode != 0:
                raise RuntimeError(f"linking failed: {' '.join(link)}\n{r.stderr}")
        except OSError as e:   # the compiler itself does not run (CC names no program)
            for proc, _ in procs:
                proc.wait()
            raise RuntimeError(f"C compiler {cmd0[0]!r} does not run ({e.strerror or e}); set CC") from None
        os.replace(out, dest)
    return dest


def cxx_compiler(cxx: str | None = None) -> list[str]:
    """The C++ compiler command: cxx, else $CXX, else c++ or g++ or clang++ on the PATH."""
    if cxx:
        return shlex.split(cxx)
    env = os.environ.get("CXX")
    if env:
        return shlex.split(env)
    found = shutil.which("c++") or shutil.which("g++") or shutil.which("clang++")
    if not found:
        raise RuntimeError("no C++ compiler found (the weak-form belt's sensitivities need one: install g++ "
                           "or set CXX)")
    return [found]


def tangent_inputs(gendir: Path, csrc: Path) -> list[Path]:
    """What the tangent library is built from: its translation unit and what it includes (the
    belt's C, the kernels' C, the headers), for its source hash."""
    return [Path(csrc) / TANGENT_CPP, *(Path(csrc) / h for h in TANGENT_H)] + sources(gendir, csrc) + headers(gendir, csrc)


def compile_tangent(gendir: Path, csrc: Path, dest: Path, cxx=None, cc=None, verbose: bool = False, echo=None) -> Path:
    """Compile csrc/tc_belt_tangent.cpp (C++, -I gendir csrc) and link it with the C compiler into
    the shared library dest (-Wl,--no-undefined: it reaches nothing outside itself but libm)."""
    cmd_x, cmd_c = cxx_compiler(cxx), compiler(cc)
    floor_c, floor_ld = floor_flags()
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=dest.parent) as tmp:
        obj, out = Path(tmp) / "tc_belt_tangent.o", Path(tmp) / dest.name
        steps = [[*cmd_x, *CFLAGS, *floor_c, *TANGENT_CXXFLAGS, "-I", str(gendir), "-I", str(csrc), "-c",
                  str(Path(csrc) / TANGENT_CPP), "-o", str(obj)],
                 [*cmd_c, "-shared", str(obj), "-o", str(out), "-Wl,--no-undefined", "-lm", *floor_ld]]
        for cmd in steps:
            if verbose:
                (echo or print)(" ".join(cmd))
            try:
                r = subprocess.run(cmd, capture_output=True, text=True)
            except OSError as e:
                raise RuntimeError(f"compiler {cmd[0]!r} does not run ({e.strerror or e}); set CXX / CC") from None
            if r.returncode != 0:
                raise RuntimeError(f"building the tangent library failed: {' '.join(cmd)}\n{r.stderr}")
        os.replace(out, dest)
    return dest


def digest(paths) -> str:
    """sha256 over the files' bytes, in order (the library's source hash)."""
    import hashlib
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).read_bytes())
    return h.hexdigest()
