"""The compiled library: building it from the generated C and calling its C API (ctypes).

The C comes from generated/ (CasADi's and SymPy's code generators) and tirecasadi/csrc/
(the hand-written driver); it needs only a C compiler.  Where the library comes from:

* an installed package (a wheel, ``pip install .``): setup.py compiled it at build time into
  the wheel (tirecasadi/_lib/libtirecasadi.so, beside its source hash); it is loaded as
  shipped, never rebuilt, and nothing is written into the package folder;
* the developer checkout (``make setup``: an editable install, then
  ``python -m tirecasadi.compiled build``): tirecasadi/_lib/ in the source tree; a library
  whose recorded source hash differs from the current sources is rebuilt on first use;
* ``$TIRECASADI_LIB``: that file, as it is.

Without a library the compiled backend raises LibraryError, whose message says how to get one.
Every function here is a thin wrapper of one entry point of csrc/tirecasadi.h or tc_ring.h:
argument marshalling only, caller-owned buffers, the int status passed back.
"""
from __future__ import annotations

import ctypes
import os
import sys
import threading
import warnings
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from . import _build, layout

PACKAGE_DIR = Path(__file__).resolve().parent
CSRC = PACKAGE_DIR / "csrc"
LIB_DIR = PACKAGE_DIR / "_lib"
# the one compile recipe (tirecasadi/_build.py, also setup.py's, the FMU's and derive/table.py's)
LIB_NAME, CFLAGS, LDLIBS, DRIVER_C, DRIVER_H = _build.LIB_NAME, _build.CFLAGS, _build.LDLIBS, _build.DRIVER_C, _build.DRIVER_H
# (backend='casadi' is no way around it yet: loading a tire checks its critical speed, and every
# backend takes the ring table, through this library)
NO_LIBRARY = ("no compiled library: install tirecasadi from a wheel (pip install .), run `make setup` in a checkout, "
              "or pass backend='casadi' (the default tire)")


class LibraryError(RuntimeError):
    """No usable compiled library (none shipped, none buildable, or it does not load)."""

CONVERGED, NOT_CONVERGED, BAD_INPUT, OUT_OF_RANGE = 0, 1, 2, 3
TC_WARM, TC_NEWTON_ON_NINE, TC_CONTINUE = 1, 2, 4     # tc_solve's flags (csrc/tirecasadi.h)


def generated_dir() -> Path:
    return Path(str(resources.files("tirecasadi.generated")))


def sources() -> list[Path]:
    return _build.sources(generated_dir(), CSRC)


def _digest() -> str:
    return _build.digest(sources() + _build.headers(generated_dir(), CSRC))


def library_path() -> Path:
    return LIB_DIR / LIB_NAME


def is_checkout() -> bool:
    """True when the package runs from the source tree (make setup's editable install, or the
    tree on sys.path): the only case in which the library is built at run time.  False in an
    installed package (a wheel), whose library was compiled when the wheel was built."""
    root = PACKAGE_DIR.parent
    return (root / "pyproject.toml").is_file() and generated_dir().resolve() == (root / "generated").resolve()


def _recorded_digest(lib: Path) -> str | None:
    stamp = lib.with_suffix(".sha256")
    try:
        return stamp.read_text().strip()
    except OSError:
        return None


def build(dest: Path | None = None, cc: str | None = None, verbose: bool = False) -> Path:
    """Compile the generated C and the driver into one shared library (objects in parallel,
    tirecasadi/_build.py), its source hash beside it (.sha256).  setup.py does the same for a wheel."""
    dest = Path(dest) if dest else library_path()
    _build.compile_shared(sources(), [generated_dir(), CSRC], dest, cc=cc, verbose=verbose,
                          echo=lambda line: print(line, file=sys.stderr))
    dest.with_suffix(".sha256").write_text(_digest() + "\n")
    return dest


def tangent_library_path() -> Path:
    return LIB_DIR / _build.TANGENT_LIB_NAME


def _tangent_digest() -> str:
    return _build.digest(_build.tangent_inputs(generated_dir(), CSRC))


def build_tangent(dest: Path | None = None, verbose: bool = False) -> Path:
    """Compile the weak-form belt's tangent library (tirecasadi/_build.py compile_tangent: the
    belt's C over dual numbers, a C++ compiler needed), its source hash beside it (.sha256)."""
    dest = Path(dest) if dest else tangent_library_path()
    _build.compile_tangent(generated_dir(), CSRC, dest, verbose=verbose, echo=lambda line: print(line, file=sys.stderr))
    dest.with_suffix(".sha256").write_text(_tangent_digest() + "\n")
    return dest


NO_TANGENT = ("no tangent library (the weak-form belt's sensitivities): it is built with the package when a C++ "
              "compiler is found (install g++ or set CXX, then reinstall, or run `make setup` in a checkout)")


def ensure_tangent_library() -> Path:
    """Path of the tangent library: $TIRECASADI_TANGENT_LIB; in a checkout, tirecasadi/_lib/ (built
    when missing or stale); in an installed package, the shipped one (LibraryError if missing)."""
    return _ensure("TIRECASADI_TANGENT_LIB", tangent_library_path(), _tangent_digest, build_tangent, NO_TANGENT)


