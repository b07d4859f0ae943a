"""The paper's figures (Figs 8-11), camber thrust curves and a pressure map, as PNG, for any tire.

Each ``fig_*`` function computes its data from the model (returned, so tests can check
it) and draws it; ``write_all`` writes every figure of ``FIGURES`` into a folder.
Conventions (docs/model.md): side 1 at x = -b/2 is the longer side for camber > 0, the side
the wheel leans to (the paper's "front" side; here the *lean side*); y runs in the direction
of travel, leading edge at +ybar(x).  ISO 8855 (tirecasadi/iso.py): X = y forward, Y = -x to
the left, so side 1 is the left side (+Y); the pressure map is drawn in ISO axes, seen from
above, by default (``axes="paper"``: the paper's x across, y along).

Operating points for any tire (``operating_points``): every load, camber and speed is a fraction
of the tire's own envelope, so that the default tire gets the paper's values:

* reference load W_ref = W_max / 3 to two significant figures, W_max the envelope's largest load
  at zero camber and speed (``tc.load_range``: theta0 = 0.5); 4 kN on the default tire.  Figs
  9-11 and the map are drawn at W_ref, the camber thrust against camber and speed too.
* load sweeps up to 1.5 W_ref (6 kN): Fig 8 from W_ref / 8 (500 N), the camber thrust against load
  from W_ref / 2 (2 kN), each raised to just above ``tc.min_load`` at its camber and speed.
* speeds from V_max = ``tc.speed_max``: the low speed V_max / 20 to 5 km/h (10 km/h: the map and
  Fig 10), the high speed 0.3 V_max to 10 km/h (60 km/h: Figs 8 and 11), the camber thrust
  against speed from 0 to 0.4 V_max to 10 km/h (80 km/h).
* cambers as fractions of the envelope's |camber| <= 6 deg, the same for every tire: 1/6 (1 deg,
  Fig 9), 1/3 (2 deg, Figs 10, 11 and the map), Fig 8 at 0, 1 and 2 deg, the thrust against
  camber from 0 to 1/2 (3 deg).
* Figs 10, 11's lines at the fractions 0.25 and 0.692 of the half width b/2 and their mirrors
  (x = -15, -41.5 mm on the default 120 mm belt), to 0.1 mm.
* every load at one operating point is then kept MARGIN inside the load range of each model the
  figure draws there (``tc.load_range``; the title gives the load used).
"""
from __future__ import annotations

import functools
import inspect
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import tirecasadi as tc
from tirecasadi import iso, layout

DEG = math.pi / 180
LINE_FRACTIONS = (0.25, 0.0415 / 0.06)      # Figs 10, 11: the paper's x = -15, -41.5 mm of b/2 = 60 mm
EDGE = 1 - 1e-9   # samples on |y| = ybar(x) moved inside by 1e-9: the model's inside test rounds there
# the converged contact belt (docs/model.md, "The contact belt's weak form") draws Figs 10, 11 and the
# map; the paper's scheme (67)-(70) is drawn beside it in Figs 10, 11
CONVERGED = {"basis": tc.belt.DEFAULT_BASIS, "foundation": "tensionless"}
PAPER_SCHEME = {"basis": "paper"}           # (67)-(70) on one quintic mode, clamped ends (62)
# the rule of the operating points (module docstring)
LOAD_REF_FRACTION = 1 / 3       # W_ref of W_max
LOAD_SWEEP_MAX = 1.5            # load sweeps up to this x W_ref
FIG8_LOAD_MIN = 1 / 8           # Fig 8 from this x W_ref
THRUST_LOAD_MIN = 1 / 2         # the thrust against load from this x W_ref
SPEED_LOW, SPEED_HIGH, SPEED_SWEEP = 1 / 20, 0.3, 0.4     # of V_max (to 5, 10, 10 km/h)
CAMBER_FIG9, CAMBER_LINES, CAMBER_SWEEP = 1 / 6, 1 / 3, 1 / 2   # of CAMBER_MAX (6 deg)
MARGIN = 0.05                   # loads kept this fraction inside a model's load range
LEAN_NOTE = "lean side: the side the wheel leans to (its top towards it; the paper's \"front\" side)"
AXES = ("iso", "paper")
PLACEHOLDER_NAMES = ("my tire", "unnamed", "")     # tire files that name no tire (the template's)


