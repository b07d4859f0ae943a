"""The paper's figures (Figs 8-11), camber thrust curves and a pressure map, as PNG.

Each ``fig_*`` function computes its data from the model (returned, so tests can check
it) and draws it; ``write_all`` writes every figure of ``FIGURES`` into a folder.
Conventions (docs/model.md): side 1 at x = -b/2 is the longer "front" side for
camber > 0; y runs in the direction of travel, leading edge at +ybar(x).
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

import tirecasadi as tc

DEG = math.pi / 180
LINE_X = (-0.015, -0.0415, 0.015, 0.0415)   # Figs 10, 11: the paper's lines and their mirrors [m]
LINE_SPEEDS_KMH = (10.0, 60.0)              # Figs 10, 11 share y-limits over these speeds
EDGE = 1 - 1e-9   # samples on |y| = ybar(x) moved inside by 1e-9: the model's inside test rounds there
# the converged contact belt (docs/model.md, "The contact belt's weak form") draws Figs 10, 11 and the
# map; the paper's scheme (67)-(70) is drawn beside it in Figs 10, 11
CONVERGED = {"basis": tc.belt.DEFAULT_BASIS, "foundation": "tensionless"}


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    _plt().close(fig)


def _finish_line_plot(fig, ax, path, xlabel, ylabel, title, legend_size, **legend_kw):
    """Labels, grid, legend, save: the common end of the line figures."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size, **legend_kw)
    _save(fig, path)


def _operating_point(tire, load, camber, speed_kmh):
    """The title's operating point, with p from the tire."""
    return (f"p = {tire.p / 1e6:.2f} MPa, W = {load / 1e3:.0f} kN, camber {camber / DEG:g} deg, "
            f"V = {speed_kmh:.0f} km/h")


def _side_name(s, x):
    """Side 1 (x < 0) or 2 (x > 0): with camber the side the wheel leans to (side 1 for camber > 0)
    is the longer ("front", Fig 8-11; ybar1 > ybar2 by (53) with the clamped ends, the junction's
    kinematic sides likewise, whose map's domain is the rectangle), the other the shorter."""
    side = 1 if x < 0 else 2
    if s.camber == 0:
        return f"side {side}"
    return f"side {side} (longer, front)" if (side == 1) == (s.camber > 0) else f"side {side} (shorter)"


def _belt_grid(patch, n):
    """(x, y) samples over the trapezoid (32): y = ybar(x) s, s in [-1, 1] [m]."""
    X, S = np.meshgrid(np.linspace(-patch.width / 2, patch.width / 2, n), np.linspace(-1, 1, n) * EDGE,
                       indexing="ij")
    return X, patch.ybar(X) * S


def _patch_axes(ax, s):
    """A (y, x) map in mm: patch outline (53), side labels, direction of travel (+y)."""
    p = s.patch
    b2, y1, y2 = p.width / 2 * 1e3, p.ybar1 * 1e3, p.ybar2 * 1e3
    ax.plot([-y1, y1, y2, -y2, -y1], [-b2, -b2, b2, b2, -b2], "k-", lw=1.5)
    ym = 1.1 * max(y1, y2)
    ax.set_xlim(-ym, ym)
    ax.set_ylim(-1.45 * b2, 1.45 * b2)
    for x, dx, va in ((-b2, -0.06 * b2, "top"), (b2, 0.06 * b2, "bottom")):
        ax.text(0, x + dx, f"{_side_name(s, x)}, x = {x:+.0f} mm", ha="center", va=va, fontsize=8)
    ax.annotate("direction of travel", xy=(0.97 * ym, 1.3 * b2), xytext=(0.4 * ym, 1.3 * b2), va="center",
                arrowprops={"arrowstyle": "-|>", "color": "k"}, fontsize=8)
    ax.set_xlabel("circumferential y [mm] (trailing -ybar, leading +ybar)")
    ax.set_ylabel("widthwise x [mm]")


