"""The `tirecasadi` command line, run through a subprocess, including its error paths."""
import csv
import json
import math
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import tirecasadi as tc
from tirecasadi import layout

EXE = [sys.executable, "-m", "tirecasadi.cli"]


def run(*args, cwd=None):
    return subprocess.run(EXE + list(args), capture_output=True, text=True, cwd=cwd, timeout=600)


def test_console_script_installed():
    script = Path(sys.executable).parent / "tirecasadi"
    assert script.exists() or shutil.which("tirecasadi")


def test_solve_units_and_files(tmp_path):
    j, c = tmp_path / "s.json", tmp_path / "s.csv"
    r = run("solve", "--load", "4 kN", "--camber", "2 deg", "--speed", "60 km/h", "--json", str(j), "--csv", str(c))
    assert r.returncode == 0, r.stderr
    assert "camber thrust Q_x" in r.stdout and "theta0" in r.stdout
    doc = json.loads(j.read_text())
    ref = tc.solve(tc.load_tire(), 4000.0, math.radians(2.0), 60 / 3.6)
    assert doc["theta0_rad"] == pytest.approx(ref.theta0, rel=1e-12)     # units parsed to SI
    assert doc["load_N"] == 4000.0 and doc["speed_m_s"] == pytest.approx(60 / 3.6)
    grid = doc["pressure_grid"]
    assert len(grid["pressure_Pa"]) == 41 and max(max(r_) for r_ in grid["pressure_Pa"]) > 1e5
    rows = [ln for ln in c.read_text().splitlines() if not ln.startswith("#")]
    data = list(csv.DictReader(rows))
    assert len(data) == 41 * 41 and float(max(data, key=lambda d: float(d["pressure_Pa"]))["pressure_Pa"]) > 1e5
    assert "# camber_thrust_N" in c.read_text()


def test_bare_numbers_are_si():
    a = run("solve", "--load", "4000", "--camber", "0.0349066", "--speed", "16.6667")
    b = run("solve", "--load", "4 kN", "--camber", "2 deg", "--speed", "60 km/h")
    assert a.returncode == 0 and b.returncode == 0
    line = lambda out: [ln for ln in out.splitlines() if "theta0" in ln][0]  # noqa: E731
    assert line(a.stdout) == line(b.stdout)


def test_sweep(tmp_path):
    out = tmp_path / "sweep.csv"
    r = run("sweep", "--load", "0.3kN:6kN:2.85kN", "--camber", "0deg:2deg:2deg", "--speed", "0:60km/h:60km/h",
            "--out", str(out))
    assert r.returncode == 5, r.stderr            # some points failed (EXIT_PARTIAL); their rows say why
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 3 * 2 * 2
    bad = [row for row in rows if row["converged"] != "True"]
    # 0.3 kN at 2 deg is below the envelope's minimum load (tc.min_load, ~450 N there): a row with the reason
    assert bad and all("too small for the camber" in row["error"] for row in bad)
    assert all(float(row["load_N"]) == 300.0 and float(row["camber_rad"]) > 0 for row in bad)
    assert "points converged" in r.stdout           # the summary line
    assert "\r" not in r.stderr and "#" not in r.stderr   # stderr is not a terminal: no progress bar


def test_tire_show(tmp_path):
    r = run("tire", "show")
    assert r.returncode == 0 and "K_r0" in r.stdout and "N/m^2" in r.stdout and "source:" in r.stdout


@pytest.mark.parametrize("args, text", [
    (["solve", "--load", "4 parsecs"], "--load"),
    (["solve", "--load", "4 furlongz"], "--load"),
    (["solve", "--load", "-4 kN"], "load"),
    (["solve", "--load", "4 kN", "--camber", "20 deg"], "camber"),
    (["solve", "--load", "4 kN", "--speed", "900 km/h"], "speed"),
    (["solve", "--load", "0.3 kN", "--camber", "2 deg"], "too small for camber"),
    (["solve", "--load", "4 kN", "--tire", "/nonexistent.toml"], "no tire file"),
    (["sweep", "--load", "1kN:6kN:-1kN", "--out", "x.csv"], "step"),
    (["sweep", "--load", "4kN", "--max-points", "-5", "--out", "x.csv"], "--max-points"),
    (["sweep", "--load", "4kN", "--max-points", "0", "--out", "x.csv"], "--max-points"),
    (["tire", "show", "/nonexistent.toml"], "no tire file"),
    (["solve"], "--load"),
])
def test_errors_are_one_line(args, text, tmp_path):
    r = run(*args, cwd=tmp_path)
    assert r.returncode != 0
    err = r.stderr.strip().splitlines()
    assert "Traceback" not in r.stderr
    assert text in r.stderr, r.stderr
    assert err[0].startswith("tirecasadi: error:")
    assert len(err) == 1


