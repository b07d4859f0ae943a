"""Many tires on Dask (issue 21, item 3): tc.solve_many_tires, in process and on a LocalCluster.

One Batch per tire in the order of the tires, each solve_many's own batch bit for bit whether it
ran here or on a worker; bad input named; a tire's failure does not lose the others; the ring
tables come from the cache (counted on the workers: no rebuild on a second run) and concurrent
writers of one cache entry leave one whole file.  The cluster: 2 worker processes of one thread
(the machine has 2 cores), started once for the module.
"""
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import condensed, layout, many_tires

distributed = pytest.importorskip("distributed")
cloudpickle = pytest.importorskip("cloudpickle")

TIRE = tc.load_tire()
# variants of the default tire with other ring tables (the default's ships with the package)
VARIANTS = [TIRE.replace(p=0.2e6), TIRE.replace(K_t=1.05 * TIRE.K_t, K_r0=0.95 * TIRE.K_r0)]
TIRES = [TIRE, *VARIANTS]
W = np.array([3000.0, 4000.0, 5000.0])
CAMBER, SPEED = np.radians(1.0), 10.0


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    cloudpickle.register_pickle_by_value(sys.modules[__name__])   # client.run's helpers below, by value
    old = os.environ.get("TIRECASADI_CACHE")
    os.environ["TIRECASADI_CACHE"] = str(tmp_path_factory.mktemp("worker-cache"))   # the workers inherit it
    try:
        with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                      dashboard_address=None) as cluster, distributed.Client(cluster) as c:
            yield c
    finally:
        if old is None:
            os.environ.pop("TIRECASADI_CACHE", None)
        else:
            os.environ["TIRECASADI_CACHE"] = old
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])


# --- run on the workers (client.run): their cache folder, memory and a count of table builds
def _worker_reset(folder):
    """This worker's tables from `folder` only: its memory emptied, its builds counted from 0."""
    from tirecasadi import condensed as c
    os.environ["TIRECASADI_CACHE"] = folder
    c._MEMORY.clear()
    if not hasattr(c, "_real_build"):
        c._real_build = c.build

        def counted(*a, **k):
            c._builds += 1
            return c._real_build(*a, **k)
        c.build = counted
    c._builds = 0


def _worker_builds():
    from tirecasadi import condensed as c
    return c._builds


@pytest.fixture
def fresh(tmp_path, monkeypatch, client):
    """A fresh cache folder for the workers and for this process, empty memories: every table is
    built again (here too: this process's builds are counted in `fresh.builds`)."""
    folder = tmp_path / "cache"
    folder.mkdir()
    monkeypatch.setenv("TIRECASADI_CACHE", str(folder))
    monkeypatch.setattr(condensed, "_MEMORY", {})
    counter = {"n": 0}
    real = condensed.build

    def counted(*a, **k):
        counter["n"] += 1
        return real(*a, **k)
    monkeypatch.setattr(condensed, "build", counted)
    client.run(_worker_reset, str(folder))

    class Fresh:
        path = folder

        @staticmethod
        def builds():          # this process's
            return counter["n"]

        @staticmethod
        def worker_builds():   # the workers', summed
            return sum(client.run(_worker_builds).values())
    return Fresh


def assert_same_bits(a: tc.Batch, b: tc.Batch):
    """Every column of two batches equal bit for bit: inputs, the report's outputs, coefficients,
    unknowns, converged flags, reasons, residuals, iterations, the clipped fraction."""
    assert a.tire == b.tire and a.readings == b.readings and (a.basis, a.foundation, a.ends) == (b.basis, b.foundation, b.ends)
    cols = {k: (getattr(a, k), getattr(b, k)) for k in ("load", "camber", "speed", "coefficients", "z", *tc.Batch.FIELDS)}
    cols.update({f"report.{k}": (a.report[k], b.report[k]) for k in layout.REPORT_NAMES})
    for k, (x, y) in cols.items():
        x, y = np.asarray(x), np.asarray(y)
        assert x.shape == y.shape and x.dtype == y.dtype, k
        if x.dtype == object:
            assert x.tolist() == y.tolist(), k
        else:
            assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), k
            assert x.tobytes() == y.tobytes(), k          # the bits, NaN payloads and signed zeros too


