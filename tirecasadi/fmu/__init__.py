"""An FMI 2.0 FMU of the compiled solver, co-simulation and model exchange, for Linux x86-64
(issue 12; docs/fmu.md).

``build_fmu(out_path, tire=None)`` writes NAME.fmu, a zip with

* ``modelDescription.xml``: rendered from the jinja2 template modelDescription.xml.j2, with one
  parameter ``tire.<name>`` per entry of the layout schema ``tirecasadi.layout.TIRE`` (its
  SI unit, meaning, physical range ``TIRE_RANGE`` as min/max, the tire's value as start),
  and the inputs and outputs of ``INPUTS`` / ``OUTPUTS`` below;
* ``binaries/linux64/<model_identifier>.so``: the generated C and the C driver (the source
  lists of tirecasadi.compiled) with the wrapper tirecasadi_fmu.c, compiled by the C compiler
  (no Python, no CasADi inside);
* ``resources/table.bin``: the tire's prepared vector (``condensed.prepared(tire,
  "consistent")``, ``layout.N_PREPARED`` little-endian doubles), read at fmi2Instantiate;
  ``resources/tire.toml``: the same tire as a tire file, for the reader.

The wrapper (tirecasadi_fmu.c) solves with tc_solve when the outputs are asked for after an
input changed (a static model: direct feedthrough), warm-started from the last solution.  Changed parameters rebuild the ring table at fmi2ExitInitializationMode
(tc_prepare, about 1 s).
"""
from __future__ import annotations

import datetime
import hashlib
import math
import os
import platform
import shutil
import sys
import tempfile
import uuid
import zipfile
from pathlib import Path

import numpy as np

from .. import _build, compiled, layout
from .._version import __version__

FMU_DIR = Path(__file__).resolve().parent
WRAPPER_C = "tirecasadi_fmu.c"
FMI2_DIR = FMU_DIR / "fmi2"            # the FMI 2.0.1 standard headers (fmi2/LICENSE.txt)
TEMPLATE = FMU_DIR / "modelDescription.xml.j2"   # jinja2
CONFIG_H = "tirecasadi_fmu_config.h"   # written per build from the lists below
TABLE_FILE = "table.bin"
PLATFORM = "linux64"
FORMULATION = "consistent"
PREPARE_THREADS = 2                    # tc_prepare's threads when changed parameters rebuild the table

# value references (per type): inputs, outputs, then the tire parameters in TC_TIRE_* order
VR_INPUT0, VR_OUTPUT0, VR_TIRE0, VR_STATUS, VR_USE_DEFLECTION = 0, 10, 100, 0, 0

# name, unit, start, description, (min, max) [None: none]
INPUTS = (
    ("Fz", "N", 4000.0, "vertical load, road on tire along +Z (ISO 8855); must be > 0", (None, None)),
    ("gamma", "rad", 0.0, "inclination angle (ISO 8855 / TYDEX-W); the paper's camber alpha = -gamma",
     (-layout.CAMBER_MAX, layout.CAMBER_MAX)),
    ("V", "m/s", 0.0, "rolling speed (at most 0.8 x the standing-wave onset, tc.speed_max)", (0.0, None)),
    ("delta", "m", None, "tire deflection delta (28) of the longer side; drives the model instead of Fz when "
     "use_deflection_input is true (output load: the load at it, tc.load_at_deflection); must be > 0",
     (0.0, None)),
)
# a fixed Boolean parameter: which input drives the model
USE_DEFLECTION = ("use_deflection_input", "false: the input Fz drives the model (delta is not used); true: the "
                  "input delta, the tire's deflection, does (Fz is not used) and the output load is the load at it")
