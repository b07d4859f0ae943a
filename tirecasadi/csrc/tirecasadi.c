/* tirecasadi.c - hand-written Newton driver over the CasADi-generated step (see tirecasadi.h). */
#include <math.h>
#include <pthread.h>
#include <stddef.h>

#include "tirecasadi.h"
#include "tirecasadi_coupled.h"
#include "tirecasadi_dims.h"

#define NODES TC_GEN_NODES
#define N_TIRE TC_GEN_N_TIRE
#define N_PARAMS (N_TIRE + 3)
#define N_UNK (3 * NODES + 8 + TC_GEN_N_CONTACT)

typedef int (*cfun)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef int (*cwork)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);

static const cfun STEP[2] = {TC_GEN_STEP_CONSISTENT, TC_GEN_STEP_PAPER};
static const cwork STEP_W[2] = {TC_GEN_STEP_CONSISTENT_WORK, TC_GEN_STEP_PAPER_WORK};
static const cfun RES[2] = {TC_GEN_RESIDUAL_CONSISTENT, TC_GEN_RESIDUAL_PAPER};
static const cwork RES_W[2] = {TC_GEN_RESIDUAL_CONSISTENT_WORK, TC_GEN_RESIDUAL_PAPER_WORK};
static const cfun OUT[2] = {TC_GEN_RING_OUTPUTS_CONSISTENT, TC_GEN_RING_OUTPUTS_PAPER};
static const cwork OUT_W[2] = {TC_GEN_RING_OUTPUTS_CONSISTENT_WORK, TC_GEN_RING_OUTPUTS_PAPER_WORK};
static const cfun REP[2] = {TC_GEN_REPORT_CONSISTENT, TC_GEN_REPORT_PAPER};
static const cwork REP_W[2] = {TC_GEN_REPORT_CONSISTENT_WORK, TC_GEN_REPORT_PAPER_WORK};
static const cfun PRS[2] = {TC_GEN_PRESSURE_CONSISTENT, TC_GEN_PRESSURE_PAPER};
static const cwork PRS_W[2] = {TC_GEN_PRESSURE_CONSISTENT_WORK, TC_GEN_PRESSURE_PAPER_WORK};

int tc_nodes(void) { return NODES; }
int tc_n_tire_params(void) { return N_TIRE; }
int tc_n_params(void) { return N_PARAMS; }
int tc_n_unknowns(void) { return N_UNK; }

static long long wsize(cwork f) {
  casadi_int a, r, iw, w;
  f(&a, &r, &iw, &w);
  return (long long)w + (long long)iw; /* iw is 0 for these functions; kept for safety */
}

long long tc_work_size(void) {
  long long m = 0;
  for (int k = 0; k < 2; ++k) {
    long long s[5] = {wsize(STEP_W[k]), wsize(RES_W[k]), wsize(OUT_W[k]), wsize(REP_W[k]),
                      wsize(PRS_W[k])};
    for (int j = 0; j < 5; ++j)
      if (s[j] > m) m = s[j];
  }
  return m + N_UNK; /* + the next iterate */
}

static int check(int formulation, const double *params, const double *z) {
  if (formulation != TC_CONSISTENT && formulation != TC_PAPER) return TC_BAD_INPUT;
  if (!params || !z) return TC_BAD_INPUT;
  for (int i = 0; i < N_PARAMS; ++i)
    if (!isfinite(params[i])) return TC_BAD_INPUT;
  if (params[N_TIRE] <= 0.0 || params[N_TIRE + 2] < 0.0) return TC_BAD_INPUT; /* load, speed */
  for (int i = 0; i < N_UNK; ++i)
    if (!isfinite(z[i])) return TC_BAD_INPUT;
  return TC_CONVERGED;
}