# ------------------------------------------------------------------ results
def test_distributed_is_serial_bit_for_bit_one_batch_per_tire_in_order(client, fresh, monkeypatch):
    """Each worker builds its tire's table (the workers' own cache), this process builds its own
    (another folder): the batches agree bit for bit, with solve_many's own, tire by tire, in order."""
    on_dask = tc.solve_many_tires(TIRES, W, CAMBER, SPEED, client=client)
    assert fresh.worker_builds() == len(VARIANTS) and fresh.builds() == 0     # built on the workers
    assert sorted(p.name for p in fresh.path.iterdir()) == sorted(p.name for p in fresh.path.glob("*.npy"))
    assert len(list(fresh.path.glob("*.npy"))) == len(VARIANTS)

    monkeypatch.setenv("TIRECASADI_CACHE", str(fresh.path / "serial"))   # this process: its own tables
    here = tc.solve_many_tires(TIRES, W, CAMBER, SPEED)
    assert fresh.builds() == len(VARIANTS)
    direct = [tc.solve_many(t, W, CAMBER, SPEED) for t in TIRES]
    assert len(on_dask) == len(here) == len(TIRES)
    for t, a, b, c in zip(TIRES, on_dask, here, direct):
        assert a.tire is t and b.tire is t
        assert a.converged.all()
        assert_same_bits(a, b)
        assert_same_bits(a, c)
    # the tires differ, so the order is checked by the values: reversed in, reversed out
    assert not np.array_equal(on_dask[0].theta0, on_dask[1].theta0)
    back = tc.solve_many_tires(TIRES[::-1], W, CAMBER, SPEED, client=client)
    for a, b in zip(back, here[::-1]):
        assert_same_bits(a, b)


def test_options_are_solve_manys(client):
    """The keywords reach solve_many unchanged (the paper's scheme, the clipped fraction, a grid)."""
    tires = [TIRE, VARIANTS[0]]
    W2, al2 = W[:, None], np.radians([0.0, 2.0])[None, :]
    opts = dict(basis="paper", pressure_map=True, torque_ends=1)
    on_dask = tc.solve_many_tires(tires, W2, al2, SPEED, client=client, **opts)
    for t, a in zip(tires, on_dask):
        b = tc.solve_many(t, W2, al2, SPEED, **opts)
        assert a.load.shape == (3, 2) and a.basis is None and a.readings["torque_ends"] == 1
        assert np.isfinite(a.clipped_load_fraction).all()
        assert_same_bits(a, b)


def test_calls_with_the_same_inputs_in_a_row(client):
    """Each call's inputs are scattered under a key of their own: a call does not lose them to the
    release of the previous call's (same content, same hash)."""
    first = tc.solve_many_tires([TIRE], W[:1], CAMBER, SPEED, client=client, basis="paper")
    for _ in range(10):
        assert_same_bits(tc.solve_many_tires([TIRE], W[:1], CAMBER, SPEED, client=client, basis="paper")[0], first[0])


# ------------------------------------------------------------------ the cache
def test_a_second_run_reads_the_tables_from_the_cache(client, fresh):
    """First run: each new tire's table built once on a worker, one whole file each.  Second run,
    with the workers' memory emptied: no build anywhere, the files untouched (same inode and
    modification time: a rebuild would have renamed a new file over them), the same bits."""
    tires = VARIANTS[:2]
    first = tc.solve_many_tires(tires, W[:1], CAMBER, SPEED, client=client, basis="paper")
    assert fresh.worker_builds() == 2
    files = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in fresh.path.glob("*.npy")}
    assert len(files) == 2
    client.run(_worker_reset, str(fresh.path))          # the workers forget their tables
    second = tc.solve_many_tires(tires, W[:1], CAMBER, SPEED, client=client, basis="paper")
    assert fresh.worker_builds() == 0 and fresh.builds() == 0
    assert {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in fresh.path.glob("*.npy")} == files
    for a, b in zip(first, second):
        assert_same_bits(a, b)


def _worker_tables():
    from tirecasadi import condensed as c
    return sum(isinstance(k, tuple) for k in c._MEMORY)


