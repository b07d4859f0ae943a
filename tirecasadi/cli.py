"""The `tirecasadi` command line: solve, sweep, figures, tire show / init / calibrate / fit / from-tir.

Quantities with units are parsed by pint at this edge only ("4 kN", "2 deg",
"60 km/h"); a bare number is SI.  Every error is one line on stderr and a
non-zero exit (2: bad input, 3: unconverged solve, 4: I/O, 5: a sweep in which some points
failed (each has an error row with its reason), 130: interrupted), never a traceback.  A reader
that closes the pipe early (``tirecasadi tire show | head -1``) ends the command quietly with
exit 141 (128 + SIGPIPE, as a command killed by the signal).
"""
from __future__ import annotations

import argparse
import contextlib
import csv
import hashlib
import io
import json
import math
import os
import re
import sys
import time
from pathlib import Path

import numpy as np

from . import layout
from ._version import __version__

EXIT_INPUT, EXIT_SOLVE, EXIT_IO, EXIT_PARTIAL, EXIT_PIPE = 2, 3, 4, 5, 141
MAX_POINTS = 1_000_000          # a sweep's default point limit (--max-points raises it)
_NUMBER = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*[^\s\d.eE+-]")


class CLIError(Exception):
    def __init__(self, message: str, code: int = EXIT_INPUT):
        super().__init__(message)
        self.code = code


# ------------------------------------------------------------------ units

_NOTES: list = []         # notes for stderr after a command that ran (the bare-number load)


CAMBER_LIMIT = layout.CAMBER_MAX    # rad (6 deg)


def quantity(text: str, what: str) -> float:
    """Parse "4 kN" / "2 deg" / "60 km/h" (or a bare SI number) into SI: a number and a unit of
    the right dimension (for the camber an angle unit: "2 percent" is not an angle)."""
    text = str(text).strip()
    try:
        v = float(text)
    except ValueError:
        v = None
    if v is not None:
        if not math.isfinite(v):
            raise CLIError(f"--{what}: {text!r} is not a finite number")
        if what == "load" and v != 0 and not _NOTES:
            _NOTES.append(f"tirecasadi: note: --load {text} is read as {v:g} N (SI); give a unit "
                          f"(e.g. '{text} kN') to say what you mean")
        if what in ("camber", "inclination") and v != 0:
            hint = (f"--{what} {text} is read as {v:g} rad = {math.degrees(v):.4g} deg (SI); give a unit "
                    f"(e.g. '{text} deg') to say what you mean")
            if abs(v) > CAMBER_LIMIT:        # a bare number in degrees, surely: say so in the error
                raise CLIError(f"{hint}; |{what}| must be <= {math.degrees(CAMBER_LIMIT):.3g} deg")
            if hint not in _NOTES:
                _NOTES.append("tirecasadi: note: " + hint)
        return v
    if not _NUMBER.match(text):
        raise CLIError(f"--{what}: {text!r} needs a number before its unit (e.g. 4 kN, 2 deg, 60 km/h)")
    from . import inputs, units
    try:
        q = units.registry().Quantity(text)
    except Exception as e:  # noqa: BLE001 - pint raises many kinds for malformed text
        raise CLIError(f"--{what}: cannot read {text!r} as a quantity ({type(e).__name__})") from None
    if not hasattr(q, "to"):
        raise CLIError(f"--{what}: {text!r} has no unit")
    try:
        out = float(inputs.si(what, q))     # the API's own check of the dimension (and of angles)
    except inputs.InputError as e:
        raise CLIError(f"--{what}: {text!r}: {str(e).split(': ', 1)[1]}") from None
    if not math.isfinite(out):
        raise CLIError(f"--{what}: {text!r} is not finite in SI")
    return out


def _positive_int(text: str) -> int:
    """An integer >= 1 (argparse type: its error names the option)."""
    import argparse
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1, got {n}")
    return n


def value_range(text: str, what: str, max_points: int = MAX_POINTS) -> list[float]:
    """"start:stop:step" (inclusive of stop) or a single value, each part with units; at most
    max_points values."""
    parts = str(text).split(":")
    if len(parts) == 1:
        return [quantity(parts[0], what)]
    if len(parts) != 3:
        raise CLIError(f"--{what}: a range is start:stop:step, got {text!r}")
    a, b, s = (quantity(p, what) for p in parts)
    if not s > 0:
        raise CLIError(f"--{what}: step must be > 0 in {text!r}")
    if b < a:
        raise CLIError(f"--{what}: stop < start in {text!r}")
    count = (b - a) / s + 1
    if not math.isfinite(count) or count > max_points:
        raise CLIError(f"--{what}: {text!r} has {count:.3g} values, more than the limit {max_points} "
                       "(--max-points raises it)")
    n = int(math.floor((b - a) / s + 1e-9)) + 1
    return [a + k * s for k in range(n)]


# ------------------------------------------------------------------ commands
def _tire(path, option="--tire"):
    """The tire of a tire-file option (its errors name the option, not load_tire's argument)."""
    import tirecasadi as tc
    try:
        return tc.load_tire(path)
    except tc.InputError as e:
        if e.argument == "path":
            raise CLIError(f"{option}: {str(e).split(': ', 1)[1]}") from None
        raise


def pressure_grid(sol, nx: int = 41, ns: int = 41):
    """Pressure on a grid over the patch: x uniform across, y = ybar(x) s, s uniform."""
    xs = np.linspace(-sol.patch.width / 2, sol.patch.width / 2, nx)
    ss = np.linspace(-1, 1, ns)
    X, S = np.meshgrid(xs, ss, indexing="ij")
    Y = sol.patch.ybar(X) * S
    return X, Y, sol.pressure(X, Y), sol.pressure(X, Y, clip=False) < 0


# an SI unit's column suffix (the tables' names: theta0_rad, omega1_m, camber_thrust_N, ...)
_SUFFIX = {"1": "", "rad": "_rad", "m": "_m", "N": "_N", "m/s": "_m_s", "N m": "_Nm", "N/rad": "_N_per_rad",
           "Pa": "_Pa", "m^2": "_m2"}


def column(name: str, unit: str) -> str:
    """The table column of an output with its SI unit (load_N, theta0_rad, zeta_m, buckling_ratio)."""
    return name + _SUFFIX[unit]


def _report_columns():
    """(column, name) of the report's scalars (layout REPORT without the coefficients a_k), the schema's."""
    import tirecasadi as tc
    return [(column(k, dict(tc.layout.REPORT)[k]), k) for k in tc.Batch.FIELDS if k in dict(tc.layout.REPORT)]


