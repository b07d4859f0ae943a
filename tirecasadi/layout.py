"""The one schema of the solver's vectors (generated from derive/layout.py).

Every order the runtime uses comes from here: the tire parameters, the operating point,
the nine contact unknowns, the ring's side of the seam, the report and the table.  The C
side reads the same schema from generated/tirecasadi_layout.h.
"""
from __future__ import annotations

from .generated import layout as _g

TIRE = _g.TIRE
TIRE_NAMES = _g.TIRE_NAMES
TIRE_RANGE = _g.TIRE_RANGE
DERIVED = _g.DERIVED              # derived tire parameters: name -> (sources, rule), in order
DERIVED_TOL = _g.DERIVED_TOL
TIRE_RULES = _g.TIRE_RULES        # the rules of a tire vector (C tc_check_tire; tirecasadi/rules.py)
TIRE_RULE_LEVELS = _g.TIRE_RULE_LEVELS
OP = _g.OP                        # the operating point: (name, SI unit, meaning)
OP_NAMES = _g.OP_NAMES
Z_NAMES = _g.Z_NAMES
RING_Q_NAMES = _g.RING_Q_NAMES
RING_END_NAMES = _g.RING_END_NAMES
REPORT = _g.REPORT
REPORT_NAMES = _g.REPORT_NAMES
# the report's scalars: every output but the quintic's coefficients a0..a5 (which the weak-form
# belt does not have): Batch's columns, the CLI's, the FMU's report.* outputs
REPORT_SCALARS = tuple(n for n in REPORT_NAMES if not (n[0] == "a" and n[1:].isdigit()))
POINT_NAMES = _g.POINT_NAMES      # tc_solve_point's outputs: the report, then the map's scalars
GRID_NAMES = _g.GRID_NAMES          # tc_pressure_grid's outputs (tirecasadi/pressure_grid.py)
RICHARDSON = _g.RICHARDSON                 # levels -> (integer weights, coarsest first; divisor)
RING_PARAMETERS = _g.RING_PARAMETERS       # the tire parameters the ring reads (the table's key)
RING_MASK = tuple(n in RING_PARAMETERS for n in TIRE_NAMES)   # per tire parameter: whether the ring reads it
MAP_STATE_NAMES = _g.MAP_STATE_NAMES       # the map_state Function's: what q (48) needs of a solution
MAP_EXTREMA_NAMES = _g.MAP_EXTREMA_NAMES   # tc_pressure_extrema's: the map's extremes from the solution
TABLE_DOMAIN_NAMES = _g.TABLE_DOMAIN_NAMES
FORMULATIONS = _g.FORMULATIONS
FOUNDATIONS = _g.FOUNDATIONS        # the contact belt's tread foundation (tirecasadi/belt.py)
ENDS = _g.ENDS                      # the contact belt's ends: clamped (62) or the consistent junction
BELT_SETUP_NAMES = _g.BELT_SETUP_NAMES
SIZES = _g.SIZES
CONSTANTS = _g.CONSTANTS

N_TIRE, N_OP, N_Z, N_Q = SIZES["TIRE"], SIZES["OP"], SIZES["Z"], SIZES["RING_Q"]
N_REPORT, N_TABLE, N_PREPARED = SIZES["REPORT"], SIZES["TABLE"], SIZES["PREPARED"]
THETA0_MIN, THETA0_MAX = CONSTANTS["THETA0_MIN"], CONSTANTS["THETA0_MAX"]
CAMBER_MAX = CONSTANTS["CAMBER_MAX"]
TABLE_NODES, TABLE_LEVELS = CONSTANTS["TABLE_NODES"], CONSTANTS["TABLE_LEVELS"]
PREP_FORMULATION, PREP_TIRE, PREP_TABLE = (_g.OFFSETS["PREP_FORMULATION"], _g.OFFSETS["PREP_TIRE"],
                                       _g.OFFSETS["PREP_TABLE"])   # parts of a prepared tire


def index(names) -> dict:
    """name -> position."""
    return {n: i for i, n in enumerate(names)}


Z = index(Z_NAMES)
REPORT_INDEX = index(REPORT_NAMES)
FORMULATION_CODE = index(FORMULATIONS)

READING_NAMES = _g.READING_NAMES          # the readings in the parameter vector (after the operating point)
READINGS = _g.READINGS                    # each formulation's own readings
READING_CHOICES = _g.READING_CHOICES      # (name, where it acts, choices, each formulation's own, meaning)
CHOICES = {r[0]: r[2] for r in READING_CHOICES}   # every switchable reading -> its choices
N_PARAMS = SIZES["PARAMS"]
END_CONDITIONS = _g.END_CONDITIONS   # the ring's third end condition (docs/model.md, "Readings")


def readings(formulation: str, given: dict | None = None) -> dict:
    """The readings of a solve: the formulation's own (layout READINGS) with the given ones (not None)."""
    r = dict(READINGS[formulation])
    r.update({k: v for k, v in (given or {}).items() if v is not None})
    return r


VARIANTS = _g.VARIANTS   # variant code -> (formulation, each reading's choice) (derive/layout.py variant_table)
_CANONICAL: dict = {}
for _code, _v in sorted(VARIANTS.items()):
    _CANONICAL.setdefault(_v, _code)       # the smallest code of a reading set is its one code


def variant_code(formulation: str, r: dict) -> int:
    """The C variant code of a formulation and its readings (the schema's table, VARIANTS: the
    formulation's code with its readings' fields; one code per variant)."""
    return _CANONICAL[(formulation, tuple(r[k] for k in CHOICES))]


def readings_of_code(code: int) -> tuple:
    """(formulation, readings) of a C variant code: the inverse of variant_code."""
    f, choices = VARIANTS[code]
    return f, dict(zip(CHOICES, choices))


def table_code(code: int) -> int:
    """The variant code of the ring table a variant uses: the table depends on the readings that
    select the ring's kernels ("ring"), not on those of the contact rows ("param")."""
    f, r = readings_of_code(code)
    own = READINGS[f]
    return variant_code(f, {k: (r[k] if kind == "ring" else own[k]) for k, kind, *_ in READING_CHOICES})


def param_vector(tire_vector, op, r: dict):
    """p = [tire, operating point, readings] (layout TIRE + OP + READING)."""
    return list(tire_vector) + list(op) + [float(r[k]) for k in READING_NAMES]