def test_memory_stays_flat_over_many_tires(client, fresh, monkeypatch):
    """The tables a run brought into memory are dropped after their tire's batch where they are on
    disk (a worker's memory does not grow with the number of tires); one already held stays; with
    an unwritable cache a table stays in memory (not rebuilt on the next use)."""
    tires = [TIRE, *VARIANTS[:2]]
    held = condensed.prepared(VARIANTS[1])                      # held before: kept
    tc.solve_many_tires(tires, W[:1], CAMBER, SPEED, basis="paper")
    assert condensed.held(VARIANTS[0]) == set() and condensed.held(TIRE)      # the default's: not on disk
    assert condensed.held(VARIANTS[1]) and condensed.prepared(VARIANTS[1]) is held
    assert fresh.builds() == 2 and len(list(fresh.path.glob("*.npy"))) == 2
    tc.solve_many_tires(tires, W[:1], CAMBER, SPEED, client=client, basis="paper")
    assert sum(client.run(_worker_tables).values()) == 1 and fresh.worker_builds() == 0   # the default's
    tc.solve_many_tires(VARIANTS[:1], W[:1], CAMBER, SPEED, basis="paper")
    assert fresh.builds() == 2                                  # read back from disk
    monkeypatch.setenv("TIRECASADI_CACHE", str(fresh.path / "missing" / "x"))
    monkeypatch.setattr(condensed, "writable_cache", lambda: None)
    tc.solve_many_tires(VARIANTS[:1], W[:1], CAMBER, SPEED, basis="paper")
    assert fresh.builds() == 3 and condensed.held(VARIANTS[0])   # nowhere on disk: kept in memory


def test_workers_building_one_table_at_once_leave_one_whole_entry(client, fresh):
    """The same tire twice, on two workers with empty caches: both build it at once, both write the
    entry (a temporary file renamed over it), and one whole file remains, no temporary one."""
    t = VARIANTS[0]
    a, b = tc.solve_many_tires([t, t], W[:1], CAMBER, SPEED, client=client, basis="paper")
    assert fresh.worker_builds() >= 1
    assert [p.suffix for p in fresh.path.iterdir()] == [".npy"]
    prep = np.load(next(fresh.path.iterdir()))
    assert prep.shape == (layout.N_PREPARED,) and np.array_equal(prep[layout.PREP_TIRE:layout.PREP_TABLE], t.vector())
    assert np.array_equal(prep, condensed.prepared(t)) and fresh.builds() == 0     # read here, not built
    assert_same_bits(a, b)


def test_cache_writes_are_atomic_under_concurrent_writers_and_readers(tmp_path, monkeypatch):
    """condensed._store: threads writing different tables to one entry while others read it: every
    read is one whole table (never a half-written file), no temporary file is left."""
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path))
    path = tmp_path / "entry.npy"
    tables = [np.full(200_000, float(i)) for i in range(4)]      # 1.6 MB each: a write takes a while
    condensed._store(path, tables[0])
    bad, stop = [], threading.Event()

    def write(i):
        for _ in range(15):
            condensed._store(path, tables[i])

    def read():
        while not stop.is_set():
            try:
                x = np.load(path)
            except (OSError, ValueError) as e:    # a truncated or empty file
                bad.append(repr(e))
                continue
            if x.shape != (200_000,) or not (x == x[0]).all():
                bad.append("mixed")
    writers = [threading.Thread(target=write, args=(i,)) for i in range(4)]
    readers = [threading.Thread(target=read) for _ in range(2)]
    for th in readers + writers:
        th.start()
    for th in writers:
        th.join()
    stop.set()
    for th in readers:
        th.join()
    assert not bad, bad[:3]
    assert [p.name for p in tmp_path.iterdir()] == ["entry.npy"]
    assert oct(path.stat().st_mode & 0o777) == oct(0o644)


def test_a_failed_cache_write_leaves_no_file(tmp_path, monkeypatch):
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path))

    def broken(fh, arr):
        fh.write(b"\x93NUMPY half")
        raise OSError("disk full")
    monkeypatch.setattr(condensed.np, "save", broken)
    assert condensed._store(tmp_path / "entry.npy", np.zeros(3)) is False
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------ failures
SLOW = TIRE.replace(p=0.15e6)          # a lower speed limit than the default tire's


