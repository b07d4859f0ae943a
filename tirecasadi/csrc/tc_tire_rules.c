/* The rules a tire vector must meet, once for every entry (derive/layout.py TIRE_RULES):
 * tirecasadi.rules (Python, its messages), tc_prepare, tc_prepare_from_table and the FMU call
 * tc_check_tire; docs/model.md, "Tire files". */
#include <math.h>
#include <stddef.h>

#include "tc_ring.h"
#include "tirecasadi.h"
#include "tirecasadi_ring_kernels.h"

static const double LOWER[TC_N_TIRE] = TC_TIRE_LOWER, UPPER[TC_N_TIRE] = TC_TIRE_UPPER;
static const int LOWER_INCL[TC_N_TIRE] = TC_TIRE_LOWER_INCL, UPPER_INCL[TC_N_TIRE] = TC_TIRE_UPPER_INCL;
static const double RANGE_LO[TC_N_TIRE] = TC_TIRE_RANGE_LO, RANGE_HI[TC_N_TIRE] = TC_TIRE_RANGE_HI;
static const int DERIVED_MASK[TC_N_TIRE] = TC_TIRE_DERIVED_MASK;

static int in_bounds(int i, double v) {
  return (LOWER_INCL[i] ? v >= LOWER[i] : v > LOWER[i]) && (UPPER_INCL[i] ? v <= UPPER[i] : v < UPPER[i]);
}

static int broken(int rule, int i, double v, int *param, double *value) {
  if (param) *param = i;
  if (value) *value = v;
  return rule;
}

/* Eq (37): the circumferential inflation tension N_y [N/m] (the generated tire_prestress kernel) */
double tc_tension(const double *tire) {
  double out[TC_K_TIRE_PRESTRESS_NOUT];
  tc_k_tire_prestress(tire, NULL, out);
  return out[1];
}

int tc_check_tire(const double *tire, int level, int *param, double *value) {
  if (param) *param = -1;
  if (value) *value = NAN;
  if (!tire || (level != TC_TIRE_CHECK_VALUE && level != TC_TIRE_CHECK_PHYSICAL)) return -1;
  const double *t = tire;
  /* NaN fails every comparison: not finite is out of bounds; the sources before the derived
   * parameters (a source out of bounds is named, not what it derives) */
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < TC_N_TIRE; ++i)
      if (DERIVED_MASK[i] == pass && (!isfinite(t[i]) || !in_bounds(i, t[i])))
        return broken(TC_TIRE_RULE_bound, i, t[i], param, value);
  if (!(t[TC_TIRE_r_C] < t[TC_TIRE_r_D])) return broken(TC_TIRE_RULE_r_C_below_r_D, TC_TIRE_r_C, t[TC_TIRE_r_C], param, value);
  if (!(t[TC_TIRE_b] < t[TC_TIRE_a])) return broken(TC_TIRE_RULE_b_below_a, TC_TIRE_b, t[TC_TIRE_b], param, value);
  const double steel = t[TC_TIRE_n_c] * t[TC_TIRE_A_c];
  if (!(steel < t[TC_TIRE_h] / 2)) return broken(TC_TIRE_RULE_cord_fraction, TC_TIRE_n_c, steel, param, value);
  const double Ny = tc_tension(t);
  if (!(Ny > 0)) return broken(TC_TIRE_RULE_tension, TC_TIRE_phi_D, Ny, param, value);
  if (level == TC_TIRE_CHECK_VALUE) return TC_TIRE_RULE_ok;
  /* the sources before the derived parameters: a source out of range is named, not what it derives */
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < TC_N_TIRE; ++i)
      if (DERIVED_MASK[i] == pass && !(t[i] >= RANGE_LO[i] && t[i] <= RANGE_HI[i]))
        return broken(TC_TIRE_RULE_range, i, t[i], param, value);
  if (!(t[TC_TIRE_r_D] <= t[TC_TIRE_a])) return broken(TC_TIRE_RULE_r_D_inside_a, TC_TIRE_r_D, t[TC_TIRE_r_D], param, value);
  /* the tire's rule, whatever the formulation: the derived free belt's V_c (the paper's table
   * takes its own speed range from its own V_c, tc_table_domain) */
  const double vc = tc_critical_speed(TC_CONSISTENT, t);
  if (!(vc >= TC_CRITICAL_SPEED_MIN)) return broken(TC_TIRE_RULE_critical_speed, -1, vc, param, value);
  if (value) *value = vc;   /* the last value compared: V_c (tc_table_domain takes it, one scan) */
  return TC_TIRE_RULE_ok;
}
