/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py from derive/ring_kernels.py
 * with template derive/templates/ring_kernels.h.j2, sympy 1.14.0. */
#ifndef TIRECASADI_RING_KERNELS_H
#define TIRECASADI_RING_KERNELS_H

#define TC_PI 3.14159265358979323846264338327950288L
#define TC_RING_N_COEF 23
#define TC_RC_a 0
#define TC_RC_b 1
#define TC_RC_theta0 2
#define TC_RC_n_nodes 3
#define TC_RC_h 4
#define TC_RC_V 5
#define TC_RC_alpha1 6
#define TC_RC_alpha2_0 7
#define TC_RC_alpha3 8
#define TC_RC_c_r 9
#define TC_RC_delta1 10
#define TC_RC_delta2 11
#define TC_RC_delta3 12
#define TC_RC_delta4 13
#define TC_RC_K_r0 14
#define TC_RC_kappa_r 15
#define TC_RC_xi_s 16
#define TC_RC_D_x 17
#define TC_RC_D_z 18
#define TC_RC_Gamma 19
#define TC_RC_I 20
#define TC_RC_K_s 21
#define TC_RC_Gamma_e 22

#define TC_K_RING_COEF_CONSISTENT_NS 34
#define TC_K_RING_COEF_CONSISTENT_NOUT 23
#define TC_K_RING_COEF_CONSISTENT_NROWS 23
void tc_k_ring_coef_consistent(const double *s, const double *c, double *out);
void tc_kv_ring_coef_consistent(const long double *s, const long double *c, long double *out);

#define TC_K_RING_IP_ROW_CONSISTENT_NS 7
#define TC_K_RING_IP_ROW_CONSISTENT_NOUT 9
#define TC_K_RING_IP_ROW_CONSISTENT_NROWS 1
/* out: values [0, 1), Jacobian row-major 1 x 7 from _J, d/dtheta0 from _DT */
#define TC_K_RING_IP_ROW_CONSISTENT_J 1
#define TC_K_RING_IP_ROW_CONSISTENT_NJ 7
#define TC_K_RING_IP_ROW_CONSISTENT_DT 8
void tc_k_ring_ip_row_consistent(const double *s, const double *c, double *out);
void tc_kv_ring_ip_row_consistent(const long double *s, const long double *c, long double *out);

