"""A bridge from TYDEX / PAC2002 / MF 6.x tire property files (.tir) to a model Tire (issue 20, item 6).

`tc.tire_from_tir(path, pressure=None)` reads the file (`[SECTION]` headers, `NAME = value $comment`
lines, quoted strings, `$` / `!` comments, `{...}` tables skipped), maps its dimensions to the
model's geometry by the rules of docs/tir.md (RULES below, one line each), takes the inflation
pressure from NOMPRES (or `pressure`), keeps every other parameter of the default tire and fits the
stiffness parameters with `tc.calibrate` to the file's VERTICAL_STIFFNESS at FNOMIN (and to the
MF-Swift contact length at that deflection when the file has Q_RA1 / Q_RA2).  The file's camber
stiffness is reported beside the model's in the provenance, not fitted.  Bad files and missing
keys are InputErrors naming the file and the key; a tire outside the model's ranges is the
TireFileError of the C rules (tirecasadi.rules), with the file named.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from . import units
from .errors import InputError, TireFileError

# the default tire's construction, the reference of the geometric rules (tirecasadi/data/175SR14.toml:
# a = 0.305 m under an outer radius 0.321 m, b = 0.120 m for a 175 mm section, r_C = rim + 0.47 of the
# section height, r_D = a - 5 mm)
A_OFFSET_BELOW_TREAD = 0.006     # undertread and half the belt, under the tread thickness H [m]
BELT_WIDTH_RATIO = 0.120 / 0.175  # belt width b over the section width (default tire)
R_C_FRACTION = 0.47              # r_C = rim radius + this fraction of the section height
R_D_BELOW_A = 0.005              # r_D = a - this [m]

RULES = {
    "a": "a = UNLOADED_RADIUS - (H + 6 mm): the tread thickness H, the undertread and half the belt "
         "(the default tire's 16 mm)",
    "b": "b = 0.686 WIDTH: the default tire's belt width over its section width (120/175 mm)",
    "r_C": "r_C = RIM_RADIUS + 0.47 (UNLOADED_RADIUS - RIM_RADIUS): the widest section point at the "
           "default tire's fraction of the section height",
    "r_D": "r_D = a - 5 mm: the carcass meets the belt edge just inside the belt radius (default tire)",
    "p": "p = the pressure argument, else NOMPRES, else the MDI header's 'Infl. pressure (Pa)' comment",
}
NEEDED = (("DIMENSION", "UNLOADED_RADIUS", "length"), ("DIMENSION", "WIDTH", "length"),
          ("DIMENSION", "RIM_RADIUS", "length"), ("VERTICAL", "FNOMIN", "force"),
          ("VERTICAL", "VERTICAL_STIFFNESS", "stiffness"))
_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_HEADER_PRESSURE = re.compile(r"infl\.?\s*pressure\s*\(\s*(pa|kpa|bar|psi)\s*\)\s*([0-9.eE+-]+)", re.I)


@dataclass
class TirFile:
    """A parsed property file: sections {SECTION: {KEY: value}} (names upper case; values float or
    str) and the `!` comment lines."""

    path: str
    sections: dict = field(default_factory=dict)
    comments: list = field(default_factory=list)

    def find(self, key: str):
        """(section, value) of the first section that has `key`, else None."""
        for sec, entries in self.sections.items():
            if key in entries:
                return sec, entries[key]
        return None


def _value(text: str):
    """A value: a quoted string (its text), a number (Fortran D exponents too) or a bare word."""
    text = text.strip()
    if text[:1] in ("'", '"'):
        end = text.find(text[0], 1)
        return text[1:end] if end > 0 else text[1:]
    for mark in ("$", "!"):
        text = text.split(mark, 1)[0]
    text = text.strip()
    try:
        return float(text.replace("D", "E").replace("d", "e"))
    except ValueError:
        return text


def read_tir(path) -> TirFile:
    """Parse a .tir file; InputError("path") for a missing, unreadable or binary file or one with
    no `KEY = value` line in a section."""
    p = Path(path)
    if not p.is_file():
        raise InputError("path", f"no .tir file {str(p)!r}")
    try:
        data = p.read_bytes()
    except OSError as e:
        raise InputError("path", f"cannot read {str(p)!r}: {e}") from None
    if b"\x00" in data:
        raise InputError("path", f"{str(p)!r} is a binary file, not a .tir property file (text)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")        # comments in a local code page
    tf = TirFile(str(p))
    section, table = None, False
    for raw in text.splitlines():
        line = raw.strip()
        if not line or line.startswith("$"):
            continue
        if line.startswith("!"):
            tf.comments.append(line[1:].strip())
            continue
        if line.startswith("["):
            section = line[1:line.find("]")].strip().upper() if "]" in line else line[1:].strip().upper()
            tf.sections.setdefault(section, {})
            table = False
            continue
        if line.startswith("{"):
            table = True                     # a table ({x y} rows) until the next section
            continue
        if table or section is None or "=" not in line:
            continue
        key, rest = line.split("=", 1)
        key = key.strip().upper()
        if _KEY.match(key):
            tf.sections[section][key] = _value(rest)
    if not any(tf.sections.values()):
        raise InputError("path", f"{str(p)!r} has no [SECTION] with KEY = value lines: not a .tir property file")
    return tf


def _unit_factor(tf: TirFile, name: str, default: str, target: str) -> float:
    """The factor from the file's [UNITS] NAME (LENGTH, FORCE, PRESSURE) to SI."""
    unit = tf.sections.get("UNITS", {}).get(name, default)
    if not isinstance(unit, str) or not unit:
        raise InputError(name, f"[UNITS] {name} = {unit!r} in {tf.path} is not a unit name")
    ureg = units.registry()
    try:
        return float(ureg.Quantity(1.0, unit.strip().lower()).m_as(target))
    except Exception as e:  # noqa: BLE001 - pint's undefined unit or dimensionality
        raise InputError(name, f"[UNITS] {name} = {unit!r} in {tf.path} is not a unit of {target} "
                         f"({type(e).__name__})") from None


