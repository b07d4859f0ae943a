"""The README's examples are tests (issue 20, item 5): every ```python block runs, in order, in one
namespace, and every `tirecasadi ...` line of the other blocks runs and exits 0, all in a temporary
directory.  What the README assumes exists there: my_tire.toml (a tire file of one's own, the
default's template), tests/ (the .tir files of tests/data/tir) and examples/ (the pressure-mat files of
examples/footprints)."""
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

import tirecasadi as tc

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


def blocks():
    """(language, text) of every fenced block, in order."""
    return [(m.group(1), m.group(2)) for m in re.finditer(r"```(\w*)\n(.*?)```", README.read_text(), re.S)]


def commands(text):
    """The `tirecasadi ...` lines of a block, each without its trailing comment."""
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("tirecasadi "):
            out.append(shlex.split(line, comments=True))
    return out


def test_the_readme_has_examples_of_both_kinds():
    kinds = [k for k, _ in blocks()]
    assert kinds.count("python") >= 3 and sum(len(commands(t)) for k, t in blocks() if k != "python") >= 10


def test_every_readme_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "my_tire.toml").write_text(tc.tire_template("my tire"))
    (tmp_path / "tests").symlink_to(ROOT / "tests")
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    exe = [sys.executable, "-m", "tirecasadi"]
    namespace: dict = {}
    ran = []
    for lang, text in blocks():
        if lang == "python":
            exec(compile(text, f"README.md python block {len(ran)}", "exec"), namespace)   # noqa: S102
            ran.append("python")
            continue
        for argv in commands(text):
            r = subprocess.run(exe + argv[1:], capture_output=True, text=True, timeout=900, cwd=tmp_path)
            assert r.returncode == 0, f"{' '.join(argv)}: exit {r.returncode}\n{r.stderr[-2000:]}"
            assert "Traceback" not in r.stderr
            ran.append(argv[1])
    assert ran.count("python") >= 3 and {"solve", "sweep", "tire", "fmu", "figures"} <= set(ran)
