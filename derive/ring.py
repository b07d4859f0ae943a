"""Contact-free belt, paper sections 2-3 (eqs 1-24, 36-37), derived with SymPy.

Build time only.  Everything the runtime needs from here is emitted into
``generated/ring_expr.py`` by ``derive/generate.py``; the runtime never imports
this module (nor sympy).

What is derived here rather than typed in:
* the in-plane equation (1)-(3) from the ring's strain energy and d'Alembert's
  inertia forces under the Lagrange-Euler transformation (8);
* every difference equation (9)-(10), (15)-(17) and every discrete boundary
  condition (12)-(14), (20)-(22) from its continuous form by finite-difference
  weights (``sympy.finite_diff_weights``);
* the contact-end outputs (23), (24), zeta and F likewise.
* the out-of-plane equations (4), (6) from the free belt's out-of-plane energy
  (``outofplane_equations``): they give (5)'s delta_1 (with N_y b, the dimensional
  fix), delta_2, delta_3 and (7)'s gamma_2 as printed, and gamma_1 with the sign
  opposite to the print (the 'consistent' formulation; docs/model.md, "Torsion in
  (6)"); delta_4, the follower pressure, has no potential and is the paper's.
Tests check every expression here for dimensional homogeneity (derive/dims.py).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp
from sympy.calculus.euler import euler_equations

# ---------------------------------------------------------------- symbols
theta = sp.Symbol("theta", real=True)
a, b, p = sp.symbols("a b p", positive=True)
r_C, r_D, phi_D = sp.symbols("r_C r_D phi_D", positive=True)
D_x, D_z, Gamma, I = sp.symbols("D_x D_z Gamma I", positive=True)
rho, V = sp.symbols("rho V", nonnegative=True)
K_r, K_t, K_s = sp.symbols("K_r K_t K_s", positive=True)
K_r0, kappa_r, xi_s, xi = sp.symbols("K_r0 kappa_r xi_s xi", real=True)
N_x, N_y = sp.symbols("N_x N_y", real=True)
# the free belt's twist stiffness (consistent): torsion, the Wagner term of the inflation tension
# on the twisted strip, less the rotary inertia transported through the twist (Lagrange-Euler)
Gamma_e = sp.Symbol("Gamma_e", real=True)
theta0, alpha, h = sp.symbols("theta0 alpha h", real=True)
zeta = sp.Symbol("zeta", real=True)
# the junction's end rotation [rad] and end moment [N m] of the in-plane ring at theta0, (12), (13)
rot_end, m_end = sp.symbols("rot_end m_end", real=True)
Omega = V / a  # rotation speed of the belt, Omega = V / a (section 2)

alpha1, alpha2, alpha3 = sp.symbols("alpha1 alpha2 alpha3", real=True)
delta1, delta2, delta3, delta4 = sp.symbols("delta1 delta2 delta3 delta4", real=True)
gamma1, gamma2 = sp.symbols("gamma1 gamma2", real=True)


def _name(field_, k):
    return f"{field_}_{'m' if k < 0 else 'p' if k > 0 else ''}{abs(k)}"


def nodes(field_, lo, hi):
    """Nodal values field_{i+k}, k = lo..hi, as symbols v_m3 ... v_0 ... v_p3."""
    return {k: sp.Symbol(_name(field_, k), real=True) for k in range(lo, hi + 1)}


v_ = nodes("v", -3, 3)
u_ = nodes("u", -2, 2)
phi_ = nodes("phi", -1, 1)


def fd(order, width, values, spacing=h):
    """Central finite difference of the given order over offsets -width..width."""
    offs = list(range(-width, width + 1))
    wts = sp.finite_diff_weights(order, offs, 0)[order][-1]
    return sum(sp.nsimplify(c) * values[k] for c, k in zip(wts, offs)) / spacing**order


# ------------------------------------------------------- eqs (36), (37)
def prestress():
    """Eqs (36), (37): inflation membrane forces N_x, N_y of the belt."""
    Nx = p * (r_D**2 - r_C**2) / (2 * r_D)
    Ny = p * r_D * (1 - (r_D**2 - r_C**2) / (r_D * b) * sp.cot(phi_D))
    return Nx, Ny


# ------------------------------------------------------- eqs (1)-(3), (8)
def inplane_equation():
    """Eqs (1)-(3), (8): the in-plane ODE derived from energy plus inertia.

    Inextensible ring, w = v' (2), inward w, tangential v.  Strain energy per
    unit angle: bending (curvature change (w''+w)/a^2), radial and tangential
    sidewall springs and the inflation tension N_y b acting on the rotations.
    Inertia: the belt rotates at Omega; a material point at spatial angle
    theta = theta_m + Omega t has position (a - w) e_r(theta + v/a); its
    acceleration, linearised, gives d'Alembert forces whose virtual work is
    added (Lagrange-Euler transformation, d/dt = Omega d/dtheta, eq 8).
    Returns the operator normalised so that v^(6) has coefficient 1, and the
    coefficients (alpha1, alpha2, alpha3).
    """
    vf = sp.Function("v")
    Vt = vf(theta)
    Wt = Vt.diff(theta)
    U = a * (D_x / (2 * a**4) * (Wt.diff(theta, 2) + Wt) ** 2
             + K_r / 2 * Wt**2 + K_t / 2 * Vt**2
             + N_y * b / (2 * a**2) * (Wt.diff(theta) ** 2 - Wt**2))
    EL = euler_equations(U, [Vt], [theta])[0].lhs

    # d'Alembert inertia under the Lagrange-Euler transformation
    t, thm, eps = sp.symbols("t theta_m epsilon", real=True)
    s = thm + Omega * t
    vv = eps * vf(s)
    ww = eps * sp.diff(vf(s), thm)
    r = a - ww
    ang = s + vv / a
    R = sp.Matrix([r * sp.cos(ang), r * sp.sin(ang)])
    acc = R.diff(t, 2)
    e_r = sp.Matrix([sp.cos(s), sp.sin(s)])
    e_t = sp.Matrix([-sp.sin(s), sp.cos(s)])
    lin = lambda e: sp.diff(e, eps).subs(eps, 0)  # noqa: E731  first order in the deformation
    acc_r = lin(acc.dot(e_r))
    acc_t = lin(acc.dot(e_t))

    def spatial(e):
        return sp.simplify(e.subs(t, 0).doit().subs(thm, theta).doit())

    acc_r, acc_t = spatial(acc_r), spatial(acc_t)
    m = rho * b  # belt mass per unit length
    # delta W = int (-m acc) . (-dw e_r + dv e_t) a dtheta, dw = dv'  ->  G dv
    G = -m * (sp.diff(acc_r, theta) + acc_t)
    op = sp.expand(EL - a * G)
    d = [sp.Derivative(Vt, (theta, k)) if k else Vt for k in range(7)]
    lead = op.coeff(d[6])
    op = sp.expand(op / lead)
    coef = {k: sp.simplify(op.coeff(d[k])) for k in (4, 2, 0)}
    assert sp.simplify(op - d[6] - sum(coef[k] * d[k] for k in coef)) == 0
    return op, (coef[4], coef[2], coef[0]), Vt


def alphas_derived():
    """Eq (3) as derived: (alpha1, alpha2 without the K_r term, alpha3, d alpha2/d K_r)."""
    _, (a1, a2, a3), _ = inplane_equation()
    c_r = sp.diff(a2, K_r)
    return sp.simplify(a1), sp.simplify(a2 - c_r * K_r), sp.simplify(a3), sp.simplify(c_r)


def alphas_printed():
    """Eq (3) as printed in the paper (the 'paper' formulation)."""
    a1 = 2 - N_y * a**2 * b / D_x + rho * a**4 * b * Omega**2 / D_x
    a2_0 = 1 - N_y * a**2 * b / D_x - 6 * rho * a**4 * b * Omega**2 / D_x
    a3 = rho * a**4 * b * Omega**2 / D_x - K_t * a**4 / D_x
    return a1, a2_0, a3, a**4 / D_x


def deltas():
    """Eq (5) with N_y -> N_y b in delta_1 (dimension check, docs/model.md)."""
    d1 = -N_y * b * a**2 / D_z - Gamma / D_z + rho * a**4 * b * Omega**2 / D_z
    d2 = K_s * a**4 / D_z
    d3 = a + a * Gamma / D_z
    d4 = -p * a**4 * b / D_z
    return d1, d2, d3, d4


def deltas_printed():
    """Eq (5) exactly as printed (delta_1 without b: dimensionally inhomogeneous)."""
    d1 = -N_y * a**2 / D_z - Gamma / D_z + rho * a**4 * b * Omega**2 / D_z
    return (d1,) + deltas()[1:]


def gammas(K):
    """Eq (7) as printed; K is the radial spring stiffness acting on the twist (the 'paper'
    formulation: with (6) as printed the torsion stiffness enters with the wrong sign)."""
    g1 = (Gamma - I * a**2 * Omega**2) * a / (Gamma + D_z)
    g2 = (D_z + K * a**2 * b**2 / 4) * a / (Gamma + D_z)
    return g1, g2


def twist_stiffness():
    """Gamma_e = Gamma + N_y b^3/12 - I V^2 [N m^2] (= Gamma + (N_y - rho V^2) b^3/12 with the derived
    I = rho b^3/12): the coefficient of tau^2/2 in the free belt's
    out-of-plane Lagrangian (consistent; docs/model.md, "Torsion in (6)").  Torsion Gamma; the
    Wagner term: the fibres at x of a strip twisted by tau stretch by x^2 tau^2/2, which the
    inflation tension N_y resists, N_y b^3/12; the rotary inertia I = rho b^3/12 transported at V
    turns a section about its tangent at V tau (zero for a rigidly tilted ring, unlike V phi'/a),
    kinetic energy I V^2 tau^2/2."""
    return Gamma + N_y * b**3 / 12 - I * V**2       # I = rho b^3/12 unless the tire overrides it


def outofplane_equations(K, printed_kinetic=False):
    """Eqs (4), (6) derived: the Euler-Lagrange equations of the free belt's out-of-plane energy.

    Per unit angle: lateral bending D_z with the curvature change kappa = (u'' + a phi)/a^2 (zero
    for a rigid tilt u = a e sin(theta), phi = e sin(theta)), the twist tau = (phi' - u'/a)/a with
    the stiffness Gamma_e (twist_stiffness: torsion, Wagner term, rotary transport; T = Gamma_e tau
    at the end, eq (24)), the lateral sidewall spring K_s, the radial springs K at +-b/2 acting on
    the twist (K b^2 phi^2 / 8), the inflation tension N_y b on the slope u'/a, minus the kinetic
    energy of the Lagrange-Euler transport d/dt = Omega d/dtheta (8) of the belt mass rho b.  The
    follower pressure's delta4 (5) has no potential and is not part of it.  printed_kinetic: the
    energy whose equations the print's (5), (7) are (torsion Gamma alone, the rotary inertia on
    phi': I Omega^2 phi'^2/2), for the test against the print.  Returns (the u equation scaled to a
    unit coefficient of u^(4), the phi equation scaled to a unit coefficient of u'', (u, phi)).
    """
    uf, pf = sp.Function("u"), sp.Function("phi")
    U, P = uf(theta), pf(theta)
    kappa = (U.diff(theta, 2) + a * P) / a**2
    tau = (P.diff(theta) - U.diff(theta) / a) / a
    G_tau = Gamma if printed_kinetic else Gamma_e
    strain = a * (D_z / 2 * kappa**2 + G_tau / 2 * tau**2 + K_s / 2 * U**2 + K * b**2 / 8 * P**2
                  + N_y * b / (2 * a**2) * U.diff(theta) ** 2)
    kinetic = a * rho * b / 2 * (Omega * U.diff(theta)) ** 2
    if printed_kinetic:
        kinetic += a * I / 2 * (Omega * P.diff(theta)) ** 2
    eu, ep = (sp.expand(e.lhs) for e in euler_equations(strain - kinetic, [U, P], [theta]))
    eu = sp.expand(eu / eu.coeff(U.diff(theta, 4)))
    ep = sp.expand(ep / ep.coeff(U.diff(theta, 2)))
    return eu, ep, (U, P)


def deltas_derived(printed_kinetic=False):
    """delta_1, delta_2, delta_3 of (5) read off the derived u equation (delta_4: no potential),
    in Gamma_e (consistent)."""
    eu, _, (U, P) = outofplane_equations(K_r, printed_kinetic)
    return tuple(sp.simplify(eu.coeff(d)) for d in (U.diff(theta, 2), U, P.diff(theta, 2)))


def gammas_derived(K, printed_kinetic=False):
    """Eq (7) derived (the 'consistent' formulation): gamma_1, gamma_2 of (6), u'' + gamma_1 phi''
    + gamma_2 phi = 0, read off the derived phi equation, in Gamma_e.  With the print's energy
    (printed_kinetic) gamma_2 is the printed one and gamma_1 minus the printed one: torsion resists
    twist (docs/model.md, "Torsion in (6)")."""
    _, ep, (U, P) = outofplane_equations(K_r, printed_kinetic)   # with the symbol, then K
    return tuple(sp.simplify(ep.coeff(d)).subs(K_r, K) for d in (P.diff(theta, 2), P))


# ------------------------------------------------------- sidewall law
def sidewall_radial():
    """Radial sidewall spring softening with inward deflection (section 3).

    K_r(xi) = K_r0 (1 - kappa_r tanh(xi/xi_s)): secant stiffness; the force per
    unit length is f = K_r(xi) xi, the tangent stiffness f'(xi).
    """
    Ksec = K_r0 * (1 - kappa_r * sp.tanh(xi / xi_s))
    f = Ksec * xi
    return Ksec, f, sp.diff(f, xi)


# ------------------------------------------------------- difference equations
def inplane_row():
    """Eqs (9)-(10): difference form of (1) at node i, multiplied by h^6."""
    L = fd(6, 3, v_) + alpha1 * fd(4, 2, v_) + alpha2 * fd(2, 1, v_) + alpha3 * v_[0]
    return sp.expand(L * h**6)


def betas():
    """Eq (10): the coefficients beta_1..beta_5 read off the derived row."""
    row = inplane_row()
    return tuple(sp.expand(row.coeff(v_[k])) for k in (2, 1, 0, -1, -2))


def spring_row(c_r, f_plus, f_minus):
    """Radial-spring part of (1), c_r (f(w))', staggered: w_(i+-1/2), times h^6."""
    return sp.expand(h**6 * c_r * (f_plus - f_minus) / h)


