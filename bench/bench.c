/* bench/bench.c - C-only timing of the compiled solver (no Python): cold and warm solves of
 * the default tire, and the parts of one Newton step.  Prints JSON.  Built and run by
 * bench/run.py.  Uses only tirecasadi.h, the generated layout and the default tire. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tirecasadi.h"
#include "tirecasadi_default_tire.h"
#include "tirecasadi_functions.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
  /* operating points: lines "W camber speed" on stdin, sorted along load sweeps */
  int cap = 1024, n = 0;
  double *op = malloc(sizeof(double) * cap * TC_N_OP);
  double W, a, V;
  while (n < cap && scanf("%lf %lf %lf", &W, &a, &V) == 3) {
    op[n * TC_N_OP + TC_OP_load] = W, op[n * TC_N_OP + TC_OP_camber] = a, op[n * TC_N_OP + TC_OP_speed] = V;
    ++n;
  }
  const int reps = argc > 1 ? atoi(argv[1]) : 50;
  static double prep[TC_N_PREPARED];
  if (tc_prepare_from_table(TC_CONSISTENT, TC_DEFAULT_TIRE, TC_DEFAULT_TABLE_CONSISTENT, prep)) return 2;
  const long long ws = tc_work_size();
  double *work = calloc((size_t)ws + 64, sizeof(double)); /* + 64: the parts below use an offset */
  double z[TC_N_Z], rep[TC_N_REPORT];
  tc_stats st;
  int fails = 0, it_cold = 0, it_warm = 0;
  /* cold: the default guess at every point; the table's slice is reused between points at the
   * same speed (the work cache), as in a sweep */
  double t0 = now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i) {
      if (tc_solve(prep, op + i * TC_N_OP, z, 0, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep, work)) ++fails;
      if (r == 0) it_cold += st.iterations;
    }
  const double cold = (now() - t0) / ((double)reps * n);
  /* cold, without the cache: every solve contracts the table in speed (a fresh work array) */
  t0 = now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i) {
      work[0] = -1.0; /* invalidates the cache tag (its first entry is the speed) */
      tc_solve(prep, op + i * TC_N_OP, z, 0, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep, work);
    }
  const double cold_nocache = (now() - t0) / ((double)reps * n);
  /* warm: the previous point's solution as the start (cold after a failure) */
  t0 = now();
  for (int r = 0; r < reps; ++r) {
    for (int i = 0; i < n; ++i) {
      /* the library's fallbacks (TC_CONTINUE): a failed warm start retries cold */
      tc_solve(prep, op + i * TC_N_OP, z, (i > 0 ? TC_WARM : 0) | TC_CONTINUE, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep,
               work);
      if (r == 0) it_warm += st.iterations;
    }
  }
  const double warm = (now() - t0) / ((double)reps * n);
  /* one call for tc.solve's Solution (tc_solve_point: the solve with its fallbacks, the clipped load
   * fraction and the moments), cold: what tc.solve pays in C */
  double point[TC_N_POINT];
  t0 = now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i)
      tc_solve_point(prep, op + i * TC_N_OP, z, TC_CONTINUE, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, point, work);
  const double point_us = (now() - t0) / ((double)reps * n) * 1e6;
  /* the paper-scheme FMU's step in C (tirecasadi_fmu.c outputs()): the warm solve along the sweep,
   * then the moments, the map's extremes (tc_pressure_extrema) and, where q < 0 somewhere, the
   * clipped load fraction; and the extremes alone at each point's solution */
  double mom[3], ext[TC_N_MAP_EXTREMA], frac;
  double t_ext = 0.0;
  t0 = now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i) {
      tc_solve(prep, op + i * TC_N_OP, z, (i > 0 ? TC_WARM : 0) | TC_CONTINUE, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep,
               work);
      tc_pressure_moments(prep, op + i * TC_N_OP, z, mom, work);
      tc_pressure_extrema(prep, op + i * TC_N_OP, z, ext, work);
      if (ext[TC_MX_min_pressure] < 0.0) tc_clipped_load_fraction(prep, op + i * TC_N_OP, z, &frac, work);
    }
  const double fmu_step_us = (now() - t0) / ((double)reps * n) * 1e6;
  int lifted = 0;
  for (int i = 0; i < n; ++i) {
    tc_solve(prep, op + i * TC_N_OP, z, TC_CONTINUE, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep, work);
    const double t1 = now();
    for (int r = 0; r < reps; ++r) tc_pressure_extrema(prep, op + i * TC_N_OP, z, ext, work);
    t_ext += now() - t1;
    lifted += ext[TC_MX_lifted_area] > 0.0;
  }
  const double extrema_us = t_ext / ((double)reps * n) * 1e6;
  /* parts of a solve at the first point's solution: the load row (57) and its derivative (the
   * scalar Newton in theta0), the rows with their Jacobian in the other eight unknowns (the
   * linear step), the rows alone (the check), the table at one speed */
  tc_solve(prep, op, z, 0, TC_RESIDUAL_TOL, TC_MAX_ITER, &st, rep, work);
  double p[TC_N_PARAMS], slice[TC_N_TABLE_SLICE], R[TC_N_Z], J[TC_N_Z * TC_N_Z];
  memcpy(p, TC_DEFAULT_TIRE, sizeof(double) * TC_N_TIRE);
  memcpy(p + TC_N_TIRE, op, sizeof(double) * TC_N_OP);
  double *w = work + 64 + TC_N_TABLE_SLICE; /* past the cache (tirecasadi.c) */
  const int k = 2000;
  {
    const casadi_real *arg[2] = {&op[TC_OP_speed], prep + TC_PREP_TABLE};
    casadi_real *res[1] = {slice};
    t0 = now();
    for (int j = 0; j < k; ++j) tcg_ring_table_speed(arg, res, NULL, w, 0);
  }
  const double t_slice = (now() - t0) / k;
  /* the rows, their Jacobian and dR/dQ at Q = the table's at theta0 (what every Newton step calls) */
  double Q[TC_N_RING_Q], JQ[TC_N_Z * TC_N_RING_Q];
  {
    const casadi_real *argq[2] = {&z[TC_Z_theta0], slice};
    casadi_real *resq[2] = {Q, NULL};
    tcg_ring_table_theta(argq, resq, NULL, w, 0);
  }
  const casadi_real *arg[3] = {z, p, Q};
  casadi_real *res[3] = {R, J, JQ};
  t0 = now();
  for (int j = 0; j < k; ++j) tcg_contact_full_consistent(arg, res, NULL, w, 0);
  const double t_full = (now() - t0) / k;
  const casadi_real *argl8[3] = {z, p, slice};
  casadi_real *resl8[2] = {R, J};
  t0 = now();
  for (int j = 0; j < k; ++j) tcg_contact_lin_consistent(argl8, resl8, NULL, w, 0);
  const double t_rj = (now() - t0) / k;
  double g, dg;
  const casadi_real *argl[3] = {&z[TC_Z_theta0], p, slice};
  casadi_real *resl[2] = {&g, &dg};
  t0 = now();
  for (int j = 0; j < k; ++j) tcg_load_row_consistent(argl, resl, NULL, w, 0);
  const double t_load = (now() - t0) / k;
  res[1] = res[2] = NULL;   /* the rows alone (the Jacobians' operations are still done) */
  t0 = now();
  for (int j = 0; j < k; ++j) tcg_contact_full_consistent(arg, res, NULL, w, 0);
  const double t_r = (now() - t0) / k;
  printf("{\"points\": %d, \"reps\": %d, \"fails\": %d, \"cold_us\": %.3f, \"cold_nocache_us\": %.3f, "
         "\"warm_us\": %.3f, \"point_us\": %.3f, \"fmu_step_us\": %.3f, \"extrema_us\": %.3f, \"lifted_points\": %d, "
         "\"cold_iterations_mean\": %.3f, \"warm_iterations_mean\": %.3f, "
         "\"rows_and_jacobian_us\": %.3f, \"rows_jacobian_dq_us\": %.3f, \"rows_us\": %.3f, \"load_row_us\": %.3f, \"table_slice_us\": %.3f, "
         "\"unknowns\": %d}\n",
         n, reps, fails, cold * 1e6, cold_nocache * 1e6, warm * 1e6, point_us, fmu_step_us, extrema_us, lifted,
         (double)it_cold / n, (double)it_warm / n,
         t_rj * 1e6, t_full * 1e6, t_r * 1e6, t_load * 1e6, t_slice * 1e6, TC_N_Z);
  free(op);
  free(work);
  return 0;
}
