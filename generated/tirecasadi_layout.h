/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py from derive/layout.py with
 * template derive/templates/tirecasadi_layout.h.j2: the one schema of the solver's vectors. */
#ifndef TIRECASADI_LAYOUT_H
#define TIRECASADI_LAYOUT_H

/* sizes */
#define TC_N_TIRE 31
#define TC_N_OP 3
#define TC_N_READING 1
#define TC_N_CHOICE 2
#define TC_N_PARAMS 35
#define TC_N_Z 9
#define TC_N_RING_Q 6
#define TC_N_RING_JUNCTION 12
#define TC_N_TABLE_Q 18
#define TC_N_RING_END 4
#define TC_N_REPORT 20
#define TC_N_POINT 24
#define TC_N_GRID_OUT 3
#define TC_N_MAP_STATE 13
#define TC_N_COLUMN_FORM 4
#define TC_N_MAP_EXTREMA 3
#define TC_N_TABLE_THETA 24
#define TC_N_TABLE_SPEED 32
#define TC_N_TABLE_COEF 13824
#define TC_N_TABLE_DOMAIN 3
#define TC_N_TABLE 13827
#define TC_N_TABLE_SLICE 434
#define TC_N_PREPARED 13859
#define TC_N_BELT_SETUP 41
#define TC_N_BELT_POINT 90
#define TC_N_BELT_Q 21
#define TC_N_DERIVED 5
#define TC_N_END 5

/* model range and numerics (derive/layout.py CONSTANTS) */
#define TC_TABLE_NODES 120
#define TC_TABLE_LEVELS 3
#define TC_THETA0_MIN 0.02
#define TC_THETA0_MIN_SHEAR 0.12
#define TC_TABLE_CHECK_TOL 1e-05
#define TC_TABLE_CHECK_TOL_JUNCTION 0.0001
#define TC_TABLE_JUNCTION_THETA 14
#define TC_TABLE_JUNCTION_SPEED 12
#define TC_THETA0_MAX 0.5
#define TC_CAMBER_MAX 0.10471975511965978
#define TC_CRITICAL_SPEED_MIN 20.0
#define TC_CLIP_WARN 0.05
#define TC_SIDE_RATIO_MIN 0.05
#define TC_SPEED_MAX_FRACTION 0.8
#define TC_MAP_COLUMNS 24
#define TC_GRID_N 201
#define TC_GRID_CHECK_TOL 1e-09
#define TC_VARIANT_BASE 3
#define TC_BELT_NX_MAX 16
#define TC_BELT_NY_MAX 8
#define TC_BELT_DEFAULT_NX 11
#define TC_BELT_DEFAULT_NY 6
#define TC_BELT_ACTIVE_MAX 40
#define TC_BELT_ODD 4
#define TC_BELT_JUNCTION 8
#define TC_BELT_FLAGS 12
#define TC_CONTINUATION_STEPS 4
#define TC_LOAD_START_FRACTION 0.5
#define TC_LOAD_START_MARGIN 1.2
#define TC_THREADS_MAX 64
#define TC_BELT_DEFAULT_FOUNDATION 9

/* formulations */
#define TC_CONSISTENT 0
#define TC_PAPER 1

/* per tire parameter (TC_TIRE_* order), 1 where the ring reads it (its kernels' coefficients;
 * derive/generate.py _ring_parameters, Python's layout.RING_PARAMETERS): the ring table's key */
#define TC_TIRE_RING_READS { 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }

/* Richardson over the ring's levels (derive/layout.py RICHARDSON): for 1 + index levels, the
 * integer weights of the levels (coarsest first, 0 beyond) and their common divisor */
#define TC_RICHARDSON_NUM { { 1, 0, 0 }, { -1, 4, 0 }, { 1, -20, 64 } }
#define TC_RICHARDSON_DEN { 1, 3, 45 }

