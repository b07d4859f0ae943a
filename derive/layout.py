"""The one schema: every order of the solver's vectors, written once (build time).

``derive/generate.py`` renders it into ``generated/layout.py`` (Python) and
``generated/tirecasadi_layout.h`` (C: named sizes and indices, like acados'
``{NAME}_NX``).  The runtime (tirecasadi/layout.py), the C driver and the C example use
those names only; derive/ uses the lists below directly.
"""
from __future__ import annotations

import math

INF = math.inf

# Tire parameters: name, TOML section, SI unit, lower, upper bound, lower/upper inclusive,
# meaning.  Order = the parameter vector of the compiled solver.
TIRE = [
    ("a", "geometry", "m", 0, INF, False, False, "belt radius"),
    ("b", "geometry", "m", 0, INF, False, False, "belt (contact) width"),
    ("p", "inflation", "Pa", 0, INF, False, False, "inflation pressure"),
    ("r_C", "inflation", "m", 0, INF, False, False, "radius of the carcass turning point C"),
    ("r_D", "inflation", "m", 0, INF, False, False, "radius of the sidewall end D at the belt"),
    ("phi_D", "inflation", "rad", 0, math.pi, False, False, "carcass tangent angle at D"),
    ("D_x", "belt", "N m^2", 0, INF, False, False, "out-of-plane bending stiffness of the belt ring"),
    ("D_z", "belt", "N m^2", 0, INF, False, False, "in-plane (lateral) bending stiffness of the belt ring"),
    ("Gamma", "belt", "N m^2", 0, INF, False, False, "torsional stiffness of the belt ring"),
    ("I", "belt", "kg m", 0, INF, True, False, "rotary inertia of the belt per unit length about y"),
    ("rho", "belt", "kg/m^2", 0, INF, True, False, "belt and tread mass per unit area"),
    ("K_r0", "sidewall", "N/m^2", 0, INF, False, False, "radial sidewall spring at zero deflection"),
    ("kappa_r", "sidewall", "1", 0, 0.8, True, False, "softening of the radial spring"),
    ("xi_s", "sidewall", "m", 0, INF, False, False, "deflection scale of the softening"),
    ("K_t", "sidewall", "N/m^2", 0, INF, True, False, "tangential sidewall spring"),
    ("K_s", "sidewall", "N/m^2", 0, INF, False, False, "lateral sidewall spring"),
    ("D_xx", "contact_belt", "N m", 0, INF, False, False, "widthwise plate bending stiffness of the contact belt"),
    ("D_yy", "contact_belt", "N m", 0, INF, False, False, "circumferential plate bending stiffness"),
    ("D_xy", "contact_belt", "N m", 0, INF, True, False, "coupling (Poisson) plate bending stiffness"),
    ("D_ss", "contact_belt", "N m", 0, INF, True, False, "twisting plate stiffness"),
    ("h", "contact_belt", "m", 0, INF, False, False, "belt thickness, both steel plies (eq 40)"),
    ("E_m", "contact_belt", "Pa", 0, INF, False, False, "modulus of the belt's rubber (eq 41)"),
    ("alpha0", "contact_belt", "rad", 0, math.pi / 2, False, False, "belt cord angle to the circumferential direction (eq 41)"),
    ("E_c", "contact_belt", "Pa", 0, INF, False, False, "tensile modulus of a steel belt cord"),
    ("A_c", "contact_belt", "m^2", 0, INF, False, False, "steel cross-section of one belt cord"),
    ("n_c", "contact_belt", "1/m", 0, INF, False, False, "end count of a belt ply (cords per unit width)"),
    ("S_k", "contact_belt", "N/m", 0, INF, True, False, "widthwise membrane stiffness of the carcass ply under the belt"),
    ("K_m", "tread", "N/m^3", 0, INF, False, False, "tread rubber foundation stiffness (eq 48)"),
    ("C_m", "tread", "N s/m^3", 0, INF, True, False, "tread rubber viscous coefficient (eq 48)"),
    ("G", "tread", "Pa", 0, INF, False, False, "tread rubber shear modulus (eq 33)"),
    ("H", "tread", "m", 0, INF, False, False, "tread rubber thickness (eq 33)"),
]
TIRE_NAMES = tuple(t[0] for t in TIRE)