@dataclass(frozen=True)
class OperatingPoints:
    """The figures' loads [N], speeds [m/s] and cambers [rad] of one tire (module docstring)."""

    load: float              # W_ref
    load_max: float          # W_max: the envelope's largest load at zero camber and speed
    speed_low: float
    speed_high: float
    speed_sweep: float       # the thrust against speed up to this
    speed_max: float         # tc.speed_max
    camber_fig9: float
    camber_lines: float      # Figs 10, 11 and the map
    camber_sweep: float      # the thrust against camber up to this
    cambers_fig8: tuple


def _sig2(v):
    return float(f"{v:.2g}")


def _speed_step(v_max_ms, fraction, step_kmh):
    """fraction x V_max rounded to step_kmh (at least one step, at most V_max) [m/s]."""
    v = max(step_kmh, step_kmh * round(fraction * v_max_ms * 3.6 / step_kmh)) / 3.6
    return min(v, v_max_ms)


@functools.lru_cache(maxsize=64)
def operating_points(tire) -> OperatingPoints:
    """The operating points of the figures for this tire, by the rule of the module docstring."""
    w_max = _load_range(tire, 0.0, 0.0)[1]
    v_max = tc.speed_max(tire)
    cmax = layout.CAMBER_MAX
    return OperatingPoints(
        load=_sig2(LOAD_REF_FRACTION * w_max), load_max=w_max,
        speed_low=_speed_step(v_max, SPEED_LOW, 5.0), speed_high=_speed_step(v_max, SPEED_HIGH, 10.0),
        speed_sweep=_speed_step(v_max, SPEED_SWEEP, 10.0), speed_max=v_max,
        camber_fig9=round(CAMBER_FIG9 * cmax / DEG, 6) * DEG, camber_lines=round(CAMBER_LINES * cmax / DEG, 6) * DEG,
        camber_sweep=round(CAMBER_SWEEP * cmax / DEG, 6) * DEG,
        cambers_fig8=(0.0, round(CAMBER_FIG9 * cmax / DEG, 6) * DEG, round(CAMBER_LINES * cmax / DEG, 6) * DEG))


def line_x(tire):
    """Figs 10, 11's lines [m]: -f b/2 for f in LINE_FRACTIONS, then their mirrors, to 0.1 mm."""
    xs = [-round(f * tire.b / 2, 4) for f in LINE_FRACTIONS]
    return tuple(xs + [-x for x in xs])


@functools.lru_cache(maxsize=512)
def _load_range(tire, camber, speed, formulation="consistent", ends=None):
    return tc.load_range(tire, camber, speed, formulation, ends=ends)


def _model_range(tire, camber, speed, model):
    """The load range of the model that tc.solve(tire, ..., **model) solves (CONVERGED: the default
    junction; PAPER_SCHEME: the clamped ends; formulation="paper": its own, clamped)."""
    form = model.get("formulation", "consistent")
    ends = "clamped" if model.get("basis") == "paper" or form == "paper" else model.get("ends")
    return _load_range(tire, abs(float(camber)), float(speed), form, ends)


def inside_envelope(tire, load, camber, speed, models=(CONVERGED,)):
    """load moved MARGIN inside the load range of every model (solve arguments) at this camber and
    speed [N]; InputError naming the tire where these ranges leave no load between them."""
    lo = max(_model_range(tire, camber, speed, m)[0] for m in models) * (1 + MARGIN)
    hi = min(_model_range(tire, camber, speed, m)[1] for m in models) * (1 - MARGIN)
    if lo > hi:
        raise tc.InputError("tire", f"{tire.label}: no load lies inside the envelope of every model drawn at "
                            f"camber {camber / DEG:g} deg, V = {speed * 3.6:.0f} km/h ({lo:.0f} N > {hi:.0f} N)")
    return float(min(max(load, lo), hi))