def scalars(sol) -> dict:
    """A solution's scalars by column: the operating point and the report from the schema (layout OP,
    REPORT), then the run's and the map's."""
    import tirecasadi as tc
    out = {column(k, u): getattr(sol, k) for k, u, _ in tc.layout.OP}
    out.update(formulation=sol.formulation, backend=sol.backend, converged=sol.converged,
               residual_norm=sol.residual_norm, iterations=sol.iterations,
               basis="paper" if sol.basis is None else list(sol.basis), foundation=sol.foundation, ends=sol.ends)
    rep = sol.report
    out.update({col: rep[k] for col, k in _report_columns()})
    out.update({"coefficients_SI": np.asarray(sol.coefficients, float).tolist(), "width_m": sol.patch.width,
                "patch_area_m2": sol.patch.area, "peak_pressure_Pa": sol.peak_pressure,
                "lifted_area_m2": sol.lifted.area, "clipped_load_fraction": sol.clipped_load_fraction,
                "lifted_fraction": sol.lifted.fraction})
    out.update(iso_columns(sol.iso))
    return out


def iso_columns(v, i=None) -> dict:
    """The ISO 8855 view's columns (iso_Fz_N, iso_Fy_N, iso_Mx_Nm, ..., iso_center_of_pressure_x_m),
    from tirecasadi.iso's fields and units: of a Solution's view, or of point i of a Batch's."""
    from . import iso
    vals = iso.flat(v)
    return {column("iso_" + k, u): float(vals[k] if i is None else vals[k][i]) for k, u in iso.UNITS.items()}


SUMMARY = [("theta0", "theta0_rad", "rad", 1.0, ".5f"), ("deflection delta", "deflection_m", "mm", 1e3, ".3f"),
           ("half length ybar1 (side 1)", "ybar1_m", "mm", 1e3, ".2f"),
           ("half length ybar2 (side 2)", "ybar2_m", "mm", 1e3, ".2f"),
           ("taper beta", "beta_rad", "deg", 180 / math.pi, ".3f"),
           ("omega1", "omega1_m", "mm", 1e3, ".4f"), ("omega2", "omega2_rad", "mrad", 1e3, ".3f"),
           ("camber thrust Q_x", "camber_thrust_N", "N", 1.0, ".3f"),
           ("cornering stiffness (brush)", "cornering_stiffness_N_per_rad", "N/deg", math.pi / 180, ".1f"),
           ("peak pressure", "peak_pressure_Pa", "kPa", 1e-3, ".1f"),
           ("lifted area", "lifted_area_m2", "cm^2", 1e4, ".2f"),
           ("-N_y / N_cr (max)", "buckling_ratio", "", 1.0, ".3f"),
           ("load carried by the clipped map / W", "clipped_load_fraction", "", 1.0, ".4f"),
           ("Newton iterations", "iterations", "", 1, "d"), ("residual norm", "residual_norm", "", 1.0, ".2e")]
# the ISO 8855 / TYDEX-W view (X forward, Y left, Z up; tirecasadi/iso.py): forces and moments of
# the road on the tire from the pressure, the patch
SUMMARY_ISO = [("Fz", "iso_Fz_N", "N", 1.0, ".1f"), ("Fy", "iso_Fy_N", "N", 1.0, ".3f"),
               ("Mx (overturning)", "iso_Mx_Nm", "N m", 1.0, ".4f"), ("My", "iso_My_Nm", "N m", 1.0, ".4f"),
               ("inclination gamma", "iso_inclination_rad", "deg", 180 / math.pi, ".4g"),
               ("contact length (along X)", "iso_contact_length_m", "mm", 1e3, ".2f"),
               ("contact width (along Y)", "iso_contact_width_m", "mm", 1e3, ".2f"),
               ("contact area", "iso_contact_area_m2", "cm^2", 1e4, ".2f"),
               ("centre of pressure X", "iso_center_of_pressure_x_m", "mm", 1e3, ".3f"),
               ("centre of pressure Y", "iso_center_of_pressure_y_m", "mm", 1e3, ".3f")]


FRAME = ("paper: x across the belt (side 1 at x = -b/2, the longer side for camber > 0), y along the "
         "direction of travel (leading edge at y = +ybar), z the belt's inward normal (towards the hub); "
         "ISO 8855: X = y, Y = -x, Z = z, camber gamma_ISO = -alpha (docs/model.md, Conventions and signs)")


def tire_hash(tire) -> str:
    """The first 16 hex digits of the sha256 of the tire's parameter vector (little-endian float64)."""
    return hashlib.sha256(np.asarray(tire.vector(), "<f8").tobytes()).hexdigest()[:16]


def provenance(tire, tire_file) -> dict:
    """What produced an output file: the version, the tire (name, file, parameter hash), frame, units."""
    return {"tirecasadi_version": __version__, "tire_name": tire.label,
            "tire_file": None if tire_file is None else str(tire_file),
            "tire_parameters_sha256": tire_hash(tire), "frame": FRAME, "units": "SI"}


def compact_json(doc: dict) -> str:
    """One top-level key per line, each value (arrays included) compact on its line."""
    return "{\n" + ",\n".join(f"{json.dumps(k)}: {json.dumps(v, separators=(',', ':'))}"
                               for k, v in doc.items()) + "\n}\n"


def _camber_of(args, ranged=False):
    """The paper's camber from --camber or the ISO inclination --inclination (gamma = -alpha), one
    value or (ranged) a list."""
    inc, cam = getattr(args, "inclination", None), "0" if args.camber is None else args.camber
    if inc is None:
        return value_range(cam, "camber", args.max_points) if ranged else quantity(cam, "camber")
    if args.camber is not None:
        raise CLIError("--inclination: give the paper's --camber or the ISO --inclination, not both")
    if ranged:
        return [-g for g in value_range(inc, "inclination", args.max_points)]
    return -quantity(inc, "inclination")