/* the readings a user may switch (derive/layout.py READING_CHOICES; TC_CHOICE_* index them below):
 * a variant code is the formulation's code (TC_VARIANT_BASE bits) plus, per reading, a field
 * (TC_VARIANT_<reading>_SHIFT, _MASK) holding 0 for the formulation's own choice or 1 + the index of
 * the choice (TC_VARIANT_WITH_<reading>(index) builds it).  Per code below TC_N_VARIANT_CODES, as
 * initializers of tables indexed by the code (derive/layout.py variant_table, the one reading of the
 * bit layout; tc_ring.c): its formulation (TC_CONSISTENT, TC_PAPER; -1: not a variant code), each
 * reading's choice index (-1), and the values of the readings that enter the parameter vector
 * (TC_READING_*, after the operating point). */
#define TC_N_VARIANT_CODES 128
#define TC_VARIANT_torque_ends_SHIFT 2
#define TC_VARIANT_torque_ends_MASK 12
#define TC_VARIANT_WITH_torque_ends(index) ((1 + (index)) << TC_VARIANT_torque_ends_SHIFT)
#define TC_VARIANT_end_condition_SHIFT 4
#define TC_VARIANT_end_condition_MASK 112
#define TC_VARIANT_WITH_end_condition(index) ((1 + (index)) << TC_VARIANT_end_condition_SHIFT)
#define TC_VARIANT_FORMULATION_OF { 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, 0, 1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1 }
#define TC_VARIANT_CHOICE_OF { {0, 0}, {1, 4}, {-1, -1}, {-1, -1}, {0, 0}, {0, 4}, {-1, -1}, {-1, -1}, {1, 0}, {1, 4}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {0, 0}, {1, 0}, {-1, -1}, {-1, -1}, {0, 0}, {0, 0}, {-1, -1}, {-1, -1}, {1, 0}, {1, 0}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {0, 1}, {1, 1}, {-1, -1}, {-1, -1}, {0, 1}, {0, 1}, {-1, -1}, {-1, -1}, {1, 1}, {1, 1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {0, 2}, {1, 2}, {-1, -1}, {-1, -1}, {0, 2}, {0, 2}, {-1, -1}, {-1, -1}, {1, 2}, {1, 2}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {0, 3}, {1, 3}, {-1, -1}, {-1, -1}, {0, 3}, {0, 3}, {-1, -1}, {-1, -1}, {1, 3}, {1, 3}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {0, 4}, {1, 4}, {-1, -1}, {-1, -1}, {0, 4}, {0, 4}, {-1, -1}, {-1, -1}, {1, 4}, {1, 4}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1} }
#define TC_VARIANT_PARAMS_OF { {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {2.0}, {1.0}, {0.0}, {0.0}, {2.0}, {2.0}, {0.0}, {0.0}, {1.0}, {1.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0}, {0.0} }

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

/* RJ indices */
#define TC_RJ_zeta_rot 0
#define TC_RJ_F_rot 1
#define TC_RJ_T_alpha_rot 2
#define TC_RJ_T_tan_rot 3
#define TC_RJ_M_alpha_rot 4
#define TC_RJ_M_tan_rot 5
#define TC_RJ_zeta_mom 6
#define TC_RJ_F_mom 7
#define TC_RJ_T_alpha_mom 8
#define TC_RJ_T_tan_mom 9
#define TC_RJ_M_alpha_mom 10
#define TC_RJ_M_tan_mom 11

/* TQ indices */
#define TC_TQ_zeta 0
#define TC_TQ_F 1
#define TC_TQ_T_alpha 2
#define TC_TQ_T_tan 3
#define TC_TQ_M_alpha 4
#define TC_TQ_M_tan 5
#define TC_TQ_zeta_rot 6
#define TC_TQ_F_rot 7
#define TC_TQ_T_alpha_rot 8
#define TC_TQ_T_tan_rot 9
#define TC_TQ_M_alpha_rot 10
#define TC_TQ_M_tan_rot 11
#define TC_TQ_zeta_mom 12
#define TC_TQ_F_mom 13
#define TC_TQ_T_alpha_mom 14
#define TC_TQ_T_tan_mom 15
#define TC_TQ_M_alpha_mom 16
#define TC_TQ_M_tan_mom 17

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
#define TC_REPORT_cornering_stiffness 19

