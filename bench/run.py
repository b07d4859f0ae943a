"""`make bench`: speed and size of the compiled solver, measured in one run on this machine.

Prints a table and writes bench/results.json.  Nothing here is asserted: goals are
reported next to the measurements (C cold <= 25 us, warm <= 10 us; tc.solve <= 100 us;
solve_many within 1.5x of the C driver per point and >= 3e6 points per minute on 2 cores;
>= 300x the reference backend; a tire's table <= 2 s; generated C <= 1 MB, compiled <= 15 s;
make regenerate <= 60 s).
"""
from __future__ import annotations

import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import tirecasadi as tc  # noqa: E402
from tirecasadi import compiled, condensed, layout  # noqa: E402

DEG = math.pi / 180


def operating_points(tire):
    """A fixed set spread over 1-6 kN, camber 0-2 deg, speed 0-60 km/h (valid points only),
    ordered along load sweeps so that the warm start follows the sweep."""
    pts = []
    for al in (0.0, 1.0, 2.0):
        wmin = tc.min_load_both_shoulders(tire, al * DEG)
        for V in (0.0, 30.0, 60.0):
            for W in (1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0):
                if W > 1.05 * wmin:
                    pts.append((W, al * DEG, V / 3.6))
    return pts


def timeit(fn, min_time=0.5, min_reps=5):
    """Seconds per call: the median over batches of calls, each batch at least 2 ms (so that the
    timer's and the loop's own cost, ~0.1 us a call, is amortised), at least min_reps batches and
    min_time in all (a median: a shared machine's pauses do not move it)."""
    fn()
    n = 1
    while True:                       # calls per batch
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        if time.perf_counter() - t0 >= 2e-3 or n >= 1 << 20:
            break
        n *= 2
    times, total = [], 0.0
    while total < min_time or len(times) < min_reps:
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        dt = time.perf_counter() - t0
        times.append(dt / n)
        total += dt
    return statistics.median(times)


