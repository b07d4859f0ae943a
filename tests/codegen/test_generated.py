"""Code-generation tests (apart from the behaviour tests): generated/ is exactly what derive/ makes
(compare-or-update, like SymForce's: TIRECASADI_UPDATE_GENERATED=1 writes the fresh files instead of
failing), stamped, small, the runtime needs no sympy, and the ctypes signatures are the headers'."""
import filecmp
import gzip
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
GEN = ROOT / "generated"
KINDS = (".py", ".c", ".h", ".json", ".gz")


def test_regenerate_is_identical(tmp_path):
    """Compare-or-update: `make regenerate` would leave generated/ unchanged, byte for byte
    (SymPy and CasADi pinned; the default tire's tables built by the same C, deterministic)."""
    out = tmp_path / "generated"
    subprocess.run([sys.executable, "-m", "derive.generate", str(out)], cwd=ROOT, check=True)
    committed = sorted(p.name for p in GEN.iterdir() if p.is_file() and p.suffix in KINDS)
    fresh = sorted(p.name for p in out.iterdir() if p.is_file())
    assert committed == fresh
    match, mismatch, errors = filecmp.cmpfiles(GEN, out, fresh, shallow=False)
    if (mismatch or errors) and os.environ.get("TIRECASADI_UPDATE_GENERATED") == "1":
        for name in mismatch + errors:                     # update: the fresh files replace the stale
            shutil.copy2(out / name, GEN / name)
        return
    assert not mismatch and not errors, (f"stale generated files: {mismatch + errors}; run `make regenerate` "
                                         "(or this test with TIRECASADI_UPDATE_GENERATED=1)")


def test_every_generated_file_is_stamped():
    for p in GEN.iterdir():
        if p.suffix in (".py", ".c", ".h"):
            head = p.read_text()[:400]
            assert "GENERATED FILE - DO NOT EDIT" in head and "derive/generate.py" in head, p.name
    for name in ("default_tire.json", "functions.json.gz", "c_sources.json"):
        raw = (GEN / name).read_bytes()
        doc = json.loads(gzip.decompress(raw) if name.endswith(".gz") else raw)
        assert doc["generated"].startswith("GENERATED FILE - DO NOT EDIT"), name
    for p in GEN.glob("tcg_*.c"):                # one file per generated Function
        assert "CasADi 3.8.2" in p.read_text()[:400], p.name
    assert "sympy 1.14.0" in (GEN / "ring_expr.py").read_text()[:400]


def test_generated_c_is_small():
    """The issue's budget: at most 1 MB of generated C code (kernels, not unrolled problems).  The
    default tire's header is data, not code (its ring table: TC_N_TABLE doubles, 200 kB, that grew
    the total to 999.9 kB with no kernel larger): it has its own bound, 25 characters a value (the
    shortest repr of a double is at most 24, with ", ") and 4 kB of text and tire."""
    from tirecasadi import layout
    data = GEN / "tirecasadi_default_tire.h"
    code = sum(p.stat().st_size for p in GEN.iterdir() if p.suffix in (".c", ".h") and p != data)
    assert code <= 1_000_000, code
    assert data.stat().st_size <= 25 * layout.N_TABLE + 4000, data.stat().st_size