# name, unit, description (ISO 8855 axes: X forward, Y left, Z up; origin at the contact centre)
OUTPUTS = (
    ("deflection", "m", "deflection delta (28) of the longer (more loaded) side of the belt"),
    ("Fy", "N", "lateral force: the paper's camber thrust Q_x (35) of the tread's shear under the belt, towards +Y "
     "for gamma < 0 (sol.iso.Fy); about 1/20 to 1/40 of a measured camber thrust (docs/results.md): not a "
     "tire lateral-force model"),
    ("Mx", "N.m", "overturning moment of the contact pressure about the X axis through the contact centre, "
     "int int Y q dA in ISO axes (sol.iso.Mx)"),
    ("contact_length", "m", "contact length along X on the belt's centre line, 2c = 2 a theta0"),
    ("contact_width", "m", "contact width along Y, the belt width b"),
    ("contact_area", "m2", "area of the trapezoidal patch, 2 b c"),
    ("cop_x", "m", "centre of pressure X = int int X q dA / W (sol.iso.center_of_pressure[0])"),
    ("cop_y", "m", "centre of pressure Y = int int Y q dA / W (sol.iso.center_of_pressure[1])"),
    ("peak_pressure", "Pa", "largest contact pressure on the 201 x 201 patch grid (sol.peak_pressure)"),
    ("lifted_area", "m2", "area of the patch where the belt floats up (q < 0) on that grid (sol.lifted.area)"),
    ("clipped_load_fraction", "1", "load carried by the clipped map max(q, 0), over W (> 1 where the belt floats up)"),
    ("load", "N", "vertical load Fz of the solution: the input Fz, or with use_deflection_input the load at the "
     "input delta"),
)
# then every scalar of the report schema (layout REPORT without the quintic's coefficients a_k, which
# the weak-form belt does not have; the paper's frame, docs/model.md), as report.<name>, in the
# schema's order: a new output of the schema is an FMU output too
REPORT_OUTPUTS = layout.REPORT_SCALARS
OUTPUTS += tuple((f"report.{n}", u, f"{n} of the solution's report (the paper's frame and sign conventions, "
                  "docs/model.md; layout REPORT)") for n, u in layout.REPORT if n in REPORT_OUTPUTS)
STATUS = ("status", "tc_solve status of the last evaluation: 0 converged, 1 not converged, 2 bad input, "
          "3 outside the envelope, -1 not evaluated yet")
STATUS_NONE = -1

# FMI unit names of the schema's unit strings (FMI: no spaces; exponents as digits)
_BASE = {"kg": {"kg": 1}, "m": {"m": 1}, "s": {"s": 1}, "rad": {"rad": 1},
         "N": {"kg": 1, "m": 1, "s": -2}, "Pa": {"kg": 1, "m": -1, "s": -2}}
DISPLAY_UNITS = {"rad": (("deg", 180 / math.pi),), "m/s": (("km/h", 3.6),), "N": (("kN", 1e-3),),
                 "m": (("mm", 1e3),), "Pa": (("kPa", 1e-3),)}


class FMUBuildError(RuntimeError):
    """The FMU cannot be built here (no C compiler, another platform, a failed compilation)."""


def _unit_exponents(unit: str) -> dict:
    """Base-unit exponents {kg, m, s, rad: int} of a unit string of the schema ('N m^2',
    'kg/m^2', 'N s/m^3', '1/m', '1') or of this module ('N.m', 'm2')."""
    exps: dict = {}
    unit = unit.replace(".", " ")
    num, _, den = unit.partition("/")
    for part, sign in ((num, 1), (den, -1)):
        for tok in part.split():
            if tok == "1":
                continue
            sym, _, p = tok.partition("^")
            if not p:
                digits = "".join(ch for ch in sym if ch.isdigit())
                sym, p = sym.rstrip("0123456789"), digits or "1"
            if sym not in _BASE:
                raise FMUBuildError(f"unit {unit!r}: no FMI base units known for {sym!r} (tirecasadi/fmu/__init__.py)")
            for b, e in _BASE[sym].items():
                exps[b] = exps.get(b, 0) + sign * int(p) * e
    return {b: e for b, e in exps.items() if e}


def fmi_unit(unit: str) -> str:
    """The FMI unit name of a schema unit: 'N m^2' -> 'N.m2', 'kg/m^2' -> 'kg/m2', '1' -> '1'."""
    out = []
    num, _, den = unit.partition("/")
    for tok in num.split():
        out.append(tok.replace("^", ""))
    name = ".".join(out) or "1"
    if den:
        name += "/" + ".".join(t.replace("^", "") for t in den.split())
    return name


def _fmt(x: float) -> str:
    return repr(float(x))


