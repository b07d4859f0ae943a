"""Tire parameters: one TOML file per tire, SI units, validated on load."""
from __future__ import annotations

import dataclasses
import json
import math
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

from . import condensed, layout, rules, units
from .errors import TireFileError


# name: (section, unit, bound text, meaning), in the parameter-vector order of the compiled
# solver (the schema: tirecasadi.layout.TIRE, from derive/layout.py); the bounds are checked in C
# (tirecasadi.rules: tc_check_tire)
SPEC = {name: (section, unit, rules.bound_text(name), meaning)
        for name, section, unit, lo, hi, li, hi_i, meaning in layout.TIRE}
PARAM_NAMES = tuple(SPEC)


@dataclass(frozen=True)
class Tire:
    """Parameters of one tire at one inflation pressure, SI units (see docs/model.md)."""

    # the fields: the name, then every tire parameter of the schema in its order (layout TIRE, the
    # one list: a new parameter in derive/layout.py is a field here), then the bookkeeping below
    __annotations__ = {"name": str, **{k: float for k in PARAM_NAMES}}
    notes: dict = dataclasses.field(default_factory=dict, compare=False, repr=False)
    # the derived parameters (layout DERIVED) set explicitly instead of computed by their rule
    overrides: frozenset = dataclasses.field(default=frozenset(), compare=False, repr=False)
    # where the values come from, as text (a .tir file's mapping, a calibration's targets and
    # achieved values); a tire file keeps it as [tire] provenance
    provenance: str = dataclasses.field(default="", compare=False, repr=False)

    def __post_init__(self):
        # the values' types here; the rules (bounds, cross rules, ranges) are C's, run by build(),
        # load_tire and every entry (tirecasadi.rules): a Tire does not call the library itself
        for k in PARAM_NAMES:
            _check_value(k, getattr(self, k))
        check_derived(self)
        object.__setattr__(self, "_vector", tuple(float(getattr(self, k)) for k in PARAM_NAMES))
        # the hash of the parameters, once: every solve looks the tire up (not of the name, whose str
        # hash differs between processes: a Tire pickled to a Dask worker keeps this one)
        object.__setattr__(self, "_hash", hash(self._vector))

    def __hash__(self) -> int:
        return self._hash

    @property
    def label(self) -> str:
        """The tire's name with its inflation pressure, for outputs ("175SR14 @ 0.18 MPa")."""
        return f"{self.name} @ {self.p / 1e6:.3g} MPa"

    def vector(self):
        """Parameter vector in PARAM_NAMES order (input of the compiled solver)."""
        return list(self._vector)

    def to_toml(self, path=None) -> str:
        """The tire file of this tire (tire_template: every key with its value, unit, range and note;
        the derived parameters that are overrides written as such), which load_tire reads back equal.
        Written to ``path`` when given (through a temporary file beside it)."""
        text = tire_template(self.name, self)
        if path is not None:
            import os
            import tempfile
            from pathlib import Path
            target = Path(path)
            fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent if str(target.parent) else ".")
            try:
                with os.fdopen(fd, "w", newline="") as fh:
                    fh.write(text)
                os.replace(tmp, target)
            except BaseException:
                if os.path.exists(tmp):
                    os.unlink(tmp)
                raise
        return text

    def replace(self, **changes) -> "Tire":
        """A copy with some parameters changed (validated).  The derived parameters (layout
        DERIVED: D_yy, I, D_z, D_xy, D_ss) follow their sources: replace(D_x=...) updates D_yy
        (and D_xy, D_ss through it), replace(b=...) updates D_yy, I and D_z.  Giving a derived
        parameter sets it as an override; giving it None derives it again."""
        name = changes.pop("name", self.name)
        notes = changes.pop("notes", self.notes)
        provenance = changes.pop("provenance", self.provenance)
        unknown = sorted(set(changes) - set(PARAM_NAMES))
        if unknown:
            raise TypeError(f"replace() got unknown parameter(s) {unknown}")
        values = {k: getattr(self, k) for k in PARAM_NAMES}
        overrides = set(self.overrides)
        for k, v in changes.items():
            if k in DERIVED:
                if v is None:
                    overrides.discard(k)
                    continue
                overrides.add(k)
            values[k] = v
        return build(name, values, overrides, notes, provenance)

    def derived(self, key: str) -> bool:
        """Whether `key` is computed by its rule (layout DERIVED), not set explicitly."""
        return key in DERIVED and key not in self.overrides

    @property
    def N_x(self) -> float:
        """Eq (36): widthwise inflation membrane force [N/m] (generated ring_expr)."""
        return float(self._prestress()[0])

    @property
    def N_y(self) -> float:
        """Eq (37): circumferential inflation membrane force [N/m] (generated ring_expr)."""
        return float(self._prestress()[1])

    def membrane_stiffness(self, formulation: str = "consistent") -> float:
        """h E_y [N/m] of the contact belt: the steel plies and the carcass by lamination theory
        (consistent) or eq (41) as printed (paper); generated contact_expr."""
        from .generated import contact_expr as cx
        if formulation == "consistent":
            return float(cx.membrane_stiffness_laminate(self.E_c, self.A_c, self.n_c, self.h, self.E_m,
                                                        self.alpha0, self.S_k)[0])
        return float(cx.membrane_stiffness_paper(self.h, self.E_m, self.alpha0)[0])

    def _prestress(self):
        from .generated import ring_expr
        return ring_expr.membrane_prestress(self.p, self.r_C, self.r_D, self.phi_D, self.b)