def staggered_w():
    """w at i+1/2 and i-1/2 by (2), w = v'."""
    return (v_[1] - v_[0]) / h, (v_[0] - v_[-1]) / h


def outofplane_rows():
    """Eqs (15)-(17): difference forms of (4) times h^4 and (6) times h^2."""
    r4 = (fd(4, 2, u_) + delta1 * fd(2, 1, u_) + delta2 * u_[0]
          + delta3 * fd(2, 1, phi_) + delta4 * phi_[0]) * h**4
    r6 = (fd(2, 1, u_) + gamma1 * fd(2, 1, phi_) + gamma2 * phi_[0]) * h**2
    return sp.expand(r4), sp.expand(r6)


def nu_lambda_gamma():
    """Eq (17): nu_1, nu_2, lambda_1, lambda_2, gammabar_1 read off the rows."""
    r4, r6 = outofplane_rows()
    return (r4.coeff(u_[1]), r4.coeff(u_[0]), r4.coeff(phi_[1]), r4.coeff(phi_[0]),
            r6.coeff(phi_[0]))


# ------------------------------------------------------- boundary conditions
def zeta_expr():
    """Elastic displacement of the contact end towards the hub (Z direction), (28)."""
    return v_[0] * sp.sin(theta0) + fd(1, 1, v_) * sp.cos(theta0)


