"""The paper's figures (Figs 8-11), camber thrust curves and a pressure map, as PNG.

Each ``fig_*`` function computes its data (returned, so tests can check it) and
draws it; ``write_all`` writes every figure into a folder.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import tirecasadi as tc

DEG = math.pi / 180


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    _plt().close(fig)


def _finish_line_plot(fig, ax, path, xlabel, ylabel, title, legend_size):
    """Labels, grid, legend, save: the common end of the line figures."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size)
    _save(fig, path)


def fig8_load_deflection(tire, path):
    """Fig 8: load W against front-side deflection delta_1, V = 0 and 60 km/h, camber 0, 1, 2 deg."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    data = {}
    styles = {0.0: "-", 60.0: "--"}
    colors = {0: "C0", 1: "C1", 2: "C2"}
    for al in (0, 1, 2):
        wmin = tc.min_load_both_shoulders(tire, al * DEG)
        for V in (0.0, 60.0):
            loads = np.linspace(max(500.0, 1.02 * wmin), 6000.0, 23)
            d = [tc.solve(tire, W, al * DEG, V / 3.6).deflection for W in loads]
            data[(al, V)] = (loads, np.array(d))
            ax.plot(np.array(d) * 1e3, loads / 1e3, styles[V], color=colors[al],
                    label=f"camber {al} deg, V = {V:.0f} km/h")
        if wmin > 0:
            d0 = data[(al, 0.0)][1][0]
            ax.plot([d0 * 1e3], [wmin / 1e3], "x", color=colors[al], ms=9)
            ax.annotate(f"side 2 leaves the road\nbelow {wmin / 1e3:.2f} kN", (d0 * 1e3, wmin / 1e3),
                        textcoords="offset points", xytext=(8, -18), fontsize=7, color=colors[al])
    _finish_line_plot(fig, ax, path, "front-side deflection $\\delta_1$ [mm]", "vertical load W [kN]",
                      f"Fig 8: load-deflection, p = {tire.p / 1e6:.2f} MPa", 7)
    return data


def fig9_membrane_force(tire, path, load=4000.0, camber=1 * DEG, speed=0.0):
    """Fig 9: circumferential membrane force N_y over the contact belt (W = 4 kN, 1 deg, V = 0)."""
    plt = _plt()
    s = tc.solve(tire, load, camber, speed)
    X, S = np.meshgrid(np.linspace(-tire.b / 2, tire.b / 2, 81), np.linspace(-1, 1, 81), indexing="ij")
    Y = s.patch.ybar(X) * S
    N = s.membrane_force_y(X, Y)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    lim = np.nanmax(np.abs(N))
    cs = ax.contourf(Y * 1e3, X * 1e3, N / 1e3, levels=21, cmap="RdBu_r", vmin=-lim / 1e3, vmax=lim / 1e3)
    if np.nanmin(N) < 0 < np.nanmax(N):
        ax.contour(Y * 1e3, X * 1e3, N, levels=[0.0], colors="k", linewidths=1.5)
    fig.colorbar(cs, ax=ax, label="$N_y$ [kN/m]  (< 0: compressive)")
    ax.set_xlabel("circumferential y [mm] (leading edge at +ybar)")
    ax.set_ylabel("widthwise x [mm] (side 1 at -b/2)")
    ax.set_title(f"Fig 9: $N_y$, W = {load / 1e3:.0f} kN, camber {camber / DEG:.0f} deg, V = {speed * 3.6:.0f} km/h")
    _save(fig, path)
    return {"x": X, "y": Y, "N_y": N}


def fig_pressure_lines(tire, path, speed_kmh, load=4000.0, camber=2 * DEG, number=10):
    """Figs 10, 11: pressure along y at x = -15, -41.5 mm and the mirrored lines."""
    plt = _plt()
    s = tc.solve(tire, load, camber, speed_kmh / 3.6)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    data = {}
    for x, st in ((-0.015, "-"), (-0.0415, "-"), (0.015, "--"), (0.0415, "--")):
        yb = float(s.patch.ybar(x))
        y = np.linspace(-yb, yb, 201)
        q = s.pressure(x, y)
        data[x] = (y, q)
        ax.plot(y * 1e3, q / 1e3, st, label=f"x = {x * 1e3:+.1f} mm")
    _finish_line_plot(fig, ax, path, "circumferential y [mm] (trailing -ybar ... leading +ybar)",
                      "contact pressure q [kPa]",
                      f"Fig {number}: W = {load / 1e3:.0f} kN, camber {camber / DEG:.0f} deg, V = {speed_kmh:.0f} km/h", 8)
    return data


def fig_camber_thrust(tire, path):
    """Camber thrust Q_x against load, camber and speed."""
    plt = _plt()
    fig, axs = plt.subplots(1, 3, figsize=(11, 3.6))
    loads = np.linspace(2000.0, 6000.0, 9)
    cambers = np.linspace(0.25, 3.0, 12)
    speeds = np.linspace(0.0, 80.0, 9)
    q_load = {al: np.array([tc.solve(tire, W, al * DEG, 0.0).camber_thrust for W in loads]) for al in (1, 2)}
    q_cam = np.array([tc.solve(tire, 4000.0, al * DEG, 0.0).camber_thrust for al in cambers])
    q_spd = np.array([tc.solve(tire, 4000.0, 2 * DEG, V / 3.6).camber_thrust for V in speeds])
    for al, q in q_load.items():
        axs[0].plot(loads / 1e3, q, "o-", label=f"camber {al} deg")
    axs[0].set_xlabel("load W [kN]")
    axs[0].set_ylabel("camber thrust $Q_x$ [N]")
    axs[0].legend(fontsize=8)
    axs[1].plot(cambers, q_cam, "o-")
    axs[1].set_xlabel("camber [deg]  (W = 4 kN)")
    axs[2].plot(speeds, q_spd, "o-")
    axs[2].set_xlabel("speed [km/h]  (W = 4 kN, 2 deg)")
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.suptitle("Camber thrust (eq 35)")
    _save(fig, path)
    return {"loads": loads, "q_load": q_load, "cambers": cambers, "q_camber": q_cam,
            "speeds": speeds, "q_speed": q_spd}


def fig_pressure_map(tire, path, load=4000.0, camber=2 * DEG, speed=10 / 3.6):
    """Contact pressure over the trapezoid with the patch outline and the lifted region."""
    plt = _plt()
    s = tc.solve(tire, load, camber, speed)
    lf = s.lifted
    Q = s.pressure(lf.x, lf.y)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    cs = ax.contourf(lf.y * 1e3, lf.x * 1e3, Q / 1e3, levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="contact pressure q [kPa]")
    if lf.mask.any():
        ax.contourf(lf.y * 1e3, lf.x * 1e3, lf.mask.astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["xxx"])
        ax.contour(lf.y * 1e3, lf.x * 1e3, lf.mask.astype(float), levels=[0.5], colors="r", linewidths=1)
    b2, y1, y2 = tire.b / 2, s.patch.ybar1, s.patch.ybar2
    ax.plot(np.array([-y1, y1, y2, -y2, -y1]) * 1e3, np.array([-b2, -b2, b2, b2, -b2]) * 1e3, "w-", lw=2)
    ax.set_xlabel("circumferential y [mm] (leading edge at +ybar)")
    ax.set_ylabel("widthwise x [mm] (side 1 at -b/2)")
    ax.set_title(f"pressure map, W = {load / 1e3:.0f} kN, camber {camber / DEG:.0f} deg, "
                 f"V = {speed * 3.6:.0f} km/h; lifted (hatched) {lf.area * 1e4:.1f} cm$^2$", fontsize=9)
    _save(fig, path)
    return {"x": lf.x, "y": lf.y, "q": Q, "lifted": lf.mask}


FIGURES = {
    "fig8_load_deflection.png": fig8_load_deflection,
    "fig9_membrane_force.png": fig9_membrane_force,
    "fig10_pressure_V10.png": lambda t, p: fig_pressure_lines(t, p, 10.0, number=10),
    "fig11_pressure_V60.png": lambda t, p: fig_pressure_lines(t, p, 60.0, number=11),
    "camber_thrust.png": fig_camber_thrust,
    "pressure_map.png": fig_pressure_map,
}


def write_all(out: Path, tire=None) -> list[Path]:
    tire = tire or tc.load_tire()
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, fn in FIGURES.items():
        fn(tire, out / name)
        paths.append(out / name)
    return paths
