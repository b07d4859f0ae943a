# GENERATED FILE - DO NOT EDIT.
# Written by derive/generate.py from derive/ring.py with template
# derive/templates/expr_module.py.j2, sympy 1.14.0.
# Regenerate with `make regenerate`; tests/test_generated.py diffs it.
"""Contact-free belt (paper eqs 1-24, 36-37): derived expressions.

Every function takes plain scalars (float or casadi SX/MX) and returns a tuple;
arithmetic only, plus casadi's elementwise atan/cos/sin/sqrt/tan/tanh, which also accept
floats.
"""
from casadi import atan, cos, sin, sqrt, tan, tanh  # noqa: F401

__all__ = ["membrane_prestress", "alpha_consistent", "alpha_paper", "delta_coefficients", "delta_consistent", "gamma_consistent", "gamma_paper", "sidewall_radial", "inplane_row", "spring_row", "staggered_w", "centered_w", "outofplane_rows", "bc_inplane_consistent", "bc_inplane_paper", "contact_end_zeta", "bc_outofplane_common", "bc_slope", "bc_shear_paper", "contact_end_outputs"]

def membrane_prestress(p, r_C, r_D, phi_D, b):
    """Eqs (36), (37): N_x, N_y [N/m].

    Returns (N_x, N_y).
    """
    t0 = (r_C**2 - r_D**2)/r_D
    return (-1/2*p*t0, p*r_D*(1 + t0*(1/tan(phi_D))/b),)

def alpha_consistent(a, b, D_x, N_y, rho, V, K_t):
    """Eq (3) derived: alpha1, alpha2 (without K_r), alpha3, c_r = d alpha2/d K_r.

    Returns (alpha1, alpha2_0, alpha3, c_r).
    """
    t0 = 1/D_x
    t1 = a**2
    t2 = b*t1
    t3 = -N_y*t2
    t4 = V**2*rho
    t5 = t2*t4
    return (t0*(2*D_x + t3 + t5), t0*(D_x + t3 + 2*t5), -t0*t1*(K_t*t1 - b*t4), a**4*t0,)

def alpha_paper(a, b, D_x, N_y, rho, V, K_t):
    """Eq (3) as printed: alpha1, alpha2 (without K_r), alpha3, c_r.

    Returns (alpha1, alpha2_0, alpha3, c_r).
    """
    t0 = a**2
    t1 = 1/D_x
    t2 = t0*t1
    t3 = N_y*b*t2
    t4 = V**2
    t5 = b*rho*t2*t4
    return (-t3 + t5 + 2, -t3 - 6*t5 + 1, t2*(-K_t*t0 + b*rho*t4), a**4*t1,)

def delta_coefficients(a, b, D_z, Gamma, N_y, rho, V, K_s, p):
    """Eq (5), delta_1 with N_y b.

    Returns (delta1, delta2, delta3, delta4).
    """
    t0 = 1/D_z
    t1 = a**2
    t2 = a**4*t0
    return (t0*(-Gamma - N_y*b*t1 + V**2*b*rho*t1), K_s*t2, a*(Gamma*t0 + 1), -b*p*t2,)

def delta_consistent(a, b, D_z, Gamma, N_y, rho, I, V, K_s, p):
    """Eq (5) derived from the energy, with Gamma_e = Gamma + N_y b^3/12 - I V^2.

    Returns (delta1, delta2, delta3, delta4).
    """
    t0 = 1/D_z
    t1 = a**2*b
    t2 = V**2
    t3 = Gamma - I*t2 + (1/12)*N_y*b**3
    t4 = a**4*t0
    return (-t0*(N_y*t1 - rho*t1*t2 + t3), K_s*t4, a*t0*(D_z + t3), -b*p*t4,)