def _number(tf: TirFile, section: str, key: str):
    got = tf.find(key)
    if got is None:
        raise InputError(key, f"missing from {tf.path} (expected in [{section}])")
    sec, v = got
    if not isinstance(v, float) or not math.isfinite(v):
        raise InputError(key, f"[{sec}] {key} = {v!r} in {tf.path} is not a finite number")
    return v


def _optional(tf: TirFile, key: str, default=None):
    got = tf.find(key)
    return got[1] if got is not None and isinstance(got[1], float) else default


def _pressure(tf: TirFile, pressure, f_pressure: float):
    """(p [Pa], where it came from)."""
    if pressure is not None:
        from . import inputs
        pressure = inputs.si("pressure", pressure)        # a number (Pa) or a pint quantity of pressure
        if isinstance(pressure, bool) or not isinstance(pressure, (int, float)):
            raise InputError("pressure", f"must be a number in Pa or a pint quantity, got {pressure!r}")
        inputs.check_real("pressure", float(pressure))
        if not pressure > 0:
            raise InputError("pressure", f"must be > 0 Pa, got {pressure!r}")
        return float(pressure), "the pressure argument"
    got = tf.find("NOMPRES")
    if got is not None:
        v = got[1]
        if not isinstance(v, float) or not v > 0:
            raise InputError("NOMPRES", f"[{got[0]}] NOMPRES = {v!r} in {tf.path} is not a positive number")
        return v * f_pressure, f"[{got[0]}] NOMPRES"
    for c in tf.comments:
        m = _HEADER_PRESSURE.search(c)
        if m:
            try:
                v = float(m.group(2))
            except ValueError:
                continue
            unit = {"pa": "pascal", "kpa": "kilopascal", "bar": "bar", "psi": "psi"}[m.group(1).lower()]
            return float(units.registry().Quantity(v, unit).m_as("pascal")), f"the header comment '{' '.join(c.split())}'"
    raise InputError("NOMPRES", f"missing from {tf.path} (an MF 6.x key of [OPERATING_CONDITIONS]; PAC2002 "
                     "files have none): give the inflation pressure, tire_from_tir(path, pressure=...) [Pa] "
                     "or --pressure")


