"""Write generated/: SymPy expression modules, then CasADi-generated C.

    python -m derive.generate [OUTDIR]      (default: generated/)

Deterministic: running it twice gives byte-identical files (sympy and casadi
are pinned exactly in pyproject.toml; both versions are stamped in the files).
"""
from __future__ import annotations

import gzip
import json
import math
import sys
import tomllib
from pathlib import Path

import casadi as ca
import jinja2
import sympy as sp

from . import belt, contact, layout, ring, ring_kernels
from .codeprint import render_function
from .kernelprint import render_kernel

ROOT = Path(__file__).resolve().parent.parent
STAMP = "GENERATED FILE - DO NOT EDIT. Written by derive/generate.py."
TEMPLATES = Path(__file__).resolve().parent / "templates"


def _env():
    return jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), trim_blocks=True,
                              lstrip_blocks=True, keep_trailing_newline=True)


def write_ring_kernels(outdir: Path) -> None:
    """generated/ring_kernels.py and tirecasadi_ring_kernels.{c,h}: the ring's node kernels."""
    ks = [render_kernel(k) for k in ring_kernels.kernels(layout.TIRE_NAMES)]
    ctx = dict(kernels=ks, sympy_version=sp.__version__, n_coef=len(ring_kernels.RING_COEF),
               coef_index=[(str(s), i) for i, s in enumerate(ring_kernels.RING_COEF)])
    for tpl, name in (("ring_kernels.py.j2", "ring_kernels.py"), ("ring_kernels.c.j2", "tirecasadi_ring_kernels.c"),
                      ("ring_kernels.h.j2", "tirecasadi_ring_kernels.h")):
        (outdir / name).write_text(_env().get_template(tpl).render(**ctx))


def _c_number(x: float) -> str:
    return "INFINITY" if x == math.inf else repr(float(x))


def _tire_arrays() -> list:
    """The C initializers of the tire's bounds, ranges and derived mask (TC_TIRE_*)."""
    T = layout.TIRE
    return [("LOWER", [_c_number(t[3]) for t in T]), ("UPPER", [_c_number(t[4]) for t in T]),
            ("LOWER_INCL", [str(int(t[5])) for t in T]), ("UPPER_INCL", [str(int(t[6])) for t in T]),
            ("RANGE_LO", [_c_number(layout.TIRE_RANGE[t[0]][0]) for t in T]),
            ("RANGE_HI", [_c_number(layout.TIRE_RANGE[t[0]][1]) for t in T]),
            ("DERIVED_MASK", [str(int(t[0] in layout.DERIVED)) for t in T])]


def _ring_parameters() -> tuple:
    """The tire parameters the ring reads: those in its kernels' coefficients (ring_coef of each
    formulation, derive/ring_kernels.py), in TIRE order; the ring table depends on the tire through
    these only (tirecasadi/condensed.py keys it by them; the sensitivities differentiate the ring
    in them only)."""
    from . import ring_kernels as RK
    args = RK.tire_symbols(layout.TIRE_NAMES)
    used = set()
    for form in layout.FORMULATIONS:
        for e in RK.ring_coef(form, args).outs:
            used |= sp.sympify(e).free_symbols
    return tuple(n for n, a in zip(layout.TIRE_NAMES, args) if a in used)


def write_layout(outdir: Path) -> None:
    """generated/layout.py and tirecasadi_layout.h from derive/layout.py."""
    ctx = dict(tire=[tuple(t) for t in layout.TIRE], op=[tuple(o) for o in layout.OP],
               reading=[tuple(r) for r in layout.READING], readings=repr(layout.READINGS), reading_choices=repr([tuple(r) for r in layout.READING_CHOICES]), end_conditions=repr(layout.END_CONDITIONS), tire_range=repr(layout.TIRE_RANGE), derived=repr(layout.DERIVED), derived_tol=repr(layout.DERIVED_TOL), readings_items=list(layout.READINGS.items()), z=layout.Z, rows=layout.ROWS,
               ring_q=layout.RING_Q, ring_end=layout.RING_END, report=[tuple(r) for r in layout.REPORT], point=layout.POINT, grid=layout.GRID_OUT, map_extrema=layout.MAP_EXTREMA, map_state=layout.MAP_STATE, variants=_variant_rows(),
               ring_parameters=repr(_ring_parameters()), richardson=repr(layout.RICHARDSON),
               ring_mask=[int(n in _ring_parameters()) for n in layout.TIRE_NAMES],
               richardson_c=[(lv, num, den) for lv, (num, den) in sorted(layout.RICHARDSON.items())],
               domain=layout.TABLE_DOMAIN, formulations=layout.FORMULATIONS, foundations=layout.FOUNDATIONS, ends=layout.ENDS,
               belt_setup=layout.BELT_SETUP,
               sizes=list(layout.sizes().items()), groups=list(layout.groups().items()),
               constants=layout.constants(), offsets=list(layout.offsets().items()),
               tire_rules=[tuple(r) for r in layout.TIRE_RULES], rule_levels=list(layout.TIRE_RULE_LEVELS.items()),
               rule_levels_dict=repr(layout.TIRE_RULE_LEVELS),
               tire_arrays=_tire_arrays())
    (outdir / "layout.py").write_text(_env().get_template("layout.py.j2").render(**ctx).replace("inf,", "math.inf,"))
    (outdir / "tirecasadi_layout.h").write_text(_env().get_template("tirecasadi_layout.h.j2").render(**ctx))


