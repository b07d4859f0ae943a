"""Write generated/: SymPy expression modules, then CasADi-generated C.

    python -m derive.generate [OUTDIR]      (default: generated/)

Deterministic: running it twice gives byte-identical files (sympy and casadi
are pinned exactly in pyproject.toml; both versions are stamped in the files).
"""
from __future__ import annotations

import contextlib
import importlib.util
import sys
from pathlib import Path

import jinja2
import sympy as sp

from . import contact, ring
from .codeprint import render_function

ROOT = Path(__file__).resolve().parent.parent
TEMPLATES = Path(__file__).resolve().parent / "templates"


def write_expr_module(outdir: Path, filename: str, source: str, title: str, gens) -> Path:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), trim_blocks=True,
                             lstrip_blocks=True, keep_trailing_newline=True)
    text = env.get_template("expr_module.py.j2").render(
        source=source, title=title, sympy_version=sp.__version__,
        functions=[render_function(g) for g in gens])
    path = outdir / filename
    path.write_text(text)
    return path


@contextlib.contextmanager
def _expressions_from(outdir: Path):
    """Make tirecasadi.generated.{ring,contact}_expr the freshly written modules."""
    saved = {}
    try:
        for name in ("ring_expr", "contact_expr"):
            full = f"tirecasadi.generated.{name}"
            saved[full] = sys.modules.get(full)
            spec = importlib.util.spec_from_file_location(full, outdir / f"{name}.py")
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            sys.modules[full] = mod
            import tirecasadi.generated as pkg
            setattr(pkg, name, mod)
        yield
    finally:
        import tirecasadi.generated as pkg
        for full, mod in saved.items():
            name = full.rsplit(".", 1)[1]
            if mod is None:
                sys.modules.pop(full, None)
                if hasattr(pkg, name):
                    delattr(pkg, name)
            else:
                sys.modules[full] = mod
                setattr(pkg, name, mod)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    outdir = Path(argv[0]).resolve() if argv else ROOT / "generated"
    outdir.mkdir(parents=True, exist_ok=True)
    init = outdir / "__init__.py"
    init.write_text("# GENERATED FILE - DO NOT EDIT. Written by derive/generate.py.\n"
                    '"""Output of derive/: SymPy-derived expressions and CasADi-generated C."""\n')
    write_expr_module(outdir, "ring_expr.py", "ring.py",
                      "Contact-free belt (paper eqs 1-24, 36-37): derived expressions.", ring.functions())
    write_expr_module(outdir, "contact_expr.py", "contact.py",
                      "Contact belt (paper eqs 25-73): closed-form Galerkin integrals over the trapezoid.",
                      contact.functions())
    # CasADi stage: the Functions are assembled by tirecasadi from the expression
    # modules just written (when outdir is not generated/, those are loaded in place
    # of the installed ones) and CasADi generates the C.
    from . import casadi_c
    with _expressions_from(outdir):
        casadi_c.write_c(outdir)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