/* POINT indices */
#define TC_POINT_theta0 0
#define TC_POINT_omega1 1
#define TC_POINT_omega2 2
#define TC_POINT_a0 3
#define TC_POINT_a1 4
#define TC_POINT_a2 5
#define TC_POINT_a3 6
#define TC_POINT_a4 7
#define TC_POINT_a5 8
#define TC_POINT_deflection 9
#define TC_POINT_camber_thrust 10
#define TC_POINT_ybar1 11
#define TC_POINT_ybar2 12
#define TC_POINT_beta 13
#define TC_POINT_zeta 14
#define TC_POINT_shear 15
#define TC_POINT_torque 16
#define TC_POINT_moment 17
#define TC_POINT_buckling_ratio 18
#define TC_POINT_cornering_stiffness 19
#define TC_POINT_clipped_load_fraction 20
#define TC_POINT_W_q 21
#define TC_POINT_M_q 22
#define TC_POINT_Y_q 23

/* GRID indices */
#define TC_GRID_peak_pressure 0
#define TC_GRID_lifted_area 1
#define TC_GRID_full_grid 2

/* TD indices */
#define TC_TD_theta_min 0
#define TC_TD_theta_max 1
#define TC_TD_speed_max 2

/* MS indices */
#define TC_MS_a0 0
#define TC_MS_a1 1
#define TC_MS_a2 2
#define TC_MS_a3 3
#define TC_MS_a4 4
#define TC_MS_a5 5
#define TC_MS_omega1 6
#define TC_MS_omega2 7
#define TC_MS_c 8
#define TC_MS_tan_beta 9
#define TC_MS_K_m 10
#define TC_MS_C_m_V 11
#define TC_MS_b 12

/* CF indices */
#define TC_CF_A 0
#define TC_CF_B 1
#define TC_CF_C 2
#define TC_CF_ybar 3

/* MX indices */
#define TC_MX_peak_pressure 0
#define TC_MX_min_pressure 1
#define TC_MX_lifted_area 2

/* BS indices */
#define TC_BS_b 0
#define TC_BS_c 1
#define TC_BS_tan_beta 2
#define TC_BS_D_xx 3
#define TC_BS_D_yy 4
#define TC_BS_D_xy 5
#define TC_BS_D_ss 6
#define TC_BS_N_x 7
#define TC_BS_N_y0 8
#define TC_BS_N_B 9
#define TC_BS_GA_H 10
#define TC_BS_rhoV2 11
#define TC_BS_K_m 12
#define TC_BS_C_mV 13
#define TC_BS_p 14
#define TC_BS_W 15
#define TC_BS_M_60 16
#define TC_BS_edge1_0 17
#define TC_BS_edge1_1 18
#define TC_BS_edge1_2 19
#define TC_BS_edge1_3 20
#define TC_BS_edge1_4 21
#define TC_BS_edge1_5 22
#define TC_BS_edge1_6 23
#define TC_BS_edge1_7 24
#define TC_BS_edge2_0 25
#define TC_BS_edge2_1 26
#define TC_BS_edge2_2 27
#define TC_BS_edge2_3 28
#define TC_BS_edge2_4 29
#define TC_BS_edge2_5 30
#define TC_BS_edge2_6 31
#define TC_BS_edge2_7 32
#define TC_BS_junction 33
#define TC_BS_end_const 34
#define TC_BS_edge1_end 35
#define TC_BS_edge2_end 36
#define TC_BS_T_psi 37
#define TC_BS_sigma 38
#define TC_BS_anticlastic 39
#define TC_BS_up57 40

