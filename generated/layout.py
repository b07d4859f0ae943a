# GENERATED FILE - DO NOT EDIT.
# Written by derive/generate.py from derive/layout.py with template derive/templates/layout.py.j2.
# Regenerate with `make regenerate`; tests/test_generated.py diffs it.
"""The one schema of the solver's vectors (also generated/tirecasadi_layout.h)."""
import math

# name, TOML section, SI unit, lower, upper, lower inclusive, upper inclusive, meaning
TIRE = (
    ('a', 'geometry', 'm', 0, math.inf, False, False, 'belt radius'),
    ('b', 'geometry', 'm', 0, math.inf, False, False, 'belt (contact) width'),
    ('p', 'inflation', 'Pa', 0, math.inf, False, False, 'inflation pressure'),
    ('r_C', 'inflation', 'm', 0, math.inf, False, False, 'radius of the carcass turning point C'),
    ('r_D', 'inflation', 'm', 0, math.inf, False, False, 'radius of the sidewall end D at the belt'),
    ('phi_D', 'inflation', 'rad', 0, 3.141592653589793, False, False, 'carcass tangent angle at D'),
    ('D_x', 'belt', 'N m^2', 0, math.inf, False, False, 'out-of-plane bending stiffness of the belt ring'),
    ('D_z', 'belt', 'N m^2', 0, math.inf, False, False, 'in-plane (lateral) bending stiffness of the belt ring'),
    ('Gamma', 'belt', 'N m^2', 0, math.inf, False, False, 'torsional stiffness of the belt ring'),
    ('I', 'belt', 'kg m', 0, math.inf, True, False, 'rotary inertia of the belt per unit length about y'),
    ('rho', 'belt', 'kg/m^2', 0, math.inf, True, False, 'belt and tread mass per unit area'),
    ('K_r0', 'sidewall', 'N/m^2', 0, math.inf, False, False, 'radial sidewall spring at zero deflection'),
    ('kappa_r', 'sidewall', '1', 0, 0.8, True, False, 'softening of the radial spring'),
    ('xi_s', 'sidewall', 'm', 0, math.inf, False, False, 'deflection scale of the softening'),
    ('K_t', 'sidewall', 'N/m^2', 0, math.inf, True, False, 'tangential sidewall spring'),
    ('K_s', 'sidewall', 'N/m^2', 0, math.inf, False, False, 'lateral sidewall spring'),
    ('D_xx', 'contact_belt', 'N m', 0, math.inf, False, False, 'widthwise plate bending stiffness of the contact belt'),
    ('D_yy', 'contact_belt', 'N m', 0, math.inf, False, False, 'circumferential plate bending stiffness'),
    ('D_xy', 'contact_belt', 'N m', 0, math.inf, True, False, 'coupling (Poisson) plate bending stiffness'),
    ('D_ss', 'contact_belt', 'N m', 0, math.inf, True, False, 'twisting plate stiffness'),
    ('h', 'contact_belt', 'm', 0, math.inf, False, False, 'belt thickness, both steel plies (eq 40)'),
    ('E_m', 'contact_belt', 'Pa', 0, math.inf, False, False, "modulus of the belt's rubber (eq 41)"),
    ('alpha0', 'contact_belt', 'rad', 0, 1.5707963267948966, False, False, 'belt cord angle to the circumferential direction (eq 41)'),
    ('E_c', 'contact_belt', 'Pa', 0, math.inf, False, False, 'tensile modulus of a steel belt cord'),
    ('A_c', 'contact_belt', 'm^2', 0, math.inf, False, False, 'steel cross-section of one belt cord'),
    ('n_c', 'contact_belt', '1/m', 0, math.inf, False, False, 'end count of a belt ply (cords per unit width)'),
    ('S_k', 'contact_belt', 'N/m', 0, math.inf, True, False, 'widthwise membrane stiffness of the carcass ply under the belt'),
    ('K_m', 'tread', 'N/m^3', 0, math.inf, False, False, 'tread rubber foundation stiffness (eq 48)'),
    ('C_m', 'tread', 'N s/m^3', 0, math.inf, True, False, 'tread rubber viscous coefficient (eq 48)'),
    ('G', 'tread', 'Pa', 0, math.inf, False, False, 'tread rubber shear modulus (eq 33)'),
    ('H', 'tread', 'm', 0, math.inf, False, False, 'tread rubber thickness (eq 33)'),
)
TIRE_NAMES = tuple(t[0] for t in TIRE)
# physical ranges (lo, hi) of the tire parameters, SI
TIRE_RANGE = {'a': (0.15, 0.6), 'b': (0.05, 0.4), 'p': (50000.0, 600000.0), 'r_C': (0.1, 0.6), 'r_D': (0.1, 0.6), 'phi_D': (0.35, 1.5708), 'D_x': (0.05, 100.0), 'D_z': (10.0, 100000.0), 'Gamma': (0.1, 10000.0), 'I': (0.0, 0.1), 'rho': (1.0, 100.0), 'K_r0': (10000.0, 100000000.0), 'kappa_r': (0.0, 0.75), 'xi_s': (0.001, 0.2), 'K_t': (10000.0, 100000000.0), 'K_s': (1000.0, 100000000.0), 'D_xx': (1.0, 10000.0), 'D_yy': (0.1, 10000.0), 'D_xy': (0.0, 10000.0), 'D_ss': (0.0, 10000.0), 'h': (0.0005, 0.01), 'E_m': (1000000.0, 100000000.0), 'alpha0': (0.17, 1.2), 'E_c': (1000000000.0, 250000000000.0), 'A_c': (1e-08, 5e-06), 'n_c': (100.0, 5000.0), 'S_k': (0.0, 10000000000.0), 'K_m': (10000000.0, 10000000000.0), 'C_m': (0.0, 10000000.0), 'G': (100000.0, 10000000.0), 'H': (0.001, 0.05)}
# the rules of a tire vector (C tc_check_tire): name, the parameter named, level, what it says
TIRE_RULES = (
    ('ok', '', '', 'every rule met'),
    ('bound', '', 'value', 'a parameter outside its mathematical bounds (TIRE), or not finite; sources before derived'),
    ('r_C_below_r_D', 'r_C', 'value', 'the carcass turning point C lies below the sidewall end D: r_C < r_D'),
    ('b_below_a', 'b', 'value', 'the belt width is smaller than the belt radius: b < a'),
    ('cord_fraction', 'n_c', 'value', 'the steel of a ply is less than the ply: n_c A_c < h/2'),
    ('tension', 'phi_D', 'value', 'the circumferential inflation tension (37) is positive: N_y > 0'),
    ('range', '', 'physical', 'a parameter outside its physical range (TIRE_RANGE); sources before derived'),
    ('r_D_inside_a', 'r_D', 'physical', 'the sidewall end D lies inside the belt radius: r_D <= a'),
    ('critical_speed', 'critical_speed', 'physical', 'the standing-wave onset V_c of the free belt (1) is at least CRITICAL_SPEED_MIN'),
)
TIRE_RULE_LEVELS = {'value': 1, 'physical': 2}
# derived parameters: name -> (sources, rule), in the order they are computed (tire_derived)
DERIVED = {'D_yy': (('D_x', 'b'), "D_x / b: the ring's belt bending per unit width"), 'I': (('rho', 'b'), 'rho b^3 / 12: rotary inertia of the belt section about y'), 'D_z': (('E_c', 'A_c', 'n_c', 'h', 'E_m', 'alpha0', 'S_k', 'b'), "h E_y b^3 / 12: the belt laminate's membrane stiffness h E_y over the width"), 'D_xy': (('D_xx', 'D_yy'), '0.3 sqrt(D_xx D_yy): Poisson coupling of a cord-rubber plate'), 'D_ss': (('D_xx', 'D_yy', 'D_xy'), '(sqrt(D_xx D_yy) - D_xy) / 2: twisting stiffness (Huber)')}
DERIVED_TOL = 0.005
OP = (
    ('load', 'N', 'vertical load W'),
    ('camber', 'rad', "camber angle alpha (paper's sign)"),
    ('speed', 'm/s', 'running speed V'),
)
OP_NAMES = tuple(o[0] for o in OP)
READING = (
    ('torque_ends', '1', 'contact ends whose torque T enters the moment balance (60)'),
)
READING_NAMES = tuple(r[0] for r in READING)
READINGS = {'consistent': {'torque_ends': 2, 'end_condition': 'continuity'}, 'paper': {'torque_ends': 1, 'end_condition': 'shear'}}
# (name, where it acts, choices, each formulation's own, meaning) (derive/layout.py READING_CHOICES)
READING_CHOICES = [('torque_ends', 'param', (2, 1), {'consistent': 2, 'paper': 1}, 'contact ends whose torque T enters the moment balance (60)'), ('end_condition', 'ring', ('continuity', 'slope', 'normal', 'straight', 'shear'), {'consistent': 'continuity', 'paper': 'shear'}, "the ring's third out-of-plane end condition at the contact ends")]
END_CONDITIONS = ('continuity', 'slope', 'normal', 'straight', 'shear')
ROW_NAMES = ("r67", "r68", "r69_1", "r69_2", "r70_1", "r70_2", "e56", "e57", "e60", )
Z_NAMES = ("ahat0", "ahat1", "ahat2", "ahat3", "ahat4", "ahat5", "omega1hat", "omega2", "theta0", )
RING_Q_NAMES = ("zeta", "F", "T_alpha", "T_tan", "M_alpha", "M_tan", )
RING_END_NAMES = ("zeta", "F", "T", "M", )
REPORT = (
    ('theta0', 'rad'),
    ('omega1', 'm'),
    ('omega2', 'rad'),
    ('a0', '1/m^3'),
    ('a1', '1/m^4'),
    ('a2', '1/m^5'),
    ('a3', '1/m^6'),
    ('a4', '1/m^7'),
    ('a5', '1/m^8'),
    ('deflection', 'm'),
    ('camber_thrust', 'N'),
    ('ybar1', 'm'),
    ('ybar2', 'm'),
    ('beta', 'rad'),
    ('zeta', 'm'),
    ('shear', 'N'),
    ('torque', 'N m'),
    ('moment', 'N m'),
    ('buckling_ratio', '1'),
    ('cornering_stiffness', 'N/rad'),
)
REPORT_NAMES = tuple(r[0] for r in REPORT)
# a solution's scalars in one C call (tc_solve_point): the report, then these
POINT_NAMES = ("theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5", "deflection", "camber_thrust", "ybar1", "ybar2", "beta", "zeta", "shear", "torque", "moment", "buckling_ratio", "cornering_stiffness", "clipped_load_fraction", "W_q", "M_q", "Y_q", )
GRID_NAMES = ("peak_pressure", "lifted_area", "full_grid", )
MAP_EXTREMA_NAMES = ("peak_pressure", "min_pressure", "lifted_area", )
# Richardson over the ring's levels: levels -> (integer weights, coarsest first; their divisor)
RICHARDSON = {1: ((1,), 1), 2: ((-1, 4), 3), 3: ((1, -20, 64), 45)}
# the tire parameters the ring reads (its kernels' coefficients; derive/generate.py _ring_parameters)
RING_PARAMETERS = ('a', 'b', 'p', 'r_C', 'r_D', 'phi_D', 'D_x', 'D_z', 'Gamma', 'I', 'rho', 'K_r0', 'kappa_r', 'xi_s', 'K_t', 'K_s')
# the map's invariants (the map_state Function's output)
MAP_STATE_NAMES = ("a0", "a1", "a2", "a3", "a4", "a5", "omega1", "omega2", "c", "tan_beta", "K_m", "C_m_V", "b", )
# the variant codes: code -> (formulation, (each reading's choice, READING_CHOICES order)) (derive/layout.py variant_table)
VARIANTS = {0: ('consistent', (2, 'continuity')), 1: ('paper', (1, 'shear')), 4: ('consistent', (2, 'continuity')), 5: ('paper', (2, 'shear')), 8: ('consistent', (1, 'continuity')), 9: ('paper', (1, 'shear')), 16: ('consistent', (2, 'continuity')), 17: ('paper', (1, 'continuity')), 20: ('consistent', (2, 'continuity')), 21: ('paper', (2, 'continuity')), 24: ('consistent', (1, 'continuity')), 25: ('paper', (1, 'continuity')), 32: ('consistent', (2, 'slope')), 33: ('paper', (1, 'slope')), 36: ('consistent', (2, 'slope')), 37: ('paper', (2, 'slope')), 40: ('consistent', (1, 'slope')), 41: ('paper', (1, 'slope')), 48: ('consistent', (2, 'normal')), 49: ('paper', (1, 'normal')), 52: ('consistent', (2, 'normal')), 53: ('paper', (2, 'normal')), 56: ('consistent', (1, 'normal')), 57: ('paper', (1, 'normal')), 64: ('consistent', (2, 'straight')), 65: ('paper', (1, 'straight')), 68: ('consistent', (2, 'straight')), 69: ('paper', (2, 'straight')), 72: ('consistent', (1, 'straight')), 73: ('paper', (1, 'straight')), 80: ('consistent', (2, 'shear')), 81: ('paper', (1, 'shear')), 84: ('consistent', (2, 'shear')), 85: ('paper', (2, 'shear')), 88: ('consistent', (1, 'shear')), 89: ('paper', (1, 'shear'))}
TABLE_DOMAIN_NAMES = ("theta_min", "theta_max", "speed_max", )
FORMULATIONS = ('consistent', 'paper')
FOUNDATIONS = ('bilateral', 'tensionless')
ENDS = ('clamped', 'junction')
BELT_SETUP_NAMES = ("b", "c", "tan_beta", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "rhoV2", "K_m", "C_mV", "p", "W", "M_60", "edge1_0", "edge1_1", "edge1_2", "edge1_3", "edge1_4", "edge1_5", "edge1_6", "edge1_7", "edge2_0", "edge2_1", "edge2_2", "edge2_3", "edge2_4", "edge2_5", "edge2_6", "edge2_7", "junction", "end_const", "edge1_end", "edge2_end", "T_psi", "sigma", "anticlastic", "up57", )
CONSTANTS = {
    "TABLE_NODES": 120,
    "TABLE_LEVELS": 3,
    "THETA0_MIN": 0.02,
    "THETA0_MIN_SHEAR": 0.12,
    "TABLE_CHECK_TOL": 1e-05,
    "TABLE_CHECK_TOL_JUNCTION": 0.0001,
    "TABLE_JUNCTION_THETA": 14,
    "TABLE_JUNCTION_SPEED": 12,
    "THETA0_MAX": 0.5,
    "CAMBER_MAX": 0.10471975511965978,
    "CRITICAL_SPEED_MIN": 20.0,
    "CLIP_WARN": 0.05,
    "SIDE_RATIO_MIN": 0.05,
    "SPEED_MAX_FRACTION": 0.8,
    "MAP_COLUMNS": 24,
    "GRID_N": 201,
    "GRID_CHECK_TOL": 1e-09,
    "VARIANT_BASE": 3,
    "BELT_NX_MAX": 16,
    "BELT_NY_MAX": 8,
    "BELT_DEFAULT_NX": 11,
    "BELT_DEFAULT_NY": 6,
    "BELT_ACTIVE_MAX": 40,
    "BELT_ODD": 4,
    "BELT_JUNCTION": 8,
    "BELT_FLAGS": 12,
    "CONTINUATION_STEPS": 4,
    "LOAD_START_FRACTION": 0.5,
    "LOAD_START_MARGIN": 1.2,
    "THREADS_MAX": 64,
    "BELT_DEFAULT_FOUNDATION": 9,
}
# a prepared tire: [formulation, tire parameters, table]
OFFSETS = {
    "PREP_FORMULATION": 0,
    "PREP_TIRE": 1,
    "PREP_TABLE": 32,
}
SIZES = {
    "TIRE": 31,
    "OP": 3,
    "READING": 1,
    "CHOICE": 2,
    "PARAMS": 35,
    "Z": 9,
    "RING_Q": 6,
    "RING_JUNCTION": 12,
    "TABLE_Q": 18,
    "RING_END": 4,
    "REPORT": 20,
    "POINT": 24,
    "GRID_OUT": 3,
    "MAP_STATE": 13,
    "COLUMN_FORM": 4,
    "MAP_EXTREMA": 3,
    "TABLE_THETA": 24,
    "TABLE_SPEED": 32,
    "TABLE_COEF": 13824,
    "TABLE_DOMAIN": 3,
    "TABLE": 13827,
    "TABLE_SLICE": 434,
    "PREPARED": 13859,
    "BELT_SETUP": 41,
    "BELT_POINT": 90,
    "BELT_Q": 21,
    "DERIVED": 5,
    "END": 5,
}
