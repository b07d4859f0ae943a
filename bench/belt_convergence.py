"""Convergence of the contact belt's weak form over the basis (docs/results.md, "Convergence of
the contact belt"): writes bench/belt_convergence.json and the markdown block between the
markers in docs/results.md.

    python bench/belt_convergence.py

For the default tire and two others, at 4 kN, 0 / 1 / 2 / 4 deg and 0 / 10 / 60 km/h: the
crown, front-centre, edge and peak pressures, omega1, omega2, theta0, Q_x and the lifted area,
along the ladder of bases and at the default one, with the map's largest change to the
richest basis (16, 8).  Nothing here is asserted (tests/test_belt.py checks the choice).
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

LADDER = [(4, 1), (6, 2), (8, 3), (10, 4), (11, 6), (12, 5), (14, 6), (16, 7), (16, 8)]
RICHEST = (16, 8)
POINTS = [(a, v) for a in (0, 1, 2, 4) for v in (0, 10, 60)]
LOAD = 4000.0
MARK = ("<!-- belt-convergence:start -->", "<!-- belt-convergence:end -->")
ENDS = "clamped"   # the clamped trial functions (62): their steep rise at the contact ends is the hardest case


def tires():
    t = tc.load_tire()
    return {
        "175SR14 (default)": t,
        "B: p 0.25 MPa, D_xx x2, K_m x0.5": t.replace(name="B", p=0.25e6, D_xx=2 * t.D_xx,
                                                                K_m=0.5 * t.K_m),
        "C: b 150 mm, D_yy x3, K_m x1.5": t.replace(name="C", b=0.15, D_yy=3 * t.D_yy,
                                                              K_m=1.5 * t.K_m),
    }


def grid(sol, n=41):
    xi = np.linspace(-1, 1, n)
    s = np.linspace(-1, 1, n) * (1 - 1e-9)
    X = np.repeat(xi[:, None] * sol.patch.width / 2, n, 1)
    return X, sol.patch.ybar(X) * s[None, :]


def quantities(sol):
    b = sol.patch.width
    xf = -0.0415 * math.copysign(1.0, sol.camber or 1.0) * b / 0.12   # the paper's "front" line (Figs 10, 11)
    q = sol.pressure(np.array([0.0, xf, -b / 2 * math.copysign(1.0, sol.camber or 1.0)]), np.zeros(3))
    return {"crown_kPa": q[0] / 1e3, "front_centre_kPa": q[1] / 1e3, "edge_kPa": q[2] / 1e3,
            "peak_kPa": sol.peak_pressure / 1e3, "omega1_mm": sol.omega1 * 1e3, "omega2_mrad": sol.omega2 * 1e3,
            "theta0": sol.theta0, "Q_x_N": sol.camber_thrust, "lifted_cm2": sol.lifted.area * 1e4}


def main() -> int:
    t0 = time.perf_counter()
    out = {"load": LOAD, "ladder": LADDER, "default": tc.belt.DEFAULT_BASIS, "tires": {}}
    for name, tire in tires().items():
        rows = []
        for a, v in POINTS:
            op = (LOAD, math.radians(a), v / 3.6)
            ref = tc.solve(tire, *op, basis=RICHEST, foundation="tensionless", ends=ENDS)
            X, Y = grid(ref)
            qref = ref.pressure(X, Y)
            entry = {"camber_deg": a, "speed_kmh": v, "bases": {}}
            for bs in LADDER + [None]:
                sol = (tc.solve(tire, *op, basis=bs, foundation="tensionless", ends=ENDS) if bs else
                       tc.solve(tire, *op, basis="paper"))   # None: the paper's scheme (consistent readings)
                d = quantities(sol)
                d["map_change_to_richest_pct_p"] = 100 * float(np.max(np.abs(sol.pressure(X, Y) - qref))) / tire.p
                entry["bases"][str(bs) if bs else "paper scheme"] = d
            rows.append(entry)
        out["tires"][name] = rows
    out["seconds"] = time.perf_counter() - t0
    (ROOT / "bench" / "belt_convergence.json").write_text(json.dumps(out, indent=1) + "\n")
    md = render(out)
    path = ROOT / "docs" / "results.md"
    text = path.read_text()
    i, j = text.index(MARK[0]), text.index(MARK[1])
    path.write_text(text[: i + len(MARK[0])] + "\n" + md + text[j:])
    print(md)
    return 0


COLS = [("crown_kPa", "crown kPa", 1), ("front_centre_kPa", "front-centre kPa", 1), ("edge_kPa", "edge kPa", 1),
        ("peak_kPa", "peak kPa", 0), ("omega1_mm", "ω1 mm", 4), ("omega2_mrad", "ω2 mrad", 3),
        ("lifted_cm2", "lifted cm²", 2), ("map_change_to_richest_pct_p", "Δmap to (16, 8), % p", 2)]


def render(out) -> str:
    lines = []
    default = str(tuple(out["default"]))
    first = next(iter(out["tires"]))
    for name, rows in out["tires"].items():
        if name == first:
            lines.append(f"**{name}, 2°, 10 km/h, along the ladder** (θ0 and Q_x do not depend on the basis: (57), (35)):")
            lines.append("")
            lines.append("| basis | " + " | ".join(c[1] for c in COLS) + " |")
            lines.append("| --- |" + " --- |" * len(COLS))
            e = next(r for r in rows if r["camber_deg"] == 2 and r["speed_kmh"] == 10)
            for bs, d in e["bases"].items():
                lines.append(f"| {bs} | " + " | ".join(f"{d[k]:.{n}f}" for k, _, n in COLS) + " |")
            lines.append("")
        lines.append(f"**{name}, the default basis {default}, tensionless:**")
        lines.append("")
        lines.append("| camber ° | km/h | θ0 | Q_x N | " + " | ".join(c[1] for c in COLS) + " | paper scheme: crown, front-centre kPa |")
        lines.append("| --- | --- | --- | --- |" + " --- |" * len(COLS) + " --- |")
        for r in rows:
            d, pp = r["bases"][default], r["bases"]["paper scheme"]
            lines.append(f"| {r['camber_deg']} | {r['speed_kmh']} | {d['theta0']:.4f} | {d['Q_x_N']:.2f} | "
                         + " | ".join(f"{d[k]:.{n}f}" for k, _, n in COLS)
                         + f" | {pp['crown_kPa']:.1f}, {pp['front_centre_kPa']:.1f} |")
        lines.append("")
    lines.append(f"(bench/belt_convergence.py, {out['seconds']:.0f} s; bench/belt_convergence.json has every basis.)")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    raise SystemExit(main())