/* BP indices */
#define TC_BP_M_0_0 0
#define TC_BP_M_0_1 1
#define TC_BP_M_0_2 2
#define TC_BP_M_0_3 3
#define TC_BP_M_0_4 4
#define TC_BP_M_0_5 5
#define TC_BP_M_0_6 6
#define TC_BP_M_0_7 7
#define TC_BP_M_0_8 8
#define TC_BP_M_1_0 9
#define TC_BP_M_1_1 10
#define TC_BP_M_1_2 11
#define TC_BP_M_1_3 12
#define TC_BP_M_1_4 13
#define TC_BP_M_1_5 14
#define TC_BP_M_1_6 15
#define TC_BP_M_1_7 16
#define TC_BP_M_1_8 17
#define TC_BP_M_2_0 18
#define TC_BP_M_2_1 19
#define TC_BP_M_2_2 20
#define TC_BP_M_2_3 21
#define TC_BP_M_2_4 22
#define TC_BP_M_2_5 23
#define TC_BP_M_2_6 24
#define TC_BP_M_2_7 25
#define TC_BP_M_2_8 26
#define TC_BP_M_3_0 27
#define TC_BP_M_3_1 28
#define TC_BP_M_3_2 29
#define TC_BP_M_3_3 30
#define TC_BP_M_3_4 31
#define TC_BP_M_3_5 32
#define TC_BP_M_3_6 33
#define TC_BP_M_3_7 34
#define TC_BP_M_3_8 35
#define TC_BP_M_4_0 36
#define TC_BP_M_4_1 37
#define TC_BP_M_4_2 38
#define TC_BP_M_4_3 39
#define TC_BP_M_4_4 40
#define TC_BP_M_4_5 41
#define TC_BP_M_4_6 42
#define TC_BP_M_4_7 43
#define TC_BP_M_4_8 44
#define TC_BP_M_5_0 45
#define TC_BP_M_5_1 46
#define TC_BP_M_5_2 47
#define TC_BP_M_5_3 48
#define TC_BP_M_5_4 49
#define TC_BP_M_5_5 50
#define TC_BP_M_5_6 51
#define TC_BP_M_5_7 52
#define TC_BP_M_5_8 53
#define TC_BP_C_0_0 54
#define TC_BP_C_0_1 55
#define TC_BP_C_0_2 56
#define TC_BP_C_0_3 57
#define TC_BP_C_0_4 58
#define TC_BP_C_0_5 59
#define TC_BP_C_1_1 60
#define TC_BP_C_1_2 61
#define TC_BP_C_1_3 62
#define TC_BP_C_1_4 63
#define TC_BP_C_1_5 64
#define TC_BP_C_2_2 65
#define TC_BP_C_2_3 66
#define TC_BP_C_2_4 67
#define TC_BP_C_2_5 68
#define TC_BP_C_3_3 69
#define TC_BP_C_3_4 70
#define TC_BP_C_3_5 71
#define TC_BP_C_4_4 72
#define TC_BP_C_4_5 73
#define TC_BP_C_5_5 74
#define TC_BP_g_0 75
#define TC_BP_g_1 76
#define TC_BP_g_2 77
#define TC_BP_g_3 78
#define TC_BP_g_4 79
#define TC_BP_g_5 80
#define TC_BP_x 81
#define TC_BP_y 82
#define TC_BP_jac 83
#define TC_BP_end_0 84
#define TC_BP_end_1 85
#define TC_BP_end_2 86
#define TC_BP_end_3 87
#define TC_BP_end_4 88
#define TC_BP_end_5 89

/* BQ indices */
#define TC_BQ_lq_0 0
#define TC_BQ_lq_1 1
#define TC_BQ_lq_2 2
#define TC_BQ_lq_3 3
#define TC_BQ_lq_4 4
#define TC_BQ_lq_5 5
#define TC_BQ_lq_6 6
#define TC_BQ_lq_7 7
#define TC_BQ_lq_8 8
#define TC_BQ_w_0 9
#define TC_BQ_w_1 10
#define TC_BQ_w_2 11
#define TC_BQ_w_3 12
#define TC_BQ_w_4 13
#define TC_BQ_w_5 14
#define TC_BQ_w_6 15
#define TC_BQ_w_7 16
#define TC_BQ_w_8 17
#define TC_BQ_x 18
#define TC_BQ_lq_end 19
#define TC_BQ_w_end 20

/* DERIVED indices */
#define TC_DERIVED_D_yy 0
#define TC_DERIVED_I 1
#define TC_DERIVED_D_z 2
#define TC_DERIVED_D_xy 3
#define TC_DERIVED_D_ss 4

/* END indices */
#define TC_END_CONTINUITY 0
#define TC_END_SLOPE 1
#define TC_END_NORMAL 2
#define TC_END_STRAIGHT 3
#define TC_END_SHEAR 4

/* CHOICE indices */
#define TC_CHOICE_torque_ends 0
#define TC_CHOICE_end_condition 1

