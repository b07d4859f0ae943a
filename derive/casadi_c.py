"""CasADi code-generation stage of derive/: the compiled ring solver's C."""
from __future__ import annotations

from pathlib import Path

import casadi as ca

C_NAME = "tirecasadi_ring"


def write_c(outdir: Path, ring_expr) -> Path:
    """Generate generated/tirecasadi_ring.{c,h} from the ring's casadi.Functions."""
    from tirecasadi import ring

    cg = ca.CodeGenerator(f"{C_NAME}.c", {"with_header": True, "with_export": True})
    for form in ring.FORMULATIONS:
        fns = ring.functions(ring.DEFAULT_NODES, form, ring_expr)
        for key in ("solve", "residual", "outputs"):
            cg.add(fns[key])
    cg.generate(str(outdir) + "/")
    for ext in ("c", "h"):
        path = outdir / f"{C_NAME}.{ext}"
        text = path.read_text()
        stamp = (f"/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py) "
                 f"with CasADi {ca.__version__} from the Functions of tirecasadi/ring.py. */\n")
        path.write_text(stamp + text)
    return outdir / f"{C_NAME}.c"