def test_bad_tire_file_names_key(tmp_path):
    p = tmp_path / "t.toml"
    p.write_text("[geometry]\na = { value = -1.0, unit = \"m\" }\n")
    r = run("solve", "--load", "4 kN", "--tire", str(p))
    assert r.returncode == 2 and "geometry" in r.stderr and len(r.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args,needle", [
    (["solve", "--load", "4 kN", "--camber", "2 percent"], "not an angle"),
    (["solve", "--load", "kN"], "needs a number"),
    (["solve", "--load", "4 kN)"], "cannot read"),
    (["solve", "--load", "1e400"], "not a finite number"),
    (["sweep", "--load", "1:12000:1e-300", "--out", "/dev/null"], "more than the limit"),
    (["sweep", "--load", "1e308:1e309:1", "--out", "/dev/null"], "not a finite number"),
    (["sweep", "--load", "1kN:6kN:1kN", "--camber", "0:2deg:0.001deg", "--speed", "0:60km/h:0.01km/h",
      "--out", "/dev/null"], "more than the limit"),
])
def test_malformed_quantities_are_one_line_errors(args, needle):
    """Issue 10, item 5: exit 2 and one line naming the option, never 'internal error'."""
    r = run(*args)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert needle in r.stderr and "internal error" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_sweep_above_the_speed_limit_writes_error_rows(tmp_path):
    """A (camber, speed) whose whole load sweep is refused (speed above V_max) is a row per point
    with the reason, on the batched backend as on the others; the exit code says so."""
    for backend in ("compiled", "casadi"):
        out = tmp_path / f"s_{backend}.csv"
        r = run("sweep", "--load", "3kN:4kN:1kN", "--speed", "0:300km/h:300km/h", "--out", str(out),
                "--backend", backend, "--quiet")
        rows = list(csv.DictReader(out.open()))
        assert r.returncode == 5 and len(rows) == 4
        assert [row["converged"] for row in rows] == ["True", "True", "False", "False"]
        assert all("speed" in row["error"] for row in rows[2:])