def _units(units) -> list:
    """The UnitDefinitions of the template: name, base-unit exponents, display units."""
    return [{"name": u, "base": list(_unit_exponents(u).items()),
             "display": [{"name": n, "factor": _fmt(f)} for n, f in DISPLAY_UNITS.get(u, ())]}
            for u in sorted(units)]


def _variables(tire_vector, speed_max: float | None = None, starts: dict | None = None,
               overrides=frozenset()) -> list:
    """The ModelVariables of the template, in index order: inputs, outputs, status, parameters."""
    rows = []

    def var(name, vr, causality, variability, desc, type_="Real", unit=None, start=None, initial=None, lo=None,
            hi=None, display=None):
        rows.append({"index": len(rows) + 1, "name": name, "vr": vr, "causality": causality,
                     "variability": variability, "initial": initial, "description": desc, "type": type_,
                     "unit": unit, "display": display, "min": None if lo is None else _fmt(lo),
                     "max": None if hi is None else _fmt(hi), "start": None if start is None else _fmt(start)})

    for k, (name, unit, start, desc, (lo, hi)) in enumerate(INPUTS):
        start = (starts or {}).get(name, start)
        if name == "V" and speed_max is not None:
            desc += f"; {speed_max:.4g} m/s for the parameters' start values"
        var(name, VR_INPUT0 + k, "input", "continuous", desc, unit=unit, start=start, lo=lo, hi=hi,
            display={"gamma": "deg", "V": "km/h"}.get(name))
    for k, (name, unit, desc) in enumerate(OUTPUTS):
        var(name, VR_OUTPUT0 + k, "output", "continuous", desc, unit=fmi_unit(unit), initial="calculated")
    var(STATUS[0], VR_STATUS, "output", "discrete", STATUS[1], type_="Integer", initial="calculated")
    var(USE_DEFLECTION[0], VR_USE_DEFLECTION, "parameter", "fixed", USE_DEFLECTION[1], type_="Boolean",
        initial="exact")
    for k, (name, section, unit, _lo, _hi, _li, _hi_i, meaning) in enumerate(layout.TIRE):
        lo, hi = layout.TIRE_RANGE[name]
        if name in layout.DERIVED and name not in overrides:
            # computed by the wrapper from its sources (tc_tire_derived, the rule of tirecasadi.Tire)
            var(f"tire.{name}", VR_TIRE0 + k, "calculatedParameter", "fixed",
                f"{meaning} [{section}]; derived: {layout.DERIVED[name][1]}", unit=fmi_unit(unit),
                initial="calculated")
        else:
            var(f"tire.{name}", VR_TIRE0 + k, "parameter", "fixed", f"{meaning} [{section}]", unit=fmi_unit(unit),
                start=tire_vector[k], initial="exact", lo=lo, hi=hi)
    return rows


def model_description(**context) -> str:
    """modelDescription.xml from the jinja2 template (modelDescription.xml.j2; values escaped)."""
    try:
        import jinja2
    except ImportError:
        raise FMUBuildError("building an FMU needs jinja2 (pip install 'tirecasadi[fmu]')") from None
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(FMU_DIR)), autoescape=True, trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True, undefined=jinja2.StrictUndefined)
    return env.get_template(TEMPLATE.name).render(**context)


def start_values(tire, basis=None, foundation=None, ends=None) -> dict:
    """The inputs' start values: INPUTS', and delta the deflection at them (a consistent pair: by
    the FMU's own solve, basis, foundation and ends as in build_fmu)."""
    from ..solve import solve
    starts = {n: s for n, _u, s, *_r in INPUTS}
    starts["delta"] = solve(tire, starts["Fz"], inclination=starts["gamma"], speed=starts["V"], basis=basis,
                            foundation=foundation, ends=ends).deflection
    return starts


def _c_array(ctype, name, values) -> str:
    return f"static const {ctype} {name}[] = {{{', '.join(values)}}};"


def _c_double(x) -> str:
    x = float(x)
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    return repr(x)