# Physical ranges of the tire parameters, SI (like the [*_RANGE] sections of TYDEX .tir files):
# passenger-car to light-truck radial tires, about x5 around the default 175SR14 either way.
# tc.load_tire and every solve refuse a value outside (TireFileError naming the key and range);
# the bounds of TIRE above are the mathematical ones every Tire must meet.  rho >= 1 kg/m^2: a
# massless belt has no standing wave (V_c infinite) and no speed range for the table; kappa_r
# <= 0.75 inside its exclusive bound 0.8 (an FMU max is inclusive).
TIRE_RANGE = {
    "a": (0.15, 0.6), "b": (0.05, 0.4), "p": (0.05e6, 0.6e6), "r_C": (0.1, 0.6), "r_D": (0.1, 0.6),
    "phi_D": (0.35, 1.5708), "D_x": (0.05, 100.0), "D_z": (10.0, 1e5), "Gamma": (0.1, 1e4),
    "I": (0.0, 0.1), "rho": (1.0, 100.0), "K_r0": (1e4, 1e8), "kappa_r": (0.0, 0.75), "xi_s": (1e-3, 0.2),
    "K_t": (1e4, 1e8), "K_s": (1e3, 1e8), "D_xx": (1.0, 1e4), "D_yy": (0.1, 1e4), "D_xy": (0.0, 1e4),
    "D_ss": (0.0, 1e4), "h": (0.5e-3, 1e-2), "E_m": (1e6, 1e8), "alpha0": (0.17, 1.2),
    "E_c": (1e9, 2.5e11), "A_c": (1e-8, 5e-6), "n_c": (100.0, 5000.0), "S_k": (0.0, 1e10),
    "K_m": (1e7, 1e10), "C_m": (0.0, 1e7), "G": (1e5, 1e7), "H": (1e-3, 0.05),
}
assert list(TIRE_RANGE) == list(TIRE_NAMES)

# The rules a tire vector must meet (C: tc_check_tire, tirecasadi/csrc/tc_tire_rules.c; codes
# TC_TIRE_RULE_*), in the order they are checked: name, the parameter a message names ("" = the
# parameter tc_check_tire returns), level, what the rule says.  Level "value": every tire (the
# mathematical bounds of TIRE and the cross rules without which the equations have no meaning);
# level "physical": a tire the model may be run on (TIRE_RANGE, D inside the belt, a speed range).
# Python (tirecasadi.rules) keeps only the message text, keyed by the rule's name.
TIRE_RULES = [
    ("ok", "", "", "every rule met"),
    ("bound", "", "value", "a parameter outside its mathematical bounds (TIRE), or not finite; sources before derived"),
    ("r_C_below_r_D", "r_C", "value", "the carcass turning point C lies below the sidewall end D: r_C < r_D"),
    ("b_below_a", "b", "value", "the belt width is smaller than the belt radius: b < a"),
    ("cord_fraction", "n_c", "value", "the steel of a ply is less than the ply: n_c A_c < h/2"),
    ("tension", "phi_D", "value", "the circumferential inflation tension (37) is positive: N_y > 0"),
    ("range", "", "physical", "a parameter outside its physical range (TIRE_RANGE); sources before derived"),
    ("r_D_inside_a", "r_D", "physical", "the sidewall end D lies inside the belt radius: r_D <= a"),
    ("critical_speed", "critical_speed", "physical",
     "the standing-wave onset V_c of the free belt (1) is at least CRITICAL_SPEED_MIN"),
]
TIRE_RULE_LEVELS = {"value": 1, "physical": 2}   # tc_check_tire's level argument

