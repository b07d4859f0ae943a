"""Dimensional homogeneity of derived expressions (build time only).

Every symbol of the derivation is given an SI dimension; ``dimension(expr)``
walks an expression and raises ``DimensionError`` when two terms of a sum differ
in dimension or a transcendental function gets a dimensioned argument.  This is
what catches OCR typos such as the missing belt width b in the printed delta_1
of eq (5).
"""
from __future__ import annotations

import sympy as sp
from sympy.physics.units import length, mass, time
from sympy.physics.units.systems.si import dimsys_SI

ONE = sp.S.One
L, M, T = length, mass, time
FORCE = M * L / T**2
DIMENSIONS = {
    # geometry
    "a": L, "b": L, "r_C": L, "r_D": L, "phi_D": ONE,
    # loading and prestress
    "p": FORCE / L**2, "N_x": FORCE / L, "N_y": FORCE / L,
    # belt stiffness and inertia
    "D_x": FORCE * L**2, "D_z": FORCE * L**2, "Gamma": FORCE * L**2,
    "rho": M / L**2, "I": M * L, "Omega": 1 / T, "V": L / T,
    # sidewall springs (force per deflection per unit circumferential length)
    "K_r": FORCE / L**2, "K_r0": FORCE / L**2, "K_t": FORCE / L**2, "K_s": FORCE / L**2,
    "kappa_r": ONE, "xi_s": L, "xi": L,
    # kinematics
    "theta": ONE, "theta0": ONE, "h": ONE, "alpha": ONE,
    "v": L, "w": L, "u": L, "phi": ONE, "Z": L, "zeta": L,
    # the junction of the ring and the contact belt (12), (13): end rotation, end moment
    "rot_end": ONE, "m_end": FORCE * L,
}


class DimensionError(ValueError):
    pass


def _deps(d):
    return dimsys_SI.get_dimensional_dependencies(d)


def dimension(expr, extra=None):
    """Dimension of ``expr``; raises DimensionError if it is not homogeneous."""
    table = dict(DIMENSIONS)
    if extra:
        table.update(extra)
    return _dim(sp.sympify(expr), table)


def _name(s):
    n = s.name if hasattr(s, "name") else str(s.func)
    # indexed nodal values v_m1, u_p2, phi_0 ... carry the field's dimension
    base = n.split("_")[0] if n.split("_")[0] in ("v", "u", "phi", "w") and n not in DIMENSIONS else n
    return base


def _dim(e, table):
    if e.is_Number or e.is_NumberSymbol:
        return ONE
    if e.is_Symbol:
        n = _name(e)
        if n not in table:
            raise DimensionError(f"no dimension known for symbol {e}")
        return table[n]
    if isinstance(e, sp.Derivative):
        d = _dim(e.expr, table)
        for var, cnt in e.variable_count:
            d = d / _dim(var, table) ** cnt
        return d
    if isinstance(e, sp.core.function.AppliedUndef):
        n = _name(e)
        if n not in table:
            raise DimensionError(f"no dimension known for function {e}")
        return table[n]
    if e.is_Add:
        dims = [_dim(t, table) for t in e.args]
        ref = _deps(dims[0])
        for t, d in zip(e.args, dims):
            if _deps(d) != ref:
                raise DimensionError(
                    f"inhomogeneous sum: term {t} has {d}, term {e.args[0]} has {dims[0]}")
        return dims[0]
    if e.is_Mul:
        out = ONE
        for t in e.args:
            out = out * _dim(t, table)
        return out
    if e.is_Pow:
        base, ex = e.args
        if _deps(_dim(ex, table)) != {}:
            raise DimensionError(f"dimensioned exponent in {e}")
        if not ex.is_Number:
            if _deps(_dim(base, table)) != {}:
                raise DimensionError(f"symbolic power of a dimensioned base in {e}")
            return ONE
        return _dim(base, table) ** ex
    if isinstance(e, sp.Function):  # sin, cos, tan, tanh, ...
        for arg in e.args:
            if _deps(_dim(arg, table)) != {}:
                raise DimensionError(f"dimensioned argument {arg} of {e.func}")
        return ONE
    if isinstance(e, (sp.Eq,)):
        dl, dr = _dim(e.lhs, table), _dim(e.rhs, table)
        if _deps(dl) != _deps(dr) and not (e.lhs == 0 or e.rhs == 0):
            raise DimensionError(f"sides of {e} differ: {dl} vs {dr}")
        return dl
    raise DimensionError(f"cannot take the dimension of {e!r}")


def same(d1, d2):
    return _deps(d1) == _deps(d2)