def bc_inplane(horizontal):
    """Eqs (12)-(14) at the contact end theta0 (grid spans [theta0, pi]), with the junction's end
    rotation rot_end and end moment m_end (docs/model.md, "The contact belt's ends"; both 0 give
    the paper's rows).

    (12) belt rotation: v'' + v = -a theta0 + a rot_end: the ring's tangent angle
         theta0 + (v'' + v)/a (w inward, w = v') equals the contact belt's end slope rot_end
         (the paper's flat end: rot_end = 0)
    (13) moment:        D_x (w'' + w)/a^2 = m_end, w'' + w = v''' + v' (the paper: m_end = 0)
    (14) horizontal displacement of the end: v cos(theta0) - v' sin(theta0) = horizontal
    """
    r12 = (fd(2, 1, v_) + v_[0] + a * theta0 - a * rot_end) * h**2
    r13 = (fd(3, 2, v_) + fd(1, 1, v_) - a**2 * m_end / D_x) * 2 * h**3
    r14 = (v_[0] * sp.cos(theta0) - fd(1, 1, v_) * sp.sin(theta0) - horizontal) * 2 * h
    return tuple(sp.expand(r) for r in (r12, r13, r14))


def horizontal_exact():
    """An inextensible arc a theta0 laid flat: end moves by a (theta0 - sin theta0)."""
    return a * (theta0 - sp.sin(theta0))