# Derived tire parameters: each computed from its sources by one rule (the tire_derived Function,
# derive/functions.py; docs/model.md, "Tire files"), in this order (a rule may use an earlier
# one's value).  A tire file or Tire.replace may override one explicitly (`override = true`);
# a value given without it must agree with its rule to DERIVED_TOL (relative), or the file is
# refused naming both keys.  name: (sources, rule).
DERIVED = {
    "D_yy": (("D_x", "b"), "D_x / b: the ring's belt bending per unit width"),
    "I": (("rho", "b"), "rho b^3 / 12: rotary inertia of the belt section about y"),
    "D_z": (("E_c", "A_c", "n_c", "h", "E_m", "alpha0", "S_k", "b"),
            "h E_y b^3 / 12: the belt laminate's membrane stiffness h E_y over the width"),
    "D_xy": (("D_xx", "D_yy"), "0.3 sqrt(D_xx D_yy): Poisson coupling of a cord-rubber plate"),
    "D_ss": (("D_xx", "D_yy", "D_xy"), "(sqrt(D_xx D_yy) - D_xy) / 2: twisting stiffness (Huber)"),
}
DERIVED_POISSON = 0.3     # the plate's Poisson coupling in D_xy = nu sqrt(D_xx D_yy)
DERIVED_TOL = 5e-3        # a derived value written to three significant figures rounds by <= 0.5 %
assert all(k in TIRE_NAMES and set(v[0]) <= set(TIRE_NAMES) for k, v in DERIVED.items())

# Operating point, after the tire parameters in every parameter vector.
OP = [("load", "N", "vertical load W"), ("camber", "rad", "camber angle alpha (paper's sign)"),
      ("speed", "m/s", "running speed V")]

# The ring's third out-of-plane end condition (docs/model.md, "The contact belt's ends"):
# "continuity" (derived: the free belt continues the contact belt's in-plane slope and moment),
# "slope" u' = +a sin(theta0) tan(alpha), "normal" u' = -a sin(theta0) tan(alpha), "straight"
# u' = 0, "shear" the printed (22).
END_CONDITIONS = ("continuity", "slope", "normal", "straight", "shear")

# Readings of the printed text that a user may switch (docs/model.md, "Readings"), the one list:
# (name, where it acts, its choices, each formulation's own choice, meaning).  Where it acts:
#   "param"  the chosen value enters every parameter vector after the operating point (READING
#            below, in this order; derive/functions.py reads it as prm[name]): a new reading of the
#            contact rows is a row here and its use in the derivation;
#   "ring"   the chosen index selects the ring's kernels (derive/ring_kernels.py, tc_ring.c KERNELS);
#            a ring table depends on it.
# The API takes every reading as a keyword (tc.solve(..., name=choice)); C takes a variant code
# (variant_table below): the formulation's code, then per reading in this order a field of
# reading_bits(name) bits holding 0 for the formulation's own choice or 1 + the choice's index.
READING_CHOICES = [
    ("torque_ends", "param", (2, 1), {"consistent": 2, "paper": 1},
     "contact ends whose torque T enters the moment balance (60)"),
    ("end_condition", "ring", END_CONDITIONS, {"consistent": "continuity", "paper": "shear"},
     "the ring's third out-of-plane end condition at the contact ends"),
]
READING_KINDS = ("param", "ring")
assert all(r[1] in READING_KINDS and set(r[3].values()) <= set(r[2]) for r in READING_CHOICES)
# the readings that enter the parameter vector (after the operating point), and each
# formulation's own readings
READING = [(r[0], "1", r[4]) for r in READING_CHOICES if r[1] == "param"]
READINGS = {f: {r[0]: r[3][f] for r in READING_CHOICES} for f in READING_CHOICES[0][3]}

# The coupled problem's nine unknowns (scaled: ahat_k = a_k (b/2)^k a^3, omega1hat = omega1/a).
Z = [("ahat0", "1"), ("ahat1", "1"), ("ahat2", "1"), ("ahat3", "1"), ("ahat4", "1"), ("ahat5", "1"),
     ("omega1hat", "1"), ("omega2", "rad"), ("theta0", "rad")]

# The nine contact rows, in the order of the contact Function's output: (67), (68), (69) on
# sides 1 and 2, (70) on sides 1 and 2, (56), (57), (60).  (57) depends on theta0 alone.
ROWS = ["r67", "r68", "r69_1", "r69_2", "r70_1", "r70_2", "e56", "e57", "e60"]

# The seam: what the contact part sees of the ring at (theta0, speed).  T and M are
# linear in the out-of-plane forcing: T = alpha T_alpha + tan(alpha) T_tan (same for M).
RING_Q = [("zeta", "m"), ("F", "N"), ("T_alpha", "N m"), ("T_tan", "N m"), ("M_alpha", "N m"),
          ("M_tan", "N m")]
