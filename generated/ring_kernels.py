# GENERATED FILE - DO NOT EDIT.
# Written by derive/generate.py from derive/ring_kernels.py with template
# derive/templates/ring_kernels.py.j2, sympy 1.14.0.
# Regenerate with `make regenerate`; tests/test_generated.py diffs it.
"""The free belt's node kernels (paper eqs 1-24), with their Jacobians.

The same CSE'd expressions as generated/tirecasadi_ring_kernels.c (long double there).
Each function takes s (its stencil values) and c (RING_COEF; not for ring_coef_*),
indexable sequences of floats or casadi SX/MX, and returns a tuple.
"""
from casadi import cos, sin, sqrt, tan, tanh  # noqa: F401
from math import pi  # noqa: F401

RING_COEF = ("a", "b", "theta0", "n_nodes", "h", "V", "alpha1", "alpha2_0", "alpha3", "c_r", "delta1", "delta2", "delta3", "delta4", "K_r0", "kappa_r", "xi_s", "D_x", "D_z", "Gamma", "I", "K_s", "Gamma_e",)
RING_COEF_CONSISTENT_OUT = ("a", "b", "theta0", "n_nodes", "h", "V", "alpha1", "alpha2_0", "alpha3", "c_r", "delta1", "delta2", "delta3", "delta4", "K_r0", "kappa_r", "xi_s", "D_x", "D_z", "Gamma", "I", "K_s", "Gamma_e",)
RING_IP_ROW_CONSISTENT_OUT = ("r", "dr_dv0", "dr_dv1", "dr_dv2", "dr_dv3", "dr_dv4", "dr_dv5", "dr_dv6", "dr_dtheta0",)
RING_IP_END_CONSISTENT_OUT = ("r12", "r13", "r14", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "dr0_dtheta0", "dr1_dtheta0", "dr2_dtheta0",)
RING_OOP_ROW_CONSISTENT_OUT = ("r15a", "r15b", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "dr15a_dtheta0", "dr15b_dtheta0",)
RING_END_CONSISTENT_OUT = ("zeta", "F", "T", "M", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J30", "J31", "J32", "J33", "J34", "J35", "J36", "J37", "J38", "J39", "dzeta_dtheta0", "dF_dtheta0", "dT_dtheta0", "dM_dtheta0",)
RING_COEF_PAPER_OUT = ("a", "b", "theta0", "n_nodes", "h", "V", "alpha1", "alpha2_0", "alpha3", "c_r", "delta1", "delta2", "delta3", "delta4", "K_r0", "kappa_r", "xi_s", "D_x", "D_z", "Gamma", "I", "K_s", "Gamma_e",)
RING_IP_ROW_PAPER_OUT = ("r", "dr_dv0", "dr_dv1", "dr_dv2", "dr_dv3", "dr_dv4", "dr_dv5", "dr_dv6", "dr_dtheta0",)
RING_IP_END_PAPER_OUT = ("r12", "r13", "r14", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "dr0_dtheta0", "dr1_dtheta0", "dr2_dtheta0",)
RING_OOP_ROW_PAPER_OUT = ("r15a", "r15b", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "dr15a_dtheta0", "dr15b_dtheta0",)
RING_END_PAPER_OUT = ("zeta", "F", "T", "M", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J30", "J31", "J32", "J33", "J34", "J35", "J36", "J37", "J38", "J39", "dzeta_dtheta0", "dF_dtheta0", "dT_dtheta0", "dM_dtheta0",)
RING_OOP_END_CONTINUITY_OUT = ("r20", "r21", "r22", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J010", "J011", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J110", "J111", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J210", "J211", "dr20_dtheta0", "dr21_dtheta0", "dr22_dtheta0",)
RING_OOP_END_SLOPE_OUT = ("r20", "r21", "r22", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J010", "J011", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J110", "J111", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J210", "J211", "dr20_dtheta0", "dr21_dtheta0", "dr22_dtheta0",)
RING_OOP_END_NORMAL_OUT = ("r20", "r21", "r22", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J010", "J011", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J110", "J111", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J210", "J211", "dr20_dtheta0", "dr21_dtheta0", "dr22_dtheta0",)
RING_OOP_END_STRAIGHT_OUT = ("r20", "r21", "r22", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J010", "J011", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J110", "J111", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J210", "J211", "dr20_dtheta0", "dr21_dtheta0", "dr22_dtheta0",)
RING_OOP_END_SHEAR_OUT = ("r20", "r21", "r22", "J00", "J01", "J02", "J03", "J04", "J05", "J06", "J07", "J08", "J09", "J010", "J011", "J10", "J11", "J12", "J13", "J14", "J15", "J16", "J17", "J18", "J19", "J110", "J111", "J20", "J21", "J22", "J23", "J24", "J25", "J26", "J27", "J28", "J29", "J210", "J211", "dr20_dtheta0", "dr21_dtheta0", "dr22_dtheta0",)
TIRE_PRESTRESS_OUT = ("N_x", "N_y",)


def ring_coef_consistent(s):
    """RING_COEF from the tire, theta0, speed and n (consistent; eqs 3, 5, 37)."""
    a = s[0]
    b = s[1]
    p = s[2]
    r_C = s[3]
    r_D = s[4]
    phi_D = s[5]
    D_x = s[6]
    D_z = s[7]
    Gamma = s[8]
    I = s[9]
    rho = s[10]
    K_r0 = s[11]
    kappa_r = s[12]
    xi_s = s[13]
    K_t = s[14]
    K_s = s[15]
    theta0 = s[31]
    V = s[32]
    n_nodes = s[33]
    t0 = 1/D_x
    t1 = a**2
    t2 = V**2
    t3 = b*rho*t2
    t4 = t1*t3
    t5 = b*p
    t6 = r_D*(1 + (r_C**2 - r_D**2)*(1/tan(phi_D))/(b*r_D))
    t7 = t1*t5*t6
    t8 = -t7
    t9 = a**4
    t10 = 1/D_z
    t11 = Gamma - I*t2 + (1/12)*b**3*p*t6
    t12 = t10*t9
    return (a, b, theta0, n_nodes, -(theta0 - pi)/n_nodes, V, t0*(2*D_x + t4 + t8), t0*(D_x + 2*t4 + t8), -t0*t1*(K_t*t1 - t3), t0*t9, -t10*(t11 - t4 + t7), K_s*t12, a*t10*(D_z + t11), -t12*t5, K_r0, kappa_r, xi_s, D_x, D_z, Gamma, I, K_s, t11,)


def ring_ip_row_consistent(s, c):
    """Eqs (1), (9), (10): in-plane row at a node (divided by a), d/dv_(k-3..k+3), d/dtheta0."""
    v_m3 = s[0]
    v_m2 = s[1]
    v_m1 = s[2]
    v_0 = s[3]
    v_p1 = s[4]
    v_p2 = s[5]
    v_p3 = s[6]
    a = c[0]
    n_nodes = c[3]
    h = c[4]
    alpha1 = c[6]
    alpha2_0 = c[7]
    alpha3 = c[8]
    c_r = c[9]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    t0 = 1/a
    t1 = h**2
    t2 = alpha1*t1
    t3 = h**4
    t4 = alpha2_0*t3
    t5 = alpha3*h**6
    t6 = 6*t2
    t7 = 4*t2
    t8 = 2*t4
    t9 = K_r0*c_r
    t10 = t3*t9
    t11 = t10*v_m1
    t12 = t10*v_p1
    t13 = 2*t10
    t14 = v_0 - v_m1
    t15 = 1/xi_s
    t16 = t15/h
    t17 = tanh(t14*t16)
    t18 = kappa_r*t10
    t19 = t17*t18
    t20 = v_0 - v_p1
    t21 = tanh(t16*t20)
    t22 = kappa_r*t21
    t23 = t18*t21
    t24 = kappa_r*t17
    t25 = t0*(t2 - 6)
    t26 = t17**2 - 1
    t27 = kappa_r*t15*t9
    t28 = h**3*t27
    t29 = t26*t28
    t30 = -t19 + t29*v_0 - t29*v_m1
    t31 = t10 + t4 - t7 + 15
    t32 = t21**2 - 1
    t33 = t28*t32
    t34 = t23 - t33*v_0 + t33*v_p1
    t35 = 8*alpha1
    t36 = 2*alpha1
    t37 = alpha2_0*t1
    t38 = 8*v_0
    t39 = 4*t37
    t40 = t1*t9
    t41 = 4*t40
    t42 = t41*v_m1
    t43 = t41*v_p1
    t44 = t41*v_0
    t45 = h*t27
    t46 = t45*v_0
    t47 = t14*t26
    t48 = t20*t32
    return (t0*(-t11*t24 + t11 + t12*t22 + t12 - t13*v_0 + t19*v_0 + t2*v_m2 + t2*v_p2 - t23*v_0 + t4*v_m1 + t4*v_p1 + t5*v_0 + t6*v_0 - t7*v_m1 - t7*v_p1 - t8*v_0 - 20*v_0 + 15*v_m1 - 6*v_m2 + v_m3 + 15*v_p1 - 6*v_p2 + v_p3), t0, t25, t0*(t30 + t31), -t0*(t13 + t30 + t34 - t5 - t6 + t8 + 20), t0*(t31 + t34), t25, t0, -h*t0*(12*alpha1*v_0 + 6*alpha3*t3*v_0 + t22*t43 - t22*t44 - t24*t42 + t24*t44 - t35*v_m1 - t35*v_p1 + t36*v_m2 + t36*v_p2 - t37*t38 - t38*t40 + t39*v_m1 + t39*v_p1 + t42 + t43 - t45*t47*v_m1 + t45*t48*v_p1 + t46*t47 - t46*t48)/n_nodes,)


def ring_ip_end_consistent(s, c):
    """Eqs (12)-(14) at the contact end (divided by a): rows, d/d(v_(-2..2), rot_end, m_end) (row-major 3 x 7), d/dtheta0."""
    v_m2 = s[0]
    v_m1 = s[1]
    v_0 = s[2]
    v_p1 = s[3]
    v_p2 = s[4]
    rot_end = s[5]
    m_end = s[6]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    D_x = c[17]
    t0 = 1/a
    t1 = 2*v_0
    t2 = h**2
    t3 = a*theta0
    t4 = a*rot_end
    t5 = 1/D_x
    t6 = 2*h**3*t5
    t7 = a**2*m_end
    t8 = sin(theta0)
    t9 = 2*h
    t10 = a*t8
    t11 = cos(theta0)
    t12 = h*t1
    t13 = t0*(t2 - 2)
    t14 = t0*t8
    t15 = t0*t9
    t16 = 1/n_nodes
    t17 = 2*t16
    t18 = a*t9
    return (t0*(-t1 + t2*t3 - t2*t4 + t2*v_0 + v_m1 + v_p1), -t0*(t2*v_m1 - t2*v_p1 + t6*t7 - 2*v_m1 + v_m2 + 2*v_p1 - v_p2), t0*(t10*t9 + t11*t12 - t3*t9 + t8*v_m1 - t8*v_p1), 0, t0, t13, t0, 0, -t2, 0, -t0, -t13, 0, t13, t0, 0, -a*t6, 0, t14, t11*t15, -t14, 0, 0, 0, h*(h - t0*t17*(t3 - t4 + v_0)), t15*t16*(3*h*t5*t7 + v_m1 - v_p1), -t0*(-t11*t18 - t11*v_m1 + t11*v_p1 + t12*t8 + t17*(t10 + t11*v_0 - t3) + t18),)


def ring_oop_row_consistent(s, c):
    """Eqs (15), (16) at a node (divided by a): rows, d/d(u_(k-2..k+2), phi_(k-1..k+1), v_(k-1), v_(k+1)) (row-major 2 x 10), d/dtheta0."""
    u_m2 = s[0]
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    u_p2 = s[4]
    phi_m1 = s[5]
    phi_0 = s[6]
    phi_p1 = s[7]
    v_m1 = s[8]
    v_p1 = s[9]
    a = c[0]
    b = c[1]
    n_nodes = c[3]
    h = c[4]
    delta1 = c[10]
    delta2 = c[11]
    delta3 = c[12]
    delta4 = c[13]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    D_z = c[18]
    Gamma_e = c[22]
    t0 = 1/a
    t1 = h**2
    t2 = delta1*t1
    t3 = h**4
    t4 = delta2*t3
    t5 = delta3*phi_m1
    t6 = delta3*phi_p1
    t7 = 2*u_0
    t8 = 2*delta3
    t9 = phi_0*t8
    t10 = 1/(D_z + Gamma_e)
    t11 = Gamma_e*t10
    t12 = a*t11
    t13 = 2*phi_0
    t14 = v_m1 - v_p1
    t15 = 1/xi_s
    t16 = t15/h
    t17 = (1/2)*t16
    t18 = -tanh(t14*t17)
    t19 = t14*t16
    t20 = kappa_r*(t18**2 - 1)
    t21 = K_r0*a**2*b**2
    t22 = 8*D_z - t21*(2*kappa_r*t18 + t19*t20 - 2)
    t23 = (1/8)*t1*t22
    t24 = phi_0*t10
    t25 = t0*(t2 - 4)
    t26 = t0*t1
    t27 = delta3*t26
    t28 = delta4*t1
    t29 = 2*t0
    t30 = -t11
    t31 = t14*t17
    t32 = tanh(t31)
    t33 = -t31*t32 + 1
    t34 = (1/4)*t24
    t35 = t15*t21
    t36 = h*t20*t34*t35
    t37 = 1/n_nodes
    return (t0*(delta4*phi_0*t3 + t1*t5 + t1*t6 - t1*t9 - t2*t7 + t2*u_m1 + t2*u_p1 + t4*u_0 + 6*u_0 - 4*u_m1 + u_m2 - 4*u_p1 + u_p2), t0*(a*t23*t24 - phi_m1*t12 - phi_p1*t12 + t12*t13 - t7 + u_m1 + u_p1), t0, t25, t0*(-2*t2 + t4 + 6), t25, t0, t27, -t26*(-t28 + t8), t27, 0, 0, 0, t0, -t29, t0, 0, t30, t10*(2*Gamma_e + t23), t30, -t33*t36, t33*t36, -h*t29*t37*(-delta1*t7 + delta1*u_m1 + delta1*u_p1 + delta2*t1*t7 + t13*t28 + t5 + t6 - t9), -t34*t37*(h*t22 + (1/2)*kappa_r*t14*t35*(t32**2 - 1)*(-t19*t32 + 2)),)


def ring_end_consistent(s, c):
    """Eqs (23), (24), (28) and F at the contact end: (zeta [m], F [N], T [N m], M [N m]), d/d(v_(-2..2), u_-1, u_1, phi_(-1..1)) (row-major 4 x 10), d/dtheta0."""
    v_m2 = s[0]
    v_m1 = s[1]
    v_0 = s[2]
    v_p1 = s[3]
    v_p2 = s[4]
    u_m1 = s[5]
    u_p1 = s[6]
    phi_m1 = s[7]
    phi_0 = s[8]
    phi_p1 = s[9]
    a = c[0]
    b = c[1]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    D_x = c[17]
    D_z = c[18]
    Gamma_e = c[22]
    t0 = sin(theta0)
    t1 = v_m1 - v_p1
    t2 = cos(theta0)
    t3 = 1/h
    t4 = (1/2)*t3
    t5 = t2*t4
    t6 = h**(-2)
    t7 = t6*(6*v_0 - 4*v_m1 + v_m2 - 4*v_p1 + v_p2)
    t8 = -2*v_0 + v_m1 + v_p1
    t9 = D_x/a**3
    t10 = t6*t9
    t11 = 1/a
    t12 = -phi_m1 + phi_p1 + t11*(u_m1 - u_p1)
    t13 = Gamma_e*t4
    t14 = t11*t13
    t15 = Gamma_e*(-2*phi_0 + phi_m1 + phi_p1)
    t16 = 1/(D_z + Gamma_e)
    t17 = t16*t6
    t18 = 8*D_z
    t19 = -t1
    t20 = 1/xi_s
    t21 = t20*t4
    t22 = tanh(t19*t21)
    t23 = t22**2 - 1
    t24 = t20*t3
    t25 = kappa_r*t24
    t26 = 2*kappa_r*t22 - 2
    t27 = a**2
    t28 = K_r0*b**2
    t29 = t27*t28
    t30 = (1/8)*phi_0
    t31 = D_z*t11
    t32 = t9/h**4
    t33 = t10*(1 - 4*t6)
    t34 = t13/t27
    t35 = t1*t21
    t36 = tanh(t35)
    t37 = -t35*t36 + 1
    t38 = (1/4)*D_z*a*phi_0*t16*t23*t25*t28
    t39 = Gamma_e*t17
    t40 = -t31*t39
    t41 = t1*t24
    t42 = 1/n_nodes
    t43 = (1/2)*t42*t6
    return (t0*v_0 - t1*t5, t10*(t7 + t8), t12*t14, -t31*(t15*t17 + t30*(-t16*(t18 + t29*(t19*t23*t25 - t26)) + 8)), 0, -t5, t0, t5, 0, 0, 0, 0, 0, 0, t32, t33, -2*t10*(1 - 3*t6), t33, t32, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, t34, -t34, -t14, 0, t14, 0, -t37*t38, 0, t37*t38, 0, 0, 0, t40, t31*((1/8)*t16*(t18 - t29*(kappa_r*t23*t41 + t26)) + 2*t39 - 1), t40, t0*t1*t4 - t1*t2*t43 + t2*v_0, 2*t42*t9*(2*t7 + t8)/h**3, Gamma_e*t11*t12*t43, -t17*t31*t42*(kappa_r*t1*t20*t29*t30*(t36**2 - 1)*(-t36*t41 + 2) + 2*t15*t3),)


def ring_coef_paper(s):
    """RING_COEF from the tire, theta0, speed and n (paper; eqs 3, 5, 37)."""
    a = s[0]
    b = s[1]
    p = s[2]
    r_C = s[3]
    r_D = s[4]
    phi_D = s[5]
    D_x = s[6]
    D_z = s[7]
    Gamma = s[8]
    I = s[9]
    rho = s[10]
    K_r0 = s[11]
    kappa_r = s[12]
    xi_s = s[13]
    K_t = s[14]
    K_s = s[15]
    theta0 = s[31]
    V = s[32]
    n_nodes = s[33]
    t0 = V**2
    t1 = a**2
    t2 = 1/D_x
    t3 = t1*t2
    t4 = b*rho*t0*t3
    t5 = b*p
    t6 = r_D*(1 + (r_C**2 - r_D**2)*(1/tan(phi_D))/(b*r_D))
    t7 = t5*t6
    t8 = t3*t7
    t9 = a**4
    t10 = 1/D_z
    t11 = t10*t9
    return (a, b, theta0, n_nodes, -(theta0 - pi)/n_nodes, V, t4 - t8 + 2, -6*t4 - t8 + 1, t3*(-K_t*t1 + b*rho*t0), t2*t9, t10*(-Gamma + b*rho*t0*t1 - t1*t7), K_s*t11, a*(Gamma*t10 + 1), -t11*t5, K_r0, kappa_r, xi_s, D_x, D_z, Gamma, I, K_s, Gamma - I*t0 + (1/12)*b**3*p*t6,)


def ring_ip_row_paper(s, c):
    """Eqs (1), (9), (10): in-plane row at a node (divided by a), d/dv_(k-3..k+3), d/dtheta0."""
    v_m3 = s[0]
    v_m2 = s[1]
    v_m1 = s[2]
    v_0 = s[3]
    v_p1 = s[4]
    v_p2 = s[5]
    v_p3 = s[6]
    a = c[0]
    n_nodes = c[3]
    h = c[4]
    alpha1 = c[6]
    alpha2_0 = c[7]
    alpha3 = c[8]
    c_r = c[9]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    t0 = 1/a
    t1 = h**2
    t2 = alpha1*t1
    t3 = alpha3*h**6
    t4 = 6*t2
    t5 = 4*t2
    t6 = h**4
    t7 = v_m1 - v_p1
    t8 = 1/xi_s
    t9 = (1/2)*t8
    t10 = t9/h
    t11 = K_r0*c_r
    t12 = -alpha2_0 + t11*(-kappa_r*tanh(t10*t7) - 1)
    t13 = t12*t6
    t14 = 2*t13
    t15 = t0*(t2 - 6)
    t16 = kappa_r*t11*(tanh(t10*t7)**2 - 1)
    t17 = h**3*t16
    t18 = t17*t9
    t19 = t18*v_m1
    t20 = t18*v_p1
    t21 = t8*v_0
    t22 = t17*t21
    t23 = t13 + t5 - 15
    t24 = 8*alpha1
    t25 = 2*alpha1
    t26 = t1*t12
    t27 = 4*t26
    t28 = h*t16*t7
    t29 = t28*t9
    return (t0*(-t13*v_m1 - t13*v_p1 + t14*v_0 + t2*v_m2 + t2*v_p2 + t3*v_0 + t4*v_0 - t5*v_m1 - t5*v_p1 - 20*v_0 + 15*v_m1 - 6*v_m2 + v_m3 + 15*v_p1 - 6*v_p2 + v_p3), t0, t15, t0*(-t19 - t20 + t22 - t23), t0*(t14 + t3 + t4 - 20), t0*(t19 + t20 - t22 - t23), t15, t0, -h*t0*(12*alpha1*v_0 + 6*alpha3*t6*v_0 - t21*t28 - t24*v_m1 - t24*v_p1 + t25*v_m2 + t25*v_p2 + 8*t26*v_0 - t27*v_m1 - t27*v_p1 + t29*v_m1 + t29*v_p1)/n_nodes,)


def ring_ip_end_paper(s, c):
    """Eqs (12)-(14) at the contact end (divided by a): rows, d/d(v_(-2..2), rot_end, m_end) (row-major 3 x 7), d/dtheta0."""
    v_m2 = s[0]
    v_m1 = s[1]
    v_0 = s[2]
    v_p1 = s[3]
    v_p2 = s[4]
    rot_end = s[5]
    m_end = s[6]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    D_x = c[17]
    t0 = 1/a
    t1 = 2*v_0
    t2 = h**2
    t3 = a*theta0
    t4 = a*rot_end
    t5 = 1/D_x
    t6 = 2*h**3*t5
    t7 = a**2*m_end
    t8 = sin(theta0)
    t9 = cos(theta0)
    t10 = h*t9
    t11 = a*theta0**3
    t12 = t0*(t2 - 2)
    t13 = t0*t8
    t14 = 2*t0
    t15 = 1/n_nodes
    t16 = t14*t15
    return (t0*(-t1 + t2*t3 - t2*t4 + t2*v_0 + v_m1 + v_p1), -t0*(t2*v_m1 - t2*v_p1 + t6*t7 - 2*v_m1 + v_m2 + 2*v_p1 - v_p2), -t0*((1/3)*h*t11 - t1*t10 - t8*v_m1 + t8*v_p1), 0, t0, t12, t0, 0, -t2, 0, -t0, -t12, 0, t12, t0, 0, -a*t6, 0, t13, t10*t14, -t13, 0, 0, 0, h*(h - t16*(t3 - t4 + v_0)), h*t16*(3*h*t5*t7 + v_m1 - v_p1), t0*(-a*h*theta0**2 - h*t1*t8 + (1/3)*t15*(t11 - 6*t9*v_0) + t9*v_m1 - t9*v_p1),)


def ring_oop_row_paper(s, c):
    """Eqs (15), (16) at a node (divided by a): rows, d/d(u_(k-2..k+2), phi_(k-1..k+1), v_(k-1), v_(k+1)) (row-major 2 x 10), d/dtheta0."""
    u_m2 = s[0]
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    u_p2 = s[4]
    phi_m1 = s[5]
    phi_0 = s[6]
    phi_p1 = s[7]
    v_m1 = s[8]
    v_p1 = s[9]
    a = c[0]
    b = c[1]
    n_nodes = c[3]
    h = c[4]
    V = c[5]
    delta1 = c[10]
    delta2 = c[11]
    delta3 = c[12]
    delta4 = c[13]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    D_z = c[18]
    Gamma = c[19]
    I = c[20]
    t0 = 1/a
    t1 = h**2
    t2 = delta1*t1
    t3 = h**4
    t4 = delta2*t3
    t5 = delta3*phi_m1
    t6 = delta3*phi_p1
    t7 = 2*u_0
    t8 = 2*delta3
    t9 = phi_0*t8
    t10 = 1/(D_z + Gamma)
    t11 = I*V**2
    t12 = t10*(Gamma - t11)
    t13 = a*t12
    t14 = 2*phi_0
    t15 = 1/xi_s
    t16 = t15*(v_m1 - v_p1)
    t17 = tanh((1/2)*t16/h)
    t18 = K_r0*a**2*b**2
    t19 = 4*D_z + t18*(kappa_r*t17 + 1)
    t20 = (1/4)*t1*t19
    t21 = phi_0*t10
    t22 = t0*(t2 - 4)
    t23 = t0*t1
    t24 = delta3*t23
    t25 = delta4*t1
    t26 = 2*t0
    t27 = (1/8)*t21
    t28 = kappa_r*t18*(t17**2 - 1)
    t29 = h*t15*t27*t28
    t30 = 1/n_nodes
    return (t0*(delta4*phi_0*t3 + t1*t5 + t1*t6 - t1*t9 - t2*t7 + t2*u_m1 + t2*u_p1 + t4*u_0 + 6*u_0 - 4*u_m1 + u_m2 - 4*u_p1 + u_p2), t0*(a*t20*t21 + phi_m1*t13 + phi_p1*t13 - t13*t14 - t7 + u_m1 + u_p1), t0, t22, t0*(-2*t2 + t4 + 6), t22, t0, t24, -t23*(-t25 + t8), t24, 0, 0, 0, t0, -t26, t0, 0, t12, t10*(-2*Gamma + 2*t11 + t20), t12, -t29, t29, -h*t26*t30*(-delta1*t7 + delta1*u_m1 + delta1*u_p1 + delta2*t1*t7 + t14*t25 + t5 + t6 - t9), -t27*t30*(4*h*t19 + t16*t28),)


def ring_end_paper(s, c):
    """Eqs (23), (24), (28) and F at the contact end: (zeta [m], F [N], T [N m], M [N m]), d/d(v_(-2..2), u_-1, u_1, phi_(-1..1)) (row-major 4 x 10), d/dtheta0."""
    v_m2 = s[0]
    v_m1 = s[1]
    v_0 = s[2]
    v_p1 = s[3]
    v_p2 = s[4]
    u_m1 = s[5]
    u_p1 = s[6]
    phi_m1 = s[7]
    phi_0 = s[8]
    phi_p1 = s[9]
    a = c[0]
    b = c[1]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    V = c[5]
    K_r0 = c[14]
    kappa_r = c[15]
    xi_s = c[16]
    D_x = c[17]
    D_z = c[18]
    Gamma = c[19]
    I = c[20]
    t0 = sin(theta0)
    t1 = v_m1 - v_p1
    t2 = cos(theta0)
    t3 = 1/h
    t4 = (1/2)*t3
    t5 = t2*t4
    t6 = h**(-2)
    t7 = t6*(6*v_0 - 4*v_m1 + v_m2 - 4*v_p1 + v_p2)
    t8 = -2*v_0 + v_m1 + v_p1
    t9 = D_x/a**3
    t10 = t6*t9
    t11 = 1/a
    t12 = -phi_m1 + phi_p1 + t11*(u_m1 - u_p1)
    t13 = Gamma*t4
    t14 = t11*t13
    t15 = 1/(D_z + Gamma)
    t16 = -2*phi_0 + phi_m1 + phi_p1
    t17 = Gamma - I*V**2
    t18 = 1/xi_s
    t19 = t18*t4
    t20 = a**2
    t21 = K_r0*b**2
    t22 = t20*t21
    t23 = t15*(4*D_z - t22*(-kappa_r*tanh(t1*t19) - 1))
    t24 = D_z*t11
    t25 = t9/h**4
    t26 = t10*(1 - 4*t6)
    t27 = t13/t20
    t28 = (1/8)*kappa_r*phi_0*t18*(tanh(t1*t19)**2 - 1)
    t29 = D_z*a*t15*t21*t28*t3
    t30 = t15*t6
    t31 = t17*t30
    t32 = t24*t31
    t33 = 1/n_nodes
    t34 = (1/2)*t33*t6
    return (t0*v_0 - t1*t5, t10*(t7 + t8), t12*t14, t24*(-1/4*phi_0*(4 - t23) + t15*t16*t17*t6), 0, -t5, t0, t5, 0, 0, 0, 0, 0, 0, t25, t26, -2*t10*(1 - 3*t6), t26, t25, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, t27, -t27, -t14, 0, t14, 0, -t29, 0, t29, 0, 0, 0, t32, -t24*(-1/4*t23 + 2*t31 + 1), t32, t0*t1*t4 - t1*t2*t34 + t2*v_0, 2*t33*t9*(2*t7 + t8)/h**3, Gamma*t11*t12*t34, -t24*t30*t33*(t1*t22*t28 - 2*t16*t17*t3),)


def ring_oop_end_continuity(s, c):
    """Eqs (20), (21) and the third end condition 'continuity' at the contact end (divided by a), forcing f_alpha, f_tan: rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0."""
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    phi_0 = s[6]
    v_m1 = s[8]
    v_0 = s[9]
    v_p1 = s[10]
    f_alpha = s[12]
    f_tan = s[13]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    t0 = 1/a
    t1 = sin(theta0)
    t2 = cos(theta0)
    t3 = 1/h
    t4 = v_m1 - v_p1
    t5 = t3*t4
    t6 = (1/2)*f_tan
    t7 = a*phi_0
    t8 = 2*theta0
    t9 = h*t8
    t10 = 4*t3*theta0
    t11 = t3*u_m1
    t12 = t3*u_p1
    t13 = t0*t2*t3*t6
    t14 = f_tan*t0
    t15 = t3*t8
    t16 = h**(-2)
    t17 = 1/n_nodes
    return (f_alpha + phi_0, -t0*(t6*(-2*a*(t2 - 1) + 2*t1*v_0 - t2*t5) - u_0), -t0*(-t10*u_0 + t11*t8 + t12*t8 + t7*t9 + u_m1 - u_p1), 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, t0, 0, 0, 0, 0, 0, t13, -t1*t14, -t13, 0, 0, -t0*(t15 + 1), t0*t10, t0*(1 - t15), 0, 0, -t9, 0, 0, 0, 0, 0, 0, t14*(-a*t1 - 1/2*t1*t5 + (1/2)*t16*t17*t2*t4 - t2*v_0), 2*t0*(-h*t7 - t11 - t12 + t17*theta0*(2*t16*u_0 - t16*u_m1 - t16*u_p1 + t7) + 2*t3*u_0),)


def ring_oop_end_slope(s, c):
    """Eqs (20), (21) and the third end condition 'slope' at the contact end (divided by a), forcing f_alpha, f_tan: rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0."""
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    phi_0 = s[6]
    v_m1 = s[8]
    v_0 = s[9]
    v_p1 = s[10]
    f_alpha = s[12]
    f_tan = s[13]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    t0 = 1/a
    t1 = sin(theta0)
    t2 = cos(theta0)
    t3 = 1/h
    t4 = v_m1 - v_p1
    t5 = t3*t4
    t6 = (1/2)*f_tan
    t7 = a*t1
    t8 = 2*f_tan
    t9 = t0*t2*t3*t6
    t10 = f_tan*t0
    t11 = 1/n_nodes
    return (f_alpha + phi_0, -t0*(t6*(-2*a*(t2 - 1) + 2*t1*v_0 - t2*t5) - u_0), -t0*(h*t7*t8 + u_m1 - u_p1), 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, t0, 0, 0, 0, 0, 0, t9, -t1*t10, -t9, 0, 0, -t0, 0, t0, 0, 0, 0, 0, 0, 0, 0, 0, 0, t10*(-1/2*t1*t5 - t2*v_0 - t7 + (1/2)*t11*t2*t4/h**2), t8*(-h*t2 + t1*t11),)


def ring_oop_end_normal(s, c):
    """Eqs (20), (21) and the third end condition 'normal' at the contact end (divided by a), forcing f_alpha, f_tan: rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0."""
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    phi_0 = s[6]
    v_m1 = s[8]
    v_0 = s[9]
    v_p1 = s[10]
    f_alpha = s[12]
    f_tan = s[13]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    t0 = 1/a
    t1 = sin(theta0)
    t2 = cos(theta0)
    t3 = 1/h
    t4 = v_m1 - v_p1
    t5 = t3*t4
    t6 = (1/2)*f_tan
    t7 = a*t1
    t8 = 2*f_tan
    t9 = t0*t2*t3*t6
    t10 = f_tan*t0
    t11 = 1/n_nodes
    return (f_alpha + phi_0, -t0*(t6*(-2*a*(t2 - 1) + 2*t1*v_0 - t2*t5) - u_0), t0*(h*t7*t8 - u_m1 + u_p1), 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, t0, 0, 0, 0, 0, 0, t9, -t1*t10, -t9, 0, 0, -t0, 0, t0, 0, 0, 0, 0, 0, 0, 0, 0, 0, t10*(-1/2*t1*t5 - t2*v_0 - t7 + (1/2)*t11*t2*t4/h**2), t8*(h*t2 - t1*t11),)


def ring_oop_end_straight(s, c):
    """Eqs (20), (21) and the third end condition 'straight' at the contact end (divided by a), forcing f_alpha, f_tan: rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0."""
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    phi_0 = s[6]
    v_m1 = s[8]
    v_0 = s[9]
    v_p1 = s[10]
    f_alpha = s[12]
    f_tan = s[13]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    t0 = 1/a
    t1 = sin(theta0)
    t2 = cos(theta0)
    t3 = 1/h
    t4 = v_m1 - v_p1
    t5 = t3*t4
    t6 = (1/2)*f_tan
    t7 = t0*t2*t3*t6
    t8 = f_tan*t0
    return (f_alpha + phi_0, -t0*(t6*(-2*a*(t2 - 1) + 2*t1*v_0 - t2*t5) - u_0), -t0*(u_m1 - u_p1), 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, t0, 0, 0, 0, 0, 0, t7, -t1*t8, -t7, 0, 0, -t0, 0, t0, 0, 0, 0, 0, 0, 0, 0, 0, 0, t8*(-a*t1 - 1/2*t1*t5 - t2*v_0 + (1/2)*t2*t4/(h**2*n_nodes)), 0,)


def ring_oop_end_shear(s, c):
    """Eqs (20), (21) and the third end condition 'shear' at the contact end (divided by a), forcing f_alpha, f_tan: rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0."""
    u_m2 = s[0]
    u_m1 = s[1]
    u_0 = s[2]
    u_p1 = s[3]
    u_p2 = s[4]
    phi_m1 = s[5]
    phi_0 = s[6]
    phi_p1 = s[7]
    v_m1 = s[8]
    v_0 = s[9]
    v_p1 = s[10]
    int_u = s[11]
    f_alpha = s[12]
    f_tan = s[13]
    a = c[0]
    theta0 = c[2]
    n_nodes = c[3]
    h = c[4]
    D_z = c[18]
    Gamma = c[19]
    K_s = c[21]
    t0 = 1/a
    t1 = sin(theta0)
    t2 = cos(theta0)
    t3 = 1/h
    t4 = v_m1 - v_p1
    t5 = t3*t4
    t6 = (1/2)*f_tan
    t7 = h**2
    t8 = a*phi_m1
    t9 = t7*t8
    t10 = a*phi_p1
    t11 = t10*t7
    t12 = 1/D_z
    t13 = Gamma*t12
    t14 = t13*t7
    t15 = K_s*t12
    t16 = 2*h**3*t15
    t17 = a**4*int_u
    t18 = t0*t2*t3*t6
    t19 = f_tan*t0
    t20 = t0*(t14 + 2)
    t21 = t7*(t13 + 1)
    t22 = 1/n_nodes
    return (f_alpha + phi_0, -t0*(t6*(-2*a*(t2 - 1) + 2*t1*v_0 - t2*t5) - u_0), -t0*(-t11*t13 - t11 + t13*t9 - t14*u_m1 + t14*u_p1 + t16*t17 + t9 - 2*u_m1 + u_m2 + 2*u_p1 - u_p2), 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, t0, 0, 0, 0, 0, 0, t18, -t1*t19, -t18, 0, -t0, t20, 0, -t20, t0, -t21, 0, t21, 0, 0, 0, -a**3*t16, 0, t19*(-a*t1 - 1/2*t1*t5 + (1/2)*t2*t22*t4/t7 - t2*v_0), 2*h*t0*t22*(3*h*t15*t17 - t10*t13 - t10 + t13*t8 - t13*u_m1 + t13*u_p1 + t8),)


def tire_prestress(s):
    """Eqs (36), (37): the inflation membrane forces N_x, N_y [N/m] from the tire vector."""
    b = s[1]
    p = s[2]
    r_C = s[3]
    r_D = s[4]
    phi_D = s[5]
    t0 = (r_C**2 - r_D**2)/r_D
    return (-1/2*p*t0, p*r_D*(1 + t0*(1/tan(phi_D))/b),)