def _config_header(guid: str, model_identifier: str, description: str, starts: dict, belt=None,
                   overrides=frozenset()) -> str:
    """tirecasadi_fmu_config.h: what the wrapper takes from this module (one source with the XML)."""
    L = [f"/* GENERATED by tirecasadi.fmu.build_fmu - do not edit (see tirecasadi/fmu/__init__.py) */",
         "#ifndef TIRECASADI_FMU_CONFIG_H", "#define TIRECASADI_FMU_CONFIG_H", "#include <math.h>",
         '#include "tirecasadi_layout.h"',
         f"#define FMU_GUID {_cstr(guid)}", f"#define FMU_MODEL_IDENTIFIER {_cstr(model_identifier)}",
         f"#define FMU_DESCRIPTION {_cstr(description)}", f"#define FMU_TABLE_FILE {_cstr(TABLE_FILE)}",
         f"#define FMU_PREPARE_THREADS {PREPARE_THREADS}",
         f"#define FMU_N_IN {len(INPUTS)}", f"#define FMU_N_OUT {len(OUTPUTS)}",
         f"#define FMU_VR_IN0 {VR_INPUT0}u", f"#define FMU_VR_OUT0 {VR_OUTPUT0}u",
         f"#define FMU_VR_TIRE0 {VR_TIRE0}u", f"#define FMU_VR_STATUS {VR_STATUS}u",
         f"#define FMU_STATUS_NONE {STATUS_NONE}", f"#define FMU_VR_USE_DEFLECTION {VR_USE_DEFLECTION}u",
         # the contact belt: the weak form on basis (NX, NY) with the foundation code, or the paper's
         # scheme (NX 0; tc_solve)
         f"#define FMU_BELT_NX {belt[0][0] if belt else 0}", f"#define FMU_BELT_NY {belt[0][1] if belt else 0}",
         f"#define FMU_BELT_FOUNDATION {belt[1] if belt else 0}"]
    L += [f"#define FMU_IN_{n} {k}" for k, (n, *_r) in enumerate(INPUTS)]
    L += [f"#define FMU_IN_START {{{', '.join(_c_double(starts[n]) for n, *_r in INPUTS)}}}"]
    L += [f"#define FMU_OUT_{n} {k}" for k, (n, *_r) in enumerate(OUTPUTS) if "." not in n]
    L += [f"#define FMU_OUT_REPORT0 {[o[0] for o in OUTPUTS].index('report.' + REPORT_OUTPUTS[0])}",
          f"#define FMU_N_REPORT_OUT {len(REPORT_OUTPUTS)}",
          _c_array("int", "FMU_REPORT_INDEX", (f"TC_REPORT_{n}" for n in REPORT_OUTPUTS))]
    # the tire's rules are the library's (tc_check_tire: its bounds and ranges from the schema header)
    L += [
          # the derived parameters (layout DERIVED): their places and whether this tire overrides them
          _c_array("int", "FMU_DERIVED_TIRE", (f"TC_TIRE_{n}" for n in layout.DERIVED)),
          _c_array("int", "FMU_DERIVED_OVERRIDE", (str(int(n in overrides)) for n in layout.DERIVED)),
          "#endif", ""]
    return "\n".join(L)