RING_END = [("zeta", "m"), ("F", "N"), ("T", "N m"), ("M", "N m")]
# The ring's response to the junction with the contact belt (docs/model.md, "The contact belt's
# ends"): the tangents of the seam's Q in the end rotation rot [rad] (suffix _rot) and the end
# moment m [N m] (suffix _mom) of (12), (13) at (0, 0), for the consistent junction (T and M move
# with them through v).  Tabulated with RING_Q (TABLE_Q).
RING_JUNCTION = ([(q + "_rot", u) for q, u in RING_Q]
                 + [(q + "_mom", {"m": "m/(N m)", "N": "1/m", "N m": "1"}[u]) for q, u in RING_Q])
TABLE_Q = RING_Q + RING_JUNCTION

# Outputs of a solution (the report Function), SI.
REPORT = [("theta0", "rad"), ("omega1", "m"), ("omega2", "rad"),
          ("a0", "1/m^3"), ("a1", "1/m^4"), ("a2", "1/m^5"), ("a3", "1/m^6"), ("a4", "1/m^7"),
          ("a5", "1/m^8"), ("deflection", "m"), ("camber_thrust", "N"), ("ybar1", "m"), ("ybar2", "m"),
          ("beta", "rad"), ("zeta", "m"), ("shear", "N"), ("torque", "N m"), ("moment", "N m"),
          ("buckling_ratio", "1"), ("cornering_stiffness", "N/rad")]

# A solution's scalars in one C call (tc_solve_point; issue 19, speed at the edges): the report,
# then what the map gives in closed form or by the fixed rule of pressure_fractions.
POINT = REPORT + [("clipped_load_fraction", "1"), ("W_q", "N"), ("M_q", "N m"), ("Y_q", "N m")]

# The floating-up grid's outputs (tc_pressure_grid; docs/model.md, "Pressure map"): over the
# GRID_N x GRID_N grid in (x, s), y = ybar(x) s, edges in, trapezoidal weights.
GRID_OUT = [("peak_pressure", "Pa"), ("lifted_area", "m^2"), ("full_grid", "1")]

# The map's invariants (the map_state Function): what q (48) with w_bar (61) needs of a solution at
# every point -- f's coefficients, omega1, omega2, the patch's c and tan(beta), K_m, C_m V, b.
MAP_STATE = [("a0", "1/m^3"), ("a1", "1/m^4"), ("a2", "1/m^5"), ("a3", "1/m^6"), ("a4", "1/m^7"), ("a5", "1/m^8"),
             ("omega1", "m"), ("omega2", "rad"), ("c", "m"), ("tan_beta", "1"), ("K_m", "Pa/m"), ("C_m_V", "Pa"),
             ("b", "m")]
# A column x of the map (the pressure_column_form Function): q = A + B (1 - s^2)^2 + C s (1 - s^2)
# along y = ybar(x) s, and ybar(x) (32).
COLUMN_FORM = [("A", "Pa"), ("B", "Pa"), ("C", "Pa"), ("ybar", "m")]
# The map's extremes from the solution itself (tc_pressure_extrema; docs/model.md, "Pressure map"):
# the largest q (clipped at 0, as the reported map), the smallest (unclipped) and the area where q < 0.
MAP_EXTREMA = [("peak_pressure", "Pa"), ("min_pressure", "Pa"), ("lifted_area", "m^2")]

# The condensed ring: Chebyshev in sqrt(theta0) over [theta_min, theta_max] and in V^2 over
# [0, speed_max^2] (docs/model.md, "The condensed ring": T and M have a branch point at
# theta0 = 0, which sqrt removes; V_c^2 is the nearest singularity in V^2).
TABLE_N_THETA = 24
TABLE_N_SPEED = 32
TABLE_DOMAIN = [("theta_min", "rad"), ("theta_max", "rad"), ("speed_max", "m/s")]

FORMULATIONS = ("consistent", "paper")
assert tuple(READINGS) == FORMULATIONS and all(set(r[3]) == set(FORMULATIONS) for r in READING_CHOICES)