def horizontal_printed():
    """Eq (14)'s right-hand side: the cubic approximation a theta0^3 / 6."""
    return a * theta0**3 / 6


def bc_outofplane_common():
    """Eqs (20), (21): twist and lateral displacement at the contact end."""
    r20 = a * (phi_[0] + alpha)  # times a: a length like every other row
    r21 = u_[0] - (a * (1 - sp.cos(theta0)) + zeta) * sp.tan(alpha)
    return r20, r21


def bc_continuity():
    """Consistent third end condition (times 2h): the free belt continues the contact belt,
    u' = theta0 (u'' + a phi) at theta0 (docs/model.md, "The contact belt's ends").

    The contact belt, flat on the road, bends in its plane with the curvature kappa_c = u_c''(y)
    under the moment the free belt applies at its ends: moment continuity (one D_z), kappa_c =
    kappa = (u'' + a phi)/a^2, the free belt's in-plane curvature of (23) (M = -D_z kappa).  With
    that uniform curvature and no slope at the centre y = 0 (fore-aft symmetry), its slope at the
    end y = c = a theta0 is kappa c; slope continuity at the end (u' = a du_c/dy) gives
    u' = a c kappa = theta0 (u'' + a phi).
    """
    return sp.expand((fd(1, 1, u_) - theta0 * (fd(2, 1, u_) + a * phi_[0])) * 2 * h)


