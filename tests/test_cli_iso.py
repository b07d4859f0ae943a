"""The command line's ISO outputs, --inclination, --frame, '-' as standard output, and the smaller
surprises of issue 20 (a bare angle's hint, --tire in errors, python -m tirecasadi, a closed pipe
under the demo, dir(tc), a missing HOME)."""
import csv
import io
import json
import math
import os
import subprocess
import sys

import pytest

import tirecasadi as tc
from tirecasadi import cli, iso, layout

EXE = [sys.executable, "-m", "tirecasadi.cli"]
ISO_COLS = [cli.column("iso_" + k, u) for k, u in iso.UNITS.items()]


def run(*args, env=None, cwd=None):
    return subprocess.run(EXE + list(args), capture_output=True, text=True, timeout=600, env=env, cwd=cwd)


def test_the_camber_limit_is_the_schemas():
    assert cli.CAMBER_LIMIT == layout.CAMBER_MAX


def test_solve_json_to_stdout_carries_the_iso_view():
    r = run("solve", "--load", "4kN", "--inclination=-2deg", "--speed", "30km/h", "--basis", "paper", "--json", "-")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)                           # stdout is the JSON alone: the summary went to stderr
    assert "Fy" in r.stderr and "theta0" in r.stderr
    ref = tc.solve(tc.load_tire(), 4000.0, speed=30 / 3.6, inclination=math.radians(-2), basis="paper").iso
    assert doc["camber_rad"] == pytest.approx(math.radians(2), rel=1e-15)      # gamma = -alpha
    for k in ("Fz", "Fy", "Mx", "My", "contact_length", "contact_width", "contact_area"):
        col = cli.column("iso_" + k, iso.UNITS[k])
        assert doc[col] == pytest.approx(getattr(ref, k), rel=1e-12), col
    assert doc["iso_center_of_pressure_x_m"] == pytest.approx(ref.center_of_pressure[0], rel=1e-12)
    assert doc["iso_center_of_pressure_y_m"] == pytest.approx(ref.center_of_pressure[1], rel=1e-12)
    assert set(doc["pressure_grid"]) == {"x_m", "y_m", "pressure_Pa", "lifted"}


def test_inclination_is_minus_the_camber():
    a = run("solve", "--load", "3kN", "--camber", "1.5deg", "--basis", "paper")
    b = run("solve", "--load", "3kN", "--inclination=-1.5deg", "--basis", "paper")
    assert a.returncode == 0 and b.returncode == 0
    body = lambda out: out.splitlines()[1:]      # noqa: E731 (the title line names both angles alike)
    assert body(a.stdout) == body(b.stdout)
    both = run("solve", "--load", "3kN", "--camber", "1deg", "--inclination", "1deg")
    assert both.returncode == 2 and "--inclination" in both.stderr and "Traceback" not in both.stderr


def test_frame_iso_leads_and_rotates_the_grid():
    r = run("solve", "--load", "4kN", "--camber", "2deg", "--basis", "paper", "--frame", "iso", "--csv", "-")
    assert r.returncode == 0, r.stderr
    assert r.stderr.index("ISO 8855") < r.stderr.index("paper's frame")
    lines = [ln for ln in r.stdout.splitlines() if not ln.startswith("#")]
    rows = list(csv.DictReader(io.StringIO("\n".join(lines))))
    assert set(rows[0]) == {"X_m", "Y_m", "pressure_Pa", "lifted"}
    sol = tc.solve(tc.load_tire(), 4000.0, math.radians(2), basis="paper")
    # a grid point's pressure is the paper map's at (x, y) = (-Y, X) (tirecasadi.iso)
    for row in rows[::97]:
        X, Y, q = float(row["X_m"]), float(row["Y_m"]), float(row["pressure_Pa"])
        x, y = iso.paper_points(X, Y)
        # (the CSV's 7 digits may put an edge point just outside the patch: pulled in by 1e-6)
        assert float(sol.pressure(x * (1 - 1e-6), y * (1 - 1e-6))) == pytest.approx(q, rel=1e-4, abs=1.0)