def _ensure(env_name, lib, digest, builder, missing):
    """The library to load (ensure_library, ensure_tangent_library): $env_name's file; in a checkout,
    lib, built when missing or stale (its recorded source hash not digest()); in an installed package,
    lib as shipped (LibraryError with missing's advice if it is not there)."""
    env = os.environ.get(env_name)
    if env:
        if not Path(env).is_file():
            raise LibraryError(f"{env_name}={env}: no such file; unset it to use the package's library")
        return Path(env)
    if is_checkout():
        if not lib.exists() or _recorded_digest(lib) != digest():
            try:
                builder(lib)
            except RuntimeError as e:
                raise LibraryError(f"{missing} (building it in the checkout failed: {e})") from None
        return lib
    if not lib.exists():
        raise LibraryError(f"{missing} ({lib} is missing)")
    return lib


TANGENT_SIGNATURES = {
    "tct_dual_directions": (ctypes.c_int, []),
    "tct_n_seed": (ctypes.c_int, []),
    "tct_out_size": (ctypes.c_int, [ctypes.c_int, ctypes.c_int, ctypes.c_int]),
    "tct_belt_tangent_work_bytes": (ctypes.c_longlong, [ctypes.c_int, ctypes.c_int]),
    "tct_belt_tangent": (ctypes.c_int, [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_double, ctypes.c_void_p,
                                        ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int,
                                        ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p,
                                        ctypes.c_void_p, ctypes.c_void_p]),
    "tc_sensitivities_work_bytes": (ctypes.c_longlong, [ctypes.c_int, ctypes.c_int]),
    "tc_sensitivities": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                        ctypes.c_void_p, ctypes.c_int] + [ctypes.c_void_p] * 6),
}


@lru_cache(maxsize=None)
def tangent_clib() -> ctypes.CDLL:
    """The tangent library (csrc/tc_belt_tangent.cpp: tct_belt_tangent, tc_sensitivities)."""
    return _load(ensure_tangent_library(), TANGENT_SIGNATURES, NO_TANGENT)


def _load(path, signatures, missing) -> ctypes.CDLL:
    """The shared library at path with the prototypes of signatures (LibraryError if it does not load)."""
    try:
        lib = ctypes.CDLL(str(path))
    except OSError as e:
        raise LibraryError(f"{missing} ({path} does not load: {e})") from None
    for name, (res, args) in signatures.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, args
    return lib