def camber_stiffness(tf: TirFile, fz: float, f_force: float = 1.0):
    """(dFy/dgamma [N/rad] of the file at Fz = fz [N], alpha = 0, gamma = 0 (TYDEX W axes: as the
    model's ISO Fy against the inclination), the formula used), or (None, why).  MF 6.x (PKY6):
    K_ygamma0 = Fz (PKY6 + PKY7 dfz) at the nominal pressure; PAC2002: K_yalpha PHY3 + Fz (PVY3 +
    PVY4 dfz), K_yalpha = PKY1 Fz0 sin(2 atan(Fz / (PKY2 Fz0))) (the camber shift of alpha times
    the cornering stiffness plus the vertical shift's camber term), every scaling factor 1."""
    fz0 = _optional(tf, "FNOMIN")
    if fz0 is None:
        return None, "no FNOMIN"
    fz0 *= f_force
    dfz = (fz - fz0) / fz0
    pky6 = _optional(tf, "PKY6")
    fittyp = _optional(tf, "FITTYP")
    if pky6 is not None and (fittyp is None or fittyp >= 60):
        k = fz * (pky6 + _optional(tf, "PKY7", 0.0) * dfz)
        return k, "MF 6.x: Fz (PKY6 + PKY7 dfz)"
    need = [k for k in ("PKY1", "PKY2", "PHY3", "PVY3") if _optional(tf, k) is None]
    if need:
        return None, "the file has no " + ", ".join(need)
    kya = _optional(tf, "PKY1") * fz0 * math.sin(2 * math.atan(fz / (_optional(tf, "PKY2") * fz0)))
    k = kya * _optional(tf, "PHY3") + fz * (_optional(tf, "PVY3") + _optional(tf, "PVY4", 0.0) * dfz)
    return k, "PAC2002: K_yalpha PHY3 + Fz (PVY3 + PVY4 dfz), K_yalpha = PKY1 Fz0 sin(2 atan(Fz/(PKY2 Fz0)))"


def contact_length(tf: TirFile, deflection: float, r0: float, f_length: float = 1.0):
    """2 a of the MF-Swift contact patch, a = R0 (Q_RA2 rho/R0 + Q_RA1 sqrt(rho/R0)) at the
    deflection rho, when the file has Q_RA1 and Q_RA2 ([CONTACT_PATCH]); else None."""
    q1, q2 = _optional(tf, "Q_RA1"), _optional(tf, "Q_RA2")
    if q1 is None or q2 is None:
        return None
    x = deflection / r0
    return 2 * r0 * (q2 * x + q1 * math.sqrt(x))


