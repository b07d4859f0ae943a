/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py from derive/layout.py with
 * template derive/templates/tirecasadi_layout.h.j2: the one schema of the solver's vectors. */
#ifndef TIRECASADI_LAYOUT_H
#define TIRECASADI_LAYOUT_H

/* sizes */
#define TC_N_TIRE 31
#define TC_N_OP 3
#define TC_N_READING 1
#define TC_N_PARAMS 35
#define TC_N_Z 9
#define TC_N_RING_Q 6
#define TC_N_RING_END 4
#define TC_N_REPORT 19
#define TC_N_GRID_OUT 3
#define TC_N_TABLE_THETA 24
#define TC_N_TABLE_SPEED 32
#define TC_N_TABLE_COEF 4608
#define TC_N_TABLE_DOMAIN 3
#define TC_N_TABLE 4611
#define TC_N_TABLE_SLICE 146
#define TC_N_PREPARED 4643

/* model range and numerics (derive/layout.py CONSTANTS) */
#define TC_TABLE_NODES 120
#define TC_TABLE_LEVELS 3
#define TC_THETA0_MIN 0.02
#define TC_THETA0_MIN_SHEAR 0.12
#define TC_TABLE_CHECK_TOL 1e-05
#define TC_THETA0_MAX 0.5
#define TC_CAMBER_MAX 0.10471975511965978
#define TC_CRITICAL_SPEED_MIN 20.0
#define TC_CLIP_WARN 0.05
#define TC_SIDE_RATIO_MIN 0.05
#define TC_SPEED_MAX_FRACTION 0.8
#define TC_GRID_N 201
#define TC_GRID_CHECK_TOL 1e-09
#define TC_VARIANT_BASE 3
#define TC_VARIANT_TORQUE 4
#define TC_VARIANT_END 8

/* formulations */
#define TC_CONSISTENT 0
#define TC_PAPER 1

/* the formulations' default readings (derive/layout.py READINGS); a TC_VARIANT_* flag takes
 * the other formulation's reading.  The third ring end condition: slope (consistent) or the
 * shear condition (22) (paper). */
#define TC_TORQUE_ENDS_CONSISTENT 2
#define TC_TORQUE_ENDS_PAPER 1

/* TIRE indices */
#define TC_TIRE_a 0
#define TC_TIRE_b 1
#define TC_TIRE_p 2
#define TC_TIRE_r_C 3
#define TC_TIRE_r_D 4
#define TC_TIRE_phi_D 5
#define TC_TIRE_D_x 6
#define TC_TIRE_D_z 7
#define TC_TIRE_Gamma 8
#define TC_TIRE_I 9
#define TC_TIRE_rho 10
#define TC_TIRE_K_r0 11
#define TC_TIRE_kappa_r 12
#define TC_TIRE_xi_s 13
#define TC_TIRE_K_t 14
#define TC_TIRE_K_s 15
#define TC_TIRE_D_xx 16
#define TC_TIRE_D_yy 17
#define TC_TIRE_D_xy 18
#define TC_TIRE_D_ss 19
#define TC_TIRE_h 20
#define TC_TIRE_E_m 21
#define TC_TIRE_alpha0 22
#define TC_TIRE_E_c 23
#define TC_TIRE_A_c 24
#define TC_TIRE_n_c 25
#define TC_TIRE_S_k 26
#define TC_TIRE_K_m 27
#define TC_TIRE_C_m 28
#define TC_TIRE_G 29
#define TC_TIRE_H 30

/* OP indices */
#define TC_OP_load 0
#define TC_OP_camber 1
#define TC_OP_speed 2

/* READING indices */
#define TC_READING_torque_ends 0

/* Z indices */
#define TC_Z_ahat0 0
#define TC_Z_ahat1 1
#define TC_Z_ahat2 2
#define TC_Z_ahat3 3
#define TC_Z_ahat4 4
#define TC_Z_ahat5 5
#define TC_Z_omega1hat 6
#define TC_Z_omega2 7
#define TC_Z_theta0 8

