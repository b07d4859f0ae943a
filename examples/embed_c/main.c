/* examples/embed_c/main.c - tirecasadi from C, with no Python and no CasADi runtime.
 *
 * Uses only the C API tirecasadi.h (caller-owned memory, int status), the generated layout
 * (tirecasadi_layout.h: sizes, indices and names) and the default tire
 * (tirecasadi_default_tire.h: its parameters and its generated ring table).
 *
 *   embed_example [load_N camber_deg speed_kmh]      the default tire, no build step
 *   embed_example --prepare [load_N camber_deg speed_kmh]
 *                                                     a tire prepared from its parameters in C
 *                                                     (here the default's with a 10 % stiffer
 * radial sidewall spring): its ring table built by tc_prepare
 * Prints the outputs (TC_REPORT_*) and the contact pressure at a few points, 17 digits: of the
 * paper's scheme (tc_solve, nine unknowns), then of the converged contact belt, the consistent
 * formulation's default (tc_solve_belt on the default basis, TC_BELT_DEFAULT_FOUNDATION: the
 * tensionless tread with the junction ends; lines "belt_...").
 *
 * Build and run: make embed-example
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tc_ring.h"
#include "tirecasadi.h"
#include "tirecasadi_default_tire.h"

int main(int argc, char **argv) {
  int prepare = argc > 1 && strcmp(argv[1], "--prepare") == 0;
  double op[TC_N_OP] = {4000.0, 2.0 * M_PI / 180.0, 60.0 / 3.6};
  if (argc == 4 + prepare) {
    op[TC_OP_load] = atof(argv[1 + prepare]);
    op[TC_OP_camber] = atof(argv[2 + prepare]) * M_PI / 180.0;
    op[TC_OP_speed] = atof(argv[3 + prepare]) / 3.6;
  }
  static double prepared[TC_N_PREPARED];
  double *work = malloc(sizeof(double) * (size_t)tc_work_size());
  if (!work) return 3;
  if (prepare) {
    double tire[TC_N_TIRE];
    memcpy(tire, TC_DEFAULT_TIRE, sizeof tire);
    tire[TC_TIRE_K_r0] *= 0.9;   /* another tire: a softer sidewall */
    /* the table's domain: theta0 range and V_max = 0.8 x the standing-wave onset */
    const double domain[TC_N_TABLE_DOMAIN] = {TC_THETA0_MIN, TC_THETA0_MAX,
                                              TC_SPEED_MAX_FRACTION * tc_critical_speed(TC_CONSISTENT, tire)};
    void *pwork = malloc((size_t)tc_prepare_work_bytes(2));
    if (!pwork) return 3;
    int st = tc_prepare(TC_CONSISTENT, tire, domain, 2, prepared, pwork);
    free(pwork);
    printf("prepare %d\n", st);
    if (st != TC_CONVERGED) return 2;
  } else if (tc_prepare_from_table(TC_CONSISTENT, TC_DEFAULT_TIRE, TC_DEFAULT_TABLE_CONSISTENT, prepared) !=
             TC_CONVERGED) {
    return 2;
  }

  double z[TC_N_Z], report[TC_N_REPORT];
  tc_stats stats;
  int status = tc_solve(prepared, op, z, 0, TC_RESIDUAL_TOL, TC_MAX_ITER, &stats, report, work);
  printf("status %d\niterations %d\nresidual_norm %.17g\n", status, stats.iterations, stats.residual_norm);
  if (status != TC_CONVERGED) return 1;
  static const char *const names[TC_N_REPORT] = TC_REPORT_NAMES;
  for (int i = 0; i < TC_N_REPORT; ++i) printf("%s %.17g\n", names[i], report[i]);

  const double xs[4] = {-0.0415, -0.015, 0.015, 0.0415};
  double x[12], y[12], q[12];
  int inside[12];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      x[3 * i + j] = xs[i];
      y[3 * i + j] = (j - 1) * 0.03;
    }
  if (tc_pressure(prepared, op, z, 12, x, y, q, inside, work) != TC_CONVERGED) return 2;
  for (int i = 0; i < 12; ++i) printf("pressure %.17g %.17g %.17g\n", x[i], y[i], q[i]);
  free(work);

  /* the converged contact belt, the default: the tensionless tread, the junction ends (theta0 with
   * the belt inside) */
  enum { NX = TC_BELT_DEFAULT_NX, NY = TC_BELT_DEFAULT_NY };
  double *bwork = malloc(sizeof(double) * (size_t)tc_belt_work_size(NX, NY));
  if (!bwork) return 3;
  double u[TC_BELT_NU(NX, NY)];
  tc_belt_stats bstats;
  status = tc_solve_belt(prepared, op, NX, NY, TC_BELT_DEFAULT_FOUNDATION, u, TC_RESIDUAL_TOL, &bstats, report, bwork);
  printf("belt_status %d\nbelt_active_sweeps %d\n", status, bstats.active_sweeps);
  if (status != TC_CONVERGED) return 1;
  printf("belt_theta0 %.17g\nbelt_omega1 %.17g\nbelt_omega2 %.17g\n", report[TC_REPORT_theta0],
         report[TC_REPORT_omega1], report[TC_REPORT_omega2]);
  if (tc_belt_pressure(prepared, op, NX, NY, TC_BELT_DEFAULT_FOUNDATION, u, 12, x, y, q, inside, bwork) != TC_CONVERGED)
    return 2;
  for (int i = 0; i < 12; ++i) printf("belt_pressure %.17g %.17g %.17g\n", x[i], y[i], q[i]);
  free(bwork);
  return 0;
}