def cmd_solve(args) -> int:
    import tirecasadi as tc
    tire = _tire(args.tire)
    load, speed = (quantity(getattr(args, k), k) for k in ("load", "speed"))
    camber = _camber_of(args)
    sol = tc.solve(tire, load, camber, speed, formulation=args.formulation, backend=args.backend,
                   basis=_basis(args.basis), foundation=args.foundation, ends=args.ends, **_readings(args))
    sc = scalars(sol)
    # a '-' output takes standard output: the summary goes to stderr then (stdout stays the file's)
    text = sys.stderr if "-" in (args.json, args.csv) else sys.stdout
    print(f"tirecasadi solve: {tire.label}, W = {load:.6g} N, camber = {math.degrees(camber):.4g} deg "
          f"(ISO inclination {math.degrees(-camber):.4g} deg), V = {speed * 3.6:.4g} km/h ({args.formulation}, "
          f"{args.backend}, "
          f"{'the paper scheme' if sol.basis is None else f'the converged belt {sol.basis}, {sol.foundation}'}"
          f"{', junction ends' if sol.ends == 'junction' else ''}; "
          f"{', '.join(f'{k} {v}' for k, v in sol.readings.items())})", file=text)
    blocks = [("paper's frame (x across, side 1 at x = -b/2; y along the travel)", SUMMARY),
              ("ISO 8855 (X forward, Y left, Z up; road on tire)", SUMMARY_ISO)]
    for title, rows in (blocks if args.frame == "paper" else blocks[::-1]):
        print(f" {title}:", file=text)
        for label, key, unit, f, fmt in rows:
            val = sc[key] * f if fmt != "d" else int(sc[key])
            print(f"  {label:<28} {val:{fmt}} {unit}", file=text)
    X, Y, Q, L = pressure_grid(sol)
    if args.frame == "iso":      # the grid's points in ISO axes (X = y, Y = -x)
        from .iso import iso_points
        X, Y = iso_points(X, Y)
    gx, gy = ("X_m", "Y_m") if args.frame == "iso" else ("x_m", "y_m")
    outputs = []
    prov = dict(provenance(tire, args.tire), frame_of_the_grid=args.frame)
    if args.json:
        doc = dict(prov, **sc, readings=sol.readings,
                   pressure_grid={gx: X.tolist(), gy: Y.tolist(), "pressure_Pa": Q.tolist(), "lifted": L.tolist()})
        outputs.append((args.json, compact_json(doc)))
    if args.csv:
        buf = io.StringIO(newline="")
        for k, v in dict(prov, **sc).items():
            buf.write(f"# {k} = {v}\n")
        w = csv.writer(buf)
        w.writerow([gx, gy, "pressure_Pa", "lifted"])
        for row in zip(X.ravel(), Y.ravel(), Q.ravel(), L.ravel()):
            w.writerow([f"{row[0]:.6e}", f"{row[1]:.6e}", f"{row[2]:.6e}", int(row[3])])
        outputs.append((args.csv, buf.getvalue()))
    _write_all(outputs)
    return 0


def _write_all(outputs):
    """Write every (path, text) or none: each to a temporary file beside it, then all renamed (a
    failing second file left the first written, as if the command had worked).  A path '-' is
    standard output, written after the files (at most one output may take it)."""
    import tempfile
    to_stdout = [text for path, text in outputs if str(path) == "-"]
    if len(to_stdout) > 1:
        raise CLIError("only one output can be '-' (standard output)")
    done = []
    try:
        for path, text in outputs:
            if str(path) == "-":
                continue
            target = Path(path)
            fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent if str(target.parent) else ".")
            done.append((tmp, target))
            with os.fdopen(fd, "w", newline="") as fh:
                fh.write(text)
        for tmp, target in done:
            os.replace(tmp, target)
        for text in to_stdout:
            sys.stdout.write(text)
            sys.stdout.flush()
    except OSError as e:
        for tmp, _ in done:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise CLIError(f"cannot write output: {e}", EXIT_IO) from None


def _sweep_fields():
    """The sweep CSV's columns: the operating point, converged, the report's scalars (the schema's),
    the map's, the run's."""
    import tirecasadi as tc
    from . import iso
    return ([column(k, u) for k, u, _ in tc.layout.OP] + ["converged"] + [c for c, _ in _report_columns()]
            + [column("iso_" + k, u) for k, u in iso.UNITS.items()]
            + ["peak_pressure_Pa", "lifted_area_m2", "clipped_load_fraction", "iterations", "residual_norm", "error"])


SWEEP_FIELDS = _sweep_fields()


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


class Progress:
    """A progress bar with elapsed time and ETA on stderr, drawn only on a terminal (in a log or
    a pipe there is no bar, no carriage return); redrawn at most every `interval` seconds."""

    WIDTH = 30

    def __init__(self, total: int, enabled: bool = True, stream=None, interval: float = 0.1):
        self.stream = sys.stderr if stream is None else stream
        try:
            tty = self.stream.isatty()
        except (AttributeError, ValueError):
            tty = False
        self.on, self.total, self.done, self.interval = bool(enabled and tty and total > 0), total, 0, interval
        self.t0 = time.monotonic()
        self._drawn = self._last = None
        self.draw()

    def advance(self, k: int = 1):
        self.done += k
        if self.on and (self.done >= self.total or time.monotonic() - self._last >= self.interval):
            self.draw()

    def draw(self):
        if not self.on:
            return
        self._last = now = time.monotonic()
        elapsed = now - self.t0
        frac = min(self.done / self.total, 1.0)
        full = int(self.WIDTH * frac)
        eta = _clock(elapsed * (self.total - self.done) / self.done) if self.done else "?"
        self.stream.write(f"\r[{'#' * full}{'.' * (self.WIDTH - full)}] {self.done}/{self.total} "
                          f"{100 * frac:3.0f}%  {_clock(elapsed)} elapsed, ETA {eta} ")
        self.stream.flush()
        self._drawn = True

    def close(self):
        """End the bar's line (also when the sweep stops early)."""
        if self.on and self._drawn:
            self.stream.write("\n")
            self.stream.flush()
            self.on = False


def _sweep_rows_batched(tire, args, cambers, speeds, loads):
    """The compiled batched path (tc.solve_many): one call per (camber, speed) load sweep; peak
    pressure and lifted area per converged point after the batch (tirecasadi/pressure_grid.py)."""
    import tirecasadi as tc
    from . import condensed, pressure_grid
    stats = None
    for al in cambers:
        for V in speeds:
            try:
                b = tc.solve_many(tire, np.array(loads), al, V, formulation=args.formulation, pressure_map=True,
                                  **_readings(args),
                                  basis=_basis(args.basis), foundation=args.foundation, ends=args.ends)
            except tc.InputError as e:      # the whole load sweep at this camber and speed
                for W in loads:
                    yield {"load_N": W, "camber_rad": al, "speed_m_s": V, "converged": False, "error": str(e)}
                continue
            rep, cols = b.report, _report_columns()
            b_readings = layout.readings(args.formulation, _readings(args))
            for i, W in enumerate(loads):
                row = {"load_N": W, "camber_rad": al, "speed_m_s": V, "converged": bool(b.converged[i]),
                       "residual_norm": float(b.residual_norm[i]), "iterations": int(b.iterations[i]),
                       "error": b.reason[i]}
                if b.converged[i]:
                    row.update({c: float(rep[k][i]) for c, k in cols})
                    row.update(iso_columns(b.iso, i))
                    row["clipped_load_fraction"] = float(b.clipped_load_fraction[i])
                    stats = stats or pressure_grid.for_tire(tire, args.formulation)
                    if b.basis is None:
                        row["peak_pressure_Pa"], row["lifted_area_m2"] = stats(W, al, V, b.z[i])
                    else:     # the converged belt: the same grid (tc_belt_pressure_grid)
                        code = tc.belt.code(b.foundation, b.ends)
                        (row["peak_pressure_Pa"], row["lifted_area_m2"]), _ = stats.evaluate_belt(
                            condensed.prepared(tire, args.formulation, b_readings), (W, al, V), b.basis, code, b.z[i], False)
                yield row