def bc_slope():
    """Reading "slope" (times 2h): u' = a sin(theta0) tan(alpha), the derivative of (21) in theta0.

    (21) holds at every contact end theta0, but differentiating it in theta0 compares two contact
    ends, not two points of one belt: the contact belt it implies is bent with curvature
    +tan(alpha)/a, towards side 2 (docs/model.md, "The contact belt's ends").
    """
    return sp.expand((fd(1, 1, u_) - a * sp.sin(theta0) * sp.tan(alpha)) * 2 * h)


def bc_normal():
    """Reading "normal" (times 2h): u' = -a sin(theta0) tan(alpha): every point of the contact belt
    pushed onto the road along the road's normal (u = delta_r tan(alpha), delta_r = a cos(theta) - h0
    falling along the belt), the in-plane curvature sin(alpha)/a of (30), (42) on side 1's side."""
    return sp.expand((fd(1, 1, u_) + a * sp.sin(theta0) * sp.tan(alpha)) * 2 * h)


def bc_straight():
    """Reading "straight" (times 2h): u' = 0, a contact belt that does not bend in its plane (the
    limit of an in-plane stiff belt, D_z -> infinity in the contact)."""
    return sp.expand(fd(1, 1, u_) * 2 * h)


# the ring's third out-of-plane end condition, by name (layout END_CONDITIONS; (22) is bc_shear_printed)
THIRD_END_CONDITIONS = {"continuity": bc_continuity, "slope": bc_slope, "normal": bc_normal,
                        "straight": bc_straight}


