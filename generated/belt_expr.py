# GENERATED FILE - DO NOT EDIT.
# Written by derive/generate.py from derive/belt.py with template
# derive/templates/expr_module.py.j2, sympy 1.14.0.
# Regenerate with `make regenerate`; tests/test_generated.py diffs it.
"""Contact belt, consistent formulation: the weak form's point kernels and bases.

Every function takes plain scalars (float or casadi SX/MX) and returns a tuple;
arithmetic only, plus casadi's elementwise atan/cos/sin/sqrt/tan/tanh, which also accept
floats.
"""
from casadi import atan, cos, sin, sqrt, tan, tanh  # noqa: F401

__all__ = ["belt_chain", "belt_law", "belt_coords", "belt_edge"]

def belt_chain(xi, s, b, c, tan_beta):
    """The chain matrix M (6 x 9, row-major): (w, w_x, w_y, w_xx, w_yy, w_xy) of phi = (ybar/c)^4 P(xi) R(s) from the products P^(a) R^(b), a fastest.

    Returns (M_0_0, M_0_1, M_0_2, M_0_3, M_0_4, M_0_5, M_0_6, M_0_7, M_0_8, M_1_0, M_1_1, M_1_2, M_1_3, M_1_4, M_1_5, M_1_6, M_1_7, M_1_8, M_2_0, M_2_1, M_2_2, M_2_3, M_2_4, M_2_5, M_2_6, M_2_7, M_2_8, M_3_0, M_3_1, M_3_2, M_3_3, M_3_4, M_3_5, M_3_6, M_3_7, M_3_8, M_4_0, M_4_1, M_4_2, M_4_3, M_4_4, M_4_5, M_4_6, M_4_7, M_4_8, M_5_0, M_5_1, M_5_2, M_5_3, M_5_4, M_5_5, M_5_6, M_5_7, M_5_8).
    """
    t0 = c**(-4)
    t1 = b*tan_beta*xi - 2*c
    t2 = t0*t1**4
    t3 = t0*t1**3
    t4 = t3*tan_beta
    t5 = (1/2)*t4
    t6 = 1/b
    t7 = (1/8)*t3
    t8 = s*tan_beta
    t9 = tan_beta**2
    t10 = t0*t1**2
    t11 = t10*t9
    t12 = (1/4)*t10
    return ((1/16)*t2, 0, 0, 0, 0, 0, 0, 0, 0, t5, (1/8)*t2*t6, 0, -t7*t8, 0, 0, 0, 0, 0, 0, 0, 0, -t7, 0, 0, 0, 0, 0, 3*t11, 2*t4*t6, (1/4)*t2/b**2, -3/2*s*t11, -s*t5*t6, 0, s**2*t12*t9, 0, 0, 0, 0, 0, 0, 0, 0, t12, 0, 0, 0, 0, 0, -3/4*t10*tan_beta, -1/4*t3*t6, 0, t12*t8, 0, 0,)

def belt_law(xi, s, b, c, tan_beta, D_xx, D_yy, D_xy, D_ss, N_x, N_y0, N_B, GA_H, rhoV2, K_m, C_mV):
    """The weak form's integrand at (xi, s): the energy's Hessian C (upper triangle, row-major), dq/d(w..w_xy) g, the point's x and dA/(dxi ds).

    Returns (C_0_0, C_0_1, C_0_2, C_0_3, C_0_4, C_0_5, C_1_1, C_1_2, C_1_3, C_1_4, C_1_5, C_2_2, C_2_3, C_2_4, C_2_5, C_3_3, C_3_4, C_3_5, C_4_4, C_4_5, C_5_5, g_0, g_1, g_2, g_3, g_4, g_5, x, y, jac).
    """
    t0 = b*xi
    t1 = t0*tan_beta
    t2 = -c + (1/2)*t1
    return (0, 0, 0, 0, 0, 0, N_x, -1/6*GA_H*s*(-2*c + t1)*(s**2 - 3), 0, 0, 0, (1/2)*N_B*t0 + N_y0 - rhoV2, 0, 0, 0, D_xx, D_xy, 0, D_yy, 0, 4*D_ss, -K_m, 0, C_mV, 0, 0, 0, (1/2)*t0, -s*t2, -1/2*b*t2,)