def test_ctrl_c_stops_a_long_sweep_promptly(tmp_path):
    """SIGINT during a long batched sweep: exit 130 within a few seconds (solve_many works in
    chunks of whole blocks, and Python handles the signal between them)."""
    import signal
    import subprocess
    import sys
    import time
    p = subprocess.Popen([sys.executable, "-m", "tirecasadi.cli", "sweep", "--load", "1kN:6kN:0.01N",
                          "--out", str(tmp_path / "big.csv"), "--quiet", "--max-points", "1000000"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         # a shell's background job (nohup ... &) ignores SIGINT, and a child inherits
                         # SIG_IGN (Python then installs no handler): the user's Ctrl-C is the default
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(4.0)
    t0 = time.time()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=30)
    assert p.returncode == 130 and "interrupted" in err
    assert time.time() - t0 < 5.0
    # nothing half-written (issue 19): the rows so far are in big.csv.partial, and it says so
    assert not (tmp_path / "big.csv").exists() and (tmp_path / "big.csv.partial").exists()
    assert "big.csv.partial" in err



# ------------------------------------------------------------------ issue 11, items 5 (CLI) and 6
def _all_parsers(parser):
    """(name, parser) of the parser and every subcommand's parser."""
    import argparse
    out = [(parser.prog, parser)]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                out += _all_parsers(sub)
    return out


def test_every_option_and_subcommand_has_help():
    import argparse
    from tirecasadi.cli import build_parser
    parsers = _all_parsers(build_parser())
    assert {name for name, _ in parsers} >= {"tirecasadi", "tirecasadi solve", "tirecasadi sweep",
                                              "tirecasadi figures", "tirecasadi tire", "tirecasadi tire show"}
    for name, parser in parsers:
        assert parser.description, name
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                helps = {a.dest: a.help for a in action._choices_actions}
                assert set(helps) == set(action.choices) and all(helps.values()), (name, helps)
            else:
                assert action.help and action.help != argparse.SUPPRESS, (name, action.option_strings)


@pytest.mark.parametrize("command, needles", [
    ([], ["solve", "sweep", "figures", "tire", "--version", "kN", "deg", "km/h", "141"]),
    (["solve"], ["'4 kN'", "a bare number is N", "a bare number is rad", "a bare number is m/s", "default 0",
                 "Pa", "-2deg", "x = -b/2", "default: the built-in 175SR14", "consistent (default)",
                 "compiled (default)"]),
    (["sweep"], ["start:stop:step", "a bare number is N", "a bare number is rad", "a bare number is m/s",
                 "default 1000000", "-2deg:2deg:1deg", "clipped_load_fraction", "'-'", "terminal"]),
    (["figures"], ["DIR", "PNG", "mm", "km/h", "default: the built-in 175SR14"]),
    (["tire"], ["show", "TOML"]),
    (["tire", "show"], ["N/m^2", "default: the built-in 175SR14"]),
])
def test_help_states_units_and_defaults(command, needles):
    r = run(*command, "--help")
    assert r.returncode == 0 and r.stderr == ""
    text = " ".join(r.stdout.split())           # argparse wraps the lines
    for needle in needles:
        assert needle in text, (command, needle)


def test_version():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"tirecasadi {tc.__version__}"


def test_negative_values_are_joined_to_their_option():
    from tirecasadi.cli import join_negative_values
    assert join_negative_values(["solve", "--camber", "-2deg", "--load", "4kN"]) == \
        ["solve", "--camber=-2deg", "--load", "4kN"]
    assert join_negative_values(["--camber", "-2 deg"]) == ["--camber=-2 deg"]
    assert join_negative_values(["--camber", "-.5", "--speed", "-1:2:1"]) == ["--camber=-.5", "--speed=-1:2:1"]
    assert join_negative_values(["--camber", "-h"]) == ["--camber", "-h"]             # an option stays one
    assert join_negative_values(["--quiet", "--load", "4kN"]) == ["--quiet", "--load", "4kN"]
    assert join_negative_values(["--camber=-2deg"]) == ["--camber=-2deg"]


def _solve_json(tmp_path, *args):
    j = tmp_path / f"s{len(list(tmp_path.iterdir()))}.json"
    r = run("solve", "--load", "4 kN", *args, "--json", str(j))
    assert r.returncode == 0, r.stderr
    return json.loads(j.read_text())


def test_negative_camber_is_the_mirror(tmp_path):
    """--camber -2deg and --camber "-2 deg" (argparse would take '-2deg' for an option): the
    solution at +2 deg mirrored in x (docs/model.md: negative camber mirrors the solution)."""
    plus = _solve_json(tmp_path, "--camber", "2deg")
    for text in ("-2deg", "-2 deg", "-0.03490658503988659"):
        minus = _solve_json(tmp_path, "--camber", text)
        assert minus["camber_rad"] == pytest.approx(-math.radians(2.0), rel=1e-12)
        assert minus["theta0_rad"] == pytest.approx(plus["theta0_rad"], rel=1e-9)
        # the default junction ends: omega = 0, the camber thrust towards the lean, the sides swapped
        assert plus["omega2_rad"] == 0 == minus["omega2_rad"]
        assert plus["camber_thrust_N"] > 0 > minus["camber_thrust_N"]
        assert minus["camber_thrust_N"] == pytest.approx(-plus["camber_thrust_N"], rel=1e-8)
        assert minus["ybar1_m"] == pytest.approx(plus["ybar2_m"], rel=1e-9)     # side 1 <-> side 2
        assert minus["peak_pressure_Pa"] == pytest.approx(plus["peak_pressure_Pa"], rel=1e-8)


def test_negative_camber_range_in_a_sweep(tmp_path):
    out = tmp_path / "s.csv"
    r = run("sweep", "--load", "4kN", "--camber", "-2deg:2deg:2deg", "--out", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open()))
    assert [round(math.degrees(float(row["camber_rad"])), 9) for row in rows] == [-2.0, 0.0, 2.0]
    assert float(rows[0]["camber_thrust_N"]) == pytest.approx(-float(rows[2]["camber_thrust_N"]), rel=1e-8)
    assert float(rows[0]["theta0_rad"]) == pytest.approx(float(rows[2]["theta0_rad"]), rel=1e-9)


