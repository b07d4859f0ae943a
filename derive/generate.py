"""Write generated/: SymPy expression modules, then CasADi-generated C.

    python -m derive.generate [OUTDIR]      (default: generated/)

Deterministic: running it twice gives byte-identical files (sympy and casadi
are pinned exactly in pyproject.toml; both versions are stamped in the files).
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import jinja2
import sympy as sp

from . import ring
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


def _load_module(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    outdir = Path(argv[0]).resolve() if argv else ROOT / "generated"
    outdir.mkdir(parents=True, exist_ok=True)
    init = outdir / "__init__.py"
    init.write_text("# GENERATED FILE - DO NOT EDIT. Written by derive/generate.py.\n"
                    '"""Output of derive/: SymPy-derived expressions and CasADi-generated C."""\n')
    ring_py = write_expr_module(outdir, "ring_expr.py", "ring.py",
                                "Contact-free belt (paper eqs 1-24, 36-37): derived expressions.",
                                ring.functions())
    # CasADi stage: assemble the Functions from the freshly written expressions
    # (not the installed copy) and let CasADi generate the C.
    from . import casadi_c
    casadi_c.write_c(outdir, _load_module(ring_py, "_ring_expr_fresh"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
