"""Batched solves, thread safety, and the C embedding example."""
import math
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import tirecasadi as tc
from tirecasadi import compiled

ROOT = Path(__file__).resolve().parent.parent
TIRE = tc.load_tire()
DEG = math.radians(1.0)


def grid():
    W, al, V = np.meshgrid(np.array([2000.0, 3000.0, 4000.0, 5000.0]), np.array([0.0, 1.0, 2.0]) * DEG,
                           np.array([0.0, 60 / 3.6]), indexing="ij")
    return W, al, V


def test_solve_many_shape_and_values():
    W, al, V = grid()
    b = tc.solve_many(TIRE, W, al, V, block=4, basis="paper")
    assert b.theta0.shape == W.shape and b.coefficients.shape == W.shape + (6,)
    assert np.all(b.converged)
    for idx in [(0, 0, 0), (2, 2, 1), (3, 1, 0)]:
        s = tc.solve(TIRE, W[idx], al[idx], V[idx], basis="paper")
        # warm-started points stop at a different last iterate of the same root: rows <= 1e-10
        # scaled, so the outputs agree to ~1e-10 times the 9 x 9 Jacobian's conditioning
        assert b.theta0[idx] == pytest.approx(s.theta0, rel=1e-9)
        assert b.deflection[idx] == pytest.approx(s.deflection, rel=1e-9)
        assert b.camber_thrust[idx] == pytest.approx(s.camber_thrust, rel=1e-9, abs=1e-12)
    first = tc.solve_many(TIRE, W.ravel()[:1], al.ravel()[:1], V.ravel()[:1], basis="paper")
    s = tc.solve(TIRE, W.ravel()[0], al.ravel()[0], V.ravel()[0], basis="paper")
    assert first.theta0[0] == s.theta0 and first.iterations[0] == s.iterations   # cold start = tc.solve


def test_solve_many_threads_bit_identical():
    W, al, V = grid()
    one = tc.solve_many(TIRE, W, al, V, threads=1, block=3)
    two = tc.solve_many(TIRE, W, al, V, threads=2, block=3)
    assert np.array_equal(one.z, two.z) and np.array_equal(one.residual_norm, two.residual_norm)
    assert np.array_equal(one.iterations, two.iterations)


def test_solve_many_marks_failures():
    w = tc.min_load(TIRE, 2 * DEG, 0.0)            # the default's (junction) envelope
    b = tc.solve_many(TIRE, [0.9 * w, 4000.0], 2 * DEG, 0.0)
    assert list(b.converged) == [False, True]
    assert "too small for the camber" in b.reason[0] and np.isnan(b.theta0[0]) and np.isfinite(b.theta0[1])
    with pytest.raises(tc.InputError, match="^load"):
        tc.solve_many(TIRE, [4000.0, -1.0])
    with pytest.raises(tc.InputError, match="^camber"):
        tc.solve_many(TIRE, 4000.0, [0.0, 1.0])


def test_concurrent_python_threads_equal_serial():
    """The compiled solver keeps all state in caller-owned work arrays: solves in
    parallel threads (ctypes releases the GIL) give the serial results bit for bit."""
    pts = [(W, a * DEG, v / 3.6) for W in (2500.0, 4000.0, 5500.0) for a in (0.0, 2.0) for v in (0.0, 60.0)]
    serial = [tc.solve(TIRE, *p).z for p in pts]
    with ThreadPoolExecutor(max_workers=4) as ex:
        par = list(ex.map(lambda p: tc.solve(TIRE, *p).z, pts))
    assert all(np.array_equal(a, b) for a, b in zip(serial, par))