def write_belt_rules(outdir: Path) -> None:
    """generated/tirecasadi_belt_rules.h: the Gauss-Legendre rules of the belt's weak form."""
    rules = [(n, [repr(float(v)) for v in xs], [repr(float(v)) for v in ws]) for n, (xs, ws) in belt.rules().items()]
    # the rule's size per basis, belt.rule_points, as the affine macros the C uses (checked affine)
    (x0, s0), (x1, _), (_, s1) = belt.rule_points(0, 0), belt.rule_points(1, 0), belt.rule_points(0, 1)
    assert all(belt.rule_points(i, j) == (x0 + (x1 - x0) * i, s0 + (s1 - s0) * j) for i in range(17) for j in range(9))
    (outdir / "tirecasadi_belt_rules.h").write_text(_env().get_template("belt_rules.h.j2").render(
        rules=rules, n_max=max(rules)[0], total=sum(r[0] for r in rules),
        x_slope=x1 - x0, x_off=x0, s_slope=s1 - s0, s_off=s0))


def write_expr_module(outdir: Path, filename: str, source: str, title: str, gens) -> Path:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True)
    text = env.get_template("expr_module.py.j2").render(
        source=source, title=title, sympy_version=sp.__version__,
        functions=[render_function(g) for g in gens])
    path = outdir / filename
    path.write_text(text)
    return path


def write_functions(outdir: Path) -> list:
    """generated/functions.json.gz (serialized, for the runtime; gzip without a time stamp, so
    byte-identical run to run) and tirecasadi_functions.{c,h}."""
    from . import functions
    model = functions.Model(outdir)
    fns = model.functions()
    doc = json.dumps({"generated": STAMP, "casadi": ca.__version__,
                      "functions": {k: f.serialize() for k, f in sorted(fns.items())}}, sort_keys=True, indent=0) + "\n"
    (outdir / "functions.json.gz").write_bytes(gzip.compress(doc.encode(), compresslevel=9, mtime=0))
    # one C file per Function (tcg_<name>.c/.h: a regeneration's diff reads Function by Function),
    # an umbrella header, and the registry of their names, arities and work sizes
    kernels = model.kernels(fns)
    for k in kernels:
        cg = ca.CodeGenerator(f"{k.name()}.c", {"with_header": True, "with_export": False})
        cg.add(k)
        cg.generate(str(outdir) + "/")
        for ext in ("c", "h"):
            path = outdir / f"{k.name()}.{ext}"
            path.write_text(f"/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/functions.py) "
                            f"with CasADi {ca.__version__}: the Function {k.name()} for tirecasadi/csrc "
                            f"(tirecasadi_functions.h, tirecasadi_registry.h). */\n" + path.read_text())
    families = {}
    for k in kernels:
        for i, form in enumerate(layout.FORMULATIONS):
            if k.name().endswith("_" + form):
                families.setdefault(k.name()[len("tcg_"):-len(form) - 1], [None] * len(layout.FORMULATIONS))[i] = k.name()
    assert all(None not in v for v in families.values()), families
    ctx = dict(casadi_version=ca.__version__, kernels=[(k.name(), k.n_in(), k.n_out(), k.sz_arg(), k.sz_res(), k.sz_iw(),
                                                        k.sz_w()) for k in kernels],
               families=sorted(families.items()))
    for tpl, name in (("tirecasadi_functions.h.j2", "tirecasadi_functions.h"),
                      ("tirecasadi_registry.h.j2", "tirecasadi_registry.h")):
        (outdir / name).write_text(_env().get_template(tpl).render(**ctx))
    return [k.name() for k in kernels]


def write_manifest(outdir: Path, functions: list) -> None:
    """generated/c_sources.json: the generated C and headers (tirecasadi/_build.py compiles and
    hashes exactly these, not whatever else a build tree holds)."""
    c = sorted([f"{n}.c" for n in functions] + ["tirecasadi_ring_kernels.c"])
    h = sorted([f"{n}.h" for n in functions] + ["tirecasadi_ring_kernels.h", "tirecasadi_layout.h",
                "tirecasadi_belt_rules.h", "tirecasadi_functions.h", "tirecasadi_registry.h",
                "tirecasadi_default_tire.h"])
    doc = {"generated": STAMP, "c": c, "h": h}
    (outdir / "c_sources.json").write_text(json.dumps(doc, indent=1) + "\n")