# The contact belt's weak form (consistent formulation; derive/belt.py, docs/model.md "The contact
# belt's weak form"): what one solve's assembly needs at theta0, computed once by the belt_setup
# Function from the parameters and the ring's seam Q.  edge1_k, edge2_k: the edge springs' work on
# the even y-mode L_2k at x = -+b/2 (without P_i(-+1)); M_60: the constant part of row (60),
# -p int int x dA + (b/2)(S_1 - S_2) + n_T T.
BELT_NX_MAX = 16     # Legendre modes across the belt
BELT_NY_MAX = 8      # even modes along y (as many odd ones with the C_m V term)
BELT_SETUP = (["b", "c", "tan_beta", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "rhoV2",
               "K_m", "C_mV", "p", "W", "M_60"]
              + [f"edge1_{k}" for k in range(BELT_NY_MAX)] + [f"edge2_{k}" for k in range(BELT_NY_MAX)]
              # the consistent junction's (docs/model.md, "The contact belt's ends"; 0 for clamped ends):
              # the flag, the end mode's constant row -2 b D_yy/a, the edge springs' work on the end mode,
              # psi's coefficient in (60), the leaning side (+-1), the natural curvature's load in the D_xy
              # term (-D_xy/a), the upward load (57) with the junction
              + ["junction", "end_const", "edge1_end", "edge2_end", "T_psi", "sigma", "anticlastic", "up57"])
# The point kernel's outputs (belt_point): the chain matrix M (6 x 9), the energy's Hessian C
# (upper triangle of 6 x 6), g = dq/d(w, w_x, w_y, w_xx, w_yy, w_xy), the point's x, y, dA/(dxi ds).
BELT_POINT = ([f"M_{i}_{j}" for i in range(6) for j in range(9)]
              + [f"C_{i}_{j}" for i in range(6) for j in range(i, 6)] + [f"g_{k}" for k in range(6)] + ["x", "y", "jac"]
              + [f"end_{k}" for k in range(6)])   # the junction's end mode Phi and its derivatives
# The map's light evaluation (belt_q): q's linear form on the nine products, the chain's w row, x.
BELT_Q = [f"lq_{c}" for c in range(9)] + [f"w_{c}" for c in range(9)] + ["x", "lq_end", "w_end"]
FOUNDATIONS = ("bilateral", "tensionless")