def _sweep_rows_serial(tire, args, cambers, speeds, loads):
    """Other backends: one tc.solve per point, warm-started along each load sweep."""
    import tirecasadi as tc
    for al in cambers:
        for V in speeds:
            z_prev = None
            for W in loads:
                row = {"load_N": W, "camber_rad": al, "speed_m_s": V}
                try:
                    sol = tc.solve(tire, W, al, V, formulation=args.formulation, backend=args.backend, z0=z_prev,
                                   **_readings(args),
                                   basis=_basis(args.basis), foundation=args.foundation, ends=args.ends)
                    sc = scalars(sol)
                    row.update({f: sc[f] for f in SWEEP_FIELDS if f in sc})
                    row["error"] = ""
                    z_prev = sol.z if sol.z.size else None
                except (tc.InputError, tc.SolveError) as e:
                    row.update({"converged": False, "error": str(e)})
                    z_prev = None
                yield row


def cmd_sweep(args) -> int:
    import warnings
    import tirecasadi as tc
    tire = _tire(args.tire)
    loads = value_range(args.load, "load", args.max_points)
    cambers = _camber_of(args, ranged=True)
    speeds = value_range(args.speed, "speed", args.max_points)
    total = len(loads) * len(cambers) * len(speeds)
    if total > args.max_points:
        raise CLIError(f"the sweep has {total} points, more than the limit {args.max_points} (--max-points raises it)")
    rows = (_sweep_rows_batched if args.backend == "compiled" else _sweep_rows_serial)(
        tire, args, cambers, speeds, loads)
    to_stdout = args.out == "-"
    # nothing half-written: the rows go to OUT.partial, renamed to OUT when the sweep is complete; a
    # sweep stopped early (Ctrl-C, an error) leaves OUT.partial and says so
    partial = None if to_stdout else args.out + ".partial"
    if to_stdout:
        fh = contextlib.nullcontext(sys.stdout)
    else:
        try:
            fh = open(partial, "w", newline="")
        except OSError as e:
            raise CLIError(f"--out: cannot write {args.out!r}: {e}", EXIT_IO) from None
    n_ok = n_rows = 0
    t0 = time.monotonic()
    bar = Progress(total, enabled=not args.quiet)
    try:
        with fh as out, warnings.catch_warnings():
            # a sweep's rows carry clipped_load_fraction: no PressureMapWarning per point
            warnings.simplefilter("ignore", tc.PressureMapWarning)
            w = csv.DictWriter(out, fieldnames=SWEEP_FIELDS)
            w.writeheader()
            for row in rows:
                w.writerow(row)
                n_rows += 1
                n_ok += bool(row.get("converged"))
                bar.advance()
        if partial:
            os.replace(partial, args.out)
    except BaseException:
        bar.close()
        if partial and os.path.exists(partial):
            print(f"tirecasadi sweep: stopped after {n_rows} of {total} rows; they are in {partial} "
                  f"({args.out} not written)", file=sys.stderr)
        raise
    finally:
        bar.close()
    print(f"tirecasadi sweep: {n_ok}/{total} points converged in {time.monotonic() - t0:.2f} s, written to "
          + ("stdout" if to_stdout else args.out), file=sys.stderr if to_stdout else sys.stdout)
    return 0 if n_ok == total else EXIT_PARTIAL


def cmd_figures(args) -> int:
    from . import figures
    try:
        paths = figures.write_all(Path(args.out), _tire(args.tire), axes=args.axes, source=args.tire)
    except OSError as e:
        raise CLIError(f"--out: cannot write figures to {args.out!r}: {e}", EXIT_IO) from None
    for p in paths:
        print(p)
    return 0


def cmd_tire_show(args) -> int:
    from .tire import DERIVED, SPEC
    tire = _tire(args.file, "FILE")
    print(f"tire: {tire.label}" + (f" ({args.file})" if args.file else " (default, tirecasadi/data/175SR14.toml)"))
    section = None
    for key, (sec, unit, _, meaning) in SPEC.items():
        if sec != section:
            print(f"[{sec}]")
            section = sec
        print(f"  {key:<8} = {getattr(tire, key):<12.6g} {unit:<8} {meaning}")
        if key in DERIVED:
            rule = DERIVED[key][1].split(":")[0]
            print(f"  {'':<8}   derived: {rule}" if tire.derived(key) else
                  f"  {'':<8}   override (set explicitly; its rule {rule} would give "
                  f"{getattr(tire.replace(**{key: None}), key):.6g})")
        note = tire.notes.get(key)
        if note:
            print(f"  {'':<8}   source: {note}")
    print(f"derived: N_x = {tire.N_x:.6g} N/m, N_y = {tire.N_y:.6g} N/m (eqs 36, 37)")
    return 0


def cmd_tire_init(args) -> int:
    """Write a commented tire file (tc.tire_template) to start one's own tire from."""
    import tirecasadi as tc
    path = Path(args.file)
    if args.file != "-" and path.exists() and not args.force:
        raise CLIError(f"{args.file!r} exists (--force overwrites it)")
    _write_all([(args.file, tc.tire_template(args.name))])
    print(f"wrote {args.file}: edit the values, then `tirecasadi tire calibrate {args.file} --load ... "
          "--vertical-stiffness ... --contact-length ...`", file=_talk(args.file))
    return 0


def _talk(*outputs):
    """Where a command's messages go: stderr when one of its outputs is '-' (stdout is the file's)."""
    return sys.stderr if "-" in outputs else sys.stdout


def cmd_tire_calibrate(args) -> int:
    """Fit K_t and D_x (or --free) to measurements (tc.calibrate) and print the residuals;
    --out writes the fitted tire file."""
    import tirecasadi as tc
    tire = _tire(args.file, "FILE")
    load = quantity(args.load, "load")
    kw = {}
    if args.vertical_stiffness is not None:
        kw["vertical_stiffness"] = quantity(args.vertical_stiffness, "vertical_stiffness")
    if args.contact_length is not None:
        kw["contact_length"] = quantity(args.contact_length, "contact_length")
    try:
        r = tc.calibrate(tire, load=load, free=tuple(args.free.split(",")), ends=args.ends, **kw)
    except tc.CalibrationError as e:      # no fitted file: the message on stderr, exit 3
        raise CLIError(f"{e}" + (f"\n  no file written ({args.out})" if args.out else ""), EXIT_SOLVE) from None
    print(r, file=_talk(args.out))
    if args.out:      # the file's provenance says what it was fitted to and what it achieves
        _write_all([(args.out, tc.tire_template(r.tire.name, r.tire))])
        print(f"wrote {args.out}", file=_talk(args.out))
    return 0


