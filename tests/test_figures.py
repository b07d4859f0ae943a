"""`tirecasadi figures` writes PNGs that decode and carry data, for the default tire and tires of one's
own; the drawn figures show the conclusions, the ISO map is the transform of the paper's, Fig 9's scale
is centred.  The figures are drawn with quick=True (fewer samples) to keep the file near 60 s."""
import functools

import numpy as np
import pytest
from matplotlib import image
from matplotlib.colors import TwoSlopeNorm

import tirecasadi as tc
from tirecasadi import cli, figures, iso

DEFAULT = tc.load_tire()
# two tires of one's own: a narrower belt, and a stiffer tire at a higher pressure (its 4 kN lay below
# the paper formulation's envelope: the hard-coded loads made `figures --tire` fail on it)
TIRES = {"default": DEFAULT,
         "narrow": DEFAULT.replace(name="narrow test", b=0.10),
         "stiff": DEFAULT.replace(name="stiff test", p=2.5e5, K_r0=9e5, K_m=1.2e9, D_x=8.0)}


@pytest.fixture(scope="module", params=list(TIRES))
def drawn(request, tmp_path_factory):
    """write_all in process (quick), keeping each Figure and each figure's data (by file name)."""
    tire = TIRES[request.param]
    out = tmp_path_factory.mktemp(f"drawn_{request.param}")
    figs, data, save = {}, {}, figures._save
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(figures, "_save", lambda fig, path, *a, **k: (figs.__setitem__(path.name, fig),
                                                                  save(fig, path, *a, **k)))
        for name, fn in list(figures.FIGURES.items()):
            @functools.wraps(fn)
            def keep(tire, path, *a, _fn=fn, **k):
                data[path.name] = _fn(tire, path, *a, **k)
                return data[path.name]
            mp.setitem(figures.FIGURES, name, keep)
        paths = figures.write_all(out, tire, quick=True)
    return tire, out, paths, figs, data


def _texts(fig):
    """Every text drawn on a figure: titles, labels, annotations, legend entries."""
    from matplotlib.text import Text
    return " | ".join(t.get_text() for t in fig.findobj(Text))


def test_every_figure_is_drawn_for_the_tire(drawn):
    tire, out, paths, figs, _ = drawn
    assert paths == [out / name for name in figures.FIGURES]
    assert sorted(p.name for p in out.iterdir()) == sorted(figures.FIGURES)
    assert set(figs) == set(figures.FIGURES)     # each file drawn by its own figure
    for p in paths:
        img = image.imread(p)                    # decodes the PNG
        assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 400, p.name
        gray = img[..., :3].mean(axis=2)
        assert gray.std() > 0.05 and (gray < 0.5).mean() > 0.005, p.name   # drawn content, lines, labels
    for name, fig in figs.items():               # the titles name the tire; "front" is gone
        text = _texts(fig)
        assert tire.label in text, name
        assert "front" not in text.replace('"front"', ""), name


def test_operating_points_follow_the_tires_envelope():
    op = figures.operating_points(DEFAULT)       # the paper's values on the default tire
    assert (op.load, op.speed_low * 3.6, op.speed_high * 3.6, op.speed_sweep * 3.6) == pytest.approx(
        (4000.0, 10.0, 60.0, 80.0))
    assert (op.camber_fig9, op.camber_lines, op.camber_sweep) == pytest.approx(np.radians([1.0, 2.0, 3.0]))
    assert figures.line_x(DEFAULT) == (-0.015, -0.0415, 0.015, 0.0415)
    for tire in TIRES.values():
        op = figures.operating_points(tire)
        w_max = tc.load_range(tire, 0.0, 0.0)[1]
        assert op.load == pytest.approx(w_max / 3, rel=0.05)       # W_max / 3, two significant figures
        assert op.speed_high <= tc.speed_max(tire)
        assert all(abs(x) < tire.b / 2 for x in figures.line_x(tire))
    assert figures.operating_points(TIRES["stiff"]).load > 6000.0   # not the default's 4 kN
    assert figures.line_x(TIRES["narrow"]) == (-0.0125, -0.0346, 0.0125, 0.0346)


