"""The consistent junction in two dimensions beside the clamped ends (issue 18, item 3).

    python bench/contact_ends_2d.py     (~30 s; writes bench/contact_ends_2d.json)

For the default tire at 3, 4, 5 kN, 0-4 deg, 10 km/h on the default basis with the tensionless
foundation: theta0, the end slope s, the end section's tilt psi, the end moment m, the deflection,
the peak pressure, the camber thrust Q_x and the pressure along the contact ends, for
ends="clamped" (the paper's (62)) and ends="junction" (docs/model.md, "The contact belt's ends"),
the junction's cost per point, and its convergence over the basis ladder (9, 5) .. (16, 8) at 4 kN,
0 / 2 / 4 deg.  docs/results.md, "The consistent junction in two dimensions", quotes it.
"""
from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import tirecasadi as tc  # noqa: E402

TIRE = tc.load_tire()
V = 10 / 3.6


def row(load, camber_deg, ends):
    t0 = time.perf_counter()
    s = tc.solve(TIRE, load, math.radians(camber_deg), V, ends=ends)
    dt = time.perf_counter() - t0
    nx, ny = s.basis
    nb = 2 * nx * ny
    u = s.belt.u
    Y = TIRE.a * s.theta0
    x = np.linspace(-TIRE.b / 2, TIRE.b / 2, 21)
    q_end = s.pressure(x, np.full_like(x, Y * (1 - 1e-9)))
    out = {"theta0": s.theta0, "deflection_mm": 1e3 * s.deflection, "peak_kPa": s.peak_pressure / 1e3,
           "end_max_kPa": float(q_end.max()) / 1e3, "camber_thrust_N": s.camber_thrust,
           "ybar1_mm": 1e3 * s.patch.ybar1, "ybar2_mm": 1e3 * s.patch.ybar2, "ms": 1e3 * dt,
           "belt_solves": int(s.iterations)}
    if ends == "junction":
        out.update({"s_deg": math.degrees(u[nb]), "psi_deg": math.degrees(u[nb + 1]),
                    "m_Nm": u[nb + 2] * load * TIRE.b,
                    "kinematic_ybar2_mm": 1e3 * (Y - (u[nb + 1] / u[nb]) * TIRE.b),
                    "taper": u[nb + 1] / u[nb]})
    else:
        out["taper"] = math.tan(s.patch.beta)
    return out


BASES = ((9, 5), (11, 6), (13, 7), (16, 8))


def convergence(camber_deg, speed=V, load=4000.0):
    """The junction over the basis ladder at one point: theta0, s, psi, m, peak and the map's largest
    change to the richest basis (16, 8), in % of p, on a 41 x 81 grid of the rectangle."""
    sols = {b: tc.solve(TIRE, load, math.radians(camber_deg), speed, ends="junction", basis=b) for b in BASES}
    Y = TIRE.a * min(s.theta0 for s in sols.values())
    X, Yg = np.meshgrid(np.linspace(-TIRE.b / 2, TIRE.b / 2, 41), np.linspace(-Y, Y, 81))
    ref = sols[BASES[-1]].pressure(X, Yg)
    out = {}
    for b, s in sols.items():
        nb = 2 * b[0] * b[1]
        u = s.belt.u
        out[str(b)] = {"theta0": s.theta0, "s_deg": math.degrees(u[nb]), "psi_deg": math.degrees(u[nb + 1]),
                       "m_Nm": u[nb + 2] * load * TIRE.b, "peak_kPa": s.peak_pressure / 1e3,
                       "dmap_pct_p": 100 * float(np.max(np.abs(s.pressure(X, Yg) - ref))) / TIRE.p}
    return out


def sig(x):
    if isinstance(x, float):
        return float(f"{x:.4g}")
    if isinstance(x, dict):
        return {k: sig(v) for k, v in x.items()}
    return x


def main() -> int:
    t0 = time.perf_counter()
    res = {}
    for load in (3000.0, 4000.0, 5000.0):
        for cam in (0.0, 1.0, 2.0, 4.0):
            key = f"{load:.0f} N, {cam:g} deg"
            res[key] = {e: sig(row(load, cam, e)) for e in ("clamped", "junction")}
            print(key, json.dumps(res[key]))
    conv = {f"{cam:g} deg": sig(convergence(cam)) for cam in (0.0, 2.0, 4.0)}
    for k, v in conv.items():
        print("convergence", k, json.dumps(v))
    out = {"notes": __doc__.split("\n\n")[1].strip()[:400], "speed_kmh": 10, "points": res,
           "convergence_4kN": conv, "runtime_s": round(time.perf_counter() - t0, 1)}
    (ROOT / "bench" / "contact_ends_2d.json").write_text(json.dumps(out, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