def bc_shear_printed(int_u):
    """Eq (22): in-plane shear at the end = lateral spring resultant of the free belt.

    Printed (phi_{j+1} + phi_{j-1}) is read as the difference (a sum over
    Delta theta diverges under refinement); int_u = int_theta0^pi u dtheta.
    Multiplied by 2 h^3 a^3 / D_z: a length like the other rows.
    """
    lhs = (D_z * (fd(3, 2, u_) / a**3 + fd(1, 1, phi_) / a**2)
           + Gamma * (fd(1, 1, phi_) / a**2 - fd(1, 1, u_) / a**3))
    return sp.expand((lhs - K_s * a * int_u) * 2 * h**3 * a**3 / D_z)


# ------------------------------------------------------- contact-end outputs
def shear_force():
    """Transverse (radial) shear F = D_x/a^3 (w''' + w') at the contact end.

    Sign: positive when the contact belt pushes the free belt inward (towards
    the hub): the free belt then presses the contact end onto the road and
    carries part of the load in (57), (59).  (A beam on an elastic foundation
    loaded at its left end by P in +w has P = EI w'''(0), the same sign.)
    """
    return D_x / a**3 * (fd(4, 2, v_) + fd(2, 1, v_))


def torque(stiffness=Gamma):
    """Eq (24): torsional moment T = Gamma/a (phi' - u'/a) at the contact end (consistent: with
    Gamma_e, the natural boundary term of the twist energy)."""
    return stiffness / a * (fd(1, 1, phi_) - fd(1, 1, u_) / a)


def moment():
    """Eq (23) with D_x -> D_z: in-plane bending moment at the contact end."""
    return D_z / a**2 * (gamma1 * fd(2, 1, phi_) + (gamma2 - a) * phi_[0])


# ------------------------------------------------------- what is generated
@dataclass
class Gen:
    name: str
    doc: str
    args: list
    outs: list
    out_names: list = field(default_factory=list)


def _vs(lo, hi, d=v_):
    return [d[k] for k in range(lo, hi + 1)]