def test_figure_data(drawn):
    tire, data = drawn[0], drawn[4]
    d8 = data["fig8_load_deflection.png"]
    assert len(d8) == 6
    for (al, V), (W, delta) in d8.items():
        assert len(W) == 6 and np.all(np.diff(delta) > 0)   # deflection grows with load on every curve
    d10 = data["fig10_pressure_V10.png"]
    assert set(d10) == set(figures.line_x(tire))
    assert all(np.max(q) > 1e5 for _, q in d10.values())
    d9 = data["fig9_membrane_force.png"]
    # N_B from the free belt's moment (consistent) and (40)-(42) with (41)'s h E_y (paper) both leave
    # the contact belt in tension at 1 deg (docs/results.md, conclusion 5); side 1 is the lower
    for N in (d9["N_y"], d9["N_y_paper"]):
        assert np.nanmin(N) > 0 and np.nanmin(N[d9["x"] < 0]) < np.nanmin(N[d9["x"] > 0])
    dm = data["pressure_map.png"]
    assert dm["axes"] == "iso" and set(dm) >= {"X", "Y", "q"}   # the map's default: ISO axes


def test_fig9_diverging_scale_centred_on_zero_with_round_ticks(drawn):
    fig = drawn[3]["fig9_membrane_force.png"]
    maps = [a for a in fig.axes if a.name == "rectilinear" and a.collections and a.get_xlabel()]
    assert len(maps) == 2                        # the consistent model above the paper formulation
    norm = maps[0].collections[0].norm
    assert isinstance(norm, TwoSlopeNorm) and norm.vcenter == 0.0
    assert norm.vmin == -norm.vmax and norm.vmax > 0      # symmetric limits: 0 in the middle
    assert norm(0.0) == pytest.approx(0.5)
    assert maps[1].collections[0].norm is norm   # one scale for both
    assert maps[0].collections[0].get_cmap().name == "RdBu_r"
    bars = [a for a in fig.axes if a.get_ylabel().startswith("$N_y$ [kN/m]")]
    assert len(bars) == 2
    for bar in bars:
        ticks = np.asarray(bar.get_yticks())
        assert ticks.min() == pytest.approx(norm.vmin) and ticks.max() == pytest.approx(norm.vmax)
        assert 0.0 in ticks
        step = np.diff(ticks)[0]                 # round: 1, 2, 2.5 or 5 x a power of ten
        mant = step / 10 ** np.floor(np.log10(step))
        assert any(np.isclose(mant, m) for m in (1, 2, 2.5, 5)) and np.allclose(ticks / step, np.round(ticks / step))
    assert any(a.name == "3d" for a in fig.axes)
    assert "kN/m" in _texts(fig)


def test_diverging_norm_is_centred_for_any_sign():
    for vals in ([28.3, 37.8], [-105.6, 84.5], [-3.0, -1.0], [0.0, 1e-9]):
        norm, ticks = figures._diverging_norm(np.array(vals))
        assert norm.vcenter == 0.0 and norm.vmin == -norm.vmax and norm(0.0) == 0.5
        assert norm.vmin <= min(vals) and max(vals) <= norm.vmax
        assert ticks[0] == norm.vmin and ticks[-1] == norm.vmax and 0.0 in ticks
    assert list(figures._diverging_norm(np.array([-105.6, 84.5]))[1]) == list(range(-120, 121, 20))
    assert list(figures._diverging_norm(np.array([28.3, 37.8]))[1]) == [-40, -20, 0, 20, 40]


