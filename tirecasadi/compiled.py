"""Loading (and, if needed, building) the compiled ring solver.

The C comes from generated/tirecasadi_ring.c (CasADi's code generator); it
needs only a C compiler.  ``make setup`` builds it into tirecasadi/_lib/;
``python -m tirecasadi.compiled build`` does the same.  A library whose recorded
source hash differs from the current generated C is rebuilt on first use.
"""
from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from functools import lru_cache
from importlib import resources
from pathlib import Path

import casadi as ca
import numpy as np

LIB_NAME = "libtirecasadi.so"
GENERATED_C = ("tirecasadi_ring.c", "tirecasadi_coupled.c")
DRIVER_C = Path(__file__).resolve().parent / "csrc" / "tirecasadi.c"
LIB_DIR = Path(__file__).resolve().parent / "_lib"
CFLAGS = ["-O2", "-fPIC"]   # -O2: as fast as -O3 here (shared/reference/anchors.md)


def generated_dir() -> Path:
    return Path(str(resources.files("tirecasadi.generated")))


def sources() -> list[Path]:
    gen = generated_dir()
    return [gen / name for name in GENERATED_C] + [DRIVER_C]


def _digest() -> str:
    h = hashlib.sha256()
    for path in sources() + [DRIVER_C.with_suffix(".h"), generated_dir() / "tirecasadi_dims.h",
                             generated_dir() / "tirecasadi_default_tire.h"]:
        h.update(path.read_bytes())
    return h.hexdigest()


def library_path() -> Path:
    return LIB_DIR / LIB_NAME


def build(dest: Path | None = None, cc: str | None = None, verbose: bool = False) -> Path:
    """Compile the generated C and the driver into one shared library (objects in parallel)."""
    dest = Path(dest) if dest else library_path()
    cc = cc or os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise RuntimeError("no C compiler found (set CC); the compiled backend needs one, "
                           "or use backend='casadi'")
    dest.parent.mkdir(parents=True, exist_ok=True)
    inc = ["-I", str(generated_dir()), "-I", str(DRIVER_C.parent)]
    with tempfile.TemporaryDirectory(dir=dest.parent) as tmp:
        objs, procs = [], []
        for src in sources():
            obj = Path(tmp) / (src.stem + ".o")
            cmd = [cc, *CFLAGS, *inc, "-c", str(src), "-o", str(obj)]
            if verbose:
                print(" ".join(cmd), file=sys.stderr)
            procs.append((subprocess.Popen(cmd), cmd))
            objs.append(obj)
        for proc, cmd in procs:
            if proc.wait() != 0:
                raise RuntimeError(f"compilation failed: {' '.join(cmd)}")
        out = Path(tmp) / dest.name
        subprocess.run([cc, "-shared", *map(str, objs), "-o", str(out), "-lm", "-lpthread"], check=True)
        os.replace(out, dest)
    dest.with_suffix(".sha256").write_text(_digest() + "\n")
    return dest


def ensure_library() -> Path:
    """Path of an up-to-date library, building it when missing or stale."""
    env = os.environ.get("TIRECASADI_LIB")
    if env:
        return Path(env)
    lib = library_path()
    stamp = lib.with_suffix(".sha256")
    if not lib.exists() or not stamp.exists() or stamp.read_text().strip() != _digest():
        build(lib)
    return lib


@lru_cache(maxsize=None)
def ring_solve(formulation: str) -> ca.Function:
    """The compiled ring_solve_<formulation>_n<N> Function (x0, p) -> (x, |r|_inf, outputs)."""
    from .ring import DEFAULT_NODES
    return ca.external(f"ring_solve_{formulation}_n{DEFAULT_NODES}", str(ensure_library()))


_D = ctypes.POINTER(ctypes.c_double)


@lru_cache(maxsize=None)
def clib() -> ctypes.CDLL:
    """The library with the hand-written C API of csrc/tirecasadi.h."""
    lib = ctypes.CDLL(str(ensure_library()))
    lib.tc_work_size.restype = ctypes.c_longlong
    lib.tc_solve.argtypes = [ctypes.c_int, _D, _D, ctypes.c_double, ctypes.c_int, _D,
                             ctypes.POINTER(ctypes.c_int), _D, _D]
    lib.tc_residual.argtypes = [ctypes.c_int, _D, _D, _D, _D]
    lib.tc_pressure.argtypes = [ctypes.c_int, _D, _D, ctypes.c_int, _D, _D, ctypes.c_int, _D, _D]
    lib.tc_report.argtypes = [ctypes.c_int, _D, _D, _D, _D]
    _I = ctypes.POINTER(ctypes.c_int)
    lib.tc_solve_many.argtypes = [ctypes.c_int, ctypes.c_int, _D, ctypes.c_double, ctypes.c_int,
                                  ctypes.c_int, ctypes.c_int, _D, _D, _D, _I, _I, _D]
    return lib


FORMULATION_CODE = {"consistent": 0, "paper": 1}


def _ptr(a):
    return a.ctypes.data_as(_D)


def coupled_solve(formulation: str, params, z0, tol: float, max_iter: int):
    """tc_solve then tc_report: (status, z, residual_norm, iterations, report); caller-owned buffers."""
    lib = clib()
    p = np.ascontiguousarray(params, dtype=float)
    z = np.array(z0, dtype=float, copy=True)
    if p.size != lib.tc_n_params() or z.size != lib.tc_n_unknowns():
        raise ValueError(f"compiled library expects {lib.tc_n_params()} parameters and "
                         f"{lib.tc_n_unknowns()} unknowns; rebuild it (make setup)")
    work = np.empty(lib.tc_work_size())
    report = np.zeros(lib.tc_n_report())
    rn = ctypes.c_double(np.inf)
    it = ctypes.c_int(0)
    f = FORMULATION_CODE[formulation]
    status = lib.tc_solve(f, _ptr(p), _ptr(z), tol, max_iter, ctypes.byref(rn), ctypes.byref(it), None,
                          _ptr(work))
    if status != 2:
        lib.tc_report(f, _ptr(p), _ptr(z), _ptr(report), _ptr(work))
    return status, z, rn.value, it.value, report


def solve_many(formulation: str, params, tol: float, max_iter: int, block: int, threads: int):
    """tc_solve_many over the rows of params: (status, z, report, residual_norm, iterations, status[])."""
    lib = clib()
    P = np.ascontiguousarray(params, dtype=float)
    n = P.shape[0]
    if P.ndim != 2 or P.shape[1] != lib.tc_n_params():
        raise ValueError(f"params must be n x {lib.tc_n_params()}")
    z = np.zeros((n, lib.tc_n_unknowns()))
    rep = np.zeros((n, lib.tc_n_report()))
    rn = np.zeros(n)
    it = np.zeros(n, dtype=np.intc)
    st = np.zeros(n, dtype=np.intc)
    work = np.empty(max(1, threads) * lib.tc_work_size())
    ip = lambda a: a.ctypes.data_as(ctypes.POINTER(ctypes.c_int))  # noqa: E731
    status = lib.tc_solve_many(FORMULATION_CODE[formulation], n, _ptr(P), tol, max_iter, block, threads,
                               _ptr(z), _ptr(rep), _ptr(rn), ip(it), ip(st), _ptr(work))
    return status, z, rep, rn, it, st


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["build"]:
        path = build(verbose=True)
        print(f"built {path}")
        return 0
    print("usage: python -m tirecasadi.compiled build", file=sys.stderr)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
