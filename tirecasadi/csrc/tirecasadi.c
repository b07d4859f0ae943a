/* tirecasadi.c - hand-written Newton driver over the CasADi-generated step (see tirecasadi.h). */
#include <math.h>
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
    long long s[3] = {wsize(STEP_W[k]), wsize(RES_W[k]), wsize(OUT_W[k])};
    for (int j = 0; j < 3; ++j)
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
