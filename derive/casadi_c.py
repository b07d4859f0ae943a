"""CasADi code-generation stage of derive/: the compiled solvers' C.

generated/tirecasadi_ring.{c,h}:    ring_solve/residual/outputs (eqs 1-24), both formulations
generated/tirecasadi_coupled.{c,h}: coupled_step/residual/ring_outputs (eqs 1-73), both formulations
"""
from __future__ import annotations

from pathlib import Path

import casadi as ca


def _stamp(outdir: Path, name: str, what: str) -> None:
    for ext in ("c", "h"):
        path = outdir / f"{name}.{ext}"
        stamp = (f"/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py) "
                 f"with CasADi {ca.__version__} from the Functions of {what}. */\n")
        path.write_text(stamp + path.read_text())


def _generate(outdir: Path, name: str, fns) -> None:
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "with_export": True})
    for f in fns:
        cg.add(f)
    cg.generate(str(outdir) + "/")


def write_c(outdir: Path) -> None:
    """Generate the C of the ring and coupled solvers at the default resolution."""
    from tirecasadi import contact, ring

    n = ring.DEFAULT_NODES
    fns = []
    for form in ring.FORMULATIONS:
        r = ring.functions(n, form)
        fns += [r["solve"], r["residual"], r["outputs"]]
    _generate(outdir, "tirecasadi_ring", fns)
    _stamp(outdir, "tirecasadi_ring", "tirecasadi/ring.py")
    fns = []
    for form in ring.FORMULATIONS:
        c = contact.functions(n, form)
        fns += [c["step"], c["residual"], c["outputs"], c["report"], c["pressure"], c["jacobian"]]
    _generate(outdir, "tirecasadi_coupled", fns)
    _stamp(outdir, "tirecasadi_coupled", "tirecasadi/contact.py")
    from tirecasadi.tire import PARAM_NAMES, load_tire
    tire = load_tire()
    (outdir / "tirecasadi_default_tire.h").write_text(
        "/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py) from "
        "tirecasadi/data/175SR14.toml: the default tire's parameters in the order of the solver. */\n"
        "#ifndef TIRECASADI_DEFAULT_TIRE_H\n#define TIRECASADI_DEFAULT_TIRE_H\n"
        f"/* {', '.join(PARAM_NAMES)} */\n"
        "static const double TC_DEFAULT_TIRE[] = {\n"
        + "".join(f"    {v!r},  /* {k} */\n" for k, v in zip(PARAM_NAMES, tire.vector()))
        + "};\n#endif\n")
    (outdir / "tirecasadi_dims.h").write_text(
        "/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py): "
        "sizes of the generated solvers for the hand-written driver tirecasadi/csrc/tirecasadi.c. */\n"
        "#ifndef TIRECASADI_DIMS_H\n#define TIRECASADI_DIMS_H\n"
        f"#define TC_GEN_NODES {n}\n"
        f"#define TC_GEN_N_TIRE {len(PARAM_NAMES)}\n"
        f"#define TC_GEN_N_CONTACT {contact.N_CONTACT}\n"
        f"#define TC_GEN_N_REPORT {len(contact.REPORT_NAMES)}\n"
        f"#define TC_GEN_IDX_A {PARAM_NAMES.index('a')}\n"
        f"#define TC_GEN_IDX_B {PARAM_NAMES.index('b')}\n"
        f"#define TC_GEN_IDX_K_M {PARAM_NAMES.index('K_m')}\n"
        + "".join(f"#define TC_GEN_{kind.upper()}_{form.upper()} coupled_{kind}_{form}_n{n}\n"
                  f"#define TC_GEN_{kind.upper()}_{form.upper()}_WORK coupled_{kind}_{form}_n{n}_work\n"
                  f"#define TC_GEN_{kind.upper()}_{form.upper()}_SPARSITY_OUT coupled_{kind}_{form}_n{n}_sparsity_out\n"
                  for kind in ("step", "residual", "ring_outputs", "report", "pressure", "jacobian")
                  for form in ring.FORMULATIONS)
        + "#endif\n")