int tc_residual(int formulation, const double *params, const double *z, double *r, double *work) {
  if (check(formulation, params, z) != TC_CONVERGED || !r || !work) return TC_BAD_INPUT;
  const casadi_real *arg[4] = {z, params, NULL, NULL};
  casadi_real *res[3] = {r, NULL, NULL};
  return RES[formulation](arg, res, NULL, work, 0) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc_solve(int formulation, const double *params, double *z, double tol, int max_iter,
             double *residual_norm, int *iterations, double *ring_out, double *work) {
  if (check(formulation, params, z) != TC_CONVERGED || !work || !residual_norm || !iterations ||
      !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  double *znext = work;
  double *w = work + N_UNK;
  double rn = INFINITY;
  int k = 0, status = TC_NOT_CONVERGED;
  for (;;) {
    const casadi_real *arg[4] = {z, params, NULL, NULL};
    casadi_real *res[3] = {znext, &rn, NULL};
    if (STEP[formulation](arg, res, NULL, w, 0)) break;
    if (!isfinite(rn)) break;
    if (rn <= tol) { status = TC_CONVERGED; break; }   /* z itself meets the tolerance */
    if (k >= max_iter) break;
    int finite = 1;
    for (int i = 0; i < N_UNK; ++i) {
      if (!isfinite(znext[i])) finite = 0;
    }
    if (!finite) break;
    for (int i = 0; i < N_UNK; ++i) z[i] = znext[i];
    ++k;
  }
  *residual_norm = rn;
  *iterations = k;
  if (ring_out) {
    const casadi_real *arg[4] = {z, params, NULL, NULL};
    casadi_real *res[3] = {ring_out, NULL, NULL};
    if (OUT[formulation](arg, res, NULL, w, 0)) return TC_NOT_CONVERGED;
  }
  return status;
}

int tc_n_report(void) { return TC_GEN_N_REPORT; }

int tc_initial_guess(const double *params, double *z) {
  if (!params || !z) return TC_BAD_INPUT;
  /* mirrors tirecasadi.solve._initial_guess; parameter positions from PARAM_NAMES */
  const double a = params[TC_GEN_IDX_A], b = params[TC_GEN_IDX_B], K_m = params[TC_GEN_IDX_K_M];
  const double W = params[N_TIRE];
  if (!(W > 0.0) || !(a > 0.0) || !(b > 0.0) || !(K_m > 0.0)) return TC_BAD_INPUT;
  double th = 0.19 * pow(W / 4000.0, 0.9);
  if (th < 0.03) th = 0.03;
  if (th > 0.45) th = 0.45;
  for (int i = 0; i < N_UNK; ++i) z[i] = 0.0;
  const int nr = N_UNK - TC_GEN_N_CONTACT;
  z[nr + 6] = W / (K_m * 2.0 * b * a * th) / a;
  z[nr + 8] = th;
  return TC_CONVERGED;
}

int tc_report(int formulation, const double *params, const double *z, double *report, double *work) {
  if (check(formulation, params, z) != TC_CONVERGED || !report || !work) return TC_BAD_INPUT;
  const casadi_real *arg[4] = {z, params, NULL, NULL};
  casadi_real *res[3] = {report, NULL, NULL};
  return REP[formulation](arg, res, NULL, work, 0) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc_pressure(int formulation, const double *params, const double *z, int n, const double *x,
                const double *y, int clip, double *q, double *work) {
  if (check(formulation, params, z) != TC_CONVERGED || !x || !y || !q || !work || n < 0)
    return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i) {
    double qi = 0.0, inside = 0.0;
    const casadi_real *arg[5] = {z, params, &x[i], &y[i], NULL};
    casadi_real *res[3] = {&qi, &inside, NULL};
    if (PRS[formulation](arg, res, NULL, work, 0)) return TC_BAD_INPUT;
    q[i] = (inside != 0.0) ? ((clip && qi < 0.0) ? 0.0 : qi) : 0.0;
  }
  return TC_CONVERGED;
}

typedef struct {
  int formulation, n_points, block, max_iter, thread, n_threads;
  const double *params;
  double tol, *z, *report, *rn, *work;
  int *iters, *status;
} batch_t;

static void *batch_worker(void *arg) {
  batch_t *B = (batch_t *)arg;
  const int NP = N_PARAMS, NR = TC_GEN_N_REPORT;
  int n_blocks = (B->n_points + B->block - 1) / B->block;
  for (int blk = B->thread; blk < n_blocks; blk += B->n_threads) {
    int first = blk * B->block, last = first + B->block;
    if (last > B->n_points) last = B->n_points;
    for (int i = first; i < last; ++i) {
      const double *p = B->params + (long long)i * NP;
      double *zi = B->z + (long long)i * N_UNK;
      int warm = (i > first) && B->status[i - 1] == TC_CONVERGED;
      int st;
      if (warm) {
        for (int j = 0; j < N_UNK; ++j) zi[j] = zi[j - N_UNK];
      } else if (tc_initial_guess(p, zi) != TC_CONVERGED) {
        B->status[i] = TC_BAD_INPUT; B->rn[i] = INFINITY; B->iters[i] = 0;
        continue;
      }
      st = tc_solve(B->formulation, p, zi, B->tol, B->max_iter, &B->rn[i], &B->iters[i], NULL, B->work);
      if (st == TC_NOT_CONVERGED && warm) {   /* retry cold */
        int it0 = B->iters[i];
        tc_initial_guess(p, zi);
        st = tc_solve(B->formulation, p, zi, B->tol, B->max_iter, &B->rn[i], &B->iters[i], NULL, B->work);
        B->iters[i] += it0;
      }
      B->status[i] = st;
      if (st != TC_BAD_INPUT) tc_report(B->formulation, p, zi, B->report + (long long)i * NR, B->work);
    }
  }
  return NULL;
}

int tc_solve_many(int formulation, int n_points, const double *params, double tol, int max_iter,
                  int block, int n_threads, double *z, double *report, double *residual_norm,
                  int *iterations, int *status, double *work) {
  if ((formulation != TC_CONSISTENT && formulation != TC_PAPER) || n_points < 0 || !params || !z ||
      !report || !residual_norm || !iterations || !status || !work || block < 1 || n_threads < 1 ||
      !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  if (n_threads > 64) n_threads = 64;
  batch_t B[64];
  pthread_t th[64];
  long long ws = tc_work_size();
  for (int t = 0; t < n_threads; ++t) {
    B[t] = (batch_t){formulation, n_points, block, max_iter, t, n_threads, params, tol, z, report,
                     residual_norm, work + (long long)t * ws, iterations, status};
  }
  int started = 0;
  for (int t = 1; t < n_threads; ++t) {
    if (pthread_create(&th[t], NULL, batch_worker, &B[t]) != 0) break;
    started = t;
  }
  /* threads that could not be started: run their blocks here, after our own */
  batch_worker(&B[0]);
  for (int t = started + 1; t < n_threads; ++t) batch_worker(&B[t]);
  for (int t = 1; t <= started; ++t) pthread_join(th[t], NULL);
  int all = TC_CONVERGED;
  for (int i = 0; i < n_points; ++i)
    if (status[i] != TC_CONVERGED) all = TC_NOT_CONVERGED;
  return all;
}