def test_sweep_csv_has_the_iso_columns_on_every_backend(tmp_path):
    for backend in ("compiled", "casadi"):
        out = tmp_path / f"{backend}.csv"
        r = run("sweep", "--load", "3kN:4kN:1kN", "--inclination=-2deg:2deg:4deg", "--basis", "paper",
                "--backend", backend, "--out", str(out))
        assert r.returncode == 0, r.stderr
        rows = list(csv.DictReader(out.open()))
        assert len(rows) == 4 and all(c in rows[0] for c in ISO_COLS)
        for row in rows:
            sol = tc.solve(tc.load_tire(), float(row["load_N"]), float(row["camber_rad"]), basis="paper")
            assert float(row["iso_inclination_rad"]) == pytest.approx(-sol.camber, abs=1e-15)
            assert float(row["iso_Mx_Nm"]) == pytest.approx(sol.iso.Mx, rel=1e-9)
            assert float(row["iso_Fy_N"]) == pytest.approx(sol.iso.Fy, rel=1e-9)


def test_dash_is_stdout_for_every_file_option(tmp_path):
    r = run("tire", "init", "-")
    assert r.returncode == 0 and "[geometry]" in r.stdout.lower() or "a =" in r.stdout, r.stderr
    assert not (tmp_path / "-").exists() and not os.path.exists("-")
    two = run("solve", "--load", "4kN", "--basis", "paper", "--json", "-", "--csv", "-")
    assert two.returncode == 2 and "only one output" in two.stderr


def test_bare_angle_gets_a_hint():
    r = run("solve", "--load", "4kN", "--camber", "2", "--basis", "paper")
    assert r.returncode == 2 and "read as 2 rad" in r.stderr and "deg" in r.stderr
    r = run("solve", "--load", "4kN", "--camber", "0.02", "--basis", "paper")
    assert r.returncode == 0 and "--camber 0.02 is read as 0.02 rad" in r.stderr


def test_a_missing_tire_file_names_the_option(tmp_path):
    r = run("solve", "--load", "4kN", "--tire", str(tmp_path / "nothere.toml"))
    assert r.returncode == 2 and r.stderr.startswith("tirecasadi: error: --tire:")


def test_sweep_reasons_are_plain_words(tmp_path):
    out = tmp_path / "s.csv"
    run("sweep", "--load", "1kN", "--camber", "3deg", "--basis", "paper", "--out", str(out))
    reason = list(csv.DictReader(out.open()))[0]["error"]
    assert "SIDE_RATIO_MIN" not in reason and "%" in reason and "min_load" in reason


def test_python_m_tirecasadi_is_the_cli():
    r = subprocess.run([sys.executable, "-m", "tirecasadi", "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == f"tirecasadi {tc.__version__}"


def test_demo_into_a_closed_pipe_is_quiet():
    p = subprocess.Popen([sys.executable, "-m", "tirecasadi.demo"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.readline()
    p.stdout.close()                       # the reader goes away (`| head -1`)
    err = p.stderr.read().decode()
    assert p.wait(timeout=600) == cli.EXIT_PIPE and "Traceback" not in err


def test_lazy_names_are_in_dir():
    assert {"calibrate", "CalibrationResult", "tire_from_tir"} <= set(dir(tc))


def test_a_missing_home_is_not_made(tmp_path):
    """With HOME at a missing directory a new tire's table stays in memory: nothing is created and
    the build's note says where the table went."""
    home = tmp_path / "missing"
    env = {k: v for k, v in os.environ.items() if k not in ("TIRECASADI_CACHE", "XDG_CACHE_HOME")}
    env["HOME"] = str(home)
    code = ("import tirecasadi as tc, tirecasadi.condensed as c; c.PROGRESS_AFTER = 0.0; "
            "t = tc.load_tire().replace(b=0.1213); print(tc.solve(t, 3000.0, basis='paper').theta0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    assert not home.exists()
    assert "kept in memory only" in r.stderr
