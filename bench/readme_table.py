"""Write the performance table of bench/README.md from bench/results.json (after make bench)."""
import json
from pathlib import Path
ROOT = Path(__file__).resolve().parent.parent
r=json.load(open(ROOT / 'bench' / 'results.json'))
cd=r['c_driver']; fs=r['c_driver_fine_sweep']
m = lambda ok: "met" if ok else "not met"
rows = f'''| C driver, cold solve (default guess) | {cd['cold_us']:.1f} µs | ≤ 25 µs | {m(cd['cold_us'] <= 25)} ({cd['cold_nocache_us']:.1f} µs without the cached table slice) |
| C driver, warm solve, previous point 1 kN away | {cd['warm_us']:.1f} µs | ≤ 10 µs | {m(cd['warm_us'] <= 10)} |
| C driver, warm solve, previous point 50 N away | {fs['warm_us']:.1f} µs | ≤ 10 µs | {m(fs['warm_us'] <= 10)} |
| Python `tc.solve`, one call | {r['python_solve_us']:.0f} µs | ≤ 100 µs | {m(r['python_solve_us'] <= 100)} |
| `tc.solve` over its one C call (`tc_solve_point` {r['c_point_us']:.1f} µs: the solve, clipped fraction, moments) | {r['python_solve_overhead_us']:.1f} µs | | (the argument checks, the ctypes call, the Solution) |
| `tc.solve` over the bare C solve (`tc_solve` cold at that point, {r.get('c_solve_at_point_us', float('nan')):.1f} µs) | {r.get('python_solve_over_c_solve_us', float('nan')):.1f} µs | ≤ 10 µs | {m(r.get('python_solve_over_c_solve_us', 99) <= 10)} (in C the moments and the lower bound of q, ~0.5 µs, the 24 × 24 rule only where q may be < 0; then Python) |
| Python `tc.solve_many`, per point, 1 thread (the 50 N sweeps) | {r['python_solve_many_threads1_us_per_point']:.1f} µs | ≤ 1.5× C driver (same sweeps) | {'met' if r['ratios']['python_batch_over_c_driver'] <= 1.5 else 'not met'} ({r['ratios']['python_batch_over_c_driver']:.2f}×) |
| `tc.solve_many` throughput, 2 cores | {r['solve_many_points_per_minute']/1e6:.1f} M points/min | ≥ 3 M/min | {m(r['solve_many_points_per_minute'] >= 3e6)} ({r['solve_many_sweep']['points']} points; {r['solve_many_sweep']['bytes_per_point']} B of unknowns per point) |
| reference backend (NumPy/SciPy) | {r['reference_solve_us']/1e3:.0f} ms | ≥ 300× compiled | {m(r['ratios']['reference_over_compiled'] >= 300)} ({r['ratios']['reference_over_compiled']:.0f}×) |
| in-process CasADi (`backend="casadi"`) | {r['casadi_solve_us']/1e3:.1f} ms | | |
| `ring="full"`, 320 intervals | {r['full_ring_solve_ms']:.1f} ms | | |
| ring table of another tire (2 threads) | {r['table_build_s']:.2f} s | ≤ 2 s | {m(r['table_build_s'] <= 2)} |
| generated code (+ the default table's data) / library | {r['generated_c_bytes']/1e6:.2f} MB (+ {r.get('generated_data_bytes', 0)/1e6:.2f} MB) / {r['library_bytes']/1e6:.2f} MB | ≤ 1 MB | {m(r['generated_c_bytes'] <= 1e6)} (was 18 MB / 11 MB) |
| compile of the generated C (2 cores) | {r['compile_s']:.1f} s | ≤ 15 s | {m(r['compile_s'] <= 15)} (was 84 s) |
| `make regenerate` | {r['regenerate_s']:.0f} s | ≤ 60 s | {m(r['regenerate_s'] <= 60)} |
| `import tirecasadi` | {r['import_tirecasadi_s']*1e3:.0f} ms | | |
| FMU `doStep` (fmpy, setReal + doStep; the default FMU, junction ends) | {r.get('fmu_dostep_us', float('nan'))/1e3:.1f} ms | | |
| FMU `doStep` (fmpy, setReal + doStep; the paper-scheme FMU) | {r.get('fmu_paper_dostep_us', float('nan')):.0f} µs | | (fmpy's Python calls included) |
| paper-scheme FMU step in C over its warm solve (the ramp 2→6 kN, −2→2°: {r['c_fmu_ramp']['fmu_step_us']:.1f} µs against {r['c_fmu_ramp']['warm_us']:.1f} µs) | {r['c_fmu_ramp']['fmu_step_us'] - r['c_fmu_ramp']['warm_us']:.1f} µs | ≤ 10 µs | {m(r['c_fmu_ramp']['fmu_step_us'] - r['c_fmu_ramp']['warm_us'] <= 10)} (moments, `tc_pressure_extrema` {r['c_fmu_ramp']['extrema_us']:.1f} µs, {r['c_fmu_ramp']['lifted_points']} of {r['c_fmu_ramp']['points']} points lifted) |
'''
# the converged contact belt (issue 17): cold C solves per basis, the batch, the Python call
_default = r["belt_default_basis"] if "belt_default_basis" in r else [11, 6]
for e in r.get("c_belt", {}).get("bases", []):
    goal = "≤ 30 µs" if e["basis"] == _default else ""
    verdict = m(e["tensionless_us"] <= 30) if goal else ""
    rows += (f"| belt {tuple(e['basis'])}, C cold, tensionless (bilateral) | {e['tensionless_us']:.0f} µs "
             f"({e['bilateral_us']:.0f} µs) | {goal} | {verdict} {e['sweeps_mean']:.2f} active-set sweeps"
             + (f"; one LU of its matrix alone: {e['lu_standing_us']:.0f} µs standing, {e['lu_rolling_us']:.0f} µs rolling"
                if "lu_standing_us" in e else "") + " |\n")