@pytest.mark.parametrize("where", ["serial", "dask"])
def test_a_tires_error_names_it_and_keeps_the_others(where, request):
    """A speed between the two tires' limits: the slow tire's SpeedError, named by its index and
    label, raised after the others were solved (their batches on the error)."""
    client = request.getfixturevalue("client") if where == "dask" else None
    V = 0.5 * (tc.speed_max(SLOW) + tc.speed_max(TIRE))
    tires = [TIRE, SLOW, TIRE]
    with pytest.raises(tc.SpeedError) as info:
        tc.solve_many_tires(tires, W, CAMBER, V, client=client, basis="paper")
    e = info.value
    assert str(e).startswith(f"tires[1] ({SLOW.label}): speed: ") and e.argument == "tires[1]" and e.tire_index == 1
    assert e.speed_max == tc.speed_max(SLOW) and isinstance(e.__cause__, tc.SpeedError)
    assert list(e.failures) == [1] and e.batches[1] is None
    assert e.batches[0].tire is TIRE and e.batches[2].tire is TIRE
    assert_same_bits(e.batches[0], tc.solve_many(TIRE, W, CAMBER, V, basis="paper"))


@pytest.mark.parametrize("where", ["serial", "dask"])
def test_an_error_of_every_tire_is_solve_manys(where, request):
    """A bad argument common to all tires is raised as solve_many raises it (no tire's index)."""
    client = request.getfixturevalue("client") if where == "dask" else None
    with pytest.raises(tc.InputError) as info:
        tc.solve_many_tires([TIRE, SLOW], W, CAMBER, SPEED, client=client, basis="paper", threads=0)
    assert info.value.argument == "threads" and str(info.value).startswith("threads: ")
    assert sorted(info.value.failures) == [0, 1]
    with pytest.raises(tc.InputError) as info:               # an unknown option: named, as solve_many names it
        tc.solve_many_tires([TIRE], W, CAMBER, SPEED, client=client, nonsense=1)
    assert info.value.argument == "nonsense"


def test_the_packages_errors_pickle():
    """What a worker raises reaches the caller with its type and attributes."""
    import pickle
    for e in (tc.InputError("load", "bad"), tc.SpeedError(60.0, 70.0, 56.0), tc.TireFileError("p", "bad"),
              tc.SolveError("ring table build", float("inf"), 0.0, {"status": 3}), tc.CalibrationError("unmet")):
        f = pickle.loads(pickle.dumps(e))
        assert type(f) is type(e) and f.args == e.args and vars(f) == vars(e)


# ------------------------------------------------------------------ bad input
@pytest.mark.parametrize("tires, argument", [
    ([], "tires"), ((), "tires"), (TIRE, "tires"), ("175SR14", "tires"), (None, "tires"),
    ((t for t in [TIRE]), "tires"), ([TIRE, "175SR14"], "tires[1]"), ([None], "tires[0]"),
])
def test_bad_tires(tires, argument):
    with pytest.raises(tc.InputError) as info:
        tc.solve_many_tires(tires, W, CAMBER, SPEED)
    assert info.value.argument == argument and str(info.value).startswith(f"{argument}: ")


@pytest.mark.parametrize("client", [object(), "tcp://127.0.0.1:8786", 2])
def test_a_client_that_is_not_a_dask_client(client):
    with pytest.raises(tc.InputError) as info:
        tc.solve_many_tires([TIRE], W, CAMBER, SPEED, client=client)
    assert info.value.argument == "client"


def test_a_client_without_dask_installed(monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)     # import distributed -> ImportError
    with pytest.raises(ImportError, match=r"tirecasadi\[dask\]"):
        tc.solve_many_tires([TIRE], W, CAMBER, SPEED, client=object())
    assert tc.solve_many_tires([TIRE], W[:1], CAMBER, SPEED, basis="paper")[0].converged.all()   # no client: no dask


def test_importing_tirecasadi_does_not_import_dask():
    code = ("import sys, tirecasadi as tc; tc.solve_many_tires; import tirecasadi.many_tires; "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('dask', 'distributed')]; "
            "assert not bad, bad; assert 'solve_many_tires' in dir(tc)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_many_tires_is_exported_lazily():
    assert tc.solve_many_tires is many_tires.solve_many_tires and "solve_many_tires" in tc.__all__
