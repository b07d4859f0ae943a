/* tirecasadi.h - the stable C API of tirecasadi (hand-written, not generated).
 *
 * A Newton solver for the coupled tire contact problem of the paper (free-belt
 * ring + Galerkin contact belt), over the CasADi-generated step function in
 * generated/tirecasadi_coupled.c.  acados-style: every call takes caller-owned
 * memory and returns an int status; nothing is allocated, nothing is global, so
 * one work array per thread makes concurrent solves safe.
 *
 * Units: SI.  params = the tire parameters in the order of tirecasadi.tire.PARAM_NAMES
 * (tc_n_tire_params() of them) followed by load W [N], camber [rad], speed [m/s].
 * z = the unknowns: the ring's 3n+8 scaled nodal values, then ahat_0..5, omega1/a,
 * omega2, theta0 (see tirecasadi/contact.py for the scaling).
 */
#ifndef TIRECASADI_H
#define TIRECASADI_H

#ifdef __cplusplus
extern "C" {
#endif

#define TC_CONVERGED 0      /* residual norm <= tol */
#define TC_NOT_CONVERGED 1  /* max_iter reached, or the iterate became non-finite */
#define TC_BAD_INPUT 2      /* NULL pointer, unknown formulation, non-finite or non-positive input */

#define TC_CONSISTENT 0     /* formulation="consistent" (default of the Python API) */
#define TC_PAPER 1          /* formulation="paper" */

int tc_nodes(void);            /* ring intervals n of the generated code */
int tc_n_tire_params(void);    /* number of tire parameters */
int tc_n_params(void);         /* tire parameters + 3 operating-point values */
int tc_n_unknowns(void);       /* length of z */
long long tc_work_size(void);  /* doubles of work needed by tc_solve */

/* Newton iterations z <- z - J(z)^-1 R(z) from the guess in z until
 * ||R(z)||_inf <= tol or max_iter steps.  On return z holds the last iterate,
 * *residual_norm its residual, *iterations the number of Newton steps taken,
 * ring_out[0..3] = (zeta [m], F [N], T [N m], M [N m]) at the contact end. */
int tc_solve(int formulation, const double *params, double *z, double tol, int max_iter,
             double *residual_norm, int *iterations, double *ring_out, double *work);

/* Residual vector R(z) (length tc_n_unknowns()) of the coupled problem. */
int tc_residual(int formulation, const double *params, const double *z, double *r, double *work);

/* The default initial guess for params (theta0 from the load, uniform tread compression). */
int tc_initial_guess(const double *params, double *z);

/* Outputs of a solution z: tc_n_report() values, in this order:
 * theta0 [rad], omega1 [m], omega2 [rad], a0..a5 [SI], deflection delta (28) [m],
 * camber thrust Q_x (35) [N], ybar1, ybar2 [m], beta [rad], zeta [m], F [N], T [N m], M [N m]. */
int tc_n_report(void);
int tc_report(int formulation, const double *params, const double *z, double *report, double *work);

/* Contact pressure q (48) [Pa] at n points (x[i], y[i]) [m] of the paper's frame for the
 * solution z; 0 outside the patch; clip != 0 also reports 0 where the model's q < 0. */
int tc_pressure(int formulation, const double *params, const double *z, int n, const double *x,
                const double *y, int clip, double *q, double *work);

/* Batched solves of n_points operating points (params row-major, n_points x tc_n_params()).
 * Points are taken in blocks of `block`: the first point of a block starts from
 * tc_initial_guess, each next one from the previous point's solution (a failed point
 * restarts from the guess).  Blocks are shared over n_threads threads; as the blocks do
 * not depend on each other, the results are bit-identical for any n_threads.
 * Outputs (row-major): z (n_points x tc_n_unknowns()), report (n_points x tc_n_report()),
 * residual_norm, iterations, status (n_points each).  work: n_threads * tc_work_size()
 * doubles.  Returns TC_CONVERGED if every point converged, TC_NOT_CONVERGED if some did
 * not (see status[]), TC_BAD_INPUT for bad arguments. */
int tc_solve_many(int formulation, int n_points, const double *params, double tol, int max_iter,
                  int block, int n_threads, double *z, double *report, double *residual_norm,
                  int *iterations, int *status, double *work);

#ifdef __cplusplus
}
#endif
#endif
