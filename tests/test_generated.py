"""generated/ is exactly what derive/ makes, stamped, and the runtime needs no sympy."""
import filecmp
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated"


def test_regenerate_is_identical(tmp_path):
    """Compare-or-update: `make regenerate` would leave generated/ unchanged."""
    out = tmp_path / "generated"
    subprocess.run([sys.executable, "-m", "derive.generate", str(out)], cwd=ROOT, check=True)
    committed = sorted(p.name for p in GEN.iterdir() if p.is_file() and p.suffix in (".py", ".c", ".h"))
    fresh = sorted(p.name for p in out.iterdir() if p.is_file())
    assert committed == fresh
    match, mismatch, errors = filecmp.cmpfiles(GEN, out, fresh, shallow=False)
    assert not mismatch and not errors, f"stale generated files: {mismatch + errors}; run `make regenerate`"


def test_every_generated_file_is_stamped():
    for p in GEN.iterdir():
        if p.suffix in (".py", ".c", ".h"):
            head = p.read_text()[:400]
            assert "GENERATED FILE - DO NOT EDIT" in head and "derive/generate.py" in head, p.name
    assert "CasADi 3.8.2" in (GEN / "tirecasadi_ring.c").read_text()[:400]
    assert "sympy 1.14.0" in (GEN / "ring_expr.py").read_text()[:400]


def test_runtime_does_not_import_sympy():
    code = ("import tirecasadi as tc, sys; t = tc.load_tire(); tc.solve_ring(t, 0.2);"
            "assert 'sympy' not in sys.modules and 'jinja2' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], cwd="/", check=True)


def test_generated_c_needs_only_a_c_compiler():
    """The generated C includes only the C standard library (make setup compiles it)."""
    std = {"<math.h>", "<stdio.h>", "<string.h>", "<stdlib.h>", "<stddef.h>", "<stdint.h>", "<float.h>"}
    for name in ("tirecasadi_ring.c", "tirecasadi_ring.h"):
        incs = {ln.split()[1] for ln in (GEN / name).read_text().splitlines() if ln.startswith("#include")}
        assert incs <= std, (name, incs - std)