def default_tire_values(outdir: Path) -> list:
    """The default tire's parameters from tirecasadi/data/175SR14.toml (SI values), layout order,
    the derived ones (layout DERIVED) computed by the tire_derived rule unless overridden."""
    from . import functions
    doc = tomllib.loads((ROOT / "tirecasadi" / "data" / "175SR14.toml").read_text())
    entries = {k: v for sec, d in doc.items() if sec != "tire" for k, v in d.items()}
    flat = {k: float(v["value"] if isinstance(v, dict) else v) for k, v in entries.items()}
    over = [1.0 if isinstance(entries.get(k), dict) and entries[k].get("override") else 0.0 for k in layout.DERIVED]
    t, o = ca.SX.sym("tire", len(layout.TIRE_NAMES)), ca.SX.sym("override", len(layout.DERIVED))
    rule = ca.Function("tire_derived", [t, o], [functions.Model(outdir).tire_derived_rows(t, o)])
    vec = rule([flat.get(k, 0.0) for k in layout.TIRE_NAMES], over).full().ravel()
    return [float(v) for v in vec]


def c_double(v: float) -> str:
    """The shortest C literal that reads back as v: Python's round-trip repr with the exponent's
    leading zeros and plus sign dropped (1.5e-07 -> 1.5e-7; strtod reads both alike)."""
    r = repr(float(v))
    if "e" in r:
        m, e = r.split("e")
        r = f"{m}e{int(e)}"
    return r


def write_default_tire(outdir: Path) -> None:
    """The default tire's parameters and its ring tables (both formulations), built by the C
    library compiled from the files just generated (derive/table.py)."""
    from . import table
    tire = default_tire_values(outdir)
    tables = table.default_tables(outdir, tire)
    (outdir / "default_tire.json").write_text(json.dumps(
        {"generated": STAMP, "tire": dict(zip(layout.TIRE_NAMES, tire)), "tables": tables["tables"]},
        indent=0) + "\n")
    # the C header carries the default formulation's table (C users prepare others with tc_prepare)
    ctx = dict(tire=list(zip(layout.TIRE_NAMES, map(c_double, tire))),
               tables=[(f.upper(), [c_double(v) for v in tables["tables"][f]]) for f in layout.FORMULATIONS[:1]])
    (outdir / "tirecasadi_default_tire.h").write_text(_env().get_template("default_tire.h.j2").render(**ctx))


def _variant_rows() -> dict:
    """The variant table as the templates render it: the Python dict, and per code below
    TC_N_VARIANT_CODES the C's formulation code (-1: not a variant code), each reading's choice
    index (-1) and the values of the parameter-vector readings (0 where not a code)."""
    t = layout.variant_table()
    fields = layout.variant_fields()
    n_codes = 1 << (fields[-1][1] + fields[-1][2])
    rows = {"py": repr(t), "form": [], "choice": [], "param": [], "n_codes": n_codes,
            "fields": [(name, shift, ((1 << bits) - 1) << shift) for name, shift, bits in fields]}
    params = [i for i, r in enumerate(layout.READING_CHOICES) if r[1] == "param"]
    for code in range(n_codes):
        f, choices = t.get(code, (None, None))
        rows["form"].append(-1 if f is None else layout.FORMULATIONS.index(f))
        rows["choice"].append("{" + ", ".join(
            str(-1 if f is None else r[2].index(c)) for r, c in zip(layout.READING_CHOICES, choices or [None] * len(fields)))
            + "}")
        rows["param"].append("{" + ", ".join(_c_number(0.0 if f is None else float(choices[i])) for i in params) + "}")
    return rows


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    outdir = Path(argv[0]).resolve() if argv else ROOT / "generated"
    outdir.mkdir(parents=True, exist_ok=True)
    init = outdir / "__init__.py"
    init.write_text("# GENERATED FILE - DO NOT EDIT. Written by derive/generate.py.\n"
                    '"""Output of derive/: the schema, SymPy-derived expressions and kernels, CasADi Functions."""\n')
    write_expr_module(outdir, "ring_expr.py", "ring.py",
                      "Contact-free belt (paper eqs 1-24, 36-37): derived expressions.", ring.functions())
    write_expr_module(outdir, "contact_expr.py", "contact.py",
                      "Contact belt (paper eqs 25-73): closed-form Galerkin integrals over the trapezoid.",
                      contact.functions())
    write_expr_module(outdir, "belt_expr.py", "belt.py",
                      "Contact belt, consistent formulation: the weak form's point kernels and bases.",
                      belt.functions())
    write_layout(outdir)
    write_belt_rules(outdir)
    write_ring_kernels(outdir)
    write_manifest(outdir, write_functions(outdir))
    write_default_tire(outdir)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
