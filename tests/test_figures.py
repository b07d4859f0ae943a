"""`tirecasadi figures` writes PNGs that decode and carry data."""
import subprocess
import sys

import numpy as np
import pytest
from matplotlib import image

from tirecasadi import figures


@pytest.fixture(scope="module")
def figdir(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs")
    r = subprocess.run([sys.executable, "-m", "tirecasadi.cli", "figures", "--out", str(out)],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    return out


@pytest.mark.parametrize("name", list(figures.FIGURES))
def test_png_decodes_and_is_not_blank(figdir, name):
    img = image.imread(figdir / name)            # decodes the PNG
    assert img.ndim == 3 and img.shape[0] > 300 and img.shape[1] > 400
    gray = img[..., :3].mean(axis=2)
    assert gray.std() > 0.05                     # drawn content, not an empty canvas
    assert (gray < 0.5).mean() > 0.005           # lines/labels present


def test_figure_data(tmp_path):
    import tirecasadi as tc
    tire = tc.load_tire()
    d8 = figures.fig8_load_deflection(tire, tmp_path / "f8.png")
    for (al, V), (W, delta) in d8.items():
        assert np.all(np.diff(delta) > 0)        # deflection grows with load on every curve
    d10 = figures.fig_pressure_lines(tire, tmp_path / "f10.png", 10.0)
    assert set(d10) == {-0.015, -0.0415, 0.015, 0.0415}
    assert all(np.max(q) > 1e5 for _, q in d10.values())
    d9 = figures.fig9_membrane_force(tire, tmp_path / "f9.png")
    assert np.nanmin(d9["N_y"]) < 0 < np.nanmax(d9["N_y"])   # compressive region visible
