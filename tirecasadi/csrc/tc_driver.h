/* tc_driver.h - the driver's internals shared by its C files (not part of the C API).
 *
 * tirecasadi.c owns them: calling a generated Function with the caller's work, the checks of a
 * prepared tire and an operating point, the parameter vector, the table's slice at a speed, the
 * ring's response from it, theta0 from the load row (57) and the envelope's checks.  tc_belt.c
 * (the contact belt's weak form) composes them with its own assembly. */
#ifndef TC_DRIVER_H
#define TC_DRIVER_H

#include <stddef.h>

#include "tirecasadi.h"
#include "tirecasadi_functions.h"
#include "tirecasadi_registry.h"

typedef int (*cfun)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);

/* work = [the table slice's cache (TC_WORK_CACHE doubles: a tag of TC_WORK_CACHE_TAG, then the
 * slice; tirecasadi.c) | the generated Functions' work] */
#define TC_WORK_CACHE_TAG 12
#define TC_WORK_CACHE (TC_WORK_CACHE_TAG + TC_N_TABLE_SLICE)

/* f(in) -> out with the generated Functions' part of work (tc_work_size doubles): the Functions'
 * largest argument arrays (the registry's; the part past a Function's inputs is its scratch), NULL
 * for the inputs and outputs not given.  Here, not in tirecasadi.c, so that the belt's tangent
 * build (tc_belt_tangent.cpp) calls its kernels the same way. */
static inline int tc__call(cfun f, const double *const *in, int n_in, double *const *out, int n_out, double *work) {
  double *w = work + TC_WORK_CACHE;
  if (n_in > TCG_SZ_ARG_MAX || n_out > TCG_SZ_RES_MAX) return 1;
  const casadi_real *arg[TCG_SZ_ARG_MAX] = {0};
  casadi_real *res[TCG_SZ_RES_MAX] = {0};
  for (int i = 0; i < n_in; ++i) arg[i] = in[i];
  for (int i = 0; i < n_out; ++i) res[i] = out[i];
  return f(arg, res, NULL, w, 0);
}
int tc__all_finite(const double *x, int n);
int tc__prepared_ok(const double *prep);
int tc__op_ok(const double *op);
/* a variant code's formulation (TC_CONSISTENT, TC_PAPER), -1 if it is not a code (tc_ring.c,
 * from the schema's variant table; tc_variant_choice, tc_variant_params give its readings) */
int tc__formulation_of(int variant);
/* p = [tire, op, readings of the variant code form] */
void tc__params(const double *tire, const double *op, int form, double *p);
/* the table at one speed (cached in work); 0 ok */
int tc__table_slice(const double *prepared, double speed, double *slice, double *work);
int tc__slice_response(const double *slice, double theta0, double *Q, double *dQ, double *work);
/* theta0 from (57) alone by a safeguarded scalar Newton from *theta0; 0 ok */
int tc__theta0_from_load(int form, const double *p, const double *slice, double *theta0, double tol,
                         double *work);
/* the envelope's load range at p's camber and speed; 0 ok */
int tc__load_bounds(int form, const double *p, const double *slice, const double *table, double *range,
                    double *work);
/* the load (57) carries at theta0 with the ring's response from the table at speed (p's load is
 * not used); 0 ok */
int tc__upward_load(const double *prepared, const double *p, double speed, double theta0, double *W, double *work);
/* worker(args + t * size) for t = 0..n-1 on up to 64 threads (the caller's one included) */
void tc__run_threads(void *(*worker)(void *), void *args, size_t size, int n);
/* a report inside the envelope (theta0 in [lo, hi], the short side long enough) */
int tc__in_range(const double *report, double lo, double hi);
/* the weak-form belt's map (q, and wbar if not NULL) on the tensor grid xi x s, at the setup S that
 * tc_belt_setup gave (tc_belt.c); 0 when it could */
int tc__belt_map(const double *S, int nx, int ny, const double *u, int n_xi, const double *xi, int n_s,
                 const double *s, double *q, double *wbar, double *work);

#endif