def cmd_tire_fit(args) -> int:
    """Fit --free to measured footprints and scalars (tc.identify; docs/identify.md) and print the fit;
    --out writes the fitted tire file (only when the fit converged, else exit 3 and no file)."""
    import warnings
    import tirecasadi as tc
    tire = _tire(args.file, "FILE")
    try:
        data = tc.read_measurements(*args.data)
    except tc.InputError as e:
        if e.argument == "path":
            raise CLIError(f"--data: {str(e).split(': ', 1)[1]}") from None
        raise
    kw = {}
    if args.sigma:
        kw["sigma"] = {}
        for part in args.sigma.split(","):
            name, eq, value = part.partition("=")
            name = name.strip()
            if not eq or name not in ("pressure", "deflection", "contact_length", "camber_thrust"):
                raise CLIError(f"--sigma: expected COLUMN=VALUE[,...] with a column of pressure, deflection, "
                               f"contact_length, camber_thrust, got {part!r}")
            try:
                kw["sigma"][name] = quantity(value, name)
            except CLIError as e:
                raise CLIError(f"--sigma: {name}: {str(e).split(': ', 1)[-1]}") from None
    if args.cell:
        parts = args.cell.split(",")
        if len(parts) != 2:
            raise CLIError(f"--cell: expected DX,DY (two lengths, e.g. '5 mm,8 mm'), got {args.cell!r}")
        kw["cell"] = tuple(quantity(v, "cell") for v in parts)
    if args.max_evaluations:
        kw["max_evaluations"] = args.max_evaluations
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", tc.IdentificationWarning)
        r = tc.identify(tire, data, free=[f.strip() for f in args.free.split(",")], basis=_basis(args.basis), **kw)
    talk = _talk(args.out)
    print(r, file=talk)
    for w in caught:
        if issubclass(w.category, tc.IdentificationWarning):
            print(f"tirecasadi: warning: {w.message}", file=sys.stderr)
    if not r.success:
        raise CLIError(f"the fit did not converge ({r.message})" + (f"; no file written ({args.out})" if args.out else ""),
                       EXIT_SOLVE)
    if args.out:      # the file's provenance says what it was fitted to and what it gave
        _write_all([(args.out, tc.tire_template(r.tire.name, r.tire))])
        print(f"wrote {args.out}", file=talk)
    return 0


def cmd_tire_from_tir(args) -> int:
    """A tire file from a TYDEX / PAC2002 / MF 6.x property file (tc.tire_from_tir; docs/tir.md)."""
    import tirecasadi as tc
    out = Path(args.out)
    if args.out != "-" and out.exists() and not args.force:
        raise CLIError(f"--out: {args.out!r} exists (--force overwrites it)")
    pressure = None if args.pressure is None else quantity(args.pressure, "pressure")   # a bare number: Pa (SI)
    try:
        tire = tc.tire_from_tir(args.file, pressure=pressure, ends=args.ends, name=args.name)
    except tc.CalibrationError as e:
        raise CLIError(f"{args.file}: {e}\n  no file written ({args.out})", EXIT_SOLVE) from None
    except tc.InputError as e:
        if e.argument == "path":
            raise CLIError(f"FILE: {str(e).split(': ', 1)[1]}") from None
        if e.argument == "pressure":
            raise CLIError(f"--pressure: {str(e).split(': ', 1)[1]}") from None
        raise
    talk = _talk(args.out)
    print(f"tire {tire.label} from {args.file}:", file=talk)
    for line in tire.provenance.splitlines():
        print(f"  {line}", file=talk)
    _write_all([(args.out, tc.tire_template(tire.name, tire))])
    print(f"wrote {args.out}", file=talk)
    return 0


def _default_basis():
    from .belt import DEFAULT_BASIS
    return DEFAULT_BASIS


def _readings(args) -> dict:
    """The readings given as options (--torque-ends, --end-condition, ...: layout.READING_CHOICES),
    as their choices' values."""
    out = {}
    for name, _, choices, _, _ in layout.READING_CHOICES:
        v = getattr(args, "reading_" + name, None)
        if v is not None:
            out[name] = next(c for c in choices if str(c) == v)
    return out


def _basis(text):
    """--basis: "NX,NY" (the weak-form belt), "paper", or None."""
    if text is None or text == "paper":
        return text
    try:
        nx, ny = (int(v) for v in text.split(","))
    except ValueError:
        raise CLIError(f"--basis: expected NX,NY (two integers, e.g. 11,6) or 'paper', got {text!r}") from None
    return nx, ny


def cmd_fmu(args) -> int:
    """Write an FMI 2.0 FMU (co-simulation and model exchange) of the compiled solver (tirecasadi.fmu.build_fmu; docs/fmu.md)."""
    import tempfile
    from . import fmu
    to_stdout = args.out == "-"      # the .fmu's bytes on standard output (built in a temporary directory)
    tmp = tempfile.TemporaryDirectory() if to_stdout else contextlib.nullcontext(None)
    with tmp as where:
        out = Path(where) / f"{args.model_identifier}.fmu" if to_stdout else args.out
        try:
            path = fmu.build_fmu(out, _tire(args.tire), model_identifier=args.model_identifier,
                                 basis=_basis(args.basis), foundation=args.foundation, ends=args.ends)
        except fmu.FMUBuildError as e:          # no C compiler, not Linux x86-64, compilation failed
            raise CLIError(f"fmu: {e}", EXIT_IO) from None
        except OSError as e:
            raise CLIError(f"cannot write {args.out!r}: {e}", EXIT_IO) from None
        if to_stdout:
            sys.stdout.flush()
            sys.stdout.buffer.write(Path(path).read_bytes())
            sys.stdout.buffer.flush()
        else:
            print(path)
    return 0


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage block): the CLI's error promise."""

    def error(self, message):
        raise CLIError(f"{self.prog}: {message} (see {self.prog} --help)")


class _Formatter(argparse.HelpFormatter):
    """Wraps each line of a description or epilog on its own (argparse's default joins them)."""

    def _fill_text(self, text, width, indent):
        import textwrap
        lines = []
        for line in text.splitlines():
            lead = indent + line[:len(line) - len(line.lstrip())]
            lines.append(textwrap.fill(line.lstrip(), width, initial_indent=lead, subsequent_indent=lead))
        return "\n".join(lines)