/* FOUNDATION indices */
#define TC_FOUNDATION_BILATERAL 0
#define TC_FOUNDATION_TENSIONLESS 1

/* TIRE_RULE indices */
#define TC_TIRE_RULE_ok 0
#define TC_TIRE_RULE_bound 1
#define TC_TIRE_RULE_r_C_below_r_D 2
#define TC_TIRE_RULE_b_below_a 3
#define TC_TIRE_RULE_cord_fraction 4
#define TC_TIRE_RULE_tension 5
#define TC_TIRE_RULE_range 6
#define TC_TIRE_RULE_r_D_inside_a 7
#define TC_TIRE_RULE_critical_speed 8

/* names in index order (for printing and parsing) */
#define TC_TIRE_NAMES { "a", "b", "p", "r_C", "r_D", "phi_D", "D_x", "D_z", "Gamma", "I", "rho", "K_r0", "kappa_r", "xi_s", "K_t", "K_s", "D_xx", "D_yy", "D_xy", "D_ss", "h", "E_m", "alpha0", "E_c", "A_c", "n_c", "S_k", "K_m", "C_m", "G", "H" }
#define TC_OP_NAMES { "load", "camber", "speed" }
#define TC_READING_NAMES { "torque_ends" }
#define TC_Z_NAMES { "ahat0", "ahat1", "ahat2", "ahat3", "ahat4", "ahat5", "omega1hat", "omega2", "theta0" }
#define TC_ROW_NAMES { "r67", "r68", "r69_1", "r69_2", "r70_1", "r70_2", "e56", "e57", "e60" }
#define TC_RQ_NAMES { "zeta", "F", "T_alpha", "T_tan", "M_alpha", "M_tan" }
#define TC_RJ_NAMES { "zeta_rot", "F_rot", "T_alpha_rot", "T_tan_rot", "M_alpha_rot", "M_tan_rot", "zeta_mom", "F_mom", "T_alpha_mom", "T_tan_mom", "M_alpha_mom", "M_tan_mom" }
#define TC_TQ_NAMES { "zeta", "F", "T_alpha", "T_tan", "M_alpha", "M_tan", "zeta_rot", "F_rot", "T_alpha_rot", "T_tan_rot", "M_alpha_rot", "M_tan_rot", "zeta_mom", "F_mom", "T_alpha_mom", "T_tan_mom", "M_alpha_mom", "M_tan_mom" }
#define TC_RE_NAMES { "zeta", "F", "T", "M" }
#define TC_REPORT_NAMES { "theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5", "deflection", "camber_thrust", "ybar1", "ybar2", "beta", "zeta", "shear", "torque", "moment", "buckling_ratio", "cornering_stiffness" }
#define TC_POINT_NAMES { "theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5", "deflection", "camber_thrust", "ybar1", "ybar2", "beta", "zeta", "shear", "torque", "moment", "buckling_ratio", "cornering_stiffness", "clipped_load_fraction", "W_q", "M_q", "Y_q" }
#define TC_GRID_NAMES { "peak_pressure", "lifted_area", "full_grid" }
#define TC_TD_NAMES { "theta_min", "theta_max", "speed_max" }
#define TC_MS_NAMES { "a0", "a1", "a2", "a3", "a4", "a5", "omega1", "omega2", "c", "tan_beta", "K_m", "C_m_V", "b" }
#define TC_CF_NAMES { "A", "B", "C", "ybar" }
#define TC_MX_NAMES { "peak_pressure", "min_pressure", "lifted_area" }
#define TC_BS_NAMES { "b", "c", "tan_beta", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "rhoV2", "K_m", "C_mV", "p", "W", "M_60", "edge1_0", "edge1_1", "edge1_2", "edge1_3", "edge1_4", "edge1_5", "edge1_6", "edge1_7", "edge2_0", "edge2_1", "edge2_2", "edge2_3", "edge2_4", "edge2_5", "edge2_6", "edge2_7", "junction", "end_const", "edge1_end", "edge2_end", "T_psi", "sigma", "anticlastic", "up57" }
#define TC_BP_NAMES { "M_0_0", "M_0_1", "M_0_2", "M_0_3", "M_0_4", "M_0_5", "M_0_6", "M_0_7", "M_0_8", "M_1_0", "M_1_1", "M_1_2", "M_1_3", "M_1_4", "M_1_5", "M_1_6", "M_1_7", "M_1_8", "M_2_0", "M_2_1", "M_2_2", "M_2_3", "M_2_4", "M_2_5", "M_2_6", "M_2_7", "M_2_8", "M_3_0", "M_3_1", "M_3_2", "M_3_3", "M_3_4", "M_3_5", "M_3_6", "M_3_7", "M_3_8", "M_4_0", "M_4_1", "M_4_2", "M_4_3", "M_4_4", "M_4_5", "M_4_6", "M_4_7", "M_4_8", "M_5_0", "M_5_1", "M_5_2", "M_5_3", "M_5_4", "M_5_5", "M_5_6", "M_5_7", "M_5_8", "C_0_0", "C_0_1", "C_0_2", "C_0_3", "C_0_4", "C_0_5", "C_1_1", "C_1_2", "C_1_3", "C_1_4", "C_1_5", "C_2_2", "C_2_3", "C_2_4", "C_2_5", "C_3_3", "C_3_4", "C_3_5", "C_4_4", "C_4_5", "C_5_5", "g_0", "g_1", "g_2", "g_3", "g_4", "g_5", "x", "y", "jac", "end_0", "end_1", "end_2", "end_3", "end_4", "end_5" }
#define TC_BQ_NAMES { "lq_0", "lq_1", "lq_2", "lq_3", "lq_4", "lq_5", "lq_6", "lq_7", "lq_8", "w_0", "w_1", "w_2", "w_3", "w_4", "w_5", "w_6", "w_7", "w_8", "x", "lq_end", "w_end" }
#define TC_DERIVED_NAMES { "D_yy", "I", "D_z", "D_xy", "D_ss" }
#define TC_END_NAMES { "CONTINUITY", "SLOPE", "NORMAL", "STRAIGHT", "SHEAR" }
#define TC_CHOICE_NAMES { "torque_ends", "end_condition" }
#define TC_FOUNDATION_NAMES { "BILATERAL", "TENSIONLESS" }
#define TC_TIRE_RULE_NAMES { "ok", "bound", "r_C_below_r_D", "b_below_a", "cord_fraction", "tension", "range", "r_D_inside_a", "critical_speed" }