def fig8_load_deflection(tire, path):
    """Fig 8: load W against front-side deflection delta_1, V = 0 and 60 km/h, camber 0, 1, 2 deg."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 4.5))
    data = {}
    styles = {0.0: "-", 60.0: "--"}
    colors = {0: "C0", 1: "C1", 2: "C2"}
    for al in (0, 1, 2):
        wmin = tc.min_load_both_shoulders(tire, al * DEG)
        w_env = tc.min_load(tire, al * DEG)          # the envelope's smallest load (docs/model.md)
        for V in (0.0, 60.0):
            loads = np.linspace(max(500.0, 1.001 * w_env), 6000.0, 23)
            with warnings.catch_warnings():   # near the envelope the map floats up: not this figure's subject
                warnings.simplefilter("ignore", tc.PressureMapWarning)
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


def _diverging_norm(values):
    """A colour norm centred on zero (TwoSlopeNorm), valid when all values share one sign."""
    from matplotlib.colors import TwoSlopeNorm
    lo, hi = float(np.nanmin(values)), float(np.nanmax(values))
    eps = 1e-3 * max(abs(lo), abs(hi), 1e-12)
    return TwoSlopeNorm(vcenter=0.0, vmin=min(lo, -eps), vmax=max(hi, eps))


def _membrane_map(fig, ax, s, Yk, Xk, Nk, norm):
    """Fig 9 as a map: N_y [kN/m] on the diverging scale, levels on both sides of 0; the 0 contour."""
    if norm.vmin < -1e-2 * norm.vmax:     # both signs on the figure: levels either side of 0
        levels = np.concatenate([np.linspace(norm.vmin, 0, 5), np.linspace(0, norm.vmax, 11)[1:]])
    else:                                 # tension everywhere: from 0 up, no empty negative band
        levels = np.linspace(0, norm.vmax, 11)
    cs = ax.contourf(Yk, Xk, Nk, levels=levels, cmap="RdBu_r", norm=norm)
    zero = []
    if np.nanmin(Nk) < 0 < np.nanmax(Nk):
        zero = ax.contour(Yk, Xk, Nk, levels=[0.0], colors="k", linewidths=1.5).allsegs[0]
        ax.plot([], [], "k-", lw=1.5, label="$N_y$ = 0")
        ax.legend(loc="lower right", fontsize=8)
    _patch_axes(ax, s)
    ax.set_title("blue: compressive ($N_y$ < 0)", fontsize=10)
    cb = fig.colorbar(cs, ax=ax, label="$N_y$ [kN/m]", format="%.1f")
    cb.set_ticks(levels[::2] if len(levels) % 2 else np.append(levels[:-1:2], levels[-1]))
    return zero


def _membrane_surface(ax, Yk, Xk, Nk, norm, zero_lines):
    """Fig 9 as the paper draws it: the 3-D surface of N_y with the N_y = 0 line."""
    from matplotlib import colormaps
    from matplotlib.ticker import MaxNLocator
    ax.plot_surface(Yk, Xk, Nk, facecolors=colormaps["RdBu_r"](norm(Nk)), rstride=4, cstride=4,
                    shade=False, linewidth=0.2, edgecolor="0.4")
    for seg in zero_lines:
        ax.plot(seg[:, 0], seg[:, 1], np.zeros(len(seg)), "k-", lw=2)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    ax.set_xlabel("y [mm] (travel +y)")
    ax.set_ylabel("x [mm] (side 1 at -b/2)")
    ax.set_zlabel("$N_y$ [kN/m]")
    ax.view_init(elev=25, azim=-125)
    ax.set_title("3-D distribution", fontsize=10)


def fig9_membrane_force(tire, path, load=4000.0, camber=1 * DEG, speed=0.0):
    """Fig 9: N_y (39) over the contact belt (W = 4 kN, 1 deg, V = 0), map and 3-D surface, of the
    consistent model (N_B from the free belt's moment, moment continuity) above the paper
    formulation's (N_B = h E_y sin(alpha)/a, (40)-(42) as printed), on one diverging scale."""
    plt = _plt()
    rows = []
    for form in ("consistent", "paper"):
        s = tc.solve(tire, load, camber, speed, formulation=form)
        X, Y = _belt_grid(s.patch, 81)
        rows.append((form, s, X, Y, s.membrane_force_y(X, Y)))
    norm = _diverging_norm(np.concatenate([r[4].ravel() / 1e3 for r in rows]))
    fig = plt.figure(figsize=(12.5, 9.5))
    for k, (form, s, X, Y, N) in enumerate(rows):
        Yk, Xk, Nk = Y * 1e3, X * 1e3, N / 1e3
        ax = fig.add_subplot(2, 2, 2 * k + 1)
        zero = _membrane_map(fig, ax, s, Yk, Xk, Nk, norm)
        what = ("consistent: N_B b^3/12 = the free belt's moment M (23)" if form == "consistent"
                else "paper: N_B = h E_y sin(alpha)/a (40)-(42) as printed")
        ax.set_title(f"{what}\nblue: compressive ($N_y$ < 0)" + ("" if np.nanmin(Nk) < 0 else "; none here"),
                     fontsize=9)
        _membrane_surface(fig.add_subplot(2, 2, 2 * k + 2, projection="3d", computed_zorder=False), Yk, Xk, Nk,
                          norm, zero)
    fig.suptitle(f"Fig 9: circumferential membrane force $N_y$ (eq 39), "
                 f"{_operating_point(tire, load, camber, speed * 3.6)}")
    _save(fig, path)
    return {"x": rows[0][2], "y": rows[0][3], "N_y": rows[0][4], "N_y_paper": rows[1][4], "norm": norm}


def _pressure_lines(tire, speed_kmh, load, camber, n=401, model=None):
    """Eq (48) along y at the x of LINE_X: {x: (y, unclipped q)} [m, Pa] and the solution, of the
    converged belt (model None) or of model's solve arguments ({} for the paper's scheme)."""
    s = tc.solve(tire, load, camber, speed_kmh / 3.6, **(CONVERGED if model is None else model))
    lines = {}
    for x in LINE_X:
        y = float(s.patch.ybar(x)) * np.linspace(-1, 1, n) * EDGE
        lines[x] = (y, s.pressure(x, y, clip=False))
    return s, lines


def pressure_line_limits(tire, load=4000.0, camber=2 * DEG, speeds_kmh=LINE_SPEEDS_KMH):
    """Common q-axis limits [kPa] of Figs 10, 11: every line's unclipped q at every speed, and 0."""
    q = np.concatenate([q for V in speeds_kmh for _, q in _pressure_lines(tire, V, load, camber)[1].values()])
    lo, hi = min(0.0, float(q.min())) / 1e3, max(0.0, float(q.max())) / 1e3
    pad = 0.05 * (hi - lo)
    return lo - pad, hi + pad


def _runs(mask):
    """Index ranges [i, j) where a 1-D mask is True."""
    d = np.diff(np.concatenate([[0], mask.astype(int), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def _shade_lifted(ax, y_mm, q_model, color, label):
    """Floating-up (48): shade where the model's q < 0 and draw that q dotted."""
    lifted = q_model < 0
    for i, j in _runs(lifted):
        ax.axvspan(y_mm[i], y_mm[j - 1], color=color, alpha=0.15, lw=0, label=label)
        label = None
    if lifted.any():
        ax.plot(y_mm, np.where(lifted, q_model / 1e3, np.nan), ":", color=color, lw=1)


def fig_pressure_lines(tire, path, speed_kmh, load=4000.0, camber=2 * DEG, number=10):
    """Figs 10, 11: reported pressure along y at x = -15, -41.5 mm and the mirrored lines; floating-up shaded."""
    plt = _plt()
    s, lines = _pressure_lines(tire, speed_kmh, load, camber)
    fig, ax = plt.subplots(figsize=(7, 5.6))
    ax.axhline(0.0, color="k", lw=0.8)
    data = {}
    for k, (x, (y, q_model)) in enumerate(lines.items()):
        color, q = f"C{k}", np.maximum(q_model, 0.0)
        data[x] = (y, q)
        ax.plot(y * 1e3, q / 1e3, "-" if x < 0 else "--", color=color,
                label=f"x = {x * 1e3:+.1f} mm, {_side_name(s, x)}")
        _shade_lifted(ax, y * 1e3, q_model, color, f"x = {x * 1e3:+.1f} mm: lifted, model q < 0 (dotted)")
    _, paper = _pressure_lines(tire, speed_kmh, load, camber, model={})
    for k, (x, (y, q_model)) in enumerate(paper.items()):
        ax.plot(y * 1e3, np.maximum(q_model, 0.0) / 1e3, "-.", color=f"C{k}", lw=0.8, alpha=0.6,
                label="the paper's scheme (67)-(70), same lines" if k == 0 else None)
    ax.set_ylim(*pressure_line_limits(tire, load, camber, sorted({*LINE_SPEEDS_KMH, speed_kmh})))
    _finish_line_plot(fig, ax, path, "circumferential y [mm] (trailing -ybar, leading +ybar; travel +y)",
                      "contact pressure q [kPa] (reported: max(q, 0))",
                      f"Fig {number}: {_operating_point(tire, load, camber, speed_kmh)}", 8,
                      loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    return data


def _thrust_panel(ax, x, curves, xlabel, title, note=None):
    """One camber-thrust panel (35): Q_x [N] of each labelled curve, axis from 0, own labels and title."""
    for label, q in curves.items():
        ax.plot(x, q, "o-", ms=4, label=label)
    ax.set_ylim(0, 1.1 * max(float(np.max(q)) for q in curves.values()))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("camber thrust $Q_x$ [N]")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    if len(curves) > 1:
        ax.legend(fontsize=8, loc="lower right")
    if note:
        ax.text(0.04, 0.95, note, transform=ax.transAxes, va="top", fontsize=8)


def fig_camber_thrust(tire, path):
    """Camber thrust Q_x (35) against load, camber and speed (conclusion 2), axes from 0."""
    plt = _plt()
    fig, axs = plt.subplots(1, 3, figsize=(12, 4))
    loads = np.linspace(2000.0, 6000.0, 9)
    cambers = np.linspace(0.0, 3.0, 13)
    speeds = np.linspace(0.0, 80.0, 9)
    q_load = {al: np.array([tc.solve(tire, W, al * DEG, 0.0).camber_thrust for W in loads]) for al in (1, 2)}
    q_cam = np.array([tc.solve(tire, 4000.0, al * DEG, 0.0).camber_thrust for al in cambers])
    q_spd = np.array([tc.solve(tire, 4000.0, 2 * DEG, V / 3.6).camber_thrust for V in speeds])
    _thrust_panel(axs[0], loads / 1e3, {f"camber {al} deg": q for al, q in q_load.items()},
                  "vertical load W [kN]", "against load (V = 0)")
    per_deg = q_cam[1:] / cambers[1:]
    _thrust_panel(axs[1], cambers, {"": q_cam}, "camber [deg]", "against camber (W = 4 kN, V = 0)",
                  f"$Q_x/\\alpha$ = {per_deg.min():.2f} ... {per_deg.max():.2f} N/deg")
    axs[1].set_xlim(0, None)
    _thrust_panel(axs[2], speeds, {"": q_spd}, "speed V [km/h]", "against speed (W = 4 kN, 2 deg)",
                  f"{100 * (q_spd[-1] / q_spd[0] - 1):+.1f} % from {speeds[0]:.0f} to {speeds[-1]:.0f} km/h")
    fig.suptitle(f"Camber thrust $Q_x$ (eq 35), p = {tire.p / 1e6:.2f} MPa")
    _save(fig, path)
    return {"loads": loads, "q_load": q_load, "cambers": cambers, "q_camber": q_cam,
            "speeds": speeds, "q_speed": q_spd}


def fig_pressure_map(tire, path, load=4000.0, camber=2 * DEG, speed=10 / 3.6):
    """Reported pressure (48) over the trapezoid (53), the floating-up region (q < 0) hatched."""
    plt = _plt()
    from matplotlib.patches import Patch as Swatch
    s = tc.solve(tire, load, camber, speed, **CONVERGED)
    lf = s.lifted
    Q = s.pressure(lf.x, lf.y)
    fig, ax = plt.subplots(figsize=(7, 5.2))
    Yk, Xk = lf.y * 1e3, lf.x * 1e3
    cs = ax.contourf(Yk, Xk, Q / 1e3, levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="contact pressure q [kPa] (reported: max(q, 0))")
    if lf.mask.any():
        with plt.rc_context({"hatch.color": "r"}):
            ax.contourf(Yk, Xk, lf.mask.astype(float), levels=[0.5, 1.5], colors="none", hatches=["xxx"])
        ax.contour(Yk, Xk, lf.mask.astype(float), levels=[0.5], colors="r", linewidths=1.2)
        ax.legend(handles=[Swatch(facecolor="none", edgecolor="r", hatch="xxx",
                                  label=f"lifted: the belt leaves the road, {lf.area * 1e4:.2f} cm$^2$")],
                  loc="upper left", fontsize=8)
    _patch_axes(ax, s)
    ax.set_title(f"pressure map, {_operating_point(tire, load, camber, speed * 3.6)}\n"
                 f"(the converged contact belt: weak form on the basis {s.basis}, tensionless tread, "
                 f"{s.ends} ends)", fontsize=9)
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
    """Every figure of FIGURES into the folder out; the paths written."""
    tire = tire or tc.load_tire()
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, fn in FIGURES.items():
        fn(tire, out / name)
        paths.append(out / name)
    return paths