def test_runtime_does_not_import_sympy():
    code = ("import tirecasadi as tc, sys; t = tc.load_tire(); tc.solve_ring(t, 0.2); tc.solve(t, 4000.0);"
            "assert 'sympy' not in sys.modules and 'jinja2' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], cwd="/", check=True)


def test_derive_imports_no_runtime_module():
    """derive/ reads generated files by path and compiles C sources; it imports no runtime module."""
    code = ("import sys; sys.path.insert(0, %r); import derive.generate, derive.functions, derive.table;"
            "bad = [m for m in sys.modules if m == 'tirecasadi' or m.startswith('tirecasadi.')];"
            "assert not bad, bad") % str(ROOT)
    subprocess.run([sys.executable, "-c", code], cwd="/", check=True)


def test_generated_c_needs_only_a_c_compiler():
    """The generated C includes only the C standard library and its own headers."""
    std = {"<math.h>", "<stdio.h>", "<string.h>", "<stdlib.h>", "<stddef.h>", "<stdint.h>", "<float.h>"}
    own = {f'"{p.name}"' for p in GEN.glob("*.h")}
    for p in list(GEN.glob("*.c")) + list(GEN.glob("*.h")):
        incs = {ln.split()[1] for ln in p.read_text().splitlines() if ln.startswith("#include")}
        assert incs <= std | own, (p.name, incs - std - own)


def test_ctypes_signatures_match_the_headers():
    """compiled.SIGNATURES (the ctypes view of the C API) against the prototypes of
    tirecasadi/csrc/tirecasadi.h and tc_ring.h (issue 19: typed by hand, nothing checked them): every
    entry is declared there with the same number of arguments, each an int, a double, a long long
    or a pointer as the header says (a pointer to one of the API's structs as that struct), and the
    same result type."""
    import ctypes
    import re
    from tirecasadi import compiled
    text = "".join((ROOT / "tirecasadi" / "csrc" / h).read_text()
                   for h in ("tirecasadi.h", "tc_ring.h", "tc_sensitivities.h"))
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    protos = {m.group(2): (m.group(1), m.group(3)) for m in
              re.finditer(r"\b(int|double|long long)\s+(tc_\w+)\s*\(([^;{]*?)\)\s*;", text)}
    structs = {"tc_stats": compiled.Stats, "tc_belt_stats": compiled.BeltStats, "tc_ring_info": compiled.RingInfo}
    scalar = {"int": ctypes.c_int, "double": ctypes.c_double, "long long": ctypes.c_longlong}

    def kind(decl):
        decl = " ".join(decl.replace("const ", "").split())
        if "*" in decl:
            base = decl.split("*")[0].strip()
            return ctypes.POINTER(structs[base]) if base in structs else ctypes.c_void_p
        return scalar[" ".join(w for w in decl.split()[:-1])]

    # the tangent library's C entry (tc_sensitivities.h) too; its tct_ helpers are internal (no header)
    tangent = {k: v for k, v in compiled.TANGENT_SIGNATURES.items() if k.startswith("tc_")}
    assert tangent
    for name, (res, args) in {**compiled.SIGNATURES, **tangent}.items():
        assert name in protos, f"{name} is not declared in the headers"
        ret, params = protos[name]
        decls = [] if params.strip() in ("", "void") else [p.strip() for p in params.split(",")]
        assert res is scalar[ret], (name, ret, res)
        assert len(decls) == len(args), (name, decls, args)
        for i, (d, a) in enumerate(zip(decls, args)):
            assert kind(d) is a, (name, i, d, a)


def test_the_manifest_lists_the_generated_c():
    """generated/c_sources.json (what tirecasadi/_build.py compiles and hashes) names exactly the
    generated C and headers: one tcg_<name>.c/.h per Function of the registry, and the rest."""
    doc = json.loads((GEN / "c_sources.json").read_text())
    assert sorted(p.name for p in GEN.glob("*.c")) == doc["c"]
    assert sorted(p.name for p in GEN.glob("*.h")) == doc["h"]
    reg = (GEN / "tirecasadi_registry.h").read_text()
    names = [n[:-2] for n in doc["c"] if n.startswith("tcg_")]
    assert f"#define TCG_N_FUNCTIONS {len(names)}" in reg and all(f'{{"{n}", {n}_work' in reg for n in names)


def test_solve_flags_match_the_header():
    """compiled's TC_WARM, TC_NEWTON_ON_NINE, TC_CONTINUE are the header's #defines."""
    import re
    from tirecasadi import compiled
    text = (ROOT / "tirecasadi" / "csrc" / "tirecasadi.h").read_text()
    for name in ("TC_WARM", "TC_NEWTON_ON_NINE", "TC_CONTINUE"):
        assert int(re.search(rf"#define {name} (\d+)", text).group(1)) == getattr(compiled, name), name