/* the tire parameters' mathematical bounds (derive/layout.py TIRE; *_INCL: inclusive), physical
 * ranges (TIRE_RANGE) and which are derived (DERIVED), as initializers in TC_TIRE_* order; the
 * levels of tc_check_tire (TIRE_RULE_LEVELS) */
#define TC_TIRE_LOWER { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }
#define TC_TIRE_UPPER { INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, 3.141592653589793, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, 0.8, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, 1.5707963267948966, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY, INFINITY }
#define TC_TIRE_LOWER_INCL { 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 1, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0 }
#define TC_TIRE_UPPER_INCL { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }
#define TC_TIRE_RANGE_LO { 0.15, 0.05, 50000.0, 0.1, 0.1, 0.35, 0.05, 10.0, 0.1, 0.0, 1.0, 10000.0, 0.0, 0.001, 10000.0, 1000.0, 1.0, 0.1, 0.0, 0.0, 0.0005, 1000000.0, 0.17, 1000000000.0, 1e-08, 100.0, 0.0, 10000000.0, 0.0, 100000.0, 0.001 }
#define TC_TIRE_RANGE_HI { 0.6, 0.4, 600000.0, 0.6, 0.6, 1.5708, 100.0, 100000.0, 10000.0, 0.1, 100.0, 100000000.0, 0.75, 0.2, 100000000.0, 100000000.0, 10000.0, 10000.0, 10000.0, 10000.0, 0.01, 100000000.0, 1.2, 250000000000.0, 5e-06, 5000.0, 10000000000.0, 10000000000.0, 10000000.0, 10000000.0, 0.05 }
#define TC_TIRE_DERIVED_MASK { 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }
#define TC_TIRE_CHECK_VALUE 1
#define TC_TIRE_CHECK_PHYSICAL 2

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