/* ROW indices */
#define TC_ROW_r67 0
#define TC_ROW_r68 1
#define TC_ROW_r69_1 2
#define TC_ROW_r69_2 3
#define TC_ROW_r70_1 4
#define TC_ROW_r70_2 5
#define TC_ROW_e56 6
#define TC_ROW_e57 7
#define TC_ROW_e60 8

/* RQ indices */
#define TC_RQ_zeta 0
#define TC_RQ_F 1
#define TC_RQ_T_alpha 2
#define TC_RQ_T_tan 3
#define TC_RQ_M_alpha 4
#define TC_RQ_M_tan 5

/* RE indices */
#define TC_RE_zeta 0
#define TC_RE_F 1
#define TC_RE_T 2
#define TC_RE_M 3

/* REPORT indices */
#define TC_REPORT_theta0 0
#define TC_REPORT_omega1 1
#define TC_REPORT_omega2 2
#define TC_REPORT_a0 3
#define TC_REPORT_a1 4
#define TC_REPORT_a2 5
#define TC_REPORT_a3 6
#define TC_REPORT_a4 7
#define TC_REPORT_a5 8
#define TC_REPORT_deflection 9
#define TC_REPORT_camber_thrust 10
#define TC_REPORT_ybar1 11
#define TC_REPORT_ybar2 12
#define TC_REPORT_beta 13
#define TC_REPORT_zeta 14
#define TC_REPORT_shear 15
#define TC_REPORT_torque 16
#define TC_REPORT_moment 17
#define TC_REPORT_buckling_ratio 18

/* GRID indices */
#define TC_GRID_peak_pressure 0
#define TC_GRID_lifted_area 1
#define TC_GRID_full_grid 2

/* TD indices */
#define TC_TD_theta_min 0
#define TC_TD_theta_max 1
#define TC_TD_speed_max 2

/* names in index order (for printing and parsing) */
#define TC_TIRE_NAMES { "a", "b", "p", "r_C", "r_D", "phi_D", "D_x", "D_z", "Gamma", "I", "rho", "K_r0", "kappa_r", "xi_s", "K_t", "K_s", "D_xx", "D_yy", "D_xy", "D_ss", "h", "E_m", "alpha0", "E_c", "A_c", "n_c", "S_k", "K_m", "C_m", "G", "H" }
#define TC_OP_NAMES { "load", "camber", "speed" }
#define TC_READING_NAMES { "torque_ends" }
#define TC_Z_NAMES { "ahat0", "ahat1", "ahat2", "ahat3", "ahat4", "ahat5", "omega1hat", "omega2", "theta0" }
#define TC_ROW_NAMES { "r67", "r68", "r69_1", "r69_2", "r70_1", "r70_2", "e56", "e57", "e60" }
#define TC_RQ_NAMES { "zeta", "F", "T_alpha", "T_tan", "M_alpha", "M_tan" }
#define TC_RE_NAMES { "zeta", "F", "T", "M" }
#define TC_REPORT_NAMES { "theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5", "deflection", "camber_thrust", "ybar1", "ybar2", "beta", "zeta", "shear", "torque", "moment", "buckling_ratio" }
#define TC_GRID_NAMES { "peak_pressure", "lifted_area", "full_grid" }
#define TC_TD_NAMES { "theta_min", "theta_max", "speed_max" }

/* a parameter vector: the tire (TC_N_TIRE), the operating point (TC_OP_* offsets), then the
 * readings (TC_READING_* offsets) */
#define TC_P_OP(i) (TC_N_TIRE + (i))
#define TC_P_READING(i) (TC_N_TIRE + TC_N_OP + (i))
/* a prepared tire: [formulation, tire parameters, table domain, table coefficients] */
#define TC_PREP_FORMULATION 0
#define TC_PREP_TIRE 1
#define TC_PREP_TABLE 32
/* table coefficients: quantity q (TC_RQ_*), theta index i, speed index j (speed-major) */
#define TC_TABLE_COEF(q, i, j) (TC_N_TABLE - TC_N_TABLE_COEF + ((q) * TC_N_TABLE_SPEED + (j)) * TC_N_TABLE_THETA + (i))

#endif
