"""`make bench`: speed and size of the compiled solver, measured in one run on this machine.

Prints a table and writes bench/results.json.  Nothing here is asserted: goals are
reported next to the measurements (issue: compiled cold <= 25 us, warm <= 10 us,
Python batch within 1.5x of the C driver per point, >= 300x the reference backend,
>= 3x in-process CasADi).
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import tirecasadi as tc  # noqa: E402
from tirecasadi import compiled, contact, ring  # noqa: E402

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


def timeit(fn, min_time=0.5, min_reps=3):
    fn()
    reps, t0 = 0, time.perf_counter()
    while True:
        fn()
        reps += 1
        dt = time.perf_counter() - t0
        if dt >= min_time and reps >= min_reps:
            return dt / reps


def c_driver(points):
    exe = Path(tempfile.mkdtemp()) / "bench"
    lib = ROOT / "tirecasadi" / "_lib"
    subprocess.run(["cc", "-O2", f"-I{ROOT / 'generated'}", f"-I{ROOT / 'tirecasadi' / 'csrc'}",
                    str(ROOT / "bench" / "bench.c"), f"-L{lib}", "-ltirecasadi", f"-Wl,-rpath,{lib}",
                    "-lm", "-o", str(exe)], check=True)
    inp = "".join(f"{W} {a} {V}\n" for W, a, V in points)
    out = subprocess.run([str(exe), "20"], input=inp, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def scaling_with_nodes(tire):
    """In-process CasADi time of one Newton step and Jacobian size against the ring's node count."""
    rows = []
    P = np.array(tire.vector() + [4000.0, 1 * DEG, 10 / 3.6])
    for n in (80, 160, 320):
        f = contact.functions(n, "consistent")
        z = tc.solve(tire, 4000.0, 1 * DEG, 10 / 3.6, nodes=n, backend="casadi").z
        t = timeit(lambda: f["step"](z, P), 0.3)
        nnz = f["jacobian"].sparsity_out(0).nnz()
        rows.append({"nodes": n, "unknowns": contact.n_unknowns(n), "step_casadi_us": t * 1e6,
                     "jacobian_nnz": nnz})
    return rows


