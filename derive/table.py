"""The default tire's ring tables, built at generation time by the C just generated.

Build time only.  Compiles a temporary library from the generated C of ``outdir`` and
the hand-written driver (tirecasadi/csrc/*.c, C sources only: no runtime Python module is
imported; the sources and flags read from tirecasadi/compiled.py, the one recipe) and calls
``tc_table_domain`` and ``tc_prepare``, so the default tire and the
C example need no build step.  The build is deterministic: every table node is solved
from the same warm-start chain whatever the thread count.
"""
from __future__ import annotations

import ast
import ctypes
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from . import layout

ROOT = Path(__file__).resolve().parent.parent
CSRC = ROOT / "tirecasadi" / "csrc"


def build_recipe(path: Path = ROOT / "tirecasadi" / "compiled.py") -> dict:
    """The library's one compile recipe (its sources and flags), read as literals from the runtime's
    tirecasadi/compiled.py, as setup.py reads it (derive imports no runtime module)."""
    names = ("GENERATED_C", "DRIVER_C", "CFLAGS", "LDLIBS")
    out = {n.targets[0].id: ast.literal_eval(n.value) for n in ast.parse(path.read_text()).body
           if isinstance(n, ast.Assign) and len(n.targets) == 1 and isinstance(n.targets[0], ast.Name)
           and n.targets[0].id in names}
    if set(out) != set(names):
        raise RuntimeError(f"derive/table.py: {path} no longer defines {sorted(set(names) - set(out))} as literals")
    return out


def compile_library(gendir: Path, dest: Path) -> Path:
    """The library from gendir's C and the driver, objects compiled in parallel, the runtime's
    flags (-O2 -fPIC: the table must be the one the installed library would build)."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    r = build_recipe()
    srcs = [gendir / s for s in r["GENERATED_C"]] + [CSRC / s for s in r["DRIVER_C"]]
    procs, objs = [], []
    for src in srcs:
        obj = dest.parent / (src.stem + ".o")
        procs.append(subprocess.Popen([cc, *r["CFLAGS"], "-I", str(gendir), "-I", str(CSRC), "-c", str(src),
                                       "-o", str(obj)]))
        objs.append(str(obj))
    if any(p.wait() != 0 for p in procs):
        raise RuntimeError("compiling the generated C failed")
    subprocess.run([cc, "-shared", *objs, "-o", str(dest), *r["LDLIBS"]], check=True)
    return dest


def default_tables(gendir: Path, tire: list) -> dict:
    """{'tables': {formulation: [TC_N_TABLE floats]}} for the default tire (domain first)."""
    sizes = layout.sizes()
    D = ctypes.POINTER(ctypes.c_double)
    with tempfile.TemporaryDirectory() as tmp:
        lib = ctypes.CDLL(str(compile_library(gendir, Path(tmp) / "libtc_derive.so")))
        lib.tc_table_domain.argtypes = [ctypes.c_int, D, D]
        lib.tc_prepare_work_bytes.restype = ctypes.c_longlong
        lib.tc_prepare.argtypes = [ctypes.c_int, D, D, ctypes.c_int, D, ctypes.c_void_p]
        tv = (ctypes.c_double * len(tire))(*tire)
        out = {"tables": {}}
        threads = 2
        work = ctypes.create_string_buffer(lib.tc_prepare_work_bytes(threads))
        for f, form in enumerate(layout.FORMULATIONS):
            # the domain by the driver's own rule (tc_table_domain: the shear end condition's pole)
            dv = (ctypes.c_double * sizes["TABLE_DOMAIN"])()
            if lib.tc_table_domain(f, tv, dv) != 0:
                raise RuntimeError(f"tc_table_domain failed for the default tire ({form})")
            prep = (ctypes.c_double * sizes["PREPARED"])()
            st = lib.tc_prepare(f, tv, dv, threads, prep, work)
            if st != 0:
                raise RuntimeError(f"tc_prepare failed for the default tire ({form}): status {st}")
            off = 1 + sizes["TIRE"]
            out["tables"][form] = list(prep[off: off + sizes["TABLE"]])
    return out