def test_fig10_fig11_share_limits_and_show_sides_and_lift(drawn):
    tire, figs = drawn[0], drawn[3]
    a10, a11 = (figs[n].axes[0] for n in ("fig10_pressure_V10.png", "fig11_pressure_V60.png"))
    assert a10.get_ylim() == a11.get_ylim()
    lo, hi = a10.get_ylim()
    load, camber = figures._lines_point(tire, None, None)
    for V in figures.line_speeds_kmh(tire):     # limits hold both speeds' model q, and 0
        q = np.concatenate([q for _, q in figures._pressure_lines(tire, V, load, camber, 201)[1].values()])
        assert lo <= min(0.0, q.min() / 1e3) and q.max() / 1e3 <= hi
    x1, x2 = (x for x in figures.line_x(tire)[1::2])
    for ax, V in zip((a10, a11), figures.line_speeds_kmh(tire)):
        assert tire.label in ax.get_title() and f"V = {V:.0f} km/h" in ax.get_title()
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert any(f"{x1 * 1e3:+.1f}" in t and "side 1 (left, +Y): lean side, longer" in t for t in legend)
        assert any(f"{x2 * 1e3:+.1f}" in t and "side 2 (right, -Y): shorter" in t for t in legend)
        assert any(len(l.get_ydata()) == 2 and np.all(np.asarray(l.get_ydata()) == 0) for l in ax.get_lines())
        assert "lean side: the side the wheel leans to" in _texts(ax.figure)


def test_fig10_draws_the_papers_scheme_beside_the_converged_belt(tmp_path):
    """The dash-dotted lines are the paper's scheme (67)-(70), not the converged belt a second time."""
    load, camber = figures._lines_point(DEFAULT, None, None)
    _, conv = figures._pressure_lines(DEFAULT, 10.0, load, camber, 201)
    s, paper = figures._pressure_lines(DEFAULT, 10.0, load, camber, 201, figures.PAPER_SCHEME)
    assert s.basis is None and s.ends == "clamped"
    assert max(np.max(np.abs(np.maximum(paper[x][1], 0) - np.maximum(conv[x][1], 0))) for x in conv) > 5e4


def test_fig10_shades_where_the_model_q_is_negative(drawn, tmp_path):
    tire, figs = drawn[0], drawn[3]
    load, camber = figures._lines_point(tire, None, None)
    s, lines = figures._pressure_lines(tire, figures.line_speeds_kmh(tire)[0], load, camber, 201)
    lifted = {x: q < 0 for x, (_, q) in lines.items()}
    spans = figs["fig10_pressure_V10.png"].axes[0].patches      # one axvspan per lifted y-range
    assert len(spans) == sum(len(figures._runs(m)) for m in lifted.values())
    for x, (y, q) in drawn[4]["fig10_pressure_V10.png"].items():   # the reported pressure is the clipped one
        assert np.all(q >= 0) and np.array_equal(q[~lifted[x]], lines[x][1][~lifted[x]])


def test_runs_finds_every_range():
    assert figures._runs(np.array([1, 1, 0, 0, 1, 0, 1], bool)) == [(0, 2), (4, 5), (6, 7)]
    assert figures._runs(np.zeros(4, bool)) == []


def test_pressure_map_iso_by_default_marks_travel_sides_and_lift(drawn):
    tire, figs = drawn[0], drawn[3]
    fig = figs["pressure_map.png"]
    ax = fig.axes[0]
    text = _texts(fig)
    assert "side 1 (left, +Y): lean side, longer" in text and "side 2 (right, -Y): shorter" in text
    assert "forward" in ax.get_xlabel() and "left" in ax.get_ylabel() and "seen from above" in ax.get_title()
    arrow = [a for a in ax.texts if a.get_text() == "direction of travel"][0]
    assert arrow.arrow_patch is not None
    assert arrow.xy[0] > arrow.xyann[0]          # points to +X (+y), the leading edge (docs/model.md)
    left = [t for t in ax.texts if t.get_text().startswith("side 1")][0]
    assert left.get_position()[1] > 0            # camber > 0: side 1 (x = -b/2) is ISO +Y, drawn on top
    op = figures.operating_points(tire)
    s = tc.solve(tire, figures.inside_envelope(tire, op.load, op.camber_lines, op.speed_low), op.camber_lines,
                 op.speed_low, **figures.CONVERGED)
    assert bool(s.lifted) == ("lifted" in text)