def tire_name(tire, source=None):
    """The titles' name of the tire: its label (name @ p) from the tire file, or the file's name
    where the file names no tire (the template's "my tire")."""
    if source is not None and tire.name.strip().lower() in PLACEHOLDER_NAMES:
        return f"{Path(source).name} @ {tire.p / 1e6:.3g} MPa"
    return tire.label


def _check_axes(axes):
    if axes not in AXES:
        raise tc.InputError("axes", f"must be 'iso' or 'paper', got {axes!r}")
    return axes


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path, rect=None):
    fig.tight_layout(rect=rect)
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


def _kn(load):
    return f"{load / 1e3:.3g} kN"


def _operating_point(load, camber, speed_kmh):
    """The title's operating point."""
    return f"W = {_kn(load)}, camber {camber / DEG:g} deg, V = {speed_kmh:.0f} km/h"


def _side_name(s, x):
    """Side 1 (x < 0, ISO +Y: left) or 2 (x > 0, right): with camber the side the wheel leans to (side 1
    for camber > 0) is the longer (the paper's "front", Figs 8-11; ybar1 > ybar2 by (53) with the clamped
    ends, the junction's kinematic sides likewise, whose map's domain is the rectangle), the other the shorter."""
    side = 1 if x < 0 else 2
    where = f"side {side} ({'left, +Y' if side == 1 else 'right, -Y'})"
    if s.camber == 0:
        return where
    return f"{where}: lean side, longer" if (side == 1) == (s.camber > 0) else f"{where}: shorter"


def _belt_grid(patch, n):
    """(x, y) samples over the trapezoid (32): y = ybar(x) s, s in [-1, 1] [m]."""
    X, S = np.meshgrid(np.linspace(-patch.width / 2, patch.width / 2, n), np.linspace(-1, 1, n) * EDGE,
                       indexing="ij")
    return X, patch.ybar(X) * S


def _to_plot(axes, x, y):
    """Plot coordinates [mm] (horizontal, vertical) of paper points (x, y) [m]: ISO (X, Y) through
    tirecasadi.iso for axes="iso", the paper's (y, x) for axes="paper"."""
    if axes == "iso":
        X, Y = iso.iso_points(x, y)
        return X * 1e3, Y * 1e3
    x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
    return y * 1e3, x * 1e3


def _patch_axes(ax, s, axes="paper"):
    """A map in mm: patch outline (53), side labels, direction of travel (+y = +X), axis labels; in
    ISO axes (X forward to the right, Y left upwards: seen from above) or the paper's (y, x)."""
    p = s.patch
    b2 = p.width / 2
    xs = np.array([-b2, -b2, b2, b2, -b2])
    ys = np.array([-p.ybar1, p.ybar1, p.ybar2, -p.ybar2, -p.ybar1])
    h, v = _to_plot(axes, xs, ys)
    ax.plot(h, v, "k-", lw=1.5)
    hm, vm = 1.1 * float(np.max(np.abs(h))), float(np.max(np.abs(v)))
    ax.set_xlim(-hm, hm)
    ax.set_ylim(-1.45 * vm, 1.45 * vm)
    for x in (-b2, b2):
        _, vx = _to_plot(axes, x, 0.0)
        up = float(vx) > 0
        where = f"Y = {float(vx):+.0f} mm (x = {x * 1e3:+.0f} mm)" if axes == "iso" else f"x = {x * 1e3:+.0f} mm"
        ax.text(0, float(vx) + (0.06 if up else -0.06) * vm, f"{_side_name(s, x)}, {where}",
                ha="center", va="bottom" if up else "top", fontsize=8)
    ax.annotate("direction of travel", xy=(0.97 * hm, 1.3 * vm), xytext=(0.4 * hm, 1.3 * vm), va="center",
                arrowprops={"arrowstyle": "-|>", "color": "k"}, fontsize=8)
    if axes == "iso":
        ax.set_xlabel("X [mm], forward (ISO 8855; leading edge at +X)")
        ax.set_ylabel("Y [mm], left (ISO 8855)")
        ax.set_aspect("equal")
    else:
        ax.set_xlabel("circumferential y [mm] (trailing -ybar, leading +ybar)")
        ax.set_ylabel("widthwise x [mm] (x = -Y of ISO 8855)")


