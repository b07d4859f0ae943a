"""The condensed ring: the ring's response table of a tire, built once and cached.

A prepared tire (layout PREPARED) is [formulation, tire parameters, table]; the table is a
Chebyshev fit of the full FD ring's Richardson-extrapolated response Q(theta0, V) (C:
tc_prepare; docs/model.md, "The condensed ring").  The default tire's tables are generated
into generated/default_tire.json by ``make regenerate``; any other tire's table is built
on first use (about 1 s on two cores) and cached in memory and on disk, in a user cache
folder ($TIRECASADI_CACHE, else $XDG_CACHE_HOME/tirecasadi, else ~/.cache/tirecasadi),
keyed by a hash of the tire's ring parameters (RING_PARAMETERS), the formulation and the library:
tires that differ only in the contact belt's and the tread's parameters (K_m, D_xx, G, ...) share
one table (the default tire's generated one among them), each with its own parameters in its
prepared vector (tc_prepare_from_table).  The disk cache is safe to share between processes (Dask
workers, tc.solve_many_tires): an entry is written to a temporary file and renamed into place
(_store), and an entry that does not read back as this tire's table is rebuilt.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import tempfile
import threading
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from . import compiled, layout
from ._version import __version__
from .errors import SolveError, SpeedError

_MEMORY: dict = {}
_LOCK = threading.Lock()
PROGRESS_AFTER = 1.0   # s: a build that takes longer says so on stderr
# the tire parameters the ring sees: the inputs of its kernels' coefficients (the schema's, derived:
# layout.RING_PARAMETERS; tests/test_condensed.py checks them against the kernels' structural
# sparsity).  The table depends on the tire through these only (its domain too: V_c of (1)).
RING_PARAMETERS = layout.RING_PARAMETERS
_RING_INDEX = np.array([layout.TIRE_NAMES.index(k) for k in RING_PARAMETERS])


@lru_cache(maxsize=None)
def _default() -> dict:
    return json.loads(resources.files("tirecasadi.generated").joinpath("default_tire.json").read_text())


@lru_cache(maxsize=None)
def library_key() -> str:
    """What a cached table depends on besides the tire: the generated and driver C, the layout."""
    return f"{__version__}-{compiled._digest()[:16]}"


def critical_speed(tire_vector, formulation: str) -> float:
    """The standing-wave onset of (1) [m/s] (C: tc_critical_speed; tirecasadi.inputs caches it
    per tire)."""
    try:
        return compiled.critical_speed(layout.FORMULATION_CODE[formulation], tire_vector)
    except compiled.LibraryError:
        # without the library (backend="casadi"): the default tire's V_c is in its generated table
        if not is_default(tire_vector):
            raise
        d = _default()["tables"][formulation]
        return d[layout.TABLE_DOMAIN_NAMES.index("speed_max")] / layout.CONSTANTS["SPEED_MAX_FRACTION"]


def is_default(tire_vector) -> bool:
    d = _default()
    return np.array_equal(np.asarray(tire_vector, float), np.array([d["tire"][k] for k in layout.TIRE_NAMES]))


def same_ring(tire_vector, other) -> bool:
    """Whether two tire vectors have the same ring parameters (RING_PARAMETERS): one ring table."""
    return np.array_equal(np.asarray(tire_vector, float)[_RING_INDEX], np.asarray(other, float)[_RING_INDEX])


def domain(tire_vector, formulation: str, readings: dict | None = None) -> list:
    """(theta_min, theta_max, speed_max) of the table: speed_max = SPEED_MAX_FRACTION V_c;
    theta_min = THETA0_MIN_SHEAR with the shear end condition (22) and the printed (6) (the
    paper formulation), whose response has a pole at small theta0 (docs/model.md, "Readings",
    "Torsion in (6)"); THETA0_MIN otherwise."""
    r = layout.readings(formulation, readings)
    st, dom = compiled.table_domain(layout.variant_code(formulation, r), tire_vector)   # C's rule, once
    if st != compiled.CONVERGED:
        raise SolveError("ring table domain (tc_table_domain)", math.inf, 0.0, {"formulation": formulation})
    return [float(v) for v in dom]


def cache_dir() -> Path:
    env = os.environ.get("TIRECASADI_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "tirecasadi"


def writable_cache() -> Path | None:
    """The cache directory if tables can be written there (made if missing), else None (they stay in
    memory).  It is made below an existing home or XDG_CACHE_HOME, never the home itself: a HOME
    that points at a missing directory gets no directory made for it (TIRECASADI_CACHE, the
    user's own choice, is made with its parents)."""
    d = cache_dir()
    try:
        if not d.is_dir():
            if os.environ.get("TIRECASADI_CACHE"):
                d.mkdir(parents=True, exist_ok=True)
            else:
                base = d.parent
                if not (base.is_dir() or base.parent.is_dir()):
                    return None
                d.mkdir(parents=True, exist_ok=True)
        return d if os.access(d, os.W_OK) else None
    except OSError:
        return None


def _key(tire_vector, code: int) -> str:
    """The table's key: its ring parameters, the variant, the library."""
    h = hashlib.sha256()
    h.update(np.asarray(tire_vector, dtype="<f8")[_RING_INDEX].tobytes())
    h.update(f"{code}|{library_key()}".encode())
    return h.hexdigest()[:32]


def _store(path: Path, prep: np.ndarray) -> bool:
    """Write a table to the cache atomically: into a temporary file of a unique name beside it
    (tempfile.mkstemp: unique across processes, threads and hosts sharing the folder), then
    renamed over the entry (os.replace, atomic on POSIX).  Processes or Dask workers that build the
    same tire at once each write a whole file and the last rename wins; a reader sees either no
    entry or a whole one, never a half-written one.  False (and no file left) when the folder cannot
    be written: the table then stays in memory only."""
    if writable_cache() is None:
        return False
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as fh:
            os.fchmod(fh.fileno(), 0o644)     # mkstemp's 0600 would hide a shared cache's entry from the others
            np.save(fh, prep)
        os.replace(tmp, path)
        return True
    except OSError:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        return False


def build(tire_vector, code: int, threads: int = 2) -> np.ndarray:
    """A prepared tire from the full ring (C: tc_prepare), with a message if it takes > 1 s."""
    formulation, readings = layout.readings_of_code(code)
    dom = domain(tire_vector, formulation, readings)
    if not math.isfinite(dom[2]) or dom[2] <= 0:
        raise SpeedError(0.0, dom[2] / layout.CONSTANTS["SPEED_MAX_FRACTION"])
    where = writable_cache()
    note = f"once; cached in {where}" if where else "kept in memory only: the cache directory cannot be written"
    timer = threading.Timer(PROGRESS_AFTER, lambda: print("tirecasadi: building the ring table of this tire "
                                               f"({note}) ...", file=sys.stderr, flush=True))
    timer.start()
    try:
        st, prep = compiled.prepare(code, tire_vector, dom, threads)
    finally:
        timer.cancel()
        timer.join()
    if st != compiled.CONVERGED:
        raise SolveError("ring table build: the free belt's response Q(theta0, V) of this tire has a "
                         "singularity (a pole) in the table's domain, or a node's ring solve failed "
                         "(docs/model.md, Readings: the table check)", math.inf, 0.0,
                         {"formulation": formulation, "variant": code, "status": st})
    return prep


def prepared(tire, formulation: str = "consistent", readings: dict | None = None) -> np.ndarray:
    """The prepared tire (layout PREPARED) of a tirecasadi.Tire with the formulation's readings
    (or the given ones, layout.readings): from memory, disk, the generated default tables, or
    built.  The contact rows' readings do not change the table (layout.table_code): it is the
    table of the ring's readings with its code."""
    code = layout.variant_code(formulation, readings or layout.READINGS[formulation])
    fast = _MEMORY.get((tire, code))
    if fast is not None:
        return fast
    table_code = layout.table_code(code)
    if table_code != code:
        prep = prepared(tire, formulation, layout.readings_of_code(table_code)[1]).copy()
        prep[layout.PREP_FORMULATION] = code
        prep.setflags(write=False)
        _MEMORY[(tire, code)] = prep
        return prep
    vec = np.array(tire.vector(), dtype=float)
    key = _key(vec, code)
    with _LOCK:
        shared = _MEMORY.get(key)          # the table of a tire with the same ring parameters
        if shared is None:
            d = _default()
            if code == layout.FORMULATION_CODE[formulation] and same_ring(vec, [d["tire"][k] for k in layout.TIRE_NAMES]):
                shared = np.asarray(d["tables"][formulation], float)
            else:
                path = cache_dir() / f"{key}.npy"
                prep = None
                if path.is_file():
                    try:
                        prep = np.load(path)
                        if prep.shape != (layout.N_PREPARED,) or not same_ring(prep[layout.PREP_TIRE:layout.PREP_TABLE], vec):
                            prep = None
                    except (OSError, ValueError):
                        prep = None
                if prep is None:
                    prep = build(vec, code)
                    _store(path, prep)      # (a read-only home: the table stays in memory only)
                shared = prep[layout.PREP_TABLE:]
            shared = np.array(shared, float)
            shared.setflags(write=False)
            _MEMORY[key] = shared
        # this tire's own prepared vector: its parameters (all of them) with the shared table
        try:
            st, prep = compiled.prepare_from_table(code, vec, shared)
        except compiled.LibraryError:   # backend="casadi" without the library: the same layout
            st, prep = compiled.CONVERGED, np.concatenate([[float(code)], vec, shared])
        if st != compiled.CONVERGED:
            from .tire import check_physical
            check_physical(tire)           # a tire outside the rules: its TireFileError names the key
            raise RuntimeError("a ring table (generated/default_tire.json or the cache) is invalid for this tire; "
                               "run make regenerate, or clear the cache folder " + str(cache_dir()))
        prep.setflags(write=False)
        _MEMORY[(tire, code)] = prep
        return prep


def held(tire) -> set:
    """The variant codes of the tire's tables in this process's memory."""
    return {k[1] for k in list(_MEMORY) if isinstance(k, tuple) and k[0] == tire}


def forget(tire, keep=()) -> int:
    """Drop the tire's tables (but the codes in ``keep``) from this process's memory where they are
    in the disk cache: their next use reads them back (~1 ms) instead of building them.  The memory
    otherwise keeps every table it has seen (~110 kB each): tc.solve_many_tires forgets the tables
    it brought in, so that a worker's memory stays flat over a study of many tires.  Returns how
    many were dropped; a table without a disk entry (the default tire's, an unwritable cache) stays."""
    n = 0
    with _LOCK:
        vec = None
        for k in [k for k in list(_MEMORY) if isinstance(k, tuple) and k[0] == tire and k[1] not in keep]:
            vec = np.array(tire.vector(), dtype=float) if vec is None else vec
            key = _key(vec, layout.table_code(k[1]))
            if (cache_dir() / f"{key}.npy").is_file():
                _MEMORY.pop(k, None)
                _MEMORY.pop(key, None)
                n += 1
    return n


def speed_max(prep) -> float:
    return float(prep[layout.PREP_TABLE + layout.TABLE_DOMAIN_NAMES.index("speed_max")])


def theta0_range(prep) -> tuple:
    i = layout.PREP_TABLE + layout.TABLE_DOMAIN_NAMES.index("theta_min")
    j = layout.PREP_TABLE + layout.TABLE_DOMAIN_NAMES.index("theta_max")
    return float(prep[i]), float(prep[j])