#define TC_K_RING_IP_END_CONSISTENT_NS 7
#define TC_K_RING_IP_END_CONSISTENT_NOUT 27
#define TC_K_RING_IP_END_CONSISTENT_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 7 from _J, d/dtheta0 from _DT */
#define TC_K_RING_IP_END_CONSISTENT_J 3
#define TC_K_RING_IP_END_CONSISTENT_NJ 7
#define TC_K_RING_IP_END_CONSISTENT_DT 24
void tc_k_ring_ip_end_consistent(const double *s, const double *c, double *out);
void tc_kv_ring_ip_end_consistent(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_ROW_CONSISTENT_NS 10
#define TC_K_RING_OOP_ROW_CONSISTENT_NOUT 24
#define TC_K_RING_OOP_ROW_CONSISTENT_NROWS 2
/* out: values [0, 2), Jacobian row-major 2 x 10 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_ROW_CONSISTENT_J 2
#define TC_K_RING_OOP_ROW_CONSISTENT_NJ 10
#define TC_K_RING_OOP_ROW_CONSISTENT_DT 22
void tc_k_ring_oop_row_consistent(const double *s, const double *c, double *out);
void tc_kv_ring_oop_row_consistent(const long double *s, const long double *c, long double *out);

#define TC_K_RING_END_CONSISTENT_NS 10
#define TC_K_RING_END_CONSISTENT_NOUT 48
#define TC_K_RING_END_CONSISTENT_NROWS 4
/* out: values [0, 4), Jacobian row-major 4 x 10 from _J, d/dtheta0 from _DT */
#define TC_K_RING_END_CONSISTENT_J 4
#define TC_K_RING_END_CONSISTENT_NJ 10
#define TC_K_RING_END_CONSISTENT_DT 44
void tc_k_ring_end_consistent(const double *s, const double *c, double *out);
void tc_kv_ring_end_consistent(const long double *s, const long double *c, long double *out);

#define TC_K_RING_COEF_PAPER_NS 34
#define TC_K_RING_COEF_PAPER_NOUT 23
#define TC_K_RING_COEF_PAPER_NROWS 23
void tc_k_ring_coef_paper(const double *s, const double *c, double *out);
void tc_kv_ring_coef_paper(const long double *s, const long double *c, long double *out);

#define TC_K_RING_IP_ROW_PAPER_NS 7
#define TC_K_RING_IP_ROW_PAPER_NOUT 9
#define TC_K_RING_IP_ROW_PAPER_NROWS 1
/* out: values [0, 1), Jacobian row-major 1 x 7 from _J, d/dtheta0 from _DT */
#define TC_K_RING_IP_ROW_PAPER_J 1
#define TC_K_RING_IP_ROW_PAPER_NJ 7
#define TC_K_RING_IP_ROW_PAPER_DT 8
void tc_k_ring_ip_row_paper(const double *s, const double *c, double *out);
void tc_kv_ring_ip_row_paper(const long double *s, const long double *c, long double *out);

#define TC_K_RING_IP_END_PAPER_NS 7
#define TC_K_RING_IP_END_PAPER_NOUT 27
#define TC_K_RING_IP_END_PAPER_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 7 from _J, d/dtheta0 from _DT */
#define TC_K_RING_IP_END_PAPER_J 3
#define TC_K_RING_IP_END_PAPER_NJ 7
#define TC_K_RING_IP_END_PAPER_DT 24
void tc_k_ring_ip_end_paper(const double *s, const double *c, double *out);
void tc_kv_ring_ip_end_paper(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_ROW_PAPER_NS 10
#define TC_K_RING_OOP_ROW_PAPER_NOUT 24
#define TC_K_RING_OOP_ROW_PAPER_NROWS 2
/* out: values [0, 2), Jacobian row-major 2 x 10 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_ROW_PAPER_J 2
#define TC_K_RING_OOP_ROW_PAPER_NJ 10
#define TC_K_RING_OOP_ROW_PAPER_DT 22
void tc_k_ring_oop_row_paper(const double *s, const double *c, double *out);
void tc_kv_ring_oop_row_paper(const long double *s, const long double *c, long double *out);

#define TC_K_RING_END_PAPER_NS 10
#define TC_K_RING_END_PAPER_NOUT 48
#define TC_K_RING_END_PAPER_NROWS 4
/* out: values [0, 4), Jacobian row-major 4 x 10 from _J, d/dtheta0 from _DT */
#define TC_K_RING_END_PAPER_J 4
#define TC_K_RING_END_PAPER_NJ 10
#define TC_K_RING_END_PAPER_DT 44
void tc_k_ring_end_paper(const double *s, const double *c, double *out);
void tc_kv_ring_end_paper(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_END_CONTINUITY_NS 14
#define TC_K_RING_OOP_END_CONTINUITY_NOUT 42
#define TC_K_RING_OOP_END_CONTINUITY_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 12 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_END_CONTINUITY_J 3
#define TC_K_RING_OOP_END_CONTINUITY_NJ 12
#define TC_K_RING_OOP_END_CONTINUITY_DT 39
void tc_k_ring_oop_end_continuity(const double *s, const double *c, double *out);
void tc_kv_ring_oop_end_continuity(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_END_SLOPE_NS 14
#define TC_K_RING_OOP_END_SLOPE_NOUT 42
#define TC_K_RING_OOP_END_SLOPE_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 12 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_END_SLOPE_J 3
#define TC_K_RING_OOP_END_SLOPE_NJ 12
#define TC_K_RING_OOP_END_SLOPE_DT 39
void tc_k_ring_oop_end_slope(const double *s, const double *c, double *out);
void tc_kv_ring_oop_end_slope(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_END_NORMAL_NS 14
#define TC_K_RING_OOP_END_NORMAL_NOUT 42
#define TC_K_RING_OOP_END_NORMAL_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 12 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_END_NORMAL_J 3
#define TC_K_RING_OOP_END_NORMAL_NJ 12
#define TC_K_RING_OOP_END_NORMAL_DT 39
void tc_k_ring_oop_end_normal(const double *s, const double *c, double *out);
void tc_kv_ring_oop_end_normal(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_END_STRAIGHT_NS 14
#define TC_K_RING_OOP_END_STRAIGHT_NOUT 42
#define TC_K_RING_OOP_END_STRAIGHT_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 12 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_END_STRAIGHT_J 3
#define TC_K_RING_OOP_END_STRAIGHT_NJ 12
#define TC_K_RING_OOP_END_STRAIGHT_DT 39
void tc_k_ring_oop_end_straight(const double *s, const double *c, double *out);
void tc_kv_ring_oop_end_straight(const long double *s, const long double *c, long double *out);

#define TC_K_RING_OOP_END_SHEAR_NS 14
#define TC_K_RING_OOP_END_SHEAR_NOUT 42
#define TC_K_RING_OOP_END_SHEAR_NROWS 3
/* out: values [0, 3), Jacobian row-major 3 x 12 from _J, d/dtheta0 from _DT */
#define TC_K_RING_OOP_END_SHEAR_J 3
#define TC_K_RING_OOP_END_SHEAR_NJ 12
#define TC_K_RING_OOP_END_SHEAR_DT 39
void tc_k_ring_oop_end_shear(const double *s, const double *c, double *out);
void tc_kv_ring_oop_end_shear(const long double *s, const long double *c, long double *out);

#define TC_K_TIRE_PRESTRESS_NS 31
#define TC_K_TIRE_PRESTRESS_NOUT 2
#define TC_K_TIRE_PRESTRESS_NROWS 2
void tc_k_tire_prestress(const double *s, const double *c, double *out);
void tc_kv_tire_prestress(const long double *s, const long double *c, long double *out);

#endif