def test_iso_map_is_the_transform_of_the_paper_map(tmp_path):
    di = figures.fig_pressure_map(DEFAULT, tmp_path / "iso.png", quick=True)
    dp = figures.fig_pressure_map(DEFAULT, tmp_path / "paper.png", axes="paper", quick=True)
    assert di["axes"] == "iso" and dp["axes"] == "paper" and di["load"] == dp["load"]
    s = tc.solve(DEFAULT, di["load"], di["camber"], di["speed"], **figures.CONVERGED)
    # the same grid point by point: ISO (X, Y) is the paper's (x, y) through tirecasadi.iso
    x, y = iso.paper_points(di["X"], di["Y"])
    np.testing.assert_array_equal(x, dp["x"])
    np.testing.assert_array_equal(y, dp["y"])
    np.testing.assert_array_equal(di["q"], dp["q"])
    # at a few points off the centre line: the pressure at ISO (X, Y) is the paper's q at (x, y) = (-Y, X)
    i, j = np.array([20, 60, 150, 180]), np.array([30, 90, 170, 50])
    X, Y = di["X"][i, j], di["Y"][i, j]
    assert np.all(np.abs(Y) > 1e-3) and np.all(np.abs(X) > 1e-3)
    np.testing.assert_allclose(di["q"][i, j], s.pressure(-Y, X), rtol=1e-12)
    assert not np.allclose(di["q"][i, j], s.pressure(Y, X))     # the map is not symmetric in Y at 2 deg
    with pytest.raises(tc.InputError, match="^axes"):
        figures.fig_pressure_map(DEFAULT, tmp_path / "bad.png", axes="sae")


def test_camber_thrust_panels_labelled_and_from_zero(drawn):
    fig = drawn[3]["camber_thrust.png"]
    axs = [a for a in fig.axes if a.get_xlabel()]
    assert len(axs) == 3
    assert len({a.get_xlabel() for a in axs}) == 3 and len({a.get_title() for a in axs}) == 3
    for ax in axs:
        assert "[N]" in ax.get_ylabel() and ax.get_ylim()[0] == 0
        top = max(np.nanmax(l.get_ydata()) for l in ax.get_lines())
        assert top <= ax.get_ylim()[1] < 2 * top   # the data fill the axis, none cut off


def test_cli_figures_for_a_tire_file_of_ones_own(tmp_path, monkeypatch, capsys):
    """`tirecasadi figures --tire FILE --axes paper` hands the file's tire, the axes and the file to
    write_all (which the drawn fixture runs for the tires), whose titles then carry the file's name where
    the file names no tire (the template's "my tire"); a bad --axes is one line and exit 2."""
    path = tmp_path / "mytire.toml"
    path.write_text(tc.tire_template().replace('value = 0.12, unit = "m"', 'value = 0.14, unit = "m"', 1))
    seen, write_all = {}, figures.write_all
    monkeypatch.setattr(figures, "write_all", lambda out, tire, **kw: seen.update(kw, out=out, tire=tire) or [])
    assert cli.main(["figures", "--out", str(tmp_path / "f"), "--tire", str(path), "--axes", "paper"]) == 0
    assert seen["axes"] == "paper" and seen["tire"].b == 0.14 and seen["source"] == str(path)
    assert figures.tire_name(seen["tire"], seen["source"]) == "mytire.toml @ 0.18 MPa"
    assert figures.tire_name(TIRES["narrow"], "x.toml") == "narrow test @ 0.18 MPa"
    assert cli.main(["figures", "--out", str(tmp_path / "f")]) == 0
    assert seen["axes"] == "iso" and seen["source"] is None
    capsys.readouterr()
    assert cli.main(["figures", "--out", str(tmp_path / "g"), "--axes", "sae"]) == 2
    err = capsys.readouterr().err
    assert "--axes" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    with pytest.raises(tc.InputError, match="^axes"):
        write_all(tmp_path / "h", axes="sae")