def _cstr(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _compiler(cc: str | None) -> str:
    cc = cc or os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise FMUBuildError("no C compiler found (install gcc or set CC): the FMU's binary is compiled from the "
                            "generated C")
    return cc


def _sources() -> list[Path]:
    return compiled.sources() + [FMU_DIR / WRAPPER_C]


def _compile(tmp: Path, so: Path, cc: str, verbose: bool) -> None:
    """The shared library by the one compile helper (tirecasadi/_build.py): each source to an
    object (in parallel), hidden visibility, linked with only fmi2* exported."""
    script = tmp / "exports.map"
    script.write_text("{ global: fmi2*; local: *; };\n")
    try:
        _build.compile_shared(_sources(), [tmp, compiled.generated_dir(), compiled.CSRC, FMI2_DIR], so, cc=cc,
                              cflags=("-fvisibility=hidden",), ldflags=(f"-Wl,--version-script={script}",),
                              verbose=verbose, echo=lambda line: print(line, file=sys.stderr))
    except RuntimeError as e:
        raise FMUBuildError(str(e)) from None


def _guid(prep: np.ndarray, model_identifier: str) -> str:
    h = hashlib.sha256()
    for p in _sources() + [TEMPLATE, Path(__file__)]:
        h.update(p.read_bytes())
    h.update(np.asarray(prep, "<f8").tobytes())
    h.update(model_identifier.encode())
    return "{" + str(uuid.UUID(bytes=h.digest()[:16], version=4)) + "}"


def build_fmu(out_path, tire=None, *, model_identifier: str = "tirecasadi", cc: str | None = None,
              verbose: bool = False, basis=None, foundation: str | None = None, ends: str | None = None) -> Path:
    """Write an FMI 2.0 FMU (co-simulation and model exchange) of the compiled solver for
    ``tire`` (default: the built-in 175SR14) to ``out_path`` (a .fmu file; a directory: <model_identifier>.fmu in it).
    ``basis``/``foundation`` as in tc.solve: by default the converged contact belt (the weak form,
    tc_solve_belt, basis (11, 6), tensionless), ``basis="paper"`` the paper's scheme (tc_solve);
    ``ends`` as in tc.solve ("junction", the default, or "clamped").
    Needs a C compiler (about 6 s); Linux x86-64 only.  Returns the path written.  Raises
    FMUBuildError if it cannot be built here."""
    from .. import condensed, inputs
    from ..tire import load_tire, tire_template

    from ..errors import InputError
    if not isinstance(model_identifier, str) or not model_identifier.isidentifier() or not model_identifier.isascii():
        raise InputError("model_identifier", f"must be a C identifier (letters, digits, _; not starting with a digit), "
                         f"got {model_identifier!r}")
    if not sys.platform.startswith("linux") or platform.machine() not in ("x86_64", "AMD64"):
        raise FMUBuildError(f"the FMU's binary is built for {PLATFORM} (Linux x86-64) only; this is "
                            f"{sys.platform} {platform.machine()}")
    tire = load_tire() if tire is None else tire
    inputs.check_tire(tire)
    from .. import belt as _belt
    chosen = _belt.choose(FORMULATION, basis, foundation)
    ends = _belt.check_ends(ends, chosen is not None)
    belt_cfg = None if chosen is None else (chosen[0], _belt.code(chosen[1], ends),
                                            f"{chosen[1]}" + (", junction ends" if ends == "junction" else ""))
    prep = np.ascontiguousarray(condensed.prepared(tire, FORMULATION), dtype="<f8")
    if prep.shape != (layout.N_PREPARED,):
        raise FMUBuildError(f"prepared tire of {prep.size} values, expected {layout.N_PREPARED}")
    out = Path(out_path)
    if out.is_dir():
        out = out / f"{model_identifier}.fmu"
    cc = _compiler(cc)
    guid = _guid(prep, model_identifier)
    scheme = (f"the contact belt's weak form on basis {belt_cfg[0]}, {belt_cfg[2]} tread" if belt_cfg else
              "the paper's scheme (67)-(70)")
    description = (f"tirecasadi {__version__}: contact pressure of a rolling cambered radial tire, "
                   f"{tire.label}, formulation {FORMULATION}, {scheme} (steady; static in time)")
    tire_vector = prep[layout.PREP_TIRE:layout.PREP_TABLE]
    starts = start_values(tire, basis, foundation, ends)
    variables = _variables(tire_vector, prep[layout.PREP_TABLE + layout.TABLE_DOMAIN_NAMES.index("speed_max")],
                           starts, overrides=tire.overrides)
    md = model_description(
        model_name=f"tirecasadi {tire.label}", guid=guid, description=description, version=__version__,
        date=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        model_identifier=model_identifier, units=_units({v["unit"] for v in variables if v["unit"]}),
        variables=variables)
    with tempfile.TemporaryDirectory(prefix="tirecasadi-fmu-") as tmpdir:
        tmp = Path(tmpdir)
        (tmp / CONFIG_H).write_text(_config_header(guid, model_identifier, description, starts, belt_cfg,
                                                      tire.overrides))
        so = tmp / f"{model_identifier}.so"
        _compile(tmp, so, cc, verbose)
        out.parent.mkdir(parents=True, exist_ok=True)
        part = out.with_name(out.name + f".{os.getpid()}.part")
        try:
            with zipfile.ZipFile(part, "w", zipfile.ZIP_DEFLATED) as z:
                z.writestr("modelDescription.xml", md)
                z.write(so, f"binaries/{PLATFORM}/{model_identifier}.so")
                z.writestr(f"resources/{TABLE_FILE}", prep.tobytes())
                z.writestr("resources/tire.toml", tire_template(tire.name, tire))
                z.writestr("documentation/index.html", _documentation(tire, description, prep))
                z.write(FMI2_DIR / "LICENSE.txt", "documentation/licenses/fmi2-headers-LICENSE.txt")
            os.replace(part, out)
        finally:
            if part.exists():
                part.unlink()
    return out


def _documentation(tire, description: str, prep) -> str:
    """documentation/index.html: the variables and status codes, from the lists above."""
    from html import escape
    speed_max = prep[layout.PREP_TABLE + layout.TABLE_DOMAIN_NAMES.index("speed_max")]

    def rows(items):
        return "\n".join(f"<tr><td><code>{escape(n)}</code></td><td>{escape(u)}</td><td>{escape(d)}</td></tr>"
                          for n, u, d in items)
    ins = rows((n, u, d) for n, u, _s, d, _r in INPUTS)
    outs = rows(list(OUTPUTS) + [(STATUS[0], "Integer", STATUS[1])])
    pars = rows([(USE_DEFLECTION[0], "Boolean", USE_DEFLECTION[1] + " (start: false)")])
    pars += rows((f"tire.{n}", fmi_unit(u), f"{m} = {float(v)!r} (range {layout.TIRE_RANGE[n][0]:g} to "
                 f"{layout.TIRE_RANGE[n][1]:g})")
                for (n, _sec, u, *_b, m), v in zip(layout.TIRE, prep[layout.PREP_TIRE:layout.PREP_TABLE]))
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{escape(tire.label)} (tirecasadi FMU)</title></head><body>
<h1>tirecasadi FMU: {escape(tire.label)}</h1>
<p>{escape(description)}.  FMI 2.0 co-simulation and model exchange, Linux x86-64.  The model is
static (no states): the outputs are the steady contact at the current inputs (direct feedthrough),
solved when they are asked for after an input changed; a co-simulation step holds the inputs set
before it.  In model exchange, <code>status</code> changes at step events
(fmi2CompletedIntegratorStep asks for one).  Valid for |gamma| &lt;= 6 deg, 0 &lt;= V &lt;= {speed_max:.6g} m/s, loads from
tc.min_load(tire, camber) up to the load at theta0 = 0.5.  A bad input (Fz &lt;= 0, V &lt; 0, not finite)
is fmi2Error; a step outside the envelope or not converged is fmi2Warning with the outputs held and
<code>status</code> set.  Changed parameters rebuild the ring table at fmi2ExitInitializationMode
(about 1 s).  See docs/fmu.md of tirecasadi.</p>
<h2>Inputs</h2><table>{ins}</table>
<h2>Outputs (ISO 8855 axes: X forward, Y left, Z up)</h2><table>{outs}</table>
<h2>Parameters</h2><table>{pars}</table>
<p>The FMI 2.0 headers: licenses/fmi2-headers-LICENSE.txt (2-clause BSD, Modelica Association).</p>
</body></html>
"""


def main(argv=None) -> int:
    """python -m tirecasadi.fmu OUT.fmu [--tire FILE] [--model-identifier ID]"""
    import argparse
    ap = argparse.ArgumentParser(prog="python -m tirecasadi.fmu",
                                 description="Write an FMI 2.0 FMU (co-simulation and model exchange, Linux x86-64) of the compiled solver.")
    ap.add_argument("out", help="the .fmu file to write")
    ap.add_argument("--tire", default=None, help="tire parameter file, TOML (default: the built-in 175SR14)")
    ap.add_argument("--model-identifier", dest="model_identifier", default="tirecasadi")
    ap.add_argument("--verbose", action="store_true", help="print the compiler commands")
    args = ap.parse_args(argv)
    from ..tire import load_tire
    try:
        path = build_fmu(args.out, load_tire(args.tire) if args.tire else None,
                         model_identifier=args.model_identifier, verbose=args.verbose)
    except (FMUBuildError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(path)
    return 0