def gamma_consistent(a, b, D_z, Gamma, N_y, I, V, K_r):
    """Eq (7) derived from the energy, with Gamma_e = Gamma + (N_y - rho V^2) b^3/12 (gamma_1 < 0: torsion resists twist); K_r is the radial stiffness acting on the twist.

    Returns (gamma1, gamma2).
    """
    t0 = Gamma - I*V**2 + (1/12)*N_y*b**3
    t1 = a/(D_z + t0)
    return (-t0*t1, (1/4)*t1*(4*D_z + K_r*a**2*b**2),)

def gamma_paper(a, b, D_z, Gamma, I, V, K_r):
    """Eq (7) as printed; K_r is the radial stiffness acting on the twist.

    Returns (gamma1, gamma2).
    """
    t0 = a/(D_z + Gamma)
    return (t0*(Gamma - I*V**2), t0*(D_z + (1/4)*K_r*a**2*b**2),)

def sidewall_radial(xi, K_r0, kappa_r, xi_s):
    """Section 3: K_r(xi) secant, force f(xi) = K_r(xi) xi, tangent f'(xi).

    Returns (K_sec, f, f_tangent).
    """
    t0 = xi/xi_s
    t1 = tanh(t0)
    t2 = kappa_r*t1
    t3 = K_r0*(t2 - 1)
    return (-t3, -t3*xi, K_r0*(kappa_r*t0*(t1**2 - 1) - t2 + 1),)

def inplane_row(v_m3, v_m2, v_m1, v_0, v_p1, v_p2, v_p3, alpha1, alpha2, alpha3, h):
    """Eqs (9), (10): difference form of (1) at a node, times h^6.

    Returns (r9).
    """
    t0 = alpha1*h**2
    t1 = alpha2*h**4
    t2 = 4*t0
    return (alpha3*h**6*v_0 + 6*t0*v_0 + t0*v_m2 + t0*v_p2 - 2*t1*v_0 + t1*v_m1 + t1*v_p1 - t2*v_m1 - t2*v_p1 - 20*v_0 + 15*v_m1 - 6*v_m2 + v_m3 + 15*v_p1 - 6*v_p2 + v_p3,)

def spring_row(f_plus, f_minus, c_r, h):
    """Radial spring term c_r (f(w))' of (1), staggered, times h^6.

    Returns (r_spring).
    """
    return (c_r*h**5*(-f_minus + f_plus),)

def staggered_w(v_m1, v_0, v_p1, h):
    """Eq (2): w = v' at i+1/2 and i-1/2.

    Returns (w_plus, w_minus).
    """
    t0 = 1/h
    return (-t0*(v_0 - v_p1), t0*(v_0 - v_m1),)

def centered_w(v_m1, v_p1, h):
    """Eq (2): w = v' at node i (central difference).

    Returns (w).
    """
    return (-1/2*(v_m1 - v_p1)/h,)

def outofplane_rows(u_m2, u_m1, u_0, u_p1, u_p2, phi_m1, phi_0, phi_p1, delta1, delta2, delta3, delta4, gamma1, gamma2, h):
    """Eqs (15)-(17): difference forms of (4) times h^4 and (6) times h^2.

    Returns (r15a, r15b).
    """
    t0 = h**2
    t1 = delta1*t0
    t2 = h**4
    t3 = delta3*t0
    t4 = 2*u_0
    t5 = 2*phi_0
    return (delta2*t2*u_0 + delta4*phi_0*t2 + phi_m1*t3 + phi_p1*t3 - t1*t4 + t1*u_m1 + t1*u_p1 - t3*t5 + 6*u_0 - 4*u_m1 + u_m2 - 4*u_p1 + u_p2, gamma1*phi_m1 + gamma1*phi_p1 - gamma1*t5 + gamma2*phi_0*t0 - t4 + u_m1 + u_p1,)

