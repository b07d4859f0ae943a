"""The default tire's ring tables, built at generation time by the C just generated.

Build time only.  Compiles a temporary library from the generated C of ``outdir`` and
the hand-written driver (tirecasadi/csrc/*.c, C sources only: no runtime Python module is
imported; the sources, flags and helper of tirecasadi/_build.py, the one recipe) and calls
``tc_table_domain`` and ``tc_prepare``, so the default tire and the
C example need no build step.  The build is deterministic: every table node is solved
from the same warm-start chain whatever the thread count.
"""
from __future__ import annotations

import ctypes
import importlib.util
import tempfile
from pathlib import Path

from . import layout

ROOT = Path(__file__).resolve().parent.parent
CSRC = ROOT / "tirecasadi" / "csrc"


def _recipe():
    """tirecasadi/_build.py, the library's one compile recipe and helper (standard library only),
    loaded by its path (derive imports no runtime module), as setup.py loads it."""
    spec = importlib.util.spec_from_file_location("_tirecasadi_build", ROOT / "tirecasadi" / "_build.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def compile_library(gendir: Path, dest: Path) -> Path:
    """The library from gendir's C and the driver, by the runtime's helper and flags (the table must
    be the one the installed library would build)."""
    b = _recipe()
    return b.compile_shared(b.sources(gendir, CSRC), [gendir, CSRC], dest)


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