# Model range and numerics shared by Python and C (TC_<NAME>).  Reasons: docs/model.md.
CONSTANTS = {
    "TABLE_NODES": 120,          # intervals of the coarsest ring level of the table (x1, x2, x4)
    "TABLE_LEVELS": 3,           # Richardson levels: h^2 and h^4 eliminated
    "THETA0_MIN": 0.02,          # table domain in theta0 [rad]
    "THETA0_MIN_SHEAR": 0.12,    # ... paper formulation with (22): its response has a pole near 0.08
    "TABLE_CHECK_TOL": 1e-5,     # tc_prepare's check of the fit between the nodes (relative)
    "TABLE_CHECK_TOL_JUNCTION": 1e-4,  # ... of the RING_JUNCTION columns: their nodes carry the
                                 # tangent solve's noise, cond(J) eps_double ~ 1-3.5e-6 per node
                                 # (measured over two tires), which the 24 x 32 interpolant's
                                 # Lebesgue constant (~6) and the check's own solve double; they
                                 # multiply the junction's rotation (~0.05) and moment (~1 N m),
                                 # so 1e-4 of them is ~1e-5 of F
    "TABLE_JUNCTION_THETA": 14,  # the RING_JUNCTION columns keep their first 14 x 12 coefficients
    "TABLE_JUNCTION_SPEED": 12,  # (in sqrt(theta0) x V^2): beyond them the default tire's fall to the
                                 # tangent solve's noise plateau, 2-3e-7 of the scale, by order
                                 # ~12 in theta0 and ~9 in V^2 (measured); the rest is noise
    "THETA0_MAX": 0.5,           # c = a theta0 up to ~150 mm, beyond any passenger-tire patch
    "CAMBER_MAX": math.radians(6.0),     # 6 deg (math.radians(6) itself is accepted)
    "CRITICAL_SPEED_MIN": 20.0,  # a tire whose standing-wave onset V_c [m/s] is lower is refused
    "CLIP_WARN": 0.05,           # tc.solve warns when the clipped pressure map carries > (1 + this) W
    "SIDE_RATIO_MIN": 0.05,      # envelope: the short side's half length >= this x the long side's
                                 # (below, the solution's pressure is ill-conditioned in the load)
    "SPEED_MAX_FRACTION": 0.8,   # V_max = this x the standing-wave onset V_c (unique solutions)
    "MAP_COLUMNS": 24,           # Gauss-Legendre columns across the belt (and its two edges) of tc_pressure_extrema
    "GRID_N": 201,               # the floating-up grid: GRID_N x GRID_N points over the patch
    "GRID_CHECK_TOL": 1e-9,      # its interpolation's check at 21 grid points, relative to max |q|
                                 # at the nodes (the interpolation is exact: ~1e-13 in practice)
    "VARIANT_BASE": 3,           # variant code & this = the formulation (TC_CONSISTENT, TC_PAPER);
                                 # the readings' fields above it (variant_fields)
    "BELT_NX_MAX": BELT_NX_MAX,
    "BELT_NY_MAX": BELT_NY_MAX,
    "BELT_DEFAULT_NX": 11,       # the default basis: the smallest within 1 % of p of the next richer
    "BELT_DEFAULT_NY": 6,        # one over the study (docs/results.md, "Convergence of the contact belt")
    "BELT_ACTIVE_MAX": 40,       # active-set sweeps of the tensionless foundation before it is refused
    "BELT_ODD": 4,               # belt flags beside the foundation's code: the odd modes solved always
    "BELT_JUNCTION": 8,          # the consistent junction at the contact ends (ENDS "junction")
    "BELT_FLAGS": 12,            # BELT_ODD | BELT_JUNCTION
    "CONTINUATION_STEPS": 4,     # a solve's fallback path: steps in camber, then in load (TC_CONTINUE)
    "LOAD_START_FRACTION": 0.5,  # the load path starts at max(this x W, LOAD_START_MARGIN x the
    "LOAD_START_MARGIN": 1.2,    # envelope's smallest load): above the load both shoulders touch
    "THREADS_MAX": 64,           # the batched entries' threads (more are clamped to it)
    "BELT_DEFAULT_FOUNDATION": 9,   # the consistent formulation's default foundation argument of
                                    # tc_solve_belt: tensionless (1) | BELT_JUNCTION (the junction ends)
}
# Richardson extrapolation over the ring's levels n, 2n, 4n (errors c2 h^2 + c4 h^4 + ...): per
# number of levels the integer weights of the levels (coarsest first) and their common divisor,
# Q = (sum_L num[L] Q_L) / den; the table's build (tirecasadi.c richardson) and the sensitivities'
# full-ring derivatives (tirecasadi/sensitivity.py) combine with these
RICHARDSON = {1: ((1,), 1), 2: ((-1, 4), 3), 3: ((1, -20, 64), 45)}
assert all(sum(num) == den for num, den in RICHARDSON.values())
# the contact belt's ends (docs/model.md, "The contact belt's ends"): the paper's clamped trial
# functions (62), or the consistent junction with the free ring (zero tread compression at the ends)
ENDS = ("clamped", "junction")


def reading_bits(name: str) -> int:
    """The width of a reading's field in a variant code: 0 (the formulation's own) or 1 + index."""
    return len(next(r for r in READING_CHOICES if r[0] == name)[2]).bit_length()


def variant_fields() -> list:
    """(name, shift, bits) of each reading's field in a variant code, after the formulation's bits."""
    out, shift = [], CONSTANTS["VARIANT_BASE"].bit_length()
    for r in READING_CHOICES:
        out.append((r[0], shift, reading_bits(r[0])))
        shift += reading_bits(r[0])
    return out


