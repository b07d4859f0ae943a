"""Many tires: one tc.solve_many batch per tire, in process or mapped over a Dask cluster (issue 21).

tc.solve_many_tires(tires, load, camber, speed, client=None, **options) -> [Batch, ...], one per
tire in the order of ``tires``.  Each tire's batch is exactly tc.solve_many(tire, load, camber,
speed, **options): the task builds the tire's ring table or reads it from the cache
(tirecasadi/condensed.py; a worker's memory, then the disk cache, whose entries are written
atomically), then solves the batch in C.  Without a client the tires are solved one after the
other in this process; with a dask.distributed.Client each tire is one task on the cluster, and
the batches are the same bit for bit (tests/test_many_tires.py).  Dask is optional
(`pip install 'tirecasadi[dask]'`): this module imports it only when a client is given.
docs/many_tires.md: how it scales, its costs and limits.
"""
from __future__ import annotations

import uuid
from collections.abc import Sequence

from . import condensed
from .errors import InputError, SolveError, _rebuild
from .solve import solve_many
from .tire import Tire

# the errors that are one tire's: solve_many refuses the tire or its inputs (InputError and its
# SpeedError, TireFileError) or cannot solve it (SolveError: a ring table with a pole).  They are
# collected, and the other tires still run (one that every tire raises alike, as a bad option's
# InputError, is raised as solve_many raises it); anything else (a bug, MemoryError) is raised at once.
TIRE_ERRORS = (InputError, SolveError)

DASK_HINT = "pip install 'tirecasadi[dask]'"


class _Failed:
    """A task's result when its tire's solve_many raised one of TIRE_ERRORS (returned, not raised:
    the worker does not log an expected failure as a crashed task)."""

    __slots__ = ("error",)

    def __init__(self, error):
        self.error = error


def _one(tire: Tire, load, camber, speed, options: dict):
    """One tire's batch (the task run on a worker, or in process): its Batch, or _Failed.  The
    tire's ring tables that it brought into memory are dropped again where they are on disk
    (condensed.forget): over many tires a process's memory stays flat."""
    kept = condensed.held(tire)
    try:
        return solve_many(tire, load, camber, speed, **options)
    except TIRE_ERRORS as e:
        return _Failed(e)
    finally:
        condensed.forget(tire, keep=kept)


def _task(tire: Tire, common):
    load, camber, speed, options = common
    return _one(tire, load, camber, speed, options)


def check_tires(tires) -> list:
    """The tires as a list, else InputError('tires') (not a sequence, empty) or InputError('tires[i]')."""
    if isinstance(tires, Tire):
        raise InputError("tires", "must be a sequence (list, tuple) of tirecasadi.Tire, got one Tire "
                         "(one tire: tc.solve_many, or [tire])")
    if isinstance(tires, (str, bytes)) or not isinstance(tires, Sequence):
        raise InputError("tires", f"must be a sequence (list, tuple) of tirecasadi.Tire, got {type(tires).__name__}")
    tires = list(tires)
    if not tires:
        raise InputError("tires", "is empty: give at least one tirecasadi.Tire")
    for i, t in enumerate(tires):
        if not isinstance(t, Tire):
            raise InputError(f"tires[{i}]", "must be a tirecasadi.Tire (tc.load_tire(), Tire.replace(...)), "
                             f"got {type(t).__name__}")
    return tires


def check_client(client):
    """A dask.distributed.Client, else ImportError (dask is not installed) or InputError('client')."""
    try:
        from distributed import Client
    except ImportError as e:
        raise ImportError(f"solve_many_tires(client=...) needs dask.distributed, which is not installed: "
                          f"{DASK_HINT}") from e
    if not isinstance(client, Client):
        raise InputError("client", f"must be a dask.distributed.Client (or None: solve in this process), "
                         f"got {type(client).__name__}")
    if getattr(client, "asynchronous", False):
        raise InputError("client", "is asynchronous: solve_many_tires waits for its results; give a "
                         "synchronous Client")
    return client


def _named(error, i: int, tire: Tire):
    """The tire's error, of its own type and attributes, with its message led by the tire's index
    and label (its argument: tires[i]); the original is its __cause__."""
    named = _rebuild(type(error), (f"tires[{i}] ({tire.label}): {error}",), dict(vars(error)))
    if isinstance(named, InputError):
        named.argument = f"tires[{i}]"
    named.tire_index = i
    return named


