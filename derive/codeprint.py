"""Deterministic SymPy -> Python printing for the generated modules (build time)."""
from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter


class ExprPrinter(PythonCodePrinter):
    """Bare sin/cos/tan/tanh (imported from casadi in the generated module)."""

    def _print_Function(self, e):
        return super()._print_Function(e)

    def _print_sin(self, e):
        return f"sin({self._print(e.args[0])})"

    def _print_cos(self, e):
        return f"cos({self._print(e.args[0])})"

    def _print_tan(self, e):
        return f"tan({self._print(e.args[0])})"

    def _print_tanh(self, e):
        return f"tanh({self._print(e.args[0])})"

    def _print_cot(self, e):
        return f"(1/tan({self._print(e.args[0])}))"


def render_function(gen):
    """CSE + print one Gen (derive/ring.Gen) into names the template fills in."""
    pr = ExprPrinter({"fully_qualified_modules": False})
    syms = sp.numbered_symbols("t")
    repl, red = sp.cse([sp.sympify(e) for e in gen.outs], symbols=syms, optimizations="basic")
    return {
        "name": gen.name,
        "doc": gen.doc,
        "args": [str(s) for s in gen.args],
        "out_names": gen.out_names,
        "cse": [(str(lhs), pr.doprint(rhs)) for lhs, rhs in repl],
        "outs": [pr.doprint(e) for e in red],
    }