def _embed(tmp_path, *args):
    exe = tmp_path / "embed_example"
    lib = ROOT / "tirecasadi" / "_lib"
    if not exe.exists():
        subprocess.run(["cc", "-O2", "-Wall", "-Werror", f"-I{ROOT / 'generated'}", f"-I{ROOT / 'tirecasadi' / 'csrc'}",
                        str(ROOT / "examples" / "embed_c" / "main.c"), f"-L{lib}", "-ltirecasadi",
                        f"-Wl,-rpath,{lib}", "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe), *args], capture_output=True, text=True, check=True).stdout
    vals, pres = {}, []
    for ln in out.splitlines():
        parts = ln.split()
        if parts[0] in ("pressure", "belt_pressure"):
            pres.append([parts[0]] + [float(v) for v in parts[1:]])
        else:
            vals[parts[0]] = float(parts[1])
    return vals, pres


def _compare(vals, pres, s):
    """The C program and tc.solve run the same C on the same table: equal to 1e-12."""
    assert vals["status"] == 0
    for key, ref in (("theta0", s.theta0), ("omega1", s.omega1), ("omega2", s.omega2),
                     ("deflection", s.deflection), ("camber_thrust", s.camber_thrust),
                     ("ybar1", s.patch.ybar1), ("ybar2", s.patch.ybar2), ("zeta", s.ring_end.zeta),
                     ("shear", s.ring_end.shear), ("torque", s.ring_end.torque)):
        assert vals[key] == pytest.approx(ref, rel=1e-12), key
    for k in range(6):
        assert vals[f"a{k}"] == pytest.approx(s.coefficients[k], rel=1e-12)
    for kind, x, y, q in pres:
        if kind == "pressure":
            assert q == pytest.approx(float(s.pressure(x, y, clip=False)), rel=1e-12, abs=1e-9)


def test_embed_example_matches_python(tmp_path):
    """The default tire from its generated table, in C alone: the paper's scheme, and the
    converged belt that tc.solve gives by default (the same C: equal to round-off, 1e-12)."""
    vals, pres = _embed(tmp_path, "4000", "2", "60")
    _compare(vals, pres, tc.solve(TIRE, 4000.0, 2 * DEG, 60 / 3.6, basis="paper"))
    s = tc.solve(TIRE, 4000.0, 2 * DEG, 60 / 3.6)
    assert vals["belt_status"] == 0 and s.basis == tc.belt.DEFAULT_BASIS and s.foundation == "tensionless"
    for key, ref in (("belt_theta0", s.theta0), ("belt_omega1", s.omega1), ("belt_omega2", s.omega2)):
        assert vals[key] == pytest.approx(ref, rel=1e-12), key
    belt = [(x, y, q) for kind, x, y, q in pres if kind == "belt_pressure"]
    assert len(belt) == 12
    for x, y, q in belt:
        assert q == pytest.approx(float(s.pressure(x, y)), rel=1e-12, abs=1e-9)


def test_embed_example_prepares_a_tire_in_c(tmp_path, monkeypatch):
    """A tire prepared from its parameters in C (tc_prepare builds its ring table): the same
    answer as Python, which builds (and caches) the same table by the same C."""
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path / "cache"))
    vals, pres = _embed(tmp_path, "--prepare", "4000", "2", "60")
    assert vals["prepare"] == 0
    _compare(vals, pres, tc.solve(TIRE.replace(K_r0=TIRE.K_r0 * 0.9), 4000.0, 2 * DEG, 60 / 3.6, basis="paper"))


def test_driver_sizes_work_for_every_function_it_calls():
    """tc_work_size is the max over the generated registry (generated/tirecasadi_registry.h, one
    entry per generated Function): every generated Function the hand-written C calls (directly or
    through a family such as TCG_CONTACT_FULL) must be in it, or a call could write past the
    caller's work array; and the size tc_work_size returns covers each Function's own query."""
    import re
    reg = (ROOT / "generated" / "tirecasadi_registry.h").read_text()
    registered = set(re.findall(r'\{"(tcg_\w+)", ', reg))
    src = "".join(p.read_text() for p in (ROOT / "tirecasadi" / "csrc").glob("*.c"))
    called = {c for c in re.findall(r"\b(tcg_\w+)\b", src) if not c.endswith("_work") and c != "tcg_entry"}
    assert called and called <= registered, called - registered
    assert compiled.work_size() > 0        # -1 if an entry's query disagreed with the registry


def test_threads_beyond_the_cap_are_the_cap():
    """threads above THREADS_MAX (64) are that many (issue 19: Python allocated work for 10^6
    threads, 10.6 GB of virtual memory, the C clamped; the belt's batch refused them): the same
    results as 2 threads, bit for bit, for the paper's scheme and the belt."""
    big = 10**6
    for kw in ({"basis": "paper"}, {"ends": "clamped"}):
        a = tc.solve_many(TIRE, [3000.0, 4000.0], 1 * DEG, 10.0, threads=2, **kw)
        b = tc.solve_many(TIRE, [3000.0, 4000.0], 1 * DEG, 10.0, threads=big, **kw)
        assert np.array_equal(a.z, b.z) and np.array_equal(a.theta0, b.theta0)