def main() -> int:
    t_start = time.perf_counter()
    tire = tc.load_tire()
    pts = operating_points(tire)
    res = {"machine": {"cpus": os.cpu_count(), "python": sys.version.split()[0]},
           "nodes": ring.DEFAULT_NODES, "unknowns": contact.n_unknowns(ring.DEFAULT_NODES),
           "operating_points": len(pts)}

    res["c_driver"] = c_driver(pts)

    # Python, one call
    W, a, V = pts[len(pts) // 2]
    res["python_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V)) * 1e6
    Ws, As, Vs = (np.array(c) for c in zip(*pts))
    for th in (1, 2):
        t = timeit(lambda: tc.solve_many(tire, Ws, As, Vs, threads=th, block=6), 1.0)
        res[f"python_solve_many_threads{th}_us_per_point"] = t / len(pts) * 1e6
    res["casadi_solve_us"] = timeit(lambda: tc.solve(tire, W, a, V, backend="casadi"), 1.0) * 1e6
    t0 = time.perf_counter()
    for p in pts[:: max(1, len(pts) // 3)][:3]:
        tc.solve(tire, *p, backend="reference")
    res["reference_solve_us"] = (time.perf_counter() - t0) / 3 * 1e6

    c_cold = res["c_driver"]["cold_us"]
    res["ratios"] = {
        "reference_over_compiled": res["reference_solve_us"] / c_cold,
        "casadi_over_compiled": res["casadi_solve_us"] / c_cold,
        "python_batch_over_c_driver": res["python_solve_many_threads1_us_per_point"] / c_cold,
        "python_batch_over_c_driver_warm": res["python_solve_many_threads1_us_per_point"] / res["c_driver"]["warm_us"],
        "python_batch_2threads_over_c_driver": res["python_solve_many_threads2_us_per_point"] / c_cold,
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
    res["generated_c_bytes"] = sum(p.stat().st_size for p in (ROOT / "generated").glob("*.c"))
    f = contact.casadi_functions(ring.DEFAULT_NODES, "consistent")
    res["residual_operations"] = f["residual"].n_instructions()     # SX elementary operations
    res["jacobian_operations"] = f["jacobian"].n_instructions()
    res["jacobian_nnz"] = f["jacobian"].sparsity_out(0).nnz()
    cd = res["c_driver"]
    res["profile_per_iteration_us"] = {
        "residual": cd["residual_us"], "jacobian": cd["jacobian_us"],
        "factorize_and_solve": cd["step_us"] - cd["jacobian_us"] - cd["residual_us"],
        "step_total": cd["step_us"]}
    res["scaling_with_nodes"] = scaling_with_nodes(tire)
    res["bench_s"] = time.perf_counter() - t_start
    (ROOT / "bench" / "results.json").write_text(json.dumps(res, indent=1) + "\n")

    goal = {"c cold": 25.0, "c warm": 10.0}
    print(f"tirecasadi bench: {len(pts)} operating points, ring {ring.DEFAULT_NODES} intervals, "
          f"{res['unknowns']} unknowns, {os.cpu_count()} cores")
    rows = [
        ("C driver, cold solve", f"{cd['cold_us']:.0f} us", f"goal <= {goal['c cold']:.0f} us",
         f"{cd['cold_iterations_mean']:.1f} iterations"),
        ("C driver, warm solve", f"{cd['warm_us']:.0f} us", f"goal <= {goal['c warm']:.0f} us",
         f"{cd['warm_iterations_mean']:.1f} iterations"),
        ("Python tc.solve, one call", f"{res['python_solve_us']:.0f} us", "", ""),
        ("Python tc.solve_many, 1 thread", f"{res['python_solve_many_threads1_us_per_point']:.0f} us/pt",
         "goal <= 1.5x C", f"{res['ratios']['python_batch_over_c_driver']:.2f}x C cold, "
         f"{res['ratios']['python_batch_over_c_driver_warm']:.2f}x C warm"),
        ("Python tc.solve_many, 2 threads", f"{res['python_solve_many_threads2_us_per_point']:.0f} us/pt", "",
         f"{res['ratios']['python_batch_2threads_over_c_driver']:.2f}x C cold"),
        ("in-process CasADi", f"{res['casadi_solve_us']:.0f} us", "goal >= 3x slower",
         f"{res['ratios']['casadi_over_compiled']:.1f}x compiled"),
        ("reference (NumPy/SciPy)", f"{res['reference_solve_us'] / 1e3:.0f} ms", "goal >= 300x slower",
         f"{res['ratios']['reference_over_compiled']:.0f}x compiled"),
        ("Newton iteration: residual", f"{cd['residual_us']:.0f} us", "", ""),
        ("Newton iteration: Jacobian", f"{cd['jacobian_us']:.0f} us", "", f"nnz {cd['jacobian_nnz']}"),
        ("Newton iteration: sparse QR + solve",
         f"{res['profile_per_iteration_us']['factorize_and_solve']:.0f} us", "", ""),
        ("make regenerate", f"{res['regenerate_s']:.1f} s", "goal < 60 s", ""),
        ("compile (2 cores)", f"{res['compile_s']:.1f} s", "", ""),
        ("import tirecasadi", f"{res['import_tirecasadi_s'] * 1e3:.0f} ms", "", ""),
        ("library size", f"{res['library_bytes'] / 1e6:.1f} MB", "", f"generated C {res['generated_c_bytes'] / 1e6:.1f} MB"),
        ("operations per Newton iteration", f"{res['residual_operations'] + res['jacobian_operations']}", "",
         f"residual {res['residual_operations']} + Jacobian {res['jacobian_operations']} (SX), + sparse QR"),
    ]
    for r in rows:
        print(f"  {r[0]:<38} {r[1]:>12}  {r[2]:<20} {r[3]}")
    print("  scaling with the ring's node count (in-process CasADi step):")
    for r in res["scaling_with_nodes"]:
        print(f"    n = {r['nodes']:4d}: {r['unknowns']:5d} unknowns, step {r['step_casadi_us']:8.0f} us, "
              f"Jacobian nnz {r['jacobian_nnz']}")
    print(f"  (bench took {res['bench_s']:.0f} s; results in bench/results.json)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