def belt_coords(x, y, b, c, tan_beta):
    """The rule's coordinates of (x, y): xi = 2x/b, s = y/ybar(x) (32), (53).

    Returns (xi, s).
    """
    return (2*x/b, y/(c - tan_beta*x),)

def belt_edge(ybar_i, zeta, a, K_r0, kappa_r, xi_s, c):
    """Eqs (49)-(52) as boundary work: E_k = (ybar_i/c)^4 ybar_i int K_r(xi) xi R_2k(s) ds, k < 6; 20-point Gauss-Legendre.

    Returns (E_0, E_1, E_2, E_3, E_4, E_5).
    """
    t0 = ybar_i**2/a
    t1 = 0.0068477927403255362*t0 + zeta
    t2 = 1/xi_s
    t3 = t1*(kappa_r*tanh(t1*t2) - 1)
    t4 = 0.035379061710052243*t0 + zeta
    t5 = t4*(kappa_r*tanh(t2*t4) - 1)
    t6 = 0.083914173956488263*t0 + zeta
    t7 = t6*(kappa_r*tanh(t2*t6) - 1)
    t8 = 0.14794135379995481*t0 + zeta
    t9 = t8*(kappa_r*tanh(t2*t8) - 1)
    t10 = 0.22149434269977836*t0 + zeta
    t11 = t10*(kappa_r*tanh(t10*t2) - 1)
    t12 = 0.29771785761712624*t0 + zeta
    t13 = t12*(kappa_r*tanh(t12*t2) - 1)
    t14 = 0.36950745315888681*t0 + zeta
    t15 = t14*(kappa_r*tanh(t14*t2) - 1)
    t16 = 0.43017187962851148*t0 + zeta
    t17 = t16*(kappa_r*tanh(t16*t2) - 1)
    t18 = 0.47405680300983815*t0 + zeta
    t19 = t18*(kappa_r*tanh(t18*t2) - 1)
    t20 = 0.49707184578160219*t0 + zeta
    t21 = t20*(kappa_r*tanh(t2*t20) - 1)
    t22 = K_r0*ybar_i**5/c**4
    return (-t22*(0.040005324549043709*t11 + 0.08381025122975938*t13 + 0.14384166450192482*t15 + 0.21035663166106658*t17 + 0.26818898595180501*t19 + 0.30193896822904188*t21 + 6.6076855822498272e-6*t3 + 0.0004065593340282962*t5 + 0.0035304862440921145*t7 + 0.014581187280322631*t9), -t22*(0.013422465352598478*t11 + 0.0089548259023281316*t13 - 0.015610036822799071*t15 - 0.061111891240823801*t17 - 0.11322145389648423*t19 - 0.14831711252396529*t21 + 6.4719413981683749e-6*t3 + 0.0003634082707261417*t5 + 0.0026417127335789108*t7 + 0.0081097055215377974*t9), -t22*(-0.014257814044455591*t11 - 0.035707351514585436*t13 - 0.043972219573445181*t15 - 0.013332716931257514*t17 + 0.051547099993668576*t19 + 0.10664148900236117*t21 + 6.1606273322017035e-6*t3 + 0.00027162788045440542*t5 + 0.0010029619297013238*t7 - 0.0014055865761231593*t9), -t22*(-0.010813880817576575*t11 + 0.0063820067044411654*t13 + 0.045437337602135999*t15 + 0.054553282279437767*t17 - 0.0061633673249676878*t19 - 0.08295479832665604*t21 + 5.6865119908220604e-6*t3 + 0.00015051174843099401*t5 - 0.00058258396831315548*t7 - 0.0060141944089232895*t9), -t22*(0.0083829301237653882*t11 + 0.023896699739854585*t13 - 0.0061736607314362825*t15 - 0.059287571261185315*t17 - 0.027973833969662571*t19 + 0.065710222864290254*t21 + 5.0689718255002852e-6*t3 + 2.4949480833206298e-5*t5 - 0.0014003927330007783*t7 - 0.0031844124852839873*t9), -t22*(0.01018536720542989*t11 - 0.013365242555926975*t13 - 0.030476728823375403*t15 + 0.034049909674385607*t17 + 0.050022135462215496*t19 - 0.051565330886927826*t21 + 4.3331089163497846e-6*t3 - 8.034793493385592e-5*t5 - 0.0012014664362590824*t7 + 0.0024273711864758006*t9),)
