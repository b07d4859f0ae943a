"""Write the example sensor-mat exports footprint_3kN.csv, footprint_4kN.csv, footprint_5kN.csv.

A stand-in for measured footprints: a tire known here (the default 175SR14 with a stiffer tread,
K_m = 7.2e8 N/m^3, and a softer contact belt, D_xx = 240 N m; tc.solve's default model, the
converged belt, which tc.identify fits by default), standing (V = 0) on a 25 x 25
pressure mat at three loads and inclinations.  Each sensel's reading is the mean pressure over its
cell (a 48 x 48 midpoint rule, independent of tc.identify's Gauss rule) with seeded Gaussian noise
of 1.5 % of the peak, rounded to 0.1 kPa, never below 0 (a mat reads no tension).  The mat's axes
are ISO 8855 (X forward, Y left: x = -Y, y = X in the paper's frame), its units mm and kPa.

    .venv/bin/python examples/footprints/make_footprints.py     (rewrites the three files)
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import tirecasadi as tc

HERE = Path(__file__).resolve().parent
TRUTH = {"K_m": 7.2e8, "D_xx": 240.0}
MAT_X = np.linspace(-100.0, 100.0, 25)      # ISO X [mm], along the travel
MAT_Y = np.linspace(-70.0, 70.0, 25)        # ISO Y [mm], across (to the left)
CELL = (MAT_X[1] - MAT_X[0], MAT_Y[1] - MAT_Y[0])
LOADS = [(3.0, -1.0), (4.0, -2.0), (5.0, -3.0)]     # kN, ISO inclination deg
NOISE = 0.015
SUB = 48                                    # the midpoint rule of a sensel's mean: SUB x SUB


def main():
    tire = tc.load_tire().replace(**TRUTH)
    rng = np.random.default_rng(2024)
    u = (np.arange(SUB) + 0.5) / SUB - 0.5
    for kN, incl in LOADS:
        sol = tc.solve(tire, kN * 1e3, inclination=math.radians(incl))      # the default solve (tc.identify's)
        X, Y = np.meshgrid(MAT_X, MAT_Y, indexing="ij")
        q = np.zeros(X.shape)
        for a in u:
            for b in u:
                Xs, Ys = (X + a * CELL[0]) / 1e3, (Y + b * CELL[1]) / 1e3
                q += sol.pressure(-Ys, Xs)                  # paper frame: x = -Y, y = X
        q /= u.size ** 2
        q = np.maximum(q + NOISE * q.max() * rng.standard_normal(q.shape), 0.0)
        lines = ["# pressure mat export (example; examples/footprints/make_footprints.py)",
                 "# mat: 25 x 25 sensels, axes ISO 8855 (X forward, Y left), origin at the wheel centre's projection",
                 f"# load = {kN:g} kN", f"# inclination = {incl:g} deg", "# speed = 0 km/h",
                 f"# cell_x = {CELL[1]:.4f} mm", f"# cell_y = {CELL[0]:.4f} mm",
                 "X [mm],Y [mm],pressure [kPa]"]
        # (cell_x, cell_y: the sensel's extent along the paper's x (across, = -Y) and y (along, = X))
        lines += [f"{x:.2f},{y:.2f},{p / 1e3:.1f}" for x, y, p in zip(X.ravel(), Y.ravel(), q.ravel())]
        (HERE / f"footprint_{kN:g}kN.csv").write_text("\n".join(lines) + "\n")
        print(f"footprint_{kN:g}kN.csv: peak {q.max() / 1e3:.0f} kPa")


if __name__ == "__main__":
    main()
