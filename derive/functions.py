"""CasADi stage of derive/: the model's Functions, built from the generated expressions.

Build time only.  Every Function here is defined once and written twice by
derive/generate.py: serialized into ``generated/functions.json.gz`` (evaluated in process by
the runtime) and code-generated into ``generated/tcg_<name>.c``, one file per Function (called by the
hand-written C driver).  Both carry the same operations.

* ``contact_<form>(z, p, Q) -> R``: the nine contact rows (56)-(70) at the scaled
  unknowns z (layout Z), parameters p (layout TIRE + OP + READING) and the ring's side of the seam
  Q (layout RING_Q, at z's theta0).  The ring enters only through Q.
* ``ring_table(theta0, speed, table) -> Q``: the condensed ring, a Chebyshev table in
  sqrt(theta0) and V^2 (layout TABLE_*; docs/model.md, "The condensed ring"), composed of
  ``ring_table_speed`` (the table at one speed, once per solve) and ``ring_table_theta``.
* ``ring_end(Q, camber) -> (zeta, F, T, M)``: the camber decomposition T = alpha T_alpha +
  tan(alpha) T_tan (M likewise), exact because the out-of-plane ring is linear given v.
* ``report(z, p, Q)``, ``pressure(z, p, x, y)``, ``initial_guess(p)``, ``upward_load``.
"""
from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import casadi as ca

from . import layout

IDX = {n: i for i, n in enumerate(layout.TIRE_NAMES + tuple(o[0] for o in layout.OP)
                                   + tuple(r[0] for r in layout.READING))}
N_P = layout.sizes()["PARAMS"]
N_Z = layout.sizes()["Z"]
N_Q = layout.sizes()["RING_Q"]
N_TABLE = layout.sizes()["TABLE"]
N_SLICE = layout.sizes()["TABLE_SLICE"]
PRESSURE_NODES = 24    # Gauss-Legendre nodes per direction of the pressure map's fractions