if "belt_solve_many_points_per_minute" in r:
    rows += (f"| belt `tc.solve_many`, default basis, clamped ends, 2 cores | {r['belt_solve_many_points_per_minute']/1e3:.0f} k points/min | "
             f"≥ 2 M/min | {m(r['belt_solve_many_points_per_minute'] >= 2e6)} |\n")
    rows += f"| belt Python `tc.solve`, default basis, clamped ends | {r['belt_python_solve_us']/1e3:.2f} ms | | |\n"
if "belt_sensitivities_us" in r:
    solve = r["belt_solve_at_sensitivities_us"]
    rows += (f"| `tc.sensitivities`, default solve (junction ends), every output and parameter | "
             f"{r['belt_sensitivities_us']/1e3:.0f} ms | ≤ 5× a solve | {m(r['belt_sensitivities_us'] <= 5 * solve)} "
             f"({r['belt_sensitivities_us'] / solve:.1f}× its {solve/1e3:.0f} ms solve: the ring's tire derivatives with the "
             f"junction's tangents in process {r['belt_sensitivities_ring_us']/1e3:.0f} ms; a 40-direction tangent of the belt "
             f"{r['belt_tangent_40_us']/1e3:.0f} ms) |\n")
    n = r["belt_sensitivities_contact_parameters"]
    rows += (f"| `tc.sensitivities`, default solve, the {n} columns the ring does not read | "
             f"{r['belt_sensitivities_contact_us']/1e3:.0f} ms | ≤ 5× a solve | "
             f"{m(r['belt_sensitivities_contact_us'] <= 5 * solve)} ({r['belt_sensitivities_contact_us'] / solve:.1f}×) |\n")
    rows += (f"| C `tc_sensitivities`, default solve, the same {n} directions | {r['c_sensitivities_contact_us']/1e3:.0f} ms | "
             f"≤ 5× a solve | {m(r['c_sensitivities_contact_us'] <= 5 * solve)} ({r['c_sensitivities_contact_us'] / solve:.1f}×); "
             f"the ring's parameters not in C |\n")
if "sensitivities_us" in r:
    ratio = r["sensitivities_us"] / r["python_solve_us"]
    rows += (f"| `tc.sensitivities`, paper scheme, every output and parameter | {r['sensitivities_us']/1e3:.0f} ms | "
             f"≤ 5× a solve | {m(ratio <= 5)} ({ratio:.0f}×: the ring's tire derivatives in process "
             f"{r['sensitivities_ring_us']/1e3:.0f} ms, the peak's maximiser {r['sensitivities_peak_us']/1e3:.0f} ms) |\n")
if "junction_python_solve_us" in r:
    rows += (f"| junction ends (the default) `tc.solve_many`, 2 cores | {r['junction_solve_many_points_per_minute']/1e3:.1f} k points/min | | |\n"
             f"| junction ends (the default) Python `tc.solve` | {r['junction_python_solve_us']/1e3:.1f} ms | | |\n")
p=ROOT / 'bench' / 'README.md'
s=open(p).read()
i=s.index('| C driver, cold solve (default guess)'); j=s.index('\n\nTimings on this shared')
s=s[:i]+rows.rstrip('\n')+s[j:]
for key, val in (("load_row_us", f"{cd['load_row_us']:.2f} µs per step"), ):
    pass
import re
s=re.sub(r"on \(57\) \([0-9.]+ µs per step", f"on (57) ({cd['load_row_us']:.2f} µs per step", s)
s=re.sub(r"in the eight, [0-9.]+ µs, and an 8", f"in the eight, {cd['rows_and_jacobian_us']:.2f} µs, and an 8", s)
s=re.sub(r"check of all nine rows \([0-9.]+ µs\)", f"check of all nine rows ({cd['rows_us']:.2f} µs)", s)
s=re.sub(r"once per speed \([0-9.]+ µs, cached", f"once per speed ({cd['table_slice_us']:.1f} µs, cached", s)
open(p,'w').write(s)
print(rows)