EXIT_CODES = ("exit status: 0 ok; 2 bad input; 3 a solve did not converge; 4 I/O error; 5 a sweep in which "
              "some points failed (each has a row with its reason); 130 interrupted; 141 the reader closed "
              "the pipe.")
UNITS = ("Quantities take units (pint): '4 kN', '2 deg', '-2deg', '60 km/h'; a bare number is SI "
         "(N, rad, m/s).  Outputs are SI in the paper's frame (x across the belt, side 1 at x = -b/2; "
         "y along the travel).")
LOAD_HELP = "vertical load W, a quantity like '4 kN' (a bare number is N)"
CAMBER_HELP = ("camber angle alpha, like '2 deg' or '-2deg' (a bare number is rad); alpha > 0 makes side 1 "
               "(x = -b/2) the longer, more loaded side; ISO 8855 inclination gamma = -alpha")
SPEED_HELP = ("rolling speed V, like '60 km/h' (a bare number is m/s); at most tc.speed_max(tire), "
              "0.8 x the standing-wave onset (181 km/h for the default tire)")
RANGE_HELP = "; 'start:stop:step' (stop included, each part with units) or one value"
INCLINATION_HELP = ("the ISO 8855 inclination angle gamma = -alpha, like '-2 deg', instead of --camber (gamma > 0: "
                    "the wheel's top leans to -Y, the right; docs/model.md, Conventions)")
FRAME_HELP = ("the frame the text output leads with and the pressure grid's points are in: paper (default: x "
              "across the belt, y along the travel) or iso (ISO 8855: X forward, Y left); both sets of "
              "scalars are always written")