def fig8_load_deflection(tire, path, *, name=None, quick=False):
    """Fig 8: load W against the lean side's deflection delta_1, V = 0 and the high speed, cambers
    0, 1, 2 deg, loads from W_ref / 8 (or just above min_load) to 1.5 W_ref (module docstring)."""
    plt = _plt()
    op = operating_points(tire)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    data = {}
    speeds = (0.0, op.speed_high * 3.6)
    styles = dict(zip(speeds, ("-", "--")))
    for k, al in enumerate(op.cambers_fig8):
        color = f"C{k}"
        wmin = tc.min_load_both_shoulders(tire, al)
        for V in speeds:
            n = 6 if quick else 23
            loads = np.linspace(FIG8_LOAD_MIN * op.load, LOAD_SWEEP_MAX * op.load, n)
            b = tc.solve_many(tire, loads, al, V / 3.6)
            if not np.all(b.converged):     # an end outside the envelope (docs/model.md): just inside it
                lo, hi = _load_range(tire, al, V / 3.6)
                loads = np.linspace(max(loads[0], 1.001 * lo), min(loads[-1], 0.999 * hi), n)
                b = tc.solve_many(tire, loads, al, V / 3.6)
            ok = np.asarray(b.converged, bool)
            d = np.asarray(b.deflection, float)[ok]
            data[(round(al / DEG, 6), V)] = (loads[ok], d)
            ax.plot(d * 1e3, loads[ok] / 1e3, styles[V], color=color,
                    label=f"camber {al / DEG:g} deg, V = {V:.0f} km/h")
        W0, d0 = data[(round(al / DEG, 6), 0.0)]
        if wmin > W0[0]:       # the paper's remark: below this load the shorter side leaves the road
            dm = float(np.interp(wmin, W0, d0))
            ax.plot([dm * 1e3], [wmin / 1e3], "x", color=color, ms=9)
            ax.annotate(f"shorter side leaves the road\n(clamped ends) below {_kn(wmin)}", (dm * 1e3, wmin / 1e3),
                        textcoords="offset points", xytext=(10, -14), fontsize=7, color=color)
    ax.text(0.98, 0.02, LEAN_NOTE, transform=ax.transAxes, ha="right", va="bottom", fontsize=6.5, color="0.3")
    _finish_line_plot(fig, ax, path, "lean-side deflection $\\delta_1$ [mm]", "vertical load W [kN]",
                      f"Fig 8: load-deflection, {name or tire.label}", 7)
    return data


def _diverging_norm(values):
    """A colour norm centred on zero with symmetric limits +-M and its round ticks (TwoSlopeNorm(0, -M,
    M)): M the smallest n x step >= max |v| with step 1, 2, 2.5 or 5 x a power of ten and 2 <= n <= 6
    (5 to 13 ticks; the larger step where two give the same M)."""
    from matplotlib.colors import TwoSlopeNorm
    m = max(abs(float(np.nanmin(values))), abs(float(np.nanmax(values))), 1e-12)
    e = math.floor(math.log10(m))
    best = None
    for k in (e - 1, e, e + 1):
        for f in (1, 2, 2.5, 5):
            step = f * 10.0 ** k
            n = math.ceil(m / step * (1 - 1e-12))
            if 2 <= n <= 6 and (best is None or n * step <= best[0] * best[1] * (1 + 1e-12)):
                best = (n, step)
    n, step = best
    ticks = step * np.arange(-n, n + 1)
    return TwoSlopeNorm(vcenter=0.0, vmin=float(ticks[0]), vmax=float(ticks[-1])), ticks


