/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/functions.py) with CasADi
 * 3.8.2 and template derive/templates/tirecasadi_functions.h.j2: the generated
 * Functions' headers, one per Function (tcg_<name>.h; their registry: tirecasadi_registry.h). */
#ifndef TIRECASADI_FUNCTIONS_H
#define TIRECASADI_FUNCTIONS_H
#include "tcg_contact_full_consistent.h"
#include "tcg_contact_lin_consistent.h"
#include "tcg_load_row_consistent.h"
#include "tcg_contact_full_paper.h"
#include "tcg_contact_lin_paper.h"
#include "tcg_load_row_paper.h"
#include "tcg_deflection_row.h"
#include "tcg_report_consistent.h"
#include "tcg_report_paper.h"
#include "tcg_pressure.h"
#include "tcg_pressure_fractions.h"
#include "tcg_pressure_moments.h"
#include "tcg_map_state.h"
#include "tcg_pressure_column_form.h"
#include "tcg_pressure_columns.h"
#include "tcg_pressure_lower_bound.h"
#include "tcg_initial_guess.h"
#include "tcg_ring_table_speed.h"
#include "tcg_ring_table_theta.h"
#include "tcg_ring_table_junction.h"
#include "tcg_short_side_theta0.h"
#include "tcg_tire_derived.h"
#include "tcg_belt_setup.h"
#include "tcg_belt_point.h"
#include "tcg_belt_coords.h"
#include "tcg_belt_q.h"
#include "tcg_belt_px.h"
#include "tcg_belt_ry.h"
#endif