def build_parser() -> argparse.ArgumentParser:
    fmt = _Formatter
    ap = _Parser(prog="tirecasadi", formatter_class=fmt,
                 description="Contact pressure of a rolling radial tire with camber (Hiraoka-type "
                 "spring-bedded belt ring, trapezoidal contact patch; docs/model.md).\n" + UNITS,
                 epilog=EXIT_CODES)
    ap.add_argument("--version", action="version", version=f"tirecasadi {__version__}",
                    help="print the version (tirecasadi X.Y.Z) and exit")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND",
                            title="commands (tirecasadi COMMAND --help for each)")

    def common(p, batched=""):
        p.add_argument("--tire", default=None, metavar="FILE",
                       help="tire parameter file, TOML with the keys of tirecasadi/data/175SR14.toml "
                       "(default: the built-in 175SR14 at 0.18 MPa)")
        p.add_argument("--formulation", default="consistent", choices=["consistent", "paper"],
                       help="consistent (default): the derivation carried through, load equilibrium exact; "
                       "paper: the paper's printed simplifications (docs/model.md, Formulations)")
        p.add_argument("--backend", default="compiled", choices=["compiled", "casadi", "reference"],
                       help="compiled (default): the generated C library" + batched + "; casadi: the same "
                       "CasADi Functions in process; reference: the independent NumPy/SciPy oracle (slow); "
                       "casadi and reference solve the paper's scheme only")
        p.add_argument("--basis", default=None, metavar="NX,NY",
                       help="the contact belt: the converged weak form on this basis (e.g. "
                       + ",".join(map(str, _default_basis())) + ", the default; docs/model.md), or "
                       "'paper' for the paper's scheme (67)-(70)")
        p.add_argument("--foundation", default=None, choices=["tensionless", "bilateral"],
                       help="the converged belt's tread foundation (selects it; default with --basis: tensionless)")
        p.add_argument("--ends", default=None, choices=["clamped", "junction"],
                       help="the converged belt's contact ends: junction (default) or clamped (the paper's (62)); junction: "
                       "zero tread compression at the ends, continuity with the free ring (docs/model.md)")
        # the readings of the printed text a user may switch, one option each, from the schema
        # (layout.READING_CHOICES: a new reading is an option here too)
        for name, _, choices, own, meaning in layout.READING_CHOICES:
            p.add_argument("--" + name.replace("_", "-"), dest="reading_" + name, default=None,
                           choices=[str(c) for c in choices], metavar="|".join(map(str, choices)),
                           help=f"{meaning} (docs/model.md, Readings; default: the formulation's own, "
                           f"consistent {own['consistent']}, paper {own['paper']})")

    p = sub.add_parser("solve", help="solve one operating point and print its scalars", formatter_class=fmt,
                       description="Solve one operating point (load, camber, speed) and print the scalars "
                       "in readable units (mm, kPa, mrad).\n" + UNITS, epilog=EXIT_CODES)
    p.add_argument("--load", required=True, metavar="LOAD", help=LOAD_HELP + "; required")
    p.add_argument("--camber", default=None, metavar="ANGLE", help=CAMBER_HELP + "; default 0")
    p.add_argument("--inclination", default=None, metavar="ANGLE", help=INCLINATION_HELP)
    p.add_argument("--speed", default="0", metavar="SPEED", help=SPEED_HELP + "; default 0")
    p.add_argument("--frame", default="paper", choices=("paper", "iso"), help=FRAME_HELP)
    p.add_argument("--json", default=None, metavar="FILE",
                   help="also write the scalars (SI: N, m, rad, Pa, m^2, m/s; the paper's and the ISO view's, "
                   "iso_Fz_N, iso_Fy_N, iso_Mx_Nm, ...), provenance (version, tire "
                   "name and parameter hash, frame, units) and the 41 x 41 pressure grid (x_m, y_m [m], or "
                   "X_m, Y_m with --frame iso; pressure_Pa [Pa], lifted) as compact JSON ('-': standard output)")
    p.add_argument("--csv", default=None, metavar="FILE",
                   help="also write the 41 x 41 pressure grid as CSV (x_m, y_m [m], or X_m, Y_m with --frame "
                   "iso; pressure_Pa [Pa], lifted 0/1), the scalars and provenance as '# key = value' lines "
                   "('-': standard output)")
    common(p)
    p.set_defaults(func=cmd_solve)

    p = sub.add_parser("sweep", help="solve every combination of ranges start:stop:step into a CSV",
                       formatter_class=fmt,
                       description="Solve every combination of the ranges start:stop:step (stop included) "
                       "and write one CSV row per point, SI columns:\n  " + ", ".join(SWEEP_FIELDS) + ".\n"
                       "Every backend fills every column of a converged point (the compiled backend solves "
                       "each load sweep in one batched C call, tc.solve_many, then evaluates the pressure "
                       "grid per point for peak_pressure_Pa and lifted_area_m2).  A point that fails is a "
                       "row with converged False and the reason in 'error'.  The progress bar (elapsed, "
                       "ETA) is drawn on stderr when it is a terminal.\n" + UNITS, epilog=EXIT_CODES)
    p.add_argument("--load", required=True, metavar="RANGE", help="loads W" + RANGE_HELP + ", e.g. 1kN:6kN:0.5kN "
                   "(a bare number is N); required")
    p.add_argument("--camber", default=None, metavar="RANGE", help="camber angles alpha" + RANGE_HELP +
                   ", e.g. -2deg:2deg:1deg (a bare number is rad; alpha > 0: side 1 at x = -b/2 is the "
                   "longer side); default 0")
    p.add_argument("--inclination", default=None, metavar="RANGE", help="ISO 8855 inclination angles gamma"
                   + RANGE_HELP + " (gamma = -alpha), instead of --camber")
    p.add_argument("--speed", default="0", metavar="RANGE", help="rolling speeds V" + RANGE_HELP +
                   ", e.g. 0:60km/h:30km/h (a bare number is m/s); default 0")
    p.add_argument("--out", required=True, metavar="FILE",
                   help="the CSV file to write ('-': standard output, the summary line then on stderr); required")
    p.add_argument("--quiet", action="store_true",
                   help="no progress bar (there is none anyway when stderr is not a terminal)")
    p.add_argument("--max-points", type=_positive_int, default=MAX_POINTS, dest="max_points", metavar="N",
                   help=f"largest number of points of a sweep (default {MAX_POINTS})")
    common(p, batched=", batched over each load sweep (tc.solve_many)")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("figures", help="write the paper's figures as PNG files", formatter_class=fmt,
                       description="Write the paper's Figs 8-11 (load against deflection, the membrane force "
                       "N_y, the pressure along the patch at a low and a high speed), the camber thrust and a "
                       "pressure map as PNG files into a directory (axes in mm, kN, kN/m, N, deg, km/h), for "
                       "any tire: loads and speeds are fractions of the tire's own envelope (W_max/3 and "
                       "0.05, 0.3 V_max: 4 kN, 10 and 60 km/h for the default tire; tirecasadi/figures.py).",
                       epilog=EXIT_CODES)
    p.add_argument("--out", required=True, metavar="DIR",
                   help="directory for the PNG files (created if missing); required")
    p.add_argument("--tire", default=None, metavar="FILE",
                   help="tire parameter file, TOML (default: the built-in 175SR14 at 0.18 MPa)")
    p.add_argument("--axes", default="iso", choices=("iso", "paper"),
                   help="the pressure map's axes: iso (default: ISO 8855 seen from above, X forward, Y left) "
                   "or paper (the paper's y along, x across)")
    p.set_defaults(func=cmd_figures)

    p = sub.add_parser("tire", help="tire parameters (tirecasadi tire show)", formatter_class=fmt,
                       description="Tire parameter files (TOML: each key a {value, unit, note} in its "
                       "section; tirecasadi/data/175SR14.toml is the default tire).", epilog=EXIT_CODES)
    tsub = p.add_subparsers(dest="tire_command", required=True, metavar="SUBCOMMAND",
                            title="subcommands")
    q = tsub.add_parser("show", help="print the parameters with their units and sources",
                        formatter_class=fmt,
                        description="Print the tire's parameters with their units (SI: m, N/m^2, Pa, kg/m^3, "
                        "...), meaning and source, and the derived membrane forces N_x, N_y [N/m].",
                        epilog=EXIT_CODES)
    q.add_argument("file", nargs="?", default=None, metavar="FILE",
                   help="tire parameter file, TOML (default: the built-in 175SR14 at 0.18 MPa)")
    q.set_defaults(func=cmd_tire_show)
    q = tsub.add_parser("init", help="write a commented tire file to start from", formatter_class=fmt,
                        description="Write a tire file with every key, its unit (any unit of the same "
                        "dimension is accepted), its physical range and the default's source.", epilog=EXIT_CODES)
    q.add_argument("file", metavar="FILE", help="the tire file to write (TOML; '-': standard output)")
    q.add_argument("--name", default="my tire", help="the tire's name in the file (default: 'my tire')")
    q.add_argument("--force", action="store_true", help="overwrite FILE if it exists")
    q.set_defaults(func=cmd_tire_init)
    q = tsub.add_parser("calibrate", help="fit free parameters to measured stiffness and patch length",
                        formatter_class=fmt, epilog=EXIT_CODES,
                        description="Fit the free parameters (default K_t and D_x, with D_yy = D_x/b) so that "
                        "the tire meets the measurements at --load, camber 0, V = 0 (tc.calibrate).")
    q.add_argument("file", nargs="?", default=None, metavar="FILE", help="tire file (default: the built-in tire)")
    q.add_argument("--load", default="4 kN", help="the measurements' load, a quantity (default: 4 kN)")
    q.add_argument("--vertical-stiffness", dest="vertical_stiffness", default=None,
                   help="measured secant stiffness W/deflection, a quantity like '180 N/mm'")
    q.add_argument("--contact-length", dest="contact_length", default=None,
                   help="measured contact patch length, a quantity like '140 mm'")
    q.add_argument("--free", default="K_t,D_x", help="comma-separated parameters to fit (default: K_t,D_x)")
    q.add_argument("--ends", default=None, choices=["junction", "clamped"],
                   help="the contact belt's ends the measurements are modelled with (default: junction, "
                   "~2 s a trial; clamped: the paper's scheme with the full ring, ~0.1 s a trial)")
    q.add_argument("--out", default=None, help="write the fitted tire to this file (TOML), only when every "
                   "measurement is met (else exit 3, the reason on stderr, no file)")
    q.set_defaults(func=cmd_tire_calibrate)
    q = tsub.add_parser("fit", help="fit free parameters to measured footprints (pressure maps) and scalars",
                        formatter_class=fmt, epilog=EXIT_CODES,
                        description="Fit the free parameters (--free) by least squares with the exact Jacobian "
                        "(tc.identify; docs/identify.md) to the measurements of --data: CSV files with columns load, "
                        "camber (or inclination), speed, x, y, pressure, deflection, contact_length, camber_thrust "
                        "(names plain SI, with an SI suffix (x_m, pressure_Pa) or with their unit ('x [mm]', "
                        "'pressure [kPa]')), after optional '# key = value' header lines that give a column for every "
                        "row of the file (a sensor mat's export of one load: '# load = 4 kN', '# camber = 2 deg', "
                        "'# speed = 10 km/h', '# cell_x = 5 mm', '# cell_y = 8 mm'). Prints the fitted values, their "
                        "standard errors and correlations; warns when the data cannot identify a parameter. The model "
                        "is tc.solve's default (the converged belt); --basis paper fits the paper's scheme.")
    q.add_argument("file", nargs="?", default=None, metavar="FILE", help="tire file to start from (default: the built-in tire)")
    q.add_argument("--data", required=True, nargs="+", metavar="CSV", help="measurement files (one or more); required")
    q.add_argument("--free", required=True, help="comma-separated parameters to fit, e.g. K_m,D_xx; required")
    q.add_argument("--sigma", default=None, metavar="COLUMN=VALUE,...",
                   help="the measurements' standard deviations, e.g. 'pressure=10 kPa,deflection=0.2 mm' (default: "
                   "each column's root mean square)")
    q.add_argument("--cell", default=None, metavar="DX,DY",
                   help="the sensor cell for map rows without cell_x, cell_y, e.g. '5 mm,8 mm': the model's value "
                   "is the cell's mean (default: the value at the point)")
    q.add_argument("--basis", default=None, metavar="BASIS",
                   help="the contact belt (tc.solve's basis: NX,NY for the converged weak form, 'paper' for the "
                   "paper's scheme; default: tc.solve's, the converged belt " + ",".join(map(str, _default_basis()))
                   + ")")
    q.add_argument("--max-evaluations", dest="max_evaluations", type=_positive_int, default=None, metavar="N",
                   help="largest number of residual evaluations (default: least_squares')")
    q.add_argument("--out", default=None, help="write the fitted tire to this file (TOML; '-': standard output), "
                   "only when the fit converged (else exit 3, the reason on stderr, no file)")
    q.set_defaults(func=cmd_tire_fit)
    q = tsub.add_parser("from-tir", help="a tire file from a TYDEX / PAC2002 / MF 6.x property file (.tir)",
                        formatter_class=fmt, epilog=EXIT_CODES,
                        description="Map the .tir file's dimensions to the model's geometry (docs/tir.md), take the "
                        "pressure from NOMPRES (or --pressure), fit K_t to its VERTICAL_STIFFNESS at FNOMIN "
                        "(tc.tire_from_tir) and write the tire file with its provenance.")
    q.add_argument("file", metavar="FILE", help="the .tir property file")
    q.add_argument("--out", required=True, metavar="TOML", help="the tire file to write ('-': standard output); required")
    q.add_argument("--pressure", default=None,
                   help="inflation pressure, a quantity like '220 kPa' (a bare number is Pa); default: the file's NOMPRES")
    q.add_argument("--name", default=None, help="the tire's name (default: the file's stem)")
    q.add_argument("--ends", default=None, choices=["junction", "clamped"],
                   help="the contact belt's ends of the fit (default: junction; clamped is ~20x faster)")
    q.add_argument("--force", action="store_true", help="overwrite --out if it exists")
    q.set_defaults(func=cmd_tire_from_tir)
    p = sub.add_parser("fmu", help="write an FMI 2.0 FMU (co-simulation, model exchange) of the compiled solver (Linux x86-64)",
                       formatter_class=fmt, epilog=EXIT_CODES,
                       description="Write an FMI 2.0 co-simulation and model-exchange FMU (binaries/linux64): inputs Fz, gamma (ISO "
                       "inclination), V; outputs deflection, Fy, Mx, contact length/width/area, centre of pressure, "
                       "peak pressure, lifted area, clipped load fraction, status; one parameter per tire parameter "
                       "(docs/fmu.md). Needs a C compiler and jinja2.")
    p.add_argument("--out", required=True, metavar="FILE", help="the .fmu file to write ('-': standard output)")
    p.add_argument("--tire", default=None, metavar="FILE",
                   help="tire parameter file, TOML (default: the built-in 175SR14 at 0.18 MPa)")
    p.add_argument("--model-identifier", dest="model_identifier", default="tirecasadi", metavar="ID",
                   help="the FMU's modelIdentifier, a C identifier (default: tirecasadi)")
    p.add_argument("--basis", default=None, metavar="NX,NY",
                   help="the contact belt: the converged weak form on this basis (default "
                   + ",".join(map(str, _default_basis())) + "; docs/model.md), or 'paper' for the paper's scheme (67)-(70)")
    p.add_argument("--foundation", default=None, choices=["tensionless", "bilateral"],
                   help="the weak-form belt's tread foundation (default with --basis: tensionless)")
    p.add_argument("--ends", default=None, choices=["clamped", "junction"],
                   help="the weak-form belt's contact ends: junction (default) or clamped (docs/model.md)")
    p.set_defaults(func=cmd_fmu)
    return ap