def _membrane_map(fig, ax, s, Yk, Xk, Nk, norm, ticks):
    """Fig 9 as a map: N_y [kN/m] on the diverging scale centred on 0, round ticks; labelled contour
    lines over this map's own range; the 0 contour where N_y changes sign."""
    from matplotlib.ticker import MaxNLocator
    levels = np.linspace(norm.vmin, norm.vmax, 4 * (len(ticks) - 1) + 1)
    cs = ax.contourf(Yk, Xk, Nk, levels=levels, cmap="RdBu_r", norm=norm)
    lines = MaxNLocator(6).tick_values(np.nanmin(Nk), np.nanmax(Nk))
    lines = lines[(lines > np.nanmin(Nk)) & (lines < np.nanmax(Nk)) & (lines != 0)]
    if len(lines):
        ax.clabel(ax.contour(Yk, Xk, Nk, levels=lines, colors="w", linewidths=0.8), fmt="%g", fontsize=8)
    zero = []
    if np.nanmin(Nk) < 0 < np.nanmax(Nk):
        zero = ax.contour(Yk, Xk, Nk, levels=[0.0], colors="k", linewidths=1.5).allsegs[0]
        ax.plot([], [], "k-", lw=1.5, label="$N_y$ = 0")
        ax.legend(loc="lower right", fontsize=8)
    _patch_axes(ax, s, "paper")
    cb = fig.colorbar(cs, ax=ax, label="$N_y$ [kN/m] (red: tension, blue: compression)", format="%g")
    cb.set_ticks(ticks)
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
    ax.set_ylabel("x [mm] (side 1, left, at -b/2)")
    ax.set_zlabel("$N_y$ [kN/m]")
    ax.view_init(elev=25, azim=-125)
    ax.set_title("3-D distribution", fontsize=10)


def fig9_membrane_force(tire, path, load=None, camber=None, speed=0.0, *, name=None, quick=False):
    """Fig 9: N_y (39) over the contact belt (W_ref, 1 deg, V = 0: 4 kN on the default tire), map and
    3-D surface, of the consistent model (N_B from the free belt's moment, moment continuity) above
    the paper formulation's (N_B = h E_y sin(alpha)/a, (40)-(42) as printed), on one diverging scale."""
    plt = _plt()
    op = operating_points(tire)
    camber = op.camber_fig9 if camber is None else camber
    models = ({}, {"formulation": "paper"})
    if load is None:
        load = inside_envelope(tire, op.load, camber, speed, models)
    rows = []
    for form in ("consistent", "paper"):
        s = tc.solve(tire, load, camber, speed, formulation=form)
        X, Y = _belt_grid(s.patch, 41 if quick else 81)
        rows.append((form, s, X, Y, s.membrane_force_y(X, Y)))
    norm, ticks = _diverging_norm(np.concatenate([r[4].ravel() / 1e3 for r in rows]))
    fig = plt.figure(figsize=(12.5, 9.5))
    for k, (form, s, X, Y, N) in enumerate(rows):
        Yk, Xk, Nk = Y * 1e3, X * 1e3, N / 1e3
        ax = fig.add_subplot(2, 2, 2 * k + 1)
        zero = _membrane_map(fig, ax, s, Yk, Xk, Nk, norm, ticks)
        what = ("consistent: N_B b^3/12 = the free belt's moment M (23)" if form == "consistent"
                else "paper: N_B = h E_y sin(alpha)/a (40)-(42) as printed")
        ax.set_title(f"{what}\nblue: compressive ($N_y$ < 0)" + ("" if np.nanmin(Nk) < 0 else "; none here"),
                     fontsize=9)
        _membrane_surface(fig.add_subplot(2, 2, 2 * k + 2, projection="3d", computed_zorder=False), Yk, Xk, Nk,
                          norm, zero)
    fig.suptitle(f"Fig 9: circumferential membrane force $N_y$ (eq 39), {name or tire.label}\n"
                 f"{_operating_point(load, camber, speed * 3.6)}; {LEAN_NOTE}", fontsize=11)
    _save(fig, path)
    return {"x": rows[0][2], "y": rows[0][3], "N_y": rows[0][4], "N_y_paper": rows[1][4], "norm": norm,
            "ticks": ticks, "load": load, "camber": camber}


def _lines_point(tire, load, camber):
    """Figs 10, 11's load and camber: W_ref and the lines' camber inside both models' envelopes at both
    speeds (one load for both figures)."""
    op = operating_points(tire)
    camber = op.camber_lines if camber is None else camber
    if load is None:
        load = op.load
        for V in (op.speed_low, op.speed_high):
            load = inside_envelope(tire, load, camber, V, (CONVERGED, PAPER_SCHEME))
    return load, camber