def _run_c(source, points, args):
    """Compile bench/<source> against the library, feed it the points, parse its JSON."""
    lib = ROOT / "tirecasadi" / "_lib"
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "bench"
        subprocess.run(["cc", "-O2", f"-I{ROOT / 'generated'}", f"-I{ROOT / 'tirecasadi' / 'csrc'}",
                        str(ROOT / "bench" / source), f"-L{lib}", "-ltirecasadi", f"-Wl,-rpath,{lib}",
                        "-lm", "-o", str(exe)], check=True)
        inp = "".join(f"{W} {a} {V}\n" for W, a, V in points)
        out = subprocess.run([str(exe), *args], input=inp, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def c_driver(points):
    return _run_c("bench.c", points, ["50"])


BELT_BASES = [(6, 1), (8, 3), (10, 4), (11, 6), (12, 5), (14, 6), (16, 8)]


def c_belt(points, bases=BELT_BASES, reps=3):
    """bench/bench_belt.c: the converged belt's cold C solve per basis, bilateral and tensionless."""
    return _run_c("bench_belt.c", points, [str(reps)] + [str(v) for bs in bases for v in bs])


def fmu_dostep_us(steps: int = 300, basis=None) -> float:
    """The FMU's fmi2DoStep [us] (docs/fmu.md): built once (basis as build_fmu's: None the default
    FMU, "paper" the paper's scheme), driven by fmpy's FMU2Slave with a load ramp 2 -> 6 kN and a
    camber sweep -2 -> 2 deg over the steps."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from tirecasadi.fmu import build_fmu
    with tempfile.TemporaryDirectory() as tmp:
        path = build_fmu(Path(tmp) / "t.fmu", basis=basis)
        md = read_model_description(str(path))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        d = extract(str(path), unzipdir=str(Path(tmp) / "x"))
        f = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="bench")
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        refs = [vr["Fz"], vr["gamma"], vr["V"]]
        f.setReal(refs, [2000.0, math.radians(-2), 10.0])
        f.exitInitializationMode()
        h, t0 = 1e-3, time.perf_counter()
        for k in range(steps):
            u = k / steps
            f.setReal(refs, [2000.0 + 4000.0 * u, math.radians(-2 + 4 * u), 10.0])
            f.doStep(k * h, h)
        dt = (time.perf_counter() - t0) / steps
        f.terminate()
        f.freeInstance()
    return dt * 1e6


def main() -> int:
    t_start = time.perf_counter()
    tire = tc.load_tire()
    pts = operating_points(tire)
    res = {"machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0]},
           "unknowns": layout.N_Z, "operating_points": len(pts),
           "table": {"theta": layout.SIZES["TABLE_THETA"], "speed": layout.SIZES["TABLE_SPEED"],
                     "ring_levels": [layout.TABLE_NODES * 2**k for k in range(layout.TABLE_LEVELS)]}}
    res["c_driver"] = c_driver(pts)
    # a fine load sweep (50 N steps) at each camber and speed: the warm start's use case
    fine = [(W, al * DEG, V / 3.6) for al in (0.0, 1.0, 2.0) for V in (0.0, 60.0)
            for W in np.arange(2000.0, 6001.0, 50.0)]
    res["c_driver_fine_sweep"] = c_driver(fine)

    # Python, one call
    W, a, V = pts[len(pts) // 2]
    res["python_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V, basis="paper")) * 1e6
    # the edge's cost (issue 19, item 6: at most 10 us): tc.solve over the one C call it makes at
    # this point (tc_solve_point: the solve, the clipped load fraction and the moments)
    at = c_driver([(W, a, V)])
    res["c_point_us"] = at["point_us"]
    res["c_solve_at_point_us"] = at["cold_us"]        # the bare C solve (tc_solve, cold) at this point
    res["python_solve_overhead_us"] = res["python_solve_us"] - res["c_point_us"]
    res["python_solve_over_c_solve_us"] = res["python_solve_us"] - res["c_solve_at_point_us"]
    res["python_solve_converged_us"] = timeit(lambda: tc.solve(tire, W, a, V)) * 1e6   # the default
    # issue 21: the sensitivities of a paper-scheme point (every output, every parameter), against
    # the solve (goal: at most 5x); the ring's tire derivatives alone (the full ring in process)
    from tirecasadi import sensitivity
    res["sensitivities_us"] = timeit(lambda: tc.sensitivities(tire, W, a, V, basis="paper"), 2.0, 3) * 1e6
    s0 = tc.solve(tire, W, a, V, basis="paper")
    res["sensitivities_ring_us"] = timeit(lambda: sensitivity._ring_derivatives(s0, 1), 1.0, 3) * 1e6
    res["sensitivities_peak_us"] = timeit(lambda: sensitivity._peak_points(s0), 1.0, 3) * 1e6
    # the default solve's (the weak-form belt, junction ends): every parameter; the contact belt's
    # and the operating point's only (no ring derivative); the ring's tire derivatives with the
    # junction's tangents alone; the tangent pass (the belt's C over dual numbers, 40 directions)
    from tirecasadi import belt_sensitivity
    sb = tc.solve(tire, W, a, V)
    dP = sensitivity._parameter_jacobian(sb)[: layout.N_TIRE][sensitivity._RING_MASK]   # (the ring's rows)
    contact = [k for j, k in enumerate(sensitivity.PARAMETER_NAMES) if not np.any(dP[:, j] != 0)]
    res["belt_sensitivities_us"] = timeit(lambda: tc.sensitivities(tire, W, a, V), 2.0, 3) * 1e6
    res["belt_sensitivities_contact_us"] = timeit(lambda: tc.sensitivities(tire, W, a, V, wrt=contact), 2.0, 3) * 1e6
    res["belt_sensitivities_contact_parameters"] = len(contact)
    res["belt_solve_at_sensitivities_us"] = timeit(lambda: tc.solve(tire, W, a, V), 1.0, 3) * 1e6
    res["belt_sensitivities_ring_us"] = timeit(lambda: belt_sensitivity.ring_tire_derivatives(
        "consistent", "continuity", sb.theta0, V, np.array(tire.vector())), 1.0, 3) * 1e6
    dPc = sensitivity._parameter_jacobian(sb)[:, [sensitivity.PARAMETER_NAMES.index(k) for k in contact]]
    args = (sb.belt.prep, sb.belt.op, sb.basis, sb.belt.code, sb.belt.u, dPc[: layout.N_TIRE].T,
            dPc[layout.N_TIRE: layout.N_TIRE + 3].T)
    res["c_sensitivities_contact_us"] = timeit(lambda: compiled.sensitivities_c(*args), 1.0, 3) * 1e6
    bp = belt_sensitivity.BeltPoint(sb)
    res["belt_tangent_40_us"] = timeit(lambda: bp.tangent(np.zeros((belt_sensitivity.N_SEED, 40))), 1.0, 3) * 1e6
    # per point, the same points and start policy as the C driver's warm sweep (486 points of
    # 50 N load sweeps, warm along each sweep of 81 points): amortizes the per-call overhead
    Ws, As, Vs = (np.array(c) for c in zip(*fine))
    for th in (1, 2):
        t = timeit(lambda: tc.solve_many(tire, Ws, As, Vs, threads=th, block=81, basis="paper"), 1.0)
        res[f"python_solve_many_threads{th}_us_per_point"] = t / len(fine) * 1e6
    # throughput: a large sweep on both cores (load sweeps of 50 points per camber and speed)
    Wg, Ag, Vg = np.meshgrid(np.linspace(2000.0, 6000.0, 50), np.radians(np.linspace(-3, 3, 40)),
                             np.linspace(0, 45.0, 50), indexing="ij")
    Wg, Ag, Vg = (np.moveaxis(x, 0, -1).ravel() for x in (Wg, Ag, Vg))
    t0 = time.perf_counter()
    big = tc.solve_many(tire, Wg, Ag, Vg, threads=2, block=50, basis="paper")
    dt = time.perf_counter() - t0
    res["solve_many_points_per_minute"] = Wg.size / dt * 60
    res["solve_many_sweep"] = {"points": int(Wg.size), "s": dt, "converged": int(big.converged.sum()),
                               "bytes_per_point": int(big.z.itemsize * big.z.shape[-1])}
    res["casadi_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V, backend="casadi"), 1.0) * 1e6
    res["full_ring_solve_ms"] = timeit(lambda: tc.solve(tire, W, a, V, ring="full"), 1.0) * 1e3
    t0 = time.perf_counter()
    for p in pts[:: max(1, len(pts) // 3)][:3]:
        tc.solve(tire, *p, backend="reference")
    res["reference_solve_us"] = (time.perf_counter() - t0) / 3 * 1e6
    # another tire's table, built in C (no cache)
    other = tire.replace(K_t=tire.K_t * 1.01)
    vec = other.vector()
    t0 = time.perf_counter()
    st, _ = compiled.prepare(0, vec, condensed.domain(vec, "consistent"), 2)
    res["table_build_s"] = time.perf_counter() - t0

    res["fmu_dostep_us"] = fmu_dostep_us()
    res["fmu_paper_dostep_us"] = fmu_dostep_us(basis="paper")
    # the paper-scheme FMU's step in C along the same ramp (its outputs() beyond the warm solve:
    # the moments, tc_pressure_extrema and, where q < 0, the clipped fraction)
    ramp = [(2000.0 + 4000.0 * k / 300, math.radians(-2 + 4 * k / 300), 10.0) for k in range(300)]
    res["c_fmu_ramp"] = c_driver(ramp)

    # the converged contact belt (docs/model.md, "The contact belt's weak form")
    res["c_belt"] = c_belt(pts)
    res["belt_default_basis"] = list(tc.belt.DEFAULT_BASIS)
    Wb, Ab, Vb = (np.array(c)[:4000] for c in (Wg, Ag, Vg))
    t0 = time.perf_counter()
    bb = tc.solve_many(tire, Wb, Ab, Vb, threads=2, basis=tc.belt.DEFAULT_BASIS, foundation="tensionless",
                       ends="clamped")
    dt = time.perf_counter() - t0
    res["belt_solve_many_points_per_minute"] = Wb.size / dt * 60
    res["belt_solve_many_converged"] = int(bb.converged.sum())
    res["belt_python_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V, basis=tc.belt.DEFAULT_BASIS,
                                                          foundation="tensionless", ends="clamped")) * 1e6
    # the junction ends (docs/model.md, "The contact belt's ends"): a quasi-Newton with the belt inside
    Wj, Aj, Vj = (np.array(c)[:400] for c in (Wg, Ag, Vg))
    t0 = time.perf_counter()
    bj = tc.solve_many(tire, Wj, Aj, Vj, threads=2, ends="junction")
    dt = time.perf_counter() - t0
    res["junction_solve_many_points_per_minute"] = Wj.size / dt * 60
    res["junction_solve_many_converged"] = int(bj.converged.sum())
    res["junction_python_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V, ends="junction")) * 1e6

    c_cold = res["c_driver"]["cold_us"]
    res["ratios"] = {
        "reference_over_compiled": res["reference_solve_us"] / c_cold,
        "casadi_over_compiled": res["casadi_solve_us"] / c_cold,
        "python_batch_over_c_driver": res["python_solve_many_threads1_us_per_point"]
        / res["c_driver_fine_sweep"]["warm_us"],
    }

    # build-side numbers
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "derive.generate", tmp], cwd=ROOT, check=True)
        res["regenerate_s"] = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        compiled.build(Path(tmp) / "libtirecasadi.so")
        res["compile_s"] = time.perf_counter() - t0
    out = subprocess.run([sys.executable, "-X", "importtime", "-c", "import tirecasadi"], capture_output=True,
                         text=True, check=True).stderr.strip().splitlines()[-1]
    res["import_tirecasadi_s"] = int(out.split("|")[1]) * 1e-6
    res["library_bytes"] = compiled.library_path().stat().st_size
    # the budget is the generated code's (tests/codegen/test_generated.py); the default tire's table
    # header is data, counted apart
    data = ROOT / "generated" / "tirecasadi_default_tire.h"
    res["generated_c_bytes"] = sum(p.stat().st_size for p in (ROOT / "generated").glob("*.[ch]") if p != data)
    res["generated_data_bytes"] = data.stat().st_size
    res["bench_s"] = time.perf_counter() - t_start
    (ROOT / "bench" / "results.json").write_text(json.dumps(res, indent=1) + "\n")

    cd = res["c_driver"]
    print(f"tirecasadi bench: {len(pts)} operating points, {layout.N_Z} unknowns, ring table "
          f"{layout.SIZES['TABLE_THETA']} x {layout.SIZES['TABLE_SPEED']}, {os.cpu_count()} cores")
    rows = [
        ("C driver, cold solve", f"{cd['cold_us']:.1f} us", "goal <= 25 us",
         f"{cd['cold_iterations_mean']:.1f} iterations; {cd['cold_nocache_us']:.1f} us with no cached slice"),
        ("C driver, warm solve (1 kN steps)", f"{cd['warm_us']:.1f} us", "goal <= 10 us",
         f"{cd['warm_iterations_mean']:.1f} iterations"),
        ("C driver, warm solve (50 N steps)", f"{res['c_driver_fine_sweep']['warm_us']:.1f} us", "goal <= 10 us",
         f"{res['c_driver_fine_sweep']['warm_iterations_mean']:.1f} iterations; cold "
         f"{res['c_driver_fine_sweep']['cold_us']:.1f} us"),
        ("Python tc.solve, one call", f"{res['python_solve_us']:.0f} us", "goal <= 100 us", ""),
        ("Python tc.solve_many, 1 thread", f"{res['python_solve_many_threads1_us_per_point']:.1f} us/pt",
         "goal <= 1.5x C", f"{res['ratios']['python_batch_over_c_driver']:.2f}x the C driver's warm sweep"),
        ("Python tc.solve_many, 2 threads", f"{res['python_solve_many_threads2_us_per_point']:.1f} us/pt", "", ""),
        ("solve_many throughput (2 cores)", f"{res['solve_many_points_per_minute'] / 1e6:.1f} M/min",
         "goal >= 3 M/min", f"{res['solve_many_sweep']['points']} points, "
         f"{res['solve_many_sweep']['bytes_per_point']} B of unknowns each"),
        ("in-process CasADi", f"{res['casadi_solve_us'] / 1e3:.1f} ms", "",
         f"{res['ratios']['casadi_over_compiled']:.0f}x compiled"),
        ("ring='full' (320 intervals)", f"{res['full_ring_solve_ms']:.1f} ms", "", ""),
        ("reference (NumPy/SciPy)", f"{res['reference_solve_us'] / 1e3:.0f} ms", "goal >= 300x slower",
         f"{res['ratios']['reference_over_compiled']:.0f}x compiled"),
        ("load row (57) + d/dtheta0", f"{cd['load_row_us']:.2f} us", "", "one scalar Newton step in theta0"),
        ("nine rows + Jacobian in the other eight", f"{cd['rows_and_jacobian_us']:.2f} us", "",
         f"rows alone {cd['rows_us']:.2f} us"),
        ("table at one speed (once per speed)", f"{cd['table_slice_us']:.2f} us", "", ""),
        ("ring table of another tire", f"{res['table_build_s']:.2f} s", "goal <= 2 s", "2 threads"),
        ("make regenerate", f"{res['regenerate_s']:.1f} s", "goal <= 60 s", ""),
        ("compile (2 cores)", f"{res['compile_s']:.1f} s", "goal <= 15 s", ""),
        ("generated C", f"{res['generated_c_bytes'] / 1e6:.2f} MB", "goal <= 1 MB",
         f"library {res['library_bytes'] / 1e6:.2f} MB"),
        ("import tirecasadi", f"{res['import_tirecasadi_s'] * 1e3:.0f} ms", "", ""),
        ("FMU doStep (fmpy FMU2Slave)", f"{res['fmu_dostep_us'] / 1e3:.1f} ms", "",
         "the default FMU (junction ends): setReal + doStep, load ramp"),
    ]
    default = list(tc.belt.DEFAULT_BASIS)
    for e in res["c_belt"]["bases"]:
        goal = "goal <= 30 us" if e["basis"] == default else ""
        rows.append((f"belt {tuple(e['basis'])}, C cold, tensionless", f"{e['tensionless_us']:.0f} us", goal,
                     f"bilateral {e['bilateral_us']:.0f} us; {e['sweeps_mean']:.2f} active-set sweeps; "
                     f"one LU of its matrix {e['lu_standing_us']:.0f} us standing, {e['lu_rolling_us']:.0f} us rolling"))
    rows.append(("belt solve_many (2 cores, clamped ends)", f"{res['belt_solve_many_points_per_minute'] / 1e3:.0f} k/min",
                 "goal >= 2 M/min", f"{res['belt_solve_many_converged']} of 4000 points converged"))
    rows.append(("belt Python tc.solve, clamped ends", f"{res['belt_python_solve_us'] / 1e3:.2f} ms", "", ""))
    rows.append(("junction ends (default) solve_many", f"{res['junction_solve_many_points_per_minute'] / 1e3:.1f} k/min",
                 "", f"{res['junction_solve_many_converged']} of 400 points converged"))
    rows.append(("junction ends (default) tc.solve", f"{res['junction_python_solve_us'] / 1e3:.1f} ms", "", ""))
    ratio = res["belt_sensitivities_us"] / res["belt_solve_at_sensitivities_us"]
    rows.append(("sensitivities, default solve, all", f"{res['belt_sensitivities_us'] / 1e3:.0f} ms", "goal <= 5x solve",
                 f"{ratio:.1f}x its solve ({res['belt_solve_at_sensitivities_us'] / 1e3:.0f} ms); the ring's tire "
                 f"derivatives {res['belt_sensitivities_ring_us'] / 1e3:.0f} ms, a 40-direction tangent "
                 f"{res['belt_tangent_40_us'] / 1e3:.0f} ms"))
    rows.append((f"sensitivities, default, {res['belt_sensitivities_contact_parameters']} non-ring columns",
                 f"{res['belt_sensitivities_contact_us'] / 1e3:.0f} ms", "goal <= 5x solve",
                 f"{res['belt_sensitivities_contact_us'] / res['belt_solve_at_sensitivities_us']:.1f}x its solve"))
    rows.append((f"C tc_sensitivities, {res['belt_sensitivities_contact_parameters']} non-ring columns",
                 f"{res['c_sensitivities_contact_us'] / 1e3:.0f} ms", "goal <= 5x solve",
                 f"{res['c_sensitivities_contact_us'] / res['belt_solve_at_sensitivities_us']:.1f}x its solve"))
    rows.append(("sensitivities, paper scheme, all", f"{res['sensitivities_us'] / 1e3:.0f} ms", "goal <= 5x solve",
                 f"the ring's tire derivatives {res['sensitivities_ring_us'] / 1e3:.0f} ms"))
    for r in rows:
        print(f"  {r[0]:<38} {r[1]:>12}  {r[2]:<20} {r[3]}")
    print(f"  (bench took {res['bench_s']:.0f} s; results in bench/results.json)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