def load_module(path: Path, name: str):
    """A generated expression module, by file (derive/ never imports the runtime package)."""
    spec = importlib.util.spec_from_file_location(f"_tirecasadi_generated_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def unscale(z, a, b):
    """(a0..a5 [SI], omega1 [m], omega2 [rad], theta0) from the scaled unknowns (layout Z)."""
    L = b / 2
    return [z[k] / (L**k * a**3) for k in range(6)], z[6] * a, z[7], z[8]


def ring_end(Q, camber):
    """(zeta, F, T, M) at the contact end from the seam's Q: T = alpha T_alpha + tan(alpha) T_tan."""
    iq = {n: i for i, n in enumerate(q[0] for q in layout.RING_Q)}
    return (Q[iq["zeta"]], Q[iq["F"]], camber * Q[iq["T_alpha"]] + ca.tan(camber) * Q[iq["T_tan"]],
            camber * Q[iq["M_alpha"]] + ca.tan(camber) * Q[iq["M_tan"]])


IQ = {n: i for i, n in enumerate(q[0] for q in layout.RING_Q)}    # RING_Q's positions


def junction_q(Q, rot, mom):
    """The seam's RING_Q at the end rotation rot and end moment mom of (12), (13), linear in both from
    the table's tangents (Q: TABLE_Q, layout RING_JUNCTION: Q's tangents by rot, then by mom)."""
    nq = len(layout.RING_Q)
    return [Q[k] + Q[nq + k] * rot + Q[2 * nq + k] * mom for k in range(nq)]


def ring_end_junction(Q, camber, rot, mom, psi):
    """(zeta, F, T, M) at the contact end with the consistent junction (docs/model.md, "The contact
    belt's ends"): ring_end of junction_q, with the end section tilted against the road by psi,
    phi(theta0) = -(alpha - psi) in (20): the twist part of T and M (T_alpha, M_alpha) at
    alpha - psi, the lateral part (21) at tan(alpha)."""
    Qj = junction_q(Q, rot, mom)
    zeta, F, T, M = ring_end(Qj, camber)
    return zeta, F, T - psi * Qj[IQ["T_alpha"]], M - psi * Qj[IQ["M_alpha"]]


class Model:
    """The Functions of both formulations over the generated expression modules."""

    def __init__(self, gendir: Path):
        self.cx = load_module(gendir / "contact_expr.py", "contact_expr")
        self.rx = load_module(gendir / "ring_expr.py", "ring_expr")
        self.bx = load_module(gendir / "belt_expr.py", "belt_expr")

    # ---------------------------------------------------------------- physics
    def _prm(self, P):
        return {k: P[i] for k, i in IDX.items()}

    def upward_load(self, theta0, prm, zeta, F, formulation):
        """Eq (57) (consistent, Gauss-Legendre springs) or (59) (paper): the upward load [N]."""
        cx = self.cx
        a, b, p, al = prm["a"], prm["b"], prm["p"], prm["camber"]
        _, c, y1, y2, _ = cx.patch_geometry(a, b, theta0, al)
        law = (a, prm["K_r0"], prm["kappa_r"], prm["xi_s"])
        area = 2 * b * c
        if formulation == "consistent":
            side = [0.5 * ca.cos(al) * cx.sidewall_integrals(y, zeta, *law)[0] for y in (y1, y2)]
        else:
            side = [cx.sidewall_paper59(y, zeta, *law)[0] for y in (y1, y2)]
        return p * area + 2 * F + side[0] + side[1]

    def contact_rows(self, z, P, Q, formulation):
        """Equations (67)-(70), (56), (57), (60), scaled (docs/model.md, coupled solve)."""
        cx, rx = self.cx, self.rx
        prm = self._prm(P)
        a, b, p = prm["a"], prm["b"], prm["p"]
        W, al, V = prm["load"], prm["camber"], prm["speed"]
        coeffs, omega1, omega2, theta0 = unscale(z, a, b)
        zeta, F, T, M = ring_end(Q, al)
        N_x, N_y = rx.membrane_prestress(p, prm["r_C"], prm["r_D"], prm["phi_D"], b)
        beta, c, y1, y2, tanb = cx.patch_geometry(a, b, theta0, al)
        GA_H = self.membrane_shear_amplitude(prm, theta0, y1, y2, formulation, M)
        N_B = self.bending_membrane_force(prm, formulation, M)
        D = (prm["D_xx"], prm["D_yy"], prm["D_xy"], prm["D_ss"])
        r67, r68 = cx.galerkin_field(*coeffs, omega1, omega2, b, c, tanb, *D, p, prm["rho"], V,
                                     prm["K_m"], prm["C_m"], N_x, N_y, N_B, GA_H)
        Dedge = (prm["D_xx"], prm["D_xy"], prm["D_ss"])
        r69_1, r70_1 = cx.galerkin_edge1(*coeffs, b, y1, tanb, *Dedge)
        r69_2, r70_2 = cx.galerkin_edge2(*coeffs, b, y2, tanb, *Dedge)
        law = (a, prm["K_r0"], prm["kappa_r"], prm["xi_s"])
        S0_1, S1_1 = cx.sidewall_integrals(y1, zeta, *law)
        S0_2, S1_2 = cx.sidewall_integrals(y2, zeta, *law)
        cosal = ca.cos(al)
        # (49), (50) -> (69): edge shear balances half the radial spring force, (72)'s cos(alpha)
        e69_1 = r69_1 + 0.5 * cosal * S1_1
        e69_2 = r69_2 - 0.5 * cosal * S1_2
        W_q, M_q, area, x_area = cx.load_integrals(*coeffs, omega1, omega2, b, c, tanb, prm["K_m"],
                                                   prm["C_m"], V)
        side1, side2 = 0.5 * cosal * S0_1, 0.5 * cosal * S0_2   # S_i of docs/model.md
        e57 = self.upward_load(theta0, prm, zeta, F, formulation) - W
        if formulation == "consistent":
            e56 = W_q - W
            # 2T (derived): T (24) is the free belt's torque on the contact belt's end, in the sense
            # of +phi, which lifts side 1 off the hub like the extra spring force S1 (docs/model.md, 60)
            e60 = M_q - p * x_area + b / 2 * (side1 - side2) + prm["torque_ends"] * T
        else:
            zero = [0] * 6
            W_0, M_0, _, _ = cx.load_integrals(*zero, omega1, omega2, b, c, tanb, prm["K_m"], prm["C_m"], V)
            e56 = W_0 - W                                                # (58): wbar dropped
            # (60) with w0; the print has +T, this reading -n_T T (with the printed (6) T < 0: the
            # free belt's torque on side 1's side; docs/model.md, row 60)
            e60 = M_0 - p * x_area + b / 2 * (side1 - side2) - prm["torque_ends"] * T
        L = b / 2
        s6, s7 = p * L**6, p * L**7
        # the order of layout.ROWS
        return ca.vertcat(r67 / s6, r68 / s7, e69_1 / s6, e69_2 / s6, r70_1 / s7, r70_2 / s7,
                          e56 / W, e57 / W, e60 / (W * b))

    def membrane_shear_amplitude(self, prm, theta0, y1, y2, formulation, M=None):
        """GA_H of N_xy = -GA_H (y - y^3/(3 ybar^2)) (44): (G/H) times the amplitude of the tread's
        load S_x on the belt along +x, of which (43) is the equilibrium.  Consistent: the rolling
        brush's tread holds the belt, bent towards +x at its middle (u along +x, curvature -M/D_z),
        back towards -x: S_x = -(G A/H)(1 - y^2/ybar^2), so GA_H = -G A/H (the road's force on the
        tire, Q_x (35), then points to side 1).  Paper: (44) as printed, GA_H = G A/H."""
        A = self.relative_movement(prm, theta0, y1, y2, formulation, M)
        return (-1 if formulation == "consistent" else 1) * prm["G"] * A / prm["H"]

    def relative_movement(self, prm, theta0, y1, y2, formulation, M=None):
        """The tread's largest lateral deflection A [m] in |S_x| = (G A/H)(1 - y^2/ybar^2) (33).

        Consistent: the rolling brush on the contact belt's own line (docs/model.md, "The contact
        belt's ends").  The tread tips, stuck to the road from the leading edge on, run straight;
        the belt's middle line is bent in its plane with the curvature kappa_c = -M/D_z (of its
        displacement along +x) that the free belt's moment M (23) gives it (moment continuity), so
        it stands off the tips by (M/D_z)(ybar^2 - y^2)/2 along +x: A = M c^2 / (2 D_z) on the
        middle line (c = a theta0); the load's direction is membrane_shear_amplitude's.
        Paper: Kagami's (29), A = (a/4) sin^4(theta1)/cos(theta1) sin(alpha) cos(alpha), theta1 the
        longer ("front") side's angle, sin(theta1) = max(ybar1, ybar2)/a (side 1 for camber > 0,
        side 2 for camber < 0, so that camber -> -camber mirrors the model in x)."""
        a = prm["a"]
        if formulation == "consistent":
            return M * (a * theta0) ** 2 / (2 * prm["D_z"])
        return self.cx.relative_movement(a, ca.fmax(y1, y2), prm["camber"])[0]

    def report_rows(self, z, P, Q, formulation):
        """layout REPORT: theta0, omega1, omega2, a0..a5, delta (28), Q_x (35), ybar1, ybar2,
        beta, the ring's zeta, F, T, M, the buckling ratio and the tread's cornering stiffness."""
        cx = self.cx
        prm = self._prm(P)
        a, b, al = prm["a"], prm["b"], prm["camber"]
        coeffs, omega1, omega2, theta0 = unscale(z, a, b)
        beta, c, y1, y2, tanb = cx.patch_geometry(a, b, theta0, al)
        re = ring_end(Q, al)
        A = self.relative_movement(prm, theta0, y1, y2, formulation, re[3])
        (Qx,) = cx.camber_thrust(b, c, tanb, prm["G"] * A / prm["H"])
        (Cfa,) = cx.cornering_stiffness(b, c, tanb, prm["G"], prm["H"])
        delta = self.deflection(prm, theta0, re[0])
        ratio = self.buckling_ratio(prm, c, tanb, formulation, re[3])
        out = ca.vertcat(theta0, omega1, omega2, *coeffs, delta, Qx, y1, y2, beta, *re, ratio, Cfa)
        assert out.shape[0] == len(layout.REPORT), "report_rows does not match layout REPORT"
        return out

    def deflection(self, prm, theta0, zeta):
        """Eq (28): delta of the longer side, a function of theta0 (and the ring's zeta at it)."""
        a, al = prm["a"], prm["camber"]
        _, _, y1, y2, _ = self.cx.patch_geometry(a, prm["b"], theta0, al)
        (delta,) = self.cx.deflection(a, ca.fmax(y1, y2), zeta, al)
        return delta

    def map_state(self, z, P):
        """What q (48) with w_bar (61) needs of a solution at every point (layout MAP_STATE): a0..a5
        [SI], omega1, omega2, c, tan(beta) of the patch (27), (53), K_m, C_m V and b."""
        prm = self._prm(P)
        coeffs, omega1, omega2, theta0 = unscale(z, prm["a"], prm["b"])
        _, c, _, _, tanb = self.cx.patch_geometry(prm["a"], prm["b"], theta0, prm["camber"])
        S = [*coeffs, omega1, omega2, c, tanb, prm["K_m"], prm["C_m"] * prm["speed"], prm["b"]]
        assert len(S) == len(layout.MAP_STATE)
        return S

    @staticmethod
    def _state(S):
        s = {name: S[i] for i, (name, _) in enumerate(layout.MAP_STATE)}
        return {"coeffs": [s[f"a{k}"] for k in range(6)], "omega1": s["omega1"], "omega2": s["omega2"],
                "c": s["c"], "tanb": s["tan_beta"], "K_m": s["K_m"], "CV": s["C_m_V"], "b": s["b"]}

    def wbar_at(self, S, x, y):
        """Eq (61): w_bar(x, y), w_bar_y and whether (x, y) is inside the patch (32), (53), of map_state S."""
        s = self._state(S)
        w, wy = self.cx.wbar_value(*s["coeffs"], s["c"], s["tanb"], x, y)
        inside = ca.logic_and(ca.fabs(x) <= s["b"] / 2, ca.fabs(y) <= s["c"] - s["tanb"] * x)
        return w, wy, inside

    def pressure_at(self, S, x, y):
        """Eq (48): the model's q(x, y) = K_m (omega1 + omega2 x - w) + C_m V w_y (unclipped) and
        whether (x, y) is inside the patch, of map_state S."""
        s = self._state(S)
        w, wy, inside = self.wbar_at(S, x, y)
        return s["K_m"] * (s["omega1"] + s["omega2"] * x - w) + s["CV"] * wy, inside

    def wbar_rows(self, z, P, x, y, with_slope=False):
        """Eq (61): w_bar(x, y) (and w_bar_y) and whether (x, y) is inside the patch (32), (53)."""
        w, wy, inside = self.wbar_at(self.map_state(z, P), x, y)
        return (w, wy, inside) if with_slope else (w, inside)

    def pressure_rows(self, z, P, x, y):
        """Eq (48): the model's q(x, y) (unclipped) and whether (x, y) is inside the patch."""
        return self.pressure_at(self.map_state(z, P), x, y)

    def pressure_fractions(self, n=PRESSURE_NODES):
        """clipped_load_fraction = int int max(q, 0) dA / W by n x n Gauss-Legendre in (x, s),
        y = ybar(x) s (the clipped q has a kink where q = 0: the rule's error there is ~1e-4,
        docs/model.md, "Pressure map").  One column x_i of the rule is a Function of the map's
        invariants (map_state, computed once) and xi: q's form along it gives its n values from four
        (the nodes pair as +-s_j); it is mapped over the n columns, a loop in the generated C."""
        from .contact import gauss_legendre
        nodes, weights = gauss_legendre(n)
        nodes, weights = [float(v) for v in nodes], [float(v) for v in weights]
        S, xi = ca.SX.sym("S", len(layout.MAP_STATE)), ca.SX.sym("xi")
        st = self._state(S)
        A, B, C, yb = self.column_form(S, xi)
        # the n values of q on the column from its form: the nodes pair as +-s_j, q(+-s) = E +- O,
        # E = A + B (1 - s^2)^2, O = C s (1 - s^2)
        pairs = [(sj, wj) for sj, wj in zip(nodes, weights) if sj > 0]
        assert n % 2 == 0 and len(pairs) == n // 2, "the rule's nodes pair as +-s_j (n even)"
        col = 0
        for sj, wj in pairs:
            E, O = A + B * (1 - sj * sj) ** 2, C * (sj * (1 - sj * sj))
            col += wj * (ca.fmax(E + O, 0) + ca.fmax(E - O, 0))
        # the column takes the map's invariants (computed once, outside the loop over the columns)
        column = ca.Function("pressure_column", [S, xi], [col * st["b"] / 2 * yb], {"cse": True})
        zM, PM = ca.MX.sym("z", N_Z), ca.MX.sym("p", N_P)
        vals = column.map(n)(self.map_state_function()(zM, PM), ca.DM([nodes]))
        sums = ca.mtimes(vals, ca.DM(weights))
        load = PM[IDX["load"]]
        return ca.Function("pressure_fractions", [zM, PM], [sums / load], ["z", "p"], ["clipped_load_fraction"])

    def map_state_function(self):
        zS, PS = ca.SX.sym("z", N_Z), ca.SX.sym("p", N_P)
        return ca.Function("map_state", [zS, PS], [ca.vertcat(*self.map_state(zS, PS))], ["z", "p"], ["S"],
                           {"cse": True})

    def column_form(self, S, xi):
        """A column x = xi b/2 of the map (layout COLUMN_FORM): along it q (48) with (61) is
        A + B (1 - s^2)^2 + C s (1 - s^2) in s = y / ybar(x) (w = f (ybar^2 - y^2)^2, w_y = -4 f y
        (ybar^2 - y^2)), so A, B, C follow from the model's own q at s = 1, 0, +-1/2 (the form is
        checked at other s, _check_row_form); and ybar(x) (32)."""
        st = self._state(S)
        x = st["b"] / 2 * xi
        yb = st["c"] - st["tanb"] * x
        q_at = [self.pressure_at(S, x, yb * s)[0] for s in (1.0, 0.0, 0.5, -0.5)]
        A, B, C = q_at[0], q_at[1] - q_at[0], (q_at[2] - q_at[3]) * (4.0 / 3.0)
        if isinstance(xi, ca.SX) and xi.is_symbolic():      # (a column at a fixed xi: the same form)
            self._check_row_form(S, xi, x, yb, A, B, C)
        return A, B, C, yb

    def pressure_lower_bound(self):
        """A lower bound of the model's q (48) over the patch from the solution (the
        pressure_lower_bound Function; tc_solve_point: where it is > 0 the clipped map is q itself,
        whose load is the closed-form moment, and the quadrature of pressure_fractions is not
        needed).  Along a column q = A + B u + C v with u = (1 - s^2)^2 in [0, 1] and v = s (1 - s^2)
        in [-v*, v*], v* = 2 / (3 sqrt 3): q >= A + min(B, 0) - |C| v*, which is at least the
        smallest of P = A + B -+ C v* and A -+ C v*.  A, B, C are polynomials in xi = 2x/b of degree
        <= 9 (f quintic times ybar^4, ybar linear; checked here): each P is given by its values at
        10 Chebyshev nodes, and its Bernstein coefficients on [-1, 0] and [0, 1] (a constant
        matrix) bound it from below.  Outputs: the bound and the largest |coefficient| (its
        round-off's scale)."""
        import numpy as np
        n = 10
        nodes = np.cos(np.pi * (2 * np.arange(n) + 1) / (2 * n))      # Chebyshev nodes in [-1, 1]
        V = np.vander(nodes, n, increasing=True)                        # values = V @ monomial coefficients
        mats = []
        for lo, hi in ((-1.0, 0.0), (0.0, 1.0)):
            # monomials in xi -> monomials in t on [lo, hi] (xi = lo + (hi - lo) t) -> Bernstein
            Tm = np.zeros((n, n))
            for j in range(n):                                          # xi^j = sum_k C(j,k) lo^(j-k) (h t)^k
                for k in range(j + 1):
                    Tm[k, j] = math.comb(j, k) * lo ** (j - k) * (hi - lo) ** k
            Bm = np.zeros((n, n))                                       # Bernstein coeff b_i = sum_k C(i,k)/C(d,k) m_k
            d = n - 1
            for i in range(n):
                for k in range(i + 1):
                    Bm[i, k] = math.comb(i, k) / math.comb(d, k)
            mats.append(Bm @ Tm @ np.linalg.inv(V))
        S = ca.SX.sym("S", len(layout.MAP_STATE))
        forms = [self.column_form(S, float(x))[:3] for x in nodes]
        vstar = 2.0 / (3.0 * math.sqrt(3.0))
        polys = [[A + B - C * vstar for A, B, C in forms], [A + B + C * vstar for A, B, C in forms],
                 [A - C * vstar for A, B, C in forms], [A + C * vstar for A, B, C in forms]]
        lb, scale = None, 0
        for vals in polys:
            for M in mats:
                for row in M:
                    c = sum(float(m) * v for m, v in zip(row, vals))
                    lb = c if lb is None else ca.fmin(lb, c)
                    scale = ca.fmax(scale, ca.fabs(c))
        self._check_column_degree(S, nodes)
        zS, PS = ca.SX.sym("z", N_Z), ca.SX.sym("p", N_P)
        body = ca.Function("bound", [S], [lb, scale], {"cse": True})
        out = body(ca.vertcat(*self.map_state(zS, PS)))
        return ca.Function("pressure_lower_bound", [zS, PS], [ca.vertcat(*out)], ["z", "p"], ["bound_scale"],
                           {"cse": True})

    def _check_column_degree(self, S, nodes):
        """The build's check that A, B, C are polynomials of degree <= 9 in xi (what the bound's
        interpolation at 10 nodes assumes): the interpolant through the nodes meets them at other xi."""
        import numpy as np
        xi = ca.SX.sym("xi")
        f = ca.Function("form", [S, xi], [ca.vertcat(*self.column_form(S, xi)[:3])])
        sv = [0.7 + 0.3 * math.sin(1.3 * k) for k in range(S.numel())]
        at = np.array([np.array(f(sv, float(x))).ravel() for x in nodes])          # (10, 3)
        for x in (0.123, -0.77, 0.95):
            L = np.array([np.prod([(x - nodes[m]) / (nodes[k] - nodes[m]) for m in range(len(nodes)) if m != k])
                          for k in range(len(nodes))])
            exact = np.array(f(sv, x)).ravel()
            gap = np.abs(L @ at - exact)
            # interpolation of a degree-9 polynomial at 10 nodes: exact up to round-off (~1e-13 of the
            # values' size); a term of higher degree shows far above 1e-8
            assert np.all(gap <= 1e-8 * np.max(np.abs(at))), f"a column form is not of degree <= 9 in xi: {gap}"

    def pressure_columns(self, n):
        """The map's columns at the n Gauss-Legendre nodes in xi = 2x/b and at the edges xi = +-1
        (tc_pressure_extrema): their forms (4 x (n + 2)), the nodes and the weights (0 at the edges),
        one column Function mapped over them (a loop in the C)."""
        from .contact import gauss_legendre
        nodes, weights = gauss_legendre(n)
        inner = sorted((float(v), float(w)) for v, w in zip(nodes, weights))
        xis = [-1.0] + [v for v, _ in inner] + [1.0]          # ascending: the C brackets between neighbours
        ws = [0.0] + [w for _, w in inner] + [0.0]
        S, xi = ca.SX.sym("S", len(layout.MAP_STATE)), ca.SX.sym("xi")
        column = ca.Function("pressure_column_form", [S, xi], [ca.vertcat(*self.column_form(S, xi))], ["S", "xi"],
                             ["form"], {"cse": True})
        SM = ca.MX.sym("S", len(layout.MAP_STATE))
        forms = column.map(n + 2)(SM, ca.DM([xis]))
        return column, ca.Function("pressure_columns", [SM], [forms, ca.DM([xis]), ca.DM([ws])], ["S"],
                                   ["forms", "xi", "weights"])

    def _check_row_form(self, S, xi, x, yb, A, B, C):
        """The build's check that the model's q on a column is A + B (1 - s^2)^2 + C s (1 - s^2) in s
        (the form pressure_fractions' rule relies on): both at a generic map state and xi (any finite
        values: the identity is algebraic) and s off the four points A, B, C came from."""
        s = ca.SX.sym("s")
        q, _ = self.pressure_at(S, x, yb * s)
        gap = ca.Function("row_form", [S, xi, s], [q - (A + B * (1 - s * s) ** 2 + C * s * (1 - s * s)), q])
        sv_ = [0.7 + 0.3 * math.sin(1.3 * k) for k in range(S.numel())]
        for xv, sv in ((0.31, 0.77), (-0.83, -0.29), (0.05, 0.93), (0.6, -0.61)):
            d, qv = (float(v) for v in gap(sv_, xv, sv))
            # round-off of q's ~20 operations on values of q's size: 1e-10 relative is far above it
            # and far below any term of q that does not have the form
            assert abs(d) <= 1e-10 * max(abs(qv), 1.0), f"q is not A + B (1-s^2)^2 + C s (1-s^2) along a column: {d}"

    def pressure_moments_rows(self, z, P):
        """int int q dA, int int x q dA, int int y q dA [N, N m, N m] of the model's q (48) over the
        trapezoid, in closed form (load_integrals, pressure_y_moment): the ISO view's Fz, Mx and
        centre of pressure (tirecasadi/iso.py)."""
        prm = self._prm(P)
        coeffs, omega1, omega2, theta0 = unscale(z, prm["a"], prm["b"])
        _, c, _, _, tanb = self.cx.patch_geometry(prm["a"], prm["b"], theta0, prm["camber"])
        args = (*coeffs, omega1, omega2, prm["b"], c, tanb, prm["K_m"], prm["C_m"], prm["speed"])
        W_q, M_q, _, _ = self.cx.load_integrals(*args)
        (Y_q,) = self.cx.pressure_y_moment(*args)
        return ca.vertcat(W_q, M_q, Y_q)

    def membrane_stiffness(self, prm, formulation):
        """h E_y [N/m]: the belt laminate with the carcass (consistent) or eq (41) as printed (paper)."""
        if formulation == "consistent":
            return self.cx.membrane_stiffness_laminate(prm["E_c"], prm["A_c"], prm["n_c"], prm["h"], prm["E_m"],
                                                       prm["alpha0"], prm["S_k"])[0]
        return self.cx.membrane_stiffness_paper(prm["h"], prm["E_m"], prm["alpha0"])[0]

    def bending_membrane_force(self, prm, formulation, M=None):
        """N_B [N/m^2] of N_y = N_y_bar + N_B x (39).  Consistent: moment continuity with the free
        belt at the contact end, N_B b^3/12 = M (23) (docs/model.md, "The contact belt's ends").
        Paper: (40)-(42) as printed, N_B = h E_y sin(alpha)/a with (41)'s h E_y."""
        if formulation == "consistent":
            return 12 * M / prm["b"] ** 3
        return self.cx.membrane_bending(self.membrane_stiffness(prm, formulation), prm["camber"], prm["a"])[0]

    def membrane_rows(self, P, x, formulation, M=None):
        """Eqs (36)-(42): N_x = N_x_bar, N_y = N_y_bar + N_B x across the contact belt [N/m]; M the
        free belt's moment (23) at the contact end (the consistent N_B)."""
        prm = self._prm(P)
        N_x, N_y = self.rx.membrane_prestress(prm["p"], prm["r_C"], prm["r_D"], prm["phi_D"], prm["b"])
        return N_x, N_y + self.bending_membrane_force(prm, formulation, M) * x

    def buckling_ratio(self, prm, c, tanb, formulation, M=None, n=33):
        """max over the width of -N_y(x) / N_cr(ybar(x)): how close the contact belt is to the
        buckling load of the single-hump mode along y (> 0 where N_y is compressive), on n
        points of x in [-b/2, b/2] (docs/model.md, "Membrane stiffness")."""
        b = prm["b"]
        N_x, N_y0 = self.rx.membrane_prestress(prm["p"], prm["r_C"], prm["r_D"], prm["phi_D"], b)
        N_B = self.bending_membrane_force(prm, formulation, M)
        r = []
        for k in range(n):
            xk = b * (k / (n - 1) - 0.5)
            yb = ca.fmax(c - tanb * xk, 1e-6 * b)
            r.append(-(N_y0 + N_B * xk) / self.cx.buckling_load(yb, prm["D_yy"], prm["K_m"])[0])
        return ca.mmax(ca.vertcat(*r))

    def short_side_theta0(self, P, ratio):
        """theta0 at which the short side's half length is ratio x the long side's, by (27), (53):
        ybar_1,2 = a theta0 +- (b/2) tan|alpha| / theta0, so theta0^2 = (b/2) tan|alpha| (1 + r) / (a (1 - r));
        ratio 0: the short side just touches."""
        prm = self._prm(P)
        return ca.sqrt(prm["b"] / 2 * ca.tan(ca.fabs(prm["camber"])) * (1 + ratio) / (prm["a"] * (1 - ratio)))

    def initial_guess_rows(self, P):
        """The Newton start: theta0 from the default tire's load trend, uniform compression."""
        prm = self._prm(P)
        th = ca.fmin(ca.fmax(0.19 * (prm["load"] / 4000.0) ** 0.9, 0.03), 0.45)
        w1 = prm["load"] / (prm["K_m"] * 2 * prm["b"] * prm["a"] * th)
        return ca.vertcat(0, 0, 0, 0, 0, 0, w1 / prm["a"], 0, th)

    # ---------------------------------------------------------------- derived tire parameters
    def tire_derived_rows(self, t, override):
        """The tire vector with its derived parameters (layout DERIVED) computed from their sources,
        in the schema's order, except where override_k = 1 (the given value is kept)."""
        out = [t[i] for i in range(len(layout.TIRE_NAMES))]
        ix = {n: i for i, n in enumerate(layout.TIRE_NAMES)}
        v = lambda n: out[ix[n]]  # noqa: E731
        nu = layout.DERIVED_POISSON
        for k, name in enumerate(layout.DERIVED):
            if name == "D_yy":
                rule = v("D_x") / v("b")
            elif name == "I":
                rule = v("rho") * v("b") ** 3 / 12
            elif name == "D_z":
                Eyh = self.cx.membrane_stiffness_laminate(v("E_c"), v("A_c"), v("n_c"), v("h"), v("E_m"),
                                                          v("alpha0"), v("S_k"))[0]
                rule = Eyh * v("b") ** 3 / 12
            elif name == "D_xy":
                rule = nu * ca.sqrt(v("D_xx") * v("D_yy"))
            elif name == "D_ss":
                rule = (ca.sqrt(v("D_xx") * v("D_yy")) - v("D_xy")) / 2
            else:
                raise KeyError(name)
            out[ix[name]] = ca.if_else(override[k] != 0, t[ix[name]], rule)
        return ca.vertcat(*out)

    # ---------------------------------------------------------------- the belt's weak form
    def belt_setup_rows(self, theta0, end, junction, P, Q):
        """What the weak form's assembly needs (layout BELT_SETUP; consistent formulation) and the
        junction's report (layout REPORT), at theta0.  Q: the table's TABLE_Q at theta0.

        junction = 0, the clamped ends (62): the patch (27), (53), the ring's end at the paper's (12),
        (13) (end unused: pass 0).  junction = 1, the consistent junction (docs/model.md, "The contact
        belt's ends"): the belt is the rectangle |y| <= a theta0 between the ring's end sections
        (tan_beta = 0 in the basis' map; the tensionless foundation finds where it leaves the road),
        the ring's response at end = (s, m, psi), the end slope, the end moment and the end
        section's tilt against the road (ring_end_junction), and beside the clamped setup's:
        end_const = -2 b D_yy / a, the flattened belt's natural curvature 1/a in the end mode's row
        (the bending energy of (w_yy - 1/a)); edge1_end, edge2_end, the edge springs' work on the end
        mode; T_psi, the coefficient of psi in (60) (n_T dT/dpsi, the end's twist alpha - psi);
        sigma, the side the wheel leans to (the tilt mode turns about that side's edge, which the end
        section keeps on the road); up57, the upward load of (57) with the junction: the rectangle
        under p, the springs, the ring's 2 F at (s, m) and the tension's vertical part
        -2 (N_y - rho V^2) b s at both ends; anticlastic = -D_xy / a, the flattened belt's natural
        curvature in the D_xy term of the bending energy (the load -(D_xy/a) int int v_xx dA on the
        modes).  (60) carries, beside n_T T, the moment n_T s M of the belt's bending tension N_B x at
        the sloped ends (its vertical part (N_y + N_B x) s; an independent review's finding).  The
        sidewall springs' compression: the edges of the ring's end section, twisted by alpha - psi
        against the rim, lie at zeta -+ (b/2)(sin(alpha) - psi) (zeta the centreline's).
        The report: omega1 = omega2 = 0 (the tread is uncompressed at the ends: no rigid plane), the
        quintic's slots 0 (the C entry sets them NaN), delta (28) at the leaning edge's end, the arc's
        a (1 - cos theta0) as in (14) and the 1-D junction, with the leaning edge's zeta,
        and the patch's kinematic sides ybar_i = a theta0 - (x_i + sigma b/2) psi / s (each fibre meets
        the road where the end section's tilt is taken up by the end slope), from which beta and the
        brush's Q_x (35) and cornering stiffness."""
        cx, rx, bx = self.cx, self.rx, self.bx
        prm = self._prm(P)
        a, b, p = prm["a"], prm["b"], prm["p"]
        W, al, V = prm["load"], prm["camber"], prm["speed"]
        j = junction
        sigma = ca.if_else(al < 0, -1, 1)
        _, c0, y10, y20, tb0 = cx.patch_geometry(a, b, theta0, al)
        Y = a * theta0
        s_end, m_end, psi = j * end[0], j * end[1], j * end[2]
        # the junction's kinematic patch (its report) and the basis' map (the rectangle)
        tbk = psi / ca.if_else(s_end > 0, s_end, 1)
        ck = Y - ca.fabs(tbk) * b / 2
        c, y1, y2, tanb = (ca.if_else(j, v, u) for u, v in ((c0, ck), (y10, ck + tbk * b / 2), (y20, ck - tbk * b / 2),
                                                            (tb0, tbk)))
        c_map, tb_map = ca.if_else(j, Y, c0), ca.if_else(j, 0, tb0)
        zeta, F, T, M = ring_end_junction(Q, al, s_end, m_end, psi)
        N_x, N_y = rx.membrane_prestress(p, prm["r_C"], prm["r_D"], prm["phi_D"], b)
        GA_H = self.membrane_shear_amplitude(prm, c / a, y1, y2, "consistent", M)
        A = -GA_H * prm["H"] / prm["G"]
        N_B = self.bending_membrane_force(prm, "consistent", M)
        law = (prm["K_r0"], prm["kappa_r"], prm["xi_s"])
        half = 0.5 * ca.cos(al)       # (72): half the radial spring force, along the road normal
        lift = j * (ca.sin(al) - psi) * b / 2       # the end section's edges about its centreline
        E1 = [half * e for e in bx.belt_edge(ca.if_else(j, Y, y10), zeta + lift, a, *law, c_map)]
        E2 = [half * e for e in bx.belt_edge(ca.if_else(j, Y, y20), zeta - lift, a, *law, c_map)]
        ny = layout.BELT_NY_MAX
        side1, side2 = E1[ny + 1], E2[ny + 1]    # S_i: sidewall_integrals' S0 on the same nodes
        x_area = -tb_map * b**3 / 6   # int int x dA over the trapezoid (32), (53); 0 on the rectangle
        T_alpha = junction_q(Q, s_end, m_end)[IQ["T_alpha"]]
        # (60) without the pressure's moment: -p int int x dA + (b/2)(S_1 - S_2) + n_T T, with the
        # junction's T at psi = 0 and its psi part in T_psi
        M_60 = (-p * x_area + b / 2 * (side1 - side2)
                + prm["torque_ends"] * (T + j * psi * T_alpha + s_end * M))
        rhoV2 = prm["rho"] * V**2
        up57 = j * (2 * p * b * Y + side1 + side2 + 2 * F - 2 * (N_y - rhoV2) * b * s_end)
        setup = ca.vertcat(b, c_map, tb_map, prm["D_xx"], prm["D_yy"], prm["D_xy"], prm["D_ss"], N_x, N_y, N_B, GA_H,
                           rhoV2, prm["K_m"], prm["C_m"] * V, p, W, M_60, *E1[:ny], *E2[:ny],
                           j, -j * 2 * b * prm["D_yy"] / a, j * E1[ny], j * E2[ny], -j * prm["torque_ends"] * T_alpha,
                           sigma, -j * prm["D_xy"] / a, up57)
        (Qx,) = cx.camber_thrust(b, c, tanb, prm["G"] * A / prm["H"])
        (Cfa,) = cx.cornering_stiffness(b, c, tanb, prm["G"], prm["H"])
        (delta_c,) = cx.deflection(a, ca.fmax(y1, y2), zeta, al)
        delta = ca.if_else(j, (a * (1 - ca.cos(theta0)) + zeta + sigma * lift) * ca.cos(al), delta_c)
        ratio = self.buckling_ratio(prm, c, tanb, "consistent", M)
        report = ca.vertcat(theta0, 0, 0, *([0] * 6), delta, Qx, y1, y2, ca.atan(tanb), zeta, F, T, M, ratio, Cfa)
        # the junction's report is the schema's too: a new REPORT output needs its value here as well
        assert report.shape[0] == len(layout.REPORT), "the junction's report (belt_setup_rows) does not match layout REPORT"
        return setup, report

    def belt_point_rows(self, xi, s, S):
        """The point kernel (layout BELT_POINT): the chain matrix and the weak form's law at (xi, s)."""
        bs = {n: S[i] for i, n in enumerate(layout.BELT_SETUP)}
        geo = (bs["b"], bs["c"], bs["tan_beta"])
        mat = [bs[n] for n in ("D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "rhoV2", "K_m", "C_mV")]
        return ca.vertcat(*self.bx.belt_chain(xi, s, *geo), *self.bx.belt_law(xi, s, *geo, *mat),
                          *self.bx.belt_end(xi, s, *geo))

    def belt_q_rows(self, xi, s, S):
        """The map's evaluation at (xi, s), lighter than the point kernel (layout BELT_Q): q (48)'s
        linear form g^T M on the nine products P^(a) R^(b), the chain's w row M_0, and x; then
        q = K_m (omega1 + omega2 x) + (g^T M) D and wbar = M_0 D, from the same chain and law."""
        pt = self.belt_point_rows(xi, s, S)
        ip = {n: i for i, n in enumerate(layout.BELT_POINT)}
        M = [[pt[ip[f"M_{r}_{c}"]] for c in range(9)] for r in range(6)]
        g = [pt[ip[f"g_{r}"]] for r in range(6)]
        lq = [sum(g[r] * M[r][c] for r in range(6)) for c in range(9)]
        e = [pt[ip[f"end_{r}"]] for r in range(6)]
        return ca.vertcat(*lq, *M[0], pt[ip["x"]], sum(g[r] * e[r] for r in range(6)), e[0])

    @staticmethod
    def belt_px_rows(xi):
        """P_i(xi), P_i', P_i'' (i < BELT_NX_MAX) by derive/belt.py's recurrence (legendre_rows), in
        CasADi: the recurrence stays a recurrence (SymPy would expand it into monomials)."""
        from .belt import legendre_rows
        P0, P1, P2 = legendre_rows(layout.BELT_NX_MAX, xi)
        return P0 + P1 + P2

    @staticmethod
    def belt_ry_rows(s):
        """R_j = (1 - s^2)^2 L_j(s), R_j', R_j'' (j < 2 BELT_NY_MAX), as derive/belt.py's y_shapes."""
        from .belt import legendre_rows
        L0, L1, L2 = legendre_rows(2 * layout.BELT_NY_MAX, s)
        B0, B1, B2 = (1 - s**2) ** 2, -4 * s * (1 - s**2), 12 * s**2 - 4
        return ([B0 * v for v in L0] + [B1 * v + B0 * d for v, d in zip(L0, L1)]
                + [B2 * v + 2 * B1 * d + B0 * e for v, d, e in zip(L0, L1, L2)])

    def belt_kernels(self) -> list:
        """The weak form's C kernels (tirecasadi/csrc/tc_belt.c loops over them): the setup at theta0
        from the table's slice, the point kernel and the two 1-D bases."""
        th, P, sl = ca.SX.sym("theta0"), ca.SX.sym("p", N_P), ca.SX.sym("slice", N_SLICE)
        xi, s, S = ca.SX.sym("xi"), ca.SX.sym("s"), ca.SX.sym("setup", len(layout.BELT_SETUP))
        x, y = ca.SX.sym("x"), ca.SX.sym("y")
        end, jn = ca.SX.sym("end", 3), ca.SX.sym("junction")
        QT = ca.SX.sym("Q", len(layout.TABLE_Q))
        assert layout.BELT_SETUP[:3] == ["b", "c", "tan_beta"]
        return [
            # the ring's TABLE_Q at theta0 as an input (tcg_ring_table_theta, tcg_ring_table_junction)
            ca.Function("tcg_belt_setup", [th, end, jn, P, QT], list(self.belt_setup_rows(th, end, jn, P, QT)),
                        ["theta0", "end", "junction", "p", "Q"], ["setup", "report"], {"cse": True}),
            ca.Function("tcg_belt_point", [xi, s, S], [self.belt_point_rows(xi, s, S)], ["xi", "s", "setup"],
                        ["point"], {"cse": True}),
            ca.Function("tcg_belt_coords", [x, y, S], [ca.vertcat(*self.bx.belt_coords(x, y, S[0], S[1], S[2]))],
                        ["x", "y", "setup"], ["xi_s"]),
            ca.Function("tcg_belt_q", [xi, s, S], [self.belt_q_rows(xi, s, S)], ["xi", "s", "setup"], ["q_rows"],
                        {"cse": True}),
            ca.Function("tcg_belt_px", [xi], [ca.vertcat(*self.belt_px_rows(xi))], ["xi"], ["P"]),
            ca.Function("tcg_belt_ry", [s], [ca.vertcat(*self.belt_ry_rows(s))], ["s"], ["R"]),
        ]

    # ---------------------------------------------------------------- the table
    @staticmethod
    def chebyshev(s, n):
        """T_0..T_(n-1) at s (first kind)."""
        T = [1, s]
        while len(T) < n:
            T.append(2 * s * T[-1] - T[-2])
        return ca.vertcat(*T[:n])

    def ring_table_speed_rows(self, speed, table):
        """The table at one speed: (sqrt(theta_min), sqrt(theta_max), u_qi) with
        u_qi = sum_j c_qij T_j(s_V), s_V = 2 V^2/V_max^2 - 1 (layout TABLE_SLICE).  A Newton
        solve keeps V fixed, so this contraction is done once per solve."""
        nt, nv = layout.TABLE_N_THETA, layout.TABLE_N_SPEED
        vmax = table[2]
        Tv = self.chebyshev(2 * speed**2 / vmax**2 - 1, nv)
        off = len(layout.TABLE_DOMAIN)
        # speed-major storage: c_qij at off + (q nv + j) nt + i, an nt x nv block per quantity
        # (a matrix product in the generated C: compact; the driver caches the slice per speed)
        u = [ca.mtimes(ca.reshape(table[off + q * nt * nv: off + (q + 1) * nt * nv], nt, nv), Tv)
             for q in range(len(layout.TABLE_Q))]
        return ca.vertcat(ca.sqrt(table[0]), ca.sqrt(table[1]), *u)

    def ring_table_theta_rows(self, theta0, sl, quantities=None):
        """Q(theta0) = sum_i u_qi T_i(s_theta), s_theta affine in sqrt(theta0) over
        [sqrt(theta_min), sqrt(theta_max)] (T and M have a branch point at theta0 = 0).
        quantities: the TABLE_Q indices (default the seam's RING_Q, the first ones)."""
        nt = layout.TABLE_N_THETA
        lo, hi = sl[0], sl[1]
        Tt = self.chebyshev((2 * ca.sqrt(theta0) - lo - hi) / (hi - lo), nt)
        qs = range(len(layout.RING_Q)) if quantities is None else quantities
        return ca.vertcat(*[ca.dot(Tt, sl[2 + q * nt: 2 + (q + 1) * nt]) for q in qs])

    # ---------------------------------------------------------------- Functions
    def functions(self) -> dict:
        """name -> casadi.Function (the in-process set; kernels() adds the C entry points)."""
        z = ca.SX.sym("z", N_Z)
        P = ca.SX.sym("p", N_P)
        Q = ca.SX.sym("Q", N_Q)
        x, y = ca.SX.sym("x"), ca.SX.sym("y")
        out = {}
        for form in layout.FORMULATIONS:
            out[f"contact_{form}"] = ca.Function(f"contact_{form}", [z, P, Q], [self.contact_rows(z, P, Q, form)],
                                                 ["z", "p", "Q"], ["r"])
        for form in layout.FORMULATIONS:
            out[f"report_{form}"] = ca.Function(f"report_{form}", [z, P, Q], [self.report_rows(z, P, Q, form)],
                                                ["z", "p", "Q"], ["report"])
        # apart from the report: ~5 us in C, which the solve's hot path does not pay
        out["pressure_fractions"] = self.pressure_fractions()
        # the map's extremes from the solution (tc_pressure_extrema): its invariants, then its columns
        out["map_state"] = self.map_state_function()
        out["pressure_column_form"], out["pressure_columns"] = self.pressure_columns(layout.CONSTANTS["MAP_COLUMNS"])
        out["pressure_lower_bound"] = self.pressure_lower_bound()
        out["pressure_moments"] = ca.Function("pressure_moments", [z, P], [self.pressure_moments_rows(z, P)],
                                              ["z", "p"], ["moments"])
        q, inside = self.pressure_rows(z, P, x, y)
        out["pressure"] = ca.Function("pressure", [z, P, x, y], [q, inside], ["z", "p", "x", "y"], ["q", "inside"])
        wb, inside_w = self.wbar_rows(z, P, x, y)
        out["wbar"] = ca.Function("wbar", [z, P, x, y], [wb, inside_w], ["z", "p", "x", "y"], ["wbar", "inside"])
        out["initial_guess"] = ca.Function("initial_guess", [P], [self.initial_guess_rows(P)], ["p"], ["z0"])
        tv, ov = ca.SX.sym("tire", len(layout.TIRE_NAMES)), ca.SX.sym("override", len(layout.DERIVED))
        out["tire_derived"] = ca.Function("tire_derived", [tv, ov], [self.tire_derived_rows(tv, ov)],
                                          ["tire", "override"], ["derived"])
        Mz = ca.SX.sym("M")
        for form in layout.FORMULATIONS:
            out[f"membrane_force_{form}"] = ca.Function(f"membrane_force_{form}", [P, x, Mz],
                                                        list(self.membrane_rows(P, x, form, Mz)), ["p", "x", "M"],
                                                        ["N_x", "N_y"])
        ratio = ca.SX.sym("ratio")
        out["short_side_theta0"] = ca.Function("short_side_theta0", [P, ratio], [self.short_side_theta0(P, ratio)],
                                               ["p", "ratio"],
                                               ["theta0"])
        th, al = ca.SX.sym("theta0"), ca.SX.sym("camber")
        tab = ca.MX.sym("table", N_TABLE)
        thm, Vm = ca.MX.sym("theta0"), ca.MX.sym("speed")
        sl = ca.SX.sym("slice", N_SLICE)
        Qs = self.ring_table_theta_rows(th, sl)
        theta = ca.Function("ring_table_theta", [th, sl], [Qs, ca.jacobian(Qs, th)], ["theta0", "slice"],
                            ["Q", "dQ_dtheta0"])
        speed_fn = ca.Function("ring_table_speed", [Vm, tab], [self.ring_table_speed_rows(Vm, tab)],
                               ["speed", "table"], ["slice"])
        out["ring_table_theta"], out["ring_table_speed"] = theta, speed_fn
        nq = len(layout.RING_Q)
        out["ring_table_junction"] = ca.Function(
            "ring_table_junction", [th, sl],
            [self.ring_table_theta_rows(th, sl, range(nq, nq + len(layout.RING_JUNCTION)))], ["theta0", "slice"],
            ["QJ"])
        Qt, dQt = theta(thm, speed_fn(Vm, tab))
        out["ring_table"] = ca.Function("ring_table", [thm, Vm, tab], [Qt, dQt],
                                        ["theta0", "speed", "table"], ["Q", "dQ_dtheta0"])
        out["ring_end"] = ca.Function("ring_end", [Q, al], [ca.vertcat(*ring_end(Q, al))], ["Q", "camber"],
                                      ["zeta_F_T_M"])
        for form in layout.FORMULATIONS:
            W = self.upward_load(th, self._prm(P), Q[0], Q[1], form)
            out[f"upward_load_{form}"] = ca.Function(f"upward_load_{form}", [th, P, Q], [W],
                                                     ["theta0", "p", "Q"], ["W"])
        return out

    def kernels(self, fns: dict) -> list:
        """The C entry points, each with the linearisation the C Newton needs.

        tcg_contact_full_<form>(z, p, Q) -> (R, dR/dz, dR/dQ): the rows with the ring's Q as an
        input (the full ring or the table supplies Q and dQ/dtheta0; the driver chains them, and
        calls it with NULL Jacobians for the rows alone: as fast as a rows-only Function);
        with Q from the table slice: tcg_contact_lin_<form> (the rows and their Jacobian in the
        eight unknowns other than theta0) and tcg_load_row_<form> (row (57) and its derivative).
        """
        z, P, Q = ca.SX.sym("z", N_Z), ca.SX.sym("p", N_P), ca.SX.sym("Q", N_Q)
        sl = ca.SX.sym("slice", N_SLICE)
        ks = []
        for form in layout.FORMULATIONS:
            R = self.contact_rows(z, P, Q, form)
            ks.append(ca.Function(f"tcg_contact_full_{form}", [z, P, Q],
                                  [R, ca.densify(ca.jacobian(R, z)), ca.densify(ca.jacobian(R, Q))],
                                  ["z", "p", "Q"], ["r", "dr_dz", "dr_dQ"], {"cse": True}))
            # the rows with their Jacobian in the eight unknowns other than theta0 (in which they
            # are linear), Q from the table slice: the step that follows theta0's solve of (57)
            Rt = self.contact_rows(z, P, self.ring_table_theta_rows(z[N_Z - 1], sl), form)
            ks.append(ca.Function(f"tcg_contact_lin_{form}", [z, P, sl],
                                  [Rt, ca.densify(ca.jacobian(Rt, z[: N_Z - 1]))], ["z", "p", "slice"],
                                  ["r", "dr_dz_but_theta0"], {"cse": True}))
            # the load row (57) alone: a function of theta0 (patch, sidewall springs, the ring's
            # zeta and F), the same expression as row e57 of contact_rows
            th = ca.SX.sym("theta0")
            Qs = self.ring_table_theta_rows(th, sl)
            prm = self._prm(P)
            g = (self.upward_load(th, prm, Qs[0], Qs[1], form) - prm["load"]) / prm["load"]
            ks.append(ca.Function(f"tcg_load_row_{form}", [th, P, sl], [g, ca.jacobian(g, th)],
                                  ["theta0", "p", "slice"], ["e57", "de57_dtheta0"], {"cse": True}))
        # the deflection (28) alone, a function of theta0 (the same expression as the report's):
        # tc_load_at_deflection solves it for theta0, then (57) gives the load
        th = ca.SX.sym("theta0")
        prm = self._prm(P)
        d = self.deflection(prm, th, ring_end(self.ring_table_theta_rows(th, sl), prm["camber"])[0])
        ks.append(ca.Function("tcg_deflection_row", [th, P, sl], [d, ca.jacobian(d, th)],
                              ["theta0", "p", "slice"], ["delta", "ddelta_dtheta0"], {"cse": True}))
        for name in ("report_consistent", "report_paper", "pressure", "pressure_fractions", "pressure_moments",
                     "map_state", "pressure_column_form", "pressure_columns", "pressure_lower_bound",
                     "initial_guess", "ring_table_speed", "ring_table_theta", "ring_table_junction", "short_side_theta0",
                     "tire_derived"):
            f = fns[name]
            args = f.mx_in()
            ks.append(ca.Function(f"tcg_{name}", args, f.call(args), f.name_in(), f.name_out()))
        return ks + self.belt_kernels()