def solve_many_tires(tires, load, camber=0.0, speed=0.0, *, client=None, **options) -> list:
    """tc.solve_many(tire, load, camber, speed, **options) for every tire of ``tires``: a list of
    Batch, one per tire, in the order of ``tires``.

    tires: a sequence (list, tuple) of tirecasadi.Tire (Tire.replace makes variants).  load,
    camber, speed and the keywords ``options`` are solve_many's, passed through unchanged: every
    tire solves the same operating points with the same options.
    client: None (the tires one after the other in this process) or a dask.distributed.Client: one
    task per tire on its cluster (`pip install 'tirecasadi[dask]'`).  A task builds its tire's ring
    table or reads it from the cache (the worker's memory, else the disk cache, $TIRECASADI_CACHE as
    the worker sees it: a folder shared by the workers, or each host's own), then solves the batch
    in C.  On a cluster solve_many's ``threads`` defaults to 1 (the workers are the parallelism;
    pass threads= to change it); the results do not depend on it, nor on where a tire ran: they are
    the serial run's, bit for bit.  Each Batch's ``tire`` is the given Tire object.

    Failures follow solve_many's rules, tire by tire.  Within a tire's batch a point that does not
    converge is marked (converged False, reason, NaN), as solve_many marks it.  What makes
    solve_many raise for a tire (an InputError: a bad argument, a speed above this tire's limit, a
    tire outside its physical ranges; a SolveError: a ring table with a pole) does not stop the
    other tires: they are all solved, then the first failed tire's error is raised, of its own type
    (tc.InputError, tc.SpeedError, tc.TireFileError, tc.SolveError), its message led by the tire's
    index and label ("tires[3] (175SR14 @ 0.2 MPa): speed: ...", argument "tires[3]"), with
    ``tire_index``, ``batches`` (the list, None where a tire failed) and ``failures`` ({index: the
    tire's own error}).  An error that every tire raised alike (a bad load or keyword value: no
    tire's own) is raised as solve_many raises it, without an index, with the same attributes.  Other
    exceptions (an unknown keyword, a worker lost) are raised at once, and a cluster's remaining
    tasks are cancelled.  Bad ``tires`` or ``client`` raise InputError naming them (tires[i] for a
    wrong element); a client without dask installed, ImportError.
    """
    tires = check_tires(tires)
    if client is not None:
        check_client(client)
        results = _on_cluster(client, tires, load, camber, speed, {"threads": 1, **options})
    else:
        results = [_one(t, load, camber, speed, options) for t in tires]
    batches, failures = [], {}
    for i, (tire, r) in enumerate(zip(tires, results)):
        if isinstance(r, _Failed):
            failures[i] = r.error
            batches.append(None)
            continue
        if r.tire is not tire:
            if r.tire != tire:
                raise RuntimeError(f"solve_many_tires: the batch at tires[{i}] is {r.tire.label}'s, not {tire.label}'s")
            # the worker's unpickled copy (equal) -> the caller's object, before anyone sees the Batch
            r.__dict__["tire"] = tire
        batches.append(r)
    if failures:
        i = min(failures)
        first = failures[i]
        if len(failures) == len(tires) and all(type(e) is type(first) and e.args == first.args
                                                for e in failures.values()):
            err = _rebuild(type(first), first.args, dict(vars(first)))  # every tire's: not a tire's own
        else:
            err = _named(first, i, tires[i])
        err.batches, err.failures = batches, failures
        raise err from first
    return batches


def _on_cluster(client, tires, load, camber, speed, options) -> list:
    """One task per tire (the inputs scattered once), results in the order of tires."""
    # a key of its own (hash=False): with the content's hash, a second call with the same inputs
    # would reuse the key that the first call's release is deleting ("lost dependencies")
    [common] = client.scatter([(load, camber, speed, options)], hash=False)
    run = uuid.uuid4().hex[:12]
    futures = client.map(_task, tires, common=common, key=[f"tirecasadi-tire-{i}-{run}" for i in range(len(tires))])
    try:
        return client.gather(futures)
    except BaseException:
        client.cancel(futures)
        raise


__all__ = ["solve_many_tires"]
