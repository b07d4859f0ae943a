"""The difference equations derived by SymPy equal the paper's printed formulas.

The derivation (derive/ring.py) builds them from the differential equations
with finite-difference weights; here the paper's eqs (10), (12)-(14), (17),
(22)-(24) are typed in as printed (with j*dtheta -> theta0) and compared
symbolically (exact, so no tolerance).
"""
import pytest
import sympy as sp

from derive import ring as r

h, th0, a = r.h, r.theta0, r.a
a1, a2, a3 = r.alpha1, r.alpha2, r.alpha3
v, u, phi = r.v_, r.u_, r.phi_


def eq(x, y):
    return sp.simplify(sp.expand(x - y)) == 0


def test_betas_eq10():
    paper = (-6 + a1 * h**2,
             15 - 4 * a1 * h**2 + a2 * h**4,
             -20 + 6 * a1 * h**2 - 2 * a2 * h**4 + a3 * h**6,
             15 - 4 * a1 * h**2 + a2 * h**4,
             -6 + a1 * h**2)
    derived = r.betas()
    assert all(eq(d, q) for d, q in zip(derived, paper))
    row = r.inplane_row()  # eq (9): unit coefficients on v_{i+-3}
    assert eq(row.coeff(v[3]), 1) and eq(row.coeff(v[-3]), 1)


def test_nu_lambda_gamma_eq17():
    d1, d2, d3, d4, g1, g2 = r.delta1, r.delta2, r.delta3, r.delta4, r.gamma1, r.gamma2
    paper = (d1 * h**2 - 4, 6 - 2 * d1 * h**2 + d2 * h**4, d3 * h**2, d4 * h**4 - 2 * d3 * h**2,
             g2 * h**2 - 2 * g1)
    assert all(eq(x, y) for x, y in zip(r.nu_lambda_gamma(), paper))
    r4, r6 = r.outofplane_rows()
    # eq (15): unit coefficients on u_{i+-2} and lambda_1 symmetric; (16): u_{i+-1}, gamma_1
    assert eq(r4.coeff(u[2]), 1) and eq(r4.coeff(u[-2]), 1)
    assert eq(r4.coeff(phi[-1]), r4.coeff(phi[1]))
    assert eq(r6.coeff(u[1]), 1) and eq(r6.coeff(u[0]), -2) and eq(r6.coeff(phi[1]), g1)


def test_inplane_bcs_eq12_to_14():
    rows = r.bc_inplane(r.horizontal_printed())
    # the junction's end rotation and end moment (docs/model.md, "The contact belt's ends"): (12)
    # v'' + v = -a theta0 + a rot_end times h^2, (13) w'' + w = a^2 m_end/D_x times 2 h^3
    assert eq(sp.diff(rows[0], r.rot_end), -a * h**2) and eq(sp.diff(rows[1], r.m_end), -2 * h**3 * a**2 / r.D_x)
    assert all(eq(sp.diff(q, r.rot_end, 2), 0) and eq(sp.diff(q, r.m_end, 2), 0) for q in rows)   # linear
    assert eq(sp.diff(rows[2], r.rot_end), 0) and eq(sp.diff(rows[2], r.m_end), 0)              # (14): none
    r12, r13, r14 = (q.subs({r.rot_end: 0, r.m_end: 0}) for q in rows)                         # the paper's
    assert eq(r12, v[1] + (-2 + h**2) * v[0] + v[-1] + a * th0 * h**2)        # (12): = -j a dth^3
    assert eq(r13, v[2] - (2 - h**2) * v[1] + (2 - h**2) * v[-1] - v[-2])      # (13)
    lhs14 = -v[1] * sp.sin(th0) + 2 * h * v[0] * sp.cos(th0) + v[-1] * sp.sin(th0)
    assert eq(r14, lhs14 - a / 3 * th0**3 * h)                                  # (14): (a/3) j^3 dth^4
    # the consistent variant differs only by the exact horizontal shift a(theta0 - sin theta0)
    c14 = r.bc_inplane(r.horizontal_exact())[2]
    assert eq(c14 - r14, -2 * h * a * (th0 - sp.sin(th0) - th0**3 / 6))