def bc_inplane_consistent(v_m2, v_m1, v_0, v_p1, v_p2, a, theta0, h, rot_end, m_end, D_x):
    """Eqs (12)-(14), (14) with the exact a(theta0 - sin theta0).

    Returns (r12, r13, r14).
    """
    t0 = 2*v_0
    t1 = h**2
    t2 = a*t1
    t3 = sin(theta0)
    t4 = 2*a*h
    return (-rot_end*t2 - t0 + t1*v_0 + t2*theta0 + v_m1 + v_p1, -t1*v_m1 + t1*v_p1 + 2*v_m1 - v_m2 - 2*v_p1 + v_p2 - 2*a**2*h**3*m_end/D_x, h*t0*cos(theta0) + t3*t4 + t3*v_m1 - t3*v_p1 - t4*theta0,)

def bc_inplane_paper(v_m2, v_m1, v_0, v_p1, v_p2, a, theta0, h, rot_end, m_end, D_x):
    """Eqs (12)-(14) as printed (j dtheta -> theta0).

    Returns (r12, r13, r14).
    """
    t0 = h**2
    t1 = a*t0
    t2 = sin(theta0)
    return (-rot_end*t1 + t0*v_0 + t1*theta0 - 2*v_0 + v_m1 + v_p1, -t0*v_m1 + t0*v_p1 + 2*v_m1 - v_m2 - 2*v_p1 + v_p2 - 2*a**2*h**3*m_end/D_x, -1/3*a*h*theta0**3 + 2*h*v_0*cos(theta0) + t2*v_m1 - t2*v_p1,)

def contact_end_zeta(v_m1, v_0, v_p1, theta0, h):
    """Eq (28): elastic displacement zeta of the contact end [m].

    Returns (zeta).
    """
    return (v_0*sin(theta0) - 1/2*(v_m1 - v_p1)*cos(theta0)/h,)

def bc_outofplane_common(u_0, phi_0, zeta, a, theta0, alpha):
    """Eqs (20), (21) at the contact end.

    Returns (r20, r21).
    """
    return (a*(alpha + phi_0), u_0 + (a*(cos(theta0) - 1) - zeta)*tan(alpha),)

def bc_slope(u_m1, u_p1, a, theta0, alpha, h):
    """Consistent third end condition u' = a sin(theta0) tan(alpha), times 2h.

    Returns (r22).
    """
    return (-2*a*h*sin(theta0)*tan(alpha) - u_m1 + u_p1,)

def bc_shear_paper(u_m2, u_m1, u_0, u_p1, u_p2, phi_m1, phi_0, phi_p1, int_u, a, D_z, Gamma, K_s, h):
    """Eq (22) as printed (phi sum read as difference), scaled to a length.

    Returns (r22).
    """
    t0 = h**2
    t1 = a*phi_m1*t0
    t2 = 1/D_z
    t3 = Gamma*t2
    return (Gamma*a*phi_p1*t0*t2 + Gamma*t0*t2*u_m1 - 2*K_s*a**4*h**3*int_u*t2 + a*phi_p1*t0 - t0*t3*u_p1 - t1*t3 - t1 + 2*u_m1 - u_m2 - 2*u_p1 + u_p2,)

def contact_end_outputs(v_m2, v_m1, v_0, v_p1, v_p2, u_m1, u_p1, phi_m1, phi_0, phi_p1, a, D_x, D_z, Gamma, gamma1, gamma2, h):
    """Eqs (23), (24) and the shear F at the contact end: F [N], T [N m], M [N m].

    Returns (F, T, M).
    """
    t0 = h**(-2)
    t1 = 1/a
    return (D_x*t0*(t0*(6*v_0 - 4*v_m1 + v_m2 - 4*v_p1 + v_p2) - 2*v_0 + v_m1 + v_p1)/a**3, -1/2*Gamma*t1*(phi_m1 - phi_p1 - t1*(u_m1 - u_p1))/h, D_z*(gamma1*t0*(-2*phi_0 + phi_m1 + phi_p1) - phi_0*(a - gamma2))/a**2,)