def _pressure_lines(tire, speed_kmh, load, camber, n=401, model=None):
    """Eq (48) along y at the x of line_x(tire): {x: (y, unclipped q)} [m, Pa] and the solution, of the
    converged belt (model None) or of model's solve arguments (PAPER_SCHEME: the paper's scheme)."""
    return _pressure_lines_cached(tire, float(speed_kmh), float(load), float(camber), n,
                                  tuple(sorted((CONVERGED if model is None else model).items())))


@functools.lru_cache(maxsize=32)
def _pressure_lines_cached(tire, speed_kmh, load, camber, n, model):
    s = tc.solve(tire, load, camber, speed_kmh / 3.6, **dict(model))
    lines = {}
    for x in line_x(tire):
        y = float(s.patch.ybar(x)) * np.linspace(-1, 1, n) * EDGE
        lines[x] = (y, s.pressure(x, y, clip=False))
    return s, lines


def line_speeds_kmh(tire):
    """Figs 10, 11's speeds [km/h]: the low and the high one (10 and 60 km/h on the default tire)."""
    op = operating_points(tire)
    return op.speed_low * 3.6, op.speed_high * 3.6


def pressure_line_limits(tire, load=None, camber=None, speeds_kmh=None, n=401):
    """Common q-axis limits [kPa] of Figs 10, 11: every line's unclipped q of the converged belt and the
    reported q of the paper's scheme at both speeds, and 0."""
    load, camber = _lines_point(tire, load, camber)
    speeds_kmh = line_speeds_kmh(tire) if speeds_kmh is None else speeds_kmh
    q = np.concatenate([q for V in speeds_kmh for _, q in _pressure_lines(tire, V, load, camber, n)[1].values()]
                       + [np.maximum(q, 0) for V in speeds_kmh
                          for _, q in _pressure_lines(tire, V, load, camber, n, PAPER_SCHEME)[1].values()])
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