def functions():
    """The list of functions written into generated/ring_expr.py."""
    Nx, Ny = prestress()
    ad = alphas_derived()
    ap = alphas_printed()
    Ksec, f, fprime = sidewall_radial()
    fp_, fm_ = sp.symbols("f_plus f_minus", real=True)
    c_r = sp.Symbol("c_r", real=True)
    int_u = sp.Symbol("int_u", real=True)
    alpha_args = [a, b, D_x, N_y, rho, V, K_t]
    vargs = _vs(-3, 3)
    v5 = _vs(-2, 2)
    uargs = _vs(-2, 2, u_)
    pargs = _vs(-1, 1, phi_)
    g1, g2 = gammas(K_r)
    r4, r6 = outofplane_rows()
    return [
        Gen("membrane_prestress", "Eqs (36), (37): N_x, N_y [N/m].", [p, r_C, r_D, phi_D, b],
            [Nx, Ny], ["N_x", "N_y"]),
        Gen("alpha_consistent", "Eq (3) derived: alpha1, alpha2 (without K_r), alpha3, c_r = d alpha2/d K_r.",
            alpha_args, list(ad), ["alpha1", "alpha2_0", "alpha3", "c_r"]),
        Gen("alpha_paper", "Eq (3) as printed: alpha1, alpha2 (without K_r), alpha3, c_r.",
            alpha_args, list(ap), ["alpha1", "alpha2_0", "alpha3", "c_r"]),
        Gen("delta_coefficients", "Eq (5), delta_1 with N_y b.", [a, b, D_z, Gamma, N_y, rho, V, K_s, p],
            list(deltas()), ["delta1", "delta2", "delta3", "delta4"]),
        Gen("delta_consistent", "Eq (5) derived from the energy, with Gamma_e = Gamma + N_y b^3/12 - I V^2.",
            [a, b, D_z, Gamma, N_y, rho, I, V, K_s, p],
            [e.subs(Gamma_e, twist_stiffness()) for e in deltas_derived()] + [deltas()[3]],
            ["delta1", "delta2", "delta3", "delta4"]),
        Gen("gamma_consistent", "Eq (7) derived from the energy, with Gamma_e = Gamma + (N_y - rho V^2) b^3/12 "
            "(gamma_1 < 0: torsion resists twist); K_r is the radial stiffness acting on the twist.",
            [a, b, D_z, Gamma, N_y, I, V, K_r], [e.subs(Gamma_e, twist_stiffness()) for e in gammas_derived(K_r)],
            ["gamma1", "gamma2"]),
        Gen("gamma_paper", "Eq (7) as printed; K_r is the radial stiffness acting on the twist.",
            [a, b, D_z, Gamma, I, V, K_r], [g1, g2], ["gamma1", "gamma2"]),
        Gen("sidewall_radial", "Section 3: K_r(xi) secant, force f(xi) = K_r(xi) xi, tangent f'(xi).",
            [xi, K_r0, kappa_r, xi_s], [Ksec, f, fprime], ["K_sec", "f", "f_tangent"]),
        Gen("inplane_row", "Eqs (9), (10): difference form of (1) at a node, times h^6.",
            vargs + [alpha1, alpha2, alpha3, h], [inplane_row()], ["r9"]),
        Gen("spring_row", "Radial spring term c_r (f(w))' of (1), staggered, times h^6.",
            [fp_, fm_, c_r, h], [spring_row(c_r, fp_, fm_)], ["r_spring"]),
        Gen("staggered_w", "Eq (2): w = v' at i+1/2 and i-1/2.", [v_[-1], v_[0], v_[1], h],
            list(staggered_w()), ["w_plus", "w_minus"]),
        Gen("centered_w", "Eq (2): w = v' at node i (central difference).", [v_[-1], v_[1], h],
            [fd(1, 1, v_)], ["w"]),
        Gen("outofplane_rows", "Eqs (15)-(17): difference forms of (4) times h^4 and (6) times h^2.",
            uargs + pargs + [delta1, delta2, delta3, delta4, gamma1, gamma2, h], [r4, r6], ["r15a", "r15b"]),
        Gen("bc_inplane_consistent", "Eqs (12)-(14), (14) with the exact a(theta0 - sin theta0).",
            v5 + [a, theta0, h, rot_end, m_end, D_x], list(bc_inplane(horizontal_exact())), ["r12", "r13", "r14"]),
        Gen("bc_inplane_paper", "Eqs (12)-(14) as printed (j dtheta -> theta0).",
            v5 + [a, theta0, h, rot_end, m_end, D_x], list(bc_inplane(horizontal_printed())), ["r12", "r13", "r14"]),
        Gen("contact_end_zeta", "Eq (28): elastic displacement zeta of the contact end [m].",
            [v_[-1], v_[0], v_[1], theta0, h], [zeta_expr()], ["zeta"]),
        Gen("bc_outofplane_common", "Eqs (20), (21) at the contact end.",
            [u_[0], phi_[0], zeta, a, theta0, alpha], list(bc_outofplane_common()), ["r20", "r21"]),
        Gen("bc_slope", "Consistent third end condition u' = a sin(theta0) tan(alpha), times 2h.",
            [u_[-1], u_[1], a, theta0, alpha, h], [bc_slope()], ["r22"]),
        Gen("bc_shear_paper", "Eq (22) as printed (phi sum read as difference), scaled to a length.",
            uargs + pargs + [int_u, a, D_z, Gamma, K_s, h], [bc_shear_printed(int_u)], ["r22"]),
        Gen("contact_end_outputs", "Eqs (23), (24) and the shear F at the contact end: F [N], T [N m], M [N m].",
            v5 + [u_[-1], u_[1]] + pargs + [a, D_x, D_z, Gamma, gamma1, gamma2, h],
            [shear_force(), torque(), moment()], ["F", "T", "M"]),
    ]
