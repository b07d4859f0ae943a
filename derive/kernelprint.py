"""Print derive/ring_kernels.py's kernels as C (double and long double) and as Python (build time).

Both printings come from one CSE of the same SymPy expressions, so the compiled ring and
the in-process ring evaluate the same formulas (in extended and in double precision).
"""
from __future__ import annotations

import sympy as sp
from sympy.codegen.ast import float80, real
from sympy.printing.c import C99CodePrinter

from .codeprint import ExprPrinter


class KernelCPrinter(C99CodePrinter):
    """C99 in double or long double; small integer powers as products; pi as TC_PI."""

    def __init__(self, long_double):
        super().__init__({"type_aliases": {real: float80}} if long_double else {})
        self.one = "1.0L" if long_double else "1.0"

    def _print_Pow(self, e):
        base, ex = e.args
        if ex.is_Integer and 1 < abs(int(ex)) <= 6:
            prod = "*".join([f"({self._print(base)})"] * abs(int(ex)))
            return f"({prod})" if ex > 0 else f"({self.one}/({prod}))"
        if ex == -1:
            return f"({self.one}/({self._print(base)}))"
        return super()._print_Pow(e)

    def _print_Pi(self, e):
        return "TC_PI"

    def _print_tanh(self, e):
        # The sidewall law enters the rows as h^5 c_r f(w): ~1e-10 of the stencil terms, so
        # its tanh in double adds ~1e-26, far below the long-double floor; tanhl is 5x slower.
        if self.one == "1.0L":
            return f"((long double)tanh((double)({self._print(e.args[0])})))"
        return super()._print_Function(e)


class KernelPyPrinter(ExprPrinter):
    """The expression modules' printer (bare casadi functions), with pi from math."""

    def _print_Pi(self, e):
        return "pi"


def _cse(outs):
    return sp.cse(outs, symbols=sp.numbered_symbols("t"), optimizations="basic")


def render_kernel(k):
    """CSE; return the names the C and the Python templates fill in.

    Two C variants: every output in double (values, Jacobian blocks, d/dtheta0) and the
    values alone (the first ``k.n_rows`` outputs) in long double, where the stencil sums
    cancel.  The Python module gets the double variant's expressions.
    """
    outs = [sp.sympify(e) for e in k.outs]
    allowed = set(k.args) | set(k.coef)
    free = set().union(*(e.free_symbols for e in outs))
    if not free <= allowed:
        raise ValueError(f"kernel {k.name}: symbols {sorted(map(str, free - allowed))} are not inputs")
    repl, red = _cse(outs)
    repl_v, red_v = _cse(outs[: k.n_rows])
    used = set().union(free, *(rhs.free_symbols for _, rhs in repl))
    used_v = set().union(*(e.free_symbols for e in outs[: k.n_rows]))
    cd, cl = KernelCPrinter(False), KernelCPrinter(True)
    pp = KernelPyPrinter({"fully_qualified_modules": False})
    return {
        "name": k.name, "doc": k.doc, "out_names": k.out_names, "n_out": len(outs),
        "n_rows": k.n_rows, "n_wrt": k.n_wrt, "n_args": len(k.args), "n_coef": len(k.coef),
        "args": [(i, str(s), s in used) for i, s in enumerate(k.args)],
        "coef": [(i, str(s), s in used) for i, s in enumerate(k.coef)],
        "args_v": [(i, str(s), s in used_v) for i, s in enumerate(k.args)],
        "coef_v": [(i, str(s), s in used_v) for i, s in enumerate(k.coef)],
        "cse_c": [(str(l), cd.doprint(r)) for l, r in repl],
        "outs_c": [cd.doprint(e) for e in red],
        "cse_ld": [(str(l), cl.doprint(r)) for l, r in repl_v],
        "outs_ld": [cl.doprint(e) for e in red_v],
        "cse_py": [(str(l), pp.doprint(r)) for l, r in repl],
        "outs_py": [pp.doprint(e) for e in red],
    }