def fig_pressure_lines(tire, path, speed_kmh="low", load=None, camber=None, number=10, *, name=None, quick=False):
    """Figs 10, 11: reported pressure along y at x = -f b/2 (f of LINE_FRACTIONS: -15, -41.5 mm on the
    default tire) and the mirrored lines, at the low or high speed ("low", "high" or km/h); floating-up shaded."""
    plt = _plt()
    speeds = line_speeds_kmh(tire)
    speed_kmh = {"low": speeds[0], "high": speeds[1]}.get(speed_kmh, speed_kmh)
    load, camber = _lines_point(tire, load, camber)
    n = 201 if quick else 401
    s, lines = _pressure_lines(tire, speed_kmh, load, camber, n)
    fig, ax = plt.subplots(figsize=(7, 5.9))
    ax.axhline(0.0, color="k", lw=0.8)
    data = {}
    for k, (x, (y, q_model)) in enumerate(lines.items()):
        color, q = f"C{k}", np.maximum(q_model, 0.0)
        data[x] = (y, q)
        ax.plot(y * 1e3, q / 1e3, "-" if x < 0 else "--", color=color,
                label=f"x = {x * 1e3:+.1f} mm, {_side_name(s, x)}")
        _shade_lifted(ax, y * 1e3, q_model, color, f"x = {x * 1e3:+.1f} mm: lifted, model q < 0 (dotted)")
    _, paper = _pressure_lines(tire, speed_kmh, load, camber, n, model=PAPER_SCHEME)
    for k, (x, (y, q_model)) in enumerate(paper.items()):
        ax.plot(y * 1e3, np.maximum(q_model, 0.0) / 1e3, "-.", color=f"C{k}", lw=0.8, alpha=0.7,
                label="the paper's scheme (67)-(70), clamped ends, same lines" if k == 0 else None)
    ax.set_ylim(*pressure_line_limits(tire, load, camber, sorted({*speeds, speed_kmh}), n))
    ax.text(0.01, 0.99, LEAN_NOTE, transform=ax.transAxes, ha="left", va="top", fontsize=6.5, color="0.3")
    _finish_line_plot(fig, ax, path, "circumferential y = X [mm] (trailing -ybar, leading +ybar; travel +y)",
                      "contact pressure q [kPa] (reported: max(q, 0))",
                      f"Fig {number}: {name or tire.label}\n{_operating_point(load, camber, speed_kmh)}", 8,
                      loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    return data


def _thrust_panel(ax, x, curves, xlabel, title, note=None):
    """One camber-thrust panel (35): Q_x [N] of each labelled curve, axis from 0, own labels and title."""
    for label, q in curves.items():
        ax.plot(x, q, "o-", ms=4, label=label)
    ax.set_ylim(0, 1.1 * max(float(np.nanmax(q)) for q in curves.values()))
    ax.set_xlabel(xlabel)
    ax.set_ylabel("camber thrust $Q_x$ [N]")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    if len(curves) > 1:
        ax.legend(fontsize=8, loc="lower right")
    if note:
        ax.text(0.04, 0.95, note, transform=ax.transAxes, va="top", fontsize=8)


def fig_camber_thrust(tire, path, *, name=None, quick=False):
    """Camber thrust Q_x (35) against load (W_ref / 2 to 1.5 W_ref), camber (0 to 3 deg) and speed
    (0 to 0.4 V_max) (conclusion 2), axes from 0."""
    plt = _plt()
    op = operating_points(tire)
    fig, axs = plt.subplots(1, 3, figsize=(12, 4))
    al_lo, al_hi = op.cambers_fig8[1], op.cambers_fig8[2]
    lo = max(THRUST_LOAD_MIN * op.load, *(_load_range(tire, al, 0.0)[0] * (1 + MARGIN) for al in (al_lo, al_hi)))
    loads = np.linspace(lo, min(LOAD_SWEEP_MAX * op.load, _load_range(tire, al_hi, 0.0)[1] * (1 - MARGIN)),
                        4 if quick else 9)
    cambers = np.linspace(0.0, op.camber_sweep / DEG, 5 if quick else 13)
    speeds = np.linspace(0.0, op.speed_sweep * 3.6, 4 if quick else 9)
    w_cam = inside_envelope(tire, op.load, op.camber_sweep, 0.0)
    w_spd = op.load
    for V in (0.0, op.speed_sweep):
        w_spd = inside_envelope(tire, w_spd, al_hi, V)
    q_load = {round(al / DEG, 6): np.array([tc.solve(tire, W, al, 0.0).camber_thrust for W in loads])
              for al in (al_lo, al_hi)}
    q_cam = np.array([tc.solve(tire, w_cam, al * DEG, 0.0).camber_thrust for al in cambers])
    q_spd = np.array([tc.solve(tire, w_spd, al_hi, V / 3.6).camber_thrust for V in speeds])
    _thrust_panel(axs[0], loads / 1e3, {f"camber {al:g} deg": q for al, q in q_load.items()},
                  "vertical load W [kN]", "against load (V = 0)")
    per_deg = q_cam[1:] / cambers[1:]
    _thrust_panel(axs[1], cambers, {"": q_cam}, "camber [deg]", f"against camber (W = {_kn(w_cam)}, V = 0)",
                  f"$Q_x/\\alpha$ = {per_deg.min():.2f} ... {per_deg.max():.2f} N/deg")
    axs[1].set_xlim(0, None)
    _thrust_panel(axs[2], speeds, {"": q_spd}, "speed V [km/h]",
                  f"against speed (W = {_kn(w_spd)}, {al_hi / DEG:g} deg)",
                  f"{100 * (q_spd[-1] / q_spd[0] - 1):+.1f} % from {speeds[0]:.0f} to {speeds[-1]:.0f} km/h")
    fig.suptitle(f"Camber thrust $Q_x$ (eq 35), {name or tire.label}; towards the lean side (ISO +Fy for "
                 f"camber > 0, inclination < 0)")
    _save(fig, path)
    return {"loads": loads, "q_load": q_load, "cambers": cambers, "q_camber": q_cam,
            "speeds": speeds, "q_speed": q_spd}


def fig_pressure_map(tire, path, load=None, camber=None, speed=None, *, axes="iso", name=None, quick=False):
    """Reported pressure (48) over the patch (53), the floating-up region hatched, at W_ref, 2 deg and
    the low speed (4 kN, 10 km/h on the default tire): in ISO 8855 axes seen from above (axes="iso",
    X forward, Y left, through tirecasadi.iso) or the paper's (axes="paper": y along, x across)."""
    plt = _plt()
    from matplotlib.patches import Patch as Swatch
    _check_axes(axes)
    op = operating_points(tire)
    camber = op.camber_lines if camber is None else camber
    speed = op.speed_low if speed is None else speed
    if load is None:
        load = inside_envelope(tire, op.load, camber, speed)
    s = tc.solve(tire, load, camber, speed, **CONVERGED)
    lf = s.lifted
    if axes == "iso":
        X, Y = iso.iso_points(lf.x, lf.y)
        Q = s.pressure_iso(X, Y)
        H, V = X * 1e3, Y * 1e3
        data = {"X": X, "Y": Y}
    else:
        Q = s.pressure(lf.x, lf.y)
        H, V = lf.y * 1e3, lf.x * 1e3
        data = {"x": lf.x, "y": lf.y}
    fig, ax = plt.subplots(figsize=(7.4, 6.4))
    cs = ax.contourf(H, V, Q / 1e3, levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="contact pressure q [kPa] (reported: max(q, 0))", shrink=0.9)
    if lf.mask.any():
        with plt.rc_context({"hatch.color": "r"}):
            ax.contourf(H, V, lf.mask.astype(float), levels=[0.5, 1.5], colors="none", hatches=["xxx"])
        ax.contour(H, V, lf.mask.astype(float), levels=[0.5], colors="r", linewidths=1.2)
        ax.legend(handles=[Swatch(facecolor="none", edgecolor="r", hatch="xxx",
                                  label=f"lifted: the belt leaves the road, {lf.area * 1e4:.2f} cm$^2$")],
                  loc="lower left", fontsize=7.5, borderaxespad=0.3)
    _patch_axes(ax, s, axes)
    view = ("ISO 8855 axes seen from above: X forward, Y left, Z up" if axes == "iso"
            else "the paper's axes: y along (travel +y), x across (side 1 at -b/2)")
    ax.set_title(f"pressure map, {name or tire.label}\n{_operating_point(load, camber, speed * 3.6)} "
                 f"(ISO inclination {-camber / DEG:g} deg)\n{view}", fontsize=9)
    fig.text(0.01, 0.01, f"{LEAN_NOTE}.\nThe converged contact belt: weak form on the basis {s.basis}, "
             f"tensionless tread, {s.ends} ends.", fontsize=6.5, color="0.3")
    _save(fig, path, rect=(0, 0.04, 1, 1))
    return {**data, "q": Q, "lifted": lf.mask, "load": load, "camber": camber, "speed": speed, "axes": axes}


FIGURES = {
    "fig8_load_deflection.png": fig8_load_deflection,
    "fig9_membrane_force.png": fig9_membrane_force,
    "fig10_pressure_V10.png": functools.partial(fig_pressure_lines, speed_kmh="low", number=10),
    "fig11_pressure_V60.png": functools.partial(fig_pressure_lines, speed_kmh="high", number=11),
    "camber_thrust.png": fig_camber_thrust,
    "pressure_map.png": fig_pressure_map,
}
# the files' names are the paper's (V10, V60): Figs 10 and 11 are at the tire's low and high speed


def write_all(out: Path, tire=None, *, axes="iso", name=None, source=None, quick=False) -> list[Path]:
    """Every figure of FIGURES into the folder out; the paths written.  axes: the pressure map's
    ("iso" or "paper"); name: the titles' tire name (default tire_name(tire, source), source the tire
    file); quick: fewer samples along the sweeps and grids (tests)."""
    _check_axes(axes)
    tire = tire or tc.load_tire()
    name = name or tire_name(tire, source)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for fname, fn in FIGURES.items():
        kw = {"axes": axes} if "axes" in inspect.signature(fn).parameters else {}
        fn(tire, out / fname, name=name, quick=quick, **kw)
        paths.append(out / fname)
    return paths
