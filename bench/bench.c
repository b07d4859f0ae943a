/* bench/bench.c - C-only timing of the compiled solver (no Python): cold and warm solves,
 * and the parts of one Newton step.  Prints JSON.  Built and run by bench/run.py. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tirecasadi.h"
#include "tirecasadi_coupled.h"
#include "tirecasadi_default_tire.h"
#include "tirecasadi_dims.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
  /* operating points: lines "W camber speed" on stdin */
  int np = tc_n_params(), nt = tc_n_tire_params(), nu = tc_n_unknowns();
  int cap = 256, n = 0;
  double *P = malloc(sizeof(double) * cap * np);
  double W, a, V;
  while (n < cap && scanf("%lf %lf %lf", &W, &a, &V) == 3) {
    memcpy(P + n * np, TC_DEFAULT_TIRE, sizeof(double) * nt);
    P[n * np + nt] = W, P[n * np + nt + 1] = a, P[n * np + nt + 2] = V;
    ++n;
  }
  int reps = argc > 1 ? atoi(argv[1]) : 20;
  double *z = malloc(sizeof(double) * nu), *zs = malloc(sizeof(double) * nu * n);
  double *work = malloc(sizeof(double) * tc_work_size());
  double rn;
  int it, iters_total = 0, fails = 0;
  /* cold: default guess every time */
  double t0 = now();
  for (int r = 0; r < reps; ++r)
    for (int i = 0; i < n; ++i) {
      tc_initial_guess(P + i * np, z);
      if (tc_solve(TC_CONSISTENT, P + i * np, z, 1e-10, 30, &rn, &it, NULL, work) != TC_CONVERGED) ++fails;
      if (r == 0) { iters_total += it; memcpy(zs + i * nu, z, sizeof(double) * nu); }
    }
  double cold = (now() - t0) / (reps * n);
  /* warm: previous point's solution as the guess (points are given sorted along the sweep) */
  int warm_iters = 0;
  t0 = now();
  for (int r = 0; r < reps; ++r) {
    tc_initial_guess(P, z);
    for (int i = 0; i < n; ++i) {
      if (tc_solve(TC_CONSISTENT, P + i * np, z, 1e-10, 30, &rn, &it, NULL, work) != TC_CONVERGED) {
        tc_initial_guess(P + i * np, z);
        tc_solve(TC_CONSISTENT, P + i * np, z, 1e-10, 30, &rn, &it, NULL, work);
      }
      if (r == 0) warm_iters += it;
    }
  }
  double warm = (now() - t0) / (reps * n);
  /* parts of one Newton iteration at the first point's solution */
  const double *p0 = P;
  double *zz = zs, *r = malloc(sizeof(double) * nu), *zn = malloc(sizeof(double) * nu);
  int k = 200;
  t0 = now();
  for (int j = 0; j < k; ++j) tc_residual(TC_CONSISTENT, p0, zz, r, work);
  double t_res = (now() - t0) / k;
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  TC_GEN_JACOBIAN_CONSISTENT_WORK(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const casadi_int *sp = TC_GEN_JACOBIAN_CONSISTENT_SPARSITY_OUT(0);
  casadi_int ncol = sp[1], nnz = sp[2 + ncol];
  double *J = malloc(sizeof(double) * nnz), *wj = malloc(sizeof(double) * (sz_w + 1));
  t0 = now();
  for (int j = 0; j < k; ++j) {
    const casadi_real *arg[2] = {zz, p0};
    casadi_real *res[1] = {J};
    TC_GEN_JACOBIAN_CONSISTENT(arg, res, NULL, wj, 0);
  }
  double t_jac = (now() - t0) / k;
  casadi_int s_arg, s_res, s_iw, s_w;
  TC_GEN_STEP_CONSISTENT_WORK(&s_arg, &s_res, &s_iw, &s_w);
  double *ws = malloc(sizeof(double) * (s_w + 1)), rr;
  t0 = now();
  for (int j = 0; j < k; ++j) {
    const casadi_real *arg[2] = {zz, p0};
    casadi_real *res[2] = {zn, &rr};
    TC_GEN_STEP_CONSISTENT(arg, res, NULL, ws, 0);
  }
  double t_step = (now() - t0) / k;
  printf("{\"points\": %d, \"reps\": %d, \"fails\": %d, \"cold_us\": %.3f, \"warm_us\": %.3f, "
         "\"cold_iterations_mean\": %.3f, \"warm_iterations_mean\": %.3f, \"step_us\": %.3f, "
         "\"residual_us\": %.3f, \"jacobian_us\": %.3f, \"jacobian_nnz\": %lld, \"unknowns\": %d}\n",
         n, reps, fails, cold * 1e6, warm * 1e6, (double)iters_total / n, (double)warm_iters / n,
         t_step * 1e6, t_res * 1e6, t_jac * 1e6, (long long)nnz, nu);
  return 0;
}