@pytest.mark.parametrize("args", [
    ["tire", "show"],
    ["solve", "--load", "4 kN"],
    ["sweep", "--load", "2kN:6kN:2N", "--out", "-"],
])
def test_closed_pipe_exits_quietly(args, tmp_path):
    """The reader is gone before the first write (the read end is closed at once): EPIPE on
    the first flush; exit 141 (128 + SIGPIPE), nothing on stderr."""
    p = subprocess.Popen(EXE + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    p.stdout.close()
    err = p.stderr.read()
    p.wait(timeout=120)
    assert p.returncode == 141 and err == "", (p.returncode, err)


@pytest.mark.parametrize("command", [
    "tire show",
    "solve --load 4kN",
    "sweep --load 2kN:6kN:2N --out -",
])
def test_pipe_into_head_has_no_traceback(command, tmp_path):
    exe = shlex.join(EXE)
    r = subprocess.run(["bash", "-c", f"set -o pipefail; {exe} {command} | head -c 10"],
                       capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert len(r.stdout) == 10 and r.returncode in (0, 141), (r.returncode, r.stderr)
    assert r.stderr == "", r.stderr


def test_sweep_to_stdout(tmp_path):
    r = run("sweep", "--load", "3kN:4kN:1kN", "--out", "-", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(r.stdout.splitlines()))
    assert len(rows) == 2 and all(row["converged"] == "True" for row in rows)
    assert "points converged" in r.stderr and "written to stdout" in r.stderr and "\r" not in r.stderr


class _Stream:
    def __init__(self, tty):
        self.tty, self.text = tty, ""

    def isatty(self):
        return self.tty

    def write(self, s):
        self.text += s

    def flush(self):
        pass


def test_progress_bar_only_on_a_terminal():
    from tirecasadi.cli import Progress
    for tty in (False, True):
        s = _Stream(tty)
        bar = Progress(10, stream=s, interval=0.0)
        for _ in range(10):
            bar.advance()
        bar.close()
        if tty:
            assert s.text.count("\r") == 11 and "10/10" in s.text and "ETA 0:00" in s.text
            assert "elapsed" in s.text and s.text.endswith("\n") and "ETA ?" in s.text   # ? before the first point
        else:
            assert s.text == ""
    s = _Stream(True)
    bar = Progress(10, stream=s, enabled=False)       # --quiet
    bar.advance(10)
    bar.close()
    assert s.text == ""


def test_progress_bar_on_a_pty(tmp_path):
    """With stderr a terminal the sweep draws the bar (carriage returns, elapsed, ETA); without
    one (test_sweep) there is none."""
    import os
    import pty
    import select
    master, slave = pty.openpty()
    p = subprocess.Popen(EXE + ["sweep", "--load", "2kN:6kN:4N", "--out", str(tmp_path / "s.csv")],
                         stdout=subprocess.PIPE, stderr=slave, text=True)
    os.close(slave)
    chunks = []
    while True:
        ready, _, _ = select.select([master], [], [], 1.0)
        if ready:
            try:
                data = os.read(master, 65536)
            except OSError:     # EIO: the child closed the terminal
                break
            if not data:
                break
            chunks.append(data)
        elif p.poll() is not None:
            break
    os.close(master)
    out, _ = p.communicate(timeout=120)
    err = b"".join(chunks).decode()
    assert p.returncode == 0, err
    assert "\r[" in err and "1001/1001" in err and "elapsed" in err and "ETA" in err
    assert "points converged" in out


def test_solve_json_is_compact_with_provenance(tmp_path):
    import hashlib
    import numpy as np
    j = tmp_path / "s.json"
    r = run("solve", "--load", "4 kN", "--camber", "1 deg", "--json", str(j))
    assert r.returncode == 0, r.stderr
    text = j.read_text()
    doc = json.loads(text)
    lines = text.splitlines()
    assert len(lines) == len(doc) + 2                   # one top-level key a line, arrays on it
    assert not any(ln.strip().rstrip(",").lstrip("-").replace(".", "", 1).isdigit() for ln in lines)
    assert ", " not in lines[-2] and ": " not in lines[-2].split(": ", 1)[1]   # compact separators
    assert doc["tirecasadi_version"] == tc.__version__
    tire = tc.load_tire()
    assert doc["tire_name"] == tire.label and doc["tire_file"] is None
    assert doc["tire_parameters_sha256"] == hashlib.sha256(np.asarray(tire.vector(), "<f8").tobytes()).hexdigest()[:16]
    assert len(doc["tire_parameters_sha256"]) == 16
    assert doc["units"] == "SI"
    assert doc["frame"].startswith("paper") and "x = -b/2" in doc["frame"] and "y along" in doc["frame"]
    assert doc["readings"] == layout.READINGS["consistent"]
    assert doc["readings"]["torque_ends"] == 2 and doc["readings"]["end_condition"] == "continuity"
    assert len(doc["pressure_grid"]["pressure_Pa"]) == 41


def test_solve_json_hash_names_the_tire_file(tmp_path):
    src = Path(tc.__file__).parent / "data" / "175SR14.toml"
    p = tmp_path / "t.toml"
    p.write_text(src.read_text().replace('value = 0.18e6', 'value = 0.2e6', 1))
    if p.read_text() == src.read_text():
        pytest.skip("the default tire file has no 'value = 0.18e6' to change")
    a = _solve_json(tmp_path)
    b = _solve_json(tmp_path, "--tire", str(p))
    assert b["tire_file"] == str(p) and a["tire_parameters_sha256"] != b["tire_parameters_sha256"]


def test_compiled_sweep_fills_every_column(tmp_path):
    """The batched (compiled) sweep fills every column of a converged point, with the values
    of the point-by-point (casadi) sweep: peak pressure and clipped load fraction to round-off,
    the lifted area to the grid's edge row (Solution.lifted counts the edge s = +-1 in or out
    by rounding)."""
    from tirecasadi.cli import SWEEP_FIELDS
    assert "clipped_load_fraction" in SWEEP_FIELDS
    tables = {}
    for backend in ("compiled", "casadi"):
        out = tmp_path / f"{backend}.csv"
        r = run("sweep", "--load", "1kN:5.5kN:1.5kN", "--camber", "0deg:4deg:4deg", "--speed", "0:60km/h:60km/h",
                "--out", str(out), "--backend", backend, "--basis", "paper", "--quiet")
        assert r.returncode == 5, r.stderr      # 1 kN at 4 deg is below the envelope
        tables[backend] = list(csv.DictReader(out.open()))
    comp, ref = tables["compiled"], tables["casadi"]
    assert [row["converged"] for row in comp] == [row["converged"] for row in ref]
    ok = [i for i, row in enumerate(comp) if row["converged"] == "True"]
    assert len(ok) >= 12
    lifted = 0
    for i in ok:
        a, b = comp[i], ref[i]
        for f in SWEEP_FIELDS:
            if f != "error":
                assert a[f] != "", (i, f)
        assert a["error"] == ""
        for f in ("theta0_rad", "deflection_m", "ybar1_m", "peak_pressure_Pa", "clipped_load_fraction"):
            assert float(a[f]) == pytest.approx(float(b[f]), rel=1e-8), (i, f)
        assert float(a["lifted_area_m2"]) == pytest.approx(float(b["lifted_area_m2"]), rel=2e-2, abs=1e-7), i
        assert float(a["clipped_load_fraction"]) >= 1.0 - 1e-4
        lifted += float(a["lifted_area_m2"]) > 0
    assert lifted >= 3       # the comparison covers points that float up


@pytest.mark.parametrize("load, camber, speed, formulation", [
    (4000.0, 2.0, 0.0, "consistent"), (5500.0, 2.0, 0.0, "consistent"), (2500.0, -1.0, 60.0, "consistent"),
    (3000.0, 0.0, 30.0, "consistent"), (4000.0, 1.5, 60.0, "paper")])
def test_grid_stats_is_solution_grid(load, camber, speed, formulation):
    """GridStats (the batched sweep's peak pressure and lifted area) reproduces q on the grid
    of Solution.lifted (its edges taken just inside the patch), by interpolation from the
    Chebyshev nodes, and on the whole grid when the check fails."""
    import warnings
    import numpy as np
    from tirecasadi.pressure_grid import PressureGrid as GridStats
    tire = tc.load_tire()
    al, V = math.radians(camber), speed / 3.6
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tc.PressureMapWarning)
        sol = tc.solve(tire, load, al, V, formulation=formulation, basis="paper")
    gs = GridStats(tire, formulation)
    args = (load, al, V, sol.z)
    (gpeak, garea), Q = gs.evaluate(*args)
    assert gs.full_grid_points == 0
    lf = sol.lifted
    S = np.linspace(-1, 1, GridStats.N) * (1 - 1e-13)
    Y = sol.patch.ybar(lf.x) * S[None, :]
    ref = sol.pressure(lf.x, Y, clip=False)
    # interpolation of a polynomial from its Chebyshev nodes: exact to round-off (~1e-13)
    assert np.max(np.abs(Q - ref)) <= 1e-9 * np.max(np.abs(ref))
    assert gpeak == pytest.approx(float(np.max(np.maximum(ref, 0))), rel=1e-9)
    interior = lf.mask[:, 1:-1]
    assert np.array_equal(Q[:, 1:-1] < 0, interior)
    # the grid's lifted area against its own trapezoidal sum over ref's sign (the edges taken inside)
    dA = np.outer(gs.wx * sol.patch.ybar(gs.xs), gs.ws)
    assert garea == pytest.approx(float(np.sum(dA * (ref < 0))), rel=1e-12, abs=1e-12)
    # the sweep's (GridStats called) and the Solution's peak and area come from the solution itself
    # (tc_pressure_extrema, tests/test_pressure_extrema.py): the peak at least the grid's and within
    # its spacing's reach (q_xx h^2 / 2 with h = b / 200: ~1e-4), the area within the grid
    # trapezoid's error on an indicator (O(h) at the boundary of the lifted part: ~2 %)
    peak, area = gs(*args)
    assert (peak, area) == (sol.peak_pressure, lf.area)
    assert gpeak * (1 - 1e-12) <= peak <= gpeak * (1 + 1e-3)
    assert area == pytest.approx(garea, rel=2e-2, abs=1e-7)
    full = GridStats(tire, formulation, check_tol=-1.0)      # the check fails: the whole grid
    Q2 = full.evaluate(*args)[1]
    assert full.full_grid_points == 1
    close = np.abs(Q - Q2) <= 1e-9 * np.max(np.abs(ref))
    assert close[:, 1:-1].all()                         # the edges: as close, or out by rounding (0)
    assert (close | (Q2 == 0))[:, [0, -1]].all()
    peak2, area2 = full(*args)
    assert peak2 == pytest.approx(peak, rel=1e-9)
    assert area2 == pytest.approx(area, rel=2e-2, abs=1e-7)   # edge cells in or out by rounding


def test_tire_init_and_calibrate(tmp_path):
    """Issue 11, item 4: init writes a loadable template; calibrate fits it to measurements with
    units and writes the fitted tire, which then meets them (its own solve, from the file)."""
    f, out = tmp_path / "mine.toml", tmp_path / "fit.toml"
    r = run("tire", "init", str(f), "--name", "mine")
    assert r.returncode == 0 and tc.load_tire(f).vector() == tc.load_tire().vector()
    assert run("tire", "init", str(f)).returncode == 2                        # exists: no overwrite
    r = run("tire", "calibrate", str(f), "--load", "3.5 kN", "--vertical-stiffness", "185 N/mm",
            "--contact-length", "113 mm", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "vertical_stiffness" in r.stdout and "%" in r.stdout
    t = tc.load_tire(out)
    s = tc.solve(t, 3500.0)
    assert 3500.0 / s.deflection == pytest.approx(185e3, rel=2e-3) and 2 * s.patch.c == pytest.approx(0.113, rel=2e-3)
    assert t.name == "mine"


def test_bare_load_is_noted_once():
    """A bare number for --load is SI (N) and the CLI says so on stderr, once; with a unit, silence."""
    r = run("solve", "--load", "4000")
    assert r.returncode == 0 and r.stderr.count("read as 4000 N") == 1
    r = run("sweep", "--load", "3000:4000:1000", "--out", "-", "--quiet")
    assert r.stderr.count("is read as") == 1
    r = run("solve", "--load", "4 kN")
    assert "read as" not in r.stderr


def test_solve_and_sweep_on_the_converged_belt(tmp_path):
    """--basis NX,NY [--foundation F] solves the converged contact belt in `solve` and `sweep` (the
    sweep batched in C); the JSON names the scheme; the sweep's columns are tc.solve's."""
    import json
    import math

    import tirecasadi as tc
    out = tmp_path / "s.json"
    r = run("solve", "--load", "4kN", "--camber", "2deg", "--speed", "10km/h", "--basis", "8,3", "--json", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert doc["basis"] == [8, 3] and doc["foundation"] == "tensionless"
    assert min(min(row) for row in doc["pressure_grid"]["pressure_Pa"]) >= 0.0
    csv_out = tmp_path / "s.csv"
    r = run("sweep", "--load", "3kN:4kN:1kN", "--camber", "2deg", "--speed", "10km/h", "--basis", "8,3",
            "--foundation", "bilateral", "--out", str(csv_out), "--quiet")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(csv_out.open()))
    s = tc.solve(tc.load_tire(), 4000.0, math.radians(2), 10 / 3.6, basis=(8, 3), foundation="bilateral")
    row = rows[1]
    assert float(row["omega1_m"]) == pytest.approx(s.omega1, rel=1e-12)
    assert float(row["peak_pressure_Pa"]) == pytest.approx(s.peak_pressure, rel=1e-12)
    assert float(row["lifted_area_m2"]) == pytest.approx(s.lifted.area, rel=1e-12, abs=1e-15)
    r = run("solve", "--load", "4kN", "--basis", "8,3", "--backend", "casadi")
    assert r.returncode == 2 and "backend" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_solve_writes_all_outputs_or_none(tmp_path):
    """--json and --csv together: one that cannot be written leaves neither (issue 19: the JSON was
    written, exit 4, as if it had worked), and no temporary file behind."""
    ok = tmp_path / "ok.json"
    r = run("solve", "--load", "4kN", "--basis", "paper", "--json", str(ok), "--csv", str(tmp_path / "no" / "x.csv"))
    assert r.returncode == 4 and "cannot write output" in r.stderr
    assert not ok.exists() and list(tmp_path.iterdir()) == []
    r = run("solve", "--load", "4kN", "--basis", "paper", "--json", str(ok), "--csv", str(tmp_path / "x.csv"))
    assert r.returncode == 0 and ok.exists() and (tmp_path / "x.csv").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ok.json", "x.csv"]


def test_readings_are_options_from_the_schema(tmp_path):
    """Every reading of layout.READING_CHOICES is an option of solve and sweep (--torque-ends,
    --end-condition): the solve takes it (its JSON's readings and theta0 are tc.solve's with it), the
    text names it, a bad choice is refused with the choices."""
    out = tmp_path / "s.json"
    r = run("solve", "--load", "4000", "--camber", "2deg", "--basis", "paper", "--torque-ends", "1",
            "--end-condition", "slope", "--json", str(out))
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    sol = tc.solve(tc.load_tire(), 4000.0, math.radians(2), 0.0, basis="paper", torque_ends=1, end_condition="slope")
    assert doc["readings"] == sol.readings == layout.readings("consistent", {"torque_ends": 1, "end_condition": "slope"})
    assert "torque_ends 1, end_condition slope" in r.stdout
    for name, _, choices, _, _ in layout.READING_CHOICES:
        h = run("sweep", "--help").stdout
        assert "--" + name.replace("_", "-") in h
    bad = run("solve", "--load", "4000", "--end-condition", "free")
    assert bad.returncode == 2 and "continuity" in bad.stderr