def belt_tangent(nx, ny, foundation, theta0, end, p, Q, u, seed, points=None, at_map=False):
    """(status, value, deriv) of tct_belt_tangent: the belt's outputs (u, setup, report, moments, q at
    the points) at the solution u and their derivatives along the rows of seed (n_dir x tct_n_seed)."""
    lib = tangent_clib()
    seed = np.ascontiguousarray(np.atleast_2d(seed), dtype=float)
    pts = np.ascontiguousarray(np.zeros((0, 2)) if points is None else points, dtype=float).reshape(-1, 2)
    nd, npts = seed.shape[0], pts.shape[0]
    if seed.shape[1] != lib.tct_n_seed():
        raise ValueError(f"seed has {seed.shape[1]} columns, tct_n_seed is {lib.tct_n_seed()}")
    no = lib.tct_out_size(nx, ny, npts)
    work = np.zeros(int(lib.tct_belt_tangent_work_bytes(nx, ny)) // 8 + 8)
    end, p, Q, u = (_vec(v) for v in (end, p, Q, u))
    value, deriv = np.zeros(no), np.zeros((nd, no))
    st = lib.tct_belt_tangent(nx, ny, foundation, float(theta0), _p(end), _p(p), _p(Q), _p(u), nd, _p(seed), npts,
                              _p(pts), 1 if at_map else 0, _p(value), _p(deriv), _p(work))
    return st, value, deriv


def sensitivities_c(prepared, op, basis, foundation, u, dtire, dop):
    """(status, dreport, dmoments, du) of tc_sensitivities (csrc/tc_sensitivities.h) along the rows of
    dtire (n x N_TIRE) and dop (n x N_OP)."""
    lib = tangent_clib()
    nx, ny = basis
    dtire = np.ascontiguousarray(np.atleast_2d(dtire), dtype=float)
    dop = np.ascontiguousarray(np.atleast_2d(dop), dtype=float)
    n = dtire.shape[0]
    prepared, op, u = _vec(prepared), _vec(op), _vec(u)
    dreport, dmom, du = np.zeros((n, layout.SIZES["REPORT"])), np.zeros((n, 3)), np.zeros((n, u.size))
    work = np.zeros(int(lib.tc_sensitivities_work_bytes(nx, ny)) // 8 + 8)
    st = lib.tc_sensitivities(_p(prepared), _p(op), nx, ny, foundation, _p(u), n, _p(dtire), _p(dop), _p(dreport),
                              _p(dmom), _p(du), _p(work))
    return st, dreport, dmom, du


def ensure_library() -> Path:
    """Path of the library to load: $TIRECASADI_LIB; in a checkout, tirecasadi/_lib/ (built when
    missing or stale); in an installed package, the shipped one (never built: LibraryError if
    it is missing)."""
    lib = _ensure("TIRECASADI_LIB", library_path(), _digest, build, NO_LIBRARY)
    if os.environ.get("TIRECASADI_LIB") or is_checkout():
        return lib
    if _recorded_digest(lib) != _digest():
        # an installed package is not rebuilt (its folder may be read-only, and no compiler is
        # assumed): the shipped library is used, with a warning
        warnings.warn(f"{lib} was built from other C sources than the installed ones (source hash "
                      "differs); using it as shipped: reinstall the package to match", RuntimeWarning,
                      stacklevel=3)
    return lib


_D = ctypes.c_void_p    # double * (numpy arrays passed by address: .ctypes.data)
_I = ctypes.c_void_p    # int *
_V = ctypes.c_void_p
_d, _i = ctypes.c_double, ctypes.c_int


class Stats(ctypes.Structure):
    _fields_ = [("iterations", ctypes.c_int), ("residual_norm", ctypes.c_double)]


class BeltStats(ctypes.Structure):
    _fields_ = [("active_sweeps", ctypes.c_int), ("lifted_points", ctypes.c_int), ("active_cycle", ctypes.c_int),
                ("residual_norm", ctypes.c_double)]


class RingInfo(ctypes.Structure):
    _fields_ = [("iterations", ctypes.c_int), ("residual_norm", ctypes.c_double),
                ("oop_residual", ctypes.c_double)]


# the C API as ctypes sees it: (result, [arguments]) by name, checked against the headers' prototypes
# (tests/codegen/test_generated.py::test_ctypes_signatures_match_the_headers)
SIGNATURES = {
    "tc_work_size": (ctypes.c_longlong, []),
    "tc_end_condition": (_i, [_i]),
    "tc_variant_choice": (_i, [_i, _i]),
    "tc_variant_params": (_i, [_i, _D]),
    "tc_prepare_work_bytes": (ctypes.c_longlong, [_i]),
    "tc_prepare": (_i, [_i, _D, _D, _i, _D, _V]),
    "tc_prepare_from_table": (_i, [_i, _D, _D, _D]),
    "tc_tire_derived": (_i, [_D, _I, _D, _D]),
    "tc_ring_response": (_i, [_D, _d, _d, _D, _D, _D]),
    "tc_ring_junction": (_i, [_D, _d, _d, _D, _D]),
    "tc_initial_guess": (_i, [_D, _D, _D, _D]),
    "tc_solve": (_i, [_D, _D, _D, _i, _d, _i, ctypes.POINTER(Stats), _D, _D]),
    "tc_report": (_i, [_D, _D, _D, _D, _D]),
    "tc_solve_point": (_i, [_D, _D, _D, _i, _d, _i, ctypes.POINTER(Stats), _D, _D]),
    "tc_report_q": (_i, [_i, _D, _D, _D, _D, _D, _D]),
    "tc_pressure": (_i, [_D, _D, _D, _i, _D, _D, _D, _I, _D]),
    "tc_clipped_load_fraction": (_i, [_D, _D, _D, _D, _D]),
    "tc_pressure_moments": (_i, [_D, _D, _D, _D, _D]),
    "tc_pressure_extrema": (_i, [_D, _D, _D, _D, _D]),
    "tc_load_range": (_i, [_D, _D, _D, _D]),
    "tc_table_domain": (_i, [_i, _D, _D]),
    "tc_sides_ok": (_i, [_d, _d]),
    "tc_load_at_deflection": (_i, [_D, _D, _d, _D, _D, _D]),
    "tc_grid_size": (ctypes.c_longlong, []),
    "tc_grid_init": (_i, [_D, _d]),
    "tc_pressure_grid": (_i, [_D, _D, _D, _D, _D, _D, _D]),
    "tc_solve_many": (_i, [_D, _i, _D, _d, _i, _i, _i, _D, _D, _D, _I, _I, _D]),
    "tc_full_work_bytes": (ctypes.c_longlong, [_i, _i]),
    "tc_solve_full": (_i, [_i, _D, _D, _i, _i, _D, _i, _d, _i, ctypes.POINTER(Stats), _D, _V]),
    "tc_ring_response_full": (_i, [_i, _D, _d, _d, _i, _i, _D, _D, _V]),
    "tc_ring_work_bytes": (ctypes.c_longlong, [_i]),
    "tc_ring_solve": (_i, [_i, _D, _d, _d, _i, _D, _D, _D, _D, _D, _d, _D, ctypes.POINTER(RingInfo), _V]),
    "tc_critical_speed": (_d, [_i, _D]),
    "tc_check_tire": (_i, [_D, _i, _I, _D]),
    "tc_tension": (_d, [_D]),
    "tc_belt_basis_ok": (_i, [_i, _i]),
    "tc_belt_load_at_theta0": (_i, [_D, _D, _i, _i, _i, _d, _D, _D, _d, ctypes.POINTER(BeltStats), _D, _D]),
    "tc_belt_load_range": (_i, [_D, _D, _i, _i, _i, _D, _d, _D]),
    "tc_belt_load_at_deflection": (_i, [_D, _D, _i, _i, _i, _d, _D, _D, _d, _D]),
    "tc_belt_work_size": (ctypes.c_longlong, [_i, _i]),
    "tc_solve_belt": (_i, [_D, _D, _i, _i, _i, _D, _d, ctypes.POINTER(BeltStats), _D, _D]),
    "tc_belt_pressure": (_i, [_D, _D, _i, _i, _i, _D, _i, _D, _D, _D, _I, _D]),
    "tc_belt_values": (_i, [_D, _D, _i, _i, _i, _D, _i, _D, _D, _D, _D, _I, _D]),
    "tc_belt_moments": (_i, [_D, _D, _i, _i, _i, _D, _D, _D]),
    "tc_solve_belt_many": (_i, [_D, _i, _D, _i, _i, _i, _d, _i, _D, _D, _D, _I, _I, _D]),
    "tc_belt_pressure_grid": (_i, [_D, _D, _i, _i, _i, _D, _D, _D, _D, _D]),
    "tc_belt_grid": (_i, [_D, _D, _i, _i, _i, _D, _i, _D, _i, _D, _D, _D, _D]),
    "tc_belt_setup": (_i, [_D, _D, _i, _i, _i, _D, _D, _D]),
}


@lru_cache(maxsize=None)
def clib() -> ctypes.CDLL:
    """The library with the C API of csrc/tirecasadi.h and csrc/tc_ring.h."""
    return _load(ensure_library(), SIGNATURES, NO_LIBRARY)


def _p(a):
    return None if a is None else a.ctypes.data


def _vec(x, n=None):
    a = np.ascontiguousarray(x, dtype=float)
    if n is not None and a.size != n:
        raise ValueError(f"expected {n} values, got {a.size}")
    return a


@lru_cache(maxsize=None)
def work_size() -> int:
    return int(clib().tc_work_size())


_LOCAL = threading.local()


def _work():
    """This thread's work array for the solver calls (caller-owned memory of the C API, kept
    per thread: it also carries the table's slice cache from one solve to the next)."""
    w = getattr(_LOCAL, "work", None)
    if w is None:
        w = _LOCAL.work = np.zeros(work_size())
    return w


# The wrappers below pass numpy arrays by address: every array is bound to a local name
# for the duration of the C call, so none is freed while C reads or writes it.

def critical_speed(formulation: int, tire) -> float:
    t = _vec(tire, layout.N_TIRE)
    return float(clib().tc_critical_speed(formulation, _p(t)))


def check_tire(tire, level: int):
    """(rule, param, value) of tc_check_tire: the first rule the tire vector breaks (0: none)."""
    t = _vec(tire, layout.N_TIRE)
    param, value = np.zeros(1, dtype=np.intc), np.zeros(1)
    rule = int(clib().tc_check_tire(_p(t), level, _p(param), _p(value)))
    return rule, int(param[0]), float(value[0])


def prepare(formulation: int, tire, domain, threads: int = 2):
    """(status, prepared): the ring table built by the full ring (tc_prepare)."""
    lib = clib()
    t, d = _vec(tire, layout.N_TIRE), _vec(domain)
    prep = np.zeros(layout.N_PREPARED)
    work = ctypes.create_string_buffer(lib.tc_prepare_work_bytes(threads))
    st = lib.tc_prepare(formulation, _p(t), _p(d), threads, _p(prep), work)
    return st, prep


def prepare_from_table(formulation: int, tire, table):
    t, tab = _vec(tire, layout.N_TIRE), _vec(table, layout.N_TABLE)
    prep = np.zeros(layout.N_PREPARED)
    st = clib().tc_prepare_from_table(formulation, _p(t), _p(tab), _p(prep))
    return st, prep


def ring_response(prepared, theta0: float, speed: float):
    prep = _vec(prepared, layout.N_PREPARED)
    Q, dQ, w = np.zeros(layout.N_Q), np.zeros(layout.N_Q), _work()
    st = clib().tc_ring_response(_p(prep), theta0, speed, _p(Q), _p(dQ), _p(w))
    return st, Q, dQ


def ring_junction(prepared, theta0: float, speed: float):
    """(status, QJ) of tc_ring_junction: the table's RING_JUNCTION tangents at (theta0, speed)."""
    prep = _vec(prepared, layout.N_PREPARED)
    QJ, w = np.zeros(layout.SIZES["RING_JUNCTION"]), _work()
    st = clib().tc_ring_junction(_p(prep), theta0, speed, _p(QJ), _p(w))
    return st, QJ


def solve(prepared, op, z0=None, tol=1e-10, max_iter=30, newton_on_nine=False, fallbacks=True):
    """(status, z, residual_norm, iterations, report) of tc_solve; z0 None: the initial guess;
    newton_on_nine: skip the structured step (TC_NEWTON_ON_NINE); fallbacks: the solve's fallback
    path (TC_CONTINUE: a failed warm start retries cold, then the continuations in camber and load)."""
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    # one buffer for z and the report (fewer allocations and address lookups per call)
    buf = np.empty(layout.N_Z + layout.N_REPORT)
    buf[: layout.N_Z] = 0.0 if z0 is None else z0
    buf[layout.N_Z:] = np.nan
    w = _work()
    st = Stats()
    a = buf.ctypes.data
    flags = (TC_WARM if z0 is not None else 0) | (TC_NEWTON_ON_NINE if newton_on_nine else 0) | (TC_CONTINUE if fallbacks else 0)
    status = clib().tc_solve(prep.ctypes.data, o.ctypes.data, a, flags, tol, max_iter,
                             ctypes.byref(st), a + 8 * layout.N_Z, w.ctypes.data)
    return status, buf[: layout.N_Z], st.residual_norm, st.iterations, buf[layout.N_Z:]


def _point_buffers():
    """This thread's (buffer [op, z, point], Stats, and tc_solve_point's pointer arguments made
    once: op, z, byref(Stats), point, work) for solve_point: tc.solve's one C call, without
    allocations or argument conversions on the hot path."""
    b = getattr(_LOCAL, "point", None)
    if b is None:
        buf, st = np.empty(layout.N_OP + layout.N_Z + layout.SIZES["POINT"]), Stats()
        a = buf.ctypes.data
        op = (ctypes.c_double * layout.N_OP).from_address(a)          # the buffer's op, set item by item
        ptrs = (ctypes.c_void_p(a), ctypes.c_void_p(a + 8 * _Z0), ctypes.byref(st), ctypes.c_void_p(a + 8 * _Z1),
                ctypes.c_void_p(_work().ctypes.data))
        b = _LOCAL.point = (buf, st, ptrs, _untyped("tc_solve_point"), op)
    return b


@lru_cache(maxsize=None)
def _untyped(name):
    """The C function without ctypes' per-call argument conversion: for the hot path, whose caller
    passes ctypes objects of SIGNATURES[name]'s types (c_void_p, byref, int, float as double)."""
    fn = ctypes.CDLL(str(ensure_library()))[name]       # the same loaded library (dlopen counts)
    fn.restype = SIGNATURES[name][0]
    return fn


_Z0, _Z1 = layout.N_OP, layout.N_OP + layout.N_Z    # the buffer's z


def address(array) -> ctypes.c_void_p:
    """A numpy array's data pointer as a ctypes argument (the caller keeps the array alive)."""
    return ctypes.c_void_p(array.ctypes.data)


def solve_point(prepared, op, z0=None, tol=1e-10, max_iter=30, prepared_address=None):
    """(status, z, residual_norm, iterations, point) of tc_solve_point (with TC_CONTINUE): the
    report, the clipped load fraction and the pressure's moments (layout POINT) in one call.
    ``op`` is (load, camber, speed); ``prepared_address`` prepared's (address(prepared): tc.solve's
    runner keeps it, a numpy array's .ctypes costs about a microsecond a call).  The point is a
    list of floats."""
    buf, st, (o, z, st_ref, point, w), fn, o3 = _point_buffers()
    o3[0], o3[1], o3[2] = op
    if z0 is None:
        flags = TC_CONTINUE          # (a cold start writes z from the initial guess)
    else:
        buf[_Z0:_Z1] = z0
        flags = TC_CONTINUE | TC_WARM
    c_tol = _C_TOL.get(tol)
    if c_tol is None:
        if len(_C_TOL) > 8:
            _C_TOL.clear()
        c_tol = _C_TOL[tol] = ctypes.c_double(tol)
    status = fn(address(prepared) if prepared_address is None else prepared_address, o, z, flags, c_tol,
                int(max_iter), st_ref, point, w)
    # z as an array, the point as a list of floats (what Solution keeps)
    return status, buf[_Z0:_Z1].copy(), st.residual_norm, st.iterations, buf[_Z1:].tolist()


_C_TOL: dict = {}      # tolerances as ctypes doubles (a few: the backends')


def _of_solution(name, prepared, op, z, n, fill=0.0):
    """(status, out[n]) of a C entry f(prepared, op, z, out, work) of a solution z at op (out filled
    with ``fill`` before the call: what it holds if the entry refuses)."""
    prep, o, zz = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(z, layout.N_Z)
    out, w = np.full(n, fill), _work()
    st = getattr(clib(), name)(_p(prep), _p(o), _p(zz), _p(out), _p(w))
    return st, out


def clipped_load_fraction(prepared, op, z):
    """(status, int int max(q, 0) dA / W) of tc_clipped_load_fraction."""
    st, out = _of_solution("tc_clipped_load_fraction", prepared, op, z, 1)
    return st, float(out[0])


def pressure_moments(prepared, op, z):
    """(status, [int int q, int int x q, int int y q]) of tc_pressure_moments."""
    return _of_solution("tc_pressure_moments", prepared, op, z, 3)


def pressure_extrema(prepared, op, z):
    """(status, out) of tc_pressure_extrema: the peak pressure, the smallest q and the lifted area
    (layout MAP_EXTREMA_NAMES; NaN if it refuses)."""
    return _of_solution("tc_pressure_extrema", prepared, op, z, layout.SIZES["MAP_EXTREMA"], np.nan)


def table_domain(variant: int, tire):
    """(status, [theta_min, theta_max, speed_max]) of tc_table_domain."""
    t, out = _vec(tire, layout.N_TIRE), np.full(layout.SIZES["TABLE_DOMAIN"], np.nan)
    st = clib().tc_table_domain(int(variant), _p(t), _p(out))
    return st, out


def load_range(prepared, op):
    """(status, [smallest, largest load]) of the envelope at op's camber and speed (tc_load_range)."""
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    out, w = np.full(2, np.nan), _work()
    st = clib().tc_load_range(_p(prep), _p(o), _p(out), _p(w))
    return st, out


def load_at_deflection(prepared, op, deflection: float):
    """(status, load [N], theta0) of tc_load_at_deflection (op's camber and speed)."""
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    out, w = np.full(2, np.nan), _work()
    st = clib().tc_load_at_deflection(_p(prep), _p(o), float(deflection), _p(out), _p(out) + 8, _p(w))
    return st, float(out[0]), float(out[1])


def grid_memory(check_tol: float | None = None):
    """Grid memory for pressure_grid (tc_grid_init; check_tol: TC_GRID_CHECK_TOL by default)."""
    lib = clib()
    g = np.zeros(int(lib.tc_grid_size()))
    tol = layout.CONSTANTS["GRID_CHECK_TOL"] if check_tol is None else check_tol
    if lib.tc_grid_init(_p(g), float(tol)) != CONVERGED:
        raise ValueError(f"tc_grid_init refused check_tol = {tol!r}")
    return g


def pressure_grid(prepared, op, z, grid, with_q: bool = False):
    """(status, out [TC_GRID_*: peak pressure, lifted area, full_grid], q on the grid or None)
    of tc_pressure_grid; grid: grid_memory() (one per thread)."""
    prep, o, zz = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(z, layout.N_Z)
    n = layout.CONSTANTS["GRID_N"]
    out, w = np.zeros(layout.SIZES["GRID_OUT"]), _work()
    Q = np.zeros((n, n)) if with_q else None
    st = clib().tc_pressure_grid(_p(prep), _p(o), _p(zz), _p(grid), _p(out), _p(Q), _p(w))
    return st, out, Q


def report_q(formulation: int, tire, op, z, Q):
    t, o, zz, q = _vec(tire, layout.N_TIRE), _vec(op, layout.N_OP), _vec(z, layout.N_Z), _vec(Q, layout.N_Q)
    rep, w = np.zeros(layout.N_REPORT), _work()
    st = clib().tc_report_q(formulation, _p(t), _p(o), _p(zz), _p(q), _p(rep), _p(w))
    return st, rep


def solve_many(prepared, ops, tol: float, max_iter: int, block: int, threads: int):
    """tc_solve_many over the rows of ops: (status, z, report, residual_norm, iterations, status[])."""
    prep = _vec(prepared, layout.N_PREPARED)
    ops = np.ascontiguousarray(ops, dtype=float).reshape(-1, layout.N_OP)
    n = ops.shape[0]
    z = np.zeros((n, layout.N_Z))
    rep = np.zeros((n, layout.N_REPORT))
    rn = np.zeros(n)
    it = np.zeros(n, dtype=np.intc)
    st = np.zeros(n, dtype=np.intc)
    threads = min(max(1, threads), layout.CONSTANTS["THREADS_MAX"])     # C's cap: no work for more
    work = np.empty(threads * work_size())
    # in chunks of whole blocks, so that Ctrl-C (handled between C calls) stops a long batch
    # within about a second; blocks start at the same points, so the results are the same bit for bit
    chunk = max(block, (CHUNK_POINTS // block) * block)
    status = 0
    D = 8   # bytes per double
    for i in range(0, n, chunk):
        m = min(chunk, n - i)
        s_ = clib().tc_solve_many(_p(prep), m, ops.ctypes.data + D * layout.N_OP * i, tol, max_iter, block, threads,
                                  z.ctypes.data + D * layout.N_Z * i, rep.ctypes.data + D * layout.N_REPORT * i,
                                  rn.ctypes.data + D * i, it.ctypes.data + 4 * i, st.ctypes.data + 4 * i, _p(work))
        status = max(status, s_)
    return status, z, rep, rn, it, st


CHUNK_POINTS = 65536


# ---------------------------------------------------------------- the contact belt's weak form
def belt_unknowns(nx: int, ny: int) -> int:
    """TC_BELT_NU: the even and odd modes' coefficients, three slots (omega1, omega2, 0; the junction's s, psi, m / (W b)), theta0."""
    return 2 * nx * ny + 4


_BELT_WORK = threading.local()


def _belt_work(nx: int, ny: int):
    """This thread's work for the belt entries of basis (nx, ny) (its first tc_work_size doubles
    carry the table's slice cache, as _work's)."""
    size = int(clib().tc_belt_work_size(nx, ny))
    if size < 0:
        raise ValueError(f"basis ({nx}, {ny}) outside the library's range")
    w = getattr(_BELT_WORK, "work", None)
    if w is None or w.size < size:
        w = _BELT_WORK.work = np.zeros(size)
    return w


def solve_belt(prepared, op, basis, foundation: int, tol=1e-10):
    """(status, u, stats, report) of tc_solve_belt."""
    nx, ny = basis
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    u = np.full(belt_unknowns(nx, ny), np.nan)
    rep = np.full(layout.N_REPORT, np.nan)
    st = BeltStats()
    w = _belt_work(nx, ny)
    status = clib().tc_solve_belt(_p(prep), _p(o), nx, ny, foundation, _p(u), tol, ctypes.byref(st), _p(rep), _p(w))
    return status, u, st, rep


def belt_load_at_theta0(prepared, op, basis, foundation: int, theta0: float, tol=1e-10):
    """(status, load [N], u, stats, report) of tc_belt_load_at_theta0 (op's camber and speed)."""
    nx, ny = basis
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    u, rep, W = np.full(belt_unknowns(nx, ny), np.nan), np.full(layout.N_REPORT, np.nan), np.full(1, np.nan)
    st = BeltStats()
    status = clib().tc_belt_load_at_theta0(_p(prep), _p(o), nx, ny, foundation, float(theta0), _p(W), _p(u), tol,
                                           ctypes.byref(st), _p(rep), _p(_belt_work(nx, ny)))
    return status, float(W[0]), u, st, rep


def belt_load_range(prepared, op, basis, foundation: int, tol=1e-10):
    """(status, [smallest, largest load]) of tc_belt_load_range (op's camber and speed)."""
    nx, ny = basis
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    out = np.full(2, np.nan)
    st = clib().tc_belt_load_range(_p(prep), _p(o), nx, ny, foundation, _p(out), tol, _p(_belt_work(nx, ny)))
    return st, out


def belt_load_at_deflection(prepared, op, basis, foundation: int, deflection: float, tol=1e-10):
    """(status, load [N], theta0) of tc_belt_load_at_deflection (op's camber and speed)."""
    nx, ny = basis
    prep, o = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP)
    out = np.full(2, np.nan)
    st = clib().tc_belt_load_at_deflection(_p(prep), _p(o), nx, ny, foundation, float(deflection), _p(out),
                                           _p(out) + 8, tol, _p(_belt_work(nx, ny)))
    return st, float(out[0]), float(out[1])


def belt_pressure(prepared, op, basis, foundation: int, u, x, y):
    """(status, q, inside) of tc_belt_pressure at the points (x, y) (flattened)."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    xx, yy = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    xs, ys = _vec(xx.ravel()), _vec(yy.ravel())
    q, inside = np.zeros(xs.size), np.zeros(xs.size, dtype=np.intc)
    w = _belt_work(nx, ny)
    st = clib().tc_belt_pressure(_p(prep), _p(o), nx, ny, foundation, _p(uu), xs.size, _p(xs), _p(ys), _p(q),
                                 _p(inside), _p(w))
    return st, q.reshape(xx.shape), inside.reshape(xx.shape).astype(bool)


def belt_values(prepared, op, basis, foundation: int, u, x, y):
    """(status, q unclipped, wbar) of tc_belt_values at the points (x, y) (broadcast)."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    xx, yy = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    xs, ys = _vec(xx.ravel()), _vec(yy.ravel())
    q, wb = np.zeros(xs.size), np.zeros(xs.size)
    w = _belt_work(nx, ny)
    st = clib().tc_belt_values(_p(prep), _p(o), nx, ny, foundation, _p(uu), xs.size, _p(xs), _p(ys), _p(q), _p(wb),
                               None, _p(w))
    return st, q.reshape(xx.shape), wb.reshape(xx.shape)


def solve_belt_many(prepared, ops, basis, foundation: int, tol: float, threads: int):
    """tc_solve_belt_many over the rows of ops: (status, u, report, residual_norm, sweeps, status[]),
    in chunks (Ctrl-C between them, as solve_many)."""
    nx, ny = basis
    prep = _vec(prepared, layout.N_PREPARED)
    ops = np.ascontiguousarray(ops, dtype=float).reshape(-1, layout.N_OP)
    n, nu = ops.shape[0], belt_unknowns(nx, ny)
    u = np.full((n, nu), np.nan)
    rep = np.full((n, layout.N_REPORT), np.nan)
    rn, sw, st = np.zeros(n), np.zeros(n, dtype=np.intc), np.zeros(n, dtype=np.intc)
    threads = min(max(1, threads), layout.CONSTANTS["THREADS_MAX"])     # C's cap: no work for more
    work = np.zeros(threads * int(clib().tc_belt_work_size(nx, ny)))
    # ~1 s a chunk: the clamped ends solve a point in 2-6 ms, the junction in 20-60 ms (its quasi-Newton)
    chunk = 32 * threads if foundation & layout.CONSTANTS["BELT_JUNCTION"] else 4096
    status, D = 0, 8
    for i in range(0, n, chunk):
        m = min(chunk, n - i)
        s_ = clib().tc_solve_belt_many(_p(prep), m, ops.ctypes.data + D * layout.N_OP * i, nx, ny, foundation, tol,
                                       threads, u.ctypes.data + D * nu * i, rep.ctypes.data + D * layout.N_REPORT * i,
                                       rn.ctypes.data + D * i, sw.ctypes.data + 4 * i, st.ctypes.data + 4 * i, _p(work))
        status = max(status, s_)
    return status, u, rep, rn, sw, st


def belt_pressure_grid(prepared, op, basis, foundation: int, u, grid, with_q: bool = False):
    """(status, out [TC_GRID_*], q on the grid or None) of tc_belt_pressure_grid; grid: grid_memory()."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    n = layout.CONSTANTS["GRID_N"]
    out, w = np.zeros(layout.SIZES["GRID_OUT"]), _belt_work(nx, ny)
    Q = np.zeros((n, n)) if with_q else None
    st = clib().tc_belt_pressure_grid(_p(prep), _p(o), nx, ny, foundation, _p(uu), _p(grid), _p(out), _p(Q), _p(w))
    return st, out, Q


def belt_grid(prepared, op, basis, foundation: int, u, xi, s):
    """(status, q unclipped, wbar) on the tensor grid xi x s (tc_belt_grid), arrays (len(xi), len(s))."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    xv, sv = _vec(xi), _vec(s)
    q, wb = np.zeros((xv.size, sv.size)), np.zeros((xv.size, sv.size))
    w = _belt_work(nx, ny)
    st = clib().tc_belt_grid(_p(prep), _p(o), nx, ny, foundation, _p(uu), xv.size, _p(xv), sv.size, _p(sv), _p(q),
                             _p(wb), _p(w))
    return st, q, wb


def belt_moments(prepared, op, basis, foundation: int, u):
    """(status, [int int q, int int x q, int int y q]) of tc_belt_moments."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    out, w = np.zeros(3), _belt_work(nx, ny)
    st = clib().tc_belt_moments(_p(prep), _p(o), nx, ny, foundation, _p(uu), _p(out), _p(w))
    return st, out


def belt_setup(prepared, op, basis, foundation: int, u):
    """(status, setup [layout BELT_SETUP]) of tc_belt_setup at u's theta0."""
    nx, ny = basis
    prep, o, uu = _vec(prepared, layout.N_PREPARED), _vec(op, layout.N_OP), _vec(u, belt_unknowns(nx, ny))
    out, w = np.zeros(layout.SIZES["BELT_SETUP"]), _belt_work(nx, ny)
    st = clib().tc_belt_setup(_p(prep), _p(o), nx, ny, foundation, _p(uu), _p(out), _p(w))
    return st, out


def ring_response_full(formulation: int, tire, theta0: float, speed: float, n: int, levels: int):
    lib = clib()
    t = _vec(tire, layout.N_TIRE)
    Q, dQ = np.zeros(layout.N_Q), np.zeros(layout.N_Q)
    work = ctypes.create_string_buffer(max(lib.tc_full_work_bytes(n, levels), 16))
    st = lib.tc_ring_response_full(formulation, _p(t), theta0, speed, n, levels, _p(Q), _p(dQ), work)
    return st, Q, dQ


def solve_full(formulation: int, tire, op, n: int, levels: int, z0=None, tol=1e-10, max_iter=30, fallbacks=True):
    """(status, z, residual_norm, iterations, Q) of tc_solve_full (fallbacks: TC_CONTINUE, as solve)."""
    lib = clib()
    t, o = _vec(tire, layout.N_TIRE), _vec(op, layout.N_OP)
    z = np.zeros(layout.N_Z) if z0 is None else np.array(z0, dtype=float)
    Q = np.zeros(layout.N_Q)
    st = Stats()
    work = ctypes.create_string_buffer(max(lib.tc_full_work_bytes(n, levels), 16))
    status = lib.tc_solve_full(formulation, _p(t), _p(o), n, levels, _p(z),
                               (TC_WARM if z0 is not None else 0) | (TC_CONTINUE if fallbacks else 0),
                               tol, max_iter,
                               ctypes.byref(st), _p(Q), work)
    return status, z, st.residual_norm, st.iterations, Q


def ring_solve(formulation: int, tire, theta0: float, speed: float, n: int, camber: float, v0=None,
               end=(0.0, 0.0), end_tangents: bool = False):
    """(status, x, Q, dQ, info) of tc_ring_solve; x: v_-3..v_(n-1), u_-2..u_n, phi_-1..phi_n (SI).
    end: the junction's (end rotation [rad], end moment [N m]) of (12), (13); with end_tangents the
    result has a sixth entry, dQe (2 x N_Q: d Q/d end[0], d Q/d end[1] at fixed theta0)."""
    lib = clib()
    t = _vec(tire, layout.N_TIRE)
    e = np.array(end, dtype=float)
    v = np.zeros(n + 3) if v0 is None else np.array(v0, dtype=float)
    Q, dQ, x = np.zeros(layout.N_Q), np.zeros(layout.N_Q), np.zeros(3 * n + 8)
    dQe = np.zeros((2, layout.N_Q))
    info = RingInfo()
    work = ctypes.create_string_buffer(max(lib.tc_ring_work_bytes(n), 16))
    st = lib.tc_ring_solve(formulation, _p(t), theta0, speed, n, _p(e), _p(v), _p(Q), _p(dQ),
                           _p(dQe) if end_tangents else None, camber, _p(x), ctypes.byref(info), work)
    return (st, x, Q, dQ, info, dQe) if end_tangents else (st, x, Q, dQ, info)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["build"] and len(argv) <= 2:
        if len(argv) == 1 and not is_checkout():
            print("an installed tirecasadi is not rebuilt in place (its library was compiled with the wheel): "
                  "reinstall it, or build a copy with: python -m tirecasadi.compiled build DEST.so",
                  file=sys.stderr)
            return 2
        try:
            path = build(argv[1] if len(argv) == 2 else None, verbose=True)
        except RuntimeError as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        print(f"built {path}")
        if len(argv) == 1:   # the checkout's: the tangent library beside it (optional: it needs C++)
            try:
                print(f"built {build_tangent(verbose=True)}")
            except RuntimeError as e:
                print(f"warning: the tangent library (the weak-form belt's sensitivities) was not built: {e}",
                      file=sys.stderr)
        return 0
    print("usage: python -m tirecasadi.compiled build [DEST]", file=sys.stderr)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
