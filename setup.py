"""Build-time compilation of the generated C into the wheel (the metadata is in pyproject.toml).

``pip install .`` / ``pip wheel .`` run build_py, which here also compiles generated/*.c and
tirecasadi/csrc/*.c (the copies in the build tree, i.e. exactly the shipped sources) into
tirecasadi/_lib/libtirecasadi.so with its source hash beside it (libtirecasadi.sha256), as
tirecasadi.compiled.build does in a checkout: same files, flags (-O2 -fPIC, and the glibc floor:
manylinux_2_17, see make wheel), link (-shared -lm -lpthread) and hash, by the one helper tirecasadi/_build.py (standard library only), loaded by
its path: setup.py imports nothing else of the package (no numpy at build time).  The library is loaded by ctypes, it
is not a CPython extension module: the wheel is tagged py3-none-<platform> (not pure, any
CPython 3, this OS and architecture; make wheel's auditwheel repair retags it manylinux_2_17_x86_64).  An editable install (make setup) compiles nothing here:
the checkout builds tirecasadi/_lib/ itself (python -m tirecasadi.compiled build).
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py as _build_py

try:
    from setuptools.command.bdist_wheel import bdist_wheel as _bdist_wheel   # setuptools >= 70.1
except ImportError:  # pragma: no cover
    from wheel.bdist_wheel import bdist_wheel as _bdist_wheel

ROOT = Path(__file__).resolve().parent
def _recipe():
    """tirecasadi/_build.py, the one compile recipe and helper (standard library only), loaded by its
    path: setup.py imports no runtime module (numpy, casadi need not be installed to build)."""
    spec = importlib.util.spec_from_file_location("_tirecasadi_build", ROOT / "tirecasadi" / "_build.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def build_library(package: Path, verbose: bool = True) -> Path:
    """Compile package/generated/*.c and package/csrc/*.c into package/_lib/ (+ .sha256), as
    tirecasadi.compiled.build does (the same helper, sources and hash)."""
    b = _recipe()
    gen, csrc = package / "generated", package / "csrc"
    try:
        dest = b.compile_shared(b.sources(gen, csrc), [gen, csrc], package / "_lib" / b.LIB_NAME, verbose=verbose)
    except RuntimeError as e:
        raise RuntimeError(f"building tirecasadi needs a C compiler and compiles the generated C: {e}") from None
    dest.with_suffix(".sha256").write_text(b.digest(b.sources(gen, csrc) + b.headers(gen, csrc)) + "\n")
    return dest


def build_tangent(package: Path, verbose: bool = True):
    """The weak-form belt's tangent library (tc.sensitivities) beside it when a C++ compiler is found
    (else None: the solver needs only C; tc.sensitivities of the weak-form belt then says so)."""
    b = _recipe()
    gen, csrc = package / "generated", package / "csrc"
    try:
        dest = b.compile_tangent(gen, csrc, package / "_lib" / b.TANGENT_LIB_NAME, verbose=verbose)
    except RuntimeError as e:
        print(f"warning: the tangent library was not built (the weak-form belt's sensitivities need it): {e}")
        return None
    dest.with_suffix(".sha256").write_text(b.digest(b.tangent_inputs(gen, csrc)) + "\n")
    return dest


class build_py(_build_py):
    """build_py, then the library into the build tree (skipped for an editable install)."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        lib = build_library(Path(self.build_lib) / "tirecasadi", verbose=self.verbose)
        self._tc_outputs = [str(lib), str(lib.with_suffix(".sha256"))]
        tangent = build_tangent(Path(self.build_lib) / "tirecasadi", verbose=self.verbose)
        if tangent is not None:
            self._tc_outputs += [str(tangent), str(tangent.with_suffix(".sha256"))]

    def get_outputs(self, include_bytecode=1):
        return super().get_outputs(include_bytecode) + list(getattr(self, "_tc_outputs", []))


class bdist_wheel(_bdist_wheel):
    """Not pure (it carries a binary); py3-none-<platform>: the library does not link libpython."""

    def finalize_options(self):
        super().finalize_options()
        self.root_is_pure = False

    def get_tag(self):
        return ("py3", "none", super().get_tag()[2])


class BinaryDistribution(Distribution):
    """A distribution with a binary: installed into platlib (the wheel's root), not purelib."""

    def has_ext_modules(self):
        return True


setup(distclass=BinaryDistribution, cmdclass={"build_py": build_py, "bdist_wheel": bdist_wheel})