def test_outofplane_bcs_eq20_to_22():
    r20, r21 = r.bc_outofplane_common()
    alpha, zeta = r.alpha, r.zeta
    assert eq(r20 / a, phi[0] + alpha)                                          # (20)
    assert eq(r21, u[0] - (a * (1 - sp.cos(th0)) + zeta) * sp.tan(alpha))       # (21), Z = a(1-cos)
    I_u = sp.Symbol("int_u")
    Dz, G, Ks = r.D_z, r.Gamma, r.K_s
    paper22 = (Dz * ((u[2] - 2 * u[1] + 2 * u[-1] - u[-2]) / (2 * a**3 * h**3)
                     + (phi[1] - phi[-1]) / (2 * a**2 * h))
               + G * ((phi[1] - phi[-1]) / (2 * a**2 * h) - (u[1] - u[-1]) / (2 * a**3 * h))
               - Ks * a * I_u)
    assert eq(r.bc_shear_printed(I_u), paper22 * 2 * h**3 * a**3 / Dz)


def test_outputs_eq23_24():
    G, Dz = r.Gamma, r.D_z
    T24 = G / (2 * a * h) * (phi[1] - phi[-1] - (u[1] - u[-1]) / a)
    assert eq(r.torque(), T24)
    g1, g2 = r.gamma1, r.gamma2
    M23 = Dz * g1 / (a**2 * h**2) * (phi[1] + (-2 + h**2 * (g2 - a) / g1) * phi[0] + phi[-1])
    assert eq(r.moment(), M23)


def test_alpha_derivation_against_print():
    """Eq (3): the energy + Lagrange-Euler derivation reproduces alpha1, alpha3 and
    the static part of alpha2; the inertia term of alpha2 is +2 rho a^4 b Omega^2/D_x,
    where the paper prints -6 (docs/model.md, eq 3)."""
    d1, d2, d3, c_r = r.alphas_derived()
    p1, p2, p3, pc = r.alphas_printed()
    assert eq(d1, p1) and eq(d3, p3) and eq(c_r, pc)
    Om = r.V / r.a
    assert eq(d2 - p2, 8 * r.rho * r.a**4 * r.b * Om**2 / r.D_x)
    assert eq(d2.subs(r.V, 0), p2.subs(r.V, 0))


def test_generated_module_matches_derivation():
    """The generated Python evaluates to the derivation at a random point."""
    import random

    from tirecasadi.generated import ring_expr as gx
    rnd = random.Random(7)
    vals = {s: rnd.uniform(0.5, 2.0) for s in (r.a, r.b, r.D_x, r.N_y, r.rho, r.V, r.K_t)}
    got = gx.alpha_consistent(*[vals[s] for s in (r.a, r.b, r.D_x, r.N_y, r.rho, r.V, r.K_t)])
    want = [float(e.subs(vals)) for e in r.alphas_derived()]
    assert max(abs(g - w) / abs(w) for g, w in zip(got, want)) < 1e-14  # float rounding only


