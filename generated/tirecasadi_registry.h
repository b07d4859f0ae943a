/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/functions.py) with CasADi
 * 3.8.2 and template derive/templates/tirecasadi_registry.h.j2: the registry of the
 * generated Functions (like acados' named sizes, drake's _meta): name, its work query, arity and
 * argument sizes, and the families with one Function per formulation (index TC_CONSISTENT,
 * TC_PAPER).  The driver (tirecasadi/csrc/tirecasadi.c) takes its work size (the largest of the
 * Functions' own queries: the generated C needs less work than the SX Functions report in
 * Python) and its dispatch from here. */
#ifndef TIRECASADI_REGISTRY_H
#define TIRECASADI_REGISTRY_H
#include "tirecasadi_functions.h"

typedef int (*tcg_work_fn)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);
typedef struct {
  const char *name;
  tcg_work_fn work;     /* the Function's own work query */
  int n_in, n_out;
  long long sz_arg, sz_res;
} tcg_entry;

#define TCG_N_FUNCTIONS 28
#define TCG_SZ_ARG_MAX 34
#define TCG_SZ_RES_MAX 5

#define TCG_REGISTRY { \
    {"tcg_contact_full_consistent", tcg_contact_full_consistent_work, 3, 3, 3, 3}, \
    {"tcg_contact_lin_consistent", tcg_contact_lin_consistent_work, 3, 2, 3, 2}, \
    {"tcg_load_row_consistent", tcg_load_row_consistent_work, 3, 2, 3, 2}, \
    {"tcg_contact_full_paper", tcg_contact_full_paper_work, 3, 3, 3, 3}, \
    {"tcg_contact_lin_paper", tcg_contact_lin_paper_work, 3, 2, 3, 2}, \
    {"tcg_load_row_paper", tcg_load_row_paper_work, 3, 2, 3, 2}, \
    {"tcg_deflection_row", tcg_deflection_row_work, 3, 2, 3, 2}, \
    {"tcg_report_consistent", tcg_report_consistent_work, 3, 1, 6, 2}, \
    {"tcg_report_paper", tcg_report_paper_work, 3, 1, 6, 2}, \
    {"tcg_pressure", tcg_pressure_work, 4, 2, 8, 4}, \
    {"tcg_pressure_fractions", tcg_pressure_fractions_work, 2, 1, 6, 3}, \
    {"tcg_pressure_moments", tcg_pressure_moments_work, 2, 1, 4, 2}, \
    {"tcg_map_state", tcg_map_state_work, 2, 1, 4, 2}, \
    {"tcg_pressure_column_form", tcg_pressure_column_form_work, 2, 1, 4, 2}, \
    {"tcg_pressure_columns", tcg_pressure_columns_work, 1, 3, 5, 5}, \
    {"tcg_pressure_lower_bound", tcg_pressure_lower_bound_work, 2, 1, 4, 2}, \
    {"tcg_initial_guess", tcg_initial_guess_work, 1, 1, 2, 2}, \
    {"tcg_ring_table_speed", tcg_ring_table_speed_work, 2, 1, 34, 2}, \
    {"tcg_ring_table_theta", tcg_ring_table_theta_work, 2, 2, 4, 4}, \
    {"tcg_ring_table_junction", tcg_ring_table_junction_work, 2, 1, 4, 2}, \
    {"tcg_short_side_theta0", tcg_short_side_theta0_work, 2, 1, 4, 2}, \
    {"tcg_tire_derived", tcg_tire_derived_work, 2, 1, 4, 2}, \
    {"tcg_belt_setup", tcg_belt_setup_work, 5, 2, 5, 2}, \
    {"tcg_belt_point", tcg_belt_point_work, 3, 1, 3, 1}, \
    {"tcg_belt_coords", tcg_belt_coords_work, 3, 1, 3, 1}, \
    {"tcg_belt_q", tcg_belt_q_work, 3, 1, 3, 1}, \
    {"tcg_belt_px", tcg_belt_px_work, 1, 1, 1, 1}, \
    {"tcg_belt_ry", tcg_belt_ry_work, 1, 1, 1, 1}, \
}

/* one Function per formulation: TCG_<FAMILY>[formulation] */
#define TCG_CONTACT_FULL { tcg_contact_full_consistent, tcg_contact_full_paper }
#define TCG_CONTACT_LIN { tcg_contact_lin_consistent, tcg_contact_lin_paper }
#define TCG_LOAD_ROW { tcg_load_row_consistent, tcg_load_row_paper }
#define TCG_REPORT { tcg_report_consistent, tcg_report_paper }
#endif
