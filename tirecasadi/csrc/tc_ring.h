/* tc_ring.h - the full finite-difference free belt (paper eqs 1-24) at any node count.
 *
 * Hand-written loop over the generated node kernels (generated/tirecasadi_ring_kernels.c),
 * with banded LU factorisations in long double (tc_linalg.h).  It computes the ring's side
 * of the seam: the six responses Q = (zeta, F, T_alpha, T_tan, M_alpha, M_tan) at the
 * contact end (layout TC_RQ_*) and their derivatives with respect to theta0.
 *
 *   in-plane (v): Newton on the n + 3 rows (9)-(14); v does not depend on camber.
 *   out-of-plane (u, phi): linear given v; solved for the two forcings of (20)-(22),
 *   f_alpha = 1 (phi = -alpha) and f_tan = 1 (the tan(alpha) terms), so that at camber
 *   alpha: T = alpha T_alpha + tan(alpha) T_tan, M likewise (exact superposition).
 *   d/dtheta0 by the implicit function theorem with the factorisations at the solution.
 */
#ifndef TC_RING_H
#define TC_RING_H

#ifdef __cplusplus
extern "C" {
#endif

/* bytes of work memory for n intervals */
long long tc_ring_work_bytes(int n);

typedef struct {
  int iterations;        /* in-plane Newton steps */
  double residual_norm;  /* infinity norm of the in-plane rows at the returned v (rows / a) */
  double oop_residual;   /* infinity norm of the out-of-plane rows at the returned (u, phi) */
} tc_ring_info;

/* Solve the free belt of `tire` (TC_N_TIRE parameters) at theta0 [rad], speed [m/s] with n
 * intervals on [theta0, pi].  end (may be NULL: 0, 0, the paper's (12), (13)) is the junction's
 * end rotation [rad] and end moment [N m] of (12), (13) (docs/model.md, "The contact belt's ends").
 * v (length n + 3: v_-3 .. v_(n-1) [m]) holds the Newton start on entry (zeros for a cold start)
 * and the in-plane solution on return.  Q[TC_N_RING_Q], dQ[TC_N_RING_Q] (d/dtheta0; may be NULL)
 * and dQe[2 TC_N_RING_Q] (d Q/d end[0], then d Q/d end[1], at fixed theta0; may be NULL) are
 * outputs.
 * If x is not NULL it receives the whole solution at camber `camber` in the order
 * v_-3..v_(n-1), u_-2..u_n, phi_-1..phi_n (3n + 8 values, metres and radians).
 * Returns 0 converged, 1 not converged, 2 bad input. */
int tc_ring_solve(int formulation, const double *tire, double theta0, double speed, int n, const double *end,
                  double *v, double *Q, double *dQ, double *dQe, double camber, double *x, tc_ring_info *info,
                  void *work);

/* The standing-wave onset of (1) for the tire [m/s] (INFINITY if none, NAN for bad input). */
double tc_critical_speed(int formulation, const double *tire);

#ifdef __cplusplus
}
#endif
#endif