def test_outofplane_derivation_against_print():
    """Eqs (4)-(7): the Euler-Lagrange equations of the free belt's out-of-plane energy
    (derive/ring.py::outofplane_equations).  With the print's energy (torsion Gamma alone, the
    rotary inertia on phi') they reproduce (5)'s delta_1 with N_y b (the dimensional fix),
    delta_2, delta_3 and (7)'s gamma_2 exactly; gamma_1 comes out as minus the printed one
    (torsion resists twist: docs/model.md, "Torsion in (6)").  With the printed sign the
    phi-operator gamma_1 phi'' + gamma_2 phi has the symbol gamma_2 - gamma_1 k^2, which changes
    sign at a real wavenumber: an indefinite (non-physical) torsion stiffness.  The consistent
    energy (the twist tau with Gamma_e = Gamma + (N_y - rho V^2) b^3/12: the Wagner term and the
    rotary inertia turning at V tau) gives the print with Gamma -> Gamma_e, gamma_1's numerator
    Gamma - I a^2 Omega^2 included."""
    d = r.deltas_derived(printed_kinetic=True)
    assert all(eq(x, y) for x, y in zip(d, r.deltas()[:3]))
    assert not eq(d[0], r.deltas_printed()[0])                  # the printed delta_1 is not derived
    g_derived, g_printed = r.gammas_derived(r.K_r, printed_kinetic=True), r.gammas(r.K_r)
    assert eq(g_derived[1], g_printed[1])
    assert eq(g_derived[0], -g_printed[0])
    # the consistent derivation: the print in Gamma_e
    to_e = {r.Gamma: r.Gamma_e}
    assert all(eq(x, y.subs(to_e)) for x, y in zip(r.deltas_derived(), r.deltas()[:3]))
    gc = r.gammas_derived(r.K_r)
    assert eq(gc[1], g_printed[1].subs(to_e))
    assert eq(gc[0], -r.Gamma_e * r.a / (r.Gamma_e + r.D_z))
    assert eq(r.twist_stiffness(), r.Gamma + r.N_y * r.b**3 / 12 - r.I * r.V**2)
    # the derived operator is positive for every wavenumber at V = 0 (gamma_1 < 0 < gamma_2)
    k = sp.Symbol("k", positive=True)
    symbol = sp.simplify((g_derived[1] - g_derived[0] * k**2).subs(r.V, 0))
    assert sp.ask(sp.Q.positive(symbol), sp.Q.positive(r.a) & sp.Q.positive(r.b) & sp.Q.positive(r.D_z)
                  & sp.Q.positive(r.Gamma) & sp.Q.positive(r.K_r)) is True


def _coupled_symbol_roots(d, g, subs):
    """Positive real k of the coupled out-of-plane symbol of (4), (6) with e^(i k theta):
    (k^4 - delta1 k^2 + delta2)(gamma2 - gamma1 k^2) - delta3 k^4 + delta4 k^2 = 0 (a non-decaying
    free-belt mode: the boundary-value problem on [theta0, pi] is singular where one fits)."""
    import numpy as np
    k2 = sp.Symbol("k2")
    d1, d2, d3, d4 = (sp.sympify(e).subs(subs) for e in d)
    g1, g2 = (sp.sympify(e).subs(subs) for e in g)
    poly = sp.Poly(sp.expand((k2**2 - d1 * k2 + d2) * (g2 - g1 * k2) - d3 * k2**2 + d4 * k2), k2)
    roots = np.roots([float(c) for c in poly.all_coeffs()])
    return sorted(float(np.sqrt(z.real)) for z in roots if abs(z.imag) < 1e-9 * abs(z) and z.real > 0)


def test_coupled_outofplane_determinant():
    """Issue 18, item 6: not the phi-operator alone but the coupled determinant of (4), (6).  For the
    default tire (K_r = K_r0, the twist's tangent stiffness at small deflection) the printed gamma_1
    has a real root at k = 2.07 (the pole of the response Q(theta0) docs/model.md describes); the
    derived (6), with Gamma_e, has none at V = 0 and at the speed limit."""
    import tirecasadi as tc
    t = tc.load_tire()
    base = {r.a: t.a, r.b: t.b, r.D_z: t.D_z, r.Gamma: t.Gamma, r.I: t.I, r.rho: t.rho, r.K_s: t.K_s,
            r.p: t.p, r.N_y: t.N_y, r.K_r: t.K_r0}
    d_print = r.deltas()                          # (5) with N_y b: the paper formulation's rows
    printed = _coupled_symbol_roots(d_print, r.gammas(r.K_r), {**base, r.V: 0.0})
    assert len(printed) == 1 and printed[0] == pytest.approx(2.07, abs=0.01), printed
    vmax = tc.speed_max(t)
    for V in (0.0, vmax):
        subs = {**base, r.V: V, r.Gamma_e: r.twist_stiffness().subs({**base, r.V: V})}
        d = tuple(r.deltas_derived()) + (r.deltas()[3],)
        assert _coupled_symbol_roots(d, r.gammas_derived(r.K_r), subs) == [], V
