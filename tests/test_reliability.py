"""The reliability classes of issue 19, one test named after each (the entries around the solve
skipped checks that the solve has).  Others live beside what they guard:
test_solve.py::test_warm_starts_retry_cold_on_failure (and its continuations),
test_batch_embed.py::test_threads_beyond_the_cap_are_the_cap, test_validity.py::
test_c_report_and_pressure_refuse_without_writing_nonsense (C outputs untouched on error) and
::test_prepare_from_table_checks_the_tire."""
from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled, condensed, layout

TIRE = tc.load_tire()
DEG = math.radians(1.0)


def test_warm_starts_retry_cold_on_out_of_range():
    """A warm start whose Newton ends at a root outside the envelope (the report's theta0 beyond the
    table) retries cold (TC_CONTINUE): tc.solve and the C solve return the cold solve's root.  Plain
    Newton on nine from a start far beyond the table, capped at its cold count, stands for the
    spurious root of the extrapolated table (the structured solve reaches the root from there)."""
    prep = condensed.prepared(TIRE)
    op = np.array([4000.0, 2 * DEG, 10.0])
    cold = compiled.solve(prep, op, None, 1e-10, 30)
    z = cold[1].copy()
    z[-1] = 0.79
    for newton_on_nine in (False, True):
        st, zz, *_ = compiled.solve(prep, op, z, 1e-10, 30, newton_on_nine=newton_on_nine)
        assert st == compiled.CONVERGED
        assert zz[-1] == pytest.approx(cold[1][-1], rel=1e-12)     # one root: the rows' round-off
    s = tc.solve(TIRE, 4000.0, 2 * DEG, 10.0, basis="paper", z0=cold[1])
    assert s.theta0 == pytest.approx(cold[1][-1], rel=1e-12)


@pytest.mark.parametrize("backend", ["compiled", "casadi", "reference"])
def test_a_bad_z0_is_an_input_error_on_every_backend(backend):
    """z0 with a NaN, the wrong length or theta0 outside (0, THETA0_MAX] is InputError('z0') on every
    backend (the reference backend takes no z0 at all), never a SolveError or CasADi's RuntimeError."""
    good = tc.solve(TIRE, 4000.0, basis="paper").z
    bad = [np.full(layout.N_Z, np.nan), good[:5]]
    for th in (-0.1, 0.0, 0.79):
        z = good.copy()
        z[-1] = th
        bad.append(z)
    for z in bad:
        with pytest.raises(tc.InputError) as e:
            tc.solve(TIRE, 4000.0, backend=backend, z0=z, **({} if backend == "reference" else {"basis": "paper"}))
        assert e.value.argument == "z0"


def test_threads_are_clamped_in_python_as_in_c():
    """threads beyond THREADS_MAX are THREADS_MAX in Python too: the work it allocates is the cap's
    (it allocated 10.6 GB of virtual memory for 10^6 threads, that C then clamped to 64)."""
    cap = layout.CONSTANTS["THREADS_MAX"]
    seen = []
    real = np.zeros

    def spy(shape, *a, **k):
        seen.append(shape if isinstance(shape, int) else int(np.prod(shape)))
        return real(shape, *a, **k)

    per = int(compiled.clib().tc_belt_work_size(6, 4))
    np.zeros = spy
    try:
        compiled.solve_belt_many(condensed.prepared(TIRE), np.array([[4000.0, 0.0, 0.0]]), (6, 4), 0, 1e-10, 10**6)
    finally:
        np.zeros = real
    assert max(seen) <= cap * per


@pytest.mark.parametrize("load", [1e100, 1e300, 3e4])
def test_absurd_loads_are_out_of_range(load):
    """A load far above the envelope is an InputError naming the load and its range (loads >= 1e100 N
    gave "Newton did not converge"), for the paper scheme and the belt, and solve_many's reason
    says the same."""
    hi = tc.load_range(TIRE, 0.0, 0.0, ends="clamped")[1]
    for kw in ({"basis": "paper"}, {}):
        with pytest.raises(tc.InputError) as e:
            tc.solve(TIRE, load, **kw)
        assert e.value.argument == "load" and "N" in str(e.value), str(e.value)
        b = tc.solve_many(TIRE, [4000.0, load], **kw)
        assert b.converged.tolist() == [True, False]
        assert "envelope" in b.reason[1] or "range" in b.reason[1], b.reason[1]
    assert load > hi