def variant_table() -> dict:
    """The variant codes, the one place their bit layout (variant_fields) is read: code ->
    (formulation, (choice of each reading in READING_CHOICES order)) for every valid code below
    2**(the fields' bits).  Rendered into the C header (TC_VARIANT_*_OF, indexed by the code) and
    generated/layout.py (VARIANTS); the canonical code of a reading set, the one
    tirecasadi.layout.variant_code gives, is the smallest (each field 0 for the formulation's own)."""
    fields = variant_fields()
    n_codes = 1 << (fields[-1][1] + fields[-1][2])
    table = {}
    for code in range(n_codes):
        base = code & CONSTANTS["VARIANT_BASE"]
        if base >= len(FORMULATIONS):
            continue
        f = FORMULATIONS[base]
        choices = []
        for (name, shift, bits), r in zip(fields, READING_CHOICES):
            v = (code >> shift) & ((1 << bits) - 1)
            if v > len(r[2]):
                break
            choices.append(r[2][v - 1] if v else r[3][f])
        else:
            table[code] = (f, tuple(choices))
    return table


def sizes() -> dict:
    """Named sizes (also the C macros TC_N_<NAME>)."""
    n_coef = len(TABLE_Q) * TABLE_N_THETA * TABLE_N_SPEED
    table = len(TABLE_DOMAIN) + n_coef
    return {"TIRE": len(TIRE), "OP": len(OP), "READING": len(READING), "CHOICE": len(READING_CHOICES),
            "PARAMS": len(TIRE) + len(OP) + len(READING), "Z": len(Z),
            "RING_Q": len(RING_Q), "RING_JUNCTION": len(RING_JUNCTION), "TABLE_Q": len(TABLE_Q),
            "RING_END": len(RING_END), "REPORT": len(REPORT), "POINT": len(POINT), "GRID_OUT": len(GRID_OUT),
            "MAP_STATE": len(MAP_STATE), "COLUMN_FORM": len(COLUMN_FORM), "MAP_EXTREMA": len(MAP_EXTREMA),
            "TABLE_THETA": TABLE_N_THETA, "TABLE_SPEED": TABLE_N_SPEED,
            "TABLE_COEF": n_coef, "TABLE_DOMAIN": len(TABLE_DOMAIN), "TABLE": table,
            # the table at one speed: sqrt(theta_min), sqrt(theta_max), then the TABLE_Q coefficients in theta
            "TABLE_SLICE": 2 + len(TABLE_Q) * TABLE_N_THETA,
            # a prepared tire: formulation code, tire parameters, table
            "PREPARED": 1 + len(TIRE) + table,
            "BELT_SETUP": len(BELT_SETUP), "BELT_POINT": len(BELT_POINT), "BELT_Q": len(BELT_Q), "DERIVED": len(DERIVED),
            "END": len(END_CONDITIONS)}


def groups() -> dict:
    """Named index groups: prefix -> names (C macros TC_<PREFIX>_<NAME>)."""
    return {"TIRE": list(TIRE_NAMES), "OP": [o[0] for o in OP], "READING": [r[0] for r in READING],
            "Z": [z[0] for z in Z],
            "ROW": ROWS, "RQ": [q[0] for q in RING_Q], "RJ": [q[0] for q in RING_JUNCTION],
            "TQ": [q[0] for q in TABLE_Q], "RE": [q[0] for q in RING_END],
            "REPORT": [r[0] for r in REPORT], "POINT": [r[0] for r in POINT], "GRID": [g[0] for g in GRID_OUT], "TD": [d[0] for d in TABLE_DOMAIN],
            "MS": [m[0] for m in MAP_STATE], "CF": [m[0] for m in COLUMN_FORM], "MX": [m[0] for m in MAP_EXTREMA],
            "BS": BELT_SETUP, "BP": BELT_POINT, "BQ": BELT_Q, "DERIVED": list(DERIVED),
            "END": [e.upper() for e in END_CONDITIONS], "CHOICE": [r[0] for r in READING_CHOICES], "FOUNDATION": [f.upper() for f in FOUNDATIONS],
            "TIRE_RULE": [r[0] for r in TIRE_RULES]}


def offsets() -> dict:
    """Where the parts of a prepared tire start: [formulation, tire parameters, table]."""
    return {"PREP_FORMULATION": 0, "PREP_TIRE": 1, "PREP_TABLE": 1 + len(TIRE)}


def constants() -> list:
    return list(CONSTANTS.items())