DERIVED = layout.DERIVED


def _check_value(k, x) -> None:
    """A parameter's value is a real number (its bounds are tc_check_tire's rule)."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise TireFileError(k, f"must be a number in {SPEC[k][1]}, got {x!r}")


def derive_values(values: dict, overrides=()) -> dict:
    """All parameters, the derived ones (layout DERIVED) computed from their sources by the
    schema's one rule (the generated tire_derived Function, also in the C library), except the
    overrides, which keep their given values."""
    vec = tuple(float(values.get(k, 0.0)) for k in PARAM_NAMES)
    mask = tuple(1.0 if k in overrides else 0.0 for k in DERIVED)
    return dict(zip(PARAM_NAMES, _derived(vec, mask)))


@lru_cache(maxsize=256)
def _derived(vec: tuple, mask: tuple) -> tuple:
    """The tire_derived Function at (vec, mask), once per distinct tire: build() and the Tire's own
    check_derived ask for the same values."""
    from . import functions
    return tuple(map(float, functions.get("tire_derived")(list(vec), list(mask)).full().ravel()))


def _sources(k) -> str:
    return ", ".join(f"{SPEC[n][0]}.{n}" for n in DERIVED[k][0])


def _agrees(k, v: float, rule: float, where: str = "") -> None:
    """A derived parameter's given value v against its rule's: within DERIVED_TOL, else the
    TireFileError naming the key, its rule and its sources."""
    # (a rule that is not finite comes from a source out of its bounds: tc_check_tire names the source)
    if math.isfinite(rule) and not abs(v - rule) <= layout.DERIVED_TOL * abs(rule):
        raise TireFileError(f"{SPEC[k][0]}.{k}", f"= {v:.6g} {SPEC[k][1]}{where} contradicts its rule {DERIVED[k][1]} "
                            f"= {rule:.6g} from {_sources(k)} ({100 * (v / rule - 1):+.3g} %, tolerance "
                            f"{100 * layout.DERIVED_TOL:g} %); leave it out to derive it, or mark it "
                            "`override = true`")


def check_derived(t: Tire) -> None:
    """A derived parameter that is not an override must agree with its rule (DERIVED_TOL)."""
    values = {k: getattr(t, k) for k in PARAM_NAMES}
    rule = derive_values(values, t.overrides)
    for k in DERIVED:
        if k not in t.overrides:
            _agrees(k, values[k], rule[k])


def build(name: str, values: dict, overrides=(), notes=None, provenance: str = "") -> Tire:
    """A Tire from its parameters: the sources checked, the derived parameters computed unless
    overridden (a derived value given in `values` but not an override is replaced by its rule's)."""
    overrides = frozenset(overrides)
    for k in PARAM_NAMES:
        if k not in DERIVED or k in overrides:
            if k not in values:
                raise TireFileError(f"{SPEC[k][0]}.{k}", "missing")
            _check_value(k, values[k])
    full = derive_values(values, overrides)
    t = Tire(name=name, notes=dict(notes or {}), overrides=overrides, provenance=str(provenance or ""), **full)
    validate(t)
    return t


def validate(t: Tire) -> None:
    """The rules every tire meets (tc_check_tire, level "value": bounds and cross rules)."""
    rules.check(t, "value")


_LIMITS: dict = {}


def speed_limit(tire, formulation) -> tuple:
    """(V_max, V_c): the model's speed limit and the standing-wave onset [m/s] (per tire)."""
    lim = _LIMITS.get((tire, formulation))
    if lim is None:
        vc = rules.critical_speed(tire) if formulation == "consistent" else None   # the rule's own scan
        vc = condensed.critical_speed(tire.vector(), formulation) if vc is None else vc
        lim = _LIMITS[(tire, formulation)] = (layout.CONSTANTS["SPEED_MAX_FRACTION"] * vc, vc)
    return lim


def check_physical(t: Tire) -> None:
    """The rules a tire the model runs on meets (tc_check_tire, level "physical"): also the physical
    ranges (layout TIRE_RANGE), D inside the belt and a standing-wave onset of at least
    CRITICAL_SPEED_MIN (docs/model.md, "Tire files").  Run by load_tire and by every solve."""
    rules.check(t, "physical")


def tire_template(name: str = "my tire", tire: Tire | None = None) -> str:
    """A commented tire file: every key of the schema in its section, with the value of `tire`
    (default: the 175SR14), the unit (any unit of the same dimension is accepted), the physical
    range and the default's source note.  `tirecasadi tire init FILE` writes it."""
    base = load_tire()
    values = base if tire is None else tire
    source = f"the default {base.label}" if tire is None else tire.label
    lines = [f"# tirecasadi tire file (template written from {source}).",
             "# Replace the values with your tire's; any unit of the right dimension works",
             '# (e.g. { value = 180, unit = "kPa" }).  Keep the keys.  Then fit the free',
             "# parameters to your measurements: tirecasadi tire calibrate FILE --load ... or",
             "# tc.calibrate(tc.load_tire(FILE), load=..., vertical_stiffness=..., contact_length=...).",
             ""]
    if tire is not None and tire.provenance:
        lines += ["# provenance:"] + [f"#   {line}" for line in tire.provenance.splitlines()] + [""]
    lines += ["[tire]", f"name = {json.dumps(name)}"]
    if tire is not None and tire.provenance:
        lines.append(f"provenance = {json.dumps(tire.provenance)}")
    section = None
    for key, (sec, unit, _, meaning) in SPEC.items():
        if sec != section:
            lines += ["", f"[{sec}]"]
            section = sec
        lo, hi = layout.TIRE_RANGE[key]
        lines.append(f"# {meaning}; physical range [{lo:g}, {hi:g}] {unit}")
        if tire is None:
            note = base.notes.get(key, "")
            if note:
                lines.append(f"#   default's source: {note}")
        note = tire.notes.get(key, "") if tire is not None else ""
        entry = f'{key} = {{ value = {getattr(values, key)!r}, unit = "{unit}"' + (f", note = {json.dumps(note)}" if note else "")
        if key in DERIVED and values.derived(key):
            lines.append(f"#   derived: {DERIVED[key][1]} (from {_sources(key)}); to set it, uncomment:")
            lines.append(f"# {entry}, override = true }}")
        elif key in DERIVED:
            lines.append(f"#   derived by {DERIVED[key][1]}, set here instead (override)")
            lines.append(f"{entry}, override = true }}")
        else:
            lines.append(f"{entry} }}")
    return "\n".join(lines) + "\n"


def load_tire(path: str | Path | None = None) -> Tire:
    """Load a tire TOML file; without a path, the default 175SR14 at 0.18 MPa."""
    if path is None:
        text = resources.files("tirecasadi").joinpath("data/175SR14.toml").read_text()
        where = "175SR14.toml"
    else:
        path = Path(path)
        if not path.is_file():
            raise TireFileError("path", f"no tire file {str(path)!r}")
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError) as e:
            raise TireFileError("path", f"{str(path)!r} is not a readable text (TOML) tire file: "
                                f"{type(e).__name__}: {e}") from None
        where = str(path)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise TireFileError("path", f"{where} is not valid TOML: {e}") from None
    return tire_from_dict(doc, where)


