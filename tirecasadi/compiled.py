"""Loading (and, if needed, building) the compiled ring solver.

The C comes from generated/tirecasadi_ring.c (CasADi's code generator); it
needs only a C compiler.  ``make setup`` builds it into tirecasadi/_lib/;
``python -m tirecasadi.compiled build`` does the same.  A library whose recorded
source hash differs from the current generated C is rebuilt on first use.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from functools import lru_cache
from importlib import resources
from pathlib import Path

import casadi as ca

C_NAME = "tirecasadi_ring"
LIB_DIR = Path(__file__).resolve().parent / "_lib"
CFLAGS = ["-O2", "-shared", "-fPIC"]   # -O2: as fast as -O3 here (shared/reference/anchors.md)


def c_source() -> Path:
    return Path(str(resources.files("tirecasadi.generated").joinpath(f"{C_NAME}.c")))


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def library_path() -> Path:
    return LIB_DIR / f"lib{C_NAME}.so"


def build(dest: Path | None = None, cc: str | None = None, verbose: bool = False) -> Path:
    """Compile the generated C into a shared library; returns its path."""
    src = c_source()
    dest = Path(dest) if dest else library_path()
    cc = cc or os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if not cc:
        raise RuntimeError("no C compiler found (set CC); the compiled backend needs one, "
                           "or use backend='casadi'")
    dest.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=dest.parent) as tmp:
        out = Path(tmp) / dest.name
        cmd = [cc, *CFLAGS, str(src), "-o", str(out), "-lm"]
        if verbose:
            print(" ".join(cmd), file=sys.stderr)
        subprocess.run(cmd, check=True)
        os.replace(out, dest)
    dest.with_suffix(".sha256").write_text(_digest(src) + "\n")
    return dest


def ensure_library() -> Path:
    """Path of an up-to-date library, building it when missing or stale."""
    env = os.environ.get("TIRECASADI_LIB")
    if env:
        return Path(env)
    lib = library_path()
    stamp = lib.with_suffix(".sha256")
    if not lib.exists() or not stamp.exists() or stamp.read_text().strip() != _digest(c_source()):
        build(lib)
    return lib


@lru_cache(maxsize=None)
def ring_solve(formulation: str) -> ca.Function:
    """The compiled ring_solve_<formulation>_n<N> Function (x0, p) -> (x, |r|_inf, outputs)."""
    from .ring import DEFAULT_NODES
    return ca.external(f"ring_solve_{formulation}_n{DEFAULT_NODES}", str(ensure_library()))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["build"]:
        path = build(verbose=True)
        print(f"built {path}")
        return 0
    print("usage: python -m tirecasadi.compiled build", file=sys.stderr)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