def tire_from_tir(path, pressure=None, *, ends: str | None = None, name: str | None = None):
    """A Tire from a TYDEX / PAC2002 / MF 6.x property file (docs/tir.md): the geometry from the file's
    dimensions, the pressure from `pressure` [Pa or a pint quantity] or NOMPRES, the stiffness fitted by
    tc.calibrate to VERTICAL_STIFFNESS at FNOMIN (K_r0; K_t and D_x with the MF-Swift contact length
    too when the file has it), every other parameter the default tire's.  `ends`: tc.calibrate's (default: the model's
    default, the junction).  The Tire's provenance names the file, its key values, the rules, the fit's
    residuals and the file's camber stiffness beside the model's.  Raises InputError (a bad file or
    key, naming it), TireFileError (a mapped tire outside the model's ranges: the C rules' message)
    and CalibrationError (the model cannot meet the file's stiffness)."""
    from . import belt
    from .calibration import calibrate
    from .tire import load_tire
    tf = read_tir(path)
    fl = _unit_factor(tf, "LENGTH", "meter", "meter")
    ff = _unit_factor(tf, "FORCE", "newton", "newton")
    fp = _unit_factor(tf, "PRESSURE", "pascal", "pascal")
    vals = {}
    for sec, key, kind in NEEDED:
        v = _number(tf, sec, key) * {"length": fl, "force": ff, "stiffness": ff / fl}[kind]
        if not v > 0:
            raise InputError(key, f"must be > 0, got {v!r} (SI) in {tf.path}")
        vals[key] = v
    r0, rim, width, fz, kz = (vals[k] for k in ("UNLOADED_RADIUS", "RIM_RADIUS", "WIDTH", "FNOMIN",
                                                  "VERTICAL_STIFFNESS"))
    if not rim < r0:
        raise InputError("RIM_RADIUS", f"= {rim:.6g} m must be below UNLOADED_RADIUS = {r0:.6g} m in {tf.path}")
    ar = _optional(tf, "ASPECT_RATIO")
    p, p_from = _pressure(tf, pressure, fp)
    ends = belt.check_ends(ends, True)
    base = load_tire()
    height = r0 - rim
    a = r0 - (base.H + A_OFFSET_BELOW_TREAD)
    geometry = {"a": a, "b": BELT_WIDTH_RATIO * width, "r_C": rim + R_C_FRACTION * height, "r_D": a - R_D_BELOW_A,
                "p": p}
    fmt = _optional(tf, "FITTYP")
    kind = tf.find("PROPERTY_FILE_FORMAT")
    label = name or Path(tf.path).stem
    lines = [f"from {Path(tf.path).name} ({kind[1] if kind else 'format not stated'}"
             + (f", FITTYP {fmt:g}" if fmt is not None else "") + ") by tc.tire_from_tir (docs/tir.md)",
             f"file: UNLOADED_RADIUS {r0:.6g} m, WIDTH {width:.6g} m, ASPECT_RATIO "
             + (f"{ar:.6g}" if ar is not None else "-") + f", RIM_RADIUS {rim:.6g} m, FNOMIN {fz:.6g} N, "
             f"VERTICAL_STIFFNESS {kz:.6g} N/m, pressure {p:.6g} Pa from {p_from}"]
    if ar is not None and abs(ar * width / height - 1) > 0.10:
        lines.append(f"note: the file's radii give a section height {1e3 * height:.4g} mm, its ASPECT_RATIO x WIDTH "
                     f"{1e3 * ar * width:.4g} mm ({100 * (ar * width / height - 1):+.3g} %); the rules use the radii")
    lines += [f"rule {k}: {RULES[k]} = {v:.6g}" for k, v in geometry.items() if k != "p"]
    lines.append("kept from the default tire " + base.label + ": every other parameter (phi_D, Gamma, rho, "
                 "kappa_r, xi_s, K_s, K_t, the contact belt, the tread; K_r0 is fitted below)")
    notes = dict(base.notes)
    for k in geometry:
        notes[k] = f"{RULES[k]} ({Path(tf.path).name})"
    try:
        start = base.replace(name=label, notes=notes, provenance="\n".join(lines), **geometry)
        from .tire import check_physical
        check_physical(start)
    except TireFileError as e:
        raise TireFileError(e.argument, f"{str(e).split(': ', 1)[-1]} (the tire mapped from {tf.path} by "
                            "docs/tir.md's rules is outside the model's ranges)") from None
    # one measurement, one parameter: the sidewall's radial stiffness K_r0 (what a tire's vertical
    # stiffness is made of beside the inflation; K_t alone cannot soften the 185/80R14 on the junction
    # ends, and K_t with D_x is under-determined and walks into tires whose table has a pole,
    # docs/tir.md); with a contact length too, tc.calibrate's default pair K_t, D_x
    targets = {"vertical_stiffness": kz}
    free = ("K_r0",)
    length = contact_length(tf, fz / kz, r0)
    if length is not None:
        targets["contact_length"] = length
        free = ("K_t", "D_x")
    r = calibrate(start, load=fz, free=free, ends=ends, **targets)
    t = r.tire
    extra = []
    if length is None:
        extra.append("contact length: not fitted (the file has no [CONTACT_PATCH] Q_RA1/Q_RA2); the model gives "
                     f"{1e3 * r.achieved.get('contact_length', _model_length(t, fz, ends)):.4g} mm at FNOMIN")
    k_file, how = camber_stiffness(tf, fz, ff)
    k_model = _model_camber_stiffness(t, fz, ends)
    file_text = (f"{k_file:.6g} N/rad ({k_file * math.pi / 180:.4g} N/deg; {how})" if k_file is not None
                 else f"not computed ({how})")
    extra.append(f"camber stiffness dFy/dgamma at FNOMIN (ISO / TYDEX W axes), not fitted: file {file_text}; "
                 f"model {k_model:.6g} N/rad ({k_model * math.pi / 180:.4g} N/deg, secant at gamma = -1 deg, V = 0, "
                 f"ends={ends!r})")
    return t.replace(provenance="\n".join([t.provenance] + extra))


def _model_length(t, fz, ends) -> float:
    from .calibration import metrics
    return metrics(t, fz, ends)["contact_length"]


def _model_camber_stiffness(t, fz, ends) -> float:
    """The model's dFy/dgamma [N/rad] at fz: the secant at gamma = -1 deg, V = 0 (ISO Fy)."""
    from .solve import solve
    g = -math.radians(1.0)
    kw = {"basis": "paper", "ends": "clamped"} if ends == "clamped" else {"ends": ends}
    s = solve(t, fz, inclination=g, speed=0.0, **kw)
    return s.iso.Fy / g