def _to_si(full: str, val, unit: str, si_unit: str) -> float:
    """A tire file's value in any unit of the right dimension (kPa, mm, GPa, deg), in the
    schema's SI unit (pint, at this edge only)."""
    if isinstance(val, bool) or not isinstance(val, (int, float)):
        raise TireFileError(full, f"must be a number, got {val!r}")
    if not isinstance(unit, str):
        raise TireFileError(full, f"unit must be a string, got {unit!r}")
    import pint
    ureg = units.registry()
    try:
        q = ureg.Quantity(float(val), unit)
        target = ureg.Unit(si_unit if si_unit != "1" else "dimensionless")
        if si_unit == "rad" and str(q.units) not in units.ANGLE_UNITS:
            raise pint.errors.DimensionalityError(q.units, target)
        return float(q.m_as(target))
    except Exception as e:  # noqa: BLE001 - undefined units, syntax, dimensionality: all one error
        raise TireFileError(full, f"unit {unit!r} is not a unit of {si_unit!r} ({type(e).__name__})") from None


def tire_from_dict(doc: dict, where: str = "<dict>") -> Tire:
    """Build a Tire from the TOML structure {section: {name: {value, unit, note, override}}}.
    The derived parameters (layout DERIVED) are computed from their sources; one given with
    `override = true` is kept, one given without it must agree with its rule."""
    doc = dict(doc)
    meta = doc.pop("tire", {})
    name = meta.get("name", "unnamed") if isinstance(meta, dict) else "unnamed"
    provenance = meta.get("provenance", "") if isinstance(meta, dict) else ""
    if not isinstance(provenance, str):
        raise TireFileError("tire.provenance", f"must be a string, got {provenance!r}")
    values, notes, overrides = {}, {}, set()
    for section, entries in doc.items():
        if not isinstance(entries, dict):
            raise TireFileError(section, f"unknown top-level key in {where}")
        for key, entry in entries.items():
            full = f"{section}.{key}"
            if key not in SPEC or SPEC[key][0] != section:
                raise TireFileError(full, f"unknown parameter in {where}; known: "
                                    + ", ".join(f"{s[0]}.{k}" for k, s in SPEC.items()))
            if isinstance(entry, dict):
                unknown = set(entry) - {"value", "unit", "note", "override"}
                if unknown:
                    raise TireFileError(full, f"unknown field(s) {sorted(unknown)}")
                if "value" not in entry:
                    raise TireFileError(full, "has no value")
                unit = entry.get("unit", SPEC[key][1])
                val, notes[key] = entry["value"], entry.get("note", "")
                if unit != SPEC[key][1]:
                    val = _to_si(full, val, unit, SPEC[key][1])
                ov = entry.get("override", False)
                if not isinstance(ov, bool):
                    raise TireFileError(full, f"override must be true or false, got {ov!r}")
                if ov:
                    if key not in DERIVED:
                        raise TireFileError(full, "is not a derived parameter (derived: "
                                            + ", ".join(f"{SPEC[k][0]}.{k}" for k in DERIVED) + "); drop `override`")
                    overrides.add(key)
            else:
                val = entry
            if isinstance(val, bool) or not isinstance(val, (int, float)):
                raise TireFileError(full, f"must be a number, got {val!r}")
            values[key] = float(val)
    missing = [f"{SPEC[k][0]}.{k}" for k in SPEC if k not in values and (k not in DERIVED or k in overrides)]
    if missing:
        raise TireFileError(missing[0], f"missing from {where} (missing: {', '.join(missing)})")
    given = {k: values[k] for k in DERIVED if k in values and k not in overrides}
    t = build(name, values, overrides, notes, provenance)
    for k, v in given.items():       # a derived value written without override must agree with its rule
        _check_value(k, v)
        _agrees(k, v, getattr(t, k), f" in {where}")
    check_physical(t)
    return t
