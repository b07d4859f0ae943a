/* bench/bench_belt.c - C-only timing of the converged contact belt (tc_solve_belt; no Python):
 * a cold solve per operating point for each basis given on the command line, bilateral and
 * tensionless.  Prints JSON.  Built and run by bench/run.py.  Uses only tirecasadi.h, the
 * generated layout and the default tire. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "tc_linalg.h"
#include "tirecasadi.h"
#include "tirecasadi_default_tire.h"

/* the floor of a cold solve of basis (nx, ny): one dense LU of its matrix, n = nx ny + 2 unknowns
 * standing (even modes, omega1, omega2) or 2 nx ny + 2 rolling (the odd modes too), on a
 * diagonally dominant matrix (no pivoting beyond the diagonal), the library's own tc_dense_factor */
static double lu_floor_us(int n, int reps);

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double lu_floor_us(int n, int reps) {
  double *A = malloc(sizeof(double) * n * n), *B = malloc(sizeof(double) * n * n);
  int *perm = malloc(sizeof(int) * n);
  unsigned r = 12345u;
  for (int i = 0; i < n * n; ++i) {
    r = r * 1103515245u + 12345u;
    A[i] = (double)(r >> 8) / (double)(1u << 24) + (i % (n + 1) == 0 ? n : 0.0);
  }
  const double t0 = now();
  for (int k = 0; k < reps; ++k) {
    for (int i = 0; i < n * n; ++i) B[i] = A[i];
    if (tc_dense_factor(n, B, perm)) return -1.0;
  }
  const double us = (now() - t0) / reps * 1e6;
  free(A), free(B), free(perm);
  return us;
}

int main(int argc, char **argv) {
  /* operating points on stdin ("W camber speed" lines); argv: reps, then bases "nx ny" pairs */
  int cap = 1024, n = 0;
  double *op = malloc(sizeof(double) * cap * TC_N_OP), W, a, V;
  while (n < cap && scanf("%lf %lf %lf", &W, &a, &V) == 3) {
    op[n * TC_N_OP + TC_OP_load] = W, op[n * TC_N_OP + TC_OP_camber] = a, op[n * TC_N_OP + TC_OP_speed] = V;
    ++n;
  }
  const int reps = argc > 1 ? atoi(argv[1]) : 3;
  static double prep[TC_N_PREPARED];
  if (tc_prepare_from_table(TC_CONSISTENT, TC_DEFAULT_TIRE, TC_DEFAULT_TABLE_CONSISTENT, prep)) return 2;
  printf("{\"points\": %d, \"reps\": %d, \"bases\": [", n, reps);
  for (int k = 2; k + 1 < argc; k += 2) {
    const int nx = atoi(argv[k]), ny = atoi(argv[k + 1]);
    double *work = calloc((size_t)tc_belt_work_size(nx, ny), sizeof(double));
    double *u = malloc(sizeof(double) * TC_BELT_NU(nx, ny)), rep[TC_N_REPORT];
    tc_belt_stats st;
    double us[2];
    int fails = 0, sweeps = 0;
    for (int f = 0; f < 2; ++f) {
      const double t0 = now();
      for (int r = 0; r < reps; ++r)
        for (int i = 0; i < n; ++i) {
          if (tc_solve_belt(prep, op + i * TC_N_OP, nx, ny, f, u, TC_RESIDUAL_TOL, &st, rep, work)) ++fails;
          if (f == 1 && r == 0) sweeps += st.active_sweeps;
        }
      us[f] = (now() - t0) / ((double)reps * n) * 1e6;
    }
    printf("%s{\"basis\": [%d, %d], \"bilateral_us\": %.2f, \"tensionless_us\": %.2f, \"sweeps_mean\": %.3f, "
           "\"fails\": %d, \"work_doubles\": %lld, \"lu_standing_us\": %.2f, \"lu_rolling_us\": %.2f}",
           k > 2 ? ", " : "", nx, ny, us[0], us[1], (double)sweeps / n, fails, tc_belt_work_size(nx, ny),
           lu_floor_us(nx * ny + 2, 200), lu_floor_us(2 * nx * ny + 2, 50));
    free(work);
    free(u);
  }
  printf("]}\n");
  free(op);
  return 0;
}