def _cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "tirecasadi.cli", *args], capture_output=True, text=True, **kw)


def test_nothing_is_half_written(tmp_path):
    """CLI outputs are written to a temporary file and renamed: `solve --json ok --csv /unwritable`
    leaves no ok.json (it did, with exit 4), `tire init` into a missing folder leaves nothing, and a
    sweep writes its rows to OUT.partial, renamed to OUT when complete."""
    ok = tmp_path / "ok.json"
    r = _cli("solve", "--load", "4kN", "--basis", "paper", "--json", str(ok), "--csv", "/proc/nope/x.csv")
    assert r.returncode == 4 and not ok.exists(), r.stderr
    assert not [p for p in tmp_path.iterdir()]                     # no temporary file left either
    r = _cli("tire", "init", str(tmp_path / "missing" / "t.toml"))
    assert r.returncode == 4 and not (tmp_path / "missing").exists()
    out = tmp_path / "s.csv"
    r = _cli("sweep", "--load", "3kN:4kN:1kN", "--basis", "paper", "--out", str(out), "--quiet")
    assert r.returncode == 0 and out.exists() and not (tmp_path / "s.csv.partial").exists()
    # a sweep stopped early (Ctrl-C) leaves OUT.partial: test_cli.py::test_ctrl_c_stops_a_long_sweep_promptly


def test_encoding_errors_name_the_file(tmp_path):
    """A tire file that is not text (a binary, Latin-1) is a TireFileError naming the path and the file
    (it was a UnicodeDecodeError without the name); the CLI says it in one line."""
    for name, data in (("bin.toml", bytes(range(256))), ("latin.toml", "[geometry]\na = 0.3 # \xe9\n".encode("latin-1"))):
        p = tmp_path / name
        p.write_bytes(data)
        with pytest.raises(tc.TireFileError) as e:
            tc.load_tire(p)
        assert e.value.argument == "path" and name in str(e.value)
        r = _cli("solve", "--tire", str(p), "--load", "4kN")
        assert r.returncode == 2 and name in r.stderr and "Traceback" not in r.stderr


def test_calibrate_free_is_validated():
    """calibrate's free names are tire parameters, given as a name or a sequence of names (free="K_t"
    is one name; it said "'K' is not a tire parameter"); an unknown one is InputError('free')."""
    for free in ("K_x", ("K_t", "nope"), (), 3):
        with pytest.raises(tc.InputError) as e:
            tc.calibrate(TIRE, vertical_stiffness=1.7e5, free=free)
        assert e.value.argument == "free"
    for free in ("K_t", ("K_t", "K_t")):
        if free == "K_t":
            r = tc.calibrate(TIRE, vertical_stiffness=1.75e5, free=free)
            assert r.success and r.free == ("K_t",)
        else:
            with pytest.raises(tc.InputError):
                tc.calibrate(TIRE, vertical_stiffness=1.75e5, free=free)


def test_min_load_both_shoulders_checks_its_arguments():
    """The both-shoulders helper checks what tc.solve checks (issue 19: every public entry): a camber
    string, a camber beyond 6 deg, a speed beyond V_max and a non-Tire name their argument."""
    for kw, name in (({"camber": "2deg"}, "camber"), ({"camber": 0.2}, "camber"),
                     ({"camber": 0.02, "speed": 1e3}, "speed")):
        with pytest.raises(tc.InputError) as e:
            tc.min_load_both_shoulders(TIRE, **kw)
        assert e.value.argument == name
    with pytest.raises(tc.InputError) as e:
        tc.min_load_both_shoulders("175SR14", 0.02)
    assert e.value.argument == "tire"
    # ybar2 = 0 lies below the trapezoid's envelope (ybar2 = SIDE_RATIO_MIN ybar1), at 1.56 kN at 2 deg
    assert 0 < tc.min_load_both_shoulders(TIRE, 2 * DEG) < tc.min_load(TIRE, 2 * DEG, ends="clamped")