_NEGATIVE_VALUE = re.compile(r"^-(\d|\.\d)")


def join_negative_values(argv: list[str]) -> list[str]:
    """['--camber', '-2deg'] -> ['--camber=-2deg']: argparse takes a token with a leading '-'
    for an option (unless it is a plain number), so a long option followed by a value that
    starts with '-' and a digit (a negative quantity or range: '-2deg', '-2 deg', '-.5',
    '-2deg:2deg:1deg') is joined with it."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if (a.startswith("--") and len(a) > 2 and "=" not in a and i + 1 < len(argv)
                and _NEGATIVE_VALUE.match(argv[i + 1])):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
        else:
            out.append(a)
            i += 1
    return out


def _quiet_pipe() -> int:
    """The reader closed the pipe (``| head``): point stdout at /dev/null so that the interpreter's
    final flush does not fail too, and end quietly with 128 + SIGPIPE."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass
    return EXIT_PIPE


def main(argv=None) -> int:
    try:
        return _main(argv)
    except BrokenPipeError:
        return _quiet_pipe()


def _main(argv) -> int:
    ap = build_parser()
    argv = join_negative_values(list(sys.argv[1:] if argv is None else argv))
    try:
        args = ap.parse_args(argv)
    except CLIError as e:
        print(f"tirecasadi: error: {e}", file=sys.stderr)
        return e.code
    import tirecasadi as tc
    try:
        _NOTES.clear()
        code = args.func(args)
        sys.stdout.flush()          # a closed pipe shows here, not in the interpreter's final flush
        for note in _NOTES:         # after the command ran (errors stay one line)
            print(note, file=sys.stderr)
        return code
    except BrokenPipeError:
        raise
    except CLIError as e:
        print(f"tirecasadi: error: {e}", file=sys.stderr)
        return e.code
    except tc.SolveError as e:
        print(f"tirecasadi: error: {e}", file=sys.stderr)
        return EXIT_SOLVE
    except ValueError as e:   # InputError, SpeedError, TireFileError and friends name the argument
        print(f"tirecasadi: error: {e}", file=sys.stderr)
        return EXIT_INPUT
    except OSError as e:
        print(f"tirecasadi: error: {e}", file=sys.stderr)
        return EXIT_IO
    except KeyboardInterrupt:
        print("tirecasadi: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - the CLI promises one line, never a traceback
        print(f"tirecasadi: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
